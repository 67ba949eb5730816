#!/usr/bin/env bash
# model-ensemble.sh: agreement of a model configuration with the packet level, averaged over
# an ensemble of nearby initial conditions (tcp2 starts at 0.01, 0.1, 0.2, 0.3, 0.4 s) for
# both engines: the entropies and dimensions of a 20,000 s run of a chaotic system differ
# from one initial condition to the next, and a single pair of runs mixes that with the
# model's error. Prints mean ± standard deviation per scenario and engine as markdown rows.
#   scripts/model-ensemble.sh LABEL [--set model.KEY=VALUE ...]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${TCPCHAOS:-build/tcpchaos}
work=${WORK:-/tmp/tcpchaos-ensemble}
label=$1
shift
mkdir -p "$work"
tag=$(printf '%s' "$*" | tr -c 'A-Za-z0-9=.,-' '_')
for s in ${SCENARIOS:-paper-3tcp paper-2tcp}; do
    dirs_p="" dirs_m=""
    for st in 0.01 0.1 0.2 0.3 0.4; do
        p=$work/$s-packet-$st m=$work/$s-model$tag-$st
        if [ ! -f "$p/analysis/analysis.json" ]; then
            "$bin" run "scenarios/$s.cfg" -o "$p" -q --set flows.tcp2.start=$st
            "$bin" analyze "$p" --no-render >/dev/null 2>&1
        fi
        "$bin" model "scenarios/$s.cfg" -o "$m" -q --set flows.tcp2.start=$st "$@"
        "$bin" analyze "$m" --no-render >/dev/null 2>&1
        dirs_p="$dirs_p $p" dirs_m="$dirs_m $m"
    done
    python3 - "$s" "$label" "$dirs_p" "$dirs_m" <<'PY'
import json, statistics as st, sys
name, label, dp, dm = sys.argv[1], sys.argv[2], sys.argv[3].split(), sys.argv[4].split()
def one(d):
    s = json.load(open(d + "/summary.json")); a = json.load(open(d + "/analysis/analysis.json"))
    drops = [f["drops"] for f in s["flows"]]
    k1 = [r["Kq"] for r in a["renyi"] if r["q"] == 1.0][0]
    return dict(winner=s["winner"], shares=[100.0 * x / sum(drops) for x in drops],
                K0=a["topological_entropy"]["K0"], K1=k1, D0=a["dimensions"]["D0"]["D0"])
def ens(ds):
    runs = [one(d) for d in ds]
    out = {k: (st.mean(r[k] for r in runs), st.pstdev(r[k] for r in runs)) for k in ("K0", "K1", "D0")}
    n = len(runs[0]["shares"])
    out["shares"] = [(st.mean(r["shares"][i] for r in runs), st.pstdev(r["shares"][i] for r in runs)) for i in range(n)]
    out["winners"] = sorted(set(r["winner"] for r in runs))
    return out
P, M = ens(dp), ens(dm)
def row(lab, E, ref):
    w = ",".join(f"tcp{x}" for x in E["winners"])
    sh = " / ".join(f"{m:.1f}±{s:.1f}" + ("" if ref is None else f" ({m - r[0]:+.1f})") for (m, s), r in zip(E["shares"], ref["shares"] if ref else E["shares"]))
    ks = " | ".join(f"{E[k][0]:.3f}±{E[k][1]:.3f}" + ("" if ref is None else f" ({100 * (E[k][0] - ref[k][0]) / ref[k][0]:+.1f}%)") for k in ("K0", "K1", "D0"))
    return f"| {name} | {lab} | {w} | {sh} | {ks} |"
if label == "packet":
    print(row("packet level", P, None))
else:
    print(row(label, M, P))
PY
done
