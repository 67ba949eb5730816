#!/usr/bin/env bash
# limits.sh: hostile inputs end in exit 2 with a message naming the file (and the line where
# there is one) and the limit, with no output: scenario files and sweep specs (each input below
# is given to both) beyond the input limits of net/scen_input.h (size, line, token, joined
# strings, group members, list entries, nesting, @include, NUL), an over-long --set, a damaged
# sweep.json for `sweep merge`, and run-directory files for `analyze` and `compare` (a losses.csv
# whose header claims many flows over millions of empty lines: memory stays linear; an over-long
# line; a summary.json beyond 64 MiB). libconfig alone took minutes on some of these; none may
# now take long, but speed is not asserted here (docs/reliability.md gives the times).
. "$(dirname "$0")/../lib.bash"
: "${TCPCHAOS_SRC:?}"
tl_tmpdir T limits
# expect NAME WANT CMD...: exit 2, stderr holds WANT, no $T/out
expect() {
    local name=$1 want=$2
    shift 2
    "$@" >"$T/stdout" 2>"$T/stderr"
    local rc=$? why=""
    [ $rc -eq 2 ] || why="$why exit $rc;"
    grep -qF -- "$want" "$T/stderr" || why="$why no '$want' in: $(head -c 300 "$T/stderr");"
    [ ! -e "$T/out" ] || why="$why output exists;"
    tl_verdict "$name" "$why"
    rm -rf "$T/out"
}
S=$T/s.cfg
py() { python3 -c "import sys; sys.stdout.write($1)" >"$S"; }
# the same file as a scenario and as a sweep spec (chaos/sweep_spec.c reads it through the
# scenario's limits): the same message, no run directory, no sweep directory
run() {
    expect "$1" "$2" "$TCPCHAOS" run "$S" -q -o "$T/out"
    expect "sweep spec: $1" "$2" "$TCPCHAOS" sweep "$S" -q -o "$T/out"
}
py "'a' * (10 << 20)"
run "10 MB word" "s.cfg:1: word longer than 4096 bytes"
py "'s = \"' + 'a' * (3 << 20) + '\";'"
run "3 MB string" "s.cfg:1: string longer than 4096 bytes"
py "'s = ' + '\"abcdefgh\"\n' * 40000 + ';'"
run "40,000 joined strings" "s.cfg:513: string longer than 4096 bytes"
py "''.join('a%d = 1;\n' % i for i in range(80000))"
run "80,000 settings" "s.cfg:1025: more than 1024 settings in one group"
py "'l = (' + '1,' * 400000 + '1);'"
run "400,001 list entries" "s.cfg:1: more than 20000 entries in one list"
py "'x = ' + '(' * 200000 + ')' * 200000 + ';'"
run "nesting 200,000" "s.cfg:1: nested deeper than 32"
py "'# ' + 'x' * (1 << 20) + '\n'"
run "1 MB comment line" "s.cfg:1: line longer than 262144 bytes"
py "'# x\n' * (5 << 20)"
run "20 MB file" "s.cfg: larger than 16777216 bytes"
py "'@include \"/dev/zero\"\n'"
run "@include" "s.cfg:1: @ directives"
py "'name = \"x\";\n\0\n'"
run "NUL byte" "s.cfg:2: NUL byte"
expect "/dev/zero as a scenario" "/dev/zero: larger than" "$TCPCHAOS" run /dev/zero -q -o "$T/out"
expect "/dev/zero as a sweep spec" "/dev/zero: larger than" "$TCPCHAOS" sweep /dev/zero -q -o "$T/out"
long=$(python3 -c "print('x' * 2000)")
# node and flow indices travel in 16 bits (core/pool.h): more is refused at the entry that
# would exceed it, not routed wrongly
py "'name = \"n\"; duration = 1.0;\nlinks = ( { from = \"r1\"; to = \"r2\"; rate = \"1Gb\"; delay = \"1ms\"; },\n' + '  { count = 17000; from = \"s#\"; to = \"r1\"; rate = \"1Gb\"; delay = \"1ms\"; },\n  { count = 17000; from = \"r2\"; to = \"d#\"; rate = \"1Gb\"; delay = \"1ms\"; } );\n' + 'flows = ( { count = 2; name = \"f#\"; from = \"s#\"; to = \"d#\"; start = 0.0; } );\n'"
expect "34,002 nodes" "s.cfg:4: links[2](r2-d15766).to: more than 32766 nodes" "$TCPCHAOS" run "$S" -q -o "$T/out"
py "'name = \"f\"; duration = 1.0;\nlinks = ( { from = \"s\"; to = \"d\"; rate = \"1Gb\"; delay = \"1ms\"; } );\n' + 'flows = ( { count = 40000; name = \"f#\"; from = \"s\"; to = \"d\"; start = 0.0; } );\n'"
expect "40,000 flows" "s.cfg:3: flows[0].count: 40000 flows, more than 32766" "$TCPCHAOS" run "$S" -q -o "$T/out"
expect "--set of 2,000 bytes" "longer than 1000 bytes" "$TCPCHAOS" run \
    "$TCPCHAOS_SRC/scenarios/paper-3tcp.cfg" --set "name=$long" -q -o "$T/out"

# run directories: a real one, then damaged copies
"$TCPCHAOS" run "$TCPCHAOS_SRC/scenarios/paper-3tcp.cfg" --duration 200 -q -o "$T/good" || bad "the good run"
mk() { rm -rf "$T/bad"; cp -r "$T/good" "$T/bad"; }
mk
python3 -c "
import sys; sys.stdout.write('time,flow,seqno,node,link,' + ','.join('w%d' % i for i in range(1, 65)) + '\n' + '\n' * (20 << 20))" >"$T/bad/losses.csv"
expect "analyze: 64 flows claimed over 20 M empty lines" "losses.csv:2:" \
    "$TCPCHAOS" analyze "$T/bad"
[ ! -e "$T/bad/analysis" ] || bad "analyze left analysis/"
mk
python3 -c "
import sys; sys.stdout.write('time,flow,seqno,node,link,w1,w2,w3\n' + '1,1,1,r0,r0-r1,' + '1' * 100000 + ',1,1\n')" >"$T/bad/losses.csv"
"$TCPCHAOS" compare "$T/good" "$T/bad" >"$T/stdout" 2>"$T/stderr"
rc=$?
if [ $rc -eq 2 ] && grep -q 'losses.csv:2: line longer than' "$T/stderr"; then ok "compare: long line"
else bad "compare: long line: exit $rc $(head -c 200 "$T/stderr")"; fi
mk
python3 -c "
import sys; sys.stdout.write('{\"engine\": \"' + 'x' * (65 << 20) + '\"}')" >"$T/bad/summary.json"
expect "analyze: 65 MB summary.json" "summary.json: larger than 67108864 bytes" \
    "$TCPCHAOS" analyze "$T/bad"
[ ! -e "$T/bad/analysis" ] || bad "analyze left analysis/"

# sweep.json, read back by `sweep merge` (chaos/sweep_state.c): a real one, then damaged copies;
# each is refused (exit 2) naming the file, and no merged directory appears
printf 'scenario = "%s";\nduration = 20.0;\nengines = "model";\naxes = ( { key = "seed"; values = [ 1, 2 ]; } );\n' \
    "$TCPCHAOS_SRC/scenarios/paper-3tcp.cfg" >"$T/sw.cfg"
"$TCPCHAOS" sweep "$T/sw.cfg" -o "$T/sw" --no-render -q || bad "the good sweep"
"$TCPCHAOS" sweep merge -o "$T/out" "$T/sw" --no-render -q &&
    [ -e "$T/out/results.csv" ] && ok "merge of the good sweep" || bad "merge of the good sweep"
rm -rf "$T/out"
cp "$T/sw/sweep.json" "$T/sweep.json.good"
damage() { # NAME PYTHON-STATEMENT-ON-j
    python3 -c "
import json, sys
j = json.load(open(sys.argv[1]))
$2
json.dump(j, open(sys.argv[2], 'w'))" "$T/sweep.json.good" "$T/sw/sweep.json"
    expect "sweep merge: $1" "sw/sweep.json: " "$TCPCHAOS" sweep merge -o "$T/out" "$T/sw" --no-render -q
}
damage "members 2^40" "j['members'] = 1 << 40"
damage "members 2^32 + 1 (1 as an int)" "j['members'] = (1 << 32) + 1"
damage "shard count 2^40" "j['shard']['count'] = 1 << 40"
damage "9 axes" "j['axes'] = j['axes'] * 9"
damage "axes of 10^6 x 10^6 points" "j['axes'] = [dict(key='a%d' % i, values=['1'] * 1000, numbers=[1] * 1000) for i in range(3)]"
damage "an axis value not a string" "j['axes'][0]['values'][0] = None"
damage "an axis value of 64 bytes" "j['axes'][0]['values'][0] = 'x' * 64"
damage "2^20 + 1 flows" "j['flows'] = ['f%d' % i for i in range((1 << 20) + 1)]"
# (its size limit, 256 MiB, is jsonin_load_max's: tests/test_jsonin.c)
tl_done
