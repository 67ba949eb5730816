# Case 1: one flow, deterministic, a few losses: identical drop list and drop times (1 us), and
# an identical cwnd_ trace at every change (at ns-2's print precision: 10 us, 3 decimals).
. "$(dirname "$0")/common.bash"
NS2_EXPORT_FLAGS="--cwnd"
TC_RUN_FLAGS="--cwnd every"
both single-loss.cfg single
same_losses single
# cwnd.csv: ns-2 writes a line per change of value (and the initial value when tracing starts);
# keep changes after t = 0 and compare at ns-2's precision
norm() {
    awk -F, 'NR > 1 && $1 + 0 > 0 { v = sprintf("%.3f", $3)
             if (last[$2] != v) printf "%.5f %d %s\n", $1, $2, v; last[$2] = v }' "$1"
}
norm "$WORK/single.tc/cwnd.csv" >"$WORK/a.cwnd"
norm "$WORK/single.ns2/cwnd.csv" >"$WORK/b.cwnd"
[ -s "$WORK/b.cwnd" ] || fail "no cwnd changes in the ns-2 trace"
cmp -s "$WORK/a.cwnd" "$WORK/b.cwnd" || {
    fail "cwnd traces differ"
    diff "$WORK/a.cwnd" "$WORK/b.cwnd" | head -5
}
echo "single: $(wc -l <"$WORK/b.cwnd") cwnd changes checked"
finish
