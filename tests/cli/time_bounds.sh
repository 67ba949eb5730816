#!/usr/bin/env bash
# tests/cli/time_bounds.sh: every time-valued input at and beyond the time limit (1e9 s,
# core/time.h). At the limit a run must work (exit 0; under ./run-tests's UndefinedBehavior-
# Sanitizer an overflow anywhere would abort it instead); beyond it the input is refused with
# exit 2 and a message naming the field (or option) and the limit.
. "$(dirname "$0")/../lib.bash"
BIN=$TCPCHAOS
cd "$SRC" || exit 1
tl_tmpdir T tbounds
S=scenarios/single-loss.cfg
N=0

# expect RC FIELD CMD...: exit status RC; for RC 2, stderr names FIELD and the limit (1e+09)
expect() {
  local want=$1 field=$2; shift 2
  N=$((N + 1))
  rm -rf "$T/out"
  "$BIN" "$@" -o "$T/out" -q > "$T/stdout" 2> "$T/stderr"
  local rc=$? why=""
  [ "$rc" -eq "$want" ] || why="exit $rc, want $want;"
  if [ "$want" -eq 2 ]; then
    grep -qF -- "$field" "$T/stderr" || why="$why field '$field' not named;"
    [ ! -e "$T/out" ] || why="$why output directory exists;"
  fi
  if [ "$want" -eq 2 ]; then
    case "$field" in *last\ base*) ;; *) grep -qE -- "1e\+09|time limit|at most" "$T/stderr" || why="$why limit not named;";; esac
  fi
  [ -z "$why" ] || why="$why [stderr: $(head -c 300 "$T/stderr" | tr '\n' ' ')]"
  tl_verdict "$*" "$why"
}

# A run whose end is the time limit: only its last 10 s have traffic.
END=(--set duration=1e9 --set flows.tcp1.start=999999990)
expect 0 - run "$S" "${END[@]}"
expect 2 duration run "$S" --set duration=1.000001e9
expect 2 start run "$S" --set flows.tcp1.start=2e9
expect 0 - run "$S" "${END[@]}" --set flows.tcp1.stop=1e9
expect 2 stop run "$S" --set flows.tcp1.stop=1e10
# RTO bounds: the overflow of issue 15 (now + RTO) at and beyond the limit
expect 0 - run "$S" "${END[@]}" --set tcp.minrto_=1e9 --set tcp.maxrto_=1e9 --set tcp.rtxcur_init_=1e9
expect 0 - run "$S" --set tcp.minrto_=1e9 --set tcp.maxrto_=1e9
expect 2 minrto_ run "$S" --set tcp.minrto_=1e11 --set tcp.maxrto_=1e12
expect 2 maxrto_ run "$S" --set tcp.maxrto_=1e12
expect 2 minrto_ run "$S" --set tcp.minrto_=1.1e9
expect 2 rtxcur_init_ run "$S" --set tcp.rtxcur_init_=1e10
expect 2 srtt_init_ run "$S" --set tcp.srtt_init_=100000000
# link delays and a full queue's drain time
expect 0 - run "$S" --set 'links.r-d.delay=1e9'
expect 2 delay run "$S" --set 'links.r-d.delay=1e10'
sed 's/delay = "50ms";/delay = "50ms"; reverse_delay = "1.5e18ns";/' "$S" > "$T/rd.cfg"
expect 2 reverse_delay run "$T/rd.cfg"
sed 's/delay = "50ms";/delay = "1000000000s"; reverse_delay = "1e18ns";/' "$S" > "$T/d.cfg"
expect 0 - run "$T/d.cfg"
expect 2 limit run "$S" --set 'links.r-d.limit=10000000' --set 'links.r-d.rate=1'
# the cwnd sampling interval, in the file and on the command line
expect 0 - run "$S" --cwnd 1e9
expect 2 --cwnd run "$S" --cwnd 1e10
expect 2 output.cwnd run "$S" --set 'output.cwnd=1e12'
# chaos experiments' times (cc_time): the limit is refused by name beyond it
expect 2 spacing lyapunov "$S" --bases 3 --spacing 9e9
expect 2 "last base" lyapunov "$S" --bases 3 --spacing 1e9
expect 2 "last base" lyapunov "$S" --bases 1000000 --spacing 1e9
expect 2 skip lyapunov "$S" --skip 1e10
expect 2 at butterfly "$S" --at 1e10
expect 2 until butterfly "$S" --until 1e10
expect 2 at butterfly "$S" --at 1e9 --until 1e9
expect 2 at basin "$S" --at 1e10 --radius 0.01 --grid 2
expect 2 at basin "$S" --at 1e9 --radius 0.01 --grid 2

tl_done "time_bounds: $N cases"
