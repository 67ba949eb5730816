#!/usr/bin/env python3
"""paper-report.py RUNS: the paper's numbers next to ns-2.35, tcpchaos and the model, from the
run directories scripts/reproduce-paper.sh made (summary.json, analysis/analysis.json and the
chaos commands' JSON). Markdown on stdout."""
import json
import os
import sys

R = sys.argv[1]


def load(*p):
    path = os.path.join(R, *p)
    return json.load(open(path)) if os.path.exists(path) else None


def inv(run, key):
    a = load(run, "analysis", "analysis.json")
    if not a:
        return None, None
    if key == "K0":
        t = a["topological_entropy"]
        return t["K0"], t["se"]
    if key in ("K1", "K2"):
        q = float(key[1])
        for r in a["renyi"]:
            if r["q"] == q:
                return r["Kq"], r["se"]
    if key in ("D0", "D2"):
        d = a["dimensions"][key]
        return d["value"] if "value" in d else d.get(key), d.get("se")
    return None, None


def fmt(v, se=None, digits=3):
    if v is None:
        return "n/a"
    s = f"{v:.{digits}f}"
    return s + (f" ± {se:.{digits}f}" if se is not None else "")


def summary(run):
    return load(run, "summary.json")


def loss_rates(run):
    s = summary(run)
    if not s:
        return "n/a"
    return " / ".join(f"{f['loss_rate']:.1e}" for f in s["flows"])


def winner(run):
    s = summary(run)
    return f"tcp{s['winner']}" if s else "n/a"


out = []
w = out.append
w("# The paper's numbers, reproduced\n")
w("Paper: Fekete, Marodi, Vattay (ns-2b5). ns-2.35 and tcpchaos run the same scenario file;")
w("the model is tcpchaos's fluid+phase model with the paper's preset and the best one.\n")
runs3 = [("ns-2.35", "p3-ns2"), ("tcpchaos", "p3-packet"),
         ("model (paper)", "p3-model-paper"), ("model (best)", "p3-model-best")]
w("## Three flows (Fig. 1: B = 100, T0 = 400 ms, T1..T3 = 100, 150, 200 ms)\n")
w("| quantity | paper | " + " | ".join(n for n, _ in runs3) + " |")
w("|---|---|" + "---|" * len(runs3))
w("| loss events | 150,000 | " + " | ".join(str(summary(r)["losses"]) if summary(r) else "n/a" for _, r in runs3) + " |")
w("| winner | largest RTT (tcp3) | " + " | ".join(winner(r) for _, r in runs3) + " |")
w("| loss rate per flow | ~7e-4 losers, ~5e-5 winner | " + " | ".join(loss_rates(r) for _, r in runs3) + " |")
paper3 = {"K0": (0.953, 0.014), "K1": (0.885, 0.003), "K2": (None, None), "D0": (1.69, 0.02), "D2": (1.70, 0.05)}
model_paper = {"K0": "0.862 ± 0.023 (model)", "K1": "0.753 ± 0.006 (model)", "D0": "1.49 ± 0.03 (model)", "D2": "1.46 ± 0.07 (model)"}
for k in ("K0", "K1", "K2", "D0", "D2"):
    pv, pse = paper3[k]
    cell = fmt(pv, pse) if pv is not None else "—"
    if k in model_paper:
        cell += "; " + model_paper[k]
    w(f"| {k} | {cell} | " + " | ".join(fmt(*inv(r, k)) for _, r in runs3) + " |")
w("")
runs2 = [("tcpchaos", "p2-packet"), ("model (best)", "p2-model-best")]
w("## Two flows (B = 50, T1, T2 = 100, 150 ms)\n")
w("| quantity | paper | " + " | ".join(n for n, _ in runs2) + " |")
w("|---|---|" + "---|" * len(runs2))
w("| winner | — | " + " | ".join(winner(r) for _, r in runs2) + " |")
paper2 = {"K0": (0.54, 0.013), "K1": (0.440, 0.002), "K2": (0.39, None)}
for k in ("K0", "K1", "K2"):
    w(f"| {k} | {fmt(*paper2[k])} | " + " | ".join(fmt(*inv(r, k)) for _, r in runs2) + " |")
o = load("orbit", "orbit.json")
if o:
    found = [c for c in o["ics"] if c.get("confirmed")]
    periods = sorted({c["period"]["losses"] for c in found})
    trans = [c["transient"]["losses"] for c in found]
    g = o.get("cells_goy") or {}
    w(f"| period (loss events) | 1744, independent of initial conditions | "
      f"{', '.join(map(str, periods))} for {len(found)} of {len(o['ics'])} initial conditions "
      f"(transients {min(trans) if trans else 'n/a'}..{max(trans) if trans else 'n/a'}) | refused (real-valued windows never recur) |")
    if g:
        w(f"| GOY cell count N | ~3e9 (K0/K2 = 0.54/0.39) | {g['N']:.2g} (K0/K2 = {g['K0']:.3f}/{g['K2']:.3f}) | — |")
w("")
w("## Chaos experiments on paper-3tcp\n")
w("| quantity | paper | tcpchaos |")
w("|---|---|---|")
b = load("butterfly", "butterfly.json")
if b:
    f = b["first_differing_loss"]
    w(f"| butterfly: δw = 0.01 at 120 s, first differing loss | the next loss (one TCP differs) | "
      f"#{f['event']} (twin: tcp{f['twin']['flow']} at {f['twin']['time_s']:.3f} s; reference: tcp{f['reference']['flow']} at {f['reference']['time_s']:.3f} s) |")
    w(f"| butterfly: dominant flow departs | ~240 s | {b['dominant_flow']['departs_s']} s |")
ly = load("lyapunov", "lyapunov.json")
if ly:
    w(f"| Lyapunov exponent per loss event vs K1 | K1 = ⟨λ⟩ | λ = {ly['lambda']['mean']:.3f} ± {ly['lambda']['se']:.3f} "
      f"(ensemble slope {ly['lambda_ensemble_fit']['slope']:.3f} ± {ly['lambda_ensemble_fit']['se']:.3f}); K1 = {ly['K1']['K1']:.3f} ± {ly['K1']['se']:.3f} |")
bs = load("basin", "basin.json")
if bs:
    w(f"| basin: perturbations that converge back (radius {bs['radius']}) | cell ~0.001³ | "
      f"{bs['converged']} of {bs['perturbations']} ({100 * bs['fraction']:.0f}%); largest converging ‖δw‖ {bs['largest_converging']['norm']:.4g}, smallest diverging {bs['smallest_diverging']['norm']:.4g} |")
w("")
w("Figures: each run directory's analysis/*.png (Poincaré section, topological and KS entropy,")
w("multifractal P(x), dimensions), butterfly/*.png (Fig. 2b), basin/*.png (Fig. 8), orbit/*.png.")
print("\n".join(out))
