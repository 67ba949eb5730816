#!/usr/bin/env python3
"""sweep-md.py: a sweep's results.csv as a markdown table for docs (docs/studies.md).

    scripts/sweep-md.py DIR/results.csv [AXIS...]

One row per point: the axis values, then per engine the winner (and how many members it won),
its throughput share, K1 and D0 as mean +- ensemble sd; with both engines the model's relative
K1 and D0 differences from the packet level."""
import csv
import sys


def pm(row, key):
    m, s = row.get(key, ""), row.get(key + "_sd", "")
    if m == "":
        return "–"
    return f"{float(m):.3f}" + (f"±{float(s):.3f}" if s != "" else "")


def pct(v):
    return "–" if v == "" else f"{100 * float(v):+.1f}%"


rows = list(csv.DictReader(open(sys.argv[1])))
axes = sys.argv[2:] or [k for k in rows[0] if k not in ("point",) and k != "engine"][:1]
engines = sorted({r["engine"] for r in rows}, key=lambda e: e != "packet")
head = list(axes)
for e in engines:
    head += [f"{e} winner", f"{e} share", f"{e} K1", f"{e} D0"]
both = len(engines) == 2
if both:
    head += ["model K1 Δ", "model D0 Δ"]
print("| " + " | ".join(head) + " |")
print("|" + "---|" * len(head))
points = {}
for r in rows:
    points.setdefault(r["point"], {})[r["engine"]] = r
for p in sorted(points, key=int):
    by = points[p]
    first = by[engines[0]]
    cells = [first[a] for a in axes]
    for e in engines:
        r = by.get(e, {})
        w = r.get("winner", "")
        cells += [f"{w} ({r.get('winner_runs', '')}/{r.get('members', '')})" if w else "–",
                  pm(r, "winner_share"), pm(r, "K1"), pm(r, "D0")]
    if both:
        m = by.get("model", {})
        cells += [pct(m.get("rel_K1", "")), pct(m.get("rel_D0", ""))]
    print("| " + " | ".join(cells) + " |")
