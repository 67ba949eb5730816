#!/usr/bin/env bash
# bench-sweep.sh: the sweep's speed goals (issue 10), measured, not asserted:
#   1. overhead per point beyond its run and analysis: a sweep of P model points with -j 1
#      against the same runs and analyses done in one process each (tcpchaos model + analyze)
#      minus their process start-up (measured with --help);
#   2. 2 workers against 1 on the same sweep: the wall-clock ratio, and, since a shared
#      machine's wall clock mostly measures the other load, the CPU time of each (the work
#      done: equal if the pool adds nothing) and the cores each kept busy (CPU / wall);
#   3. a 1,000-point model sweep of paper-3tcp over 20,000 s each, on -j 2.
#   bench/bench-sweep.sh [BUILD_DIR]     (default build/; a Release or RelWithDebInfo build)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build}/tcpchaos
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
now() { date +%s.%N; }
TIMEFORMAT='%R %U %S'
cpu() { # cpu FILE CMD...: run CMD, append "wall user sys" (children included) to FILE
    local f=$1
    shift
    { time "$@" >/dev/null 2>&1; } 2>>"$f"
}
sumcpu() { awk '{ u += $2 + $3 } END { printf "%.3f", u }' "$1"; }
spec() { # spec NAME POINTS DURATION
    cat >"$work/$1.cfg" <<CFG
scenario = "$PWD/scenarios/paper-3tcp.cfg";
engines = "model";
duration = $3;
axes = ( { key = "flows.tcp2.start"; range = [ 0.01, 1.0 ]; steps = $2; } );
CFG
}
load0=$(cut -d' ' -f1-3 /proc/loadavg)
P=${POINTS:-40}
spec small "$P" 20000.0
cpu "$work/t.sweep1" "$bin" sweep "$work/small.cfg" -o "$work/s1" -j 1 -q --no-render
for k in $(seq 0 $((P - 1))); do # the same runs one by one, each its own process pair
    st=$(awk -v k=$k -v p=$P 'BEGIN { printf "%.17g", 0.01 + k * (1.0 - 0.01) / (p - 1) }')
    cpu "$work/t.direct" "$bin" model scenarios/paper-3tcp.cfg --duration 20000 \
        --set flows.tcp2.start=$st -o "$work/m$k" -q
    cpu "$work/t.direct" "$bin" analyze "$work/m$k" --no-render
done
for k in $(seq 1 $((2 * P))); do cpu "$work/t.startup" "$bin" --help; done
cpu "$work/t.sweep2" "$bin" sweep "$work/small.cfg" -o "$work/s2" -j 2 -q --no-render
cmp -s "$work/s1/results.csv" "$work/s2/results.csv" || { echo "results differ between -j 1 and -j 2" >&2; exit 1; }
read -r w1 _ _ <"$work/t.sweep1"
read -r w2 _ _ <"$work/t.sweep2"
c1=$(sumcpu "$work/t.sweep1") cd_=$(sumcpu "$work/t.direct") cs=$(sumcpu "$work/t.startup")
printf 'points %d (model, paper-3tcp, 20000 s each, analysed)\n' "$P"
printf 'CPU: sweep -j 1 %.2f s; the same runs+analyses as separate commands %.2f s, of which %.2f s process start-up\n' "$c1" "$cd_" "$cs"
printf 'overhead per point (CPU): %.1f ms (goal <= 20 ms)\n' "$(echo "($c1 - ($cd_ - $cs)) / $P * 1000" | bc -l)"
c2=$(sumcpu "$work/t.sweep2")
printf 'wall: sweep -j 1 %.2f s, -j 2 %.2f s: speed-up %.2fx (goal >= 1.8x; needs 2 idle cores)\n' "$w1" "$w2" "$(echo "$w1 / $w2" | bc -l)"
printf 'CPU: -j 1 %.2f s, -j 2 %.2f s (work ratio %.3f); cores busy: -j 1 %.2f, -j 2 %.2f; bound on 2 idle cores %.2fx (2 x work ratio^-1)\n' \
    "$c1" "$c2" "$(echo "$c2 / $c1" | bc -l)" "$(echo "$c1 / $w1" | bc -l)" "$(echo "$c2 / $w2" | bc -l)" \
    "$(echo "2 * $c1 / $c2" | bc -l)"
[ "${BIG:-1}" = 1 ] || { printf 'load average: %s (at start: %s)\n' "$(cut -d' ' -f1-3 /proc/loadavg)" "$load0"; exit 0; }
spec big 1000 20000.0
cpu "$work/t.big" "$bin" sweep "$work/big.cfg" -o "$work/big" -j 2 -q --no-render
read -r wb _ _ <"$work/t.big"
cb=$(sumcpu "$work/t.big")
printf '1000-point model sweep, 20000 s each, -j 2: wall %.1f s, CPU %.1f s (%.1f ms per point; on 2 idle cores ~%.0f s; goal < 120 s)\n' "$wb" "$cb" "$(echo "$cb / 1000 * 1000" | bc -l)" "$(echo "$cb / 2" | bc -l)"
printf 'load average during the bench: %s (at start: %s)\n' "$(cut -d' ' -f1-3 /proc/loadavg)" "$load0"
