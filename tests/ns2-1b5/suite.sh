# ns-2.1b5's own validation suite (tcl/test/test-suite-simple.tcl at ns-2 commit 8cdf428b705b,
# VERSION 2.1b5, March 1999), the cases tcpchaos models (TCP/Reno + TCPSink + DropTail): each
# case's topology is a scenario here, run under the ns-2.1b5 profile; its trace is turned into
# the suite's output (rands.awk) and compared byte for byte with the reference output ns-2.1b5
# itself made in 1999 (ref/NAME = tcl/test/test-output-simple/NAME.Z, decompressed).
# The cases it does not model are listed, with the reason, in docs/ns2-2.1b5.md.
set -euo pipefail
: "${TCPCHAOS:?TCPCHAOS must name the tcpchaos binary}"
: "${TCPCHAOS_SRC:?TCPCHAOS_SRC must name the source tree}"
D="$TCPCHAOS_SRC/tests/ns2-1b5"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/tcpchaos-1b5.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
FAILED=0

# rands NAME OUT [--set K=V ...]: the suite's temp.rands for case NAME
rands() {
    local name=$1 out=$2
    shift 2
    local stop
    stop=$(sed -n 's/^duration = \([0-9.]*\);.*/\1/p' "$D/$name.cfg")
    "$TCPCHAOS" run "$D/$name.cfg" -q -o "$WORK/$name.run" --ns2-trace "$WORK/$name.tr" "$@" \
        >/dev/null
    # node 2 is r1 (nodes = s1, s2, r1, k1): the suite traces the queues out of r1
    local title=$name
    [ "$name" = tahoe1 ] && title=tahoe # Test/tahoe1 sets test_ tahoe
    awk -v name="$title" -v node=2 -v stop="$stop" -f "$D/rands.awk" "$WORK/$name.tr" >"$out"
    rm -rf "$WORK/$name.run" "$WORK/$name.tr"
}

for t in reno1 reno renoA reno2 reno3 reno5 tahoe1 tahoe2 tahoe3 tahoe4 no_bug bug phase phase1 \
    stats; do
    rands "$t" "$WORK/$t.rands"
    if cmp -s "$WORK/$t.rands" "$D/ref/$t"; then
        echo "$t: identical to ns-2.1b5's reference output ($(wc -l <"$D/ref/$t") lines)"
    else
        echo "FAIL: $t differs from ns-2.1b5's reference output; first difference:"
        diff "$WORK/$t.rands" "$D/ref/$t" | head -6 || true
        FAILED=1
    fi
done

# The references tell the profile's switches apart (so the comparison above could fail): each of
# these, alone, changes the named case.
for c in "reno2 --set tcp.exitedState_=1" "reno5 --set rng=MRG32k3a" \
    "reno2 --set tcp.exitFastRetrans_=true" "reno1 --set tcp.precisionReduce_=true" \
    "reno1 --set tcp.singledup_=1" "reno1 --set compat=ns-2.35" \
    "phase1 --set tcp.tcpTick_=0.01" "tahoe3 --set compat=ns-2.35"; do
    set -- $c
    t=$1
    shift
    rands "$t" "$WORK/x.rands" "$@"
    if cmp -s "$WORK/x.rands" "$D/ref/$t"; then
        echo "FAIL: $t with $* still matches the reference"
        FAILED=1
    else
        echo "$t with $*: differs from the reference, as it must"
    fi
done
[ "$FAILED" -eq 0 ] && echo PASS || exit 1
