#!/usr/bin/env bash
# tests/ns2/differential.sh: tcpchaos against the real ns-2.35 (`ns`), event for event.
# For each case: `tcpchaos export-ns2` writes the scenario as an ns-2 script, `ns` runs it,
# `tcpchaos import-ns2` reads its trace back; `tcpchaos run` runs the same scenario. The two
# loss-event streams must be identical (every drop: time to the microsecond ns-2 prints, flow,
# seqno) and so must each flow's packets sent, retransmissions and timeouts (ns-2's ndatapack_,
# nrexmitpack_, nrexmit_). Needs `ns` on PATH.
set -u
BIN=${TCPCHAOS:?TCPCHAOS must point to the tcpchaos binary}
SRC=${TCPCHAOS_SRC:-$(pwd)}
cd "$SRC" || exit 1
if ! command -v ns > /dev/null; then
  echo "SKIP: differential.sh: ns (ns-2.35) is not on PATH: cannot compare"
  exit 77 # ctest's SKIP_RETURN_CODE (CMakeLists.txt): reported as skipped
fi
T=$(mktemp -d "${TMPDIR:-/tmp}/tcpchaos-ns2diff.XXXXXX")
trap 'rm -rf "$T"' EXIT
N=0 FAILS=0

# case NAME SCENARIO [KEY=VALUE]...
case_() {
  local name=$1 sc=$2; shift 2
  local sets=() kv
  for kv in "$@"; do sets+=(--set "$kv"); done
  N=$((N + 1))
  local d="$T/c$N" why=""
  mkdir -p "$d"
  if ! "$BIN" export-ns2 "$sc" "${sets[@]}" -o "$d/x.tcl" > /dev/null 2> "$d/err"; then
    why="export-ns2 failed: $(head -c 200 "$d/err")"
  elif ! (cd "$d" && ns x.tcl > ns.out 2>&1); then
    why="ns failed: $(tail -c 200 "$d/ns.out")"
  elif ! "$BIN" import-ns2 "$d/x.tr" --scenario "$sc" "${sets[@]}" -o "$d/ns2" > /dev/null 2> "$d/err"; then
    why="import-ns2 failed: $(head -c 200 "$d/err")"
  elif ! "$BIN" run "$sc" "${sets[@]}" -q -o "$d/sim" 2> "$d/err"; then
    why="run failed: $(head -c 200 "$d/err")"
  else
    why=$(python3 - "$d/sim" "$d/ns2" "$d/x.tr" <<'PY'
import csv, json, math, sys
from decimal import Decimal
a, b, tr = sys.argv[1], sys.argv[2], sys.argv[3]
def us(t):
    # ns-2 prints drop times as floor(t * 1e6 + 0.5) / 1e6 (BaseTrace::round)
    return math.floor(Decimal(t) * 1000000 + Decimal("0.5"))
def losses(d):
    rows = list(csv.reader(open(d + "/losses.csv")))[1:]
    return [(us(r[0]), int(r[1]), int(r[2])) for r in rows]
la, lb = losses(a), losses(b)
# the data-packet drop lines of the raw ns-2 trace, independently of import-ns2
raw = []
for line in open(tr):
    f = line.split()
    if len(f) == 12 and f[0] == "d" and f[4] == "tcp":
        raw.append((us(f[1]), int(f[7]), int(f[10])))
out = []
if la != raw:
    out.append("simulation vs the raw ns-2 trace's data drops: %d vs %d, differ" % (len(la), len(raw)))
elif la != lb:
    out.append("simulation = the raw ns-2 trace's %d data drops, but import-ns2 gives %d" % (len(raw), len(lb)))
if la != lb:
    i = next((k for k in range(min(len(la), len(lb))) if la[k] != lb[k]), min(len(la), len(lb)))
    fa = la[i] if i < len(la) else None
    fb = lb[i] if i < len(lb) else None
    out.append("losses: %d (tcpchaos) vs %d (ns-2), first difference #%d: %s vs %s" % (
        len(la), len(lb), i + 1,
        fa and "t=%.6f flow %d seq %d" % (fa[0] / 1e6, fa[1], fa[2]),
        fb and "t=%.6f flow %d seq %d" % (fb[0] / 1e6, fb[1], fb[2])))
sa, sb = json.load(open(a + "/summary.json")), json.load(open(b + "/summary.json"))
for fa, fb in zip(sa["flows"], sb["flows"]):
    for k in ("packets_sent", "retransmits", "timeouts"):
        if fb.get(k) is not None and fa[k] != fb[k]:
            out.append("flow %d %s: %s vs %s" % (fa["flow"], k, fa[k], fb[k]))
print("; ".join(out))
PY
)
  fi
  local nl=$(( $(wc -l < "$d/sim/losses.csv" 2>/dev/null || echo 1) - 1 ))
  if [ -z "$why" ]; then
    printf 'ok    %-44s %6d losses identical\n' "$name" "$nl"
  else
    printf 'FAIL  %-44s %s\n' "$name" "$why"
    FAILS=$((FAILS + 1))
  fi
}

P=scenarios/paper-3tcp.cfg
case_ "paper-3tcp 2000 s"                 $P duration=2000
case_ "paper-2tcp 2000 s"                 scenarios/paper-2tcp.cfg duration=2000
case_ "single-loss"                       scenarios/single-loss.cfg
case_ "single-loss precisionReduce_"      scenarios/single-loss.cfg tcp.precisionReduce_=true
case_ "single-noloss"                     scenarios/single-noloss.cfg
case_ "test-ca"                           scenarios/test-ca.cfg
case_ "test-slowstart"                    scenarios/test-slowstart.cfg
case_ "paper-3tcp limit 10"               $P duration=500 links.r0-r1.limit=10
case_ "paper-3tcp limit 2"                $P duration=500 links.r0-r1.limit=2
case_ "paper-3tcp seed 5"                 $P duration=500 seed=5
case_ "paper-3tcp same start times"       $P duration=500 flows.tcp2.start=0 flows.tcp3.start=0
case_ "paper-3tcp zero-delay r1-d1"       $P duration=500 links.r1-d1.delay=0
case_ "paper-3tcp bugFix_ false"          $P duration=500 tcp.bugFix_=false
case_ "paper-3tcp maxburst_ 2"            $P duration=500 tcp.maxburst_=2
case_ "paper-3tcp tcpTick_ 0.1"           $P duration=500 tcp.tcpTick_=0.1
case_ "paper-3tcp windowInitOption_ 2"    $P duration=500 tcp.windowInitOption_=2
case_ "paper-3tcp max_ssthresh_ 20"       $P duration=500 tcp.max_ssthresh_=20
case_ "paper-3tcp flow stopped at 300 s"  $P duration=500 flows.tcp1.stop=300
case_ "paper-3tcp timerfix_ false"        $P duration=1000 tcp.timerfix_=false
case_ "paper-3tcp srtt_init_ 1, rttvar_init_ 3" $P duration=1000 tcp.srtt_init_=1 tcp.rttvar_init_=3
case_ "paper-3tcp syn_ false"             $P duration=500 tcp.syn_=false
case_ "paper-3tcp ACK path congested"     $P duration=500 links.r0-r1.reverse_limit=3 links.r0-r1.reverse_rate=100kb
case_ "test-many (10 flows, 2 bottlenecks)"  scenarios/test-many.cfg
case_ "test-twoway (data and ACKs share queues)" scenarios/test-twoway.cfg
case_ "test-star (equal-time ties)"       scenarios/test-star.cfg
case_ "test-star, zero-delay access links" scenarios/test-star.cfg links.r-d.delay=0 links.s1-r.delay=0 links.s2-r.delay=0
# random topologies (a fuzzing run against ns; these are the ones that differed, and rnd8
# whose drops include exact half-microsecond times)
for i in 6 7 8 33 38; do
  case_ "test-rnd$i (random topology)" scenarios/test-rnd$i.cfg
done
case_ "test-w219 (non-integral ns packet times)" scenarios/test-w219.cfg
case_ "test-noack (only ACK drops)"       scenarios/test-noack.cfg
case_ "test-noack, FTP stopped at 1 s"    scenarios/test-noack.cfg flows.tcp1.stop=1
# other senders (issue 11): Agent/TCP (Tahoe) and Agent/TCP/Newreno, alone, mixed, with their
# parameters away from ns-2's defaults
case_ "paper-3tcp all Newreno 1000 s"     $P duration=1000 tcp.type=Newreno
case_ "paper-3tcp all Tahoe 1000 s"       $P duration=1000 tcp.type=Tahoe
case_ "paper-3tcp Tahoe+Newreno+Reno"     $P duration=1000 flows.tcp1.type=Tahoe flows.tcp2.type=Newreno
case_ "single-loss Newreno"               scenarios/single-loss.cfg tcp.type=Newreno
case_ "single-loss Tahoe"                 scenarios/single-loss.cfg tcp.type=Tahoe
case_ "paper-3tcp Newreno no deflation"   $P duration=500 tcp.type=Newreno tcp.partial_window_deflation_=false
case_ "paper-3tcp Newreno newreno_changes1_ 0" $P duration=500 tcp.type=Newreno tcp.newreno_changes1_=false
case_ "paper-3tcp Newreno exitFastRetrans_ false" $P duration=500 tcp.type=Newreno tcp.exitFastRetrans_=false
case_ "paper-3tcp Newreno exit_recovery_fix_" $P duration=500 tcp.type=Newreno tcp.exit_recovery_fix_=true links.r0-r1.limit=10
case_ "paper-3tcp Tahoe bugFix_ false"    $P duration=500 tcp.type=Tahoe tcp.bugFix_=false
case_ "test-many Newreno (10 flows)"      scenarios/test-many.cfg tcp.type=Newreno
case_ "test-rnd33 Tahoe (random topology)" scenarios/test-rnd33.cfg tcp.type=Tahoe
# Queue/RED (issue 11): on the bottleneck with several flows, ns-2.35's defaults (gentle_,
# bytes, automatic thresholds and q_weight_), gentle_ off, in packets, classic 1993 settings,
# without wait_, other senders over it, a random topology with RED on every direction
R=links.r0-r1.queue=RED
case_ "paper-3tcp RED defaults 2000 s"    $P duration=2000 $R
case_ "paper-3tcp RED gentle_ false"      $P duration=1000 $R links.r0-r1.red.gentle_=false
case_ "paper-3tcp RED in packets"         $P duration=1000 $R links.r0-r1.red.queue_in_bytes_=false links.r0-r1.red.bytes_=false
case_ "paper-3tcp RED 5/15/0.002, no gentle" $P duration=1000 $R links.r0-r1.red.queue_in_bytes_=false links.r0-r1.red.bytes_=false links.r0-r1.red.thresh_=5 links.r0-r1.red.maxthresh_=15 links.r0-r1.red.q_weight_=0.002 links.r0-r1.red.gentle_=false links.r0-r1.red.use_mark_p_=false
case_ "paper-3tcp RED wait_ false, q_weight_ 0" $P duration=1000 $R links.r0-r1.red.wait_=false links.r0-r1.red.q_weight_=0 links.r0-r1.red.linterm_=3
case_ "paper-3tcp RED limit 20, seed 7"   $P duration=1000 $R seed=7 links.r0-r1.red.q_weight_=-2 links.r0-r1.limit=20
case_ "paper-3tcp RED Tahoe+Newreno+Reno" $P duration=1000 $R flows.tcp1.type=Tahoe flows.tcp2.type=Newreno
case_ "paper-3tcp RED, flow stopped (idle)" $P duration=600 $R flows.tcp1.stop=200 flows.tcp2.stop=200 flows.tcp3.stop=300 flows.tcp3.start=250
case_ "test-red-rnd (RED everywhere)"     scenarios/test-red-rnd.cfg
case_ "test-red-rnd seed 3, 300 s"        scenarios/test-red-rnd.cfg seed=3 duration=300
case_ "test-many RED on both bottlenecks" scenarios/test-many.cfg links.r0-r1.queue=RED links.r1-r2.queue=RED
# Agent/TCPSink/DelAck (issue 11): every flow, one flow among TCPSinks, under other senders,
# its parameters off their defaults, over RED, many flows, two-way traffic, a random topology
case_ "paper-3tcp all DelAck 1000 s"      $P duration=1000 sink.type=DelAck
case_ "single-loss DelAck"                scenarios/single-loss.cfg sink.type=DelAck
case_ "paper-3tcp DelAck+TCPSink, Newreno" $P duration=1000 flows.tcp1.sink.type=DelAck flows.tcp2.type=Newreno
case_ "paper-3tcp DelAck 200 ms, no RFC2581, Newreno" $P duration=1000 sink.type=DelAck tcp.type=Newreno sink.interval_=0.2 sink.RFC2581_immediate_ack_=false
case_ "paper-3tcp DelAck SYN delayed, Tahoe" $P duration=500 sink.type=DelAck sink.SYN_immediate_ack_=false tcp.type=Tahoe
case_ "paper-3tcp DelAck over RED"        $P duration=1000 sink.type=DelAck $R
case_ "test-many DelAck (10 flows)"       scenarios/test-many.cfg sink.type=DelAck
case_ "test-twoway DelAck"                scenarios/test-twoway.cfg sink.type=DelAck
case_ "test-rnd33 DelAck (random topology)" scenarios/test-rnd33.cfg sink.type=DelAck
# groups (issue 9) carry the discipline and the sink class: the export's Tcl loops over 30 links
# and flows, RED on the bottleneck, DelAck sinks, one member's sender changed by name
case_ "dumbbell-30 groups, RED bottleneck, DelAck, f7 Newreno" scenarios/dumbbell-30.cfg duration=60 links.r1-r2.queue=RED sink.type=DelAck flows.f7.type=Newreno
# Agent/TCP/Sack1 with Agent/TCPSink/Sack1 (issue 11): single flow, every flow, mixed with
# Reno and Newreno, with a plain TCPSink (no SACK blocks: ns-2's Sack1 then never fast
# retransmits), partial_ack_, fewer SACK blocks, the Sack1/DelAck sink, over RED, many flows,
# two-way traffic, a random topology
S="tcp.type=Sack1 sink.type=Sack1"
case_ "single-loss Sack1"                 scenarios/single-loss.cfg $S
case_ "single-loss Sack1, plain TCPSink"  scenarios/single-loss.cfg tcp.type=Sack1
case_ "paper-3tcp all Sack1 1000 s"       $P duration=1000 $S
case_ "paper-3tcp Sack1+Newreno+Reno"     $P duration=1000 flows.tcp1.type=Sack1 flows.tcp1.sink.type=Sack1 flows.tcp2.type=Newreno
case_ "paper-3tcp Sack1, plain TCPSinks"  $P duration=500 tcp.type=Sack1
case_ "paper-3tcp Sack1 partial_ack_"     $P duration=1000 $S tcp.partial_ack_=true
case_ "paper-3tcp Sack1 maxSackBlocks_ 1" $P duration=1000 $S sink.maxSackBlocks_=1
case_ "paper-3tcp Sack1 limit 10, bugFix_ false" $P duration=500 $S links.r0-r1.limit=10 tcp.bugFix_=false
case_ "paper-3tcp Sack1, Sack1/DelAck sinks" $P duration=1000 tcp.type=Sack1 sink.type=Sack1/DelAck
case_ "paper-3tcp Sack1 over RED"         $P duration=1000 $S $R
case_ "test-many Sack1 (10 flows)"        scenarios/test-many.cfg $S
case_ "test-twoway Sack1"                 scenarios/test-twoway.cfg $S
case_ "test-rnd33 Sack1 (random topology)" scenarios/test-rnd33.cfg $S
case_ "test-red-rnd Sack1 (RED everywhere)" scenarios/test-red-rnd.cfg $S
case_ "paper-3tcp Sack1 senders, DelAck sinks" $P duration=500 tcp.type=Sack1 sink.type=DelAck

# Full queue traces: `tcpchaos run --ns2-trace` against ns-2's own `$ns trace-all` of the same
# script (`export-ns2 --trace-all`), byte for byte: every + - r d event, in order, with ns-2's
# time format, node.port addresses, flags (e.g. "---A---" on a congestion action), uids.
trace_case_() {
  local name=$1 sc=$2; shift 2
  local sets=() kv
  for kv in "$@"; do sets+=(--set "$kv"); done
  N=$((N + 1))
  local d="$T/t$N" why=""
  mkdir -p "$d"
  "$BIN" export-ns2 "$sc" "${sets[@]}" --trace-all "$d/all.tr" -o "$d/x.tcl" > /dev/null 2>&1 &&
    (cd "$d" && ns x.tcl > /dev/null 2>&1) &&
    "$BIN" run "$sc" "${sets[@]}" -q -o "$d/sim" --ns2-trace "$d/s.tr" 2>/dev/null || why="pipeline failed"
  if [ -z "$why" ] && ! cmp -s "$d/s.tr" "$d/all.tr"; then
    why="$(wc -l < "$d/s.tr") vs $(wc -l < "$d/all.tr") lines; first difference: $(diff "$d/s.tr" "$d/all.tr" | head -4 | tr '\n' ' ')"
  fi
  if [ -z "$why" ]; then
    printf 'ok    %-44s %6d trace lines byte-identical\n' "$name" "$(wc -l < "$d/s.tr")"
  else
    printf 'FAIL  %-44s %s\n' "$name" "$why"
    FAILS=$((FAILS + 1))
  fi
}
trace_case_ "full trace: paper-3tcp 30 s" $P duration=30
trace_case_ "full trace: paper-3tcp ACK path congested" $P duration=30 links.r0-r1.reverse_limit=3 links.r0-r1.reverse_rate=100kb
trace_case_ "full trace: test-star 30 s (ties)" scenarios/test-star.cfg duration=30
trace_case_ "full trace: test-twoway 30 s (zero-delay link)" scenarios/test-twoway.cfg duration=30
trace_case_ "full trace: test-line3 (queued vs fresh delivery)" scenarios/test-line3.cfg
trace_case_ "full trace: test-rnd6 (queued vs fresh delivery)" scenarios/test-rnd6.cfg duration=5
trace_case_ "full trace: test-rnd33 (no zero delay)" scenarios/test-rnd33.cfg duration=5
trace_case_ "full trace: test-w219 (1-ns rounding order)" scenarios/test-w219.cfg duration=0.6
trace_case_ "full trace: paper-3tcp Newreno 60 s" $P duration=60 tcp.type=Newreno links.r0-r1.limit=10
trace_case_ "full trace: paper-3tcp Tahoe 60 s" $P duration=60 tcp.type=Tahoe links.r0-r1.limit=10
trace_case_ "full trace: paper-3tcp RED 60 s" $P duration=60 $R links.r0-r1.limit=30
trace_case_ "full trace: test-red-rnd 40 s" scenarios/test-red-rnd.cfg duration=40
trace_case_ "full trace: paper-3tcp Sack1 60 s (SACK-sized ACKs)" $P duration=60 $S links.r0-r1.limit=10
trace_case_ "full trace: paper-3tcp Sack1/DelAck, RED, partial_ack_" $P duration=60 tcp.type=Sack1 sink.type=Sack1/DelAck $R links.r0-r1.limit=30 tcp.partial_ack_=true
trace_case_ "full trace: paper-3tcp DelAck 60 s" $P duration=60 sink.type=DelAck links.r0-r1.limit=10 flows.tcp3.sink.interval_=0.05

# The two engines' summary.json must mean the same thing by the same field: on the first case
# (identical loss streams) every per-flow statistic both engines report must agree.
N=$((N + 1))
why=$(python3 - "$T/c1/sim/summary.json" "$T/c1/ns2/summary.json" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
out = []
for fa, fb in zip(a["flows"], b["flows"]):
    for k, va in fa.items():
        vb = fb.get(k)
        if vb is None or k == "name":
            continue
        # throughput: the run counts the sink's in-order packets, ns-2 only gives the sender's
        # ack_ (up to a window behind): agree to 0.1 %
        tol = 1e-3 if k.startswith("throughput") else 1e-9
        same = abs(va - vb) <= tol * max(1e-9, abs(va)) if isinstance(va, float) else va == vb
        if not same:
            out.append("flow %d %s: %r (run) vs %r (import-ns2)" % (fa["flow"], k, va, vb))
for k in ("losses", "winner", "timing"):
    if (k in a) != (k in b):
        out.append("key %r only in the %s summary" % (k, "run's" if k in a else "import's"))
print("; ".join(out))
PY
)
if [ -z "$why" ]; then
  printf 'ok    %-44s\n' "summary.json fields agree across engines"
else
  printf 'FAIL  %-44s %s\n' "summary.json fields agree across engines" "$why"
  FAILS=$((FAILS + 1))
fi

echo "differential.sh: $N cases, $FAILS failure(s)"
[ $FAILS -eq 0 ]
