"""butterfly.py: the paper's Fig. 2b (the TCP butterfly effect) from Python.

Run the three flows of paper-3tcp to t = 120 s, clone the simulation, add 0.01 packets to
every window of the twin, follow both to 200 s sampling the windows every 0.1 s, and plot
reference (solid) and twin (dashed). Writes butterfly-py.csv, and butterfly-py.png when
matplotlib is installed (else it says so; the CSV has what the figure shows).

    PYTHONPATH=python TCPCHAOS_LIB=build/libtcpchaos.so python3 python/examples/butterfly.py
"""
import sys

import numpy as np

import tcpchaos

scenario = sys.argv[1] if len(sys.argv) > 1 else "scenarios/paper-3tcp.cfg"
at, until, dt, delta = 120.0, 200.0, 0.1, 0.01

ref = tcpchaos.Simulation(scenario, duration=until)
times = np.arange(0, until + dt / 2, dt)
rows = []
twin = None
for t in times:
    if twin is None and t >= at:
        ref.run(at)
        twin = ref.clone()
        twin.perturb(dw=delta)
    ref.run(t)
    if twin is not None:
        twin.run(t)
    rows.append(np.concatenate([[t], ref.windows, (twin or ref).windows]))
data = np.array(rows)
n = ref.nflows
header = "time," + ",".join(f"w{f}_ref" for f in range(1, n + 1)) + "," + \
    ",".join(f"w{f}_twin" for f in range(1, n + 1))
np.savetxt("butterfly-py.csv", data, delimiter=",", header=header, comments="", fmt="%.17g")

a, b = ref.losses(), twin.losses()
k = next((i for i in range(min(len(a), len(b))) if a[i]["time"] != b[i]["time"]), None)
print(f"first differing loss event: #{k + 1}" if k is not None else "identical loss streams")
print("the CLI's numbers:", tcpchaos.butterfly(scenario, at=at, until=until, delta=delta)
      ["first_differing_loss"]["event"])

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib not installed: butterfly-py.csv written, no figure")
    sys.exit(0)
fig, ax = plt.subplots(figsize=(9, 4.5))
for f in range(n):
    line, = ax.plot(data[:, 0], data[:, 1 + f], lw=1.2, label=f"flow {f + 1}")
    ax.plot(data[:, 0], data[:, 1 + n + f], lw=0.9, ls="--", color=line.get_color(),
            label=f"flow {f + 1} (perturbed)")
ax.axvline(at, color="k", ls=":", lw=1)
ax.set(xlabel="time (s)", ylabel="cwnd (packets)",
       title=f"butterfly effect: +{delta} packets at t = {at:g} s")
ax.legend(loc="upper left", fontsize=8)
fig.savefig("butterfly-py.png", dpi=120, bbox_inches="tight")
print("butterfly-py.png written")
