#!/usr/bin/env bash
# tests/cli/long_path.sh: a path of any length (no fixed hop limit; issue 9 item 1). Three
# flows cross a chain of 80 routers whose first link is the slowest; summary.json's loss
# surface must name that link and give T0 = the round trip of the 80 shared links, known from
# the file, and the fluid model must run with f1's ACK-clock loop known from the file too
# (before, paths of more than 64 hops had no loss surface and the model said "no route").
set -u
BIN=${TCPCHAOS:?TCPCHAOS must point to the tcpchaos binary}
T=$(mktemp -d "${TMPDIR:-/tmp}/tcpchaos-longpath.XXXXXX")
trap 'rm -rf "$T"' EXIT
H=80
{
    echo 'name = "chain"; duration = 20.0;'
    echo 'links = ('
    echo '  { from = "r0"; to = "r1"; rate = "1Mb"; delay = "1ms"; limit = 20; },'
    for ((k = 1; k < H; k++)); do
        echo "  { from = \"r$k\"; to = \"r$((k + 1))\"; rate = \"10Mb\"; delay = \"1ms\"; limit = 100; },"
    done
    echo '  { count = 3; from = "s#"; to = "r0"; rate = "100Mb"; delay = ["1ms", "21ms"]; },'
    echo "  { count = 3; from = \"r$H\"; to = \"d#\"; rate = \"100Mb\"; delay = \"1ms\"; }"
    echo ');'
    echo 'tcp = { packetSize_ = 1000; window_ = 100; };'
    echo 'flows = ( { count = 3; name = "f#"; from = "s#"; to = "d#"; start = ["0s", "1s"]; } );'
} >"$T/chain.cfg"
"$BIN" run "$T/chain.cfg" -q -o "$T/run" || { echo "FAIL run exited $?"; exit 1; }
"$BIN" model "$T/chain.cfg" -q -o "$T/model" || { echo "FAIL model exited $?"; exit 1; }
/usr/bin/python3 - "$T/run/summary.json" "$H" "$T/model/model.json" <<'PY' || exit 1
import json, sys
s = json.load(open(sys.argv[1])); H = int(sys.argv[2]); m = json.load(open(sys.argv[3]))
ls = s["loss_surface"]
fails = []
if ls is None:
    fails.append("loss_surface is null")
else:
    if ls["link"] != "r0-r1": fails.append("link %r, want r0-r1" % ls["link"])
    if abs(ls["T0_s"] - 2 * H * 0.001) > 1e-12: fails.append("T0 %r, want %r" % (ls["T0_s"], 2 * H * 0.001))
    want = [2 * (d + 0.001) for d in (0.001, 0.011, 0.021)]  # access and exit links, both ways
    if any(abs(a - b) > 1e-12 for a, b in zip(ls["Ti_s"], want)): fails.append("Ti %r, want %r" % (ls["Ti_s"], want))
# the model's ACK-clock loop of f1: every hop's delay and serialisation, data (1040 bytes on
# the wire) out and ACKs (40) back: access 100Mb, r0-r1 1Mb, H-1 chain links 10Mb, exit 100Mb
tx = lambda b, r: b * 8 / r
loop = 2 * (H + 2) * 0.001 + sum(2 * tx(b, 100e6) + tx(b, 1e6) + (H - 1) * tx(b, 10e6) for b in (1040, 40))
if abs(m["flows"][0]["loop_s"] - loop) > 1e-9: fails.append("model loop %r, want %r" % (m["flows"][0]["loop_s"], loop))
for msg in fails: print("FAIL", msg)
if not fails: print("ok   %d-hop path: loss surface on r0-r1, T0 = %.3f s; model loop %.7f s" % (H + 2, 2 * H * 0.001, loop))
sys.exit(1 if fails else 0)
PY
