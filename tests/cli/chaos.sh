#!/usr/bin/env bash
# chaos.sh: the chaos commands end to end (short runs): butterfly (outputs, delta 0 changes
# nothing, byte-identical rerun), basin (1 and 2 workers give identical bytes), lyapunov,
# orbit (known period of single-loss), Ctrl-C of a pool run (partial, marked incomplete), and
# bad input (exit 2, message naming the option/file, no output directory); --model runs of
# butterfly, lyapunov and basin (delta 0, reruns, workers), orbit --model refused.
set -u
TCPCHAOS=${TCPCHAOS:?path of the tcpchaos binary}
SRC=${TCPCHAOS_SRC:-.}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
pass=0
check() { # check NAME CONDITION...
    local name=$1
    shift
    if "$@"; then pass=$((pass + 1)); else echo "FAIL: $name"; fails=$((fails + 1)); fi
}
has() { tr -d ' \n' <"$1" | grep -q -- "$2"; }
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

# orbit: single-loss, integer clock: transient 48, period 3125 loss events
"$TCPCHAOS" orbit "$S1" --ics 2 -o "$work/orb" --no-render >/dev/null 2>&1
check "orbit exits 0" test $? -eq 0
check "orbit period 3125" has "$work/orb/orbit.json" '"period":{"losses":3125,"instants":3125,"seconds":12372.18}'
check "orbit confirmed" has "$work/orb/orbit.json" '"found":true,"confirmed":true'
check "orbit independent of ic" has "$work/orb/orbit.json" '"period_independent_of_ic":true'
"$TCPCHAOS" orbit "$S1" --ics 1 --hash-bits 10 --keep-states -o "$work/orb10" --no-render >/dev/null 2>&1
check "orbit with collisions: same period" has "$work/orb10/orbit.json" '"period":{"losses":3125'
check "orbit collisions counted" has "$work/orb10/orbit.json" '"hash_collisions":[1-9]'

# Ctrl-C: a long basin run interrupted keeps what finished and says it is incomplete
"$TCPCHAOS" basin "$S3" --at 120 --radius 0.01 --grid 9 --workers 2 -o "$work/bi" --no-render >/dev/null 2>&1 &
pid=$!
# wait for the pool (the base run to 120 s comes first; slow under sanitizers and load), then
# give the workers time to finish some cells
for _ in $(seq 300); do pgrep -P $pid >/dev/null && break; sleep 0.1; done
sleep 2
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

echo "chaos.sh: $pass passed, $fails failed"
test $fails -eq 0
