# export-ns2 / import-ns2 / compare as a user runs them, without ns-2: refusals, bad input
# (file:line: field, exit 2, no output directory), a plain ns-2 trace, determinism of compare.
set -euo pipefail
: "${TCPCHAOS:?}" "${TCPCHAOS_SRC:?}"
W=$(mktemp -d "${TMPDIR:-/tmp}/tcpchaos-ns2io.XXXXXX")
trap 'rm -rf "$W"' EXIT
S="$TCPCHAOS_SRC/scenarios"
bad=0
check() { if ! eval "$2"; then echo "FAIL: $1"; bad=1; else echo "ok: $1"; fi; }

# export: refuses an explicit boot_time_, naming it; exit 2; no file
set +e
"$TCPCHAOS" export-ns2 "$S/paper-3tcp.cfg" --set flows.tcp2.tcp.boot_time_=0.001 -o "$W/x.tcl" 2>"$W/err"
rc=$?
set -e
check "export refuses boot_time_ (exit 2)" '[ $rc -eq 2 ]'
check "export names the feature and flow" 'grep -q "boot_time_" "$W/err" && grep -q tcp2 "$W/err"'
check "no script left behind" '[ ! -e "$W/x.tcl" ]'
"$TCPCHAOS" export-ns2 "$S/paper-3tcp.cfg" -o "$W/p3.tcl"
check "default trace name" 'grep -q "open {$W/p3.tr} w" "$W/p3.tcl"'
check "same input, same script" '"$TCPCHAOS" export-ns2 "$S/paper-3tcp.cfg" -o "$W/p3b.tcl" --trace "$W/p3.tr" && cmp -s "$W/p3.tcl" "$W/p3b.tcl"'

# import: a malformed line -> file:line: field, exit 2, no run directory
printf '+ 0.5 0 1 tcp 552 ------- 1 0.0 2.0 7 10\nd 0.9 0 1 tcp 552 ------- 1 0.0 2.0 7 zz\n' >"$W/bad.tr"
set +e
"$TCPCHAOS" import-ns2 "$W/bad.tr" -o "$W/bad" 2>"$W/err"
rc=$?
set -e
check "import bad input exit 2" '[ $rc -eq 2 ]'
check "import message has file:line: field" 'grep -q "bad.tr:2: uid" "$W/err"'
check "import leaves no directory" '[ ! -e "$W/bad" ] && ! ls "$W" | grep -q "bad\.tmp"'

# import: a plain ns-2 trace (queue lines and cwnd_ traces only)
cat >"$W/plain.tr" <<'TR'
0.00000  0  0  2  0  cwnd_ 1.000 
+ 0.1 0 1 tcp 552 ------- 1 0.0 2.0 1 1
- 0.1 0 1 tcp 552 ------- 1 0.0 2.0 1 1
0.60000  0  0  2  0  cwnd_ 12.000
+ 0.7 0 1 tcp 552 ------- 1 0.0 2.0 30 40
d 0.7 0 1 tcp 552 ------- 1 0.0 2.0 30 40
TR
"$TCPCHAOS" import-ns2 "$W/plain.tr" -o "$W/plain" 2>/dev/null
check "plain trace: losses.csv row" '[ "$(sed -n 2p "$W/plain/losses.csv")" = "0.700000000,1,30,0,0-1,12" ]'
check "plain trace: cwnd.csv" '[ "$(grep -c . "$W/plain/cwnd.csv")" = 3 ]'
check "plain trace: summary complete, unknowns null" \
    'grep -q "\"complete\": true" "$W/plain/summary.json" && grep -q "\"timeouts\": null" "$W/plain/summary.json"'

# compare: a run against itself has no differing event; output is byte-identical run to run
"$TCPCHAOS" compare "$W/plain" "$W/plain" >"$W/c1"
check "compare self: none differ" 'grep -q "first differing loss event: none" "$W/c1"'
"$TCPCHAOS" compare "$W/plain" "$W/plain" --json >"$W/j1"
"$TCPCHAOS" compare "$W/plain" "$W/plain" --json >"$W/j2"
check "compare --json deterministic" 'cmp -s "$W/j1" "$W/j2" && grep -q "\"index\": null" "$W/j1"'
set +e
"$TCPCHAOS" compare "$W/plain" "$W/nothing" 2>"$W/err"
rc=$?
set -e
check "compare missing dir exit 2 with path" '[ $rc -eq 2 ] && grep -q "nothing/losses.csv" "$W/err"'
[ $bad -eq 0 ] && echo PASS || exit 1
