#!/usr/bin/env bash
# tests/fuzz/run.sh HARNESS SECONDS    a fuzzing campaign of SECONDS on one harness
# tests/fuzz/run.sh HARNESS --runs N   the bounded ctest: every committed input once, then N
#                                      generated inputs (fixed -seed), under ASan + UBSan
# HARNESS: scenario, losses, summary, rundir, ns2trace, sweep, sweepstate
# (tests/fuzz/fuzz_HARNESS.c). The harnesses come from the clang build (cmake -B build-fuzz
# -DCMAKE_C_COMPILER=clang -DTCPCHAOS_FUZZ=ON; cmake --build build-fuzz --target
# fuzz_harnesses), found in
# $TCPCHAOS_FUZZ_BUILD (default SRC/build-fuzz). Without it: exit 77 (skipped; ./run-tests builds
# it and fails on a skip). Inputs: tests/fuzz/corpus/HARNESS (seeds) and tests/fuzz/regress/HARNESS
# (every past finding, committed); a campaign's new corpus goes to a temporary directory; a new
# finding is copied to tests/fuzz/findings/HARNESS/ and the run exits 1: minimise it
# (fuzz_HARNESS -minimize_crash=1 FILE), fix the bug, commit the input under regress/HARNESS/.
# TCPCHAOS_FUZZ_CORPUS=DIR keeps a campaign's generated corpus in DIR (created; reused when it
# exists, so campaigns can be continued) instead of a temporary directory.
# TCPCHAOS_FUZZ_RUNS=N ends a campaign after N executions if SECONDS have not passed first.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
h=${1:?usage: run.sh HARNESS SECONDS | run.sh HARNESS --runs N}
bin=${TCPCHAOS_FUZZ_BUILD:-$src/build-fuzz}/fuzz_$h
if [ ! -x "$bin" ]; then
    echo "SKIP: $bin not built (cmake -DCMAKE_C_COMPILER=clang -DTCPCHAOS_FUZZ=ON)"
    exit 77
fi
[ -d "$here/corpus/$h" ] || { echo "run.sh: no corpus for '$h'" >&2; exit 2; }
dict=()
[ -f "$here/$h.dict" ] && dict=(-dict="$here/$h.dict") # scenario, sweep, sweepstate
work=$(mktemp -d "${TMPDIR:-/tmp}/tcpchaos-fuzz-$h.XXXXXX")
trap 'rm -rf "$work"' EXIT
corpus=${TCPCHAOS_FUZZ_CORPUS:-$work/corpus}
mkdir -p "$corpus" "$work/art"
# -timeout: an input that takes 5 s is a finding (a hang or a super-linear reader);
# -rss_limit_mb: so is one that needs 2 GB
opts=(-timeout=5 -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="$work/art/" -print_final_stats=1)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
inputs=("$here/corpus/$h")
[ -d "$here/regress/$h" ] && inputs+=("$here/regress/$h")
rc=0
if [ "${2:-}" = --runs ]; then
    n=${3:?--runs N}
    # every committed input once, as a regression test
    find "${inputs[@]}" -type f -print0 | xargs -0 "$bin" "${opts[@]}" >"$work/replay.log" 2>&1 ||
        { cat "$work/replay.log"; rc=1; }
    echo "fuzz_$h: $(find "${inputs[@]}" -type f | wc -l) committed inputs replayed"
    [ $rc -eq 0 ] && { "$bin" "${opts[@]}" "${dict[@]}" -seed=1 -runs="$n" "$work/corpus" \
        "${inputs[@]}" >"$work/log" 2>&1 || rc=1; }
else
    secs=${2:?SECONDS}
    runs=()
    [ -n "${TCPCHAOS_FUZZ_RUNS:-}" ] && runs=(-runs="$TCPCHAOS_FUZZ_RUNS")
    "$bin" "${opts[@]}" "${dict[@]}" "${runs[@]}" -max_total_time="$secs" "$corpus" \
        "${inputs[@]}" >"$work/log" 2>&1 || rc=1
fi
if [ -f "$work/log" ]; then
    grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb|^Done [0-9]+ runs' "$work/log" || true
    grep -E '^#[0-9]+.*(DONE|cov:)' "$work/log" | tail -1 || true
fi
if [ -n "$(ls -A "$work/art")" ]; then
    mkdir -p "$here/findings/$h"
    cp "$work/art"/* "$here/findings/$h/"
    echo "FINDING(S) in tests/fuzz/findings/$h/: $(ls "$work/art" | tr '\n' ' ')"
    rc=1
fi
[ $rc -eq 0 ] || { tail -40 "$work/log" 2>/dev/null || true; }
exit $rc
