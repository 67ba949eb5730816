# tests/lib.bash: what the shell tests share (sourced, not a test: . "${0%/*}/../lib.bash").
# Requires TCPCHAOS (the binary, as ctest sets it); sets SRC to TCPCHAOS_SRC, default the tree
# this file is in. Counts in fails and pass.
#
#   tl_tmpdir VAR NAME   VAR = a new directory ${TMPDIR:-/tmp}/tcpchaos-NAME.XXXXXX, removed on
#                        exit (kept and named when KEEP is set)
#   check NAME CMD...    CMD succeeds: "ok: NAME", pass + 1; else "FAIL: NAME", fails + 1
#   ok NAME / bad NAME   the same, the caller having decided
#   tl_verdict NAME WHY  WHY empty: ok NAME; else bad "NAME:WHY" (the end of an expect helper
#                        that collects what is wrong in WHY)
#   has FILE PATTERN     FILE with spaces and newlines removed matches PATTERN (compact JSON)
#   tl_skip WHY          "SKIP: WHY", exit 77: ctest's SKIP_RETURN_CODE (CMakeLists.txt), so the
#                        test is reported as skipped, never as passed
#   tl_done [NAME]       "NAME: P passed, F failed", exit 0 if nothing failed, else 1
set -u
: "${TCPCHAOS:?TCPCHAOS must point to the tcpchaos binary}"
SRC=${TCPCHAOS_SRC:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
fails=0
pass=0

tl_tmpdir() {
    local dir
    dir=$(mktemp -d "${TMPDIR:-/tmp}/tcpchaos-$2.XXXXXX") || exit 1
    printf -v "$1" '%s' "$dir"
    if [ -n "${KEEP:-}" ]; then
        echo "KEEP: $dir"
    else
        # shellcheck disable=SC2064 # the directory is fixed now
        trap "rm -rf '$dir'" EXIT
    fi
}

ok() {
    echo "ok: $*"
    pass=$((pass + 1))
}

bad() {
    echo "FAIL: $*"
    fails=$((fails + 1))
}

tl_verdict() {
    if [ -z "$2" ]; then ok "$1"; else bad "$1:$2"; fi
}

check() {
    local name=$1
    shift
    if "$@"; then ok "$name"; else bad "$name"; fi
}

has() { tr -d ' \n' <"$1" | grep -q -- "$2"; }

tl_skip() {
    echo "SKIP: $*"
    exit 77
}

tl_done() {
    echo "${1:-${0##*/}}: $pass passed, $fails failed"
    [ "$fails" -eq 0 ] && exit 0
    exit 1
}
