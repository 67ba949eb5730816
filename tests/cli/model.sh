#!/usr/bin/env bash
# model.sh: `tcpchaos model` end to end: the run directory (same files as `tcpchaos run`),
# byte-identical outputs for the same scenario, the model switches through --set and the
# scenario's `model` group, and refusals (a scenario outside the model's class, bad keys).
. "$(dirname "$0")/../lib.bash"
tl_tmpdir work model
untimed() { grep -v -e wall_seconds -e events_per_second "$1"; }

for mode in every 1; do
    "$TCPCHAOS" model scenarios/paper-3tcp.cfg --duration 3000 --cwnd $mode -o "$work/a" -q
    "$TCPCHAOS" model scenarios/paper-3tcp.cfg --duration 3000 --cwnd $mode -o "$work/b" -q
    for f in losses.csv cwnd.csv model.json; do
        check "$f identical (--cwnd $mode)" cmp -s "$work/a/$f" "$work/b/$f"
    done
    check "summary.json identical but for timing (--cwnd $mode)" \
        cmp -s <(untimed "$work/a/summary.json") <(untimed "$work/b/summary.json")
done
check "engine is model" grep -q '"engine": "model"' "$work/a/summary.json"
check "losses.csv header" grep -qx 'time,flow,seqno,node,link,w1,w2,w3' <(head -1 "$work/a/losses.csv")
check "losses on the bottleneck" grep -q ',r0,r0-r1,' "$work/a/losses.csv"
check "cwnd grid header" grep -qx 'time,w1,w2,w3' <(head -1 "$work/a/cwnd.csv")
check "many losses" test "$(wc -l <"$work/a/losses.csv")" -gt 500

"$TCPCHAOS" model scenarios/paper-2tcp.cfg --duration 500 -o "$work/c" -q \
    --set model.winner=tcp2,tcp1 --set model.preset=paper
check "explicit order in model.json" grep -q '"winner": "tcp2,tcp1"' "$work/c/model.json"
check "preset paper" grep -q '"rtt": "paper"' "$work/c/model.json"

sed 's/^duration = 20000.0;/duration = 500.0;\nmodel = { winner = "largest-delay"; overflow = 2; };/' \
    scenarios/paper-3tcp.cfg >"$work/g.cfg"
"$TCPCHAOS" model "$work/g.cfg" -o "$work/g" -q
check "model group in the scenario" grep -q '"winner": "largest-delay"' "$work/g/model.json"
check "model group overflow" grep -q '"overflow": 2' "$work/g/model.json"
check "packet level ignores the model group" "$TCPCHAOS" run "$work/g.cfg" -o "$work/gp" -q

"$TCPCHAOS" model scenarios/paper-3tcp.cfg --set model.bogus=1 -o "$work/x" 2>"$work/err"
check "unknown model key: exit 2" test $? -eq 2
check "unknown model key: message" grep -q 'model.bogus: unknown key' "$work/err"
"$TCPCHAOS" model scenarios/paper-3tcp.cfg --set model.winner=tcp1,tcp1,tcp2 -o "$work/x" 2>"$work/err"
check "bad order: exit 2" test $? -eq 2
# a bad value from --set names the file and no line (it said "paper-3tcp.cfg:0:"); from the
# file, the file and its line
check "bad value from --set: file, no line" grep -q '^tcpchaos model: scenarios/paper-3tcp.cfg: model.winner: expected' "$work/err"
sed 's/^duration = 20000.0;/duration = 500.0;\nmodel = { winner = "sideways"; };/' \
    scenarios/paper-3tcp.cfg >"$work/w.cfg"
wl=$(grep -n 'winner = "sideways"' "$work/w.cfg" | cut -d: -f1)
"$TCPCHAOS" model "$work/w.cfg" -o "$work/x" 2>"$work/err"
check "bad value in the file: exit 2" test $? -eq 2
check "bad value in the file: file and line" grep -qF "$work/w.cfg:$wl: model.winner: expected" "$work/err"
check "no output dir on error" test ! -e "$work/x"

cat >"$work/apart.cfg" <<'CFG'
name = "apart"; duration = 10.0;
links = ( { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
          { from = "c"; to = "d"; rate = "1Mb"; delay = "10ms"; limit = 20; } );
flows = ( { name = "f1"; from = "a"; to = "b"; start = 0.0; },
          { name = "f2"; from = "c"; to = "d"; start = 0.0; } );
CFG
"$TCPCHAOS" model "$work/apart.cfg" -o "$work/y" 2>"$work/err"
check "outside the class: exit 2" test $? -eq 2
check "outside the class: says why" grep -q "outside the model's class.*share no link" "$work/err"
"$TCPCHAOS" model scenarios/paper-3tcp.cfg --set flows.tcp2.type=Newreno -o "$work/z" 2>"$work/err"
check "non-Reno sender: exit 2" test $? -eq 2
check "non-Reno sender: says why" grep -q "outside the model's class.*tcp2 is Agent/TCP/Newreno" "$work/err"
check "non-Reno sender: no output" test ! -e "$work/z"
"$TCPCHAOS" model scenarios/paper-3tcp.cfg --set links.r0-r1.queue=RED -o "$work/z" 2>"$work/err"
check "RED queue: exit 2" test $? -eq 2
check "RED queue: says why" grep -q "outside the model's class (drop-tail queues): link r0-r1 (forward) is Queue/RED" "$work/err"
check "RED queue: no output" test ! -e "$work/z"
"$TCPCHAOS" model scenarios/paper-3tcp.cfg --set flows.tcp2.sink.type=DelAck -o "$work/z" 2>"$work/err"
check "DelAck sink: exit 2" test $? -eq 2
check "DelAck sink: says why" grep -q "outside the model's class (TCPSink receivers): flow tcp2's sink is Agent/TCPSink/DelAck" "$work/err"
check "DelAck sink: no output" test ! -e "$work/z"
"$TCPCHAOS" model scenarios/paper-3tcp.cfg --set flows.tcp3.type=Sack1 -o "$work/z" 2>"$work/err"
check "Sack1 sender: exit 2" test $? -eq 2
check "Sack1 sender: says why" grep -q "outside the model's class (Reno senders): flow tcp3 is Agent/TCP/Sack1" "$work/err"
check "Sack1 sender: no output" test ! -e "$work/z"
"$TCPCHAOS" model scenarios/paper-3tcp.cfg --set flows.tcp1.sink.type=Sack1 -o "$work/z" 2>"$work/err"
check "SACK sink: exit 2" test $? -eq 2
check "SACK sink: says why" grep -q "outside the model's class (TCPSink receivers): flow tcp1's sink is Agent/TCPSink/Sack1" "$work/err"

tl_done
