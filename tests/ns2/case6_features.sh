# Case 6 (beyond the issue): scenarios/ns2-features.cfg uses every exportable feature at once
# (asymmetric directions, per-direction limits, ACK drops, per-flow tcpTick_/windowInit_/maxcwnd_/
# minrto_/packetSize_/singledup_/windowInitOption_, an FTP stop, seed 7, a 1.5 Mb/s line whose
# serialisation time of a 1040-byte packet is not a whole number of ns). Checks that the export
# runs in ns-2 and imports, that winner and per-flow drops/timeouts agree to 10% (or 10 events),
# and prints the first differing loss event, and requires every loss event to be identical
# (docs/ns2-compatibility.md, 5a).
. "$(dirname "$0")/common.bash"
both ns2-features.cfg feat
python3 - "$WORK/feat.json" <<'PY' || FAILED=1
import json, sys
c = json.load(open(sys.argv[1])); bad = 0
if not c["winner"]["same"]:
    print("FAIL: winner differs"); bad = 1
for f in c["flows"]:
    for m in ("drops", "timeouts"):
        v = f[m]
        if v["a"] is None or v["b"] is None or abs(v["a"] - v["b"]) > max(0.1 * v["b"], 10):
            print(f"FAIL: flow {f['flow']} {m} {v['a']} vs {v['b']}"); bad = 1
    print(f"feat: flow {f['flow']} drops {f['drops']['a']:.0f}/{f['drops']['b']:.0f}"
          f" timeouts {f['timeouts']['a']:.0f}/{f['timeouts']['b']:.0f}")
sys.exit(bad)
PY
same_losses feat
finish
