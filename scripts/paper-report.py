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


def timeouts(run):
    s = summary(run)
    if not s:
        return "n/a"
    return " / ".join(str(f["timeouts"]) for f in s["flows"])


def winner(run):
    s = summary(run)
    return f"tcp{s['winner']}" if s else "n/a"


out = []
w = out.append
w("# The paper's numbers, reproduced\n")
w("Paper: Fekete, Marodi, Vattay (ns-2b5). ns-2.35 and tcpchaos run the same scenario file;")
w("the model is tcpchaos's fluid+phase model with the paper's preset and the best one. The")
w("ns-2.1b5 profile columns are tcpchaos with `compat = \"ns-2.1b5\"` (docs/ns2-2.1b5.md), once with")
w("the shipped delays (each link's one-way delay T/2, as the paper's loss surface implies) and once")
w("with one-way delays T (round trip 2(T0 + Ti)); nothing else is set.\n")
B5 = [("tcpchaos, ns-2.1b5 profile (T/2 per link)", "b5"), ("tcpchaos, ns-2.1b5 profile (one-way T)", "b5T")]
runs3 = [("ns-2.35", "p3-ns2"), ("tcpchaos", "p3-packet"),
         ("model (paper)", "p3-model-paper"), ("model (best)", "p3-model-best")] + \
    [(n, "p3-" + v) for n, v in B5]
w("## Three flows (Fig. 1: B = 100, T0 = 400 ms, T1..T3 = 100, 150, 200 ms)\n")
w("| quantity | paper | " + " | ".join(n for n, _ in runs3) + " |")
w("|---|---|" + "---|" * len(runs3))
w("| loss events | 150,000 | " + " | ".join(str(summary(r)["losses"]) if summary(r) else "n/a" for _, r in runs3) + " |")
w("| winner | largest RTT (tcp3) | " + " | ".join(winner(r) for _, r in runs3) + " |")
w("| loss rate per flow | ~7e-4 losers, ~5e-5 winner | " + " | ".join(loss_rates(r) for _, r in runs3) + " |")
w("| timeouts per flow | — | " + " | ".join(timeouts(r) for _, r in runs3) + " |")
paper3 = {"K0": (0.953, 0.014), "K1": (0.885, 0.003), "K2": (None, None), "D0": (1.69, 0.02), "D2": (1.70, 0.05)}
model_paper = {"K0": "0.862 ± 0.023 (model)", "K1": "0.753 ± 0.006 (model)", "D0": "1.49 ± 0.03 (model)", "D2": "1.46 ± 0.07 (model)"}
for k in ("K0", "K1", "K2", "D0", "D2"):
    pv, pse = paper3[k]
    cell = fmt(pv, pse) if pv is not None else "—"
    if k in model_paper:
        cell += "; " + model_paper[k]
    w(f"| {k} | {cell} | " + " | ".join(fmt(*inv(r, k)) for _, r in runs3) + " |")
w("")
runs2 = [("tcpchaos", "p2-packet"), ("model (best)", "p2-model-best")] + [(n, "p2-" + v) for n, v in B5]
w("## Two flows (B = 50, T1, T2 = 100, 150 ms)\n")
w("| quantity | paper | " + " | ".join(n for n, _ in runs2) + " |")
w("|---|---|" + "---|" * len(runs2))
w("| winner | — | " + " | ".join(winner(r) for _, r in runs2) + " |")
w("| loss rate per flow | — | " + " | ".join(loss_rates(r) for _, r in runs2) + " |")
w("| timeouts per flow | — | " + " | ".join(timeouts(r) for _, r in runs2) + " |")
paper2 = {"K0": (0.54, 0.013), "K1": (0.440, 0.002), "K2": (0.39, None)}
for k in ("K0", "K1", "K2"):
    w(f"| {k} | {fmt(*paper2[k])} | " + " | ".join(fmt(*inv(r, k)) for _, r in runs2) + " |")


def period(d):
    o = load(d, "orbit.json")
    if not o:
        return "n/a", None
    if not o.get("complete", True):
        return "n/a (interrupted)", None
    found = [c for c in o["ics"] if c.get("confirmed")]
    periods = sorted({c["period"]["losses"] for c in found})
    trans = [c["transient"]["losses"] for c in found]
    cell = (f"{', '.join(map(str, periods)) or 'none'} for {len(found)} of {len(o['ics'])} initial conditions"
            + (f" (transients {min(trans)}..{max(trans)})" if trans else ""))
    return cell, o.get("cells_goy") or {}


pc = {d: period(d) for d in ["orbit"] + ["orbit-" + v for _, v in B5]}
w("| period (loss events) | 1744, independent of initial conditions | " + pc["orbit"][0]
  + " | refused (real-valued windows never recur) | " + " | ".join(pc["orbit-" + v][0] for _, v in B5) + " |")
cells = []
for d in ["orbit", None] + ["orbit-" + v for _, v in B5]:
    g = pc[d][1] if d else None
    ok = g and all(g.get(k) is not None for k in ("N", "K0", "K2"))  # an interrupted search: nulls
    cells.append(f"{g['N']:.2g} (K0/K2 = {g['K0']:.3f}/{g['K2']:.3f})" if ok else "—")
w("| GOY cell count N | ~3e9 (K0/K2 = 0.54/0.39) | " + " | ".join(cells) + " |")
w("")
w("## Chaos experiments on paper-3tcp\n")
w("| quantity | paper | tcpchaos | " + " | ".join(n for n, _ in B5) + " |")
w("|---|---|---|" + "---|" * len(B5))
chaos = [""] + ["-" + v for _, v in B5]


def bfly(sfx, what):
    b = load("butterfly" + sfx, "butterfly.json")
    if not b:
        return "n/a"
    if what == "first":
        f = b["first_differing_loss"]
        return (f"#{f['event']} (twin: tcp{f['twin']['flow']} at {f['twin']['time_s']:.3f} s; "
                f"reference: tcp{f['reference']['flow']} at {f['reference']['time_s']:.3f} s)")
    return f"{b['dominant_flow']['departs_s']} s"


def basin(sfx):
    bs = load("basin" + sfx, "basin.json")
    if not bs:
        return "n/a"
    return (f"{bs['converged']} of {bs['perturbations']} ({100 * bs['fraction']:.0f}%); largest converging "
            f"‖δw‖ {bs['largest_converging']['norm']:.4g}, smallest diverging {bs['smallest_diverging']['norm']:.4g}")


w("| butterfly: δw = 0.01 at 120 s, first differing loss | the next loss (one TCP differs) | "
  + " | ".join(bfly(x, "first") for x in chaos) + " |")
w("| butterfly: dominant flow departs | ~240 s | " + " | ".join(bfly(x, "departs") for x in chaos) + " |")
ly = load("lyapunov", "lyapunov.json")
if ly:
    w(f"| Lyapunov exponent per loss event vs K1 | K1 = ⟨λ⟩ | λ = {ly['lambda']['mean']:.3f} ± {ly['lambda']['se']:.3f} "
      f"(ensemble slope {ly['lambda_ensemble_fit']['slope']:.3f} ± {ly['lambda_ensemble_fit']['se']:.3f}); K1 = {ly['K1']['K1']:.3f} ± {ly['K1']['se']:.3f} | "
      + " | ".join("not run" for _ in B5) + " |")
fs = load("fsle", "fsle.json")
if fs:
    p, c = fs["plateau"], fs["cycle"]
    f = lambda v, spec: "n/a" if v is None else format(v, spec)  # JSON null: not measured
    w(f"| finite-size Lyapunov exponent λ(δ), plateau vs K1 | K1 = ⟨λ⟩ | δ {f(p['from_delta'], '.3g')}..{f(p['to_delta'], '.3g')}: "
      f"{f(p['lambda_growth'], '.3f')} ± {f(p['growth_se'], '.3f')} (ln r/⟨τ⟩ {f(p['lambda'], '.3f')} ± {f(p['se'], '.3f')}), "
      f"whole cycle {f(c['lambda_growth'], '.3f')} ± {f(c['growth_se'], '.3f')}; cell {f(fs['cell'], '.2g')}; "
      f"K1 = {f(fs['K1']['K1'], '.3f')} ± {f(fs['K1']['se'], '.3f')} | " + " | ".join("not run" for _ in B5) + " |")
w("| basin: perturbations that converge back (radius 0.005) | cell ~0.001³ | " + " | ".join(basin(x) for x in chaos) + " |")
w("")
w("Figures: each run directory's analysis/*.png (Poincaré section, topological and KS entropy,")
w("multifractal P(x), dimensions), butterfly/*.png (Fig. 2b), basin/*.png (Fig. 8), orbit/*.png.")
print("\n".join(out))
