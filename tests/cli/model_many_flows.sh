#!/usr/bin/env bash
# tests/cli/model_many_flows.sh: the fluid+phase model beyond 64 flows (issue 9: no fixed flow
# cap; its arrays are sized from the scenario). dumbbell-300 (one shared 100 Mb/s bottleneck)
# for 20 s through `tcpchaos model`: it runs, loses packets, keeps the bottleneck as busy as the
# packet level does (total throughput within 3% of `tcpchaos run`'s; measured 0.6%), delivers
# no more than the line carries, and repeats byte for byte. A 70-flow network with an explicit
# winner order of every flow (model.json names it: longer than the old 256-byte buffer), an
# incomplete order (exit 2), the model as a chaos engine (butterfly --model: model_copy), and a scenario beyond
# the memory limit (exit 2 naming the field, before anything is allocated).
. "$(dirname "$0")/../lib.bash"
tl_tmpdir work model-many
D300=$SRC/scenarios/dumbbell-300.cfg

"$TCPCHAOS" model "$D300" --duration 20 -q -o "$work/m1"
check "model on 300 flows: exit 0" test $? -eq 0
"$TCPCHAOS" model "$D300" --duration 20 -q -o "$work/m2"
check "... the same losses.csv twice" cmp -s "$work/m1/losses.csv" "$work/m2/losses.csv"
check "... the same model.json twice" cmp -s "$work/m1/model.json" "$work/m2/model.json"
"$TCPCHAOS" run "$D300" --duration 20 -q -o "$work/p"
check "packet level on the same: exit 0" test $? -eq 0
check "losses, throughput against the line and the packet level" /usr/bin/python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
m, p = (json.load(open(f"{w}/{d}/summary.json")) for d in ("m1", "p"))
mj = json.load(open(f"{w}/m1/model.json"))
assert len(m["flows"]) == 300 and len(mj["flows"]) == 300, len(m["flows"])
assert sorted(f["rank"] for f in mj["flows"]) == list(range(1, 301)), "ranks not a permutation"
rows = sum(1 for _ in open(f"{w}/m1/losses.csv")) - 1
assert m["losses"] == rows and rows > 1000, (m["losses"], rows)
assert sum(f["drops"] for f in m["flows"]) == rows
tm, tp = (sum(f["throughput_bps"] for f in s["flows"]) for s in (m, p))
line = 100e6 * 1000 / 1040 # payload bits/s through a 100 Mb/s line of 1040-byte packets
held = (mj["B"] + mj["K"]) * 1000 * 8 / 20 # what the buffer and the line hold at the end
assert 0.9 * line < tm <= line + held, (tm, line)
assert abs(tm / tp - 1) < 0.03, f"model {tm:.6g} vs packet level {tp:.6g} b/s"
PY

cat >"$work/m70.cfg" <<'CFG'
name = "m70";
duration = 30.0;
links = (
  { from = "r1"; to = "r2"; rate = "10Mb"; delay = "10ms"; limit = 60; },
  { count = 70; from = "s#"; to = "r1"; rate = "100Mb"; delay = ["1ms", "40ms"]; },
  { count = 70; from = "r2"; to = "d#"; rate = "100Mb"; delay = "1ms"; }
);
tcp = { packetSize_ = 1000; window_ = 100; };
flows = ( { count = 70; name = "flow#"; from = "s#"; to = "d#"; start = ["0s", "3s"]; } );
CFG
# every flow once, last first, by 1-based index ("70,69,...,1": model.* values are kept up to
# 255 bytes by the scenario reader; model.json names them)
order=$(seq 70 -1 1 | paste -sd,)
names=$(for i in $(seq 70 -1 1); do printf 'flow%d,' "$i"; done)
names=${names%,}
"$TCPCHAOS" model "$work/m70.cfg" -q -o "$work/o70" --set "model.winner=$order"
check "70 flows, an explicit order of every flow: exit 0" test $? -eq 0
check "... model.json names that order (${#names} bytes)" has "$work/o70/model.json" "\"winner\":\"$names\""
check "... the last flow ranks first" has "$work/o70/model.json" '"name":"flow70",[^}]*"rank":1}'
check "... the first last" has "$work/o70/model.json" '"name":"flow1",[^}]*"rank":70}'
"$TCPCHAOS" model "$work/m70.cfg" -q -o "$work/o69" --set "model.winner=${order%,*}" 2>"$work/err"
check "an order missing a flow: exit 2" test $? -eq 2
check "... naming model.winner" grep -q "model.winner: expected largest-delay, phase, or every flow once" "$work/err"

"$TCPCHAOS" butterfly "$work/m70.cfg" --model --at 10 --until 20 --no-render -q -o "$work/bf"
check "butterfly --model on 70 flows: exit 0" test $? -eq 0
check "... the perturbation changes the losses" has "$work/bf/butterfly.json" '"first_differing_loss":{"index":'

TCPCHAOS_MEM_LIMIT=2000000 "$TCPCHAOS" model "$D300" -q -o "$work/big" 2>"$work/err"
check "beyond the memory limit: exit 2" test $? -eq 2
check "... naming the field" grep -q "dumbbell-300.cfg:.*flows.*300 flows need about" "$work/err"
check "... and no output" test ! -e "$work/big"
tl_done
