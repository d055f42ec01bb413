"""Tests of the vehicle reference itself (docs/vehicle.md): the exact checks of the contract
(loads on a perfect track, the warp statics, the energy balance, the reduction to the drive)
and the track-file errors, plus the physics each case is there to show.

Run:  .venv/bin/python -m pytest validation/test_vehicle_reference.py -q   (about 25 s)
"""

import functools
import math
import os
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from reference import model  # noqa: E402
from reference.frame import GRAVITY, Frame  # noqa: E402
from reference.model import PiecewiseLinear as PL  # noqa: E402
from reference.track import Track, TrackFileError  # noqa: E402
from reference.vehicle import (  # noqa: E402
    LIFT_MARGIN, OUTPUT_NAMES, SX, SY, TOUCH_LEVEL, Z, VehicleInputs, VehicleParams, simulate,
    start_state)
from vehicle_cases import DIP_TRACK, VEHICLE_CASES  # noqa: E402

WHEELS = ("A2", "A3", "B2", "B3")
MG = VehicleParams().M * GRAVITY


@functools.lru_cache(maxsize=None)
def run(name):
    c = VEHICLE_CASES[name]
    return simulate(c["params"], c["inputs"], t_end=c["t_end"])


def start_loads(p, inputs=None):
    """Initial loads P_j = kv d_j of the static start."""
    inputs = inputs or VehicleInputs()
    track = Track.read(p.track)
    y, on = start_state(p, inputs, track)
    fr = Frame(p)
    zeta = [inputs.signals[f"{j}.zr"].right(0.0) + track.height(k % 2, fr.x[k])
            for k, j in enumerate(WHEELS)]
    d = np.array(zeta) + p.errors - fr.X @ y[[Z, SX, SY]]
    return np.where(on, p.kv * d, 0.0), on


def events_of(res, wheel=None, kind=None):
    return [e for e in res.events if (wheel is None or e[1] == wheel)
            and (kind is None or e[2] == kind)]


# --------------------------------------------------------------------------------------
# statics (docs/vehicle.md section 5): exact checks
# --------------------------------------------------------------------------------------

def test_perfect_track_loads_are_Mg_over_4():
    P, on = start_loads(VehicleParams())
    assert all(on)
    assert np.max(np.abs(P - MG / 4)) <= 1e-9 * MG / 4


@pytest.mark.parametrize("errors", [
    (0.005, 0.0, 0.0, 0.0),                 # one wheel low: W = 5 mm
    (0.0, 0.0, 0.0, -0.012),                # W = -12 mm
    (0.003, -0.002, 0.004, 0.001),          # mixed: W = 2 mm plus heave, pitch and roll
    (0.01, 0.01, 0.01, 0.01),               # all alike: no warp at all
])
def test_warp_statics_below_lift_off(errors):
    p = VehicleParams(**dict(zip(("e_A2", "e_A3", "e_B2", "e_B3"), errors)))
    W = errors[0] - errors[1] - errors[2] + errors[3]
    assert abs(W) < MG / p.kv
    P, on = start_loads(p)
    assert all(on)
    expected = MG / 4 + p.kv * W / 4 * np.array([1, -1, -1, 1])
    assert np.max(np.abs(P - expected)) <= 1e-9 * MG / 4


@pytest.mark.parametrize("errors, loaded, touching", [
    ((0.03, 0.0, 0.0, 0.0), (0, 3), 1),         # W > 0: on A2-B3, tie -> front wheel A3
    ((0.03, 0.0, 0.002, 0.0), (0, 3), 2),       # B2 has the larger e + zeta: it touches
    ((0.0, 0.025, 0.0, 0.0), (1, 2), 0),        # W < 0: on A3-B2, tie -> front wheel A2
    ((0.0, 0.025, 0.0, 0.001), (1, 2), 3),
])
def test_warp_statics_beyond_lift_off_rest_on_the_lower_diagonal(errors, loaded, touching):
    p = VehicleParams(**dict(zip(("e_A2", "e_A3", "e_B2", "e_B3"), errors)))
    P, on = start_loads(p)
    for j in range(4):
        if j in loaded:
            assert on[j] and abs(P[j] - MG / 2) <= 1e-9 * MG / 4
        else:
            assert on[j] == (j == touching)
            assert abs(P[j]) <= 1e-9 * MG / 4


def test_rail_heights_enter_the_statics_like_mounting_errors():
    # a rail 5 mm high under A3 (zr input) is the warp of a wheel A3 mounted 5 mm low
    by_input, _ = start_loads(VehicleParams(), VehicleInputs(**{"A3.zr": 0.005}))
    by_error, _ = start_loads(VehicleParams(e_A3=0.005))
    assert np.allclose(by_input, by_error, rtol=0, atol=1e-9 * MG)


def test_off_centre_load_statics_balance_force_and_moments():
    p = VehicleParams(cx=0.4, cy=0.5)
    P, on = start_loads(p)
    fr = Frame(p)
    assert all(on)
    assert P.sum() == pytest.approx(MG, rel=1e-12)
    assert P @ np.array(fr.x) == pytest.approx(MG * p.cx, rel=1e-12)
    assert P @ np.array(fr.y) == pytest.approx(MG * p.cy, rel=1e-12)


# --------------------------------------------------------------------------------------
# the energy balance (docs/vehicle.md section 6) and the decision (section 4)
# --------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", list(VEHICLE_CASES))
def test_energy_balance_closes(name):
    res = run(name)
    s = res.summary()
    assert s["energy_residual_rel"] < 1e-6, s["energy_residual_rel"]
    assert s["settle"]["inconsistent"] == 0


@pytest.mark.parametrize("name", list(VEHICLE_CASES))
def test_outputs_are_complete_and_peaks_are_running_extremes(name):
    res = run(name)
    assert sorted(res.out) == sorted(OUTPUT_NAMES)
    for g in ("A", "B"):
        for m in ("M12", "M13"):
            pk = res.out[f"{g}.{m}_peak"]
            assert np.all(np.diff(pk) >= 0) and np.all(pk >= np.abs(res.out[f"{g}.{m}"]) - 1e-9)
    for j in WHEELS:
        P = res.out[f"{j}.P"]
        assert np.all(P >= -1e-6)
        assert np.all(res.out[f"{j}.P_peak"] >= P - 1e-9)
        assert np.all(res.out[f"{j}.P_min"] <= P + 1e-9)
        lifted = res.out[f"{j}.contact"] == 0
        assert np.all(P[lifted] == 0) and np.all(res.out[f"{j}.F"][lifted] == 0)
        assert np.all(res.out[f"{j}.mode"][lifted] == np.sign(res.out[f"{j}.v0"][lifted]))


# --------------------------------------------------------------------------------------
# reduction (docs/vehicle.md section 8): each drive group is RailDrive with m = M/2
# --------------------------------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def reduction_runs():
    # radii 0.49 / 0.51 wind the shafts up fast enough for a slip within 4 s
    radii = dict(r_A2=0.49, r_A3=0.51, r_B2=0.49, r_B3=0.51)
    vp = VehicleParams(h=0.0, **radii)
    veh = simulate(vp, VehicleInputs(), t_end=4.0)
    P = vp.M * GRAVITY / 4
    drive = model.simulate(vp.drive(0), model.Inputs(P2=PL.constant(P), P3=PL.constant(P)),
                           t_end=4.0)
    return veh, drive


def test_reduction_each_drive_group_is_the_drive_with_half_the_mass():
    veh, drive = reduction_runs()
    ref = [(e[0], e[1], e[2], e[3], e[4]) for e in drive.events if e[2] != "rest"]
    assert any(e[2] == "contact" and e[3] == 0 for e in ref), "the reduction case never slips"
    for g in ("A", "B"):
        mine = [(e[0], int(e[1][1]), e[2], e[3], e[4]) for e in veh.events
                if e[1] in (g + "2", g + "3")]
        assert [e[1:] for e in mine] == [e[1:] for e in ref]
        assert max(abs(a[0] - b[0]) for a, b in zip(mine, ref)) < 1e-6
        for m in ("M12", "M13"):
            scale = np.max(np.abs(drive.out[m]))
            assert np.max(np.abs(veh.out[f"{g}.{m}"] - drive.out[m])) < 1e-6 * scale
    rest = [e[0] for e in veh.events if e[2] == "rest"]
    rest_ref = [e[0] for e in drive.events if e[2] == "rest"]
    assert len(rest) == len(rest_ref) and np.allclose(rest, rest_ref, rtol=0, atol=1e-6)
    assert np.max(np.abs(veh.out["v"] - drive.out["v"])) < 1e-9


# B2 winds up a little slower than A2 (r_B2 = 0.49005 against 0.49)
CHAIN = (VehicleParams(h=0.0, r_A2=0.49, r_A3=0.51, r_B2=0.49005, r_B3=0.51), VehicleInputs(),
         3.9)


@functools.lru_cache(maxsize=None)
def chain_run():
    return simulate(*CHAIN)


def test_a_slip_in_one_group_slips_the_other_in_a_chain():
    # when A2 slips, the vehicle's acceleration jumps (A2's braking force drops to the
    # kinetic one) and B2's required force, still inside its limit, jumps past it: both
    # slip at one instant
    from reference.vehicle import evaluate
    res = chain_run()
    slips = [e for e in res.events if e[2] == "contact" and e[3] == 0]
    assert [e[1] for e in slips[:2]] == ["A2", "B2"] and slips[0][0] == slips[1][0]
    seg = next(s for s in res.segments if s.tb == slips[0][0])
    before = evaluate(seg.ctx, seg.tb, seg.sol(seg.tb).tolist())
    margin = before["lim"][2] - abs(before["F"][2])
    assert 50.0 < margin < 1000.0, margin            # B2 was not at its limit itself


@pytest.mark.parametrize("case", ["chain", "warp_beyond"])
def test_the_enumeration_fallback_decides_as_the_iteration(case, monkeypatch):
    # with no fixes allowed every decision goes to the enumeration of the variables at
    # zero: it must find the same modes (the cheapest consistent one is the iteration's)
    from reference import vehicle
    if case == "chain":
        args, iterated = CHAIN, chain_run()
    else:
        c = VEHICLE_CASES[case]
        args = (c["params"], c["inputs"], 1.0)
        iterated = simulate(*args)
    monkeypatch.setattr(vehicle, "MAX_FIXES", 0)
    enumerated = simulate(*args)
    assert enumerated.stats["iterated"] == 0 and enumerated.stats["inconsistent"] == 0
    assert [e[1:] for e in enumerated.events] == [e[1:] for e in iterated.events]
    assert max(abs(a[0] - b[0]) for a, b in zip(enumerated.events, iterated.events)) < 1e-9


# --------------------------------------------------------------------------------------
# the cases: what each one shows
# --------------------------------------------------------------------------------------

def test_at_rest_the_rolling_moments_share_the_load_in_proportion():
    # before the move-off (3.7 ms) the shafts wind up against the held wheels; with unequal
    # loads each wheel's static rolling moment R_j = M1j - r_j F_j is the same fraction of
    # its capacity k P_j (docs/vehicle.md section 4), and the forces balance
    res = run("warp_below")
    p = res.params
    i = 2                                             # t = 2 ms, at rest
    assert res.out["at_rest"][i] == 1
    moments = [res.out["A.M12"][i], res.out["A.M13"][i], res.out["B.M12"][i],
               res.out["B.M13"][i]]
    fractions = [(m - r * res.out[f"{j}.F"][i]) / (p.k * res.out[f"{j}.P"][i])
                 for m, r, j in zip(moments, p.radii, WHEELS)]
    assert 0.1 < fractions[0] < 1.0
    assert np.allclose(fractions, fractions[0], rtol=1e-9)
    assert abs(sum(res.out[f"{j}.F"][i] for j in WHEELS)) < 1e-9 * MG


def test_traction_transfers_load_to_the_rear_axle():
    res = run("perfect_track")
    i = int(0.1 / 1e-3)                               # accelerating
    assert res.out["B2.P"][i] > res.out["A2.P"][i]
    total = sum(res.out[f"{j}.P"] for j in WHEELS)
    accel = np.abs(np.gradient(res.out["v"], res.t))
    quiet = accel < 1e-3                              # frame settled: sum P = M g
    assert np.any(quiet) and np.allclose(total[quiet][-100:], MG, rtol=1e-6)


def test_diagonal_rest_rocks_onto_the_rear_wheel_under_traction():
    res = run("warp_beyond")
    assert res.start["on"] == (True, True, False, True)
    first = [e for e in res.events if e[2] in ("lift_off", "touch_down")]
    # traction lifts the front: the zero-load front wheel A3 leaves, the rear B2 touches
    assert first[0][1:3] == ("A3", "lift_off") and first[1][1:3] == ("B2", "touch_down")


def test_a_zero_load_wheel_at_rest_spins_and_turns_from_the_start():
    # A3 touches with zero load: friction and rolling limits 0, so the drive's moment slips
    # it and turns it (J w' = M13) long before the vehicle moves off; the rest holds v, not
    # a wheel whose limits cannot
    res = run("warp_beyond")
    assert abs(res.start["P"][1]) < 1e-9
    a3 = [e for e in res.events if e[1] == "A3"][:2]
    moved = next(e[0] for e in res.events if e[1:3] == ("vehicle", "rest"))
    assert [e[2:] for e in a3] == [("contact", 0, -1), ("rotation", 0, 1)]
    assert a3[1][0] < 1e-12 < 5e-3 < moved
    i = 5                                             # t = 5 ms, at rest
    assert res.out["at_rest"][i] == 1 and res.out["A3.w"][i] > 1e-3
    assert res.out["A3.mode"][i] == -1 and abs(res.out["A3.F"][i]) < 1e-9   # P: rounding


def test_dip_lifts_a_front_wheel_and_later_the_rear_one():
    res = run("dip_left")
    lifts = events_of(res, kind="lift_off")
    a2 = [e[0] for e in lifts if e[1] == "A2"]
    b2 = [e[0] for e in lifts if e[1] == "B2"]
    assert a2 and b2 and a2[0] < b2[0]
    # the rear wheel meets the dip 2 a = 4 m later
    x = res.out["x"]
    ia, ib = int(round(a2[0] * 1000)), int(round(b2[0] * 1000))
    assert 3.5 < x[ib] - x[ia] < 4.5
    # the diagonal partner unloads with it (the warp pattern), the touch-down is a shock
    assert res.summary()["A2.P_peak"] > 2 * MG / 4
    touch = [e[0] for e in events_of(res, "A2", "touch_down")]
    assert touch and touch[0] > a2[0]
    assert res.out["A2.lift_offs"][-1] == len(a2)


def test_lifted_wheel_is_not_counted_as_a_slip_and_touches_down_slipping():
    res = run("dip_left")
    for j in WHEELS:
        ev = [e for e in res.events if e[1] == j]
        stick_to_slip = sum(1 for e in ev if e[2] == "contact" and e[3] == 0)
        assert res.out[f"{j}.slips"][-1] == stick_to_slip
        for k, e in enumerate(ev):
            if e[2] == "touch_down" and k + 1 < len(ev):
                # the next friction event is the slip ending (mode -> 0), or a lift-off
                assert ev[k + 1][2] == "lift_off" or (ev[k + 1][2] == "contact"
                                                     and ev[k + 1][4] == 0)


def test_offcentre_differential_keeps_branch_moments_equal_and_spins_light_wheels():
    res = run("offcentre_differential")
    for g in ("A", "B"):
        m12, m13 = res.out[f"{g}.M12"], res.out[f"{g}.M13"]
        assert np.max(np.abs(m12 - m13)) < 1e-6 * np.max(np.abs(m12))
    spins = [e for e in events_of(res, kind="contact") if e[3] == 0]
    assert spins and {e[1] for e in spins} <= {"A3", "B3"} and all(e[4] == -1 for e in spins)


def test_friction_patch_slips_each_right_wheel_at_its_patch():
    res = run("friction_patch")
    slips = [(e[0], e[1]) for e in events_of(res, kind="contact") if e[3] == 0]
    assert slips[0] == (1.5, "A3") and slips[1] == (2.0, "B3")


def test_rail_ramp_lifts_the_wheel_and_it_touches_down_when_the_rail_returns():
    res = run("rail_ramps")
    lift = [e[0] for e in events_of(res, "A2", "lift_off")]
    touch = [e[0] for e in events_of(res, "A2", "touch_down")]
    assert lift and 0.5 < lift[0] < 1.0
    assert touch and touch[-1] > 1.6 and res.out["A2.contact"][-1] == 1
    # touch-down starts at the hysteresis level at the latest: no chatter at zero load
    contact_events = len(lift) + len(touch)
    assert contact_events < 10


# --------------------------------------------------------------------------------------
# the track file (docs/vehicle.md section 2) and bad input
# --------------------------------------------------------------------------------------

def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_track_is_linear_between_knots_and_constant_beyond():
    tr = Track.read(DIP_TRACK)
    assert tr.height(0, 2.5) == pytest.approx(-0.02, abs=1e-15)
    assert tr.height(0, 2.8) == pytest.approx(-0.04, abs=1e-15)
    assert tr.height(0, -100.0) == 0.0 and tr.height(0, 100.0) == 0.0
    assert tr.height(1, 2.8) == 0.0


def test_knots_are_crossed_backwards_too(tmp_path):
    # driven backwards (motor characteristic off, tau_ext < 0): the rear axle, at s = -2 m,
    # crosses the three knots behind it; each restart books the slope change exactly
    path = write(tmp_path, "behind.csv", "s,z2,z3\n-3.0,0,0\n-2.6,-0.01,0.002\n-2.3,0,0\n")
    res = simulate(VehicleParams(motor_a=0.0, track=path),
                   VehicleInputs(**{"A.tau_ext": -40000.0, "B.tau_ext": -40000.0}), t_end=2.5)
    assert res.out["x"][-1] < -1.2
    rear = [seg.ctx.axle_k[1] for seg in res.segments]
    assert rear[0] == 2 and rear[-1] == -1 and all(b <= a for a, b in zip(rear, rear[1:]))
    assert res.summary()["energy_residual_rel"] < 1e-6
    assert res.summary()["B2.P_min"] < 0.5 * MG / 4       # the rail drop under B2 unloads it


@pytest.mark.parametrize("text, line, reason", [
    ("", 1, "empty"),
    ("s,z2,z3\n", 2, "no data rows"),
    ("s,z2\n0,0\n", 1, "header"),
    ("s,z2,z3\n0,0,0\n1,0\n", 3, "expected 3 fields"),
    ("s,z2,z3\n0,0,0\n2,0,0\n1,0,0\n", 4, "does not increase"),
    ("s,z2,z3\n0,0,0\n1,0,0\n1,0,0\n", 4, "does not increase"),
    ("s,z2,z3\n0,0,0\n1,abc,0\n", 3, "z2 = 'abc' is not a number"),
    ("s,z2,z3\n0,0,0\n1,0,nan\n", 3, "z3 = 'nan' is not finite"),
    ("s,z2,z3\ninf,0,0\n", 2, "s = 'inf' is not finite"),
])
def test_malformed_track_file_names_file_line_and_reason(tmp_path, text, line, reason):
    path = write(tmp_path, "track.csv", text)
    with pytest.raises(TrackFileError) as err:
        simulate(VehicleParams(track=path), t_end=0.01)
    assert err.value.path == path and err.value.line == line and reason in err.value.reason
    assert path in str(err.value) and f"line {line}" in str(err.value)


@pytest.mark.parametrize("what", ["missing", "a folder", "binary"])
def test_unreadable_track_file_is_named(tmp_path, what):
    if what == "missing":
        path = os.path.join(HERE, "tracks", "no such track.csv")
        reason = "cannot be read (No such file or directory)"
    elif what == "a folder":
        path = str(tmp_path)
        reason = "cannot be read (Is a directory)"
    else:
        path = str(tmp_path / "track.csv")
        with open(path, "wb") as f:
            f.write(b"s,z2,z3\n\xff\xfe\x00\n")
        reason = "is not UTF-8 text"
    with pytest.raises(TrackFileError) as err:
        Track.read(path)
    assert err.value.path == path and err.value.line == 0 and err.value.reason == reason
    assert str(err.value) == f"track file {path!r}, no line: {reason}"


def test_track_path_with_spaces_is_read(tmp_path):
    folder = tmp_path / "a folder with spaces"
    folder.mkdir()
    path = write(folder, "my track.csv", "s,z2,z3\r\n0, 0, 0\r\n10, -0.001, 0.002\r\n\r\n")
    tr = Track.read(path)
    assert tr.s == [0.0, 10.0] and tr.height(1, 5.0) == pytest.approx(0.001)
    bad = write(folder, "bad track.csv", "s,z2,z3\n0,0,x\n")
    with pytest.raises(TrackFileError, match="bad track.csv"):
        Track.read(bad)


@pytest.mark.parametrize("change, message", [
    (dict(kv=0.0), "kv"), (dict(M=-1.0), "M"), (dict(Iy=0.0), "Iy"), (dict(a=0.0), "a"),
    (dict(dv=-1.0), "dv"), (dict(h=-0.1), "h"), (dict(cx=2.0), "cx"), (dict(cy=-0.8), "cy"),
    (dict(kv=math.inf), "kv"), (dict(r_B3=0.0), "r_B3"), (dict(motor_b=-1.0), "motor.b"),
])
def test_bad_parameters_are_refused_by_name(change, message):
    with pytest.raises(ValueError, match=message):
        simulate(VehicleParams(**change), t_end=0.01)


@pytest.mark.parametrize("inputs, message", [
    ({"A2.f0": -0.1}, "A2.f0"), ({"B.tau_ext": math.nan}, "B.tau_ext"),
    ({"B3.zr": math.inf}, "B3.zr"),
])
def test_bad_inputs_are_refused_by_name(inputs, message):
    with pytest.raises(ValueError, match=message):
        simulate(VehicleParams(), VehicleInputs(**inputs), t_end=0.01)


def test_unknown_input_is_refused():
    with pytest.raises(ValueError, match="unknown input 'C2.f0'"):
        VehicleInputs(**{"C2.f0": 0.2})


def test_rail_height_step_is_refused():
    step = PL([(0.0, 0.0), (1.0, 0.0), (1.0, 0.01)])
    with pytest.raises(ValueError, match="A2.zr"):
        simulate(VehicleParams(), VehicleInputs(**{"A2.zr": step}), t_end=0.01)


@pytest.mark.parametrize("name", ["warp_beyond", "dip_left", "rail_ramps"])
def test_contacts_at_zero_load_do_not_chatter(name):
    # the hysteresis (within the contract's 1 N) keeps a wheel resting at zero load from a
    # Zeno sequence: a wheel's contact changes are milliseconds apart, never microseconds
    assert 0 < TOUCH_LEVEL + LIFT_MARGIN <= 1.0
    res = run(name)
    for j in WHEELS:
        times = [e[0] for e in res.events if e[1] == j and e[2] in ("lift_off", "touch_down")]
        assert all(b - a > 1e-3 for a, b in zip(times, times[1:])), (j, times)


def test_parameters_carry_the_fmu_names():
    names = VehicleParams().to_fmu()
    expected = {"mechanism", "J1", "J2", "J3", "c12", "c13", "b12", "b13", "motor.a",
                "motor.b", "r_A2", "r_A3", "r_B2", "r_B3", "k", "fk_ratio", "M", "Iy", "Ix",
                "a", "b", "cx", "cy", "h", "kv", "dv", "e_A2", "e_A3", "e_B2", "e_B3", "track"}
    assert set(names) == expected
    assert names["motor.a"] == 7200.0 and names["a"] == 2.0 and names["track"] == ""


def test_a_crossing_and_recrossing_inside_one_step_is_found():
    # a moving vehicle whose speed dips below zero between two step ends (t = 0 and 1):
    # scipy sees v > 0 at both; the inner samples must find the dip and its first root
    from reference.model import linear_segment
    from reference.vehicle import V, Context, Mode, _crossing_inside_steps, _switch
    p = VehicleParams()
    y0, _ = start_state(p, VehicleInputs(), Track())
    ctx = Context(p, Frame(p), (p.drive(0), p.drive(1)), Mode(veh=1), 0.0,
                  linear_segment(VehicleInputs().ordered(), 0.0, 1.0), (-1, -1), Track())

    def dense(t):
        Y = np.repeat(y0[:, None], np.size(t), axis=1)
        Y[V] = (np.asarray(t) - 0.35) * (np.asarray(t) - 0.55)
        return Y if np.ndim(t) else Y[:, 0]
    t_cross, desc = _crossing_inside_steps(ctx, _switch(ctx), dense, np.array([0.0, 1.0]),
                                           1.0)
    assert desc == ("vel",)
    assert 0.35 < t_cross < 0.35 + 1e-9
