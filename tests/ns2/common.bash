# common.bash: helpers of the ns-2 differential tests (sourced by tests/ns2/*.sh; not a test).
# Each test exports a scenario with `tcpchaos export-ns2`, runs ns-2.35 on it, imports the trace,
# runs `tcpchaos run` on the same scenario and compares the two run directories.
set -euo pipefail
: "${TCPCHAOS:?TCPCHAOS must name the tcpchaos binary}"
: "${TCPCHAOS_SRC:?TCPCHAOS_SRC must name the source tree}"
# Without ns-2 the test did not run: exit 77, which CMakeLists.txt declares as ctest's
# SKIP_RETURN_CODE, so ctest reports it as skipped (never as passed); ./run-tests then fails.
if ! command -v ns >/dev/null 2>&1; then
    echo "SKIP: ns not installed (apt-get install ns2)"
    exit 77
fi
WORK=$(mktemp -d "${TMPDIR:-/tmp}/tcpchaos-ns2.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
FAILED=0

fail() { echo "FAIL: $*"; FAILED=1; }

# both SCENARIO NAME [--set K=V ...]: WORK/NAME.ns2 and WORK/NAME.tc run dirs, WORK/NAME.json
both() {
    local scen="$TCPCHAOS_SRC/scenarios/$1" name=$2
    shift 2
    "$TCPCHAOS" export-ns2 "$scen" -o "$WORK/$name.tcl" --trace "$WORK/$name.tr" "$@" $NS2_EXPORT_FLAGS
    local t0=$(date +%s.%N)
    (cd "$WORK" && ns "$name.tcl" >"$name.ns.log" 2>&1) || { cat "$WORK/$name.ns.log"; return 1; }
    local t1=$(date +%s.%N)
    echo "ns-2: $name took $(awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.2f", b-a}') s"
    "$TCPCHAOS" import-ns2 "$WORK/$name.tr" --scenario "$scen" "$@" -o "$WORK/$name.ns2"
    "$TCPCHAOS" run "$scen" -q -o "$WORK/$name.tc" $TC_RUN_FLAGS "$@"
    "$TCPCHAOS" compare "$WORK/$name.tc" "$WORK/$name.ns2" --json >"$WORK/$name.json"
    "$TCPCHAOS" compare "$WORK/$name.tc" "$WORK/$name.ns2" | sed -n '/^first differing/,/^invariants/p' |
        grep -v '^invariants'
}
NS2_EXPORT_FLAGS=""
TC_RUN_FLAGS=""

# same_losses NAME [COUNT]: every loss event identical (flow, seqno; time within 1 us); with
# COUNT, ns-2 must have exactly COUNT loss events (a known answer: an empty stream is not a pass)
same_losses() {
    local a="$WORK/$1.tc/losses.csv" b="$WORK/$1.ns2/losses.csv"
    awk -F, 'NR == FNR { t[FNR] = $1; f[FNR] = $2; s[FNR] = $3; n = FNR; next }
        FNR > n { print "extra event " FNR - 1 " in ns-2"; bad = 1; exit }
        { d = $1 - t[FNR]; if (d < 0) d = -d
          if ($2 != f[FNR] || $3 != s[FNR] || d > 1e-6) {
              print "loss event " FNR - 1 " differs: tcpchaos " t[FNR] " flow " f[FNR] " seq " \
                  s[FNR] ", ns-2 " $1 " flow " $2 " seq " $3; bad = 1; exit } }
        END { if (!bad && FNR < n) { print "ns-2 has only " FNR - 1 " of " n - 1 " events"; bad = 1 }
              exit bad }' "$a" "$b" || fail "$1: loss events differ"
    local n=$(($(wc -l <"$b") - 1))
    if [ $# -ge 2 ] && [ "$n" -ne "$2" ]; then fail "$1: $n ns-2 loss events, expected $2"; fi
    echo "$1: $n ns-2 loss events checked"
}

# agree NAME: same winner; share within 0.5 pp; drops and timeouts within 5% (or 10 events,
# whichever is larger: a flow with a handful of timeouts cannot agree to 5%)
agree() {
    python3 - "$WORK/$1.json" "$1" <<'PY' || FAILED=1
import json, sys
c = json.load(open(sys.argv[1])); name = sys.argv[2]; bad = 0
w = c["winner"]
if not w["same"]:
    print(f"FAIL: {name}: winner tcpchaos {w['a']} ns-2 {w['b']}"); bad = 1
for f in c["flows"]:
    k = f["flow"]
    s = f["throughput_share"]
    if s["a"] is None or s["b"] is None or abs(s["b"] - s["a"]) > 0.005:
        print(f"FAIL: {name}: flow {k} share {s['a']} vs {s['b']} (> 0.5 pp)"); bad = 1
    for m in ("drops", "timeouts"):
        v = f[m]
        if v["a"] is None or v["b"] is None:
            print(f"FAIL: {name}: flow {k} {m} missing"); bad = 1; continue
        tol = max(0.05 * v["b"], 10)
        if abs(v["a"] - v["b"]) > tol:
            print(f"FAIL: {name}: flow {k} {m} {v['a']:.0f} vs {v['b']:.0f} (> {tol:.0f})"); bad = 1
    print(f"{name}: flow {k} share {s['a']:.4f}/{s['b']:.4f} drops {f['drops']['a']:.0f}/"
          f"{f['drops']['b']:.0f} timeouts {f['timeouts']['a']:.0f}/{f['timeouts']['b']:.0f}")
fd = c["first_difference"]["index"]
print(f"{name}: first differing loss event: {fd if fd is not None else 'none'}"
      f" of {c['losses_a']} (tcpchaos) / {c['losses_b']} (ns-2)")
sys.exit(bad)
PY
}

finish() {
    [ "$FAILED" -eq 0 ] && echo PASS || { echo "see docs/ns2-compatibility.md"; exit 1; }
}
