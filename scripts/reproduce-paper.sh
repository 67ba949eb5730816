#!/usr/bin/env bash
# Every number of the paper, side by side: the paper (ns-2b5), ns-2.35 (run here), tcpchaos's
# packet-level simulator and its fluid+phase model (the paper's preset and the best one), and
# tcpchaos under the ns-2.1b5 profile (docs/ns2-2.1b5.md) with the shipped delays (each link T/2)
# and with one-way delays T (the paper leaves the interpretation open).
# Writes runs/reproduce/ (every run directory, with analysis/ and figures) and
# runs/reproduce/report.md, and prints the report. About 5 minutes on 2 cores (the FSLE run: 50 s
# of CPU), plus the two profile columns (their orbit searches did not finish within an hour on
# a loaded machine; their basins were not timed).
#   scripts/reproduce-paper.sh [--quick]     (--quick: shorter runs, for a look in ~1 minute)
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/deps.sh
tc_deps
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" >/dev/null
T=build/tcpchaos
D3=480000 D2=1000000 ICS=5
if [ "${1:-}" = --quick ]; then D3=100000 D2=200000 ICS=2; fi
R=runs/reproduce
mkdir -p "$R"
step() { echo "== $*" >&2; }

step "paper-3tcp, packet level, $D3 s"
$T run scenarios/paper-3tcp.cfg --duration $D3 -o $R/p3-packet -q
$T analyze $R/p3-packet --skip 1000 >/dev/null
step "paper-3tcp, ns-2.35, $D3 s"
$T export-ns2 scenarios/paper-3tcp.cfg --set duration=$D3 -o "$PWD/$R/p3.tcl" --trace "$PWD/$R/p3.tr"
(cd $R && ns p3.tcl >/dev/null)
$T import-ns2 $R/p3.tr --scenario scenarios/paper-3tcp.cfg --set duration=$D3 -o $R/p3-ns2 >/dev/null
rm -f $R/p3.tr
$T analyze $R/p3-ns2 --skip 1000 >/dev/null
for preset in paper best; do
    step "paper-3tcp, model ($preset), $D3 s"
    $T model scenarios/paper-3tcp.cfg --duration $D3 --set model.preset=$preset -o $R/p3-model-$preset -q
    $T analyze $R/p3-model-$preset --skip 1000 >/dev/null
done
step "paper-2tcp, packet level, $D2 s"
$T run scenarios/paper-2tcp.cfg --duration $D2 -o $R/p2-packet -q
$T analyze $R/p2-packet --skip 1000 >/dev/null
step "paper-2tcp, model (best), $D2 s"
$T model scenarios/paper-2tcp.cfg --duration $D2 -o $R/p2-model-best -q
$T analyze $R/p2-model-best --skip 1000 >/dev/null
step "butterfly (Fig. 2b), Lyapunov exponent, finite-size Lyapunov exponent, basin (Fig. 8) on paper-3tcp"
$T butterfly scenarios/paper-3tcp.cfg --at 120 --delta 0.01 --until 400 -o $R/butterfly -q
$T lyapunov scenarios/paper-3tcp.cfg -o $R/lyapunov -q
$T lyapunov scenarios/paper-3tcp.cfg --fsle --duration 200000 --bases 100 -o $R/fsle -q
$T basin scenarios/paper-3tcp.cfg --at 120 --radius 0.005 --grid 11 -o $R/basin -q
step "periodic orbits of paper-2tcp, $ICS initial conditions"
$T orbit scenarios/paper-2tcp.cfg --ics $ICS -o $R/orbit -q
# The ns-2.1b5 profile: "b5" = the shipped scenarios (each link's one-way delay T/2), "b5T" =
# one-way delays T (round trip 2 (T0 + Ti)). No parameter is fitted: only the profile is set.
B5=(--set compat=ns-2.1b5)
B5T=("${B5[@]}" --set links.r0-r1.delay=0.4 --set links.r1-d1.delay=0.1
    --set links.r1-d2.delay=0.15)
B5T3=("${B5T[@]}" --set links.r1-d3.delay=0.2)
for v in b5 b5T; do
    if [ $v = b5 ]; then S3=("${B5[@]}") S2=("${B5[@]}"); else S3=("${B5T3[@]}") S2=("${B5T[@]}"); fi
    step "ns-2.1b5 profile ($v): paper-3tcp $D3 s, paper-2tcp $D2 s, butterfly, basin, orbits"
    $T run scenarios/paper-3tcp.cfg --duration $D3 -o $R/p3-$v -q "${S3[@]}"
    $T analyze $R/p3-$v --skip 1000 >/dev/null
    $T run scenarios/paper-2tcp.cfg --duration $D2 -o $R/p2-$v -q "${S2[@]}"
    $T analyze $R/p2-$v --skip 1000 >/dev/null
    $T butterfly scenarios/paper-3tcp.cfg --at 120 --delta 0.01 --until 400 -o $R/butterfly-$v -q \
        "${S3[@]}"
    $T basin scenarios/paper-3tcp.cfg --at 120 --radius 0.005 --grid 11 -o $R/basin-$v -q "${S3[@]}"
    $T orbit scenarios/paper-2tcp.cfg --ics $ICS -o $R/orbit-$v -q "${S2[@]}"
done
python3 scripts/paper-report.py "$R" >"$R/report.md.tmp"
mv "$R/report.md.tmp" "$R/report.md"
cat "$R/report.md"
