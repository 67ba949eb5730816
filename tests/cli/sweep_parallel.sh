#!/usr/bin/env bash
# tests/cli/sweep_parallel.sh: the GNU parallel one-liner of docs/sweeps.md, run locally: three
# shards in parallel, then the merge; the merged table equals a single run byte for byte.
. "$(dirname "$0")/../lib.bash"
command -v parallel >/dev/null || tl_skip "GNU parallel not installed (apt-get install parallel)"
tl_tmpdir T sweep-parallel
cat >"$T/spec.cfg" <<CFG
scenario = "$SRC/scenarios/paper-2tcp.cfg";
duration = 1000.0;
skip = 50.0;
engines = "model";
axes = ( { key = "links.r0-r1.limit"; range = [ 20, 80 ]; steps = 4; },
         { key = "model.preset"; values = [ "best", "paper" ]; } );
CFG
"$TCPCHAOS" sweep "$T/spec.cfg" -o "$T/one" -q --no-render -j 1 || exit 1
# the documented one-liner (docs/sweeps.md), with -j 1 per shard
parallel --will-cite "$TCPCHAOS" sweep "$T/spec.cfg" -o "$T/shard-{}" --shard {}/3 -j 1 -q \
    --no-render ::: 0 1 2 && "$TCPCHAOS" sweep merge -o "$T/merged" "$T"/shard-* -q --no-render
rc=$?
check "parallel + merge exit 0 (exit $rc)" test $rc -eq 0
for f in results.csv results.json; do
    check "$f identical" cmp -s "$T/one/$f" "$T/merged/$f"
done
check "8 rows" test "$(wc -l <"$T/merged/results.csv")" -eq 9
tl_done
