#!/usr/bin/env bash
# no-skips.sh CTEST_LOG: exit 1 if ctest's output reports any ns-2 test (ns2_*), fuzz test
# (fuzz_*), the cross-build test (cli_builds) or the Release-run test (cli_paper_k0) as not run
# (skipped, disabled, not run). CI installs ns2 and builds the clang and Release builds, so a skip
# there means a broken install or build step, not a pass. Used by ./run-tests; tested by
# tests/cli/skips.sh.
set -euo pipefail
log=${1:?usage: no-skips.sh CTEST_LOG}
skipped=$(grep -E '^[[:space:]]*[0-9]+ - (ns2_[A-Za-z0-9_]+|fuzz_[A-Za-z0-9_]+|cli_builds|cli_paper_k0) \((Skipped|Disabled|Not Run)\)' "$log" |
    sed -E 's/^[[:space:]]*[0-9]+ - //' || true)
if [ -n "$skipped" ]; then
    echo "tests did not run (ns2 installed? scripts/deps.sh; build-fuzz, build-rel built?):" >&2
    echo "$skipped" | sed 's/^/  /' >&2
    exit 1
fi
