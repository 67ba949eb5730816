#!/usr/bin/env bash
# tests/cli/sweep_spec.sh: a table of malformed sweep specs (docs/sweeps.md). Each case must exit
# with status exactly 2 before anything runs, name SPEC:LINE: FIELD on stderr (SPEC and FIELD
# when the error has no line), and leave no sweep directory behind.
. "$(dirname "$0")/../lib.bash"
BIN=$TCPCHAOS
cd "$SRC" || exit 1
tl_tmpdir T sweepspec
N=0
SC="$SRC/scenarios/paper-3tcp.cfg"

# case NAME LINE FIELD < spec     (LINE: - when the message has no line)
case_() {
    local name=$1 line=$2 field=$3
    N=$((N + 1))
    local f="$T/c$N.cfg" out="$T/out$N"
    sed "s|@SC@|$SC|" >"$f"
    "$BIN" sweep "$f" -o "$out" -q >"$T/stdout" 2>"$T/stderr"
    local rc=$? why=""
    [ $rc -eq 2 ] || why="$why exit=$rc;"
    if [ "$line" = "-" ]; then
        grep -qF -- "$f" "$T/stderr" || why="$why spec not named;"
    else
        grep -qF -- "$f:$line:" "$T/stderr" || why="$why no '$f:$line:';"
    fi
    grep -qF -- "$field" "$T/stderr" || why="$why field '$field' not named;"
    [ ! -e "$out" ] || why="$why sweep directory created;"
    [ ! -s "$T/stdout" ] || why="$why stdout not empty;"
    [ -z "$why" ] || why="$why stderr: $(head -c 300 "$T/stderr")"
    tl_verdict "$(printf '%-2s %-28s %s' "$N" "$name" "$(head -c 160 "$T/stderr")")" "$why"
}

case_ "syntax" 2 "syntax" <<'S'
scenario = "@SC@";
axes = ( { key = "x"; values = [1; } );
S
case_ "unknown key" 2 "bogus" <<'S'
scenario = "@SC@";
bogus = 1;
S
case_ "no scenario" - "scenario" <<'S'
duration = 10.0;
S
case_ "scenario unreadable" - "scenario" <<'S'
scenario = "/nonexistent/x.cfg";
S
case_ "engines" 2 "engines" <<'S'
scenario = "@SC@";
engines = "fluid";
S
case_ "axis without key" 2 "axes[0].key" <<'S'
scenario = "@SC@";
axes = ( { values = [ 1, 2 ]; } );
S
case_ "axis values and range" 3 "axes[1]" <<'S'
scenario = "@SC@";
axes = ( { key = "seed"; values = [ 1, 2 ]; },
         { key = "links.r0-r1.limit"; values = [ 1 ]; range = [ 1, 2 ]; steps = 2; } );
S
case_ "axis unknown field" 2 "axes[0].step" <<'S'
scenario = "@SC@";
axes = ( { key = "seed"; range = [ 1, 4 ]; step = 2; } );
S
case_ "range steps" 2 "axes[0].steps" <<'S'
scenario = "@SC@";
axes = ( { key = "seed"; range = [ 1, 4 ]; steps = 1; } );
S
case_ "log range through 0" 2 "axes[0].scale" <<'S'
scenario = "@SC@";
axes = ( { key = "links.r0-r1.limit"; range = [ 0, 400 ]; steps = 5; scale = "log"; } );
S
case_ "duplicate value" 2 "axes[0].values" <<'S'
scenario = "@SC@";
axes = ( { key = "seed"; values = [ 1, 2, 1 ]; } );
S
case_ "same key twice" 3 "axes[1].key" <<'S'
scenario = "@SC@";
axes = ( { key = "seed"; values = [ 1, 2 ]; },
         { key = "seed"; values = [ 3 ]; } );
S
case_ "value the scenario refuses" 2 "axes[0] (links.r0-r1.limit)" <<'S'
scenario = "@SC@";
axes = ( { key = "links.r0-r1.limit"; values = ( 100, "lots" ); } );
S
case_ "key the scenario lacks" 2 "axes[0] (links.r9-r1.limit)" <<'S'
scenario = "@SC@";
axes = ( { key = "links.r9-r1.limit"; values = [ 10 ]; } );
S
case_ "bad model switch" 3 "axes[0] (model.winner)" <<'S'
scenario = "@SC@";
engines = "model";
axes = ( { key = "model.winner"; values = [ "phase", "sideways" ]; } );
S
case_ "ensemble size" 2 "ensemble.size" <<'S'
scenario = "@SC@";
ensemble = { size = 0; seed = true; };
S
case_ "ensemble start count" 2 "ensemble.start" <<'S'
scenario = "@SC@";
ensemble = { size = 3; flows = [ "tcp2" ]; start = [ 0.1, 0.2 ]; };
S
case_ "ensemble unknown flow" 2 "ensemble.flows" <<'S'
scenario = "@SC@";
ensemble = { size = 2; flows = [ "tcp9" ]; start_range = [ 0.1, 0.2 ]; };
S
case_ "ensemble of clones" 2 "ensemble" <<'S'
scenario = "@SC@";
ensemble = { size = 4; };
S
case_ "ensemble start on an axis" 3 "ensemble.flows" <<'S'
scenario = "@SC@";
axes = ( { key = "flows.tcp2.start"; values = [ 0.1, 0.2 ]; } );
ensemble = { size = 2; flows = [ "tcp2" ]; start_range = [ 0.1, 0.2 ]; };
S
case_ "analysis nmax" 2 "analysis.nmax" <<'S'
scenario = "@SC@";
analysis = { nmax = 0; };
S
case_ "analysis fit_n" 2 "analysis.fit_n" <<'S'
scenario = "@SC@";
analysis = { fit_n = [ 5, 2 ]; };
S
case_ "skip negative" 2 "skip" <<'S'
scenario = "@SC@";
skip = -1.0;
S
case_ "set entry" 2 "set" <<'S'
scenario = "@SC@";
set = [ "noequals" ];
S

# bounds on every count and number computed from the spec (chaos/sweep_spec.c)
case_ "9 axes" 2 "axes" <<'S'
scenario = "@SC@";
axes = ( { key = "a1"; values = [ 1 ]; }, { key = "a2"; values = [ 1 ]; }, { key = "a3"; values = [ 1 ]; },
         { key = "a4"; values = [ 1 ]; }, { key = "a5"; values = [ 1 ]; }, { key = "a6"; values = [ 1 ]; },
         { key = "a7"; values = [ 1 ]; }, { key = "a8"; values = [ 1 ]; }, { key = "a9"; values = [ 1 ]; } );
S
case_ "points beyond 10^6" 4 "more than 1000000 points" <<'S'
scenario = "@SC@";
axes = ( { key = "links.r0-r1.limit"; range = [ 1.0, 2.0 ]; steps = 1000; },
         { key = "links.r1-r2.limit"; range = [ 1.0, 2.0 ]; steps = 1000; },
         { key = "seed"; values = [ 1, 2 ]; } );
S
case_ "steps beyond 10^6" 2 "axes[0].steps" <<'S'
scenario = "@SC@";
axes = ( { key = "links.r0-r1.limit"; range = [ 1.0, 2.0 ]; steps = 1000001; } );
S
case_ "steps not an integer" 2 "axes[0].steps" <<'S'
scenario = "@SC@";
axes = ( { key = "links.r0-r1.limit"; range = [ 1.0, 2.0 ]; steps = 10.0; } );
S
case_ "runs beyond 10^6: ensemble" 5 "ensemble.size: 1000000 points x 2 engines x 3 members" <<'S'
scenario = "@SC@";
engines = "both";
axes = ( { key = "links.r0-r1.limit"; range = [ 1.0, 2.0 ]; steps = 1000; },
         { key = "links.r1-r2.limit"; range = [ 1.0, 2.0 ]; steps = 1000; } );
ensemble = { size = 3; seed = true; };
S
case_ "runs beyond 10^6: engines" 1 "engines: 1000000 points x 2 engines x 1 members" <<'S'
engines = "both"; scenario = "@SC@";
axes = ( { key = "links.r0-r1.limit"; range = [ 1.0, 2.0 ]; steps = 1000; },
         { key = "links.r1-r2.limit"; range = [ 1.0, 2.0 ]; steps = 1000; } );
S
case_ "value with a control character" 2 "axes[0].values: value 2" <<'S'
scenario = "@SC@";
axes = ( { key = "name"; values = [ "a", "b\tc" ]; } );
S
case_ "value not UTF-8" 2 "axes[0].values: value 1" < <(printf 'scenario = "@SC@";\naxes = ( { key = "name"; values = [ "caf\xe9" ]; } );\n')
case_ "ensemble size huge" 2 "ensemble.size" <<'S'
scenario = "@SC@";
ensemble = { size = 100000000000L; seed = true; };
S
case_ "log range below 0" 2 "axes[0].scale" <<'S'
scenario = "@SC@";
axes = ( { key = "links.r0-r1.limit"; range = [ -10.0, 400.0 ]; steps = 5; scale = "log"; } );
S
case_ "range to infinity" 2 "axes[0].range" <<'S'
scenario = "@SC@";
axes = ( { key = "links.r0-r1.limit"; range = [ 1.0, 1e999 ]; steps = 3; } );
S
case_ "range wider than a double" 2 "axes[0].range" <<'S'
scenario = "@SC@";
axes = ( { key = "links.r0-r1.limit"; range = [ -1e308, 1e308 ]; steps = 3; } );
S
case_ "integer range beyond 2^53" 2 "axes[0].range: integer ends beyond" <<'S'
scenario = "@SC@";
axes = ( { key = "seed"; range = [ 1L, 9223372036854775807L ]; steps = 3; } );
S
case_ "infinite value" 2 "axes[0].values: value 2: not a finite" <<'S'
scenario = "@SC@";
axes = ( { key = "links.r0-r1.limit"; values = [ 10.0, 1e999 ]; } );
S
case_ "ensemble start infinite" 2 "ensemble.start" <<'S'
scenario = "@SC@";
ensemble = { size = 1; flows = [ "tcp2" ]; start = [ 1e999 ]; };
S
case_ "ensemble start_range overflows" 3 "ensemble.start_range: member 1: start time is not a finite" <<'S'
scenario = "@SC@";
ensemble = { size = 3; flows = [ "tcp2" ]; offsets = true;
             start_range = [ -1e308, 1e308 ]; };
S
case_ "duration infinite" 2 "duration" <<'S'
scenario = "@SC@";
duration = 1e999;
S
case_ "analysis fit_n beyond int" 2 "analysis.fit_n" <<'S'
scenario = "@SC@";
analysis = { fit_n = [ 1.0, 1e300 ]; };
S
case_ "analysis fit_n beyond 64" 2 "analysis.fit_n" <<'S'
scenario = "@SC@";
analysis = { fit_n = [ 1, 65 ]; };
S
case_ "analysis fit_eps infinite" 2 "analysis.fit_eps" <<'S'
scenario = "@SC@";
analysis = { fit_eps = [ 1.0, 1e999 ]; };
S
case_ "analysis nmax not an integer" 2 "analysis.nmax" <<'S'
scenario = "@SC@";
analysis = { nmax = 2.5; };
S
case_ "analysis min_match huge" 2 "analysis.min_match" <<'S'
scenario = "@SC@";
analysis = { min_match = 100000000000L; };
S
case_ "analysis q infinite" 2 "analysis.q" <<'S'
scenario = "@SC@";
analysis = { q = [ 1e999 ]; };
S

long=$(printf 'x%.0s' $(seq 1000))
case_ "set entry over 1,000 bytes" 2 "set: entry 2: longer than 1000 bytes" <<S
scenario = "@SC@";
set = [ "seed=2", "name=$long" ];
S
# (not through a pipe: case_ must count in this shell)
case_ "65 set entries" 2 "set: at most 64" < <(
    echo 'scenario = "@SC@";'
    printf 'set = [ '
    for i in $(seq 64); do printf '"seed=%d", ' "$i"; done
    echo '"seed=65" ];'
)

# options
"$BIN" sweep /dev/null -o "$T/x" --shard 2/2 2>"$T/stderr"
rc=$?
check "--shard 2/2: exit 2" test $rc -eq 2
check "--shard 2/2: named" grep -q -- "--shard '2/2'" "$T/stderr"
"$BIN" sweep /dev/null -o "$T/x" -j 0 2>"$T/stderr"
rc=$?
check "-j 0: exit 2" test $rc -eq 2
check "-j 0: named" grep -q -- "-j '0'" "$T/stderr"

tl_done "sweep_spec.sh: $N spec cases"
