#!/usr/bin/env python3
"""flows-k1.py: K1 against the number of flows from the flow-count studies (docs/studies.md (b)).

    scripts/flows-k1.py OUT RESULTS.csv...

Reads the sweeps' results.csv (an axis over studies/flows/flows-N.cfg), writes OUT.dat (flows,
then per engine K1, its ensemble sd and its mean error; one row per flow count, a flow count in
several studies taken from the last one given) and OUT.gp, and runs gnuplot on it for OUT.png:
K1 per engine on a log2 axis of flows with ln N, the entropy of a uniformly random loser."""
import csv
import math
import os
import re
import subprocess
import sys

csv.field_size_limit(1 << 30)  # one column per flow and statistic: thousands at 1,024 flows
out, files = sys.argv[1], sys.argv[2:]
rows = {}
for f in files:
    for r in csv.DictReader(open(f)):
        m = re.search(r"flows-(\d+)\.cfg", r.get("scenario", ""))
        if m:
            rows.setdefault(int(m.group(1)), {})[r["engine"]] = r


def cell(r, k):
    v = r.get(k, "") if r else ""
    return v if v not in ("", "nan") else "NaN"


with open(out + ".dat", "w") as fp:
    fp.write("# flows packet_K1 packet_K1_sd packet_K1_se model_K1 model_K1_sd model_K1_se\n")
    for n in sorted(rows):
        p, m = rows[n].get("packet"), rows[n].get("model")
        vals = [cell(r, k) for r in (p, m) for k in ("K1", "K1_sd", "K1_se")]
        fp.write(" ".join([str(n)] + vals) + "\n")
dat = os.path.basename(out) + ".dat"
with open(out + ".gp", "w") as fp:
    fp.write(f"""set terminal pngcairo size 900,560
set output '{os.path.basename(out)}.png'
set logscale x 2
set xlabel 'flows N'
set ylabel 'K1 (nats per loss event)'
set key top left
set grid
err(sd, se) = sd == sd ? sd : se
plot log(x) with lines dt 2 lc rgb '#888888' title 'ln N (uniformly random loser)', \\
     '{dat}' using 1:2:(err($3, $4)) with yerrorlines pt 7 lc rgb '#1f77b4' title 'packet level', \\
     '{dat}' using 1:5:(err($6, $7)) with yerrorlines pt 5 lc rgb '#d62728' title 'fluid+phase model'
""")
gp = os.environ.get("TCPCHAOS_GNUPLOT", "gnuplot")
subprocess.run([gp, os.path.basename(out) + ".gp"], cwd=os.path.dirname(out) or ".", check=True)
print(f"written {out}.dat, {out}.gp, {out}.png ({len(rows)} flow counts; ln 1024 = {math.log(1024):.3f})")
