# Case 7: ns-2.35 run with ns-2.1b5's Tcl defaults (the oracle of the ns-2.1b5 profile, see
# docs/ns2-2.1b5.md): paper-3tcp and paper-2tcp, 20,000 s, every loss event identical.
# These are the values ns-2.1b5's tcl/lib/ns-default.tcl has (or, for parameters 2.1b5 does not
# have, the value that turns the later feature off), set on top of ns-2.35's own defaults.
. "$(dirname "$0")/common.bash"
OLD=(--set tcp.windowInit_=1 --set tcp.syn_=false --set tcp.delay_growth_=false
    --set tcp.tcpTick_=0.1 --set tcp.maxrto_=100000 --set tcp.minrto_=0 --set tcp.rfc2988_=false
    --set tcp.rtxcur_init_=6.0 --set tcp.precisionReduce_=false --set tcp.useHeaders_=false
    --set tcp.singledup_=0 --set tcp.timerfix_=false --set tcp.exitFastRetrans_=false
    --set tcp.bugfix_ss_=0)
# same_sequence NAME: every loss event has the same flow and seqno, in the same order; drop times
# may differ by ns-2's clock drift (docs/ns2-compatibility.md 5a2: ~1 us by t = 18,000 s), at
# most 5 us here. Prints the largest time difference.
same_sequence() {
    awk -F, 'NR == FNR { f[FNR] = $2; s[FNR] = $3; t[FNR] = $1; n = FNR; next }
        FNR > n || $2 != f[FNR] || $3 != s[FNR] { print "loss event " FNR - 1 " differs"; bad = 1; exit }
        { d = $1 - t[FNR]; if (d < 0) d = -d; if (d > m) m = d }
        END { if (!bad && FNR < n) { print "ns-2 has fewer events"; bad = 1 }
              if (!bad && m > 5e-6) { print "drop times differ by " m " s"; bad = 1 }
              if (!bad) printf "%d loss events: same flow and seqno, max |dt| %.1f us\n", n - 1, m * 1e6
              exit bad }' "$WORK/$1.tc/losses.csv" "$WORK/$1.ns2/losses.csv" || fail "$1: loss events differ"
}
both paper-3tcp.cfg o3 "${OLD[@]}"
same_sequence o3
agree o3
both paper-2tcp.cfg o2 "${OLD[@]}"
same_losses o2
agree o2
# The ns-2.1b5 profile with its three non-ns-2.35 switches (Reno logic, RNG, sink ring) set back
# to ns-2.35's behaviour is exactly these old defaults: same losses as ns-2.35 again.
both paper-2tcp.cfg c2 --set compat=ns-2.1b5 --set rng=MRG32k3a --set tcp.exitedState_=1 \
    --set tcp.newtimerMaxseq_=1 --set sink_MWS_=0
same_losses c2
cmp -s "$WORK/c2.tc/losses.csv" "$WORK/o2.tc/losses.csv" || fail "profile with 2.35 logic != old defaults"
# and the full profile refuses to export what ns-2.35 cannot do
if "$TCPCHAOS" export-ns2 "$TCPCHAOS_SRC/scenarios/paper-2tcp.cfg" -o "$WORK/x.tcl" \
    --set compat=ns-2.1b5 2>"$WORK/x.err"; then
    fail "export-ns2 accepted the ns-2.1b5 RNG"
fi
grep -q "rng: LCG16807" "$WORK/x.err" || fail "export-ns2 message: $(cat "$WORK/x.err")"
finish
