#!/usr/bin/env bash
# tests/cli/many_flows.sh: the chaos experiments on more than 64 flows (their windows are sized
# from the scenario, issue 9): a 70-flow dumbbell through butterfly (its reference is the loss
# stream of `tcpchaos run`, --flows picks flows above 64, a zero perturbation changes nothing),
# lyapunov (measured; its K1 analysed over 70 letters: null from 9,453 losses, too few for 70
# flows, a number from 800 s; tests/cli/analyze_letters.sh has the known answers) and basin.
. "$(dirname "$0")/../lib.bash"
tl_tmpdir work many-flows
cat >"$work/m70.cfg" <<'CFG'
name = "m70";
duration = 60.0;
links = (
  { from = "r1"; to = "r2"; rate = "10Mb"; delay = "10ms"; limit = 60; },
  { count = 70; from = "s#"; to = "r1"; rate = "100Mb"; delay = ["1ms", "40ms"]; },
  { count = 70; from = "r2"; to = "d#"; rate = "100Mb"; delay = "1ms"; }
);
tcp = { packetSize_ = 1000; window_ = 100; };
flows = ( { count = 70; name = "f#"; from = "s#"; to = "d#"; start = ["0s", "3s"]; } );
CFG
bf() { "$TCPCHAOS" butterfly "$work/m70.cfg" --at 20 --until 40 --no-render -q "$@"; }

bf -o "$work/bf" 2>"$work/err"
check "butterfly on 70 flows: exit 0" test $? -eq 0
"$TCPCHAOS" run "$work/m70.cfg" --duration 40 -q -o "$work/run"
check "its reference is tcpchaos run's loss stream" cmp -s "$work/bf/losses_ref.csv" "$work/run/losses.csv"
check "... of many losses" test "$(wc -l <"$work/run/losses.csv")" -gt 1000
check "trajectories: 70 windows of each twin" test "$(head -1 "$work/bf/trajectories.csv" | tr , '\n' | grep -c '^w[0-9]*_')" -eq 140
check "every flow perturbed by default" has "$work/bf/butterfly.json" '"perturbed_flows":\[1,2,3,[0-9,]*,69,70\]'
check "the perturbation changes the losses" has "$work/bf/butterfly.json" '"first_differing_loss":{"index":'

bf -o "$work/bf2" --flows 3,70
check "--flows 3,70" has "$work/bf2/butterfly.json" '"perturbed_flows":\[3,70\]'
bf -o "$work/bf0" --delta 0 --flows 70
check "--delta 0: the twin is the reference" cmp -s "$work/bf0/losses_twin.csv" "$work/bf0/losses_ref.csv"
check "... no differing loss" has "$work/bf0/butterfly.json" '"first_differing_loss":null'
bf -o "$work/bf71" --flows 71 2>"$work/err"
check "--flows 71 of 70: exit 2" test $? -eq 2
check "... named" grep -q -- "--flows: expected an integer in \[1, 70\], got '71'" "$work/err"

"$TCPCHAOS" lyapunov "$work/m70.cfg" --bases 3 --skip 10 --spacing 10 --horizon 20 --workers 2 \
    --no-render -q -o "$work/ly"
check "lyapunov on 70 flows: exit 0" test $? -eq 0
check "three base points measured" has "$work/ly/lyapunov.json" '"done":3,"converged_to_reference":0,"measured":3'
check "lambda a number, K1 analysed (null: too few losses)" python3 -c "
import json,sys; d=json.load(open(sys.argv[1]))
assert isinstance(d['lambda']['mean'], float) and d['K1']['K1'] is None, d['K1']
assert d['K1']['symbols'] > 9000, d['K1']" "$work/ly/lyapunov.json"

# long enough for K1 over 70 letters (20 losses per pair of flows): lyapunov's K1 is a number
sed 's/duration = 60.0/duration = 800.0/' "$work/m70.cfg" >"$work/m70l.cfg"
"$TCPCHAOS" lyapunov "$work/m70l.cfg" --bases 2 --skip 10 --spacing 10 --horizon 10 --workers 2 \
    --no-render -q -o "$work/lyl"
check "lyapunov on 70 flows, 800 s: K1 measured (3.92 +- 0.003 over 152,266 losses)" python3 -c "
import json,sys; k=json.load(open(sys.argv[1]))['K1']
assert k['symbols'] > 150000 and abs(k['K1'] - 3.92) < 0.02 and 0 < k['se'] < 0.01, k" "$work/lyl/lyapunov.json"

"$TCPCHAOS" basin "$work/m70.cfg" --at 20 --samples 4 --radius 0.5 --workers 2 --no-render -q \
    -o "$work/ba"
check "basin --samples on 70 flows: exit 0" test $? -eq 0
check "basin.csv: 70 perturbation columns, 4 rows" test "$(head -1 "$work/ba/basin.csv" | tr , '\n' | grep -c '^dw')" -eq 70 -a "$(wc -l <"$work/ba/basin.csv")" -eq 5
tl_done
