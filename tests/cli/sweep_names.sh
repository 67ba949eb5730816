#!/usr/bin/env bash
# tests/cli/sweep_names.sh: flow names in the sweep table. A name longer than 63 bytes is kept
# whole (the plan held names in 64-byte slots, cutting them); a name with a newline (libconfig
# strings may hold one), or a comma or a quote (a merge reads sweep.json it did not write), is
# one RFC 4180 field of results.csv (quoted, quotes doubled), and results.json carries it as
# is. Plain names stay bare, as before. Planning shows progress when stderr is a terminal.
. "$(dirname "$0")/../lib.bash"
tl_tmpdir work sweep-names
long=$(printf 'f%.0s' $(seq 100))
sed -e "s/name = \"tcp1\"/name = \"$long\"/" -e 's/name = "tcp2"/name = "a\\nb;c'"'"'d"/' \
    "$SRC/scenarios/paper-3tcp.cfg" >"$work/n.cfg"
cat >"$work/n.sw" <<CFG
scenario = "$work/n.cfg";
duration = 300.0;
skip = 50.0;
engines = "model";
axes = ( { key = "links.r0-r1.limit"; values = [ 30, 60 ]; } );
CFG
"$TCPCHAOS" sweep "$work/n.sw" -o "$work/o" --no-render -q 2>"$work/err"
check "sweep exit 0" test $? -eq 0
# csv.reader is an RFC 4180 reader: every record as wide as the header, names whole
names() { # DIR NAME1 NAME2 NAME3: the header's flow columns and results.json's names
    python3 - "$@" <<'PY'
import csv, json, sys
d, want = sys.argv[1], sys.argv[2:]
rows = list(csv.reader(open(d + "/results.csv", newline="")))
assert len(rows) == 3, len(rows)
assert all(len(r) == len(rows[0]) for r in rows), [len(r) for r in rows]
h = rows[0]
for n in want:
    for k in ("share", "loss_rate", "timeouts"):
        i = h.index(k + "_" + n)
        assert h[i + 1] == k + "_" + n + "_sd", h[i + 1]
j = json.load(open(d + "/results.json"))
for p in j["points"]:
    got = [f["name"] for f in p["engines"]["model"]["flows"]]
    assert got == want, got
PY
}
check "a long name and a newline: whole, one field each" names "$work/o" "$long" $'a\nb;c\'d' tcp3
check "plain names stay bare" grep -q ',share_tcp3,share_tcp3_sd,' "$work/o/results.csv"
check "a name with a newline is quoted" grep -q ',"share_a$' "$work/o/results.csv"

# a merge of a sweep.json whose flow names hold a comma and a quote
python3 - "$work/o/sweep.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["flows"] = ['x,y', 'say "hi"', 'tcp3']
json.dump(s, open(sys.argv[1], "w"), indent=1)
PY
"$TCPCHAOS" sweep merge -o "$work/m" "$work/o" --no-render -q 2>"$work/err"
check "merge exit 0" test $? -eq 0
check "a comma and a quote: one field each" names "$work/m" 'x,y' 'say "hi"' tcp3
check "quotes doubled" grep -q ',"share_say ""hi""",' "$work/m/results.csv"

# planning progress on a terminal (script(1) gives stderr a pty)
if command -v script >/dev/null; then
    script -qec "'$TCPCHAOS' sweep '$work/n.sw' -o '$work/p' --no-render -q" /dev/null >"$work/tty"
    check "planning progress on a terminal" grep -q 'sweep: planning runs 2/2' "$work/tty"
    check "... the same table" cmp -s "$work/p/results.csv" "$work/o/results.csv"
else
    echo "note: no script(1): planning progress not checked"
fi
"$TCPCHAOS" sweep "$work/n.sw" -o "$work/q" --no-render -q 2>"$work/err"
check "no progress when stderr is not a terminal" bash -c "! grep -q planning '$work/err'"
tl_done
