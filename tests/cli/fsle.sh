#!/usr/bin/env bash
# fsle.sh: `tcpchaos lyapunov --fsle` end to end (short runs): packet level and --model give
# well-formed outputs (CSV one row per threshold with the documented header, JSON with the
# plateau, K1, cell and probe numbers, the gnuplot script), the bookkeeping adds up (a cycle that
# grew out of an interval entered the next), cells at small scales and none at large ones,
# byte-identical outputs with 1 and 2 workers; bad options exit 2 naming the option, no output.
. "$(dirname "$0")/../lib.bash"
tl_tmpdir work fsle
S3=$SRC/scenarios/paper-3tcp.cfg
RUN=(--fsle --duration 1500 --skip 100 --bases 3 --thresholds 10 --delta0 0.001 --no-render)
HEAD=k,delta,delta_next,entered,grown,collapsed,truncated,tau_events,tau_events_se,lambda,lambda_se,lambda_growth,lambda_growth_se,tau_s,lambda_per_s,lambda_per_s_se,probes,probe_collapse_fraction,probe_escaped,probe_lambda

# well-formed: N rows, the header, numbers that add up (python: the JSON parses)
wellformed() { # DIR ENGINE
    python3 - "$1" "$2" "$HEAD" <<'PY'
import csv, json, math, sys
d, engine, head = sys.argv[1], sys.argv[2], sys.argv[3]
bad = []
lines = open(d + "/fsle.csv").read().splitlines()
if lines[0] != head: bad.append("header " + lines[0])
rows = list(csv.DictReader(open(d + "/fsle.csv")))
j = json.load(open(d + "/fsle.json"))
if j["command"] != "lyapunov --fsle" or j["engine"] != engine: bad.append("head")
if len(rows) != 10 or len(j["intervals"]) != 10: bad.append("rows %d" % len(rows))
kR = j["renormalised_to"]["k"]
for k, r in enumerate(rows):
    if abs(float(r["delta"]) - 0.001 * 2 ** k) > 1e-12: bad.append("delta %d" % k)
    n, c, e = float(r["probes"]), float(r["probe_escaped"]), float(r["probe_collapse_fraction"])
    if n != 3 * 2 or c > n or not 0 <= e <= 1: bad.append("probe %d" % k)
    ent, gr = float(r["entered"]), float(r["grown"])
    if k < kR and ent != 0: bad.append("entered below the restart %d" % k)
    if gr + float(r["collapsed"]) + float(r["truncated"]) != ent: bad.append("outcomes %d" % k)
    if 0 < k and kR < k and ent != float(rows[k - 1]["grown"]): bad.append("chain %d" % k)
    if gr > 0 and float(r["tau_events"]) > 0:
        want = math.log(2) / float(r["tau_events"])
        if abs(float(r["lambda"]) - want) > 1e-6 * want: bad.append("lambda %d" % k)
if j["cycles"]["begun"] != float(rows[kR]["entered"]): bad.append("cycles")
p = j["plateau"]
if not (p["lambda_growth"] and p["lambda_growth"] > 0 and p["from_delta"] < p["to_delta"]):
    bad.append("plateau")
if not (j["K1"]["K1"] and 0.5 < j["K1"]["K1"] < 1.2): bad.append("K1")
if not j["complete"]: bad.append("complete")
for b in bad: print(d + ": " + b)
sys.exit(1 if bad else 0)
PY
}

"$TCPCHAOS" lyapunov "$S3" "${RUN[@]}" --workers 2 -o "$work/f" >"$work/out" 2>&1
check "fsle exits 0" test $? -eq 0
for f in fsle.json fsle.csv fsle_bases.csv losses.csv fsle.gp analysis/analysis.json; do
    check "fsle output $f" test -s "$work/f/$f"
done
check "fsle outputs well formed" wellformed "$work/f" packet
check "fsle prints the plateau and K1" grep -q '^plateau delta .*lambda = [0-9.]* +- .*K1 = 0\.[0-9]' "$work/out"
check "fsle figure: K1 and the plateau drawn" grep -q 'title "K1 = .*plateau' "$work/f/fsle.gp"
# cells: at 0.001 fresh perturbations collapse, from 0.0512 on none do (measured on this run;
# the whole-run numbers are in docs/experiments.md)
check "fsle packet level: cells at small scales, none at large" python3 - "$work/f" <<'PY'
import csv, sys
r = list(csv.DictReader(open(sys.argv[1] + "/fsle.csv")))
sys.exit(0 if float(r[0]["probe_collapse_fraction"]) > 0.3 and
         all(float(x["probe_collapse_fraction"]) == 0 for x in r[6:]) else 1)
PY
"$TCPCHAOS" lyapunov "$S3" "${RUN[@]}" --workers 1 -o "$work/f1" >/dev/null 2>&1
check "fsle rerun with 1 worker exits 0" test $? -eq 0
for f in fsle.json fsle.csv fsle_bases.csv losses.csv fsle.gp; do
    check "fsle $f identical with 1 and 2 workers" cmp -s "$work/f/$f" "$work/f1/$f"
done

"$TCPCHAOS" lyapunov "$S3" --model "${RUN[@]}" -o "$work/m" >"$work/out" 2>&1
check "fsle --model exits 0" test $? -eq 0
check "fsle --model outputs well formed" wellformed "$work/m" model

# bad options: exit 2, the option named, no output directory
refused() { # NAME PATTERN ARGS...
    local name=$1 pat=$2
    shift 2
    "$TCPCHAOS" lyapunov "$S3" "$@" -o "$work/bad" >/dev/null 2>"$work/err"
    check "$name: exit 2" test $? -eq 2
    check "$name: names the option" grep -q -- "$pat" "$work/err"
    check "$name: no output" test ! -e "$work/bad"
}
refused "--ratio 1" "--ratio" --fsle --ratio 1
refused "--thresholds 0" "--thresholds" --fsle --thresholds 0
refused "--thresholds 64" "--thresholds" --fsle --thresholds 64
refused "--delta0 -1" "--delta0" --fsle --delta0 -1
refused "--plateau 3:1" "--plateau" --fsle --plateau 3:1
refused "--plateau x" "--plateau" --fsle --plateau x
refused "--probes 0" "--probes" --fsle --probes 0
refused "--delta with --fsle" "--delta: not an option of --fsle" --fsle --delta 0.01
refused "--ratio without --fsle" "--ratio: needs --fsle" --ratio 2
refused "thresholds overflow" "--thresholds" --fsle --delta0 1e6 --ratio 1e6 --thresholds 60

tl_done
