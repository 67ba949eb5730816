#!/usr/bin/env bash
# make.sh: writes flows-N.cfg for the flow-count study (studies/flows.cfg): paper-3tcp's network
# with N Reno flows instead of 3 — the same 1 Mb/s, 200 ms, 100-packet bottleneck; flow k's own
# link delay spread evenly over 50..100 ms (N = 3 gives paper-3tcp's 50, 75, 100 ms); flows start
# 10 ms apart. Rerun to regenerate: studies/flows/make.sh
#
# Above 64 flows (studies/flows-many.cfg) the same network is written with groups (one link and
# one flow entry with a count, docs/scenarios.md "Groups"): delays spread over 50..100 ms in
# integer nanoseconds, starts 10 ms apart; each file carries its own duration, long enough for
# some 20 losses per pair of flows seen losing in a row (K1 needs n = 2 well sampled:
# docs/analysis.md "Many flows").
set -euo pipefail
cd "$(dirname "$0")"
for nd in 128:20000 256:30000 512:80000 1024:200000; do
    n=${nd%:*} dur=${nd#*:}
    last=$(awk -v n="$n" 'BEGIN { printf "%.2f", 0.01 * (n - 1) }')
    cat >"flows-$n.cfg" <<CFG
# flows-$n.cfg: written by make.sh (paper-3tcp's network with $n flows, as groups)
name = "flows-$n";
duration = $dur.0;
seed = 1;
links = (
  { from = "r0"; to = "r1"; rate = "1Mb"; delay = "200ms"; limit = 100; },
  { count = $n; from = "r1"; to = "d#"; rate = "10Mb"; delay = ["50ms", "100ms"]; }
);
tcp = { packetSize_ = 512; window_ = 100000; precisionReduce_ = false; };
flows = (
  { count = $n; name = "tcp#"; from = "r0"; to = "d#"; start = [0.0, $last]; }
);
CFG
done
for n in 2 4 8 16 32 64; do
    {
        echo "# flows-$n.cfg: written by make.sh (paper-3tcp's network with $n flows)"
        echo "name = \"flows-$n\";"
        echo "duration = 20000.0;"
        echo "seed = 1;"
        echo "links = ("
        echo "  { from = \"r0\"; to = \"r1\"; rate = \"1Mb\"; delay = \"200ms\"; limit = 100; },"
        for k in $(seq 1 "$n"); do
            d=$(awk -v k="$k" -v n="$n" 'BEGIN { printf "%.6g", n == 1 ? 50 : 50 + 50 * (k - 1) / (n - 1) }')
            sep=","
            [ "$k" -eq "$n" ] && sep=""
            echo "  { from = \"r1\"; to = \"d$k\"; rate = \"10Mb\"; delay = \"${d}ms\"; }$sep"
        done
        echo ");"
        echo "tcp = { packetSize_ = 512; window_ = 100000; precisionReduce_ = false; };"
        echo "flows = ("
        for k in $(seq 1 "$n"); do
            s=$(awk -v k="$k" 'BEGIN { printf "%.2f", 0.01 * (k - 1) }')
            sep=","
            [ "$k" -eq "$n" ] && sep=""
            echo "  { name = \"tcp$k\"; from = \"r0\"; to = \"d$k\"; start = $s; }$sep"
        done
        echo ");"
    } >"flows-$n.cfg"
done
