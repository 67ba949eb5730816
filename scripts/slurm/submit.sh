#!/usr/bin/env bash
# submit.sh: submit a sweep to Slurm as N array tasks plus the dependent merge; prints both job
# ids. Extra sbatch options (partition, time, --cpus-per-task) go before SPEC.
#   scripts/slurm/submit.sh N [SBATCH_OPTIONS...] SPEC DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
n=${1:?usage: submit.sh N [sbatch options...] SPEC DIR}
shift
[ $# -ge 2 ] || { echo "usage: submit.sh N [sbatch options...] SPEC DIR" >&2; exit 2; }
dir=${*: -1}
spec=${*: -2:1}
opts=("${@:1:$#-2}")
mkdir -p "$dir"
array=$(sbatch --parsable "${opts[@]}" --array=0-$((n - 1)) "$here/sweep.sbatch" "$spec" "$dir")
merge=$(sbatch --parsable "${opts[@]}" --dependency=afterok:"${array%%;*}" \
    "$here/sweep.sbatch" --merge "$dir")
echo "$array $merge"
