#!/usr/bin/env bash
# Speed of tcpchaos against ns-2.35 on the same machine, in the same run: paper-3tcp for
# 20,000 simulated seconds, losses only traced in both (tcpchaos writes losses.csv and
# summary.json; ns-2 runs the script `tcpchaos export-ns2` makes, which traces drops only).
#   bench/bench-ns2.sh [SCENARIO] [REPEATS]
# Prints each run's wall time, the best of each, the ratio, and tcpchaos's events per second.
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=${1:-scenarios/paper-3tcp.cfg}
reps=${2:-3}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" >/dev/null
command -v ns >/dev/null || { echo "bench-ns2: ns (Debian package ns2) is not installed" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build/tcpchaos export-ns2 "$scenario" -o "$work/s.tcl" --trace "$work/s.tr"
wall() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null; t1=$(date +%s.%N); awk -v a="$t0" -v b="$t1" 'BEGIN{print b - a}'; }
min() { awk -v a="$1" -v b="$2" 'BEGIN{print (a < b) ? a : b}'; }
best_tc=1e9 best_ns=1e9
for i in $(seq "$reps"); do
    t=$(wall build/tcpchaos run "$scenario" -o "$work/run" -q)
    n=$(wall ns "$work/s.tcl")
    printf "run %d: tcpchaos %.3f s   ns-2.35 %.3f s\n" "$i" "$t" "$n"
    best_tc=$(min "$t" "$best_tc")
    best_ns=$(min "$n" "$best_ns")
done
events=$(sed -n 's/^  "events": \([0-9]*\),/\1/p' "$work/run/summary.json")
awk -v t="$best_tc" -v n="$best_ns" -v e="$events" 'BEGIN{
    printf "best: tcpchaos %.3f s, ns-2.35 %.3f s, ratio %.1fx; tcpchaos %.1fM events/s (%d events)\n",
           t, n, n / t, e / t / 1e6, e }'
