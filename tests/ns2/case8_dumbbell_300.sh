# Case 8: 300 flows (scenarios/dumbbell-300.cfg: one flow group, round-trip propagation spread
# over 100 host pairs from 24 to 122 ms, starts staggered over 2 s) through one bottleneck,
# 2.5 simulated s: every loss event identical to ns-2.35's. export-ns2 writes the groups as Tcl
# loops and, above 64 flows, traces the losing flow's window only (losses.csv's narrow layout).
. "$(dirname "$0")/common.bash"
both dumbbell-300.cfg d300 --set duration=2.5
grep -q '^foreach {k name src dst start stop}' "$WORK/d300.tcl" || fail "d300: flows not written as a loop"
[ "$(head -1 "$WORK/d300.ns2/losses.csv")" = "time,flow,seqno,node,link,cwnd" ] || fail "d300: not narrow"
same_losses d300
[ "$(wc -l <"$WORK/d300.ns2/losses.csv")" -gt 1000 ] || fail "d300: too few losses to tell"
finish
