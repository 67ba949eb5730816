#!/usr/bin/env bash
# Every number of the paper, side by side: the paper (ns-2b5), ns-2.35 (run here), tcpchaos's
# packet-level simulator and its fluid+phase model (the paper's preset and the best one).
# Writes runs/reproduce/ (every run directory, with analysis/ and figures) and
# runs/reproduce/report.md, and prints the report. About 5 minutes on 2 cores.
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
step "butterfly (Fig. 2b), Lyapunov exponent, basin (Fig. 8) on paper-3tcp"
$T butterfly scenarios/paper-3tcp.cfg --at 120 --delta 0.01 --until 400 -o $R/butterfly -q
$T lyapunov scenarios/paper-3tcp.cfg -o $R/lyapunov -q
$T basin scenarios/paper-3tcp.cfg --at 120 --radius 0.005 --grid 11 -o $R/basin -q
step "periodic orbits of paper-2tcp, $ICS initial conditions"
$T orbit scenarios/paper-2tcp.cfg --ics $ICS -o $R/orbit -q
python3 scripts/paper-report.py "$R" >"$R/report.md.tmp"
mv "$R/report.md.tmp" "$R/report.md"
cat "$R/report.md"
