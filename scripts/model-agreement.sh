#!/usr/bin/env bash
# model-agreement.sh: how well a model configuration agrees with the packet-level simulator on
# the paper scenarios: winner, per-flow loss shares (percentage points), K0, K1, D0 (relative)
# from `tcpchaos analyze`, and the model's speed per loss event.
#   scripts/model-agreement.sh [--set model.KEY=VALUE ...]   (default: the model's defaults)
# Environment: TCPCHAOS (binary, default build/tcpchaos), SCENARIOS (default paper-3tcp
# paper-2tcp), WORK (directory for the run directories; packet runs are reused), FORMAT=md
# (one markdown table row per scenario, LABEL names the configuration).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${TCPCHAOS:-build/tcpchaos}
work=${WORK:-/tmp/tcpchaos-agreement}
mkdir -p "$work"
tag=$(printf '%s' "$*" | tr -c 'A-Za-z0-9=.,-' '_')
for s in ${SCENARIOS:-paper-3tcp paper-2tcp}; do
    ref=$work/$s-packet
    if [ ! -f "$ref/analysis/analysis.json" ]; then
        "$bin" run "scenarios/$s.cfg" -o "$ref" -q
        "$bin" analyze "$ref" --no-render >/dev/null
    fi
    mod=$work/$s-model$tag
    "$bin" model "scenarios/$s.cfg" -o "$mod" -q "$@"
    "$bin" analyze "$mod" --no-render >/dev/null
    python3 - "$ref" "$mod" "$s" "${FORMAT:-}" "${LABEL:-$*}" <<'PY'
import json, sys
ref, mod, name, fmt, label = sys.argv[1:6]
def load(d):
    s = json.load(open(d + "/summary.json")); a = json.load(open(d + "/analysis/analysis.json"))
    drops = [f["drops"] for f in s["flows"]]
    k1 = [r["Kq"] for r in a["renyi"] if r["q"] == 1.0][0]
    return dict(winner=s["winner"], shares=[100.0 * d / sum(drops) for d in drops],
                K0=a["topological_entropy"]["K0"], K1=k1, D0=a["dimensions"]["D0"]["D0"],
                losses=s["losses"], wall=s["timing"]["wall_seconds"])
r, m = load(ref), load(mod)
ok = r["winner"] == m["winner"]
line = f"{name}: winner {m['winner']} (packet {r['winner']}) {'ok' if ok else 'DIFFERENT'}; shares"
for a, b in zip(r["shares"], m["shares"]):
    line += f" {b:.1f}/{a:.1f} ({b - a:+.1f} pp)"
    ok &= abs(b - a) <= 5
for k in ("K0", "K1", "D0"):
    rel = 100 * (m[k] - r[k]) / r[k]
    ok &= abs(rel) <= 5
    line += f"; {k} {m[k]:.3f}/{r[k]:.3f} ({rel:+.1f}%)"
speed = (r["wall"] / r["losses"]) / (m["wall"] / max(m["losses"], 1))
line += f"; speed/loss x{speed:.0f}; {'GOAL MET' if ok else 'goal not met'}"
if fmt == "md":
    sh = " / ".join(f"{b:.1f} ({b - a:+.1f})" for a, b in zip(r["shares"], m["shares"]))
    ks = " | ".join(f"{m[k]:.3f} ({100 * (m[k] - r[k]) / r[k]:+.1f}%)" for k in ("K0", "K1", "D0"))
    line = f"| {name} | {label or 'default'} | {m['winner']}{'' if m['winner'] == r['winner'] else ' ✗'} | {sh} | {ks} |"
print(line)
PY
done
