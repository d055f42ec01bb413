"""Tests of the Python reference model itself: the analytic checks of docs/model.md section 7,
the energy balance of section 5 and the mode logic of section 4.

Run:  .venv/bin/python -m pytest validation -q
"""

import functools
import math
import os
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import make_traces as mt  # noqa: E402
from cases import CASES  # noqa: E402
from reference.model import (  # noqa: E402
    OUTPUT_NAMES, Inputs, Params, PiecewiseLinear as PL, simulate)


@functools.lru_cache(maxsize=None)
def run(key):
    """Simulations shared by several tests."""
    if key == "paper_rigid_27":
        return simulate(Params(), Inputs(), t_end=27.0)
    if key == "equal_radii":
        return simulate(Params(r2=0.5, r3=0.5), Inputs(), t_end=25.0)
    if key == "differential":
        return simulate(Params(mechanism=2), Inputs(), t_end=25.0)
    if key in CASES:
        c = CASES[key]
        return simulate(c["params"], c["inputs"], t_end=c["t_end"])
    raise KeyError(key)


def at(res, name, t):
    return float(res.out[name][int(round(t * 1000))])


def test_piecewise_linear_steps_and_ramps():
    s = PL([(0.0, 1.0), (2.0, 1.0), (2.0, 5.0), (4.0, 7.0)])
    assert s.left(2.0) == 1.0 and s.right(2.0) == 5.0
    assert s.right(3.0) == pytest.approx(6.0) and s.left(3.0) == pytest.approx(6.0)
    assert s.right(10.0) == 7.0 and s.left(-1.0) == 1.0
    assert s.breakpoints() == {0.0, 2.0, 4.0}


def test_starts_at_rest_and_moves_off_at_the_rolling_resistance_bound():
    res = run("paper_rigid_27")
    p = res.params
    assert res.out["at_rest"][0] == 1
    moved = [e for e in res.events if e[2] == "rest" and e[4] == 0]
    assert moved, "vehicle never moved off"
    t_off = moved[0][0]
    assert 0.0 < t_off < 0.01
    # at the move-off instant the drive equals the rolling-resistance capacity
    seg = next(s for s in res.segments if s.tb == t_off)
    y = seg.sol(t_off)
    m12 = p.c12 * y[2] + p.b12 * (y[1] - y[3])
    m13 = p.c13 * y[4] + p.b13 * (y[1] - y[5])
    bound = p.k * 412000.0 * (1 / p.r2 + 1 / p.r3)
    assert m12 / p.r2 + m13 / p.r3 == pytest.approx(bound, rel=1e-9)
    # before it, the wheels and the vehicle are exactly still while the rotor turns
    i = int(t_off * 1000)
    assert np.all(res.out["v"][: i + 1] == 0.0) and np.all(res.out["w2"][: i + 1] == 0.0)
    assert res.out["w1"][i] > 0.0


def test_steady_rolling_on_the_motor_characteristic():
    res = run("equal_radii")
    p = res.params
    m_res = p.k * (412000.0 + 412000.0)            # about 989 N m
    assert at(res, "M_motor", 25.0) == pytest.approx(m_res, rel=1e-7)
    w1 = (p.a - m_res) / p.b
    assert at(res, "w1", 25.0) == pytest.approx(w1, rel=1e-7)
    assert at(res, "v", 25.0) == pytest.approx(w1 * 0.5, rel=1e-7)


def test_equal_radii_never_slip_and_share_the_moment():
    res = run("equal_radii")
    assert res.out["slips_2"][-1] == 0 and res.out["slips_3"][-1] == 0
    assert np.all(res.out["mode_2"] == 0) and np.all(res.out["mode_3"] == 0)
    assert np.max(np.abs(res.out["M12"] - res.out["M13"])) < 1e-6


def test_windup_grows_at_c_v_times_radius_mismatch():
    res = run("paper_rigid_27")
    p = res.params
    t = res.t
    i0, i1 = int(10 / 1e-3), int(20 / 1e-3)
    d = res.out["M13"] - res.out["M12"]
    rate = np.gradient(d, t)[i0:i1]
    v = res.out["v"][i0:i1]
    dv = np.gradient(res.out["v"], t)[i0:i1]
    k = 1 / p.r2 - 1 / p.r3
    # exact while both wheels stick: c*v*k + b*v'*k (the damping part vanishes at steady state)
    assert np.allclose(rate, p.c12 * v * k + p.b12 * dv * k, rtol=1e-6)
    assert 4.2e3 < float(np.mean(rate)) < 4.4e3       # about 4.3 kN m/s


def test_paper_first_slip_wheel2_skids_and_turns_backwards():
    res = run("paper_rigid_27")
    p = res.params
    slips = [e for e in res.events if e[2] == "contact" and e[3] == 0]
    t_slip, wheel, _, _, direction = slips[0]
    assert wheel == 2 and direction == 1                 # wheel 2 skids (v20 > 0)
    assert 25.0 < t_slip < 25.6
    back = [e for e in res.events if e[2] == "contact" and e[1] == 2 and e[4] == 0
            and e[0] > t_slip][0][0]
    assert 0.04 < back - t_slip < 0.08                   # about 60 ms
    i0, i1 = int(t_slip * 1000), int(back * 1000) + 1
    assert np.min(res.out["w2"][i0:i1]) < 0.0            # the slipping wheel turns backwards
    # the near tie: wheel 3 is within a few hundred newtons of its own limit
    F3 = at(res, "F3", math.floor(t_slip * 1000) / 1000)
    assert 0.0 < 0.25 * 412000.0 - F3 < 500.0
    # branch moments near f0*P*r at the slip
    assert res.out["M12_peak"][-1] == pytest.approx(0.25 * 412000 * p.r2, rel=0.02)


def test_differential_keeps_moments_equal_and_settles_at_kP():
    res = run("differential")
    m12, m13 = res.out["M12"], res.out["M13"]
    assert np.max(np.abs(m12 - m13)) < 1e-6 * np.max(np.abs(m12))
    i_peak = int(np.argmax(np.abs(m12)))
    assert res.t[i_peak] < 0.1 and 4000 < m12[i_peak] < 6000      # about 5 kN m
    assert at(res, "M12", 25.0) == pytest.approx(0.0012 * 412000, rel=1e-4)  # about 494 N m
    assert res.out["slips_2"][-1] == 0 and res.out["slips_3"][-1] == 0


@pytest.mark.parametrize("key", ["paper_rigid_27", "differential", "lubricated_patch",
                                 "liftoff", "torque_pulse", "differential_slippery"])
def test_energy_balance_closes(key):
    res = run(key)
    s = res.summary()
    assert s["energy_residual_rel"] < 1e-9, s["energy_residual_rel"]
    assert s["settle"]["inconsistent"] == 0


def test_peaks_are_running_maxima_over_the_dense_solution():
    res = run("paper_rigid_27")
    for m, pk in (("M12", "M12_peak"), ("M13", "M13_peak")):
        assert np.all(np.diff(res.out[pk]) >= 0)
        assert np.all(res.out[pk] >= np.abs(res.out[m]) - 1e-9)
    # the peak of M12 lies between grid points: the running maximum is above every sample
    assert res.out["M12_peak"][-1] > np.max(np.abs(res.out["M12"]))


def test_coasting_vehicle_comes_to_rest_and_stays():
    res = run("torque_pulse")
    rest = [e for e in res.events if e[2] == "rest" and e[4] == 1]
    assert rest, "never came to rest"
    t_rest = rest[-1][0]
    assert t_rest < 30.0
    i = int(t_rest * 1000) + 1
    assert np.all(res.out["at_rest"][i:] == 1)
    assert np.all(res.out["v"][i:] == 0.0) and np.all(res.out["w3"][i:] == 0.0)
    # held with wound-up shafts, within the rest bound, and no chatter
    assert len([e for e in res.events if e[0] > t_rest]) == 0
    assert abs(res.out["M13"][-1]) > 10000.0


def test_lift_off_and_touch_down():
    res = run("liftoff")
    ev3 = [e for e in res.events if e[1] == 3 and e[2] == "contact"]
    assert ev3[0][3] == 0 and 5.0 < ev3[0][0] < 5.05     # freed by the falling limit
    last = ev3[-1]
    assert last[4] == 0 and 5.06 < last[0] < 5.07        # slips after touch-down, then sticks
    i = int(5.03 * 1000)
    assert res.out["F3"][i] == 0.0 or abs(res.out["F3"][i]) <= 0.15 * res.inputs.P3.right(5.03) + 1e-6


@pytest.mark.parametrize("wheel", [2, 3])
def test_a_lifted_wheel_at_rest_turns_from_the_start(wheel):
    # P_i = 0 from t = 0: no friction, no rolling resistance, the wheel turns freely with
    # its branch moment (J w' = M1i) while the other wheel holds the vehicle at rest
    load = "P%d" % wheel
    res = simulate(Params(), Inputs(**{load: PL.constant(0.0)}), t_end=0.01)
    first = [e for e in res.events if e[1] == wheel][:2]
    moved = next(e[0] for e in res.events if e[2] == "rest")
    assert [e[2:] for e in first] == [("contact", 0, -1), ("rotation", 0, 1)]
    assert first[1][0] < 1e-12 < 2e-3 < moved
    i = 2                                             # t = 2 ms, at rest
    w, m = res.out["w%d" % wheel][i], res.out["M1%d" % wheel][i]
    assert res.out["at_rest"][i] == 1 and w > 1e-4 and m > 0
    assert res.out["mode_%d" % wheel][i] == -1 and res.out["F%d" % wheel][i] == 0.0


def test_less_loaded_wheel_slips():
    c = CASES["unequal_loads"]
    res = simulate(c["params"], c["inputs"], t_end=25.0)
    slips = [e for e in res.events if e[2] == "contact" and e[3] == 0]
    assert slips and all(e[1] == 2 for e in slips)


def test_slippery_rail_under_differential_spins_wheel3():
    res = run("differential_slippery")
    first = [e for e in res.events if e[2] == "contact"][0]
    assert first[1] == 3 and first[4] == -1              # spins
    assert np.max(np.abs(res.out["M12"] - res.out["M13"])) < 1e-6 * np.max(np.abs(res.out["M12"]))


def _committed(name):
    from fmpy.util import read_csv
    path = os.path.join(HERE, "traces", name + "_ref.csv")
    if not os.path.exists(path):
        pytest.fail("%s missing: run validation/make_traces.py" % path, pytrace=False)
    return read_csv(path)


@pytest.mark.parametrize("name", list(CASES))
def test_committed_traces_are_lean_and_on_the_grid(name):
    trace = _committed(name)
    assert list(trace.dtype.names) == ["time"] + OUTPUT_NAMES
    t = trace["time"]
    k = np.rint(t / mt.GRID)
    # rows on the 1 ms grid, from 0 to the stop time, increasing, never more than MAX_GAP apart
    assert np.all(np.abs(t - k * mt.GRID) < 1e-9), "rows off the %g s grid" % mt.GRID
    assert t[0] == 0.0 and k[-1] == round(CASES[name]["t_end"] / mt.GRID)
    assert np.all(np.diff(k) >= 1) and np.max(np.diff(k)) <= round(mt.MAX_GAP / mt.GRID)
    size = os.path.getsize(os.path.join(HERE, "traces", name + "_ref.csv"))
    assert size <= mt.MAX_TRACE_BYTES, size


def test_traces_stay_small():
    # the validation folder must stay well under 8 MB; a second model will add its own traces
    tdir = os.path.join(HERE, "traces")
    total = sum(os.path.getsize(os.path.join(tdir, f)) for f in os.listdir(tdir)
                if os.path.isfile(os.path.join(tdir, f)))
    assert total <= 2_000_000, "validation/traces holds %d bytes" % total


# The cases these tests simulate anyway (run() caches them): their fresh 1 ms outputs must be
# what the committed trace gives on the 1 ms grid, within the trace's tolerance (plus a margin
# for scipy/numpy/platform differences far below it). No hash: bit-identical floats across
# library versions are not promised, and a hash would not say whether a change matters.
@pytest.mark.parametrize("name", ["lubricated_patch", "liftoff", "torque_pulse",
                                  "differential_slippery"])
def test_committed_trace_is_what_the_reference_gives(name):
    import csv
    from fmu_support import on_grid
    res = run(name)
    full = on_grid(_committed(name), 0.0, CASES[name]["t_end"], mt.GRID)
    assert np.array_equal(full["time"], res.t)
    for n in OUTPUT_NAMES:
        peak = np.max(np.abs(res.out[n]))
        err = np.abs(full[n] - res.out[n])
        limit = 0.0 if n in mt.INT_COLUMNS else 2 * mt.TRACE_TOL * peak
        j = int(np.argmax(err))
        assert err[j] <= limit, "%s: %s at t = %.3f s: trace %.9g, reference now %.9g" % (
            name, n, res.t[j], full[n][j], res.out[n][j])
    with open(os.path.join(HERE, "traces", name + "_events.csv")) as f:
        committed = [(float(r["time"]), int(r["wheel"]), r["kind"], int(r["old"]), int(r["new"]))
                     for r in csv.DictReader(f)]
    assert [e[1:] for e in committed] == [tuple(e[1:]) for e in res.events]
    dt = max((abs(a[0] - b[0]) for a, b in zip(committed, res.events)), default=0.0)
    assert dt < 1e-9, "%s: event times moved by %.3g s" % (name, dt)
