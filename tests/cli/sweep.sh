#!/usr/bin/env bash
# tests/cli/sweep.sh: `tcpchaos sweep` end to end on tiny specs: the table's rows, runs shared
# by identical points, a rerun that runs nothing and writes the same bytes, Ctrl-C and resume
# (byte-identical to an uninterrupted sweep), failed runs recorded and the exit status 3, a
# crashed worker a failed point (the sweep goes on; a rerun retries it),
# --shard + merge identical to one run, merge refusing foreign shards, the output-directory
# guard.
. "$(dirname "$0")/../lib.bash"
tl_tmpdir work sweep
same() { cmp -s "$1/results.csv" "$2/results.csv" && cmp -s "$1/results.json" "$2/results.json"; }
sw() { "$TCPCHAOS" sweep "$@" --no-render; }

cat >"$work/a.cfg" <<CFG
scenario = "$SRC/scenarios/paper-3tcp.cfg";
duration = 1000.0;
skip = 50.0;
engines = "both";
set = [ "model.preset=best" ];
axes = ( { key = "links.r0-r1.limit"; values = [ 30, 60 ]; },
         { key = "model.rto"; values = [ 1.0, 1.5 ]; } );
ensemble = { size = 2; flows = [ "tcp2" ]; start = [ 0.01, 0.2 ]; };
CFG
sw "$work/a.cfg" -o "$work/a" -j 2 >"$work/out" 2>"$work/err"
check "sweep exit 0" test $? -eq 0
check "csv: header + 4 points x 2 engines" test "$(wc -l <"$work/a/results.csv")" -eq 9
check "csv header" grep -q '^point,"links.r0-r1.limit","model.rto",engine,members,ok,failed,missing,winner' "$work/a/results.csv"
check "model rows carry rel_K1" grep -q ',rel_K0,rel_K1,rel_K2,rel_D0,rel_D2,d_winner_share,same_winner,error$' "$work/a/results.csv"
# packet runs do not depend on model.rto: 2 limits x 2 members packet + 4 points x 2 model
check "identical points run once" test "$(ls "$work/a/runs" | wc -l)" -eq 12
check "16 runs planned, 12 distinct" grep -q '^12 runs: 0 done before, 12 ran' "$work/out"
check "winner tcp3 everywhere" test "$(grep -c ',"tcp3",' "$work/a/results.csv")" -eq 8
check "results.json via jansson" python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert len(d['points'])==4 and d['totals']['ok']==16" "$work/a/results.json"
check "K1 measured" python3 -c "
import json,sys; d=json.load(open(sys.argv[1]))
for p in d['points']:
    for e in ('packet','model'):
        k=p['engines'][e]['K1']; assert 0.3<k['mean']<1.2 and k['sd'] is not None, k
    assert p['engines']['model']['vs_packet']['rel_K1'] is not None" "$work/a/results.json"
check "run dirs are analysable" test -f "$work/a/runs/$(ls "$work/a/runs" | head -1)/analysis/analysis.json"

cp -r "$work/a" "$work/a0"
sw "$work/a.cfg" -o "$work/a" -j 2 >"$work/out" 2>&1
check "rerun runs nothing" grep -q '^12 runs: 12 done before, 0 ran' "$work/out"
check "rerun: same bytes" same "$work/a" "$work/a0"

# figures: a 2-D sweep gets K1 heat maps and the validity map, rendered by gnuplot
"$TCPCHAOS" sweep "$work/a.cfg" -o "$work/a" -q 2>"$work/err"
for f in k1_packet k1_model validity; do
    check "figure $f.gp" test -s "$work/a/figures/$f.gp"
    if command -v gnuplot >/dev/null; then check "figure $f.png rendered" test -s "$work/a/figures/$f.png"; fi
done
check "figure data: 4 points" test "$(grep -c '^[0-9]' "$work/a/figures/data.csv")" -eq 4
check "figures: table unchanged" same "$work/a" "$work/a0"

# Ctrl-C in the middle, then resume: the same table as the uninterrupted sweep
sed 's/duration = 1000.0;/duration = 2000.0;/' "$work/a.cfg" >"$work/b.cfg"
sw "$work/b.cfg" -o "$work/full" -j 2 -q 2>/dev/null
sw "$work/b.cfg" -o "$work/cut" -j 1 -q 2>"$work/err" &
pid=$!
for _ in $(seq 200); do
    [ "$(ls "$work/cut/runs" 2>/dev/null | grep -vc tmp)" -ge 2 ] && break
    sleep 0.05
done
kill -INT $pid
wait $pid
rc=$?
check "interrupted: exit 130 (or finished first: 0)" test $rc -eq 130 -o $rc -eq 0
check "interrupted: no temporary directories" test -z "$(find "$work/cut" -name '*.tmp.*')"
sw "$work/b.cfg" -o "$work/cut" -j 2 -q 2>/dev/null
check "resumed: exit 0" test $? -eq 0
check "resumed: byte-identical to the uninterrupted sweep" same "$work/cut" "$work/full"

# a failing point is recorded and the sweep goes on; exit 3; rerun: the same table
cat >"$work/f.cfg" <<CFG
scenario = "$SRC/scenarios/paper-3tcp.cfg";
engines = "model";
skip = 20.0;
axes = ( { key = "duration"; values = [ 10.0, 600.0 ]; } );
CFG
sw "$work/f.cfg" -o "$work/f" -q 2>"$work/err"
check "some failed: exit 3" test $? -eq 3
check "failure recorded with its error" grep -q '^0,"10",model,1,0,1,0,.*"analysis: 0 loss events after the 20 s transient: need at least 2"$' "$work/f/results.csv"
check "the other point ran" grep -q '^1,"600",model,1,1,0,0,"tcp3"' "$work/f/results.csv"
check "1-D figure: invariants.gp" grep -q 'yerrorlines' "$work/f/figures/invariants.gp"
if command -v gnuplot >/dev/null; then # one member: the winner's share has no error bar
    check "1-D figure of one member renders" bash -c "cd '$work/f/figures' && gnuplot invariants.gp 2>/dev/null && test -s invariants.svg"
fi
cp -r "$work/f" "$work/f0"
sw "$work/f.cfg" -o "$work/f" -q 2>/dev/null
check "rerun with failures: same bytes" same "$work/f" "$work/f0"

# a crashed worker fails its point only (TCPCHAOS_TEST_SWEEP_ABORT=1: every run of point 1
# aborts its worker midway): recorded with the signal, a new worker runs the rest (-j 1: the
# only worker died), exit 3, nothing temporary left; a rerun retries the point and ends with
# the table of a sweep that never crashed
cat >"$work/c.cfg" <<CFG
scenario = "$SRC/scenarios/paper-3tcp.cfg";
engines = "model";
duration = 600.0;
skip = 20.0;
axes = ( { key = "model.rto"; values = [ 1.0, 1.5, 2.0 ]; } );
CFG
sw "$work/c.cfg" -o "$work/c0" -q 2>/dev/null
TCPCHAOS_TEST_SWEEP_ABORT=1 sw "$work/c.cfg" -o "$work/c" -j 1 -q 2>"$work/err"
check "crashed worker: exit 3" test $? -eq 3
check "crash recorded with its signal" grep -q '^1,[^,]*,model,1,0,1,0,.*"worker killed by signal 6 (SIGABRT)"$' "$work/c/results.csv"
check "the points around it ran" test "$(grep -c '^[02],[^,]*,model,1,1,0,0,' "$work/c/results.csv")" -eq 2
check "crash: no temporary directories" test -z "$(find "$work/c" -name '*.tmp.*')"
sw "$work/c.cfg" -o "$work/c" -q 2>"$work/out"
check "rerun after a crash: exit 0" test $? -eq 0
check "rerun after a crash: the table of a clean sweep" same "$work/c" "$work/c0"

# shards and merge
for i in 0 1 2; do sw "$work/a.cfg" -o "$work/s$i" --shard $i/3 -q 2>/dev/null; done
check "shard 1/3 ran only its points" test "$(wc -l <"$work/s1/results.csv")" -eq 3
"$TCPCHAOS" sweep merge -o "$work/m" "$work/s2" "$work/s0" "$work/s1" --no-render -q
check "merge: exit 0" test $? -eq 0
check "merge: byte-identical to the single run" same "$work/m" "$work/a0"
"$TCPCHAOS" sweep merge -o "$work/m2" "$work/s0" "$work/s1" -q 2>"$work/err"
check "merge: missing shard refused" test $? -eq 2
check "merge: says which" grep -q 'shard 2/3 is missing' "$work/err"
sw "$work/b.cfg" -o "$work/t1" --shard 1/3 -q 2>/dev/null
"$TCPCHAOS" sweep merge -o "$work/m3" "$work/s0" "$work/t1" "$work/s2" -q 2>"$work/err"
check "merge: other spec refused" test $? -eq 2
check "merge: says different sweeps" grep -q 'shards of different sweeps' "$work/err"
check "merge: nothing written when refused" test ! -e "$work/m3"

# the output-directory guard
mkdir "$work/mine" && echo data >"$work/mine/notes.txt"
sw "$work/a.cfg" -o "$work/mine" -q 2>"$work/err"
check "foreign directory: exit 2" test $? -eq 2
check "foreign directory untouched" test "$(ls "$work/mine")" = notes.txt
echo extra >"$work/a/user.txt"
sw "$work/a.cfg" -o "$work/a" -q 2>"$work/err"
check "a sweep dir with a user's file: exit 2" test $? -eq 2
check "user's file kept" test -f "$work/a/user.txt"

tl_done
