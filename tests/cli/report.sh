# scripts/paper-report.py: the paper-vs-engines report is assembled from real run directories
# (short runs here): the tables name every engine, ns-2.35 columns are filled when present and
# "n/a" when not, and the packet-level numbers are the run's own (winner, loss events); the
# FSLE row carries its run's plateau; an interrupted orbit search reads n/a.
set -euo pipefail
. "$(dirname "$0")/../lib.bash"
: "${TCPCHAOS_SRC:?}"
tl_tmpdir R report
S=$TCPCHAOS_SRC/scenarios
"$TCPCHAOS" run "$S/paper-3tcp.cfg" --duration 2000 -o "$R/p3-packet" -q
"$TCPCHAOS" analyze "$R/p3-packet" --no-render >/dev/null
"$TCPCHAOS" model "$S/paper-3tcp.cfg" --duration 2000 -o "$R/p3-model-best" -q
"$TCPCHAOS" analyze "$R/p3-model-best" --no-render >/dev/null
"$TCPCHAOS" run "$S/paper-2tcp.cfg" --duration 2000 -o "$R/p2-packet" -q
"$TCPCHAOS" analyze "$R/p2-packet" --no-render >/dev/null
"$TCPCHAOS" run "$S/paper-3tcp.cfg" --duration 2000 -o "$R/p3-b5" -q --set compat=ns-2.1b5
"$TCPCHAOS" analyze "$R/p3-b5" --no-render >/dev/null
"$TCPCHAOS" lyapunov "$S/paper-3tcp.cfg" --fsle --model --duration 1500 --skip 100 --bases 2 \
    --thresholds 8 --delta0 0.001 -o "$R/fsle" -q --no-render
# an orbit search stopped by a signal writes complete: false and null cell counts
mkdir "$R/orbit-b5"
echo '{"ics": [], "cells_goy": {"N": null, "K0": null, "K2": null}, "complete": false}' \
    >"$R/orbit-b5/orbit.json"
out=$(python3 "$TCPCHAOS_SRC/scripts/paper-report.py" "$R")
row() { check "report has: $1" grep -qF -- "$1" <<<"$out"; }
n=$(sed -n 's/^  "losses": \([0-9]*\),/\1/p' "$R/p3-packet/summary.json")
w=$(sed -n 's/^  "winner": \([0-9]*\),/\1/p' "$R/p3-packet/summary.json")
row "| quantity | paper | ns-2.35 | tcpchaos | model (paper) | model (best) |"
row "| loss events | 150,000 | n/a | $n |"
row "| winner | largest RTT (tcp3) | n/a | tcp$w |"
row "| K0 | 0.953 ± 0.014"
row "## Two flows"
nb=$(sed -n 's/^  "losses": \([0-9]*\),/\1/p' "$R/p3-b5/summary.json")
row "| model (best) | tcpchaos, ns-2.1b5 profile (T/2 per link) | tcpchaos, ns-2.1b5 profile (one-way T) |"
row " | $nb | n/a |"
pl=$(python3 -c "import json,sys; print('%.3f' % json.load(open(sys.argv[1]))['plateau']['lambda_growth'])" "$R/fsle/fsle.json")
row "| finite-size Lyapunov exponent λ(δ), plateau vs K1 | K1 = ⟨λ⟩ | δ "
row "| refused (real-valued windows never recur) | n/a (interrupted) | n/a |"
check "FSLE row: the run's plateau" grep -q "| finite-size .*: $pl ± " <<<"$out"
check "K1 row" grep -q "| K1 | 0.885 ± 0.003; 0.753 ± 0.006 (model) | n/a | 0\.[0-9]* ± " <<<"$out"
[ "$fails" -eq 0 ] || echo "$out"
tl_done
