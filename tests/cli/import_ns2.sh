#!/usr/bin/env bash
# tests/cli/import_ns2.sh: `tcpchaos import-ns2` keeps the loss-event stream of the packet-level
# simulator's definition: losses.csv has one row per dropped *data* packet. ACK drops ("d ... ack"
# lines, which an ns-2 trace has whenever a reverse queue overflows) are queue statistics, not
# loss events (engine/trace.c: "ACK drops are counted per queue, but are not loss events"), so a
# run and the same run re-imported from ns-2 compare equal.
. "$(dirname "$0")/../lib.bash"
BIN=$TCPCHAOS
cd "$SRC" || exit 1
tl_tmpdir T import

# an ns-2 queue trace in the format ns-2.35 writes (drop lines of both kinds, each followed by
# the windows line an exported script prints)
cat > "$T/trace.tr" <<'TR'
d 3.433642 0 1 tcp 552 ------- 2 0.1 3.1 138 301
tcpchaos-w 3.433642 96 70 48
d 3.5 1 0 ack 40 ------- 1 2.0 0.0 150 320
tcpchaos-w 3.5 96 71 48
d 3.438058 0 1 tcp 552 ------- 2 0.1 3.1 140 303
tcpchaos-w 3.438058 96 71 48
d 4.1 3 1 ack 40 ------- 2 3.1 0.1 139 400
tcpchaos-w 4.1 97 71 48
d 4.2 0 1 tcp 552 ------- 1 0.0 2.0 200 410
tcpchaos-w 4.2 97 71 48
TR
"$BIN" import-ns2 "$T/trace.tr" --scenario scenarios/paper-3tcp.cfg -o "$T/imp" > /dev/null 2> "$T/err"; rc=$?
check "import-ns2 exits 0 ($(head -c 200 "$T/err"))" [ $rc -eq 0 ]
rows=$(($(wc -l < "$T/imp/losses.csv") - 1))
check "losses.csv: 3 data drops, the 2 ACK drops left out ($rows rows)" [ "$rows" -eq 3 ]
check "losses.csv: no row for the ACK drops at 3.5 s and 4.1 s" awk -F, 'NR > 1 && ($1 + 0 == 3.5 || $1 + 0 == 4.1) { exit 1 }' "$T/imp/losses.csv"
check "flow 1 drops = 1, flow 2 drops = 2" [ "$(python3 -c 'import json,sys; print([f["drops"] for f in json.load(open(sys.argv[1]))["flows"]])' "$T/imp/summary.json")" = "[1, 2, 0]" ]

tl_done
