#!/usr/bin/env bash
# tests/cli/run.sh: `tcpchaos run` end to end, as a user runs it.
#  - two runs of the same scenario give byte-identical losses.csv and cwnd.csv (--cwnd every),
#    and summary.json identical except the "timing" object;
#  - --duration, --set, --cwnd DT, --cwnd every, --ns2-trace do what they say;
#  - outputs appear only under their final name (never half-written; no temporaries left);
#  - statistics in summary.json agree with losses.csv and with each other.
. "$(dirname "$0")/../lib.bash"
BIN=$TCPCHAOS
cd "$SRC" || exit 1
tl_tmpdir T run

# json FILE EXPR: evaluate a python expression on the parsed summary (j)
json() { python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"; }
no_timing() { python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); j.pop("timing"); print(json.dumps(j, sort_keys=True))' "$1"; }
differ() { ! cmp -s "$1" "$2"; }
no_temps() { [ -z "$(find "$T" -name '*.tmp.*' -o -name '*.old.*' | head -1)" ]; }

SC=scenarios/paper-3tcp.cfg

# ---- 1. reproducibility ----
"$BIN" run "$SC" -o "$T/a" --duration 200 --cwnd every -q; rc=$?
check "run a exits 0" [ $rc -eq 0 ]
"$BIN" run "$SC" -o "$T/b" --duration 200 --cwnd every -q; rc=$?
check "run b exits 0" [ $rc -eq 0 ]
for f in losses.csv cwnd.csv summary.json; do
  check "run a wrote $f" [ -s "$T/a/$f" ]
done
check "losses.csv byte-identical" cmp -s "$T/a/losses.csv" "$T/b/losses.csv"
check "cwnd.csv byte-identical" cmp -s "$T/a/cwnd.csv" "$T/b/cwnd.csv"
check "summary.json has a timing object" [ "$(json "$T/a/summary.json" "sorted(j['timing'])")" = "['events_per_second', 'wall_seconds']" ]
check "summary.json identical but for timing" [ "$(no_timing "$T/a/summary.json")" = "$(no_timing "$T/b/summary.json")" ]
check "losses.csv header" [ "$(head -1 "$T/a/losses.csv")" = "time,flow,seqno,node,link,w1,w2,w3" ]
check "cwnd.csv (every) header" [ "$(head -1 "$T/a/cwnd.csv")" = "time,flow,cwnd,ssthresh" ]
check "no temporaries left" no_temps

# ---- 2. summary.json agrees with losses.csv and adds up ----
nloss=$(($(wc -l < "$T/a/losses.csv") - 1))
check "summary losses = rows of losses.csv ($nloss)" [ "$(json "$T/a/summary.json" "j['losses']")" = "$nloss" ]
check "losses.csv is not empty" [ "$nloss" -gt 50 ]
check "sum of flow drops = losses" [ "$(json "$T/a/summary.json" "sum(f['drops'] for f in j['flows'])")" = "$nloss" ]
check "sum of queue data_drops = losses" [ "$(json "$T/a/summary.json" "sum(q['data_drops'] for q in j['queues'])")" = "$nloss" ]
for k in 1 2 3; do
  n=$(awk -F, -v k=$k 'NR>1 && $2==k' "$T/a/losses.csv" | wc -l)
  check "flow $k drops = its rows in losses.csv ($n)" [ "$(json "$T/a/summary.json" "j['flows'][$k-1]['drops']")" = "$n" ]
done
check "losses.csv in time order" awk -F, 'NR>2 && $1+0 < prev {exit 1} {prev=$1+0}' "$T/a/losses.csv"
check "throughput shares sum to 1" [ "$(json "$T/a/summary.json" "round(sum(f['throughput_share'] for f in j['flows']), 12)")" = "1.0" ]
check "loss_rate = drops/packets_sent" [ "$(json "$T/a/summary.json" "all(abs(f['loss_rate'] - f['drops']/f['packets_sent']) < 1e-15 for f in j['flows'])")" = "True" ]
check "total throughput <= the 1 Mb/s line's payload rate" [ "$(json "$T/a/summary.json" "sum(f['throughput_bps'] for f in j['flows']) <= 1e6*512/552")" = "True" ]
check "acked <= packets sent - retransmits" [ "$(json "$T/a/summary.json" "all(f['acked'] <= f['packets_sent'] - f['retransmits'] for f in j['flows'])")" = "True" ]
check "complete, sim_seconds = duration" [ "$(json "$T/a/summary.json" "(j['complete'], j['sim_seconds'], j['duration_s'])")" = "(True, 200.0, 200.0)" ]
check "loss_surface.Q = B + C0*T0/P + C0*sum(Ti)/(N*P)" [ "$(json "$T/a/summary.json" "(lambda s: abs(s['Q'] - (s['B'] + s['C0_bps']/8*s['T0_s']/s['P_bytes'] + s['C0_bps']/8*sum(s['Ti_s'])/(3*s['P_bytes']))) < 1e-9)(j['loss_surface'])")" = "True" ]
# (the ssthresh column may show 0 or 1 on a reduction row: it is ssthresh_ at the instant cwnd_
# changes, before slowdown() clamps it to 2, exactly as ns-2's own trace orders them)
check "cwnd.csv ssthresh column never negative" awk -F, 'NR>1 && $4 < 0 {exit 1}' "$T/a/cwnd.csv"
check "cwnd.csv rows in time order" awk -F, 'NR>2 && $1+0 < prev {exit 1} {prev=$1+0}' "$T/a/cwnd.csv"

# ---- 3. --duration ----
"$BIN" run "$SC" -o "$T/d" --duration 50 -q; rc=$?
check "--duration 50 exits 0" [ $rc -eq 0 ]
check "--duration 50: duration_s and sim_seconds" [ "$(json "$T/d/summary.json" "(j['duration_s'], j['sim_seconds'], j['complete'])")" = "(50.0, 50.0, True)" ]
check "--duration 50: last loss before 50 s" awk -F, 'NR>1 && $1+0 > 50 {exit 1}' "$T/d/losses.csv"
check "--duration 50: losses are a prefix of the 200 s run's" cmp -s "$T/d/losses.csv" <(awk -F, 'NR==1 || $1+0 <= 50' "$T/a/losses.csv")
check "--duration: no cwnd.csv unless asked" [ ! -e "$T/d/cwnd.csv" ]
check "--duration changes the scenario hash" [ "$(json "$T/d/summary.json" "j['scenario']['hash']")" != "$(json "$T/a/summary.json" "j['scenario']['hash']")" ]

# --duration S and --set of a time must work whatever number type the file happens to use:
# `duration = 10;` is an integer to libconfig, yet --duration 2.5 is a valid duration.
cat > "$T/int.cfg" <<'CFG'
name = "int";
duration = 10;
links = ( { from = "a"; to = "b"; rate = "1Mb"; delay = "10ms"; } );
flows = ( { name = "f1"; from = "a"; to = "b"; start = 0; } );
CFG
"$BIN" run "$T/int.cfg" -o "$T/i1" --duration 2.5 -q 2>"$T/i1.err"; rc=$?
check "--duration 2.5 on a file with 'duration = 10;' exits 0 ($rc: $(head -c 200 "$T/i1.err"))" [ $rc -eq 0 ]
[ $rc -eq 0 ] && check "--duration 2.5 on an integer duration: duration_s 2.5" [ "$(json "$T/i1/summary.json" "j['duration_s']")" = "2.5" ]
"$BIN" run "$T/int.cfg" -o "$T/i2" --set flows.f1.start=0.5 -q 2>"$T/i2.err"; rc=$?
check "--set flows.f1.start=0.5 on 'start = 0;' exits 0 ($rc: $(head -c 200 "$T/i2.err"))" [ $rc -eq 0 ]
"$BIN" run "$T/int.cfg" -o "$T/i3" --duration 3 -q; rc=$?
check "--duration 3 on an integer duration exits 0" [ $rc -eq 0 ]

# ---- 4. --set ----
"$BIN" run "$SC" -o "$T/s" --duration 50 --set links.r0-r1.limit=50 --set flows.tcp2.start=0.5 --set tcp.precisionReduce_=true -q; rc=$?
check "--set exits 0" [ $rc -eq 0 ]
check "--set links.r0-r1.limit=50 reaches the queue" [ "$(json "$T/s/summary.json" "(j['queues'][0]['link'], j['queues'][0]['limit'], j['loss_surface']['B'])")" = "('r0-r1', 50, 50)" ]
check "--set: max occupancy <= limit-1" [ "$(json "$T/s/summary.json" "j['queues'][0]['max_occupancy']")" = "49" ]
check "--set changes the losses" differ "$T/s/losses.csv" "$T/d/losses.csv"
check "--set: no loss of tcp2 before it starts at 0.5 s" awk -F, 'NR>1 && $2==2 && $1+0 < 0.5 {exit 1}' "$T/s/losses.csv"

# ---- 5. --cwnd DT ----
"$BIN" run "$SC" -o "$T/g" --duration 20 --cwnd 0.1 -q; rc=$?
check "--cwnd 0.1 exits 0" [ $rc -eq 0 ]
check "--cwnd 0.1: header time,w1,w2,w3" [ "$(head -1 "$T/g/cwnd.csv")" = "time,w1,w2,w3" ]
rows=$(($(wc -l < "$T/g/cwnd.csv") - 1))
check "--cwnd 0.1: 200 or 201 rows in 20 s ($rows)" [ "$rows" -ge 200 ] && [ "$rows" -le 201 ]
check "--cwnd 0.1: rows exactly every 0.1 s from 0" awk -F, 'NR>1 { want = sprintf("%.9f", (NR-2)/10); if ($1 != want) { print "row " NR ": " $1 " != " want > "/dev/stderr"; exit 1 } }' "$T/g/cwnd.csv"
check "--cwnd 0.1: 4 columns" awk -F, 'NF != 4 {exit 1}' "$T/g/cwnd.csv"
# the grid samples the same windows the change trace records
"$BIN" run "$SC" -o "$T/e" --duration 20 --cwnd every -q
check "--cwnd 0.1 samples agree with --cwnd every" python3 - "$T/g/cwnd.csv" "$T/e/cwnd.csv" <<'PY'
import csv, sys, bisect
grid = list(csv.reader(open(sys.argv[1])))[1:]
ev = list(csv.reader(open(sys.argv[2])))[1:]
series = {1: [], 2: [], 3: []}
for t, f, w, _ in ev:
    series[int(f)].append((int(t.replace('.', '')), float(w)))
for row in grid[1:]:
    t = int(row[0].replace('.', ''))
    for f in (1, 2, 3):
        s = series[f]
        i = bisect.bisect_right([x[0] for x in s], t) - 1
        if i >= 0 and abs(s[i][1] - float(row[f])) > 0:
            print("t=%s flow %d: grid %s, trace %s" % (row[0], f, row[f], s[i][1]), file=sys.stderr)
            sys.exit(1)
PY

# ---- 6. --ns2-trace ----
"$BIN" run "$SC" -o "$T/n" --duration 20 --ns2-trace "$T/trace.tr" -q; rc=$?
check "--ns2-trace exits 0" [ $rc -eq 0 ]
check "--ns2-trace file written" [ -s "$T/trace.tr" ]
check "--ns2-trace: only + - r d lines" awk '$1 !~ /^[-+rd]$/ {exit 1}' "$T/trace.tr"
check "--ns2-trace: 12 fields per line" awk 'NF != 12 {exit 1}' "$T/trace.tr"
ntr=$(awk '$1=="d" && $5=="tcp"' "$T/trace.tr" | wc -l)
nl=$(($(wc -l < "$T/n/losses.csv") - 1))
check "--ns2-trace: data drops ($ntr) = losses.csv rows ($nl)" [ "$ntr" -eq "$nl" ]
# per hop (from, to, uid): "+" first, then exactly one of "-" or "d"; "r" only after "-"; at
# the end at most the queues' capacity is left unresolved
check "--ns2-trace: + then one of - or d, r after -, per packet and hop" awk '
  { k = $3 " " $4 " " $12 }
  $1 == "+" { if (k in st) { print "twice +: " $0 > "/dev/stderr"; exit 1 } st[k] = "+"; next }
  $1 == "-" || $1 == "d" { if (st[k] != "+") { print "no +: " $0 > "/dev/stderr"; exit 1 } st[k] = $1; next }
  $1 == "r" { if (st[k] != "-") { print "r before -: " $0 > "/dev/stderr"; exit 1 } st[k] = "r"; next }
  END { for (k in st) if (st[k] == "+") open++; if (open > 450) { print open " unresolved" > "/dev/stderr"; exit 1 } }' "$T/trace.tr"
# ns-2's Trace::format prints BaseTrace::round(t) = floor(t*1e6+0.5)/1e6 with %.15g: at most 6
# decimals (docs/ns2-compatibility.md section 3); 552 B at 10 Mb/s is 441.6 us, so unrounded
# times would show a 7th decimal
check "--ns2-trace: times rounded to the microsecond as ns-2 prints them" awk '{ n = split($2, a, "."); if (n == 2 && length(a[2]) > 6) { print "line " NR ": " $0 > "/dev/stderr"; exit 1 } }' "$T/trace.tr"
check "--ns2-trace: time order" awk 'NR>1 && $2+0 < prev {exit 1} {prev=$2+0}' "$T/trace.tr"
check "--ns2-trace: losses unchanged by tracing" cmp -s "$T/n/losses.csv" <(awk -F, 'NR==1 || $1+0 <= 20' "$T/a/losses.csv")
check "--ns2-trace: no temporaries left" no_temps

# ---- 7. outputs appear only under the final name ----
mkdir -p "$T/w"
"$BIN" run "$SC" -o "$T/w/final" --duration 20000 -q & pid=$!
seen_tmp=0 seen_partial=0
while kill -0 $pid 2>/dev/null; do
  if [ -e "$T/w/final" ] && [ ! -e "$T/w/final/summary.json" ]; then seen_partial=1; fi
  ls "$T/w" | grep -q '^final\.tmp\.' && seen_tmp=1
  sleep 0.01
done
wait $pid; rc=$?
check "long run exits 0" [ $rc -eq 0 ]
check "final name never seen without summary.json" [ $seen_partial -eq 0 ]
check "run directory complete" [ -s "$T/w/final/losses.csv" ] && [ -s "$T/w/final/summary.json" ]
check "only the final directory remains" [ "$(ls "$T/w")" = "final" ]
[ $seen_tmp -eq 1 ] && ok "(the temporary directory was observed while running)"
# re-running into an earlier output replaces it, leaving nothing behind (a foreign file in it
# makes it the user's: tests/cli/outdir.sh)
ino=$(stat -c %i "$T/a/losses.csv")
"$BIN" run "$SC" -o "$T/a" --duration 200 --cwnd every -q; rc=$?
check "re-run into an existing directory exits 0" [ $rc -eq 0 ]
check "re-run replaced the directory" [ "$(stat -c %i "$T/a/losses.csv")" != "$ino" ]
check "re-run: same losses" cmp -s "$T/a/losses.csv" "$T/b/losses.csv"
check "re-run: no temporaries left" no_temps
# -o naming something that is not a run directory must not destroy it (a typo such as
# `-o ~/papers` must not delete a directory of the user's files, nor `-o notes.txt` a file)
mkdir -p "$T/user"; echo "keep me" > "$T/user/precious.txt"
"$BIN" run "$SC" -o "$T/user" --duration 5 -q 2>/dev/null; rc=$?
check "-o an existing non-run directory: its files survive (exit $rc)" [ -f "$T/user/precious.txt" ]
echo "keep me" > "$T/notes.txt"
"$BIN" run "$SC" -o "$T/notes.txt" --duration 5 -q 2>/dev/null; rc=$?
check "-o an existing regular file: the file survives (exit $rc)" [ -f "$T/notes.txt" ] && grep -qs "keep me" "$T/notes.txt"
# a run that fails at start-up (unwritable ns-2 trace) leaves nothing
"$BIN" run "$SC" -o "$T/f" --duration 20 --ns2-trace "$T/nonexistent/dir/trace.tr" -q 2>"$T/f.err"; rc=$?
check "unwritable --ns2-trace: exit 1 ($rc)" [ $rc -eq 1 ]
check "unwritable --ns2-trace: no output directory" [ ! -e "$T/f" ]
check "unwritable --ns2-trace: message names the file" grep -q "nonexistent/dir/trace.tr" "$T/f.err"
check "unwritable --ns2-trace: no temporaries left" no_temps

# ---- 8. stdout ----
out=$("$BIN" run "$SC" -o "$T/q" --duration 10 -q)
check "-q prints nothing" [ -z "$out" ]
out=$("$BIN" run "$SC" -o "$T/v" --duration 10)
check "without -q: per-flow table" grep -q '^tcp3 ' <<<"$out"
"$BIN" run --help >/dev/null; rc=$?
check "--help exits 0" [ $rc -eq 0 ]
"$BIN" run "$SC" --bogus-option 2>/dev/null; rc=$?
check "unknown option exits 2" [ $rc -eq 2 ]
"$BIN" run 2>/dev/null; rc=$?
check "no scenario exits 2" [ $rc -eq 2 ]

tl_done
