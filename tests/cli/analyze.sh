#!/usr/bin/env bash
# analyze.sh: `tcpchaos analyze` end to end on small synthetic run directories: outputs,
# known answers (period 17 after a transient), byte-identical reruns, and bad input (exit 2,
# message naming file:line:field, no output directory left behind).
. "$(dirname "$0")/../lib.bash"
tl_tmpdir work analyze

# make_run DIR NFLOWS Q: 300 transient events, then a period-17 pattern, windows on sum w = Q.
make_run() {
    local dir=$1 nf=$2 q=$3
    mkdir -p "$dir"
    awk -v nf="$nf" -v q="$q" 'BEGIN {
        printf "time,flow,seqno,node,link"
        for (k = 1; k <= nf; k++) printf ",w%d", k
        printf "\n"
        split("1 2 3 1 3 2 2 1 3 3 1 2 1 1 3 2 3", pat, " ")
        x = 12345
        for (i = 0; i < 3000; i++) {
            if (i < 300) { x = (x * 1103515245 + 12345) % 2147483648; f = int(x / 65536) % nf + 1 }
            else f = (pat[(i - 300) % 17 + 1] - 1) % nf + 1
            if (i == 299) f = (pat[17] % nf) + 1 # the transient ends on a mismatch
            s = 0
            for (k = 1; k <= nf; k++) { w[k] = 1 + ((i * 7 + k * 13) % 50) / 3; s += w[k] }
            printf "%.9f,%d,%d,r0,r0-r1", i * 0.5, f, i
            for (k = 1; k <= nf; k++) printf ",%.17g", w[k] * q / s
            printf "\n"
        }
    }' >"$dir/losses.csv"
    printf '{"engine": "synthetic", "scenario": {"name": "syn"}, "loss_surface": {"Q": %s}}\n' \
        "$q" >"$dir/summary.json"
}

# 1. A complete run: every output, the period found, figures (or the gnuplot notice).
make_run "$work/r3" 3 196.5
"$TCPCHAOS" analyze "$work/r3" >"$work/out" 2>"$work/err"
check "analyze exits 0" test $? -eq 0
a=$work/r3/analysis
for f in analysis.json words.csv multifractal.csv section.csv dimensions.csv topo.gp ks.gp \
    renyi.gp multifractal.gp section.gp dimensions.gp entropy_conv.gp dimensions_local.gp; do
    check "output $f" test -s "$a/$f"
done
check "no temporary directory left" test -z "$(ls -d "$work"/r3/analysis.* 2>/dev/null)"
check "period 17 found" grep -q '"period": 17,' "$a/analysis.json"
check "transient 300" grep -q '"transient": 300,' "$a/analysis.json"
check "saturation detected" has "$a/analysis.json" '"saturation":{"detected":true'
check "N(n) = 317 (17 + 300 transient words)" grep -q '^20,2981,317,' "$a/words.csv"
check "cells estimate" has "$a/analysis.json" '"cells_goy":{"N":[0-9]'
check "loss surface from summary" grep -q '"source": "summary.json"' "$a/analysis.json"
# N(1..3) complete (all 3^n words), n = 4 the last with few unseen words: the window is
# moved down to keep three lengths, n = 2..4, and h(n) has a plateau there. Chao1 adds 2.7
# unseen words to the 79 of n = 4: more than the 81 there can be, so N(4) counts as 81 and K0
# is ln 3 (the words seen give 1.0861).
check "K0 window after complete lengths" has "$a/analysis.json" '"window":"auto","words":"seen+unseen(Chao1)","fit_n":\[2,4\]'
check "K0 estimator named" has "$a/analysis.json" '"estimator":"plateau","search_n":\[2,4\],"plateau_found":true'
check "paper window reported" has "$a/analysis.json" '"paper_window":{"fit_n":\[1,12\],"K0":0\.3'
check "bootstrap recorded" has "$a/analysis.json" '"bootstrap":{"method":"moving-block","replicates":100,"seed":1,"words":{"block":[0-9]*,"word_len":[0-9]*}'
check "bootstrap error of K0" has "$a/analysis.json" '"se_window":0.0,"se_boot":[0-9]'
check "one reasonable window" has "$a/analysis.json" '"windows":{"search_n":\[2,4\],"count":1,"min":1.098612289,"min_n":\[2,4\],"max":1.098612289,"max_n":\[2,4\],"max_dev":0.0,"relative_spread":0.0,"covered":true}'
check "h(n) columns in words.csv" grep -q ',h_lnN,h0,h0.5,h1,h2,h3,lnN_chao1,h_lnN_chao1$' "$a/words.csv"
check "Chao1 count capped at 3^4" grep -q '^4,2997,79,7,9,2.722222222,.*,4.394449155,1.098612289$' "$a/words.csv"
check "estimator printed" grep -q 'K0   = 1.0986 +- 0.0384   (plateau of h(n), n 2..4, auto, Chao1 count)' "$work/out"
check "error parts printed" grep -q 'error: spread 0.0000, windows n 2..4 1.0986..1.0986, bootstrap 0.0384;  slope 1.0986;  paper (slope n 1..12) 0.3820 +- ' "$work/out"
make_run "$work/r3s" 3 196.5
"$TCPCHAOS" analyze "$work/r3s" --k0 seen --no-render >"$work/out2" 2>/dev/null
check "--k0 seen: the words seen" grep -q 'K0   = 1.0861 +- 0.0525   (plateau of h(n), n 2..4, auto)$' "$work/out2"
check "--k0 seen: error parts" grep -q 'error: spread 0.0125, windows n 2..4 1.0861..1.0861, bootstrap 0.0510;  slope 1.0861;' "$work/out2"
check "--k0 seen: named" has "$work/r3s/analysis/analysis.json" '"window":"auto","words":"seen","fit_n":\[2,4\]'
# the windows take 50 distinct values (i mod 50): a finite set, D0 = 0 at the fine scales,
# where the local slopes have their plateau
check "D0 of a finite set" has "$a/analysis.json" '"D0":{"D0":0.0,'
check "D0 window at the fine scales" has "$a/analysis.json" '"fit_scales":\[7,11\],"plateau_found":true'
check "D0 printed" grep -q '^  D0   = 0.0000 +- 0.0000   (eps 0.03298..0.5277, auto)$' "$work/out"
check "D0 errors reported" has "$a/analysis.json" '"plateau_found":[a-z]*,"se_fit":[0-9.e-]*,"se_window":[0-9.e-]*,"se_boot":[0-9]'
check "8 grids, local slopes" has "$a/analysis.json" '"grids":8,"eps"'
check "dimensions.csv local slopes" grep -q ',boxes_mean,boxes_anchored,local_D0,local_D2$' "$a/dimensions.csv"
check "points bootstrap block" has "$a/analysis.json" '"points":{"block":14}'
check "dimension errors printed" grep -q '^         error: window [0-9.]*, bootstrap [0-9.]*$' "$work/out"
if command -v gnuplot >/dev/null; then
    for f in topo ks renyi multifractal section dimensions entropy_conv dimensions_local; do
        check "figure $f.png" test -s "$a/$f.png"
        check "figure $f.svg" test -s "$a/$f.svg"
    done
fi

# 2. Identical input, identical bytes.
cp -r "$a" "$work/first"
"$TCPCHAOS" analyze "$work/r3" >/dev/null 2>&1
check "byte-identical rerun" diff -r "$work/first" "$a"

# 3. No gnuplot: data and scripts still written, one-line notice.
TCPCHAOS_GNUPLOT=/nonexistent/gnuplot "$TCPCHAOS" analyze "$work/r3" >/dev/null 2>"$work/err"
check "runs without gnuplot" test $? -eq 0
check "notice about gnuplot" grep -q 'not found: data and gnuplot scripts written' "$work/err"
check "notice is one line" test "$(grep -c gnuplot "$work/err")" -eq 1
check "scripts without gnuplot" test -s "$a/section.gp"
check "no stale png" test ! -e "$a/topo.png"

# 4. Two flows, no loss surface, options.
make_run "$work/r2" 2 100
echo '{"engine": "ns2", "loss_surface": null}' >"$work/r2/summary.json"
"$TCPCHAOS" analyze "$work/r2" --no-render --skip 10 --nmax 12 --fit-n 1:3 --q 1,2 \
    --estimator slope --boot 0 >"$work/out" 2>"$work/err"
check "two flows exit 0" test $? -eq 0
check "loss surface omitted notice" grep -q 'loss surface omitted: .*has no loss_surface.Q' "$work/err"
check "skip applied" grep -q '"skipped": 20,' "$work/r2/analysis/analysis.json"
check "user window" grep -q '"window": "user"' "$work/r2/analysis/analysis.json"
check "slope estimator" has "$work/r2/analysis/analysis.json" '"estimator":"slope","search_n":\[1,3\],"plateau_found":null'
check "no bootstrap" has "$work/r2/analysis/analysis.json" '"bootstrap":{"method":"moving-block","replicates":0,"seed":1,"words":null,"points":null}'
check "slope estimator printed" grep -q '(slope of H(n), n 1..3, user)$' "$work/out"
check "fit error without bootstrap" grep -q 'error: fit [0-9.]*, windows n 1..3 [0-9.]*..[0-9.]*, bootstrap n/a;  plateau ' "$work/out"
check "Q override" bash -c "'$TCPCHAOS' analyze '$work/r2' --no-render --Q 101 >/dev/null 2>&1 &&
    grep -q '\"source\": \"--Q\"' '$work/r2/analysis/analysis.json'"

# 5. Bad input: exit 2, file:line:field named, no output directory.
make_run "$work/bad" 3 196.5
sed -i '5s/^\([^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*\),[^,]*/\1,abc/' "$work/bad/losses.csv"
"$TCPCHAOS" analyze "$work/bad" >/dev/null 2>"$work/err"
check "malformed losses.csv exits 2" test $? -eq 2
check "message names file:line:field" grep -q "losses.csv:5: field 'w2'" "$work/err"
check "no analysis dir on bad input" test ! -e "$work/bad/analysis"
check "no temp dir on bad input" test -z "$(ls -d "$work"/bad/analysis* 2>/dev/null)"

make_run "$work/bad2" 3 196.5
sed -i '7s/^[^,]*,[^,]*/0.0,2/' "$work/bad2/losses.csv"
"$TCPCHAOS" analyze "$work/bad2" >/dev/null 2>"$work/err"
check "time going backwards exits 2" test $? -eq 2
check "time message" grep -q "losses.csv:7: field 'time'" "$work/err"

make_run "$work/bad3" 3 196.5
sed -i '1s/w2/wx/' "$work/bad3/losses.csv"
"$TCPCHAOS" analyze "$work/bad3" >/dev/null 2>"$work/err"
check "bad header exits 2" test $? -eq 2
check "header message" grep -q "losses.csv:1: header" "$work/err"

make_run "$work/bad4" 3 196.5
printf '{"engine": "x",\n "loss_surface": {"Q": }\n}\n' >"$work/bad4/summary.json"
"$TCPCHAOS" analyze "$work/bad4" >/dev/null 2>"$work/err"
check "malformed summary.json exits 2" test $? -eq 2
check "summary message names line" grep -q "summary.json:2:" "$work/err"

"$TCPCHAOS" analyze "$work/missing" >/dev/null 2>"$work/err"
check "missing losses.csv exits 2" test $? -eq 2
check "missing names the file" grep -q "missing/losses.csv" "$work/err"

for opt in "--boot 1" "--boot-block 0" "--estimator mean" "--k0 unseen" "--nmax 0" "--fit-n 5:2" "--fit-n 1:1e300" "--fit-n 1:65" "--fit-eps 0:1" "--q 1,x" "--Q -3" "--bogus" "--scales 99"; do
    # shellcheck disable=SC2086
    "$TCPCHAOS" analyze "$work/r3" $opt >/dev/null 2>"$work/err"
    check "bad option '$opt' exits 2" test $? -eq 2
done
"$TCPCHAOS" analyze >/dev/null 2>&1
check "no directory exits 2" test $? -eq 2

"$TCPCHAOS" analyze --help >"$work/out"
check "--help exits 0" test $? -eq 0
check "--help lists options" grep -q -- "--fit-eps A:B" "$work/out"

tl_done
