#!/usr/bin/env bash
# sweep.sbatch: a tcpchaos sweep as a Slurm job array, one shard per array task, then a
# dependent merge job (docs/sweeps.md "Slurm"). Submit both with scripts/slurm/submit.sh, or:
#
#   jid=$(sbatch --parsable --array=0-$((N-1)) scripts/slurm/sweep.sbatch SPEC DIR)
#   sbatch --dependency=afterok:$jid scripts/slurm/sweep.sbatch --merge DIR
#
# Array task I of N runs `tcpchaos sweep SPEC -o DIR/shard-I --shard I/N` (-j from
# --cpus-per-task); the merge job writes DIR/merged from DIR/shard-*, byte-identical to one
# `tcpchaos sweep SPEC` on one machine. A requeued or resubmitted task resumes its shard. DIR
# must be on a filesystem every node sees. $TCPCHAOS names the binary (default: tcpchaos).
#SBATCH --job-name=tcpchaos-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=tcpchaos-sweep-%A_%a.out
set -euo pipefail
bin=${TCPCHAOS:-tcpchaos}
if [ "${1:-}" = "--merge" ]; then
    dir=${2:?usage: sweep.sbatch --merge DIR}
    shopt -s nullglob
    shards=("$dir"/shard-*)
    [ ${#shards[@]} -gt 0 ] || { echo "sweep.sbatch: no $dir/shard-* to merge" >&2; exit 2; }
    exec "$bin" sweep merge -o "$dir/merged" "${shards[@]}"
fi
spec=${1:?usage: sweep.sbatch SPEC DIR (as an array job)}
dir=${2:?usage: sweep.sbatch SPEC DIR (as an array job)}
: "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=0-\$((N-1)) ...}"
n=${SLURM_ARRAY_TASK_COUNT:?}
if [ "${SLURM_ARRAY_TASK_MIN:-0}" != 0 ] || [ "${SLURM_ARRAY_TASK_MAX:-$((n - 1))}" != $((n - 1)) ]; then
    echo "sweep.sbatch: the array must be 0-$((n - 1)) (one shard per task)" >&2
    exit 2
fi
mkdir -p "$dir"
exec "$bin" sweep "$spec" -o "$dir/shard-$SLURM_ARRAY_TASK_ID" --shard "$SLURM_ARRAY_TASK_ID/$n" \
    -j "${SLURM_CPUS_PER_TASK:-1}"
