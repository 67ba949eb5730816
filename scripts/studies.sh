#!/usr/bin/env bash
# studies.sh: regenerate the studies of docs/studies.md: run (or resume) each sweep into
# runs/study-NAME, copy its figures to docs/figures/studies/, print its table as markdown.
#   scripts/studies.sh [buffer] [flows] [flows-many] [flows-many-packet] [validity]
#   (default: all; -j from $JOBS)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${TCPCHAOS:-build/tcpchaos}
mkdir -p runs docs/figures/studies
for s in "${@:-buffer flows flows-many flows-many-packet validity}"; do
    for name in $s; do
        out=runs/study-$name
        t0=$(date +%s)
        "$bin" sweep "studies/$name.cfg" -o "$out" -j "${JOBS:-2}" -q || [ $? -eq 3 ]
        echo "## $name: $(($(date +%s) - t0)) s wall"
        for f in "$out"/figures/*.png; do cp "$f" "docs/figures/studies/$name-$(basename "$f")"; done
        case $name in
        buffer) python3 scripts/sweep-md.py "$out/results.csv" links.r0-r1.limit ;;
        flows | flows-many*) python3 scripts/sweep-md.py "$out/results.csv" scenario ;;
        validity) python3 scripts/sweep-md.py "$out/results.csv" links.r0-r1.limit links.r0-r1.delay ;;
        esac
    done
done
