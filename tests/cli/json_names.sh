#!/usr/bin/env bash
# json_names.sh: every JSON output stays valid JSON, and carries the names unchanged, when
# scenario and flow names hold quotes, backslashes, control characters and non-ASCII (issue 15
# item 2), or a name longer than its size limit (cut before the UTF-8 character that does not
# fit, the key is kept). Every command that writes JSON is run: run, model, analyze, compare --json,
# butterfly (packet and --model), lyapunov, basin, orbit.
. "$(dirname "$0")/../lib.bash"
tl_tmpdir work json-names
# scenario files with hostile names (libconfig escapes: \" \\ \xNN \n \t)
python3 - "$SRC" "$work" <<'PY'
import sys
src, work = sys.argv[1], sys.argv[2]
s = open(f"{src}/scenarios/paper-3tcp.cfg", encoding="utf-8").read()
s = s.replace('name = "paper-3tcp";', r'name = "p3\"q\\b\x01\x1f\ttab é√ \n}";')
s = s.replace('name = "tcp1"', r'name = "t\\1\x02"')
s = s.replace('name = "tcp2"', r'name = "\x7f\n2"').replace('name = "tcp3"', 'name = "ß≠😀"')
open(f"{work}/weird.cfg", "w", encoding="utf-8").write(s)
s = open(f"{src}/scenarios/paper-3tcp.cfg", encoding="utf-8").read()
open(f"{work}/long.cfg", "w", encoding="utf-8").write(
    s.replace('name = "paper-3tcp";', 'name = "%s";' % ("é" * 40)))
s = open(f"{src}/scenarios/single-loss.cfg", encoding="utf-8").read()
s = s.replace('name = "single-loss";', r'name = "s\"l\\\x03ö";').replace('name = "tcp1"', r'name = "x\\"')
open(f"{work}/single.cfg", "w", encoding="utf-8").write(s)
PY
W=$work/weird.cfg
run() { # run NAME ARGS...: the command exits 0
    local name=$1
    shift
    "$TCPCHAOS" "$@" >"$work/$name.out" 2>"$work/$name.err"
    check "$name exits 0" test $? -eq 0
}
run run run "$W" --duration 300 -o "$work/run" -q
run model model "$W" --duration 300 -o "$work/model" -q
run analyze analyze "$work/run" --no-render
run run2 run "$work/long.cfg" --duration 100 -o "$work/long" -q
run compare compare "$work/run" "$work/model" --json
cp "$work/compare.out" "$work/compare.json"
run butterfly butterfly "$W" --at 20 --until 40 -o "$work/bf" --no-render -q
run butterfly-model butterfly "$W" --model --at 20 --until 40 -o "$work/bfm" --no-render -q
run butterfly-long butterfly "$work/long.cfg" --at 20 --until 30 -o "$work/bfl" --no-render -q
run lyapunov lyapunov "$W" --duration 400 --bases 2 --skip 100 --spacing 100 -o "$work/ly" --no-render -q --workers 2
run basin basin "$W" --at 20 --grid 2 --duration 40 -o "$work/ba" --no-render -q --workers 2
run orbit orbit "$work/single.cfg" --ics 1 --max-events 500 -o "$work/orb" --no-render -q
n=$(find "$work" -name '*.json' | wc -l)
check "JSON outputs found ($n)" test "$n" -ge 12
# every JSON file parses, and the names it carries are the scenario's, byte for byte
while read -r f; do
    check "valid JSON: ${f#"$work"/}" python3 -c 'import json,sys; json.load(open(sys.argv[1], encoding="utf-8"))' "$f"
done < <(find "$work" -name '*.json')
name3='p3"q\b\x01\x1f\ttab é√ \n}'
py() { python3 -c "import json,sys; j=json.load(open(sys.argv[1], encoding='utf-8')); sys.exit(0 if ($2) else 1)" "$1"; }
N="'p3\"q\\\\b\\x01\\x1f\\ttab é√ \\n}'"
check "summary.json name" py "$work/run/summary.json" "j['scenario']['name'] == $N"
check "summary.json flow names" py "$work/run/summary.json" "[f['name'] for f in j['flows']] == ['t\\\\1\\x02', '\\x7f\\n2', 'ß≠😀']"
check "model summary name" py "$work/model/summary.json" "j['scenario']['name'] == $N"
check "analysis.json name" py "$work/run/analysis/analysis.json" "j['scenario'] == $N"
check "butterfly.json name" py "$work/bf/butterfly.json" "j['scenario']['name'] == $N"
if command -v gnuplot >/dev/null; then # flow names with a newline and control bytes
    check "butterfly.gp renders with these flow names" bash -c "cd '$work/bf' && gnuplot butterfly.gp 2>/dev/null && test -s butterfly.svg"
fi
check "butterfly.json dominant flow name" py "$work/bf/butterfly.json" "j['dominant_flow']['name'] in ['t\\\\1\\x02', '\\x7f\\n2', 'ß≠😀']"
check "butterfly --model name" py "$work/bfm/butterfly.json" "j['scenario']['name'] == $N"
check "lyapunov.json name" py "$work/ly/lyapunov.json" "j['scenario']['name'] == $N"
check "basin.json name" py "$work/ba/basin.json" "j['scenario']['name'] == $N"
check "orbit.json name" py "$work/orb/orbit.json" "j['scenario']['name'] == 's\"l\\\\\\x03ö'"
# a name longer than its limit: cut before the character that does not fit (core/utf8.h), so
# the intact characters and no U+FFFD
check "cut name in summary.json" py "$work/long/summary.json" "j['scenario']['name'] == 'é' * 31"
check "cut name in butterfly.json" py "$work/bfl/butterfly.json" "j['scenario']['name'] == 'é' * 31"
tl_done
