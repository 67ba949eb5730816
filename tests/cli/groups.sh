#!/usr/bin/env bash
# tests/cli/groups.sh: flow and link groups (docs/scenarios.md "Groups") and losses.csv's two
# layouts (docs/formats.md). Known answers: a group runs exactly as its members written out; a
# range spreads to the values the docs give; the narrow layout is the wide one's loser column.
set -u
BIN=${TCPCHAOS:?TCPCHAOS must point to the tcpchaos binary}
SRC=${TCPCHAOS_SRC:-$(pwd)}
cd "$SRC" || exit 1
T=$(mktemp -d "${TMPDIR:-/tmp}/tcpchaos-groups.XXXXXX")
trap 'rm -rf "$T"' EXIT
N=0 FAILS=0
check() { # check NAME CMD...
  N=$((N + 1))
  if "${@:2}"; then echo "ok   $1"; else echo "FAIL $1"; FAILS=$((FAILS + 1)); fi
}

cat > "$T/group.cfg" <<'CFG'
name = "g";
duration = 60.0;
links = (
  { from = "r1"; to = "r2"; rate = "2Mb"; delay = "10ms"; limit = 20; },
  { count = 4; from = "s#"; to = "r1"; rate = "100Mb"; delay = ["1ms", "31ms"]; },
  { count = 4; from = "r2"; to = "d#"; rate = "100Mb"; delay = "1ms"; }
);
tcp = { packetSize_ = 1000; window_ = 100; };
flows = (
  { count = 4; name = "f#"; from = "s#"; to = "d#"; start = ["0s", "1.5s"]; tcp = { windowInit_ = [1, 4]; }; }
);
CFG
# the same network written out: delays 1, 11, 21, 31 ms; starts 0, 0.5, 1, 1.5 s
{
  printf 'name = "g";\nduration = 60.0;\nlinks = (\n  { from = "r1"; to = "r2"; rate = "2Mb"; delay = "10ms"; limit = 20; },\n'
  for i in 1 2 3 4; do printf '  { from = "s%d"; to = "r1"; rate = "100Mb"; delay = "%dms"; },\n' $i $((10 * i - 9)); done
  for i in 1 2 3; do printf '  { from = "r2"; to = "d%d"; rate = "100Mb"; delay = "1ms"; },\n' $i; done
  printf '  { from = "r2"; to = "d4"; rate = "100Mb"; delay = "1ms"; }\n);\n'
  printf 'tcp = { packetSize_ = 1000; window_ = 100; };\nflows = (\n'
  for i in 1 2 3; do printf '  { name = "f%d"; from = "s%d"; to = "d%d"; start = %s; tcp = { windowInit_ = %d; }; },\n' $i $i $i "$(echo "($i-1)*0.5" | bc -l)" $i; done
  printf '  { name = "f4"; from = "s4"; to = "d4"; start = 1.5; tcp = { windowInit_ = 4; }; }\n);\n'
} > "$T/plain.cfg"

"$BIN" run "$T/group.cfg" -q -o "$T/g" && "$BIN" run "$T/plain.cfg" -q -o "$T/p"
check "a group runs as its members written out" cmp -s "$T/g/losses.csv" "$T/p/losses.csv"
check "... with losses" test "$(wc -l <"$T/g/losses.csv")" -gt 10
strip() { grep -v -e '"file"' -e '"hash"' -e wall_seconds -e events_per_second "$1"; }
check "... and the same summary" cmp -s <(strip "$T/g/summary.json") <(strip "$T/p/summary.json")
check "members are named f1..f4" grep -q '"name": "f4"' "$T/g/summary.json"

# --set addresses one member
"$BIN" run "$T/group.cfg" -q -o "$T/g2" --set flows.f2.start=3.25
"$BIN" run "$T/plain.cfg" -q -o "$T/p2" --set flows.f2.start=3.25
check "--set flows.f2.start on a member" cmp -s "$T/g2/losses.csv" "$T/p2/losses.csv"
check "... which changes the run" bash -c "! cmp -s '$T/g/losses.csv' '$T/g2/losses.csv'"

# --set reaches a group's count and one end of a range
"$BIN" export-ns2 "$T/group.cfg" --set flows.0.count=3 --set flows.0.start.1=4s -o "$T/g3.tcl" --trace "$T/g3.tr"
check "--set flows.0.count=3: three flows" grep -q 'tcpchaos-meta scenario g duration 60 flows 3' "$T/g3.tcl"
check "--set flows.0.start.1=4s: the last starts at 4 s" grep -q '^\$ns at 4 "\$ftp(3) start"' "$T/g3.tcl"

# export-ns2 writes the groups as loops
"$BIN" export-ns2 "$T/group.cfg" -o "$T/g.tcl" --trace "$T/g.tr"
check "export-ns2: a link group is a foreach loop" grep -q '^foreach {a b ra da la rb db lb}' "$T/g.tcl"
check "export-ns2: member 3's link (s3 = node 4) delay is 21 ms" grep -q '^    4 0 100000000 0.021 50 100000000 0.021 50$' "$T/g.tcl"
check "export-ns2: members with different tcp parameters are written one by one" grep -q '^set tcp(4) \[new Agent/TCP/Reno\]' "$T/g.tcl"

# losses.csv layouts: wide up to 64 flows, narrow above; --windows picks either
"$BIN" run "$T/group.cfg" -q -o "$T/gn" --windows loser
check "--windows loser: narrow header" test "$(head -1 "$T/gn/losses.csv")" = "time,flow,seqno,node,link,cwnd"
check "wide header at 4 flows" test "$(head -1 "$T/g/losses.csv")" = "time,flow,seqno,node,link,w1,w2,w3,w4"
check "narrow cwnd = the wide row's loser column" cmp -s "$T/gn/losses.csv" \
  <(awk -F, 'NR == 1 { print "time,flow,seqno,node,link,cwnd"; next } { print $1 "," $2 "," $3 "," $4 "," $5 "," $(5 + $2) }' "$T/g/losses.csv")
"$BIN" compare "$T/g" "$T/gn" --json > "$T/cmp.json"
check "compare reads both layouts: no difference" python3 -c "import json,sys; sys.exit(json.load(open('$T/cmp.json'))['first_difference']['index'] is not None)"
"$BIN" analyze "$T/gn" --no-render > "$T/an.out" 2>&1
check "analyze reads the narrow layout" grep -q '"K0"' "$T/gn/analysis/analysis.json"

cat > "$T/big.cfg" <<'CFG'
name = "big";
duration = 10.0;
links = (
  { from = "r1"; to = "r2"; rate = "20Mb"; delay = "10ms"; limit = 300; },
  { count = 65; from = "s#"; to = "r1"; rate = "1Gb"; delay = ["1ms", "20ms"]; },
  { count = 65; from = "r2"; to = "d#"; rate = "1Gb"; delay = "1ms"; }
);
flows = ( { count = 65; name = "f#"; from = "s#"; to = "d#"; start = ["0s", "1s"]; } );
CFG
"$BIN" run "$T/big.cfg" -q -o "$T/b"
check "65 flows: narrow by default" test "$(head -1 "$T/b/losses.csv")" = "time,flow,seqno,node,link,cwnd"
"$BIN" run "$T/big.cfg" -q -o "$T/bw" --windows all
check "65 flows, --windows all: every window" test "$(head -1 "$T/bw/losses.csv" | awk -F, '{print NF, $NF}')" = "70 w65"
check "... the same loss stream" cmp -s <(cut -d, -f1-5 "$T/b/losses.csv" | tail -n +2) <(cut -d, -f1-5 "$T/bw/losses.csv" | tail -n +2)

"$BIN" export-ns2 "$T/big.cfg" -o "$T/b.tcl" --trace "$T/b.tr"
check "export-ns2: a flow group is a foreach loop" grep -q '^foreach {k name src dst start stop}' "$T/b.tcl"
check "export-ns2: > 64 flows trace the loser's window only" grep -q 'tcpchaos-w1 ' "$T/b.tcl"
check "export-ns2: the script stays short (< 10 lines per flow)" test "$(wc -l <"$T/b.tcl")" -lt 650

echo "groups.sh: $N checks, $FAILS failure(s)"
[ $FAILS -eq 0 ]
