#!/usr/bin/env bash
# paper_k0.sh: issue 16's goal on the paper's headline run, as ./paper makes it (paper-3tcp,
# 480,000 s, analyze --skip 1000): K0 and K1 vary by less than 3 % across the reasonable
# windows (every window of at least two differences inside the automatic search range,
# docs/analysis.md "Which number to quote") and the printed error covers that spread. The
# window estimates are recomputed here from words.csv (h_lnN_chao1, h1), not read back. Runs
# the Release build from TCPCHAOS_BUILDS (~25 s; ./run-tests sets it); without it: exit 77.
. "$(dirname "$0")/../lib.bash"
: "${TCPCHAOS_SRC:?}"
declare -A bin
for kv in ${TCPCHAOS_BUILDS:-}; do bin[${kv%%=*}]=${kv#*=}; done
rel=${bin[release]:-}
[ -n "$rel" ] && [ -x "$rel" ] || tl_skip "no release build (TCPCHAOS_BUILDS=\"release=BIN\", as ./run-tests sets)"
tl_tmpdir work paper_k0
"$rel" run "$TCPCHAOS_SRC/scenarios/paper-3tcp.cfg" --duration 480000 -q -o "$work/p3" >/dev/null
check "paper-3tcp 480,000 s runs" test $? -eq 0
# the analysis by the build under test (sanitizers on the real stream)
"$TCPCHAOS" analyze "$work/p3" --skip 1000 --no-render >"$work/out" 2>"$work/err"
check "analyze exits 0" test $? -eq 0
a=$work/p3/analysis
check "143,620 symbols" has "$a/analysis.json" '"symbols":143620,'
# NAME COLUMN JSONPATH: recompute every reasonable window's plateau from words.csv h(n)
windows() {
    python3 - "$a/words.csv" "$a/analysis.json" "$1" "$2" <<'PY'
import csv, json, sys
words, js, col, which = sys.argv[1:]
h = {int(r["n"]): float(r[col]) for r in csv.DictReader(open(words)) if r[col] != "nan"}
j = json.load(open(js))
e = j["topological_entropy"] if which == "K0" else [x for x in j["renyi"] if x["q"] == 1][0]
A, B = e["windows"]["search_n"]
vals = [sum(h[n] for n in range(a, c)) / (c - a) for a in range(A, B - 1) for c in range(a + 2, B + 1)]
lo, hi, K, se = min(vals), max(vals), e[which if which == "K0" else "Kq"], e["se"]
print("%s = %.4f +- %.4f; %d windows in n %d..%d: %.4f..%.4f (%.1f %%)" % (which, K, se, len(vals), A, B, lo, hi, 100 * (hi - lo) / K))
ok = len(vals) == e["windows"]["count"] and abs(lo - e["windows"]["min"]) < 1e-9 and abs(hi - e["windows"]["max"]) < 1e-9
ok = ok and (hi - lo) / K < 0.03 and K - se <= lo and hi <= K + se and e["windows"]["covered"] is True
sys.exit(0 if ok else 1)
PY
}
check "K0: windows recomputed, spread < 3 %, covered by the printed error" windows h_lnN_chao1 K0
check "K1: windows recomputed, spread < 3 %, covered by the printed error" windows h1 K1
# README's ./paper output, line for line (bootstrap seeded: the same bytes every run)
check "README's K0 line" grep -qF 'K0   = 1.0049 +- 0.0304   (plateau of h(n), n 3..5, auto, Chao1 count)' "$work/out"
check "README's K0 error line" grep -qF 'error: spread 0.0137, windows n 3..6 0.9763..1.0049, bootstrap 0.0104;  slope 1.0049;  paper (slope n 1..12) 0.8228 +- 0.0007' "$work/out"
check "README's K1 line" grep -qF 'K1   = 0.7913 +- 0.0150   (plateau of h(n), n 3..9, auto)' "$work/out"
check "K0 from the Chao1 count" has "$a/analysis.json" '"words":"seen+unseen(Chao1)"'
# like for like with the paper: its window (slope of ln N(n), words seen, n 1..12) beside
check "paper window of the words seen" has "$a/analysis.json" '"paper_window":{"fit_n":\[1,12\],"K0":0\.822'
# the words seen (the default before): the 5.4 % spread the goal was about
"$TCPCHAOS" analyze "$work/p3" --skip 1000 --no-render --k0 seen >"$work/out2" 2>/dev/null
check "README's --k0 seen value" grep -qF 'K0   = 0.9691 +- 0.0562   (plateau of h(n), n 3..6, auto, no plateau)' "$work/out2"
check "--k0 seen: windows 0.9444..0.9971" grep -qF 'windows n 3..6 0.9444..0.9971' "$work/out2"
tl_done
