#!/usr/bin/env bash
# tests/cli/malformed.sh: a table of malformed scenarios and options for `tcpchaos run`.
# Each case must: exit with status exactly 2; say on stderr FILE:LINE: FIELD (the scenario
# file, the line of the offending setting, the field's path, e.g. links[1].rate) -- for an
# error with no line in the file (a missing key, a bad --set) FILE and FIELD; and leave no
# output directory at the -o path and no temporary directory behind.
. "$(dirname "$0")/../lib.bash"
BIN=$TCPCHAOS
cd "$SRC" || exit 1
tl_tmpdir T malformed
N=0
ROWS=()

# case NAME LINE FIELD [extra run args...] < scenario
#   LINE: the line the message must give, or - when the error has no line in the file
case_() {
  local name=$1 line=$2 field=$3; shift 3
  N=$((N + 1))
  local dir="$T/c$N" f="$T/c$N/scenario.cfg" out="$T/c$N/out"
  mkdir -p "$dir"
  cat > "$f"
  "$BIN" run "$f" -o "$out" -q "$@" > "$dir/stdout" 2> "$dir/stderr"
  local rc=$? why=""
  local err; err=$(head -c 400 "$dir/stderr" | tr '\n' ' ')
  [ $rc -eq 2 ] || why="$why exit=$rc;"
  if [ "$line" = "-" ]; then
    grep -qF -- "$f" "$dir/stderr" || why="$why file not named;"
  else
    grep -qF -- "$f:$line:" "$dir/stderr" || why="$why no '$f:$line:';"
  fi
  grep -qF -- "$field" "$dir/stderr" || why="$why field '$field' not named;"
  [ ! -e "$out" ] || why="$why output directory exists;"
  [ -z "$(ls -A "$dir" | grep -v -e '^scenario.cfg$' -e '^stdout$' -e '^stderr$')" ] || why="$why left: $(ls "$dir" | tr '\n' ' ');"
  [ ! -s "$dir/stdout" ] || why="$why stdout not empty;"
  if [ -z "$why" ]; then
    pass=$((pass + 1))
    ROWS+=("$(printf '%-3s %-36s %-4s %s' "$N" "$name" ok "${err#tcpchaos run: }")")
  else
    fails=$((fails + 1))
    ROWS+=("$(printf '%-3s %-36s %-4s %s  [stderr: %s]' "$N" "$name" FAIL "$why" "$err")")
  fi
}

case_ "syntax error" 4 "syntax" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
tcp = { packetSize_ = 512; };
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "missing duration" - "duration" <<'CFG'
name = "m";
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
tcp = { packetSize_ = 512; };
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "negative duration" 2 "duration" <<'CFG'
name = "m";
duration = -5.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
tcp = { packetSize_ = 512; };
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "zero duration" 2 "duration" <<'CFG'
name = "m";
duration = 0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
tcp = { packetSize_ = 512; };
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "wrong type: duration=\"abc\"" 2 "duration" <<'CFG'
name = "m";
duration = "abc";
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
tcp = { packetSize_ = 512; };
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "unknown top-level key" 3 "durration" <<'CFG'
name = "m";
duration = 10.0;
durration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "missing links" - "links" <<'CFG'
name = "m";
duration = 10.0;
tcp = { packetSize_ = 512; };
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "links not a list" 3 "links" <<'CFG'
name = "m";
duration = 10.0;
links = 5;
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "link missing from" 4 "links[0].from" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "unknown link key" 5 "links[1].bandwidth" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; bandwidth = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "malformed rate \"1Mbx\"" 5 "links[1].rate" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "1Mbx"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "negative rate" 4 "links[0].rate" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "-1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "malformed delay \"10 parsecs\"" 4 "links[0].delay" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10 parsecs"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "limit 0" 4 "links[0].limit" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 0; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "limit of the wrong type" 5 "links[1].limit" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; limit = "big"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "link from == to" 5 "links[1]" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "b"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "b"; start = 0.0; }
);
CFG

case_ "duplicate link (reversed)" 5 "links[1]" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "a"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "b"; start = 0.0; }
);
CFG

case_ "missing flows" - "flows" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
tcp = { packetSize_ = 512; };
CFG

case_ "flow from unknown node" 8 "flows[0].from" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "x"; to = "c"; start = 0.0; }
);
CFG

case_ "flow to == from" 8 "flows[0].to" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "a"; start = 0.0; }
);
CFG

case_ "negative start" 8 "flows[0].start" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = -1.0; }
);
CFG

case_ "start after duration" 8 "flows[0].start" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 20.0; }
);
CFG

case_ "stop before start" 8 "flows[0].stop" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 2.0; stop = 1.0; }
);
CFG

case_ "unknown tcp parameter" 7 "tcp.windowSize_" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
tcp = { packetSize_ = 512; windowSize_ = 3; };
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "refused ns-2 parameter timestamps_" 8 "flows[0].tcp.timestamps_" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; tcp = { timestamps_ = true; }; }
);
CFG

case_ "packetSize_ 0 (flow tcp group)" 8 "flows[0].tcp.packetSize_" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; tcp = { packetSize_ = 0; }; }
);
CFG

case_ "packetSize_ 0 (top-level tcp group)" 7 "tcp.packetSize_" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
tcp = { packetSize_ = 0; };
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "windowOption_ 2" 8 "flows[0].tcp.windowOption_" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; tcp = { windowOption_ = 2; }; }
);
CFG

case_ "non-integer integer parameter" 7 "tcp.numdupacks_" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
tcp = { numdupacks_ = 2.5; };
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "unsupported flow type" 8 "flows[0].type" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; type = "Vegas"; }
);
CFG

case_ "duplicate flow name" 9 "flows[1]" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; },
  { name = "f1"; from = "a"; to = "b"; start = 0.0; }
);
CFG

case_ "no route (disconnected node)" 8 "flows[0]" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "c"; to = "d"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "d"; start = 0.0; }
);
CFG

case_ "bad output.cwnd" 10 "output.cwnd" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
output = { cwnd = "sometimes"; };
CFG

case_ "duplicate node in nodes" 3 "nodes" <<'CFG'
name = "m";
duration = 10.0;
nodes = ["a", "a"];
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; }
);
flows = (
  { name = "f1"; from = "a"; to = "b"; start = 0.0; }
);
CFG

case_ "node name with '-'" 4 "links[0].from" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "r-0"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; }
);
flows = (
  { name = "f1"; from = "r-0"; to = "b"; start = 0.0; }
);
CFG

case_ "seed 0" 3 "seed" <<'CFG'
name = "m";
duration = 10.0;
seed = 0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

# an integer beyond 32 bits over an int setting: the message names the value given (libconfig's
# int would have stored 0: "got 0")
case_ "--set seed=2^32+1 over seed = 1" - "seed: must be in 1..2147483646, got 4294967297" --set seed=4294967297 <<'CFG'
name = "m";
duration = 10.0;
seed = 1;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

case_ "seed 2^31-1 (ns-2 RNG: 1 <= S < 2^31-1)" 3 "seed" <<'CFG'
name = "m";
duration = 10.0;
seed = 2147483647;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);
CFG

# flow and link groups (docs/scenarios.md "Groups")
case_ "group count 0" 8 "flows[0].count" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { count = 0; name = "f#"; from = "a"; to = "c"; }
);
CFG

case_ "group count negative" 5 "links[1].count" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { count = -3; from = "s#"; to = "a"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "b"; }
);
CFG

case_ "group empty range" 9 "flows[0].start" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { count = 4; name = "f#"; from = "a"; to = "c";
    start = ["2s", "1s"]; }
);
CFG

case_ "group range of three values" 5 "links[1].delay" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { count = 3; from = "s#"; to = "a"; rate = "10Mb"; delay = ["1ms", "2ms", "3ms"]; }
);
flows = (
  { count = 3; name = "f#"; from = "s#"; to = "b"; }
);
CFG

case_ "group names collide (no '#')" 8 "flows[0].name" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { count = 2; name = "f"; from = "a"; to = "c"; }
);
CFG

case_ "group member collides with a flow" 9 "flows[1]" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f2"; from = "a"; to = "c"; },
  { count = 3; name = "f#"; from = "a"; to = "c"; }
);
CFG

case_ "link group links one pair" 5 "links[1].from" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { count = 2; from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; }
);
CFG

case_ "group member node unknown" 8 "flows[0](f3).to" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { count = 2; from = "s#"; to = "a"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { count = 3; name = "f#"; from = "a"; to = "s#"; }
);
CFG

# a scenario beyond the memory is refused before anything is allocated (the estimate of
# net/scenario_size.c against a limit of 64 MB here)
TCPCHAOS_MEM_LIMIT=64e6 case_ "beyond memory: flows" 8 "flows[0].count" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { count = 100000; name = "f#"; from = "a"; to = "c"; }
);
CFG

TCPCHAOS_MEM_LIMIT=64e6 case_ "beyond memory: links" 4 "links[0].count" <<'CFG'
name = "m";
duration = 10.0;
links = (
  { count = 100000; from = "a#"; to = "b"; rate = "1Mb"; delay = "10ms"; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a1"; to = "c"; }
);
CFG

# a valid scenario, broken by options
GOOD='name = "m";
duration = 10.0;
links = (
  { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; limit = 20; },
  { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; }
);
flows = (
  { name = "f1"; from = "a"; to = "c"; start = 0.0; }
);'
case_ "--set without '='" - "duration" --set duration <<<"$GOOD"
case_ "--set flows.nosuch.start=1" - "flows.nosuch" --set flows.nosuch.start=1 <<<"$GOOD"
case_ "--set duration=abc (type mismatch)" - "duration" --set duration=abc <<<"$GOOD"
case_ "--set links.a-b.limit=0" 4 "links[0].limit" --set links.a-b.limit=0 <<<"$GOOD"
case_ "--duration -5" 2 "duration" --duration -5 <<<"$GOOD"
# sender classes and their own parameters (issue 11)
case_ "unknown sender type in tcp" - "tcp.type" --set tcp.type=Vegas <<<"$GOOD"
case_ "a Newreno parameter on Reno" - "tcp.partial_window_deflation_" --set tcp.partial_window_deflation_=0 <<<"$GOOD"
case_ "a Newreno parameter, flow Reno" 8 "flows[1].type" <<'CFG'
name = "m";
duration = 10.0;
links = ( { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; },
          { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; } );
tcp = { type = "Newreno"; exit_recovery_fix_ = true; };
flows = (
  { name = "f0"; from = "a"; to = "c"; type = "Newreno"; },
  { name = "f1"; from = "a"; to = "c"; type = "Reno"; }
);
CFG
case_ "type inside a flow's tcp group" 7 "flows[0].tcp.type" <<'CFG'
name = "m";
duration = 10.0;
links = ( { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; },
          { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; } );
flows = (
  { name = "f0"; from = "a"; to = "c";
    tcp = { type = "Tahoe"; }; }
);
CFG
# queue disciplines and their parameters (issue 11): Queue/RED
case_ "unknown queue type" 4 "links[0].queue" <<'CFG'
name = "m";
duration = 10.0;
links = ( { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms";
            queue = "CoDel"; } );
flows = ( { name = "f0"; from = "a"; to = "b"; } );
CFG
case_ "RED parameters on a DropTail link" 4 "links[0].red" <<'CFG'
name = "m";
duration = 10.0;
links = ( { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms";
            red = { thresh_ = 5; }; } );
flows = ( { name = "f0"; from = "a"; to = "b"; } );
CFG
case_ "reverse_red, reverse queue DropTail" 5 "links[0].reverse_red" <<'CFG'
name = "m";
duration = 10.0;
links = ( { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms";
            queue = "RED"; reverse_queue = "DropTail";
            reverse_red = { thresh_ = 5; }; } );
flows = ( { name = "f0"; from = "a"; to = "b"; } );
CFG
case_ "unknown RED parameter" 5 "links[0].red.minthresh_" <<'CFG'
name = "m";
duration = 10.0;
links = ( { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms";
            queue = "RED";
            red = { minthresh_ = 5; }; } );
flows = ( { name = "f0"; from = "a"; to = "b"; } );
CFG
case_ "RED setbit_ true (ECN not modelled)" 4 "links[0].red.setbit_" <<'CFG'
name = "m";
duration = 10.0;
links = ( { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; queue = "RED";
            red = { setbit_ = true; }; } );
flows = ( { name = "f0"; from = "a"; to = "b"; } );
CFG
case_ "RED q_weight_ 2" - "links[0].red.q_weight_" --set links.a-b.queue=RED --set links.a-b.red.q_weight_=2 <<<"$GOOD"
case_ "RED adaptive_ 1 (not modelled)" - "links[0].red.adaptive_" --set links.a-b.queue=RED --set links.a-b.red.adaptive_=1 <<<"$GOOD"
case_ "RED drop_front_ (not modelled)" - "links[0].red.drop_front_" --set links.a-b.queue=RED --set links.a-b.red.drop_front_=true <<<"$GOOD"
case_ "RED state variable ave_" - "links[0].red.ave_" --set links.a-b.queue=RED --set links.a-b.red.ave_=1 <<<"$GOOD"
# receiver classes (issue 11): Agent/TCPSink/DelAck
case_ "unknown sink type" - "sink.type" --set sink.type=Vegas <<<"$GOOD"
case_ "a DelAck parameter on TCPSink" - "sink.interval_" --set sink.interval_=0.2 <<<"$GOOD"
case_ "DelAck interval_ 100 s" - "sink.interval_" --set sink.type=DelAck --set sink.interval_=100 <<<"$GOOD"
case_ "unknown sink parameter" - "flows[0].sink.ackSize_" --set flows.f1.sink.ackSize_=1 <<<"$GOOD"
case_ "DelAck parameters, flow TCPSink" 8 "flows[1].sink" <<'CFG'
name = "m";
duration = 10.0;
links = ( { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; },
          { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; } );
sink = { type = "DelAck"; interval_ = 0.2; };
flows = (
  { name = "f0"; from = "a"; to = "c"; },
  { name = "f1"; from = "a"; to = "c"; sink = { type = "TCPSink"; }; }
);
CFG
# Agent/TCP/Sack1 and the SACK sinks (issue 11)
case_ "a Sack1 parameter on Reno" - "tcp.partial_ack_" --set tcp.partial_ack_=true <<<"$GOOD"
case_ "a SACK sink parameter on TCPSink" - "sink.maxSackBlocks_" --set sink.maxSackBlocks_=2 <<<"$GOOD"
case_ "a SACK sink parameter on DelAck" - "sink.maxSackBlocks_" --set sink.type=DelAck --set sink.maxSackBlocks_=2 <<<"$GOOD"
case_ "a DelAck parameter on Sack1" - "sink.interval_" --set sink.type=Sack1 --set sink.interval_=0.2 <<<"$GOOD"
case_ "maxSackBlocks_ 4 (ns-2's header holds 3)" - "sink.maxSackBlocks_" --set sink.type=Sack1 --set sink.maxSackBlocks_=4 <<<"$GOOD"
case_ "Sack1 sinks with sink_MWS_" - "flows[0].sink_MWS_" --set sink.type=Sack1 --set sink_MWS_=64 <<<"$GOOD"
case_ "Sack1 under compat ns-2.1b5" - "flows[0].type" --set tcp.type=Sack1 --set compat=ns-2.1b5 <<<"$GOOD"
case_ "SACK sink parameters, flow DelAck" 8 "flows[1].sink" <<'CFG'
name = "m";
duration = 10.0;
links = ( { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; },
          { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; } );
sink = { type = "Sack1"; maxSackBlocks_ = 2; };
flows = (
  { name = "f0"; from = "a"; to = "c"; },
  { name = "f1"; from = "a"; to = "c"; sink = { type = "DelAck"; }; }
);
CFG
case_ "newreno_changes_ 1 (not modelled)" 5 "tcp.newreno_changes_" <<'CFG'
name = "m";
duration = 10.0;
links = ( { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; },
          { from = "b"; to = "c"; rate = "10Mb"; delay = "5ms"; } );
tcp = { type = "Agent/TCP/Newreno"; newreno_changes_ = 1; };
flows = ( { name = "f0"; from = "a"; to = "c"; } );
CFG

# the valid scenario itself runs (the table is not failing for an unrelated reason)
printf '%s\n' "$GOOD" > "$T/good.cfg"
"$BIN" run "$T/good.cfg" -o "$T/good" -q; rc=$?
if [ $rc -ne 0 ] || [ ! -s "$T/good/summary.json" ]; then
  fails=$((fails + 1)); ROWS+=("--  the valid base scenario            FAIL exit=$rc")
fi

printf '%-3s %-36s %-4s %s\n' "#" "case" "" "message (or what is wrong)"
printf '%s\n' "${ROWS[@]}"
[ "$N" -ge 20 ] || bad "only $N cases (the table has at least 20)"
tl_done "malformed.sh: $N cases"
