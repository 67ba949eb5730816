"""tcpchaos from Python: the packet-level simulator (identical to ns-2.35), the fluid+phase
model, the chaos analysis and the experiments, over libtcpchaos.so (include/tcpchaos.h) with
cffi. Loss streams are numpy structured arrays with fields time (s), flow (1..N), seqno and
windows (every flow's cwnd_ at the loss, shape (N,)).

    import tcpchaos
    sim = tcpchaos.Simulation("scenarios/paper-3tcp.cfg", duration=2000)
    losses = sim.run()
    twin = sim.clone(); twin.perturb(flow=1, dw=0.01)
    print(tcpchaos.analyze(losses)["topological_entropy"])

The library is found through $TCPCHAOS_LIB (a path to libtcpchaos.so), else the dynamic
loader's search path (after `cmake --install`), else pkg-config. Errors raise TcpChaosError
with the C library's message (file:line:field for scenarios)."""

import ctypes.util
import json
import math
import os
import subprocess

import numpy as np
from cffi import FFI

from ._cdef import CDEF

__all__ = ["TcpChaosError", "Scenario", "Simulation", "analyze", "model", "run_dir", "compare",
           "butterfly",
           "lyapunov", "basin", "orbit", "experiment", "version", "loss_dtype"]

_ffi = FFI()
_ffi.cdef(CDEF)


def _find_library():
    path = os.environ.get("TCPCHAOS_LIB")
    if path:
        return path
    found = ctypes.util.find_library("tcpchaos")
    if found:
        return found
    try:
        libdir = subprocess.run(["pkg-config", "--variable=libdir", "tcpchaos"],
                                capture_output=True, text=True, check=True).stdout.strip()
        cand = os.path.join(libdir, "libtcpchaos.so")
        if os.path.exists(cand):
            return cand
    except (OSError, subprocess.CalledProcessError):
        pass
    raise ImportError("libtcpchaos.so not found: set TCPCHAOS_LIB, or `cmake --install` tcpchaos")


_lib = _ffi.dlopen(_find_library())

TC_PACKET, TC_MODEL = 0, 1
_ENGINES = {"packet": TC_PACKET, "model": TC_MODEL}


class TcpChaosError(Exception):
    """A failure of the C library: .code is its enum tc_status, str() its message."""

    def __init__(self, code, message):
        super().__init__(message)
        self.code = code


def _check(err, result=None):
    if err.code != 0:
        raise TcpChaosError(err.code, _ffi.string(err.message).decode("utf-8", "replace"))
    return result


def _status(code, what):
    if code != 0:
        raise TcpChaosError(code, f"{what}: {_ffi.string(_lib.tc_strerror(code)).decode()}")


def _take_string(p, err):
    if p == _ffi.NULL:
        _check(err)
        raise TcpChaosError(1, "no result")
    try:
        return _ffi.string(p).decode("utf-8")
    finally:
        _lib.tc_free(p)


def version():
    return _ffi.string(_lib.tc_version()).decode()


def loss_dtype(nflows):
    return np.dtype([("time", "f8"), ("flow", "i4"), ("seqno", "i8"),
                     ("windows", "f8", (nflows,))])


def _overrides(duration, sets):
    out = [f"duration={duration}"] if duration is not None else []
    if isinstance(sets, dict):
        sets = [f"{k}={v}" for k, v in sets.items()]
    return out + list(sets or ())


class Scenario:
    """A scenario file (or text=...) with --set overrides: Scenario(path, duration=2000,
    sets={"tcp.window_": 50})."""

    def __init__(self, path=None, *, text=None, duration=None, sets=()):
        err = _ffi.new("tc_error *")
        if (path is None) == (text is None):
            raise TcpChaosError(2, "give a scenario path or text=")
        if text is not None:
            p = _lib.tc_scenario_parse(text.encode(), err)
        else:
            p = _lib.tc_scenario_load(os.fsencode(path), err)
        _check(err)
        self._p = _ffi.gc(p, _lib.tc_scenario_free)
        for kv in _overrides(duration, sets):
            self.set(kv)

    def set(self, key_value, value=None):
        """Apply an override, "key=value" (or key, value)."""
        if value is not None:
            key_value = f"{key_value}={value}"
        err = _ffi.new("tc_error *")
        _lib.tc_scenario_set(self._p, key_value.encode(), err)
        _check(err)
        return self

    @property
    def name(self):
        return _ffi.string(_lib.tc_scenario_name(self._p)).decode("utf-8", "replace")

    @property
    def nflows(self):
        return _lib.tc_scenario_nflows(self._p)

    @property
    def flow_names(self):
        return [_ffi.string(_lib.tc_scenario_flow_name(self._p, f)).decode("utf-8", "replace")
                for f in range(1, self.nflows + 1)]

    @property
    def duration(self):
        return _lib.tc_scenario_duration(self._p)


def _scenario(scenario, duration=None, sets=()):
    if isinstance(scenario, Scenario):
        if duration is not None or sets:
            raise TcpChaosError(2, "duration/sets go to Scenario(...) when passing a Scenario")
        return scenario
    return Scenario(scenario, duration=duration, sets=sets)


class Simulation:
    """One run on the packet engine (engine="packet", identical to ns-2.35) or the fluid+phase
    model (engine="model"). Every loss is recorded; run() returns the record so far."""

    def __init__(self, scenario, *, engine="packet", duration=None, sets=(), _clone_of=None):
        err = _ffi.new("tc_error *")
        if _clone_of is not None:
            p = _lib.tc_sim_clone(_clone_of._p, err)
            self.scenario = _clone_of.scenario
        else:
            self.scenario = _scenario(scenario, duration, sets)
            if engine not in _ENGINES:
                raise TcpChaosError(2, f"engine: expected 'packet' or 'model', got {engine!r}")
            p = _lib.tc_sim_new(self.scenario._p, _ENGINES[engine], err)
        _check(err)
        self._p = _ffi.gc(p, _lib.tc_sim_free)
        self.nflows = _lib.tc_sim_nflows(self._p)
        self._cb = {}

    @property
    def engine(self):
        return "model" if _lib.tc_sim_engine(self._p) == TC_MODEL else "packet"

    def run(self, until=None):
        """Run to `until` seconds (default: the end); the loss record so far."""
        _lib.tc_sim_run(self._p, math.inf if until is None else float(until))
        return self.losses()

    def step(self):
        """Every event of the next instant. True when the run has ended."""
        return bool(_lib.tc_sim_step(self._p))

    def next_loss(self):
        """Run to the next instant with a loss. True when the run has ended."""
        return bool(_lib.tc_sim_next_loss(self._p))

    @property
    def now(self):
        return _lib.tc_sim_now(self._p)

    @property
    def windows(self):
        w = np.empty(self.nflows)
        _lib.tc_sim_windows(self._p, _ffi.from_buffer("double[]", w))
        return w

    def queue(self, d=0):
        """(waiting, limit) of link direction d (2 * link + 0 forward, + 1 back)."""
        wt, lim = _ffi.new("int *"), _ffi.new("int *")
        _status(_lib.tc_sim_queue(self._p, d, wt, lim), f"queue {d}")
        return wt[0], lim[0]

    def perturb(self, flow=None, dw=0.0):
        """cwnd_ += dw now: one flow (1..N), every flow (flow=None), or dw an array of N."""
        if flow is None:
            v = np.broadcast_to(np.asarray(dw, dtype=float), (self.nflows,)).copy()
            _status(_lib.tc_sim_perturb(self._p, _ffi.from_buffer("double[]", v)), "perturb")
        else:
            _status(_lib.tc_sim_perturb_flow(self._p, int(flow), float(dw)), f"perturb {flow}")
        return self

    def clone(self):
        """An independent copy that continues identically (loss record included)."""
        return Simulation(None, _clone_of=self)

    def losses(self, start=0):
        n = _lib.tc_sim_nlosses(self._p) - start
        a = np.zeros(max(n, 0), dtype=loss_dtype(self.nflows))
        if n > 0:
            t = np.empty(n)
            f = np.empty(n, dtype=np.intc)
            q = np.empty(n, dtype=np.int_)
            w = np.empty((n, self.nflows))
            _status(_lib.tc_sim_losses(self._p, start, n, _ffi.from_buffer("double[]", t),
                                       _ffi.from_buffer("int[]", f),
                                       _ffi.from_buffer("long[]", q),
                                       _ffi.from_buffer("double[]", w)), "losses")
            a["time"], a["flow"], a["seqno"], a["windows"] = t, f, q, w
        return a

    def on_loss(self, fn):
        """fn(time, flow, seqno, windows) at every loss from now on (None: stop)."""
        if fn is None:
            self._cb.pop("loss", None)
            return _lib.tc_sim_on_loss(self._p, _ffi.NULL, _ffi.NULL)
        n = self.nflows

        def cb(ctx, t, flow, seqno, w):
            fn(t, flow, seqno, np.frombuffer(_ffi.buffer(w, 8 * n), dtype=float).copy())

        self._cb["loss"] = _ffi.callback("tc_loss_fn", cb)
        return _lib.tc_sim_on_loss(self._p, self._cb["loss"], _ffi.NULL)

    def on_cwnd(self, fn):
        """fn(time, flow, cwnd) at every cwnd_ assignment (packet engine)."""
        if fn is None:
            self._cb.pop("cwnd", None)
            return _lib.tc_sim_on_cwnd(self._p, _ffi.NULL, _ffi.NULL)
        self._cb["cwnd"] = _ffi.callback("tc_cwnd_fn", lambda ctx, t, f, c: fn(t, f, c))
        _status(_lib.tc_sim_on_cwnd(self._p, self._cb["cwnd"], _ffi.NULL), "on_cwnd")

    def analyze(self, outdir=None):
        """analysis.json of this run's losses, as `tcpchaos analyze` writes it, as a dict."""
        err = _ffi.new("tc_error *")
        p = _lib.tc_sim_analyze(self._p, os.fsencode(outdir) if outdir else _ffi.NULL, err)
        return json.loads(_take_string(p, err))


def model(scenario, *, duration=None, sets=()):
    """A Simulation on the fluid+phase model (docs/model.md)."""
    return Simulation(scenario, engine="model", duration=duration, sets=sets)


def analyze(losses, Q=None, outdir=None):
    """The invariants of a loss stream (a structured array as Simulation.run() returns),
    as the dict analysis.json holds."""
    losses = np.asarray(losses)
    nflows = losses.dtype["windows"].shape[0] if "windows" in losses.dtype.names else \
        int(losses["flow"].max())
    t = np.ascontiguousarray(losses["time"], dtype=float)
    f = np.ascontiguousarray(losses["flow"], dtype=np.intc)
    w = (np.ascontiguousarray(losses["windows"], dtype=float)
         if "windows" in losses.dtype.names else None)
    err = _ffi.new("tc_error *")
    p = _lib.tc_analyze(nflows, len(t), _ffi.from_buffer("double[]", t),
                        _ffi.from_buffer("int[]", f),
                        _ffi.from_buffer("double[]", w) if w is not None else _ffi.NULL,
                        math.nan if Q is None else float(Q),
                        os.fsencode(outdir) if outdir else _ffi.NULL, err)
    return json.loads(_take_string(p, err))


def run_dir(scenario, outdir, *, engine="packet", duration=None, sets=()):
    """Write the run directory outdir as `tcpchaos run` (engine "packet") or `tcpchaos model`
    ("model") would: losses.csv, summary.json, ... (docs/formats.md)."""
    sc = _scenario(scenario, duration, sets)
    err = _ffi.new("tc_error *")
    _lib.tc_run_dir(sc._p, _ENGINES[engine], os.fsencode(outdir), err)
    _check(err)


def compare(dir_a, dir_b, *, as_json=True):
    """`tcpchaos compare DIR_A DIR_B`: the comparison of two run directories, as the dict of
    `--json` (as_json=False: the text report)."""
    err = _ffi.new("tc_error *")
    p = _lib.tc_compare(os.fsencode(dir_a), os.fsencode(dir_b), 1 if as_json else 0, err)
    text = _take_string(p, err)
    return json.loads(text) if as_json else text


def experiment(name, scenario, *, outdir=None, engine="packet", workers=0, render=False,
               progress=None, cancel=None, duration=None, sets=(), **options):
    """Run experiment `name` ("butterfly", "lyapunov", "fsle", "basin", "orbit") with the CLI's
    options as keywords (at=120, delta=0.01, flows="1,3", ...); its JSON as a dict. progress:
    fn(done, total); cancel: fn() -> True to stop (raises TcpChaosError, code 5)."""
    sc = _scenario(scenario, duration, sets)
    opts = [_ffi.new("char[]", f"{k}={v}".encode()) for k, v in options.items()]
    argv = _ffi.new("const char *[]", opts + [_ffi.NULL])
    ctl = _ffi.new("tc_run_ctl *")
    ctl.engine = _ENGINES[engine]
    ctl.workers = workers
    ctl.render = 1 if render else 0
    keep = []
    if progress:
        keep.append(_ffi.callback("void(void *, size_t, size_t)",
                                  lambda ctx, d, t: progress(d, t)))
        ctl.progress = keep[-1]
    if cancel:
        keep.append(_ffi.callback("int(void *)", lambda ctx: 1 if cancel() else 0,
                                  onerror=lambda *a: 1))
        ctl.cancel = keep[-1]
    err = _ffi.new("tc_error *")
    p = _lib.tc_experiment(sc._p, name.encode(), argv, ctl,
                           os.fsencode(outdir) if outdir else _ffi.NULL, err)
    return json.loads(_take_string(p, err))


def butterfly(scenario, **kw):
    return experiment("butterfly", scenario, **kw)


def lyapunov(scenario, **kw):
    return experiment("lyapunov", scenario, **kw)


def basin(scenario, **kw):
    return experiment("basin", scenario, **kw)


def orbit(scenario, **kw):
    return experiment("orbit", scenario, **kw)


_SWEEP_REPORT = ("runs", "done_before", "ran", "ran_failed", "not_run", "points", "ok", "failed",
                 "missing")


def sweep(spec, outdir, *, workers=0, render=False, progress=None, cancel=None):
    """`tcpchaos sweep SPEC -o OUTDIR` (docs/sweeps.md): run what OUTDIR lacks and write its
    table. Returns a dict: "complete" (False when cancelled: call again to finish), "report"
    (runs, done_before, ran, ran_failed, not_run, points, ok, failed, missing, notice) and
    "results" (results.json). progress: fn(done, total); cancel: fn() -> True to stop. Ctrl-C
    stops the sweep cleanly (finished runs kept), then raises KeyboardInterrupt."""
    ctl = _ffi.new("tc_run_ctl *")
    ctl.workers = workers
    ctl.render = 1 if render else 0
    interrupted = []

    def stopped(exc, value, tb):  # cffi's onerror: a raise in a callback stops the sweep
        interrupted.append(value)

    def on_cancel(ctx):  # polled every 50 ms: a pending Ctrl-C is raised here
        return 1 if interrupted or (cancel and cancel()) else 0

    keep = [_ffi.callback("int(void *)", on_cancel, onerror=lambda *a: stopped(*a) or 1)]
    ctl.cancel = keep[0]
    if progress:
        keep.append(_ffi.callback("void(void *, size_t, size_t)",
                                  lambda ctx, d, t: progress(d, t), onerror=stopped))
        ctl.progress = keep[-1]
    rep = _ffi.new("tc_sweep_report *")
    err = _ffi.new("tc_error *")
    code = _lib.tc_sweep(os.fsencode(spec), os.fsencode(outdir), ctl, rep, err)
    if interrupted:  # Ctrl-C (or cancel raised) while it ran: stopped cleanly, now re-raised
        raise interrupted[0]
    if code not in (0, 5):
        _check(err)
    report = {k: getattr(rep, k) for k in _SWEEP_REPORT}
    report["notice"] = _ffi.string(rep.notice).decode("utf-8", "replace")
    with open(os.path.join(outdir, "results.json")) as f:
        results = json.load(f)
    return {"complete": code == 0, "report": report, "results": results}

