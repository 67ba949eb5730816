#!/usr/bin/env bash
# skips.sh: an ns-2 test that cannot run is reported as skipped, never as passed, and
# ./run-tests (CI) then fails. With a PATH that lacks `ns`: the ns-2 tests exit 77; ctest, given
# this build's own test list (CTestTestfile.cmake, so SKIP_RETURN_CODE as CMakeLists.txt sets
# it), reports them as skipped; scripts/no-skips.sh rejects that log and accepts one where they
# passed.
. "$(dirname "$0")/../lib.bash"
: "${TCPCHAOS_SRC:?}" "${TCPCHAOS_BUILD:?}"
tl_tmpdir work skips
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
# tests/lib.bash itself: tl_skip exits 77 saying SKIP; a failed check fails the script (exit 1)
# however many passed; a script with no failure exits 0
lib=$TCPCHAOS_SRC/tests/lib.bash
bash -c ". '$lib'; ok first; tl_skip no frobnicator; ok never" >"$work/out" 2>&1
check "lib.bash tl_skip: exit 77" test $? -eq 77
check "lib.bash tl_skip: says SKIP" grep -qx 'SKIP: no frobnicator' "$work/out"
bash -c ". '$lib'; check yes true; check no false; check yes2 true; tl_done t" >"$work/out" 2>&1
check "lib.bash: a failed check fails the script" test $? -eq 1
check "lib.bash: the failure is named and counted" grep -qx 'FAIL: no' "$work/out"
check "lib.bash: the summary counts both" grep -qx 't: 2 passed, 1 failed' "$work/out"
bash -c ". '$lib'; check yes true; tl_verdict v ''; tl_done t" >"$work/out" 2>&1
check "lib.bash: no failure, exit 0" test $? -eq 0
bash -c ". '$lib'; tl_verdict v ' exit 3;'; tl_done t" >"$work/out" 2>&1
check "lib.bash: tl_verdict with a reason fails" test $? -eq 1
check "lib.bash: tl_verdict names the reason" grep -qx 'FAIL: v: exit 3;' "$work/out"
bash -c ". '$lib'; tl_tmpdir d skipstest; echo \$d" >"$work/out" 2>&1
check "lib.bash: tl_tmpdir's directory is removed on exit" test ! -e "$(cat "$work/out")"
tl_done
