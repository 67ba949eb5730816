# The ns-2.1b5 profile is nothing but defaults: `compat = "ns-2.1b5"` gives exactly the run that
# setting each of its switches by name gives (docs/ns2-2.1b5.md lists them), and a bad profile
# or generator name is refused with file:line: field.
set -euo pipefail
: "${TCPCHAOS:?}" "${TCPCHAOS_SRC:?}"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/tcpchaos-prof.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
S="$TCPCHAOS_SRC/scenarios/paper-2tcp.cfg"
"$TCPCHAOS" run "$S" -q -o "$WORK/a" --set duration=300 --set compat=ns-2.1b5
"$TCPCHAOS" run "$S" -q -o "$WORK/b" --set duration=300 --set tcp.windowInit_=1 \
    --set tcp.syn_=false --set tcp.delay_growth_=false --set tcp.tcpTick_=0.1 \
    --set tcp.maxrto_=100000 --set tcp.minrto_=0 --set tcp.rfc2988_=false \
    --set tcp.rtxcur_init_=6.0 --set tcp.precisionReduce_=false --set tcp.useHeaders_=false \
    --set tcp.singledup_=0 --set tcp.timerfix_=false --set tcp.exitFastRetrans_=false \
    --set tcp.bugfix_ss_=0 --set tcp.exitedState_=false --set tcp.newtimerMaxseq_=false \
    --set rng=LCG16807 --set sink_MWS_=1024
cmp "$WORK/a/losses.csv" "$WORK/b/losses.csv"
[ "$(wc -l <"$WORK/a/losses.csv")" -gt 20 ] || { echo "FAIL: too few losses"; exit 1; }
"$TCPCHAOS" run "$S" -q -o "$WORK/c" --set duration=300
if cmp -s "$WORK/a/losses.csv" "$WORK/c/losses.csv"; then
    echo "FAIL: the profile changed nothing"
    exit 1
fi
for bad in compat=ns-2.1 rng=LCG; do
    rc=0
    "$TCPCHAOS" run "$S" -q -o "$WORK/d" --set "$bad" 2>"$WORK/err" || rc=$?
    [ "$rc" -eq 2 ] || { echo "FAIL: --set $bad exit $rc"; exit 1; }
    grep -q "paper-2tcp.cfg.*: ${bad%%=*}: unknown" "$WORK/err" ||
        { echo "FAIL: message: $(cat "$WORK/err")"; exit 1; }
    [ ! -e "$WORK/d" ] || { echo "FAIL: partial output"; exit 1; }
done
echo PASS
