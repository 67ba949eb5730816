#!/usr/bin/env bash
# analyze_ns2.sh: `tcpchaos analyze` works unchanged on a run directory imported from ns-2.
# A simulator run's loss events are rewritten as an ns-2 trace (drop lines plus the tcpchaos-w
# window lines an exported script prints), imported with `import-ns2`, and both directories are
# analysed: every output but the engine name must be the same.
. "$(dirname "$0")/../lib.bash"
tl_tmpdir work analyze-ns2
# the first failure ends the test (each step needs the one before)
fail() {
    bad "$*"
    tl_done
}

"$TCPCHAOS" run "$SRC/scenarios/paper-3tcp.cfg" --duration 3000 -q -o "$work/sim" >/dev/null ||
    fail "tcpchaos run"
awk -F, 'NR > 1 {
    printf "d %s 0 1 tcp 552 ------- %d 0.%d 1.0 %d %d\n", $1, $2, $2, $3, NR
    printf "tcpchaos-w %s %s %s %s\n", $1, $6, $7, $8
}' "$work/sim/losses.csv" >"$work/trace.tr"
"$TCPCHAOS" import-ns2 "$work/trace.tr" --scenario "$SRC/scenarios/paper-3tcp.cfg" \
    -o "$work/ns2" >/dev/null || fail "import-ns2"
for d in sim ns2; do
    "$TCPCHAOS" analyze "$work/$d" --no-render >/dev/null 2>&1 || fail "analyze $d"
done
grep -q '"engine": "ns2"' "$work/ns2/analysis/analysis.json" || fail "engine not ns2"
for f in words.csv multifractal.csv section.csv dimensions.csv section.gp dimensions.gp; do
    cmp -s "$work/sim/analysis/$f" "$work/ns2/analysis/$f" || fail "$f differs"
done
diff <(grep -v '"engine"' "$work/sim/analysis/analysis.json") \
    <(grep -v '"engine"' "$work/ns2/analysis/analysis.json") >/dev/null ||
    fail "analysis.json differs beyond the engine"
ok "every analysis output of the imported run as the simulator's, but the engine"
tl_done
