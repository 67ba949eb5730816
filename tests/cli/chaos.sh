#!/usr/bin/env bash
# chaos.sh: the chaos commands end to end (short runs): butterfly (outputs, delta 0 changes
# nothing, byte-identical rerun), basin (1 and 2 workers give identical bytes), lyapunov,
# orbit (known period of single-loss), Ctrl-C of a pool run (partial, marked incomplete), and
# bad input (exit 2, message naming the option/file, no output directory); --model runs of
# butterfly, lyapunov and basin (delta 0, reruns, workers), orbit --model refused.
. "$(dirname "$0")/../lib.bash"
tl_tmpdir work chaos
S3=$SRC/scenarios/paper-3tcp.cfg
S1=$SRC/scenarios/single-loss.cfg

# butterfly
"$TCPCHAOS" butterfly "$S3" --at 120 --delta 0.01 --until 200 -o "$work/bf" >"$work/out" 2>&1
check "butterfly exits 0" test $? -eq 0
for f in butterfly.json divergence.csv trajectories.csv losses_ref.csv losses_twin.csv \
    butterfly.gp divergence.gp; do
    check "butterfly output $f" test -s "$work/bf/$f"
done
check "first differing loss reported" has "$work/bf/butterfly.json" '"first_differing_loss":{"index":[0-9]'
check "divergence header" grep -q '^time,dist,dw1,dw2,dw3$' "$work/bf/divergence.csv"
check "divergence starts at delta*sqrt(3)" grep -q '^120.000000000,0.01732050807568' "$work/bf/divergence.csv"
if command -v gnuplot >/dev/null; then
    check "figure butterfly.png" test -s "$work/bf/butterfly.png"
    check "figure divergence.svg" test -s "$work/bf/divergence.svg"
fi
# the summary recomputed from the data files: the first differing loss is where the two loss
# streams first differ (and they agree before it), the losses before the perturbation are the
# reference's before --at, the largest distance is divergence.csv's (known: 110.556)
check "butterfly summary agrees with its data files" python3 - "$work/bf" <<'PY'
import csv, json, sys
d = sys.argv[1]; j = json.load(open(d + "/butterfly.json"))
ref = [r[:3] for r in csv.reader(open(d + "/losses_ref.csv"))][1:]
twin = [r[:3] for r in csv.reader(open(d + "/losses_twin.csv"))][1:]
i = next(k for k in range(min(len(ref), len(twin))) if ref[k] != twin[k])
f = j["first_differing_loss"]
ok = (f["index"] == i == 245 and int(ref[i][1]) == f["reference"]["flow"] and int(twin[i][2]) == f["twin"]["seqno"]
      and j["losses_before_perturbation"] == sum(float(r[0]) < j["at_s"] for r in ref)
      and (len(ref), len(twin)) == (j["losses"]["reference"], j["losses"]["twin"]))
dist = max(float(r["dist"]) for r in csv.DictReader(open(d + "/divergence.csv")))
ok = ok and abs(dist - j["max_distance"]) < 1e-9 and 110 < dist < 111
sys.exit(0 if ok else 1)
PY
cp -r "$work/bf" "$work/bf1"
"$TCPCHAOS" butterfly "$S3" --at 120 --delta 0.01 --until 200 -o "$work/bf" --no-render >/dev/null 2>&1
"$TCPCHAOS" butterfly "$S3" --at 120 --delta 0.01 --until 200 -o "$work/bf2" --no-render >/dev/null 2>&1
check "butterfly byte-identical rerun" diff -r "$work/bf" "$work/bf2"
"$TCPCHAOS" butterfly "$S3" --at 120 --delta 0 --until 200 -o "$work/bf0" --no-render >/dev/null 2>&1
check "delta 0: no differing loss" has "$work/bf0/butterfly.json" '"first_differing_loss":null'
check "delta 0: distance 0" has "$work/bf0/butterfly.json" '"max_distance":0.0,'
check "delta 0: identical loss streams" cmp "$work/bf0/losses_ref.csv" "$work/bf0/losses_twin.csv"

# butterfly on a RED bottleneck (its average, count and the RNG are in the copied state)
"$TCPCHAOS" butterfly "$S3" --set links.r0-r1.queue=RED --at 120 --delta 0 --until 200 -o "$work/bfr0" --no-render >/dev/null 2>&1
check "RED butterfly exits 0" test $? -eq 0
check "RED delta 0: no differing loss" has "$work/bfr0/butterfly.json" '"first_differing_loss":null'
check "RED delta 0: identical loss streams" cmp "$work/bfr0/losses_ref.csv" "$work/bfr0/losses_twin.csv"
"$TCPCHAOS" run "$S3" --set links.r0-r1.queue=RED --duration 200 -q -o "$work/runr" >/dev/null 2>&1
check "RED: the reference is the plain run's losses" cmp <(cut -d, -f1-3 "$work/runr/losses.csv") <(cut -d, -f1-3 "$work/bfr0/losses_ref.csv")
"$TCPCHAOS" butterfly "$S3" --set links.r0-r1.queue=RED --at 120 --delta 0.01 --until 200 -o "$work/bfr" --no-render >/dev/null 2>&1
check "RED delta 0.01: a first differing loss" has "$work/bfr/butterfly.json" '"first_differing_loss":{"index":[0-9]'
"$TCPCHAOS" basin "$S3" --set links.r0-r1.queue=RED --at 120 --radius 0.002 --grid 2 --workers 1 -o "$work/br1" --no-render >/dev/null 2>&1
check "RED basin exits 0" test $? -eq 0
"$TCPCHAOS" basin "$S3" --set links.r0-r1.queue=RED --at 120 --radius 0.002 --grid 2 --workers 2 -o "$work/br2" --no-render >/dev/null 2>&1
check "RED basin 1 vs 2 workers identical" diff -r "$work/br1" "$work/br2"

# basin: identical results for 1 and 2 workers
"$TCPCHAOS" basin "$S3" --at 120 --radius 0.002 --grid 3 --workers 1 -o "$work/b1" --no-render >/dev/null 2>&1
check "basin exits 0" test $? -eq 0
"$TCPCHAOS" basin "$S3" --at 120 --radius 0.002 --grid 3 --workers 2 -o "$work/b2" --no-render >/dev/null 2>&1
check "basin 1 vs 2 workers identical" diff -r "$work/b1" "$work/b2"
check "basin: 27 perturbations" has "$work/b1/basin.json" '"perturbations":27,"done":27'
check "basin: the zero perturbation converges" grep -q '^13,0,0,0,0,0,1,' "$work/b1/basin.csv"
"$TCPCHAOS" basin "$S3" --at 120 --radius 0.002 --samples 6 --workers 2 -o "$work/bs" --no-render >/dev/null 2>&1
check "basin --samples" has "$work/bs/basin.json" '"samples":6,"seed":1'

# lyapunov (short)
"$TCPCHAOS" lyapunov "$S3" --duration 3000 --bases 8 --skip 500 --spacing 200 -o "$work/ly" --no-render >/dev/null 2>&1
check "lyapunov exits 0" test $? -eq 0
check "lyapunov exponent" has "$work/ly/lyapunov.json" '"lambda":{"mean":[0-9-]'
check "K1 next to it" has "$work/ly/lyapunov.json" '"K1":{"K1":0\.[0-9]'
check "lyapunov K1 analysis" test -s "$work/ly/analysis/analysis.json"
# lyap_ok DIR LO HI [K1LO K1HI]: the exponent recomputed from bases.csv by the definition in
# docs/experiments.md (mean of lambda_i over measured base points, its standard error; a
# saturated base point grew by at least saturate/delta, so lambda_i * n_i >= ln(saturate/delta);
# an unsaturated one was followed for the whole horizon; growth 0 at k = 0) and <lambda> (and K1)
# within [LO, HI]. The ranges are measured (the outputs are deterministic) with room for a
# changed tie-break, and exclude what a broken estimator gives: no /n (lambda ~ 7), a sign error,
# 0 for no growth, or chaos where a single flow has none.
lyap_ok() {
    python3 - "$@" <<'PY'
import csv, json, math, sys
d, lo, hi = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
j = json.load(open(d + "/lyapunov.json"))
lam, bad = j["lambda"], []
rows = [r for r in csv.DictReader(open(d + "/bases.csv")) if r["done"] == "1" and r["converged"] == "0"]
x = [float(r["lambda"]) for r in rows]
if len(x) != j["bases"]["measured"]: bad.append("measured %d, bases.csv %d" % (j["bases"]["measured"], len(x)))
m = sum(x) / len(x)
if abs(m - lam["mean"]) > 1e-8 * max(1, abs(m)): bad.append("mean %r, recomputed %r" % (lam["mean"], m))
if len(x) > 1:
    se = math.sqrt(sum((v - m) ** 2 for v in x) / (len(x) - 1) / len(x))
    if abs(se - lam["se"]) > 1e-6 * max(1e-3, se): bad.append("se %r, recomputed %r" % (lam["se"], se))
floor = math.log(j["saturate"] / j["delta"])
for r in rows:
    n, l = int(r["loss_events"]), float(r["lambda"])
    if r["saturated"] == "1" and l * n < floor - 1e-9: bad.append("base %s: lambda*n %g < ln(saturate/delta) %g" % (r["base"], l * n, floor))
    if r["saturated"] == "0" and n != j["horizon"]: bad.append("base %s unsaturated after %d < horizon events" % (r["base"], n))
k0 = next(csv.DictReader(open(d + "/lyapunov.csv")))
if float(k0["mean_ln_growth"]) != 0: bad.append("growth at k = 0 is not 0")
if not lo <= lam["mean"] <= hi: bad.append("<lambda> %g outside [%g, %g]" % (lam["mean"], lo, hi))
if len(sys.argv) > 5:
    k1 = j["K1"]["K1"]
    if k1 is None or not float(sys.argv[4]) <= k1 <= float(sys.argv[5]): bad.append("K1 %r outside [%s, %s]" % (k1, sys.argv[4], sys.argv[5]))
for b in bad: print("lyapunov " + d + ": " + b)
sys.exit(1 if bad else 0)
PY
}
# paper-3tcp: measured <lambda> 0.6755 +- 0.158 (7 saturated base points), K1 0.798 +- 0.002
# (docs: 1.07 +- 0.05 and 0.794 +- 0.003 at the defaults' 182 base points, 20,000 s)
check "lyapunov paper-3tcp: exponent by its definition, in [0.55, 0.8], K1 in [0.77, 0.83]" \
    lyap_ok "$work/ly" 0.55 0.8 0.77 0.83
check "lyapunov paper-3tcp: ensemble slope positive, below <lambda> (docs)" python3 -c "
import json, sys; j = json.load(open('$work/ly/lyapunov.json'))
sys.exit(not 0.2 < j['lambda_ensemble_fit']['slope'] < j['lambda']['mean'])"
# one flow is not chaotic (a periodic orbit, see orbit below): no base point saturates within
# the horizon and |lambda| is near 0 (measured 0.0129: the perturbation grows ~2x in 60 events)
"$TCPCHAOS" lyapunov "$S1" --duration 1200 --bases 2 --skip 500 --spacing 200 -o "$work/ly1" --no-render >/dev/null 2>&1
check "lyapunov single-loss exits 0" test $? -eq 0
check "lyapunov single-loss: no chaos, |lambda| < 0.05" lyap_ok "$work/ly1" -0.05 0.05
check "lyapunov single-loss: nothing saturated" has "$work/ly1/lyapunov.json" '"saturated":0,'

# orbit: single-loss, integer clock: transient 48, period 3125 loss events
"$TCPCHAOS" orbit "$S1" --ics 2 -o "$work/orb" --no-render >/dev/null 2>&1
check "orbit exits 0" test $? -eq 0
check "orbit period 3125" has "$work/orb/orbit.json" '"period":{"losses":3125,"instants":3125,"seconds":12372.18}'
check "orbit confirmed" has "$work/orb/orbit.json" '"found":true,"confirmed":true'
check "orbit independent of ic" has "$work/orb/orbit.json" '"period_independent_of_ic":true'
"$TCPCHAOS" orbit "$S1" --ics 1 --hash-bits 10 --keep-states -o "$work/orb10" --no-render >/dev/null 2>&1
check "orbit with collisions: same period" has "$work/orb10/orbit.json" '"period":{"losses":3125'
check "orbit collisions counted" has "$work/orb10/orbit.json" '"hash_collisions":[1-9]'
# Sack1 (issue 11): its scoreboard, the sinks' SACK state and the ACKs' blocks are in the
# hashed state, canonically (pipe_ outside recovery, recover_ 0): single-loss recurs, with
# period 3125/5 cycles; so it does with plain TCPSinks (timeouts only)
"$TCPCHAOS" orbit "$S1" --set tcp.type=Sack1 --set sink.type=Sack1 --ics 1 -o "$work/orbs" --no-render >/dev/null 2>&1
check "orbit Sack1: period 625" has "$work/orbs/orbit.json" '"period":{"losses":625,"instants":625,"seconds":2482.76'
check "orbit Sack1: confirmed" has "$work/orbs/orbit.json" '"found":true,"confirmed":true'
# RED draws from the RNG, whose state is part of the state: no recurrence (docs/variants.md),
# where over drop-tail the same network recurs after 49 + 625 losses
"$TCPCHAOS" orbit "$S1" --set tcp.type=Sack1 --set sink.type=Sack1 --set links.r-d.queue=RED --ics 1 --max-events 1500 -o "$work/orbr" --no-render >/dev/null 2>&1
check "orbit under RED: no period in 1500 losses" has "$work/orbr/orbit.json" '"found":false,"confirmed":false,"loss_events":1500'

# Ctrl-C: a long basin run interrupted keeps what finished and says it is incomplete
"$TCPCHAOS" basin "$S3" --at 120 --radius 0.01 --grid 9 --workers 2 -o "$work/bi" --no-render >/dev/null 2>&1 &
pid=$!
# wait for the pool (the base run to 120 s comes first; slow under sanitizers and load), then
# give the workers time to finish some cells: 2 s, or twice what the base run took on a machine
# loaded enough that a cell takes longer (synchronisation, not a timed assertion)
t0=$SECONDS
for _ in $(seq 3000); do pgrep -P $pid >/dev/null && break; sleep 0.1; done
base=$((SECONDS - t0))
sleep $((2 + 2 * base))
kill -INT $pid
wait $pid
st=$?
check "interrupted exit status 130" test $st -eq 130
check "interrupted summary marked" has "$work/bi/basin.json" '"complete":false'
check "no worker left" test -z "$(pgrep -P $$ -f 'tcpchaos basin' 2>/dev/null)"
# cancelled at a known point (after 3 results: TCPCHAOS_CANCEL_AFTER, the cancel callback of
# chaos/exp.h): what finished is kept and marked
TCPCHAOS_CANCEL_AFTER=3 "$TCPCHAOS" basin "$S3" --at 120 --radius 0.01 --grid 9 --workers 2 -o "$work/bc" --no-render >/dev/null 2>&1
check "cancelled exit status 130" test $? -eq 130
check "cancelled summary marked" has "$work/bc/basin.json" '"complete":false'
nres=$(($(wc -l <"$work/bc/basin.csv") - 1))
check "cancelled: the results that arrived are kept ($nres of 729)" test "$nres" -ge 3 -a "$nres" -lt 729
check "cancelled: done counts them" has "$work/bc/basin.json" "\"done\":$nres,"

# bad input: exit 2, a message naming the problem, nothing written
"$TCPCHAOS" butterfly "$S3" --delta abc -o "$work/bad1" 2>"$work/err"
check "bad --delta exit 2" test $? -eq 2
check "bad --delta message" grep -q -- '--delta' "$work/err"
check "bad --delta no output" test ! -e "$work/bad1"
"$TCPCHAOS" basin "$S3" --grid 3 --samples 4 -o "$work/bad2" 2>"$work/err"
check "grid+samples exit 2" test $? -eq 2
printf 'name = "x";\nduration = 10;\nlinks = ( { from = "a"; to = "b"; rate = "fast"; delay = "1ms"; } );\n' >"$work/bad.cfg"
"$TCPCHAOS" orbit "$work/bad.cfg" -o "$work/bad3" 2>"$work/err"
check "bad scenario exit 2" test $? -eq 2
check "bad scenario names file:line" grep -q 'bad.cfg:[0-9]' "$work/err"
check "bad scenario no output" test ! -e "$work/bad3"
"$TCPCHAOS" lyapunov "$S3" --duration 100 --bases 5 -o "$work/bad4" 2>"$work/err"
check "base points past the end: exit 2" test $? -eq 2
"$TCPCHAOS" butterfly "$S3" --at 500 --until 400 -o "$work/bad5" 2>"$work/err"
check "--at after --until: exit 2" test $? -eq 2

# --model: the same experiments on the fluid+phase model
"$TCPCHAOS" butterfly "$S3" --model --at 120 --delta 0.01 --until 200 -o "$work/bfm" --no-render >/dev/null 2>&1
check "butterfly --model exits 0" test $? -eq 0
check "butterfly --model engine" has "$work/bfm/butterfly.json" '"engine":"model"'
check "butterfly --model first differing loss" has "$work/bfm/butterfly.json" '"first_differing_loss":{"index":[0-9]'
check "butterfly --model divergence starts at delta*sqrt(3)" grep -q '^120.000000000,0.01732050807568' "$work/bfm/divergence.csv"
"$TCPCHAOS" butterfly "$S3" --model --at 120 --delta 0.01 --until 200 -o "$work/bfm2" --no-render >/dev/null 2>&1
check "butterfly --model byte-identical rerun" diff -r "$work/bfm" "$work/bfm2"
"$TCPCHAOS" butterfly "$S3" --model --at 120 --delta 0 --until 200 -o "$work/bfm0" --no-render >/dev/null 2>&1
check "butterfly --model delta 0: no differing loss" has "$work/bfm0/butterfly.json" '"first_differing_loss":null'
check "butterfly --model delta 0: identical loss streams" cmp "$work/bfm0/losses_ref.csv" "$work/bfm0/losses_twin.csv"
"$TCPCHAOS" lyapunov "$S3" --model --duration 3000 --bases 10 --skip 500 --spacing 200 -o "$work/lym" --no-render >/dev/null 2>&1
check "lyapunov --model exits 0" test $? -eq 0
check "lyapunov --model lambda" has "$work/lym/lyapunov.json" '"lambda":{"mean":[0-9]'
# the model: measured <lambda> 1.487 +- 0.18 (10 saturated), K1 0.834
check "lyapunov --model: exponent by its definition, in [1.2, 1.8], K1 in [0.8, 0.87]" \
    lyap_ok "$work/lym" 1.2 1.8 0.8 0.87
"$TCPCHAOS" basin "$S3" --model --at 120 --radius 0.002 --grid 3 --workers 1 -o "$work/bm1" --no-render >/dev/null 2>&1
check "basin --model exits 0" test $? -eq 0
"$TCPCHAOS" basin "$S3" --model --at 120 --radius 0.002 --grid 3 --workers 2 -o "$work/bm2" --no-render >/dev/null 2>&1
check "basin --model 1 vs 2 workers identical" diff -r "$work/bm1" "$work/bm2"
check "basin --model: the zero perturbation converges" grep -q '^13,0,0,0,0,0,1,' "$work/bm1/basin.csv"
"$TCPCHAOS" orbit "$S1" --model -o "$work/bad6" 2>"$work/err"
check "orbit --model: exit 2" test $? -eq 2
check "orbit --model message" grep -q -- 'not meaningful' "$work/err"
check "orbit --model no output" test ! -e "$work/bad6"
"$TCPCHAOS" butterfly "$SRC/scenarios/test-twoway.cfg" --model -o "$work/bad7" 2>"$work/err"
check "butterfly --model outside the model's class: exit 2" test $? -eq 2
check "butterfly --model outside: no output" test ! -e "$work/bad7"

tl_done
