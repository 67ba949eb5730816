# scripts/paper-report.py: the paper-vs-engines report is assembled from real run directories
# (short runs here): the tables name every engine, ns-2.35 columns are filled when present and
# "n/a" when not, and the packet-level numbers are the run's own (winner, loss events).
set -euo pipefail
: "${TCPCHAOS:?}" "${TCPCHAOS_SRC:?}"
R=$(mktemp -d "${TMPDIR:-/tmp}/tcpchaos-report.XXXXXX")
trap 'rm -rf "$R"' EXIT
S=$TCPCHAOS_SRC/scenarios
"$TCPCHAOS" run "$S/paper-3tcp.cfg" --duration 2000 -o "$R/p3-packet" -q
"$TCPCHAOS" analyze "$R/p3-packet" --no-render >/dev/null
"$TCPCHAOS" model "$S/paper-3tcp.cfg" --duration 2000 -o "$R/p3-model-best" -q
"$TCPCHAOS" analyze "$R/p3-model-best" --no-render >/dev/null
"$TCPCHAOS" run "$S/paper-2tcp.cfg" --duration 2000 -o "$R/p2-packet" -q
"$TCPCHAOS" analyze "$R/p2-packet" --no-render >/dev/null
"$TCPCHAOS" run "$S/paper-3tcp.cfg" --duration 2000 -o "$R/p3-b5" -q --set compat=ns-2.1b5
"$TCPCHAOS" analyze "$R/p3-b5" --no-render >/dev/null
out=$(python3 "$TCPCHAOS_SRC/scripts/paper-report.py" "$R")
fail=0
check() { grep -qF -- "$1" <<<"$out" || { echo "FAIL: report lacks: $1"; fail=1; }; }
n=$(sed -n 's/^  "losses": \([0-9]*\),/\1/p' "$R/p3-packet/summary.json")
w=$(sed -n 's/^  "winner": \([0-9]*\),/\1/p' "$R/p3-packet/summary.json")
check "| quantity | paper | ns-2.35 | tcpchaos | model (paper) | model (best) |"
check "| loss events | 150,000 | n/a | $n |"
check "| winner | largest RTT (tcp3) | n/a | tcp$w |"
check "| K0 | 0.953 ± 0.014"
check "## Two flows"
nb=$(sed -n 's/^  "losses": \([0-9]*\),/\1/p' "$R/p3-b5/summary.json")
check "| model (best) | tcpchaos, ns-2.1b5 profile (T/2 per link) | tcpchaos, ns-2.1b5 profile (one-way T) |"
check " | $nb | n/a |"
grep -q "| K1 | 0.885 ± 0.003; 0.753 ± 0.006 (model) | n/a | 0\.[0-9]* ± " <<<"$out" ||
    { echo "FAIL: K1 row"; fail=1; }
[ $fail -eq 0 ] && echo "report.sh: PASS" || { echo "$out"; exit 1; }
