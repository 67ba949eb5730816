#!/usr/bin/env bash
# tests/cli/layers.sh: the layering README's Design section states: each folder includes only
# folders below it (core <- net <- tcp <- engine <- the rest), so there are no include circles
# between folders and core/ knows nothing of the network or of TCP.
. "$(dirname "$0")/../lib.bash"
cd "$SRC" || exit 1
# allowed DIR FOLDERS...: every #include "X/..." in DIR/*.[ch] names one of FOLDERS
allowed() {
  local dir=$1; shift
  local bad
  bad=$(grep -Ho '^#include "[a-z0-9_]*/' "$dir"/*.[ch] | sed 's/#include "//; s|/$||' |
        while IFS=: read -r file inc; do
          ok=0; for a in "$@"; do [ "$inc" = "$a" ] && ok=1; done
          [ $ok -eq 1 ] || echo "$file includes $inc/"
        done)
  if [ -n "$bad" ]; then bad "$dir: $bad"; else ok "$dir includes only: $*"; fi
}
allowed core core
allowed net core net
allowed tcp core net tcp
allowed engine core net tcp engine
tl_done
