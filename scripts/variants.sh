#!/usr/bin/env bash
# variants.sh: the paper's 3-flow network under each TCP variant and queue the simulator has
# (docs/variants.md): winner, throughput shares, loss rates, timeouts, K0, K1, D0, D2 (tcpchaos
# analyze) and the butterfly's first differing loss (perturbation 0.01 of every window at
# 120 s). Prints the Markdown table of docs/variants.md.
#   scripts/variants.sh [TCPCHAOS] [DURATION]     (defaults: build/tcpchaos, 20000 s)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/tcpchaos}
DUR=${2:-20000}
S=scenarios/paper-3tcp.cfg
work=$(mktemp -d "${TMPDIR:-/tmp}/tcpchaos-variants.XXXXXX")
trap 'rm -rf "$work"' EXIT
# name | --set overrides
variants=(
  "Tahoe|tcp.type=Tahoe"
  "Reno|"
  "NewReno|tcp.type=Newreno"
  "Reno, DelAck sinks|sink.type=DelAck"
  "Reno over RED|links.r0-r1.queue=RED"
  "SACK|tcp.type=Sack1 sink.type=Sack1"
  "Sack1, plain TCPSinks|tcp.type=Sack1"
)
i=0
for v in "${variants[@]}"; do
  i=$((i + 1))
  name=${v%%|*} sets=${v#*|}
  args=(--set "duration=$DUR")
  for kv in $sets; do args+=(--set "$kv"); done
  "$BIN" run "$S" "${args[@]}" -q -o "$work/r$i"
  "$BIN" analyze "$work/r$i" --skip 100 --no-render > /dev/null 2>&1
  "$BIN" butterfly "$S" "${args[@]}" --at 120 --delta 0.01 --until 2000 -o "$work/b$i" \
    --no-render > /dev/null
  echo "$name" > "$work/r$i/variant"
done
python3 - "$work" "$i" "$DUR" <<'PY'
import json, sys
work, n, dur = sys.argv[1], int(sys.argv[2]), sys.argv[3]
print("| variant | winner | shares (tcp1/2/3) | loss rate (tcp1/2/3) | timeouts | losses | K0 | K1 | D0 | D2 | butterfly: first differing loss |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
def f(x, p=3):
    return "n/a" if x is None else ("%.*f" % (p, x))
for i in range(1, n + 1):
    r = "%s/r%d" % (work, i)
    name = open(r + "/variant").read().strip()
    s = json.load(open(r + "/summary.json"))
    a = json.load(open(r + "/analysis/analysis.json"))
    b = json.load(open("%s/b%d/butterfly.json" % (work, i)))
    fl = s["flows"]
    shares = "/".join("%.3f" % x["throughput_share"] for x in fl)
    rates = "/".join("%.4f" % x["loss_rate"] for x in fl)
    tos = sum(x["timeouts"] for x in fl)
    k1 = next((q["Kq"] for q in a["renyi"] if q["q"] == 1.0), None)
    fd = b["first_differing_loss"]
    fds = "none" if fd is None else "#%d of which %d before 120 s (%.2f s vs %.2f s)" % (
        fd["index"], b["losses_before_perturbation"], fd["reference"]["time_s"],
        fd["twin"]["time_s"])
    print("| %s | tcp%s | %s | %s | %d | %d | %s | %s | %s | %s | %s |" % (
        name, s["winner"], shares, rates, tos, s["losses"],
        f(a["topological_entropy"]["K0"]), f(k1),
        f(a["dimensions"]["D0"]["D0"]), f(a["dimensions"]["D2"]["D2"]), fds))
print()
print("paper-3tcp, %s s; analyze --skip 100; butterfly --at 120 --delta 0.01 --until 2000"
      " (index counted from the first loss)." % dur)
PY
