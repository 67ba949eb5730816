#!/usr/bin/env bash
# no-skips.sh CTEST_LOG: exit 1 if ctest's output reports any ns-2 test as not run (skipped,
# disabled, not run). CI installs ns2, so a skipped ns-2 test there means a broken install step,
# not a pass. Used by ./run-tests; tested by tests/cli/skips.sh.
set -euo pipefail
log=${1:?usage: no-skips.sh CTEST_LOG}
skipped=$(grep -E '^[[:space:]]*[0-9]+ - ns2_[A-Za-z0-9_]+ \((Skipped|Disabled|Not Run)\)' "$log" |
    sed -E 's/^[[:space:]]*[0-9]+ - //' || true)
if [ -n "$skipped" ]; then
    echo "ns-2 tests did not run (is ns2 installed? scripts/deps.sh):" >&2
    echo "$skipped" | sed 's/^/  /' >&2
    exit 1
fi
