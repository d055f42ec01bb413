"""Model Exchange of the FMI 2.0 and the FMI 3.0 archive with fmpy, against the independent
reference traces.

Run (with the FMUs built):  .venv/bin/python -m pytest validation/test_me.py -q
The FMUs are $RAILDRIVE_FMU, else target/fmu/RailDrive.fmu, and $RAILDRIVE_FMU3, else
fmi3/RailDrive.fmu beside it (as validation/test_fmi3.py finds it). Every test runs on both.

fmpy integrates the drive with its own solver (fmpy.simulate_fmu, fmi_type='ModelExchange'):
CVode (BDF, root finding on the event indicators) at the case's tolerance (the
DefaultExperiment's 1e-10 for the paper cases), sampled on the 1 ms grid:

- the same sequence of contact-mode changes as the reference, every one within 1 ms of it
  (fmu_support.check_contact_events, the FMU's logged event times);
- M12, M13 within 0.5 % of their peak away from events, the final counters equal, energies
  and peaks within 0.5 % (fmu_support.check_against_reference, as for co-simulation);
- the energy balance E_motor = E_kinetic + E_elastic + E_damping + E_rolling + W_slip_2 +
  W_slip_3 within 1e-6 of the motor's largest work, at every sample;
- fmi2GetDirectionalDerivative (fmi3GetDirectionalDerivative) equals central differences of
  fmi2GetDerivatives (fmi3GetContinuousStateDerivatives) to 1e-6
  (relative to the largest entry of each column of the Jacobian) for every state and input, in
  every mode set the run visits (contact modes and the signs of the wheel speeds);
- no FMI call returns anything but OK, and the FMU logs nothing above OK.

And fmpy's fixed-step forward Euler (1 ms) on the paper case as a smoke check: every call OK,
the first slip within 2 ms of the reference's.
"""

import ctypes
import functools
import os
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import fmu_support as fs  # noqa: E402
from test_fmi3 import fmu3_path  # noqa: E402

CASES = fs.case_names()
VERSIONS = ("2.0", "3.0")
ME_EVENT_TIME_TOL = 1e-3       # s, contact events, CVode at the case's tolerance
ENERGY_BALANCE_TOL = 1e-6      # of the largest |E_motor|
JACOBIAN_TOL = 1e-6            # of the largest entry of the column
ENERGY_TERMS = ("E_kinetic", "E_elastic", "E_damping", "E_rolling", "W_slip_2", "W_slip_3")



def fmu(version="2.0"):
    """The archive of FMI `version`, or a loud failure saying how to build it."""
    if version == "2.0":
        return fs.fmu_or_fail()
    try:
        return fmu3_path()
    except fs.FmuMissing as e:
        pytest.fail(str(e), pytrace=False)


class Api:
    """The fmpy calls the checks make, in either version's names."""

    def __init__(self, f, version):
        self.f = f
        fmi3 = version == "3.0"
        self.get_real = f.getFloat64 if fmi3 else f.getReal
        self.set_real = f.setFloat64 if fmi3 else f.setReal
        self.get_int = f.getInt32 if fmi3 else f.getInteger
        self.get_derivatives = f.getContinuousStateDerivatives if fmi3 else f.getDerivatives


@functools.lru_cache(maxsize=None)
def case(name):
    return fs.load_case(name)


@functools.lru_cache(maxsize=None)
def run(name, version="2.0"):
    """The CVode run of a case through FMI `version`, with the Jacobian checked in every mode
    set it visits (`jacobians`)."""
    from fmpy import read_model_description
    md = read_model_description(fmu(version))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    seen, problems = {}, []

    def step_finished(t, recorder):
        f = Api(recorder.fmu, version)
        m2, m3 = f.get_int([vr["mode_2"], vr["mode_3"]])
        w2, w3 = f.get_real([vr["w2"], vr["w3"]])
        key = (m2, m3, int(np.sign(w2)), int(np.sign(w3)))
        if seen.get(key, 0) < 2:         # twice per mode set: at its start and a step later
            seen[key] = seen.get(key, 0) + 1
            label = "FMI %s, %s, t = %.6f s, modes %s" % (version, name, t, key)
            problems.extend(jacobian_problems(f, md, label))
        return True

    r = fs.simulate(case(name), fmu(version), solver="CVode", step_finished=step_finished)
    return r, seen, problems


def report(problems):
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("name", CASES)
def test_me_contact_events(name, version):
    problems, _ = fs.check_contact_events(case(name), run(name, version)[0],
                                          tol=ME_EVENT_TIME_TOL)
    report(problems)


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("name", CASES)
def test_me_moments_counters_energies(name, version):
    problems, _ = fs.check_against_reference(case(name), run(name, version)[0].result)
    report(problems)


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("name", CASES)
def test_me_energy_balance(name, version):
    r = run(name, version)[0].result
    e_motor = np.asarray(r["E_motor"], dtype=float)
    stored = sum(np.asarray(r[n], dtype=float) for n in ENERGY_TERMS)
    scale = max(np.max(np.abs(e_motor)), 1.0)
    residual = np.abs(e_motor - stored) / scale
    j = int(np.argmax(residual))
    assert residual[j] <= ENERGY_BALANCE_TOL, (
        "%s: energy balance off by %.3g of max |E_motor| = %.6g J at t = %.4f s (limit %g)"
        % (name, residual[j], scale, r["time"][j], ENERGY_BALANCE_TOL))


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("name", CASES)
def test_me_fmi_calls_return_ok(name, version):
    r = run(name, version)[0]
    assert r.calls > 1000, "%s: the fmi_call_logger saw only %d calls" % (name, r.calls)
    if version == "2.0":
        assert "fmi2ModelExchange" in r.instantiate_call or "fmuType=0" in r.instantiate_call, \
            r.instantiate_call
    else:
        assert r.instantiate_call.startswith("fmi3InstantiateModelExchange("), r.instantiate_call
    bad = r.calls_not_ok[:5] + ["FMU log [status %d, %s]: %s" % x for x in r.log_not_ok[:5]]
    assert not bad, "%s: %d FMI calls with a status other than OK, %d log messages above OK; " \
        "first:\n%s" % (name, len(r.calls_not_ok), len(r.log_not_ok), "\n".join(bad))


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("wheel", [2, 3])
def test_a_lifted_wheel_at_rest_turns_from_the_start_in_co_simulation_and_model_exchange(
        wheel, version):
    """P_i = 0 from t = 0 (docs/model.md 4.5): the wheel has no friction and no rolling
    resistance and turns with its branch moment from the start while the other wheel holds
    the vehicle at rest (until 3.70 ms). Co-simulation and model exchange (CVode, rtol
    1e-10) both give the reference's M12, M13, w2, w3 over 0.3 s within 0.5 % of their
    peaks at every 1 ms point (measured 5e-8), and at 2 ms the wheel spins, turning
    forwards; model exchange once decided its rotation at t = 0 from the sign of a zero
    force, "backward" (M12 41 % off)."""
    from reference.model import Inputs, Params, PiecewiseLinear as PL, simulate
    t_end, load = 0.3, "P%d" % wheel
    ref = simulate(Params(), Inputs(**{load: PL.constant(0.0)}), t_end=t_end)
    names = ("tau_ext", "f0_2", "f0_3", "P2", "P3")
    row = tuple(0.0 if n in ("tau_ext", load) else (0.25 if n.startswith("f0") else 412e3)
                for n in names)
    table = np.array([(0.0,) + row, (t_end,) + row],
                     dtype=[("time", float)] + [(n, float) for n in names])
    case = fs.Case("lifted_%d" % wheel, 0.0, t_end, 1e-3, 1e-10, {}, table, [])
    problems = []
    for solver in (None, "CVode"):
        how = "FMI %s %s" % (version, solver or "co-simulation")
        # constant inputs: no input derivatives (FMI 3.0 co-simulation has none in fmpy)
        r = fs.simulate(case, fmu(version), solver=solver, set_input_derivatives=False)
        res = r.result
        problems += ["%s: %s" % (how, c) for c in r.calls_not_ok[:3]]
        if len(res["time"]) != len(ref.t):
            problems.append("%s: %d samples, the reference %d" % (how, len(res["time"]),
                                                                  len(ref.t)))
            continue
        for n in ("M12", "M13", "w2", "w3"):
            dev = np.abs(np.asarray(res[n], float) - ref.out[n])
            peak = np.max(np.abs(ref.out[n]))
            i = int(np.argmax(dev))
            if dev[i] > 5e-3 * peak:
                problems.append("%s: %s deviates by %.3g %% of its peak at t = %.3f s" % (
                    how, n, 100 * dev[i] / peak, res["time"][i]))
        i = 2                                             # t = 2 ms, at rest
        if not (res["w%d" % wheel][i] > 0 and res["mode_%d" % wheel][i] == -1
                and res["at_rest"][i]):
            problems.append("%s: at 2 ms w%d = %g, mode %d, at_rest %d" % (
                how, wheel, res["w%d" % wheel][i], res["mode_%d" % wheel][i],
                res["at_rest"][i]))
    report(problems)


@pytest.mark.parametrize("version", VERSIONS)
def test_me_euler_smoke(version):
    c = case("paper_rigid")
    r = fs.simulate(c, fmu(version), solver="Euler", stop=30.0)
    bad = r.calls_not_ok[:5] + ["FMU log [status %d, %s]: %s" % x for x in r.log_not_ok[:5]]
    assert not bad, "\n".join(bad)
    changes = fs.mode_changes(r.result)
    first = c.contact_events[0]
    assert changes, "forward Euler: no contact-mode change in 30 s"
    _, t_after, wheel, old, new = changes[0]
    assert (wheel, old, new) == (first.wheel, first.old, first.new), changes[0]
    assert abs(t_after - first.time) <= 2e-3, (t_after, first.time)


# --------------------------------------------------------------------------------------------
# the exact Jacobian against central differences, in every mode set a run visits


def _ptr(a):
    return a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))


def jacobian_problems(api, md, label):
    """Checks the directional derivatives against central differences of the derivatives at
    the present state of the model-exchange instance of `api` (an Api, in continuous-time
    mode), and restores the state and inputs exactly."""
    f = api.f
    nx = md.numberOfContinuousStates
    states = [d.variable.derivative.valueReference for d in md.derivatives]
    ders = [d.variable.valueReference for d in md.derivatives]
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    x0 = np.zeros(nx)
    f.getContinuousStates(_ptr(x0), nx)
    nominal = np.zeros(nx)
    f.getNominalsOfContinuousStates(_ptr(nominal), nx)

    def derivatives(x):
        f.setContinuousStates(_ptr(x), nx)
        dx = np.zeros(nx)
        api.get_derivatives(_ptr(dx), nx)
        return dx

    problems = []

    def compare(name, exact, numeric):
        scale = np.max(np.abs(exact))
        err = np.max(np.abs(exact - numeric))
        if not err <= JACOBIAN_TOL * max(scale, 1e-300) and not (scale == 0 and err == 0):
            k = int(np.argmax(np.abs(exact - numeric)))
            problems.append("%s: d der/d %s: exact %r, differences %r (worst der #%d, error "
                            "%.3g of the column's largest %.3g)"
                            % (label, name, exact[k], numeric[k], k, err / max(scale, 1e-300),
                               scale))

    for k in range(nx):
        h = 1e-6 * max(abs(x0[k]), nominal[k], 1e-3)
        xp, xm = x0.copy(), x0.copy()
        xp[k] += h
        xm[k] -= h
        numeric = (derivatives(xp) - derivatives(xm)) / (xp[k] - xm[k])
        f.setContinuousStates(_ptr(x0), nx)
        exact = np.array(f.getDirectionalDerivative(ders, [states[k]], [1.0]))
        compare("x[%d]" % k, exact, numeric)
    for v in inputs:
        # The derivatives are linear in each input (a product of two at most, f0_i P_i):
        # differences over a step of a thousandth of its size are exact up to rounding.
        u0 = api.get_real([v.valueReference])[0]
        h = 1e-3 * max(abs(u0), 1.0)
        lo = max(u0 - h, 0.0) if v.name != "tau_ext" else u0 - h
        api.set_real([v.valueReference], [u0 + h])
        dp = derivatives(x0)
        api.set_real([v.valueReference], [lo])
        dm = derivatives(x0)
        api.set_real([v.valueReference], [u0])
        f.setContinuousStates(_ptr(x0), nx)
        exact = np.array(f.getDirectionalDerivative(ders, [v.valueReference], [1.0]))
        compare(v.name, exact, (dp - dm) / (u0 + h - lo))
    return problems


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("name", CASES)
def test_me_directional_derivatives_equal_central_differences(name, version):
    _, seen, problems = run(name, version)
    assert len(seen) >= 2, "%s: only the mode sets %s were visited" % (name, sorted(seen))
    report(problems)
