"""Validation of the built RailVehicle FMU with fmpy against the independent vehicle reference
(validation/reference/vehicle.py) on the cases of validation/vehicle_cases.py.

Run (with the FMU built):  .venv/bin/python -m pytest validation/test_vehicle_fmu.py -q
The FMU is $RAILVEHICLE_FMU, else target/fmu/RailVehicle.fmu; without it every test here
fails and says how to build it.

Every run goes through fmpy's FMU2Slave, stepped by hand (co-simulation at the cases' rtol
1e-10): the parameters of the case (the track file through the String parameter `track`), its
piecewise-linear inputs set at every communication point with their slopes over the step
(fmi2SetRealInputDerivatives: the ramps are exact; a step of f0 is a new value at a
communication point), every output read after every step. Per case:

- the same sequence of contact events per wheel as the reference (lift-offs, touch-downs,
  contact-mode changes with old and new mode; the FMU's from its logEvents messages), every
  event within 2 ms of the reference's, and the sampled j.contact and j.mode equal to the
  reference's away from events;
- the branch moments A.M12 .. B.M13 and the loads A2.P .. B3.P within 0.5 % of their peak at
  every 1 ms point more than 5 ms away from the reference's events; the final counters
  (slips, lift-offs) equal;
- 50 ms communication steps give the same moments and loads at the common points within
  0.2 % of the peak (away from events), the same counters and peaks (0.2 %);
- the energy balance of docs/vehicle.md section 6 closes within 1e-6 of the energy put in;
- no FMI call fails and the FMU logs nothing above OK.

Model exchange (the FMI 2.0 archive's, fmpy's CVode at rtol 1e-8) on the cases without
inputs over their first 1.5 s: moments and loads within 0.5 % of their peak away from events,
the counters. The cases with inputs in model exchange over their whole run through a loop of
our own on fmpy's FMU2Model and CVode (me_simulate: the inputs exact at every evaluation,
their breakpoints time events, the rail heights' rates j.zr_rate the slopes of j.zr): the
contact events within 1 ms, the sampled contact states, moments and loads within 0.5 %, the
counters. The energy balance in model exchange at rtol 1e-10 over the first 1.5 s
of every case within 1e-6. fmpy's fixed-step forward Euler (0.1 ms) in model exchange as a
smoke check on warp_beyond and dip_left: every call OK, the sampled contact states the
reference's 5 ms away from events.

Besides: fmpy.validation.validate_fmu, FMU state get/set and serialization (bitwise), a track
path with spaces (bitwise the same run), and the track-file errors at initialization
(missing, empty, unsorted, non-numeric, non-finite), each naming file, line and reason.
"""

import functools
import os
import re
import shutil
import types
import sys
import tempfile

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from reference.vehicle import simulate as reference_simulate  # noqa: E402
from vehicle_cases import DIP_TRACK, VEHICLE_CASES  # noqa: E402

REPO = os.path.dirname(HERE)
DEFAULT_FMU = os.path.join(REPO, "target", "fmu", "RailVehicle.fmu")

WHEELS = ("A2", "A3", "B2", "B3")
GROUPS = ("A", "B")
MOMENTS = tuple(f"{g}.{m}" for g in GROUPS for m in ("M12", "M13"))
LOADS = tuple(f"{j}.P" for j in WHEELS)
COUNTERS = tuple(f"{j}.{k}" for j in WHEELS for k in ("slips", "lift_offs"))
PEAKS = tuple(f"{g}.{m}_peak" for g in GROUPS for m in ("M12", "M13")) + tuple(
    f"{j}.{k}" for j in WHEELS for k in ("P_peak", "P_min"))
ENERGY_IN = ("E_motor", "W_rail", "W_transfer")
ENERGY_OUT = ("E_kinetic", "E_elastic", "E_potential", "E_damping", "E_rolling",
              "E_released") + tuple(f"{j}.W_slip" for j in WHEELS)

FINE, COARSE = 1e-3, 5e-2      # s, communication steps
EVENT_TIME_TOL = 2e-3          # s, a contact change FMU against reference
SIGNAL_TOL = 5e-3              # of the peak, moments and loads against the reference
STEP_TOL = 2e-3                # of the peak, 50 ms against 1 ms steps
EVENT_WINDOW = 5e-3            # s, half width of the window left out around each event
ENERGY_TOL = 1e-6              # relative to the largest energy put in

CASES = sorted(VEHICLE_CASES)


def fmu():
    path = os.environ.get("RAILVEHICLE_FMU") or DEFAULT_FMU
    if not os.path.isfile(path):
        pytest.fail("RailVehicle FMU not found at %s (RAILVEHICLE_FMU=%r). Build it with "
                    "`cargo run --release -p fmu-build` (it writes target/fmu/RailVehicle.fmu) "
                    "or point RAILVEHICLE_FMU at a built FMU."
                    % (path, os.environ.get("RAILVEHICLE_FMU")))
    return path


@functools.lru_cache(maxsize=None)
def unzipped():
    """The FMU extracted once per session, and its model description."""
    from fmpy import extract, read_model_description
    d = tempfile.mkdtemp(prefix="railvehicle-")
    extract(fmu(), d)
    return d, read_model_description(d)


def report(problems):
    assert not problems, "\n".join(problems)


# --------------------------------------------------------------------------------------------
# running the FMU by hand through FMU2Slave


class Vehicle:
    """One RailVehicle instance (FMU2Slave) for a case's parameters and inputs, its log
    recorded."""

    def __init__(self, name, params, inputs, t_end, rtol=1e-10, instance=None, unzipdir=None):
        from ctypes import byref
        from fmpy.fmi2 import (FMU2Slave, defaultCallbacks, fmi2CallbackFunctions,
                               fmi2CallbackLoggerTYPE)
        d, md = unzipped()
        self.name, self.md = name, md
        self.params, self.inputs, self.t_end, self.rtol = params, inputs, t_end, rtol
        self.vars = {v.name: v for v in md.modelVariables}
        self.log = []

        def logger(env, instance_name, status, category, message):
            self.log.append((int(status), (category or b"").decode("utf-8", "replace"),
                             (message or b"").decode("utf-8", "replace")))

        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = fmi2CallbackLoggerTYPE(logger)
        self._callbacks.allocateMemory = defaultCallbacks.allocateMemory
        self._callbacks.freeMemory = defaultCallbacks.freeMemory
        try:
            from fmpy.logging import addLoggerProxy
            addLoggerProxy(byref(self._callbacks))
        except ImportError:
            pass
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir or d,
                             modelIdentifier=md.coSimulation.modelIdentifier,
                             instanceName=instance or name)
        self.fmu.instantiate(callbacks=self._callbacks, loggingOn=True)
        outs = [v for v in md.modelVariables if v.causality == "output"]
        self.out_vrs = {t: [v.valueReference for v in outs if v.type == t]
                        for t in ("Real", "Integer", "Boolean")}
        self.out_names = [v.name for t in ("Real", "Integer", "Boolean")
                          for v in outs if v.type == t]
        # The reference's inputs; the rail-height rates j.zr_rate stay 0: co-simulation gives
        # the rates as the input derivatives of j.zr (docs/vehicle.md section 2)
        self.in_names = [v.name for v in md.modelVariables
                         if v.causality == "input" and v.name in inputs.signals]
        self.time = 0.0

    def set_parameters(self):
        f = self.fmu
        for name, value in self.params.to_fmu().items():
            if name == "track" and value == "":
                continue                        # the start value: the perfect track
            v = self.vars[name]
            if v.type == "Real":
                f.setReal([v.valueReference], [float(value)])
            elif v.type == "String":
                f.setString([v.valueReference], [str(value)])
            else:
                f.setInteger([v.valueReference], [int(value)])

    def initialize(self):
        """Up to fmi2ExitInitializationMode (an exception if it fails; see self.log)."""
        f = self.fmu
        f.setupExperiment(tolerance=self.rtol, startTime=0.0, stopTime=self.t_end)
        self.set_parameters()
        f.enterInitializationMode()
        self.set_inputs(0.0, FINE)
        f.exitInitializationMode()
        return self

    def set_inputs(self, t, h):
        """The inputs at t (right limit) and their slopes over [t, t + h]: exact for the
        cases' ramps, whose breakpoints lie on the communication points."""
        vrs, vals, ders = [], [], []
        for name in self.in_names:
            sig = self.inputs.signals[name]
            inside = [b for b in sig.breakpoints() if t + 1e-9 < b < t + h - 1e-9]
            assert not inside, "%s: %s has a breakpoint at %s inside the step %s..%s" % (
                self.name, name, inside, t, t + h)
            # a breakpoint within 1e-9 s of t is at t (k*h is not exact in binary)
            near = [b for b in sig.breakpoints() if abs(b - t) <= 1e-9]
            ta = near[0] if near else t
            va = sig.right(ta)
            vals.append(float(va))
            ders.append(float((sig.left(t + h) - va) / (t + h - ta)))
            vrs.append(self.vars[name].valueReference)
        self.fmu.setReal(vrs, vals)
        self.fmu.setRealInputDerivatives(vrs, [1] * len(vrs), ders)

    def outputs(self):
        f = self.fmu
        return np.concatenate([np.asarray(f.getReal(self.out_vrs["Real"]), float),
                               np.asarray(f.getInteger(self.out_vrs["Integer"]), float),
                               np.asarray(f.getBoolean(self.out_vrs["Boolean"]), float)])

    def run(self, t_stop, h):
        """Steps of h from the current time to t_stop; the outputs after every step (and
        first at the current time): (times, table with one column per output)."""
        t0 = self.time
        n = int(round((t_stop - t0) / h))
        times = t0 + h * np.arange(n + 1)
        rows = [self.outputs()]
        for k in range(1, n + 1):
            self.set_inputs(self.time, times[k] - self.time)
            self.fmu.doStep(currentCommunicationPoint=self.time,
                            communicationStepSize=times[k] - self.time)
            self.time = times[k]
            rows.append(self.outputs())
        return times, np.array(rows)

    def free(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()

    def log_not_ok(self):
        return [x for x in self.log if x[0] != 0]


class Result:
    """A run's outputs by name."""

    def __init__(self, t, names, table, log):
        self.t, self.names, self.table, self.log = t, names, table, log
        self.out = {n: table[:, i] for i, n in enumerate(names)}


def simulate(name, h=FINE, params=None, run_to=None):
    """A case's run (its stop time the case's), to run_to if given."""
    c = VEHICLE_CASES[name]
    v = Vehicle(name, params or c["params"], c["inputs"], c["t_end"])
    try:
        v.initialize()
        t, table = v.run(c["t_end"] if run_to is None else run_to, h)
    finally:
        v.free()
    return Result(t, v.out_names, table, v.log)


@functools.lru_cache(maxsize=None)
def run(name, h=FINE):
    return simulate(name, h)


@functools.lru_cache(maxsize=None)
def reference(name):
    c = VEHICLE_CASES[name]
    return reference_simulate(c["params"], c["inputs"], t_end=c["t_end"], dt_out=FINE)


# --------------------------------------------------------------------------------------------
# comparisons: each returns a list of problems naming case, signal, time and size


EVENT_LINE = re.compile(r"^t = ([-+0-9.eE]+) s: (.*)$")
EVENT_PART = re.compile(r"^(A2|A3|B2|B3) (?:(lift-off)|(touch-down) in mode (-?\d)|"
                        r"contact (-?\d) -> (-?\d))$")


def logged_contact_events(log):
    """The contact events the FMU logged (logEvents: "t = <t> s: <change>, <change>, ..."):
    [(t, wheel, kind, old, new)] as the reference lists them, kind lift_off (old 1, new 0),
    touch_down (0, 1) or contact (old mode, new mode); rotations and the vehicle's rest are
    left out."""
    out = []
    for status, category, message in log:
        m = EVENT_LINE.match(message) if category == "logEvents" else None
        if not m:
            continue
        t = float(m.group(1))
        for part in m.group(2).split(", "):
            p = EVENT_PART.match(part)
            if not p:
                continue
            wheel = p.group(1)
            if p.group(2):
                out.append((t, wheel, "lift_off", 1, 0))
            elif p.group(3):
                out.append((t, wheel, "touch_down", 0, 1))
            else:
                out.append((t, wheel, "contact", int(p.group(5)), int(p.group(6))))
    return out


def reference_contact_events(ref):
    return [e for e in ref.events if e[2] in ("lift_off", "touch_down", "contact")]


def check_contact_sequence(name, ref, res, tol=EVENT_TIME_TOL, t_stop=None):
    """Per wheel, the FMU's sequence of contact events (lift-offs, touch-downs, contact-mode
    changes with old and new mode) is the reference's, each within tol (the reference's
    events up to t_stop if given)."""
    fmu_events = logged_contact_events(res.log)
    ref_events = reference_contact_events(ref)
    if t_stop is not None:
        ref_events = [e for e in ref_events if e[0] <= t_stop]
    problems = []
    if not fmu_events and any(e[2] == "contact" for e in ref_events):
        problems.append("%s: the FMU logged no contact events (logEvents)" % name)
    for j in WHEELS:
        a = [e for e in fmu_events if e[1] == j]
        b = [e for e in ref_events if e[1] == j]
        if [e[2:] for e in a] != [e[2:] for e in b]:
            problems.append("%s: wheel %s: contact events FMU %s against reference %s" % (
                name, j, [(round(e[0], 5),) + e[2:] for e in a],
                [(round(e[0], 5),) + e[2:] for e in b]))
            continue
        for ea, eb in zip(a, b):
            if abs(ea[0] - eb[0]) > tol:
                problems.append("%s: wheel %s: %s %s at t = %.6f s, the reference's at %.6f s: "
                                "%.2f ms apart (limit %.1f ms)" % (
                                    name, j, ea[2], ea[3:], ea[0], eb[0],
                                    1e3 * abs(ea[0] - eb[0]), 1e3 * tol))
    return problems


def contact_states(out, wheel):
    """A wheel's contact state at the samples: (1, mode) in contact, (0, None) lifted (a
    lifted wheel's mode is the sign of a free wheel's slip velocity, no contact mode)."""
    on = np.asarray(out[f"{wheel}.contact"]) > 0.5
    mode = np.asarray(out[f"{wheel}.mode"])
    return [(1, int(round(m))) if o else (0, None) for o, m in zip(on, mode)]


def check_sampled_states(name, ref, res, event_times, window=EVENT_TIME_TOL):
    """The sampled outputs j.contact and j.mode agree with the reference at every sample
    more than `window` away from an event."""
    keep = away_from_events(res.t, event_times, window)
    problems = []
    for j in WHEELS:
        a, b = contact_states(res.out, j), contact_states(ref.out, j)
        bad = [i for i in range(len(a)) if keep[i] and a[i] != b[i]]
        if bad:
            i = bad[0]
            problems.append("%s: wheel %s: contact state %s at t = %.3f s, the reference's %s "
                            "(%d samples differ)" % (name, j, a[i], res.t[i], b[i], len(bad)))
    return problems


def away_from_events(t, event_times, window=EVENT_WINDOW):
    keep = np.ones(len(t), bool)
    for te in event_times:
        keep &= np.abs(t - te) > window
    return keep


def reference_event_times(ref):
    return sorted({e[0] for e in ref.events})


def compare_signals(name, what, t, a, b, names, tol, event_times):
    """Signals of a and b (dicts by name, sampled at t) within tol of b's peak."""
    keep = away_from_events(t, event_times)
    problems = []
    for n in names:
        x, y = np.asarray(a[n], float), np.asarray(b[n], float)
        peak = max(float(np.max(np.abs(y))), 1.0)
        dev = np.where(keep, np.abs(x - y), 0.0)
        i = int(np.argmax(dev))
        if dev[i] > tol * peak:
            problems.append("%s: %s: %s deviates by %.3f %% of its peak (%.4g) at t = %.4f s "
                            "(%.6g against %.6g; limit %.2f %%)" % (
                                name, what, n, 100 * dev[i] / peak, peak, t[i], x[i], y[i],
                                100 * tol))
    return problems


def energy_residual(out):
    """The largest |energy in - energy accounted for| over the run, relative to the largest
    energy put in (docs/vehicle.md section 6; E_elastic counted from its start value)."""
    e_in = sum(np.asarray(out[n], float) for n in ENERGY_IN)
    e_out = sum(np.asarray(out[n], float) for n in ENERGY_OUT) - out["E_elastic"][0]
    return float(np.max(np.abs(e_in - e_out)) / max(float(np.max(np.abs(e_in))), 1e-300))


def first_difference(name, what, t, a, b, names):
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.shape != b.shape:
        return "%s: %s: shapes differ: %s against %s" % (name, what, a.shape, b.shape)
    diff = a.view(np.uint64) != b.view(np.uint64)
    if not diff.any():
        return None
    i, j = np.argwhere(diff)[0]
    return ("%s: %s: not bit-identical: first at t = %.4f s, %s = %r against %r (%d of %d "
            "values differ)" % (name, what, t[i], names[j], a[i, j], b[i, j], int(diff.sum()),
                                diff.size))


# --------------------------------------------------------------------------------------------


def test_fmu_passes_fmpy_validation():
    from fmpy.validation import validate_fmu
    problems = validate_fmu(fmu())
    assert problems == [], "fmpy.validation.validate_fmu(%s):\n%s" % (fmu(), "\n".join(problems))


def test_the_spec_names_are_the_fmu_variables():
    _, md = unzipped()
    names = {v.name for v in md.modelVariables}
    assert md.coSimulation.modelIdentifier == "RailVehicle"
    wanted = set(MOMENTS + LOADS + COUNTERS + PEAKS + ENERGY_IN + ENERGY_OUT)
    wanted |= {f"{j}.{k}" for j in WHEELS for k in ("F", "v0", "w", "mode", "contact", "f0",
                                                     "zr")}
    wanted |= {f"{g}.{k}" for g in GROUPS for k in ("w1", "M_motor", "tau_ext")}
    wanted |= {"v", "x", "z", "sx", "sy", "at_rest", "track"}
    assert not wanted - names, "missing: %s" % sorted(wanted - names)
    assert not set(VEHICLE_CASES["dip_left"]["params"].to_fmu()) - names


@pytest.mark.parametrize("name", CASES)
def test_contact_sequence(name):
    ref, res = reference(name), run(name)
    report(check_contact_sequence(name, ref, res)
           + check_sampled_states(name, ref, res, reference_event_times(ref)))


@pytest.mark.parametrize("name", CASES)
def test_moments_loads_and_counters(name):
    ref, res = reference(name), run(name)
    assert len(ref.t) == len(res.t) and np.allclose(ref.t, res.t, atol=1e-9)
    problems = compare_signals(name, "FMU against reference", res.t, res.out, ref.out,
                               MOMENTS + LOADS, SIGNAL_TOL, reference_event_times(ref))
    for n in COUNTERS:
        if res.out[n][-1] != ref.out[n][-1]:
            problems.append("%s: final %s is %d, the reference's %d" % (
                name, n, res.out[n][-1], ref.out[n][-1]))
    report(problems)


@pytest.mark.parametrize("name", CASES)
def test_step_size_independence(name):
    fine, coarse = run(name), run(name, COARSE)
    every = int(round(COARSE / FINE))
    sub = {n: fine.out[n][::every] for n in fine.names}
    assert np.allclose(fine.t[::every], coarse.t, atol=1e-9)
    problems = compare_signals(name, "50 ms against 1 ms steps", coarse.t, coarse.out, sub,
                               MOMENTS + LOADS, STEP_TOL, reference_event_times(reference(name)))
    for n in COUNTERS:
        if coarse.out[n][-1] != fine.out[n][-1]:
            problems.append("%s: final %s with 50 ms steps %d, with 1 ms steps %d" % (
                name, n, coarse.out[n][-1], fine.out[n][-1]))
    for n in PEAKS:
        a, b = coarse.out[n][-1], fine.out[n][-1]
        # a load extreme relative to the largest load, a moment peak to the largest moment
        kind = [p for p in PEAKS if (".P_" in p) == (".P_" in n)]
        scale = max(max(abs(fine.out[p][-1]) for p in kind), 1.0)
        if abs(a - b) > STEP_TOL * scale:
            problems.append("%s: final %s with 50 ms steps %.6g, with 1 ms steps %.6g" % (
                name, n, a, b))
    report(problems)


@pytest.mark.parametrize("name", CASES)
def test_energy_balance(name):
    r = energy_residual(run(name).out)
    assert r <= ENERGY_TOL, "%s: energy balance residual %.3g of the energy put in (limit %g)" \
        % (name, r, ENERGY_TOL)


@pytest.mark.parametrize("name", CASES)
def test_nothing_logged_above_ok(name):
    bad = [x for x in run(name).log if x[0] != 0] + [x for x in run(name, COARSE).log
                                                      if x[0] != 0]
    assert not bad, "%s: %d log messages above OK; first: %s" % (name, len(bad), bad[:3])


# the cases without inputs (fmpy's input table is not needed), over their first 1.5 s
ME_CASES = [n for n in CASES if not VEHICLE_CASES[n]["inputs"].breakpoints()]
ME_STOP = 1.5


@pytest.mark.parametrize("name", ME_CASES)
def test_model_exchange_against_reference(name):
    """The FMI 2.0 archive's model exchange, integrated by fmpy (CVode, rtol 1e-8): moments
    and loads within 0.5 % of their peak away from events, the final counters equal."""
    from fmpy import simulate_fmu
    c = VEHICLE_CASES[name]
    start = {k: v for k, v in c["params"].to_fmu().items() if not (k == "track" and v == "")}
    r = simulate_fmu(fmu(), fmi_type="ModelExchange", solver="CVode", stop_time=ME_STOP,
                     output_interval=FINE, relative_tolerance=1e-8, record_events=False,
                     start_values=start, output=list(MOMENTS + LOADS + COUNTERS))
    ref = reference(name)
    n = len(r["time"])
    assert n == int(round(ME_STOP / FINE)) + 1 and np.allclose(r["time"], ref.t[:n], atol=1e-9)
    out = {k: np.asarray(r[k], float) for k in MOMENTS + LOADS + COUNTERS}
    ref_out = {k: ref.out[k][:n] for k in MOMENTS + LOADS + COUNTERS}
    problems = compare_signals(name, "model exchange against reference", r["time"], out,
                               ref_out, MOMENTS + LOADS, SIGNAL_TOL, reference_event_times(ref))
    for k in COUNTERS:
        if out[k][-1] != ref_out[k][-1]:
            problems.append("%s: model exchange: %s at t = %g s is %d, the reference's %d" % (
                name, k, ME_STOP, out[k][-1], ref_out[k][-1]))
    report(problems)


EULER_CASES = ("warp_beyond", "dip_left")
EULER_WINDOW = 5e-3  # s


@pytest.mark.parametrize("name", EULER_CASES)
def test_model_exchange_euler_smoke(name):
    """fmpy's fixed-step forward Euler (0.1 ms) in model exchange, a smoke check: every call
    OK (fmpy raises otherwise) and the sampled contact states and modes of every wheel those
    of the reference at every sample more than EULER_WINDOW from an event, over the first
    1.5 s (the dip's lift-offs and touch-downs in dip_left, the diagonal rest and rocking of
    warp_beyond). Forward Euler is first order: its contact changes come up to a few ms from
    the reference's (dip_left's first lift-off of A2 2-3 ms late)."""
    from fmpy import simulate_fmu
    c = VEHICLE_CASES[name]
    start = {k: v for k, v in c["params"].to_fmu().items() if not (k == "track" and v == "")}
    names = [f"{j}.{k}" for j in WHEELS for k in ("contact", "mode")]
    r = simulate_fmu(fmu(), fmi_type="ModelExchange", solver="Euler", step_size=1e-4,
                     stop_time=ME_STOP, output_interval=FINE, record_events=False, start_values=start,
                     output=names)
    ref = reference(name)
    n = len(r["time"])
    assert n == int(round(ME_STOP / FINE)) + 1 and np.allclose(r["time"], ref.t[:n], atol=1e-9)
    res = types.SimpleNamespace(t=np.asarray(r["time"]), out={k: np.asarray(r[k]) for k in names})
    ref_n = types.SimpleNamespace(t=ref.t[:n], out={k: ref.out[k][:n] for k in names})
    report(check_sampled_states(name, ref_n, res, reference_event_times(ref), EULER_WINDOW))


# --------------------------------------------------------------------------------------------
# model exchange driven by hand: fmpy's CVode on FMU2Model, the inputs exact
#
# fmpy's simulate_fmu cannot feed these inputs exactly in model exchange: its CVode right-hand
# side (fmpy/sundials CVodeSolver.f) sets only time and states, the inputs are set by
# Input.apply in the root function and after each output step (so the derivatives see the
# value from the last root-function call, not the value at their own time), and only a
# repeated time in the input table (a step) becomes a time event; the kinks of a ramp do not.
# Here every evaluation (derivatives and event indicators) sets the inputs at its own time
# from the piecewise-linear signal, every breakpoint is a time event (CVode stops there:
# CVodeSetStopTime; event mode; the right-limit values set; fmi2NewDiscreteStates), and a
# step's left and right values are each used on their own side.


class MEInputs:
    """The case's inputs on one segment between consecutive breakpoints, linear there; each
    rail height's rate input j.zr_rate the slope of j.zr on the segment (model exchange has no
    input derivatives: the importer gives the rate of what it feeds into j.zr)."""

    def __init__(self, fmu, vars_, inputs, names):
        self.fmu, self.inputs = fmu, inputs
        self.names = [n for n in names if n in inputs.signals]
        self.rates = [(vars_[n].valueReference, self.names.index(n[:-len("_rate")]))
                      for n in names if n.endswith(".zr_rate")]
        self.vrs = [vars_[n].valueReference for n in self.names]
        self.breaks = sorted(inputs.breakpoints())
        self.segment(0.0)

    def segment(self, t):
        """The segment starting at t (right limit at t, left limit at the next breakpoint)."""
        nxt = [b for b in self.breaks if b > t + 1e-12]
        self.ta = t
        self.tb = nxt[0] if nxt else float("inf")
        sigs = [self.inputs.signals[n] for n in self.names]
        self.va = np.array([s.right(t) for s in sigs], float)
        if np.isfinite(self.tb):
            vb = np.array([s.left(self.tb) for s in sigs], float)
            self.slope = (vb - self.va) / (self.tb - self.ta)
        else:
            self.slope = np.zeros_like(self.va)

    def apply(self, t):
        self.fmu.setReal(self.vrs + [vr for vr, _ in self.rates],
                         list(self.va + self.slope * (t - self.ta))
                         + [float(self.slope[k]) for _, k in self.rates])


def me_simulate(name, rtol, t_stop, names, dt=FINE):
    """A case in the FMI 2.0 archive's model exchange to t_stop, integrated by fmpy's CVode
    (rtol, absolute tolerance rtol times the nominals, as fmpy's), the inputs exact; the named
    outputs every dt: Result (its log the FMU's messages, with logEvents)."""
    from ctypes import byref, c_int, c_void_p
    from fmpy.fmi2 import FMU2Model, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
    from fmpy.fmi2 import defaultCallbacks
    from fmpy.sundials import CVodeSolver
    from fmpy.sundials.libraries import sundials_cvode
    from fmpy.sundials.sundials_types import sunrealtype
    set_stop = sundials_cvode.CVodeSetStopTime
    set_stop.argtypes, set_stop.restype = [c_void_p, sunrealtype], c_int

    c = VEHICLE_CASES[name]
    d, md = unzipped()
    vars_ = {v.name: v for v in md.modelVariables}
    log = []

    def logger(env, instance_name, status, category, message):
        log.append((int(status), (category or b"").decode("utf-8", "replace"),
                    (message or b"").decode("utf-8", "replace")))

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory, cb.freeMemory = defaultCallbacks.allocateMemory, defaultCallbacks.freeMemory
    try:
        from fmpy.logging import addLoggerProxy
        addLoggerProxy(byref(cb))
    except ImportError:
        pass
    f = FMU2Model(guid=md.guid, unzipDirectory=d,
                  modelIdentifier=md.modelExchange.modelIdentifier, instanceName=name)
    f.instantiate(callbacks=cb, loggingOn=True)
    in_names = [v.name for v in md.modelVariables if v.causality == "input"]
    inp = MEInputs(f, vars_, c["inputs"], in_names)
    out_vrs = [vars_[n].valueReference for n in names]
    out_types = [vars_[n].type for n in names]
    completed = md.modelExchange.needsCompletedIntegratorStep

    def sample():
        row = []
        for vr, ty in zip(out_vrs, out_types):
            get = {"Real": f.getReal, "Integer": f.getInteger, "Boolean": f.getBoolean}[ty]
            row.append(float(get([vr])[0]))
        return row

    def event_iteration():
        while True:
            need, terminate, _, _, defined, t_next = f.newDiscreteStates()
            assert not terminate, "%s: the FMU asked to terminate" % name
            if not need:
                return t_next if defined else float("inf")

    try:
        f.setupExperiment(tolerance=rtol, startTime=0.0, stopTime=c["t_end"])
        for k, value in c["params"].to_fmu().items():
            if k == "track" and value == "":
                continue
            v = vars_[k]
            {"Real": lambda: f.setReal([v.valueReference], [float(value)]),
             "String": lambda: f.setString([v.valueReference], [str(value)]),
             }.get(v.type, lambda: f.setInteger([v.valueReference], [int(value)]))()
        f.enterInitializationMode()
        inp.apply(0.0)
        f.exitInitializationMode()
        t_fmu = event_iteration()
        f.enterContinuousTimeMode()

        state = {"t": 0.0}

        def set_time(t):
            state["t"] = t
            f.setTime(t)

        def get_dx(p, n):
            inp.apply(state["t"])
            f.getDerivatives(p, n)

        solver = CVodeSolver(nx=md.numberOfContinuousStates, nz=md.numberOfEventIndicators,
                             get_x=f.getContinuousStates, set_x=f.setContinuousStates,
                             get_dx=get_dx, get_z=f.getEventIndicators,
                             get_nominals=f.getNominalsOfContinuousStates, set_time=set_time,
                             input=inp, startTime=0.0, maxStep=c["t_end"] / 50.0,
                             relativeTolerance=rtol, maxNumSteps=100000)
        n = int(round(t_stop / dt))
        grid = dt * np.arange(n + 1)
        rows, k, t = [sample()], 1, 0.0
        while k <= n:
            t_event = min(inp.tb, t_fmu)
            target = min(grid[k], t_event)
            set_stop(solver.cvode_mem, target)      # no step beyond a breakpoint
            root, _, t = solver.step(t, target)
            set_time(t)
            inp.apply(t)
            f.setContinuousStates(solver.px, solver.nx)
            step_event = completed and f.completedIntegratorStep()[0]
            time_event = abs(t - t_event) <= 1e-12 and not root
            sampled = abs(t - inp.tb) <= 1e-12 and abs(t - grid[k]) <= 1e-9
            if sampled:
                # an input's breakpoint on the grid: the left limit, as co-simulation and the
                # reference report it (a rail height's rate that changes there moves the load
                # by dv times the change)
                rows.append(sample())
                k += 1
            if root or time_event or step_event:
                f.enterEventMode()
                if abs(t - inp.tb) <= 1e-12:
                    inp.segment(inp.tb)
                    t = inp.ta
                    set_time(t)
                    inp.apply(t)
                t_fmu = event_iteration()
                f.enterContinuousTimeMode()
                solver.reset(t)
            if not sampled and abs(t - grid[k]) <= 1e-9:
                rows.append(sample())
                k += 1
        f.terminate()
    except Exception as e:
        raise AssertionError("%s: model exchange failed (%s); the FMU's errors: %s" % (
            name, e, [x for x in log if x[0] != 0][:5]))
    finally:
        f.freeInstance()
    return Result(grid, list(names), np.array(rows), log)


# --------------------------------------------------------------------------------------------
# FMU state, paths, track-file errors


def test_fmu_state_get_set_and_serialize():
    name, t_save, t_end = "dip_left", 1.2, 1.35    # A2 and B3 slip and lift off in between
    c = VEHICLE_CASES[name]
    v = Vehicle(name, c["params"], c["inputs"], c["t_end"], instance="first").initialize()
    try:
        v.run(t_save, FINE)
        at_save = v.outputs()
        state = v.fmu.getFMUstate()
        t, a = v.run(t_end, FINE)
        contact = a[:, v.out_names.index("A2.contact")]
        assert contact[0] == 1 and contact[-1] == 0, \
            "A2 does not lift off between %g and %g s: the test would prove little" % (
                t_save, t_end)
        v.fmu.setFMUstate(state)
        v.time = t_save
        msg = first_difference(name, "outputs right after fmi2SetFMUstate", [t_save],
                               v.outputs()[None, :], at_save[None, :], v.out_names)
        assert msg is None, msg
        _, b = v.run(t_end, FINE)
        msg = first_difference(name, "continuation after fmi2SetFMUstate against the first",
                               t, b, a, v.out_names)
        assert msg is None, msg
        blob = v.fmu.serializeFMUstate(state)
        v.fmu.freeFMUstate(state)
    finally:
        v.free()

    w = Vehicle(name, c["params"], c["inputs"], c["t_end"], instance="second").initialize()
    try:
        state2 = w.fmu.deSerializeFMUstate(blob)
        assert w.fmu.serializeFMUstate(state2) == blob, \
            "serialize(deserialize(blob)) differs from blob (%d bytes)" % len(blob)
        w.fmu.setFMUstate(state2)
        w.fmu.freeFMUstate(state2)
        w.time = t_save
        _, b2 = w.run(t_end, FINE)
        msg = first_difference(name, "continuation in a second instance from the serialized "
                               "state against the original", t, b2, a, w.out_names)
        assert msg is None, msg
    finally:
        w.free()


def test_track_path_with_a_space(tmp_path):
    d = tmp_path / "dir with space"
    d.mkdir()
    track = d / "dip left.csv"
    shutil.copy(DIP_TRACK, track)
    c = VEHICLE_CASES["dip_left"]
    p = c["params"]
    spaced = type(p)(**{**p.__dict__, "track": str(track)})
    # to the first lift-offs and touch-downs; the stop time (the integration's horizon) is the
    # case's, as in the run it is compared with
    a = simulate("dip_left", params=spaced, run_to=2.5)
    assert not [x for x in a.log if x[0] != 0], a.log[:3]
    b = run("dip_left")
    n = len(a.t)
    msg = first_difference("dip_left", "the track file under a path with spaces against the "
                           "original path", a.t, a.table, b.table[:n], a.names)
    assert msg is None, msg


TRACK_ERRORS = [
    # (file name, content, the message after "track file '<path>', ")
    ("missing.csv", None, "no line: cannot be read (No such file or directory)"),
    ("empty.csv", "", "line 1: the file is empty (expected the header s,z2,z3)"),
    ("unsorted.csv", "s,z2,z3\n0,0,0\n2,0,0\n1.5,0,0\n",
     "line 4: s = 1.5 does not increase (s = 2 on line 3): s must increase"),
    ("number.csv", "s,z2,z3\n0,0,0\n1,x1,0\n", "line 3: z2 = 'x1' is not a number"),
    ("finite.csv", "s,z2,z3\n0,0,0\n1,0,nan\n", "line 3: z3 = 'nan' is not finite"),
]


@pytest.mark.parametrize("file,content,message", TRACK_ERRORS,
                         ids=[e[0].split(".")[0] for e in TRACK_ERRORS])
def test_track_file_errors_at_initialization(tmp_path, file, content, message):
    path = tmp_path / file
    if content is not None:
        path.write_text(content)
    c = VEHICLE_CASES["perfect_track"]
    p = c["params"]
    params = type(p)(**{**p.__dict__, "track": str(path)})
    v = Vehicle("track_" + file, params, c["inputs"], c["t_end"])
    try:
        with pytest.raises(Exception):
            v.initialize()
        errors = [m for s, cat, m in v.log if s >= 3]
        wanted = "track file '%s', %s" % (path, message)
        assert any(wanted in m and "fmi2ExitInitializationMode" in m for m in errors), \
            "no error naming %r at fmi2ExitInitializationMode; the log: %s" % (wanted, v.log)
    finally:
        v.fmu.freeInstance()


ME_INPUT_CASES = [n for n in CASES if VEHICLE_CASES[n]["inputs"].breakpoints()]
ME_EVENT_TIME_TOL = 1e-3       # s, a contact change in model exchange against the reference
ME_RTOL, ME_ENERGY_RTOL = 1e-8, 1e-10
ME_STATES = tuple(f"{j}.{k}" for j in WHEELS for k in ("contact", "mode"))


@functools.lru_cache(maxsize=None)
def me_run(name, rtol, t_stop, names):
    return me_simulate(name, rtol, t_stop, names)


@pytest.mark.parametrize("name", ME_INPUT_CASES)
def test_model_exchange_with_inputs_against_reference(name):
    """The cases with inputs in model exchange (fmpy's CVode at rtol 1e-8, driven by hand,
    the inputs exact: me_simulate) over their whole run: the contact events of the reference
    within 1 ms, the sampled contact states, moments and loads within 0.5 % of their peak
    away from events, the final counters."""
    c = VEHICLE_CASES[name]
    ref = reference(name)
    res = me_run(name, ME_RTOL, c["t_end"], MOMENTS + LOADS + COUNTERS + ME_STATES)
    n = len(res.t)
    assert n == len(ref.t) and np.allclose(res.t, ref.t, atol=1e-9)
    events = reference_event_times(ref)
    problems = check_contact_sequence(name, ref, res, ME_EVENT_TIME_TOL)
    problems += check_sampled_states(name, ref, res, events)
    problems += compare_signals(name, "model exchange against reference", res.t, res.out,
                                ref.out, MOMENTS + LOADS, SIGNAL_TOL, events)
    for k in COUNTERS:
        if res.out[k][-1] != ref.out[k][-1]:
            problems.append("%s: model exchange: final %s is %d, the reference's %d" % (
                name, k, res.out[k][-1], ref.out[k][-1]))
    bad = [x for x in res.log if x[0] != 0]
    if bad:
        problems.append("%s: model exchange: %d log messages above OK; first: %s" % (
            name, len(bad), bad[:3]))
    report(problems)


ME_ENERGY_STOP = 1.5


@pytest.mark.parametrize("name", CASES)
def test_model_exchange_energy_balance(name):
    """Model exchange at rtol 1e-10 (me_simulate) over the first 1.5 s of every case: the
    energy balance of test_energy_balance within 1e-6 of the energy put in."""
    res = me_run(name, ME_ENERGY_RTOL, ME_ENERGY_STOP, ENERGY_IN + ENERGY_OUT)
    r = energy_residual(res.out)
    assert r <= ENERGY_TOL, "%s: model exchange: energy balance residual %.3g of the energy " \
        "put in (limit %g)" % (name, r, ENERGY_TOL)
