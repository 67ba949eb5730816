#!/usr/bin/env bash
# model-tables.sh: every agreement table of docs/model.md, regenerated with the current code:
# the packet level's reference row (model-agreement.sh's reference runs), the ensemble table
# and its variants (model-ensemble.sh) and the one-switch-at-a-time table (model-agreement.sh,
# FORMAT=md). Markdown on stdout; about a minute of CPU (Release build).
#   scripts/model-tables.sh     (TCPCHAOS, WORK as in the two scripts)
set -euo pipefail
cd "$(dirname "$0")/.."
export TCPCHAOS=${TCPCHAOS:-build/tcpchaos}
P=(--set model.preset=paper)
echo "## packet level (20,000 s, analyze defaults)"
echo
echo "| scenario | winner | drop shares (%) | K0 | K1 | D0 |"
echo "|---|---|---|---|---|---|"
FORMAT=md LABEL=ref scripts/model-agreement.sh >/dev/null # makes the reference runs
python3 - "${WORK:-/tmp/tcpchaos-agreement}" <<'PY'
import json, sys
for s in ("paper-3tcp", "paper-2tcp"):
    d = sys.argv[1] + "/" + s + "-packet"
    j = json.load(open(d + "/summary.json")); a = json.load(open(d + "/analysis/analysis.json"))
    drops = [f["drops"] for f in j["flows"]]
    k1 = [r["Kq"] for r in a["renyi"] if r["q"] == 1.0][0]
    sh = " / ".join(f"{100 * x / sum(drops):.1f}" for x in drops)
    print(f"| {s} | tcp{j['winner']} | {sh} | {a['topological_entropy']['K0']:.3f} | {k1:.3f} | "
          f"{a['dimensions']['D0']['D0']:.3f} |")
PY
echo
echo "## ensemble of five initial conditions"
echo
echo "| scenario | configuration | winner | drop shares % (Δ pp) | K0 (Δ) | K1 (Δ) | D0 (Δ) |"
echo "|---|---|---|---|---|---|---|"
scripts/model-ensemble.sh packet
scripts/model-ensemble.sh "paper's model (preset=paper)" "${P[@]}"
scripts/model-ensemble.sh "best (default)"
echo
echo "| scenario | configuration | winner | drop shares % (Δ pp) | K0 (Δ) | K1 (Δ) | D0 (Δ) |"
echo "|---|---|---|---|---|---|---|"
scripts/model-ensemble.sh "best + recovery" --set model.recovery=true
scripts/model-ensemble.sh "best + backoff" --set model.backoff=true
scripts/model-ensemble.sh "best + overflow=1" --set model.overflow=1
echo
echo "## one switch at a time (single 20,000 s runs)"
echo
echo "| scenario | configuration | winner | drop shares % (Δ pp) | K0 (Δ) | K1 (Δ) | D0 (Δ) |"
echo "|---|---|---|---|---|---|---|"
row() { # LABEL ARGS...
    local label=$1
    shift
    FORMAT=md LABEL=$label scripts/model-agreement.sh "$@"
}
T=--set
row "paper (preset=paper)" "${P[@]}"
row "paper + winner=phase" "${P[@]}" $T model.winner=phase
row "paper + rtt=exact" "${P[@]}" $T model.rtt=exact
row "paper + queue" "${P[@]}" $T model.queue=true
row "paper + overflow=2" "${P[@]}" $T model.overflow=2
row "paper + notify" "${P[@]}" $T model.notify=true
row "paper + notify, recovery, timeouts, slow_start" "${P[@]}" $T model.notify=true \
    $T model.recovery=true $T model.timeouts=true $T model.slow_start=true
row "best (default)"
row "best − winner=phase (largest-delay)" $T model.winner=largest-delay
row "best − rtt=exact (paper)" $T model.rtt=paper
row "best − queue" $T model.queue=false
row "best + overflow=1" $T model.overflow=1
row "best + overflow=4" $T model.overflow=4
row "best − notify" $T model.notify=false
row "best + recovery" $T model.recovery=true
row "best − timeouts" $T model.timeouts=false
row "best − slow_start" $T model.slow_start=false
row "best, rto=1.0" $T model.rto=1.0
row "best, rto=1.5" $T model.rto=1.5
