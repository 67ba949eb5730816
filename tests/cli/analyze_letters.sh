#!/usr/bin/env bash
# analyze_letters.sh: `tcpchaos analyze` over more than 64 flows (letters), end to end: a narrow
# losses.csv of a 300-flow Markov source with a known entropy rate (every flow is followed by one
# of the 4 next ones, uniformly: K0 = K1 = ln 4), a wide one of 70 flows (its windows read, the
# section and dimensions made), and a stream over 300 flows too short for any entropy (reported
# as not measured, not as a number). Known-answer tests of the counts: tests/test_sym_letters.c.
. "$(dirname "$0")/../lib.bash"
tl_tmpdir work analyze-letters

# markov DIR L M: M losses, narrow layout, flow(i+1) = flow(i) + 1 + X mod L, X uniform 0..3.
markov() {
    mkdir -p "$1"
    awk -v L="$2" -v m="$3" 'BEGIN {
        print "time,flow,seqno,node,link,cwnd"
        x = 12345; f = 0
        for (i = 0; i < m; i++) {
            x = (x * 1103515245 + 12345) % 2147483648
            f = (f + 1 + int(x / 65536) % 4) % L
            printf "%.6f,%d,%d,r1,r1-r2,%d\n", i * 0.01, f + 1, i, 10 + i % 7
        }
    }' >"$1/losses.csv"
    printf '{"engine": "synthetic", "scenario": {"name": "markov"}}\n' >"$1/summary.json"
}

k() { # k FILE NAME: entropy NAME (K0, K1) and its error from analysis.json, or "null"
    /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
e = d["topological_entropy"] if sys.argv[2] == "K0" else next(
    r for r in d["renyi"] if r["q"] == 1)
v = e.get("K0" if sys.argv[2] == "K0" else "Kq")
print("null" if v is None else "%.6f %.6f" % (v, e["se"]))
PY
}
markov "$work/m" 300 200000
"$TCPCHAOS" analyze "$work/m" --no-render --boot 10 >"$work/out" 2>&1
check "300 flows, narrow: exit 0" test $? -eq 0
check "... 300 letters" grep -q "200000 symbols over 300 flows" "$work/out"
read -r k1 se1 <<<"$(k "$work/m/analysis/analysis.json" K1)"
read -r k0 se0 <<<"$(k "$work/m/analysis/analysis.json" K0)"
echo "K1 = $k1 +- $se1, K0 = $k0 +- $se0 (ln 4 = 1.386294)"
# K1: ln 4 less the undersampling bias of its longest words (0.005 at 2 10^5 symbols)
check "K1 = ln 4 to 0.015" awk -v k="$k1" 'BEGIN { exit !(k > log(4) - 0.015 && k < log(4) + 0.005) }'
check "K0 = ln 4 to 0.001" awk -v k="$k0" 'BEGIN { exit !(k > log(4) - 0.001 && k < log(4) + 0.001) }'
check "P(x) words over 300 letters joined by '-'" \
    grep -qE '^[0-9.]+,[0-9.e-]+,[0-9]+,[0-9]+(-[0-9]+){6}$' "$work/m/analysis/multifractal.csv"
cp -r "$work/m" "$work/m2"
"$TCPCHAOS" analyze "$work/m2" --no-render --boot 10 >/dev/null 2>&1
check "byte-identical rerun" diff -r "$work/m/analysis" "$work/m2/analysis"

# 70 flows, wide: 71 ... columns read; the section has 70 windows
mkdir -p "$work/w"
awk 'BEGIN {
    printf "time,flow,seqno,node,link"; for (k = 1; k <= 70; k++) printf ",w%d", k; printf "\n"
    x = 7
    for (i = 0; i < 3000; i++) {
        x = (x * 1103515245 + 12345) % 2147483648
        printf "%.6f,%d,%d,r1,r1-r2", i * 0.01, int(x / 65536) % 70 + 1, i
        for (k = 1; k <= 70; k++) printf ",%d", 1 + (i * k) % 13
        printf "\n"
    }
}' >"$work/w/losses.csv"
"$TCPCHAOS" analyze "$work/w" --no-render --boot 0 >"$work/out" 2>&1
check "70 flows, wide: exit 0" test $? -eq 0
check "... section of 70 windows" test "$(head -1 "$work/w/analysis/section.csv" | tr , '\n' | grep -c '^w')" -eq 70

# too short a stream for 300 letters: no entropy is a number
markov "$work/s" 300 3000
"$TCPCHAOS" analyze "$work/s" --no-render --boot 0 >"$work/out" 2>&1
check "3,000 losses over 300 flows: exit 0" test $? -eq 0
check "... K1 not measured" test "$(k "$work/s/analysis/analysis.json" K1)" = null
tl_done analyze_letters
