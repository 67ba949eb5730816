"""The Python package against the command line: the same scenario gives the same numbers.
Run by ctest (python_pytest) with TCPCHAOS (the CLI) and TCPCHAOS_LIB (libtcpchaos.so)."""
import json
import os
import re
import signal
import subprocess
import sys

import numpy as np
import pytest

import tcpchaos

SRC = os.path.abspath(os.environ.get("TCPCHAOS_SRC", os.path.join(os.path.dirname(__file__), "..", "..")))
CLI = os.path.abspath(os.environ["TCPCHAOS"]) if "TCPCHAOS" in os.environ else "tcpchaos"
S3 = os.path.join(SRC, "scenarios", "paper-3tcp.cfg")
S1 = os.path.join(SRC, "scenarios", "single-loss.cfg")


def cli(*args):
    subprocess.run([CLI, *args], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def read_losses(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    nw = sum(1 for h in header if re.fullmatch(r"w\d+", h))
    cols = [0, 1, 2] + list(range(5, 5 + nw))
    d = np.loadtxt(path, delimiter=",", skiprows=1, usecols=cols, ndmin=2)
    return d[:, 0], d[:, 1].astype(int), d[:, 2].astype(int), d[:, 3:]


def same_losses(losses, csv):
    t, f, q, w = read_losses(csv)
    return (len(losses) == len(t) and np.array_equal(losses["time"], t)
            and np.array_equal(losses["flow"], f) and np.array_equal(losses["seqno"], q)
            and np.array_equal(losses["windows"], w))


def test_run_is_the_cli_run(tmp_path):
    losses = tcpchaos.Simulation(S3, duration=1000).run()
    cli("run", S3, "--duration", "1000", "-o", str(tmp_path / "r"), "-q")
    assert len(losses) > 300
    assert losses.dtype.names == ("time", "flow", "seqno", "windows")
    assert same_losses(losses, tmp_path / "r" / "losses.csv")


def test_model_is_the_cli_model(tmp_path):
    losses = tcpchaos.model(S3, duration=1000).run()
    cli("model", S3, "--duration", "1000", "-o", str(tmp_path / "m"), "-q")
    assert len(losses) > 100
    assert same_losses(losses, tmp_path / "m" / "losses.csv")


def test_step_by_step_equals_one_run():
    a = tcpchaos.Simulation(S3, duration=60)
    b = tcpchaos.Simulation(S3, duration=60)
    seen = []
    b.on_loss(lambda t, f, q, w: seen.append((t, f, q, tuple(w))))
    while not b.step():
        pass
    la, lb = a.run(), b.losses()
    assert np.array_equal(la, lb)
    assert seen == [(r["time"], r["flow"], r["seqno"], tuple(r["windows"])) for r in lb]
    assert b.now == pytest.approx(60)


def test_clone_perturb_is_the_cli_butterfly(tmp_path):
    ref = tcpchaos.Simulation(S3, duration=200)
    ref.run(120)
    same, twin = ref.clone(), ref.clone()
    twin.perturb(dw=0.01)  # every flow, as `tcpchaos butterfly --delta 0.01`
    a, b, c = ref.run(), twin.run(), same.run()
    assert np.array_equal(a, c)
    n = min(len(a), len(b))
    first = next(i for i in range(n) if a[i]["time"] != b[i]["time"] or a[i]["flow"] != b[i]["flow"]
                 or a[i]["seqno"] != b[i]["seqno"])
    cli("butterfly", S3, "--at", "120", "--until", "200", "-o", str(tmp_path / "bf"), "--no-render", "-q")
    j = json.load(open(tmp_path / "bf" / "butterfly.json"))
    assert first == j["first_differing_loss"]["index"]
    assert b[first]["time"] == j["first_differing_loss"]["twin"]["time_s"]


def test_analyze_is_the_cli_analyze(tmp_path):
    sim = tcpchaos.Simulation(S3, duration=2000)
    losses = sim.run()
    cli("run", S3, "--duration", "2000", "-o", str(tmp_path / "r"), "-q")
    cli("analyze", str(tmp_path / "r"), "--no-render")
    j = json.load(open(tmp_path / "r" / "analysis" / "analysis.json"))
    mine = sim.analyze()
    for k in ("program", "version", "figures"):
        j.pop(k), mine.pop(k)
    assert mine == j  # engine and scenario included
    bare = tcpchaos.analyze(losses, Q=json.load(open(tmp_path / "r" / "summary.json"))["loss_surface"]["Q"])
    for k in ("engine", "scenario"):
        j.pop(k), bare.pop(k)
    bare.pop("program"), bare.pop("version"), bare.pop("figures")
    assert bare == j
    assert 0.3 < j["topological_entropy"]["K0"] <= np.log(3) + 1e-9  # three flows: at most ln 3


def test_experiments_are_the_cli_experiments(tmp_path):
    cases = [
        ("butterfly", ["--at", "20", "--until", "60"], dict(at=20, until=60)),
        ("butterfly", ["--at", "20", "--until", "60", "--model"], dict(at=20, until=60, engine="model")),
        ("lyapunov", ["--duration", "600", "--bases", "3", "--skip", "100", "--spacing", "100"],
         dict(duration=600, bases=3, skip=100, spacing=100)),
        ("basin", ["--at", "20", "--grid", "2", "--duration", "40"], dict(at=20, grid=2, duration=40)),
    ]
    for i, (name, args, kw) in enumerate(cases):
        out = tmp_path / f"{name}{i}"
        cli(name, S3, *args, "-o", str(out), "--no-render", "-q", "--workers", "2")
        want = json.load(open(out / f"{name}.json"))
        got = tcpchaos.experiment(name, S3, workers=2, **kw)
        want["figures"] = got["figures"] = None
        assert got == want, name
    # lyapunov --fsle is the API's "fsle"
    fs = ["--duration", "1500", "--skip", "100", "--bases", "2", "--thresholds", "8", "--delta0", "0.001"]
    cli("lyapunov", S3, "--fsle", "--model", *fs, "--plateau", "0.004:0.5", "-o", str(tmp_path / "f"),
        "--no-render", "-q", "--workers", "2")
    want = json.load(open(tmp_path / "f" / "fsle.json"))
    got = tcpchaos.experiment("fsle", S3, engine="model", workers=2, duration=1500, skip=100, bases=2,
                              thresholds=8, delta0=0.001, plateau="0.004:0.5")
    want["figures"] = got["figures"] = None
    assert got == want and got["plateau"]["automatic"] is False
    cli("orbit", S1, "--ics", "1", "--max-events", "500", "-o", str(tmp_path / "o"), "--no-render", "-q")
    want = json.load(open(tmp_path / "o" / "orbit.json"))
    got = tcpchaos.orbit(S1, ics=1, max_events=500)
    want["figures"] = got["figures"] = None
    assert got == want


def test_progress_and_cancel():
    seen = []
    tcpchaos.basin(S3, at=20, grid=2, duration=40, workers=2, progress=lambda d, t: seen.append((d, t)))
    assert seen and seen[-1] == (8, 8)
    with pytest.raises(tcpchaos.TcpChaosError) as e:
        tcpchaos.basin(S3, at=20, grid=3, duration=40, workers=2, cancel=lambda: True)
    assert e.value.code == 5


def test_errors_carry_the_c_message(tmp_path):
    with pytest.raises(tcpchaos.TcpChaosError, match=r"paper-3tcp.cfg.*nosuch_"):
        tcpchaos.Simulation(S3, sets={"tcp.nosuch_": 1})
    bad = tmp_path / "bad.cfg"
    bad.write_text('name = "x";\nduration = 10;\nlinks = ( { from = "a"; to = "b"; rate = "fast"; delay = "1ms"; } );\n')
    with pytest.raises(tcpchaos.TcpChaosError, match=r"bad.cfg:3"):
        tcpchaos.Scenario(str(bad))
    with pytest.raises(tcpchaos.TcpChaosError, match="at"):
        tcpchaos.butterfly(S3, at="soon")
    with pytest.raises(tcpchaos.TcpChaosError) as e:
        tcpchaos.model(os.path.join(SRC, "scenarios", "test-twoway.cfg"))
    assert e.value.code == 2


def test_queue_windows_scenario():
    sc = tcpchaos.Scenario(S3, duration=50)
    assert (sc.name, sc.nflows, sc.flow_names, sc.duration) == ("paper-3tcp", 3, ["tcp1", "tcp2", "tcp3"], 50)
    s = tcpchaos.Simulation(sc)
    s.run(30)
    waiting, limit = s.queue(0)
    assert limit == 100 and 0 <= waiting <= 100
    assert s.windows.shape == (3,) and (s.windows >= 1).all()
    cw = []
    s.on_cwnd(lambda t, f, c: cw.append((t, f, c)))
    s.run(31)
    assert cw and all(30 <= t <= 31 for t, _, _ in cw)
    assert cw[-1][2] == s.windows[cw[-1][1] - 1]


def test_cdef_covers_the_header():
    header = open(os.path.join(SRC, "include", "tcpchaos.h")).read()
    names = set(re.findall(r"TC_API[^;(]*?\b(tc_\w+)\s*\(", header))
    from tcpchaos._cdef import CDEF
    declared = set(re.findall(r"\b(tc_\w+)\s*\(", CDEF))
    assert names and names <= declared


def test_butterfly_example_reproduces_the_figure_data(tmp_path):
    env = dict(os.environ, PYTHONPATH=os.path.join(SRC, "python"))
    subprocess.run([sys.executable,
                    os.path.join(SRC, "python", "examples", "butterfly.py"), S3],
                   cwd=tmp_path, env=env, check=True, stdout=subprocess.DEVNULL)
    cli("butterfly", S3, "--at", "120", "--until", "200", "-o", str(tmp_path / "bf"), "--no-render", "-q")
    mine = np.loadtxt(tmp_path / "butterfly-py.csv", delimiter=",", skiprows=1)
    want = np.loadtxt(tmp_path / "bf" / "trajectories.csv", delimiter=",", skiprows=1)
    assert mine.shape == want.shape
    assert np.array_equal(mine[:, 1:], want[:, 1:])  # every window of both runs
    assert np.allclose(mine[:, 0], want[:, 0], rtol=0, atol=1e-9)  # sample times (float steps)


def test_run_dir_and_compare_are_the_cli(tmp_path):
    """tc_run_dir writes the CLI's run directory (the same loss stream, byte for byte);
    tc_compare prints the CLI's report, text and JSON, byte for byte."""
    a, b, m = tmp_path / "a", tmp_path / "b", tmp_path / "m"
    cli("run", S3, "--duration", "300", "-o", str(a), "-q")
    tcpchaos.run_dir(S3, str(b), duration=300, sets=["flows.tcp2.start=0.2"])
    tcpchaos.run_dir(S3, str(m), engine="model", duration=300)
    cli("model", S3, "--duration", "300", "-o", str(tmp_path / "m2"), "-q")
    assert (m / "losses.csv").read_bytes() == (tmp_path / "m2" / "losses.csv").read_bytes()
    assert (m / "model.json").exists()
    cli("run", S3, "--duration", "300", "--set", "flows.tcp2.start=0.2", "-o", str(tmp_path / "b2"), "-q")
    assert (b / "losses.csv").read_bytes() == (tmp_path / "b2" / "losses.csv").read_bytes()
    for as_json, flag in ((False, []), (True, ["--json"])):
        want = subprocess.run([CLI, "compare", str(a), str(b), *flag], check=True,
                              capture_output=True, text=True).stdout
        got = tcpchaos.compare(str(a), str(b), as_json=as_json)
        assert got == (json.loads(want) if as_json else want)
    d = tcpchaos.compare(str(a), str(b))
    assert d["first_difference"]["index"] == 1 and d["losses_a"] != d["losses_b"]
    with pytest.raises(tcpchaos.TcpChaosError) as e:
        tcpchaos.compare(str(a), str(tmp_path / "none"))
    assert e.value.code == 2 and "losses.csv" in str(e.value)
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("user data")
    with pytest.raises(tcpchaos.TcpChaosError) as e:
        tcpchaos.run_dir(S3, str(tmp_path / "mine"), duration=10)
    assert e.value.code == 2 and (tmp_path / "mine" / "notes.txt").read_text() == "user data"


def test_sweep_is_the_cli_and_resumes_after_cancel(tmp_path):
    spec = tmp_path / "s.cfg"
    spec.write_text(f'scenario = "{S3}";\nduration = 300.0;\nskip = 20.0;\nengines = "packet";\n'
                    'axes = ( { key = "links.r0-r1.limit"; values = [ 30, 60 ]; } );\n'
                    'ensemble = { size = 2; flows = [ "tcp2" ]; start = [ 0.01, 0.2 ]; };\n')
    cli("sweep", str(spec), "-o", str(tmp_path / "cli"), "-j", "1", "--no-render")
    seen = []
    whole = tcpchaos.sweep(spec, tmp_path / "whole", workers=2,
                           progress=lambda d, t: seen.append((d, t)))
    assert whole["complete"] and whole["report"]["ran"] == 4 and whole["report"]["ok"] == 4
    assert seen[-1] == (4, 4) and len(seen) == 4
    assert [p["engines"]["packet"]["members"] for p in whole["results"]["points"]] == [2, 2]
    for f in ("results.csv", "results.json"):
        assert (tmp_path / "whole" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes()
    cut = tcpchaos.sweep(spec, tmp_path / "cut", workers=1, cancel=lambda: True)
    assert not cut["complete"] and cut["report"]["ran"] < 4 and cut["report"]["not_run"] > 0
    rest = tcpchaos.sweep(spec, tmp_path / "cut", workers=1)
    assert rest["complete"] and rest["report"]["done_before"] == cut["report"]["ran"]
    for f in ("results.csv", "results.json"):
        assert (tmp_path / "cut" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes()
    # Ctrl-C during the sweep: it stops cleanly, keeps what finished, then KeyboardInterrupt
    def ctrl_c(done, total):
        os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        tcpchaos.sweep(spec, tmp_path / "int", workers=1, progress=ctrl_c)
    kept = [d for d in os.listdir(tmp_path / "int" / "runs") if not d.startswith(".")]
    assert 1 <= len(kept) < 4 and not [d for d in kept if ".tmp." in d]
    rest = tcpchaos.sweep(spec, tmp_path / "int", workers=1)
    assert rest["complete"] and rest["report"]["done_before"] == len(kept)
    assert (tmp_path / "int" / "results.csv").read_bytes() == (tmp_path / "cli" / "results.csv").read_bytes()
    with pytest.raises(tcpchaos.TcpChaosError) as e:
        tcpchaos.sweep(tmp_path / "none.cfg", tmp_path / "x")
    assert e.value.code == 2 and "none.cfg" in str(e.value)
