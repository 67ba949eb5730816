#!/usr/bin/env bash
# chaos_golden.sh: the chaos commands' outputs are those of the code before the experiments
# moved from cli/ to chaos/ (issue 13). tests/cli/chaos-golden/ holds, for each case of
# `cases`, the SHA-256 of every file it writes except JSON (SHA256SUMS, stdout included), and
# the JSON files themselves (json/; not the manifests .tcpchaos, which came later), which were hand-written then and are written by jansson
# now: they must hold the same values (jsoncmp.py: keys in order, reals to 10 digits).
# All of it was produced by the old code (commit 277e7cf) with
#   TCPCHAOS=/path/to/old/tcpchaos tests/cli/chaos_golden.sh --generate
# A deliberate change of an output regenerates it the same way and says so in its commit.
. "$(dirname "$0")/../lib.bash"
SRC=$(cd "$SRC" && pwd)
G=$SRC/tests/cli/chaos-golden
tl_tmpdir work chaos-golden
gen=0
[ "${1:-}" = --generate ] && gen=1
mkdir "$work/out" && cd "$work/out" || exit 1
while IFS='|' read -r name args; do
    case $name in '#'* | '') continue ;; esac
    # shellcheck disable=SC2086
    (cd "$SRC" && "$TCPCHAOS" $args -o "$work/out/$name" --no-render --workers 2) >"$work/out/$name.stdout" 2>"$work/$name.stderr"
    rc=$?
    sed -i "s|$work/out/||g" "$work/out/$name.stdout"
    echo "$rc" >"$work/out/$name.rc"
done <"$G/cases"
sums() { find . -type f ! -name '*.json' ! -name .tcpchaos | LC_ALL=C sort | xargs sha256sum; }
if [ $gen = 1 ]; then
    sums >"$G/SHA256SUMS"
    rm -rf "$G/json"
    find . -name '*.json' | while read -r f; do
        mkdir -p "$G/json/$(dirname "$f")"
        cp "$f" "$G/json/$f"
    done
    echo "generated $G"
    exit 0
fi
if sums | diff "$G/SHA256SUMS" - >"$work/sums.diff"; then
    ok "files as the golden checksums"
else
    bad "files differ from the golden checksums:"
    cat "$work/sums.diff"
fi
n=0
while read -r f; do
    n=$((n + 1))
    if [ ! -f "$work/out/$f" ]; then
        bad "$f not written"
    else
        check "$f as the golden" python3 "$G/jsoncmp.py" "$G/json/$f" "$work/out/$f"
    fi
done < <(cd "$G/json" && find . -name '*.json' | LC_ALL=C sort)
check "no JSON file the golden lacks" test "$(find . -name '*.json' | wc -l)" -eq "$n"
tl_done
