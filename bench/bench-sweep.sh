#!/usr/bin/env bash
# bench-sweep.sh: the sweep's speed goals (issue 10), measured, not asserted:
#   1. overhead per point beyond its run and analysis: a sweep of P model points with -j 1
#      against the same runs and analyses done in one process each (tcpchaos model + analyze)
#      minus their process start-up (measured with --help);
#   2. 2 workers against 1 on the same sweep (wall-clock ratio);
#   3. a 1,000-point model sweep of paper-3tcp over 20,000 s each, on -j 2.
#   bench/bench-sweep.sh [BUILD_DIR]     (default build/; a Release or RelWithDebInfo build)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build}/tcpchaos
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
now() { date +%s.%N; }
spec() { # spec NAME POINTS DURATION
    cat >"$work/$1.cfg" <<CFG
scenario = "$PWD/scenarios/paper-3tcp.cfg";
engines = "model";
duration = $3;
axes = ( { key = "flows.tcp2.start"; range = [ 0.01, 1.0 ]; steps = $2; } );
CFG
}
P=${POINTS:-40}
spec small "$P" 20000.0
t0=$(now)
"$bin" sweep "$work/small.cfg" -o "$work/s1" -j 1 -q --no-render 2>/dev/null
t1=$(now)
sweep1=$(echo "$t1 - $t0" | bc -l)
# the same runs one by one, each its own process pair
t0=$(now)
for k in $(seq 0 $((P - 1))); do
    st=$(awk -v k=$k -v p=$P 'BEGIN { printf "%.17g", 0.01 + k * (1.0 - 0.01) / (p - 1) }')
    "$bin" model scenarios/paper-3tcp.cfg --duration 20000 --set flows.tcp2.start=$st -o "$work/m$k" -q
    "$bin" analyze "$work/m$k" --no-render >/dev/null 2>&1
done
t1=$(now)
direct=$(echo "$t1 - $t0" | bc -l)
t0=$(now)
for k in $(seq 1 $((2 * P))); do "$bin" --help >/dev/null; done
t1=$(now)
startup=$(echo "$t1 - $t0" | bc -l)
overhead=$(echo "($sweep1 - ($direct - $startup)) / $P * 1000" | bc -l)
t0=$(now)
"$bin" sweep "$work/small.cfg" -o "$work/s2" -j 2 -q --no-render 2>/dev/null
t1=$(now)
sweep2=$(echo "$t1 - $t0" | bc -l)
cmp -s "$work/s1/results.csv" "$work/s2/results.csv" || { echo "results differ between -j 1 and -j 2" >&2; exit 1; }
printf 'points %d (model, paper-3tcp, 20000 s each)\n' "$P"
printf 'sweep -j 1: %.2f s; the same runs+analyses directly: %.2f s (minus %.2f s of process start-up)\n' "$sweep1" "$direct" "$startup"
printf 'overhead per point: %.1f ms (goal <= 20 ms)\n' "$overhead"
printf 'sweep -j 2: %.2f s; speed-up %.2fx (goal >= 1.8x)\n' "$sweep2" "$(echo "$sweep1 / $sweep2" | bc -l)"
spec big 1000 20000.0
t0=$(now)
"$bin" sweep "$work/big.cfg" -o "$work/big" -j 2 -q --no-render 2>/dev/null
t1=$(now)
printf '1000-point model sweep, 20000 s each, -j 2: %.1f s (goal < 120 s)\n' "$(echo "$t1 - $t0" | bc -l)"
printf 'load average during the bench: %s\n' "$(cut -d' ' -f1-3 /proc/loadavg)"
