#!/usr/bin/env bash
# names.sh: names the scenario parser allows but gnuplot and JSON could trip on. Flow names
# with ' \ and backquotes (a backquote inside a gnuplot "string" runs a shell command) go
# into the butterfly figure and into a sweep's axis key, and render as they are: the scripts
# quote them (analysis/ana_plot.c ana_gp_str), gnuplot succeeds, nothing is run. A scenario
# name longer than its 63-byte limit is cut at a character boundary, so summary.json carries
# the whole characters that fit and no U+FFFD.
. "$(dirname "$0")/../lib.bash"
tl_tmpdir work names
# the paper's scenario with three awkward flow names (libconfig: "\\" is one backslash)
sed -e 's/name = "tcp1"/name = "it'"'"'s"/' -e 's/name = "tcp2"/name = "back\\\\slash"/' \
    -e 's/name = "tcp3"/name = "q`touch${IFS}INJECTED`q"/' \
    "$SRC/scenarios/paper-3tcp.cfg" >"$work/odd.cfg"
check "scenario accepted" "$TCPCHAOS" export-ns2 "$work/odd.cfg" -o "$work/odd.tcl"

cd "$work" || exit 1
"$TCPCHAOS" butterfly odd.cfg --at 120 --delta 0.01 --until 200 --no-render -q -o bf 2>err
check "butterfly exits 0" test $? -eq 0
gp=bf/butterfly.gp
check "title it's" grep -qF 'title "it'"'"'s"' $gp
check "title back\\slash escaped" grep -qF 'title "back\\slash (perturbed)"' $gp
check "backquotes escaped" grep -qF 'title "q\`touch${IFS}INJECTED\`q"' $gp
check "no bare backquote" bash -c "! grep -F '\`' $gp | grep -qv '\\\\\`'"

cat >sw.cfg <<CFG
scenario = "$work/odd.cfg";
duration = 1000.0;
skip = 20.0;
engines = "packet";
axes = ( { key = "flows.q\`touch\${IFS}INJECTED\`q.start"; values = [ 0.02, 0.3 ]; } );
ensemble = { size = 2; flows = [ "it's" ]; start = [ 0.0, 0.05 ]; };
CFG
"$TCPCHAOS" sweep sw.cfg -o sw -j 2 --no-render -q 2>err
check "sweep exits 0" test $? -eq 0
check "axis key escaped" grep -qF 'set xlabel "flows.q\`touch${IFS}INJECTED\`q.start"' sw/figures/invariants.gp

if command -v gnuplot >/dev/null; then
    (cd bf && gnuplot butterfly.gp) 2>err
    check "gnuplot renders the butterfly" test $? -eq 0 -a -s bf/butterfly.svg
    check "svg shows the names as they are" grep -qF 'back\slash (perturbed)' bf/butterfly.svg
    check "svg shows it's" grep -qE "it('|&apos;|&#39;)s" bf/butterfly.svg
    (cd sw/figures && gnuplot invariants.gp) 2>>err
    check "gnuplot renders the sweep figure" test $? -eq 0 -a -s sw/figures/invariants.svg
    check "nothing was run by gnuplot" test ! -e bf/INJECTED -a ! -e sw/figures/INJECTED -a ! -e INJECTED
else
    echo "note: gnuplot not installed, scripts checked but not rendered"
fi

# 40 two-byte characters (80 bytes) in the name; 31 whole ones fit in 63 bytes
long=$(printf '\xc3\xa9%.0s' $(seq 40))
sed "s/^name = \"paper-3tcp\"/name = \"$long\"/" "$SRC/scenarios/paper-3tcp.cfg" >long.cfg
"$TCPCHAOS" run long.cfg --duration 20 -q -o r 2>err
check "run exits 0" test $? -eq 0
want=$(printf '\xc3\xa9%.0s' $(seq 31))
check "name cut at a character boundary" python3 -c "
import json,sys; n=json.load(open('r/summary.json'))['scenario']['name']
assert n == sys.argv[1] and '\ufffd' not in n, n" "$want"
# and from the file name when the scenario has none
sed '/^name = /d' "$SRC/scenarios/paper-3tcp.cfg" >"$long.x.cfg"
"$TCPCHAOS" run "$long.x.cfg" --duration 20 -q 2>err
check "default run dir named by whole characters" test -s "runs/$want/summary.json"

tl_done names
