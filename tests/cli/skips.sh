#!/usr/bin/env bash
# skips.sh: an ns-2 test that cannot run is reported as skipped, never as passed, and
# ./run-tests (CI) then fails. With a PATH that lacks `ns`: the ns-2 tests exit 77; ctest, given
# this build's own test list (CTestTestfile.cmake, so SKIP_RETURN_CODE as CMakeLists.txt sets
# it), reports them as skipped; scripts/no-skips.sh rejects that log and accepts one where they
# passed.
set -u
: "${TCPCHAOS:?}" "${TCPCHAOS_SRC:?}" "${TCPCHAOS_BUILD:?}"
work=$(mktemp -d "${TMPDIR:-/tmp}/tcpchaos-skips.XXXXXX")
trap 'rm -rf "$work"' EXIT
fails=0
check() { if "${@:2}"; then echo "ok: $1"; else echo "FAIL: $1"; fails=$((fails + 1)); fi; }
# this PATH's commands, less ns
mkdir -p "$work/bin" "$work/ct"
IFS=: read -ra dirs <<<"$PATH"
for d in "${dirs[@]}"; do
    for f in "$d"/*; do
        b=${f##*/}
        [ "$b" != ns ] && [ -x "$f" ] && [ ! -e "$work/bin/$b" ] && ln -s "$f" "$work/bin/$b"
    done
done
check "the new PATH lacks ns" bash -c "! PATH='$work/bin' command -v ns"
CTEST=$(command -v ctest)
PATH="$work/bin" bash "$TCPCHAOS_SRC/tests/ns2/case1_single_loss.sh" >"$work/out" 2>&1
check "common.bash without ns: exit 77" test $? -eq 77
check "common.bash without ns: says SKIP" grep -q '^SKIP' "$work/out"
PATH="$work/bin" bash "$TCPCHAOS_SRC/tests/ns2/differential.sh" >"$work/out" 2>&1
check "differential.sh without ns: exit 77" test $? -eq 77
# ctest on a copy of this build's test list (its own Testing/ dir, not the running suite's)
cp "$TCPCHAOS_BUILD/CTestTestfile.cmake" "$work/ct/"
(cd "$work/ct" && PATH="$work/bin" "$CTEST" -R '^ns2_(case1_single_loss|differential)$') \
    >"$work/ctest.log" 2>&1
check "ctest exits 0 (a skip is no failure to ctest)" test $? -eq 0
check "ctest ran 2 tests" grep -q 'tests passed, 0 tests failed out of 2' "$work/ctest.log"
check "case1 reported skipped" grep -Eq 'ns2_case1_single_loss \.+\*+Skipped' "$work/ctest.log"
check "differential reported skipped" grep -Eq 'ns2_differential \.+\*+Skipped' "$work/ctest.log"
check "no ns-2 test reported passed" bash -c "! grep -E 'ns2_.* Passed' '$work/ctest.log'"
"$TCPCHAOS_SRC/scripts/no-skips.sh" "$work/ctest.log" 2>"$work/err"
check "no-skips.sh rejects the log" test $? -eq 1
check "no-skips.sh names the skipped test" grep -q 'ns2_case1_single_loss (Skipped)' "$work/err"
# a log where they ran: accepted (a non-ns-2 skip is not its business)
printf '1/2 Test #1: ns2_differential ....   Passed    1.00 sec\n' >"$work/ok.log"
printf 'The following tests did not run:\n\t 7 - cli_other (Skipped)\n' >>"$work/ok.log"
"$TCPCHAOS_SRC/scripts/no-skips.sh" "$work/ok.log"
check "no-skips.sh accepts a log without ns-2 skips" test $? -eq 0
echo "skips.sh: $fails failed"
test $fails -eq 0
