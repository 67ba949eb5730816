#!/usr/bin/env bash
# builds.sh: determinism across builds. The Release build (gcc -O3, LTO), this build (the suite's:
# gcc Debug with ASan + UBSan) and a clang build (build-fuzz: clang -O1, ASan + UBSan, coverage
# instrumentation) write byte-identical losses.csv and summary.json (less its "timing" object)
# for paper-3tcp and paper-2tcp over their full 20,000 s. And no value-changing float option
# (-ffast-math, -Ofast, -funsafe-math-optimizations, -ffinite-math-only, -ffp-contract=fast) in
# the build files or in any build's compile flags. The other builds come from TCPCHAOS_BUILDS
# ("release=BIN clang=BIN", set by ./run-tests); without them: exit 77 (skipped).
. "$(dirname "$0")/../lib.bash"
: "${TCPCHAOS_SRC:?}"
# the float options, never: sources, build files (comments aside), and every build's flags
fast='-ffast-math|-Ofast|-funsafe-math-optimizations|-ffinite-math-only|-ffp-contract=fast|-fassociative-math|-freciprocal-math'
if grep -rEn -- "$fast" "$TCPCHAOS_SRC/CMakeLists.txt" "$TCPCHAOS_SRC"/{core,net,tcp,model,analysis,ns2,chaos,cli,bench,scripts} \
    "$TCPCHAOS_SRC/run-tests" 2>/dev/null | grep -vE ':[0-9]+:[[:space:]]*(#|//|/\*|\*)'; then
    bad "a value-changing float option in the sources or build files"
else
    ok "no value-changing float option in the sources or build files"
fi
declare -A bin=([this]="$TCPCHAOS")
for kv in ${TCPCHAOS_BUILDS:-}; do bin[${kv%%=*}]=${kv#*=}; done
for b in release clang; do
    if [ -z "${bin[$b]:-}" ] || [ ! -x "${bin[$b]}" ]; then
        tl_skip "no $b build (TCPCHAOS_BUILDS=\"release=BIN clang=BIN\", as ./run-tests sets)"
    fi
done
for b in this release clang; do
    flags=$(find "$(dirname "${bin[$b]}")/CMakeFiles" -name flags.make -exec cat {} + 2>/dev/null)
    [ -n "$flags" ] || { bad "$b: no flags.make next to ${bin[$b]}"; continue; }
    if echo "$flags" | grep -Eq -- "$fast"; then bad "$b build compiled with a float option"; fi
done
tl_tmpdir W builds
strip() { python3 -c "
import json, sys; d = json.load(open(sys.argv[1])); d.pop('timing', None)
print(json.dumps(d, indent=1))" "$1"; }
for sc in paper-3tcp paper-2tcp; do
    for b in this release clang; do
        "${bin[$b]}" run "$TCPCHAOS_SRC/scenarios/$sc.cfg" -q -o "$W/$sc.$b" || bad "$sc: $b run failed"
    done
    for b in release clang; do
        if cmp -s "$W/$sc.this/losses.csv" "$W/$sc.$b/losses.csv"; then
            ok "$sc: losses.csv of $b = this build's ($(($(wc -l <"$W/$sc.this/losses.csv") - 1)) events)"
        else
            bad "$sc: losses.csv of $b differs: $(cmp "$W/$sc.this/losses.csv" "$W/$sc.$b/losses.csv")"
        fi
        # the file less its timing object, compared as bytes: the raw text, then the parsed
        a=$(grep -v -e '"timing"' -e 'wall_seconds' -e 'events_per_second' "$W/$sc.this/summary.json")
        c=$(grep -v -e '"timing"' -e 'wall_seconds' -e 'events_per_second' "$W/$sc.$b/summary.json")
        if [ "$a" = "$c" ] && [ "$(strip "$W/$sc.this/summary.json")" = "$(strip "$W/$sc.$b/summary.json")" ]; then
            ok "$sc: summary.json of $b = this build's, timing aside"
        else
            bad "$sc: summary.json of $b differs"
            diff <(echo "$a") <(echo "$c") | head -5
        fi
    done
    grep -q '"timing"' "$W/$sc.this/summary.json" || bad "$sc: no timing object to leave out (format changed?)"
done
tl_done
