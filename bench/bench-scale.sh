#!/usr/bin/env bash
# Speed and memory of tcpchaos against ns-2.35 as the network grows, on the same machine in one
# run: paper-3tcp (20,000 s) and dumbbells of 3, 30, 300 and 3,000 flows
# (scenarios/dumbbell-N.cfg), losses only traced in both (ns-2 runs the script
# `tcpchaos export-ns2` writes). Per size it prints both wall times, the ratio, tcpchaos's
# events/s, the wall time per data packet sent, both peak RSS (/usr/bin/time -f %M) and
# whether the loss streams are identical (every loss: time within 1 us, flow, seqno). CPU
# seconds (user + system) are printed too, with their ratio: on a shared machine the wall time
# includes waiting for a core, the CPU time does not.
# It writes the table to bench/scale.txt and the figure docs/figures/speed-scaling.svg (wall
# time per data packet sent, and the ratio, against flows; log axes).
#   bench/bench-scale.sh [REPEATS]     (REPEATS runs of tcpchaos, best kept; ns-2 runs once)
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-3}
command -v ns >/dev/null || { echo "bench-scale: ns (Debian package ns2) is not installed" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "bench-scale: /usr/bin/time missing (apt-get install time)" >&2; exit 2; }
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" >/dev/null
tc=build/tcpchaos
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# name scenario duration(s): durations keep ns-2 within tens of seconds on the project machine
cases="paper-3tcp scenarios/paper-3tcp.cfg 20000
dumbbell-3 scenarios/dumbbell-3.cfg 2000
dumbbell-30 scenarios/dumbbell-30.cfg 200
dumbbell-300 scenarios/dumbbell-300.cfg 20
dumbbell-3000 scenarios/dumbbell-3000.cfg 4"
cases=${BENCH_CASES:-$cases} # "name scenario duration" lines, to run a subset

measure() { # OUT CMD... -> "wall rss_kb cpu" of the command (stdout discarded)
    local out=$1; shift
    /usr/bin/time -f "%e %M %U %S" -o "$out" "$@" >/dev/null 2>"$out.err" || { cat "$out.err" >&2; return 1; }
    awk '{ printf "%s %s %.2f\n", $1, $2, $3 + $4 }' "$out" >"$out.t" && mv "$out.t" "$out"
}
same_losses() { # A B: every loss event identical (flow, seqno; time within 1 us)
    awk -F, 'NR == FNR { t[FNR] = $1; f[FNR] = $2; s[FNR] = $3; n = FNR; next }
        FNR > n || $2 != f[FNR] || $3 != s[FNR] || ($1 - t[FNR]) > 1e-6 || (t[FNR] - $1) > 1e-6 { bad = 1; exit }
        END { exit bad || FNR != n }' "$1" "$2"
}
{
    echo "# bench/bench-scale.sh $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
    printf '%-14s %7s %8s %7s %6s %8s %7s %6s %8s %8s %8s %7s %6s %s\n' network sim_s "ns wall" \
        "tc wall" ratio "ns cpu" "tc cpu" ratio "tc ev/s" "ns us/pk" "tc us/pk" "ns MB" "tc MB" losses
} | tee "$work/printed"
: >"$work/table"
while read -r name scen dur; do
    $tc export-ns2 "$scen" --set duration="$dur" -o "$work/$name.tcl" --trace "$work/$name.tr"
    (cd "$work" && measure "$work/$name.ns.time" ns "$name.tcl")
    $tc import-ns2 "$work/$name.tr" --scenario "$scen" --set duration="$dur" -o "$work/$name.ns2" 2>/dev/null
    best=1e9 rss=0 bcpu=1e9
    for i in $(seq "$reps"); do
        measure "$work/$name.tc.time" $tc run "$scen" --set duration="$dur" -q -o "$work/$name.tc"
        read -r w r c <"$work/$name.tc.time"
        best=$(awk -v a="$w" -v b="$best" 'BEGIN{print (a < b) ? a : b}')
        bcpu=$(awk -v a="$c" -v b="$bcpu" 'BEGIN{print (a < b) ? a : b}')
        rss=$r
    done
    read -r nsw nsr nsc <"$work/$name.ns.time"
    ev=$(sed -n 's/^  "events": \([0-9]*\),/\1/p' "$work/$name.tc/summary.json")
    pk=$(grep -o '"packets_sent": [0-9]*' "$work/$name.tc/summary.json" | awk '{s += $2} END {print s}')
    nl=$(($(wc -l <"$work/$name.tc/losses.csv") - 1))
    if same_losses "$work/$name.tc/losses.csv" "$work/$name.ns2/losses.csv"; then same="identical ($nl)"; else same="DIFFER"; fi
    flows=$(grep -c '"packets_sent"' "$work/$name.tc/summary.json")
    awk -v n="$name" -v d="$dur" -v a="$nsw" -v b="$best" -v e="$ev" -v p="$pk" -v ra="$nsr" -v rb="$rss" \
        -v s="$same" -v f="$flows" -v ca="$nsc" -v cb="$bcpu" 'BEGIN {
        if (cb < 0.01) cb = 0.01
        printf "%-14s %7g %8.2f %7.2f %5.1fx %8.2f %7.2f %5.1fx %7.1fM %8.2f %8.2f %7.1f %6.1f %s\n", n, d,
               a, b, a / b, ca, cb, ca / cb, e / cb / 1e6, ca / p * 1e6, cb / p * 1e6, ra / 1024, rb / 1024,
               s | "tee -a '"$work/printed"'"
        printf "%s %d %g %g %g %g %g %g\n", n, f, ca, cb, ca / cb, ca / p * 1e6, cb / p * 1e6, e / cb >> "'"$work/table"'" }'
done <<<"$cases"
grep dumbbell "$work/table" >"$work/dumbbells"
cp "$work/printed" bench/scale.txt
gnuplot <<GP
set terminal svg size 900,420 font "sans,12" background "white"
set output "docs/figures/speed-scaling.svg"
set multiplot layout 1,2
set logscale xy
set xlabel "flows"
set grid
set key top left
set title "CPU time per data packet sent (dumbbells)"
set ylabel "microseconds"
plot "$work/dumbbells" using 2:6 with linespoints pt 7 ps 0.8 title "ns-2.35", \
     "" using 2:7 with linespoints pt 5 ps 0.8 title "tcpchaos"
set title "tcpchaos speed-up over ns-2.35"
set ylabel "ns-2 CPU time / tcpchaos CPU time"
set key off
set yrange [1:100]
plot "$work/dumbbells" using 2:5 with linespoints pt 7 ps 0.8 lc rgb "#008000"
unset multiplot
GP
echo "figure: docs/figures/speed-scaling.svg; table: bench/scale.txt"
