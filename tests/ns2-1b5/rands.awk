# rands.awk: the temp.rands file that ns-2.1b5's test-suite-simple.tcl (TestSuite finish) makes
# from its trace of the queues out of node r1, rebuilt from a tcpchaos --ns2-trace trace-all.
# What that file holds (worked out from the suite's finish procedure and its reference outputs):
#   TitleText: NAME / Device: Postscript / "packets, then for every + and - line of a tcp
#   packet, "TIME Y" with TIME printed %g (ns-2.1b5's Trace::format) and
#   Y = fid + (seqno mod 90) * 0.01 (fid 0-based, as the suite numbers its connections);
#   a blank line, two dummy data sets "skip-1 and "skip-2 (0 1 each), then "drops with the first
#   drop repeated (so xgraph marks a set of one point) followed by every drop.
# Usage: awk -v name=NAME -v node=R1 -v stop=T -f rands.awk TRACE
function y(fid, seq) { return sprintf("%.15g", (fid - 1) + (seq % 90) * 0.01) }
$1 ~ /^[-+d]$/ && $3 == node && $2 < stop {
    line = sprintf("%g %s", $2 + 0, y($8, $11))
    if ($1 == "d") drops[nd++] = line
    else if ($5 == "tcp") pk[np++] = line
}
END {
    print "TitleText: " name
    print "Device: Postscript"
    print "\"packets"
    for (i = 0; i < np; i++) print pk[i]
    print ""
    print "\"skip-1"; print "0 1"; print ""
    print "\"skip-2"; print "0 1"; print ""
    print ""
    print "\"drops"
    if (nd > 0) print drops[0]
    for (i = 0; i < nd; i++) print drops[i]
}
