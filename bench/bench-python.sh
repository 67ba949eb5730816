#!/usr/bin/env bash
# bench/bench-python.sh [BUILD] [REPEATS] [DURATION]
# Issue 13's goal: Python's run of paper-3tcp returns the same loss stream as `tcpchaos run`,
# within 10% of its wall time. Runs both REPEATS times, alternated (default 5, 20,000 s): the
# CLI writes its run directory (-q); Python ($PYTHON, default Debian's /usr/bin/python3, with
# interpreter start and numpy import included) runs tcpchaos.Simulation(...).run() into a numpy
# array. Prints the median walls (and of the run alone, timed inside Python), the ratios, and
# whether time, flow, seqno and the windows of every loss equal losses.csv (exit 1 if not).
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$src/build}" && pwd)
reps=${2:-5}
dur=${3:-20000}
[ -x "$build/tcpchaos" ] && [ -e "$build/libtcpchaos.so" ] ||
    { echo "bench-python: no tcpchaos and libtcpchaos.so in $build" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/tcpchaos-bench-python.XXXXXX")
trap 'rm -rf "$work"' EXIT
export PYTHONPATH=$src/python TCPCHAOS_LIB=$build/libtcpchaos.so
"${PYTHON:-/usr/bin/python3}" - "$build/tcpchaos" "$src/scenarios/paper-3tcp.cfg" "$dur" "$reps" \
    "$work" <<'PY'
import csv, os, statistics, subprocess, sys, time
tc, scen, dur, reps, work = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5]
prog = ("import numpy, tcpchaos, sys, time\n"
        "t = time.perf_counter()\n"
        "l = tcpchaos.Simulation(sys.argv[1], duration=float(sys.argv[2])).run()\n"
        "print(time.perf_counter() - t)\n"
        "numpy.save(sys.argv[3], l)\n")
cli, py, inproc = [], [], []
for i in range(reps):
    out = os.path.join(work, "run%d" % i)
    t = time.perf_counter()
    subprocess.run([tc, "run", scen, "--duration", dur, "-q", "-o", out], check=True)
    cli.append(time.perf_counter() - t)
    t = time.perf_counter()
    r = subprocess.run([sys.executable, "-c", prog, scen, dur, os.path.join(work, "py.npy")],
                       check=True, capture_output=True, text=True)
    py.append(time.perf_counter() - t)
    inproc.append(float(r.stdout))
import numpy
a = numpy.load(os.path.join(work, "py.npy"))
with open(os.path.join(work, "run0", "losses.csv")) as f:
    rows = list(csv.reader(f))
head, rows = rows[0], rows[1:]
wcols = [k for k, h in enumerate(head) if h.startswith("w")]
same = len(rows) == len(a)
for r, x in zip(rows, a):
    if not same:
        break
    same = (float(r[0]) == float(x["time"]) and int(r[1]) == int(x["flow"]) and
            int(r[2]) == int(x["seqno"]) and
            all(float(r[k]) == float(x["windows"][j]) for j, k in enumerate(wcols)))
mc, mp, mi = statistics.median(cli), statistics.median(py), statistics.median(inproc)
print("paper-3tcp %s s, %d runs each, load %.1f" % (dur, reps, os.getloadavg()[0]))
print("tcpchaos run   median wall %.3f s  (%s)" % (mc, " ".join("%.3f" % x for x in cli)))
print("python run()   median wall %.3f s  (%s)" % (mp, " ".join("%.3f" % x for x in py)))
print("  of which Simulation(...).run() %.3f s  (%s)" % (mi, " ".join("%.3f" % x for x in inproc)))
print("python / CLI   %.3f whole process, %.3f the run alone  (goal <= 1.10)" % (mp / mc, mi / mc))
print("loss streams   %s (%d losses)" % ("identical" if same else "DIFFERENT", len(rows)))
sys.exit(0 if same else 1)
PY
