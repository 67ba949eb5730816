#!/usr/bin/env bash
# signals.sh: SIGINT, SIGTERM and SIGHUP while a command writes its outputs. Each command is
# started, signalled once its temporary output (NAME.tmp.PID) exists (a pool command: once its
# workers run), and must: exit with
# 128 + the signal; leave no NAME.tmp.PID; say in one line on stderr "interrupted by SIG...:
# nothing kept"; leave no NAME (run, model, butterfly) -- or, for a worker pool (basin,
# lyapunov), keep NAME with its finished part marked "complete": false, as
# Ctrl-C always did. An earlier finished NAME survives a signalled rerun untouched. The fast
# commands (analyze, import-ns2, export-ns2) share these code paths (cli/outdir.c, af_open)
# and are covered by tests/test_sigclean.c at exact points, since they finish too soon to be
# caught here reliably. Waiting for the temporary is synchronisation, not a timed assertion.
. "$(dirname "$0")/../lib.bash"
: "${TCPCHAOS_SRC:?}"
tl_tmpdir W signals
pids=()
# this test's own exit trap: its children first (the pids it started), then the directory
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; rm -rf "$W"' EXIT
S3=$TCPCHAOS_SRC/scenarios/paper-3tcp.cfg
num() { case $1 in INT) echo 2 ;; HUP) echo 1 ;; TERM) echo 15 ;; esac; }
# sig NAME SIG KEEP CMD...: KEEP a file name = the output must remain, that file marked
# incomplete; 0 = nothing may remain
sig() {
    local name=$1 s=$2 keep=$3 t0=$SECONDS
    shift 3
    rm -rf "$W/out" "$W"/out.tmp.* "$W/err"
    (cd "$W" && exec "$@" -o out >/dev/null 2>err) &
    local pid=$! i=0
    pids+=("$pid")
    # a pool command creates its output after the pool: signal it when its workers run
    if [ "$keep" = early ]; then
        sleep 1 # computing, before any output exists
    elif [ "$keep" != 0 ]; then
        while [ $i -lt 600 ] && [ -z "$(pgrep -P "$pid")" ]; do sleep 0.1; i=$((i + 1)); done
    else
        while [ $i -lt 600 ] && ! compgen -G "$W/out.tmp.*" >/dev/null; do sleep 0.1; i=$((i + 1)); done
    fi
    sleep 0.5
    kill -"$s" "$pid" 2>/dev/null
    wait "$pid"
    local rc=$? why=""
    [ $rc -eq $((128 + $(num "$s"))) ] || why="$why exit $rc, expected $((128 + $(num "$s")));"
    ! compgen -G "$W/out.tmp.*" >/dev/null || why="$why left $(ls -d "$W"/out.tmp.*);"
    if [ "$keep" != 0 ] && [ "$keep" != early ]; then
        grep -q '"complete": *false' "$W/out/$keep" 2>/dev/null || why="$why no partial $keep marked incomplete;"
    else
        [ ! -e "$W/out" ] || why="$why out exists;"
        [ "$(grep -c . "$W/err")" -eq 1 ] || why="$why stderr not one line: $(head -c 300 "$W/err");"
        local want="interrupted by SIG$s: nothing kept (removed out.tmp.[0-9]*)"
        [ "$keep" = early ] && want="interrupted by SIG$s: nothing kept$"
        grep -q "$want" "$W/err" ||
            why="$why message: $(head -c 200 "$W/err");"
    fi
    tl_verdict "$name SIG$s ($((SECONDS - t0)) s)" "$why"
}
sig run TERM 0 "$TCPCHAOS" run "$S3" -q
sig run INT 0 "$TCPCHAOS" run "$S3" -q
sig run HUP 0 "$TCPCHAOS" run "$S3" -q
sig model TERM 0 "$TCPCHAOS" model "$S3" --duration 2000000 -q
sig "butterfly (computing, no output yet)" HUP early "$TCPCHAOS" butterfly "$S3" --at 100 --until 20000 --no-render
sig "lyapunov (pool: partial kept)" INT lyapunov.json "$TCPCHAOS" lyapunov "$S3" --duration 5000 --bases 40 --spacing 100 --no-render
sig "basin (pool: partial kept)" TERM basin.json "$TCPCHAOS" basin "$S3" --at 120 --radius 0.01 --grid 9 --workers 2 --no-render
sig "basin (pool: partial kept)" HUP basin.json "$TCPCHAOS" basin "$S3" --at 120 --radius 0.01 --grid 9 --workers 2 --no-render
# an earlier finished output survives a signalled rerun, byte for byte
rm -rf "$W/out"
"$TCPCHAOS" run "$S3" --duration 50 -q -o "$W/out" && cp -r "$W/out" "$W/before"
(cd "$W" && exec "$TCPCHAOS" run "$S3" -q -o out 2>err) &
pid=$!
pids+=("$pid")
i=0
while [ $i -lt 600 ] && ! compgen -G "$W/out.tmp.*" >/dev/null; do sleep 0.1; i=$((i + 1)); done
sleep 0.5
kill -TERM $pid
wait $pid
rc=$?
if [ $rc -eq 143 ] && diff -r "$W/before" "$W/out" >/dev/null && ! compgen -G "$W/out.*" >/dev/null; then
    ok "the earlier output survives"
else
    bad "the earlier output: exit $rc, $(ls -A "$W")"
fi
tl_done
