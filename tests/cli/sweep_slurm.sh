#!/usr/bin/env bash
# tests/cli/sweep_slurm.sh: scripts/slurm/sweep.sbatch on a REAL single-node Slurm cluster started
# for the test: munged, slurmctld and slurmd as root (ProctrackType=proctrack/linuxproc,
# TaskPlugin=task/none), every state, spool, socket and log under a temporary directory. A job
# array of 3 shards and the dependent merge job; the merged table must equal a local run of the
# same spec byte for byte. Only the daemons this test started are stopped, by pid. When they
# cannot start here the test says why and exits 77 (ctest: skipped, not passed).
. "$(dirname "$0")/../lib.bash"
skip() { tl_skip "$@"; }
[ "$(id -u)" -eq 0 ] || skip "needs root to start slurmd (uid $(id -u))"
for p in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
    command -v $p >/dev/null || skip "$p not installed (apt-get install slurm-wlm munge)"
done
T=$(mktemp -d /tmp/tcpchaos-slurm.XXXXXX)
chmod 755 "$T"
pids=()
cleanup() {
    local p
    for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
    for p in "${pids[@]}"; do
        for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
        kill -9 "$p" 2>/dev/null
    done
    rm -rf "$T"
}
trap cleanup EXIT
log() { echo "--- $1"; tail -n 20 "$1" 2>/dev/null; }

# munge: its own key, socket and files
mkdir -p "$T/munge" && chmod 711 "$T/munge"
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none && chmod 400 "$T/munge/munge.key"
munged -F -f --key-file="$T/munge/munge.key" --socket="$T/munge/sock" --pid-file="$T/munge/pid" \
    --log-file="$T/munge/log" --seed-file="$T/munge/seed" >"$T/munge/out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$T/munge/sock" ] && break; sleep 0.1; done
[ -S "$T/munge/sock" ] || { log "$T/munge/log"; skip "munged did not start"; }

host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
mkdir -p "$T/state" "$T/spool" "$T/work"
cat >"$T/slurm.conf" <<CONF
ClusterName=tcpchaos-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge/sock
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$T/slurm.conf
slurmctld -D -i -f "$SLURM_CONF" >"$T/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$T/slurmd.out" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 150); do
    state=$(sinfo -h -N -o %t 2>/dev/null | head -1)
    case "$state" in idle*|mix*|alloc*) up=1; break ;; esac
    sleep 0.2
done
if [ $up -eq 0 ]; then
    log "$T/slurmctld.log"; log "$T/slurmd.log"; log "$T/slurmctld.out"; log "$T/slurmd.out"
    skip "the single-node Slurm cluster did not come up (node state '${state:-none}')"
fi
echo "slurm up: node $host ($state), port $port"

cat >"$T/spec.cfg" <<CFG
scenario = "$SRC/scenarios/paper-3tcp.cfg";
duration = 800.0;
skip = 50.0;
engines = "both";
axes = ( { key = "links.r0-r1.limit"; values = [ 30, 50, 70, 90 ]; } );
ensemble = { size = 2; flows = [ "tcp2" ]; start = [ 0.01, 0.2 ]; };
CFG
"$TCPCHAOS" sweep "$T/spec.cfg" -o "$T/local" -q --no-render -j 1 || { echo "FAIL: local sweep"; exit 1; }

cd "$T/work"
ids=$(TCPCHAOS=$TCPCHAOS bash "$SRC/scripts/slurm/submit.sh" 3 --chdir="$T/work" \
    "$T/spec.cfg" "$T/out" 2>"$T/submit.err")
[ -n "$ids" ] || { cat "$T/submit.err"; echo "FAIL: submit"; exit 1; }
read -r array merge <<<"$ids"
echo "submitted array $array, merge $merge"
done_=0
for _ in $(seq 600); do # at most 120 s
    st=$(scontrol show job "$merge" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -1)
    case "$st" in JobState=COMPLETED|JobState=FAILED|JobState=CANCELLED|JobState=TIMEOUT|JobState=NODE_FAIL|JobState=OUT_OF_MEMORY) done_=1; break ;; esac
    sleep 0.2
done
[ $done_ -eq 1 ] || { squeue; log "$T/slurmctld.log"; echo "FAIL: merge job not finished after 120 s ($st)"; exit 1; }
for f in "$T"/work/*.out; do echo "--- $(basename "$f")"; cat "$f"; done
check "merge job completed ($st)" test "$st" = JobState=COMPLETED
tasks=$(scontrol show job "$array" 2>/dev/null | grep -c 'JobState=COMPLETED')
check "3 of 3 array tasks completed ($tasks)" test "$tasks" -eq 3
for s in 0 1 2; do
    check "shard-$s written by its array task" grep -q "\"index\": $s" "$T/out/shard-$s/sweep.json"
done
for f in results.csv results.json; do
    check "merged $f == local $f" cmp -s "$T/local/$f" "$T/out/merged/$f"
done
tl_done
