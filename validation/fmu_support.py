"""Running the RailDrive FMU with fmpy and comparing it with the reference traces.

Shared by the pytest suite (test_fmu.py) and figures.py. Everything here goes through fmpy:
`simulate_fmu` for whole runs, `FMU2Slave` for the runs that need the raw FMI calls.

The FMU is taken from the environment variable RAILDRIVE_FMU, else from
<repository>/target/fmu/RailDrive.fmu (what `cargo run --release -p fmu-build` writes).
"""

from __future__ import annotations

import contextlib
import csv
import json
import math
import os
import re
from dataclasses import dataclass, field

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
TRACES = os.path.join(HERE, "traces")
DEFAULT_FMU = os.path.join(REPO, "target", "fmu", "RailDrive.fmu")

# Tolerances of the validation (issue 4). Deviations of moments are relative to the peak of
# abs(moment) over the reference trace; samples within EVENT_WINDOW of an event are left out
# of the moment comparisons (a few microseconds of event time move a steep flank a lot).
EVENT_TIME_TOL = 2e-3          # s, contact events FMU vs reference
MOMENT_TOL = 5e-3              # of peak, FMU vs reference, away from events
ENERGY_TOL = 5e-3              # relative, final E_motor, W_slip_2, W_slip_3 (and peaks)
ENERGY_FLOOR = 1.0             # J, floor of the denominator (W_slip is 0 in some cases)
STEP_MOMENT_TOL = 2e-3         # of peak, 1 ms vs 50 ms communication steps
EVENT_WINDOW = 5e-3            # s, half width of the window left out around each event

MOMENTS = ("M12", "M13")
ENERGIES = ("E_motor", "W_slip_2", "W_slip_3")
PEAKS = ("M12_peak", "M13_peak")
COUNTERS = ("slips_2", "slips_3")
MODE_NAMES = {"stick": 0, "skid": 1, "spin": -1}


class FmuMissing(Exception):
    pass


def fmu_path() -> str:
    """The FMU under test; raises FmuMissing (with what to do) if it is not there."""
    path = os.environ.get("RAILDRIVE_FMU") or DEFAULT_FMU
    if not os.path.isfile(path):
        raise FmuMissing(
            "RailDrive FMU not found at %s (RAILDRIVE_FMU=%r). Build it with "
            "`cargo run --release -p fmu-build` (it writes target/fmu/RailDrive.fmu) or point "
            "RAILDRIVE_FMU at a built FMU." % (path, os.environ.get("RAILDRIVE_FMU")))
    return path


# --------------------------------------------------------------------------------------------
# cases


@dataclass
class Event:
    time: float
    wheel: int          # 0 = vehicle
    kind: str           # contact, rotation, rest
    old: int
    new: int


@dataclass
class Case:
    name: str
    start: float
    stop: float
    step: float
    rtol: float
    params: dict
    inputs: np.ndarray | None       # as fmpy.util.read_csv returns it (None: no _in.csv)
    events: list
    _trace: np.ndarray | None = field(default=None, repr=False)
    _ref: np.ndarray | None = field(default=None, repr=False)

    @property
    def trace(self) -> np.ndarray:
        """<case>_ref.csv as committed (structured array, FMI cross-check layout): the lean
        subset of the reference's 1 ms samples, read on demand."""
        if self._trace is None:
            from fmpy.util import read_csv
            self._trace = read_csv(os.path.join(TRACES, self.name + "_ref.csv"))
        return self._trace

    @property
    def ref(self) -> np.ndarray:
        """The reference on the full grid (StepSize of _ref.opt, 1 ms), where the FMU is
        sampled: the trace interpolated linearly, which reproduces every 1 ms sample of the
        reference within 1e-5 of each signal's peak (make_traces.py checks that when it
        writes the trace; the validation README says why)."""
        if self._ref is None:
            self._ref = on_grid(self.trace, self.start, self.stop, self.step)
        return self._ref

    @property
    def contact_events(self):
        return [e for e in self.events if e.kind == "contact"]



def fmu_or_fail() -> str:
    """The FMU under test in a pytest test, or a loud failure saying how to build it (never a
    skip)."""
    import pytest

    try:
        return fmu_path()
    except FmuMissing as e:
        pytest.fail(str(e), pytrace=False)

def on_grid(trace: np.ndarray, start: float, stop: float, step: float) -> np.ndarray:
    """A lean trace (its times a subset of the grid start + k*step, first and last included)
    on the whole grid, every column interpolated linearly between the trace's rows. The
    trace keeps every row where an integer column changes, so those come out exactly, and a
    value at an event or input step time is the left limit, as in the trace."""
    n = int(round((stop - start) / step))
    per_s = 1.0 / step
    if abs(round(per_s) - per_s) < 1e-9:           # the reference's own grid: k / 1000
        t = start + np.arange(n + 1) / round(per_s)
    else:
        t = start + np.arange(n + 1) * step
    tt = np.asarray(trace["time"], dtype=float)
    if tt[0] > t[0] + 1e-9 or tt[-1] < t[-1] - 1e-9 or np.any(np.diff(tt) <= 0):
        raise ValueError("trace from %g to %g s (%d rows) does not cover [%g, %g] s in "
                         "increasing time" % (tt[0], tt[-1], tt.size, t[0], t[-1]))
    out = np.zeros(t.size, dtype=[(name, np.float64) for name in trace.dtype.names])
    out["time"] = t
    for name in trace.dtype.names[1:]:
        out[name] = np.interp(t, tt, np.asarray(trace[name], dtype=float))
    return out


def case_names() -> list:
    return sorted(f[:-len("_ref.csv")] for f in os.listdir(TRACES) if f.endswith("_ref.csv"))


def read_opt(path) -> dict:
    opt = {}
    with open(path) as f:
        for line in f:
            if "," in line:
                k, v = line.split(",", 1)
                opt[k.strip()] = float(v)
    return opt


def load_case(name) -> Case:
    from fmpy.util import read_csv
    base = os.path.join(TRACES, name)
    opt = read_opt(base + "_ref.opt")
    with open(base + "_params.json") as f:
        params = json.load(f)
    inputs = read_csv(base + "_in.csv") if os.path.exists(base + "_in.csv") else None
    events = []
    with open(base + "_events.csv") as f:
        for row in csv.DictReader(f):
            events.append(Event(float(row["time"]), int(row["wheel"]), row["kind"],
                                int(row["old"]), int(row["new"])))
    return Case(name, opt["StartTime"], opt["StopTime"], opt.get("StepSize", 1e-3),
                opt.get("RelTol", 1e-8), params, inputs, events)


def inputs_for_derivatives(inputs: np.ndarray | None) -> np.ndarray | None:
    """The input table of _in.csv prepared for fmpy with set_input_derivatives=True.

    _in.csv describes piecewise-linear signals (a step is two rows with the same time). The
    reference uses exactly that signal. fmpy, asked to set input derivatives, sends at every
    communication point the value and the slope of the table segment that contains the point;
    at a breakpoint that is not marked as an event it takes the segment to the *left* (it
    searches with side='left'), i.e. the slope that has just ended: at the start of a ramp the
    FMU would get slope 0 for one step, and at its end it would extrapolate the ramp for one
    step (P3 in `liftoff` would go negative). A row written twice is an event for fmpy, and
    there it takes the segment to the right. So every interior breakpoint that is not already a
    step is written twice (same value, no step): the FMU then gets the exact piecewise-linear
    signal of the reference, independent of the communication step size.
    """
    if inputs is None:
        return None
    t = inputs["time"]
    rows = []
    for i in range(len(inputs)):
        rows.append(inputs[i])
        interior = 0 < i < len(inputs) - 1
        if interior and t[i - 1] != t[i] and t[i + 1] != t[i]:
            rows.append(inputs[i])
    return np.array(rows, dtype=inputs.dtype)


# --------------------------------------------------------------------------------------------
# runs


@dataclass
class Run:
    case: str
    interval: float
    result: np.ndarray
    calls: int = 0
    calls_not_ok: list = field(default_factory=list)    # fmi_call_logger lines, status != OK
    log: list = field(default_factory=list)             # (status, category, message) from the FMU
    instantiate_call: str = ""

    @property
    def logged_contact_events(self):
        """Contact-mode changes the FMU logged (category logEvents): [(t, wheel, old, new)]."""
        out = []
        pat = re.compile(r"t = ([-+0-9.eE]+) s: wheel (\d) contact (\w+) -> (\w+)")
        for status, category, message in self.log:
            m = pat.search(message)
            if m and m.group(3) in MODE_NAMES and m.group(4) in MODE_NAMES:
                out.append((float(m.group(1)), int(m.group(2)), MODE_NAMES[m.group(3)],
                            MODE_NAMES[m.group(4)]))
        return out

    @property
    def log_not_ok(self):
        return [x for x in self.log if x[0] != 0]


@contextlib.contextmanager
def _input_derivative_buffers_fixed():
    """Work around a bug of fmpy 0.3.32 (the installed, newest version): its Input class
    allocates the buffer for the input derivatives with a fixed length of 9
    (`derivatives=(value_type * 9)()` in fmpy/simulation.py), so simulate_fmu(...,
    set_input_derivatives=True) raises "ValueError: Can only assign sequence of same size" for
    any FMU that does not have exactly 9 continuous Real inputs (RailDrive has 5). While this
    context is active, the buffer is re-allocated with one value per input after fmpy built
    it; nothing else of fmpy's input handling changes. This is a bug of the importer, not of
    the FMU."""
    import fmpy.simulation as sim
    original = sim.Input.__init__

    def init(self, *args, **kwargs):
        original(self, *args, **kwargs)
        for j, info in enumerate(getattr(self, "continuous", None) or []):
            n = len(info.vrs)
            if len(info.derivatives) != n:
                self.continuous[j] = info._replace(derivatives=(info.values._type_ * n)())

    sim.Input.__init__ = init
    try:
        yield
    finally:
        sim.Input.__init__ = original


def simulate(case: Case, fmu: str, interval: float = 0.001, stop: float | None = None,
             set_input_derivatives: bool = True, debug_logging: bool = True,
             solver: str | None = None, rtol: float | None = None,
             step_finished=None) -> Run:
    """One fmpy.simulate_fmu run of a case, with the FMI calls and the FMU's log recorded:
    co-simulation, or with `solver` ('CVode', 'Euler') model exchange, where fmpy integrates
    and applies the inputs of the table at its own evaluations (it stops at their steps), and
    samples only the output grid (record_events=False). `rtol` replaces the case's;
    `step_finished` is fmpy's callback after every step."""
    from fmpy import simulate_fmu

    run = Run(case.name, interval, None)

    def call_logger(message):
        run.calls += 1
        if message.startswith(("fmi2Instantiate(", "fmi3Instantiate")):
            run.instantiate_call = message
        if " -> " in message:
            status = message.rsplit(" -> ", 1)[1]
            if status != "OK" and not status.startswith("0x"):
                run.calls_not_ok.append(message)

    def logger(*args):
        # FMI 2.0: (component, instance, status, category, message); FMI 3.0's logMessage:
        # (instanceEnvironment, status, category, message).
        status, category, message = args[-3:]
        run.log.append((int(status), category.decode("utf-8", "replace"),
                        message.decode("utf-8", "replace")))

    inputs = case.inputs
    exchange = {}
    if solver is not None:
        set_input_derivatives = False
        exchange = dict(fmi_type="ModelExchange", solver=solver, record_events=False,
                        step_size=interval)
    if set_input_derivatives:
        inputs = inputs_for_derivatives(inputs)
    with _input_derivative_buffers_fixed():
        run.result = simulate_fmu(
            fmu, **({"fmi_type": "CoSimulation"} | exchange), start_time=case.start,
            stop_time=case.stop if stop is None else stop,
            relative_tolerance=case.rtol if rtol is None else rtol,
            output_interval=interval, start_values=dict(case.params), input=inputs,
            set_input_derivatives=set_input_derivatives and inputs is not None,
            debug_logging=debug_logging, logger=logger, fmi_call_logger=call_logger,
            step_finished=step_finished)
    return run


# --------------------------------------------------------------------------------------------
# comparisons: each returns (problems, stats); a problem names case, signal, time and size


def _col(a, name):
    return np.asarray(a[name], dtype=float)


def grid_index(t, step):
    k = np.rint(np.asarray(t) / step).astype(np.int64)
    return k


def mode_changes(result, step=1e-3):
    """Contact-mode changes seen in the sampled mode_2/mode_3 columns:
    [(t_before, t_after, wheel, old, new)] (the change lies in (t_before, t_after])."""
    t = _col(result, "time")
    out = []
    for wheel in (2, 3):
        m = np.rint(_col(result, "mode_%d" % wheel)).astype(int)
        for j in np.flatnonzero(np.diff(m)) + 1:
            out.append((t[j - 1], t[j], wheel, int(m[j - 1]), int(m[j])))
    out.sort(key=lambda e: (e[1], e[2]))
    return out


def event_mask(t, times, window=EVENT_WINDOW):
    """True where a sample is farther than `window` from every time in `times`."""
    t = np.asarray(t)
    keep = np.ones(t.shape, bool)
    for te in times:
        keep &= np.abs(t - te) > window
    return keep


def _fmt_t(t):
    return "%.4f s" % t


def check_cross_check(case: Case, result) -> tuple:
    """fmpy.cross_check.validate_result; on failure the message is completed with the worst
    outlier (time, value, band) of the failing signal."""
    from fmpy.cross_check import validate_result, validate_signal
    ref = case.trace        # the committed file, as an FMI cross-check reads it
    msg = validate_result(result, ref, case.start, case.stop)
    stats = {}
    if msg is None:
        return [], stats
    problem = "%s: fmpy.cross_check.validate_result: %s" % (case.name, msg)
    m = re.search(r'variable "([^"]+)"', msg)
    if m and m.group(1) in result.dtype.names:
        name = m.group(1)
        t = _col(result, "time")
        y = _col(result, name)
        t_band, y_min, y_max, out = validate_signal(t, y, _col(ref, "time"), _col(ref, name),
                                                    case.start, case.stop)
        lo = np.interp(t, t_band, y_min)
        hi = np.interp(t, t_band, y_max)
        excess = np.where(y < lo, lo - y, np.where(y > hi, y - hi, 0.0))
        j = int(np.argmax(excess))
        problem += ("; %s: %.1f %% of the samples outside the band, worst at t = %s: FMU %.6g, "
                    "band [%.6g, %.6g], outside by %.3g"
                    % (name, 100.0 * np.mean(out), _fmt_t(t[j]), y[j], lo[j], hi[j], excess[j]))
    return [problem], stats


def check_contact_events(case: Case, run_or_result, logged=None,
                         tol: float = EVENT_TIME_TOL) -> tuple:
    """Same sequence of contact-mode changes as the reference, event times within `tol`
    (2 ms unless given).

    The FMU's sequence comes from its mode_2/mode_3 outputs on the 1 ms grid; a change seen
    between samples t_a < t_b lies in (t_a, t_b]. Where the FMU logged that change (logEvents)
    inside this interval the logged time is taken; otherwise the worst case over the interval
    is used (the check then holds for any event time the samples allow)."""
    result = run_or_result
    if isinstance(run_or_result, Run):
        result = run_or_result.result
        logged = run_or_result.logged_contact_events if logged is None else logged
    logged = logged or []
    problems = []
    fmu = mode_changes(result)
    ref = case.contact_events
    seq_fmu = [(w, o, n) for (_, _, w, o, n) in fmu]
    seq_ref = [(e.wheel, e.old, e.new) for e in ref]
    stats = {"n_contact_events": len(ref), "max_event_dt": 0.0, "event_dt": []}
    if seq_fmu != seq_ref:
        # name the first difference
        i = next((i for i, (a, b) in enumerate(zip(seq_fmu, seq_ref)) if a != b),
                 min(len(seq_fmu), len(seq_ref)))
        def describe(seq, times, i):
            if i >= len(seq):
                return "nothing"
            w, o, n = seq[i]
            return "wheel %d %+d -> %+d at %s" % (w, o, n, times[i])
        problems.append(
            "%s: contact-mode sequence differs at change #%d (mode_2/mode_3): FMU has %s, the "
            "reference has %s (FMU: %d changes, reference: %d)"
            % (case.name, i + 1,
               describe(seq_fmu, ["(%s, %s]" % (_fmt_t(a), _fmt_t(b)) for a, b, *_ in fmu], i),
               describe(seq_ref, [_fmt_t(e.time) for e in ref], i), len(fmu), len(ref)))
        return problems, stats
    for (ta, tb, w, o, n), e in zip(fmu, ref):
        cand = [tl for (tl, wl, ol, nl) in logged
                if wl == w and ol == o and nl == n and ta - 1e-9 < tl <= tb + 1e-9]
        if cand:
            t_fmu = min(cand, key=lambda x: abs(x - e.time))
            dt = t_fmu - e.time
            where = "t = %.6f s (logged)" % t_fmu
        else:
            dt = max(ta - e.time, tb - e.time, key=abs)
            where = "t in (%.3f, %.3f] s (from the samples)" % (ta, tb)
        stats["event_dt"].append(dt)
        stats["max_event_dt"] = max(stats["max_event_dt"], abs(dt))
        if abs(dt) > tol:
            problems.append(
                "%s: contact event wheel %d %+d -> %+d: FMU at %s, reference at t = %.6f s: "
                "off by %.2f ms (limit %.1f ms)"
                % (case.name, w, o, n, where, e.time, dt * 1e3, tol * 1e3))
    return problems, stats


def _compare_finals(case_name, a, b, what, tol, label_a="FMU", label_b="reference"):
    problems, stats = [], {}
    t_end = float(_col(a, "time")[-1])
    for name in COUNTERS:
        va, vb = int(round(_col(a, name)[-1])), int(round(_col(b, name)[-1]))
        stats[name] = (va, vb)
        if va != vb:
            problems.append("%s: final %s at t = %s: %s %d, %s %d (%s)"
                            % (case_name, name, _fmt_t(t_end), label_a, va, label_b, vb, what))
    for name in ENERGIES:
        va, vb = float(_col(a, name)[-1]), float(_col(b, name)[-1])
        rel = abs(va - vb) / max(abs(vb), ENERGY_FLOOR)
        stats[name] = rel
        if not rel <= tol:
            problems.append("%s: final %s at t = %s: %s %.6g J, %s %.6g J: deviation %.3g J = "
                            "%.3f %% (limit %.2f %%, floor %g J; %s)"
                            % (case_name, name, _fmt_t(t_end), label_a, va, label_b, vb,
                               va - vb, 100 * rel, 100 * tol, ENERGY_FLOOR, what))
    for name in PEAKS:
        va, vb = float(_col(a, name)[-1]), float(_col(b, name)[-1])
        rel = abs(va - vb) / max(abs(vb), ENERGY_FLOOR)
        stats[name] = rel
        if not rel <= tol:
            problems.append("%s: final %s at t = %s: %s %.6g N m, %s %.6g N m: deviation "
                            "%.3g N m = %.3f %% of the peak (limit %.2f %%; %s)"
                            % (case_name, name, _fmt_t(t_end), label_a, va, label_b, vb,
                               va - vb, 100 * rel, 100 * tol, what))
    return problems, stats


def _compare_moments(case_name, t, a, b, peaks, keep, tol, what, label_a, label_b,
                     events=()):
    problems, stats = [], {}
    for name in MOMENTS:
        ya, yb = _col(a, name), _col(b, name)
        dev = np.where(keep, np.abs(ya - yb), 0.0) / peaks[name]
        j = int(np.argmax(dev))
        stats[name] = (float(dev[j]), float(t[j]))
        if not dev[j] <= tol:
            n_bad = int(np.sum(dev > tol))
            near = ""
            if len(events):
                te = min(events, key=lambda x: abs(x - t[j]))
                near = "; nearest reference event at t = %.4f s, %.1f ms %s" % (
                    te, abs(t[j] - te) * 1e3, "before" if te < t[j] else "after")
            problems.append(
                "%s: %s at t = %s: %s %.6g N m, %s %.6g N m: deviation %.4g N m = %.3f %% of the "
                "peak %.6g N m (limit %.2f %%; %d samples over the limit; %s, samples within "
                "%g ms of an event left out%s)"
                % (case_name, name, _fmt_t(t[j]), label_a, ya[j], label_b, yb[j], ya[j] - yb[j],
                   100 * dev[j], peaks[name], 100 * tol, n_bad, what, EVENT_WINDOW * 1e3, near))
    return problems, stats


def all_event_times(case: Case, result=None):
    times = [e.time for e in case.events]
    if result is not None:
        for ta, tb, *_ in mode_changes(result):
            times += [ta, tb]
    return times


def check_against_reference(case: Case, result) -> tuple:
    """Branch moments within 0.5 % of their peak away from events; final counters equal,
    energies and peaks within 0.5 %."""
    ref = case.ref
    t = _col(result, "time")
    t_ref = _col(ref, "time")
    problems = []
    if t.shape != t_ref.shape or not np.allclose(t, t_ref, rtol=0, atol=1e-9):
        return ["%s: the FMU result has %d samples from %g to %g s, the reference %d from %g to "
                "%g s: not the same 1 ms grid" % (case.name, t.size, t[0], t[-1], t_ref.size,
                                                  t_ref[0], t_ref[-1])], {}
    peaks = {n: float(np.max(np.abs(_col(ref, n)))) for n in MOMENTS}
    keep = event_mask(t, all_event_times(case, result))
    p1, s1 = _compare_moments(case.name, t, result, ref, peaks, keep, MOMENT_TOL,
                              "FMU vs reference", "FMU", "reference",
                              [e.time for e in case.events])
    p2, s2 = _compare_finals(case.name, result, ref, "FMU vs reference", ENERGY_TOL)
    return problems + p1 + p2, {**s1, **s2}


def check_step_independence(case: Case, fine, coarse) -> tuple:
    """A run with 50 ms communication steps against one with 1 ms: same moments at the common
    time points (within 0.2 % of the peak away from events), same peaks, counts, energies."""
    tf, tc = _col(fine, "time"), _col(coarse, "time")
    kf, kc = np.rint(tf * 1e6).astype(np.int64), np.rint(tc * 1e6).astype(np.int64)
    common, i_f, i_c = np.intersect1d(kf, kc, return_indices=True)
    a, b = coarse[i_c], fine[i_f]
    t = tf[i_f]
    peaks = {n: float(np.max(np.abs(_col(fine, n)))) for n in MOMENTS}
    keep = event_mask(t, all_event_times(case, fine))
    what = "50 ms vs 1 ms communication steps"
    p1, s1 = _compare_moments(case.name, t, a, b, peaks, keep, STEP_MOMENT_TOL, what,
                              "50 ms steps", "1 ms steps", [e.time for e in case.events])
    p2, s2 = _compare_finals(case.name, coarse, fine, what, STEP_MOMENT_TOL,
                             "50 ms steps", "1 ms steps")
    s1["n_common"] = int(common.size)
    return p1 + p2, {**s1, **s2}


# --------------------------------------------------------------------------------------------
# raw FMI (fmpy.fmi2.FMU2Slave)

def result_names(md):
    return [v for v in md.modelVariables if v.causality == "output"]


class Slave:
    """An FMU2Slave instance of a case, stepped by hand, recording every output each step."""

    def __init__(self, unzipdir, md, case: Case, instance_name, init=True):
        from fmpy.fmi2 import FMU2Slave
        self.md, self.case = md, case
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                             modelIdentifier=md.coSimulation.modelIdentifier,
                             instanceName=instance_name)
        self.fmu.instantiate(loggingOn=False)
        self.vars = {v.name: v for v in md.modelVariables}
        outs = result_names(md)
        self.out_real = [v.valueReference for v in outs if v.type == "Real"]
        self.out_int = [v.valueReference for v in outs if v.type == "Integer"]
        self.out_bool = [v.valueReference for v in outs if v.type == "Boolean"]
        self.out_names = ([v.name for v in outs if v.type == "Real"]
                          + [v.name for v in outs if v.type == "Integer"]
                          + [v.name for v in outs if v.type == "Boolean"])
        self.in_names = [v.name for v in md.modelVariables if v.causality == "input"]
        self.time = case.start
        if init:
            self.initialize()

    def initialize(self):
        f, case = self.fmu, self.case
        f.setupExperiment(tolerance=case.rtol, startTime=case.start, stopTime=case.stop)
        for name, value in case.params.items():
            v = self.vars[name]
            if v.type == "Real":
                f.setReal([v.valueReference], [float(value)])
            else:
                f.setInteger([v.valueReference], [int(value)])
        f.enterInitializationMode()
        self.set_inputs(case.start)
        f.exitInitializationMode()

    def set_inputs(self, t):
        """Inputs at t (right limit) and their slopes, from the case's piecewise-linear table."""
        inp = self.case.inputs
        if inp is None:
            return
        tt = inp["time"]
        i = int(np.searchsorted(tt, t + 1e-12, side="right")) - 1
        i = min(max(i, 0), len(tt) - 1)
        vrs, vals, ders = [], [], []
        for name in self.in_names:
            if name not in inp.dtype.names:
                continue
            y = inp[name]
            if i + 1 < len(tt) and tt[i + 1] > tt[i]:
                slope = (y[i + 1] - y[i]) / (tt[i + 1] - tt[i])
                val = y[i] + slope * (t - tt[i])
            else:
                slope, val = 0.0, y[i]
            vrs.append(self.vars[name].valueReference)
            vals.append(float(val))
            ders.append(float(slope))
        self.fmu.setReal(vrs, vals)
        self.fmu.setRealInputDerivatives(vrs, [1] * len(vrs), ders)

    def outputs(self):
        f = self.fmu
        return np.concatenate([np.asarray(f.getReal(self.out_real), float),
                               np.asarray(f.getInteger(self.out_int), float),
                               np.asarray(f.getBoolean(self.out_bool), float)])

    def step_to(self, k, h):
        """One communication step to t = start + k*h (inputs set at the step's start)."""
        self.set_inputs(self.time)
        t_next = self.case.start + k * h
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=t_next - self.time)
        self.time = t_next
        return self.outputs()

    def free(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()


def first_difference(case_name, what, t, a, b, names):
    """For bitwise comparisons: where two output tables (rows = time) first differ."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.shape != b.shape:
        return "%s: %s: shapes differ: %s vs %s" % (case_name, what, a.shape, b.shape)
    diff = a.view(np.uint64) != b.view(np.uint64)
    if not diff.any():
        return None
    i, j = np.argwhere(diff)[0]
    return ("%s: %s: not bit-identical: first at t = %.4f s, %s = %r vs %r (difference %.3g; "
            "%d of %d values differ)" % (case_name, what, t[i], names[j], a[i, j], b[i, j],
                                         a[i, j] - b[i, j], int(diff.sum()), diff.size))
