"""RailVehicle's profile and the support study: the metrics on synthetic runs, and short runs
of the real FMU against the spec's exact load checks."""

from __future__ import annotations

import math

import pytest

from studies.pipeline import run_study
from studies.profiles import RAILDRIVE, RAILVEHICLE, REPO
from studies.sampling import expand
from studies.schema import StudyError, parse_study

SUPPORT = REPO / "studies" / "examples" / "support_warp.toml"
WHEELS = ("A2", "A3", "B2", "B3")
G = 9.80665


def test_support_study_expands_to_warp_times_stiffness(vehicle):
    study = parse_study(SUPPORT.read_text(), vehicle, name="support_warp")
    runs = expand(study, vehicle.mechanisms)
    assert len(runs) == 2 * 31 * 2  # mechanisms x warp x kv
    assert {r.mechanism for r in runs} == {"rigid_axle", "differential"}
    assert {r.settings["kv"] for r in runs} == {1e7, 1e8}
    for r in runs:  # one wheel low by the warp, the others as built
        assert set(r.settings) == {"kv", "e_A2"} and r.settings["e_A2"] == pytest.approx(r.values["warp_mm"] / 1000)
    assert max(r.settings["e_A2"] for r in runs) == pytest.approx(0.030)
    assert study.plot_x == "warp_mm" and set(study.plot_metrics) <= set(RAILVEHICLE.metrics)


def test_vehicle_study_against_the_drive_fmu_is_refused(model):
    with pytest.raises(StudyError, match=r"\[study\] fmu: names 'RailVehicle', but the FMU given is 'RailDrive'"):
        parse_study(SUPPORT.read_text(), model)


def test_the_drive_metrics_are_shared():
    """Whatever both FMUs have (the drive over the steady cycle, the run's totals) has one
    name, unit and meaning in both; per-wheel and per-branch columns follow their outputs."""
    common = [n for n in RAILDRIVE.metrics if n in RAILVEHICLE.metrics]
    assert common == ["M_peak", "first_slip_time", "last_slip_time", "cycle_slips", "cycle_distance", "slips_stopped", "slips",
                      "slips_per_km", "W_slip_per_km", "E_motor_per_km", "E_motor", "distance", "final_speed"]
    for name in common[1:]:
        assert RAILDRIVE.metrics[name] == RAILVEHICLE.metrics[name], name
    assert RAILVEHICLE.counters == tuple(f"{w}.slips" for w in WHEELS)
    assert all(f"{w}.W_slip_per_km" in RAILVEHICLE.metrics for w in WHEELS)


def _outputs(x: float, n_slips: int, n_lift_offs: int) -> dict[str, float]:
    """Vehicle outputs of a periodic run: slips of A3 and B2 in turn, a lift-off of A3 with every
    other slip, 400 J of slip work per slip, 2.5 kJ/m of motor work."""
    out = {f"{g}.M{b}_peak": 1e3 * (i + 1) for i, (g, b) in enumerate([(g, b) for g in "AB" for b in (12, 13)])}
    out.update({"x": x, "v": 0.12, "E_motor": 2500.0 * x})
    for w in WHEELS:
        out.update({f"{w}.P": 4e5, f"{w}.P_min": 3e5, f"{w}.P_peak": 5e5, f"{w}.slips": 0, f"{w}.lift_offs": 0,
                    f"{w}.W_slip": 0.0})
    out.update({"A3.slips": (n_slips + 1) // 2, "B2.slips": n_slips // 2, "A3.lift_offs": n_lift_offs,
                "A3.W_slip": 400.0 * n_slips, "B3.P_min": 0.0, "A2.P_peak": 7e5})
    return out


def _events(first: tuple[float, dict], last: tuple[float, dict], end: float, counter: str) -> dict:
    return {"end_time": end, "counters": {counter: {"first_time": first[0], "last_time": last[0],
                                                    "at_first": first[1], "at_last": last[1]}}}


def test_vehicle_metrics_over_the_steady_cycle():
    # Wheel A3 slips at x = 20 m, then every 0.8 m (every 6.7 s), each with a lift-off; the run
    # ends mid-cycle at 33.1 m.
    x_first, period, n = 20.0, 0.8, 17
    final = _outputs(33.1, n, n)
    final.update({"A3.slips": n, "B2.slips": 0})
    at = [_outputs(x_first, 1, 1), _outputs(x_first + (n - 1) * period, n, n)]
    for out, k in zip(at, (1, n)):
        out.update({"A3.slips": k, "B2.slips": 0})
    row = RAILVEHICLE.compute(final, _events((30.0, at[0]), (137.0, at[1]), 143.0, "A3.slips"))
    assert set(row) == set(RAILVEHICLE.metrics)
    assert row["M_peak"] == 4e3 and row["B.M13_peak"] == 4e3  # the largest of the four branches
    assert row["slips"] == n and row["cycle_slips"] == n - 1 and row["A3.slips"] == n
    assert row["slips_per_km"] == pytest.approx(1000 / period)
    assert row["lift_offs_per_km"] == pytest.approx(1000 / period)
    assert row["W_slip_per_km"] == pytest.approx(400e3 / period) == row["A3.W_slip_per_km"]
    assert row["E_motor_per_km"] == pytest.approx(2.5e6)
    assert row["P_min"] == 0.0 and row["P_peak"] == 7e5 and row["lift_offs"] == n and row["A2.P"] == 4e5


def test_vehicle_without_slips_is_measured_over_the_run():
    final = _outputs(14.0, 0, 2)
    row = RAILVEHICLE.compute(final, {"end_time": 120.0, "counters": {}})
    assert row["slips_per_km"] == 0 and row["lift_offs_per_km"] == pytest.approx(2 / 0.014)
    assert math.isnan(row["first_slip_time"]) and row["cycle_slips"] == 0


# --- the real FMU ------------------------------------------------------------------------------


def _runs(vehicle, stop: float, mechanism: str, cases: list[tuple[float, float]]) -> list[dict]:
    """One run per (warp in mm, kv)."""
    rows = []
    for warp, kv in cases:
        text = (f'[study]\nfmu = "RailVehicle"\nstop_time = {stop}\nmechanisms = ["{mechanism}"]\n'
                f"[parameters]\ne_A2 = {warp / 1000}\nkv = {kv}\n")
        rows.append(run_study(parse_study(text, vehicle), vehicle, scheduler="serial").to_pylist()[0])
    return rows


def test_loads_follow_the_warp(vehicle):
    """The spec's exact check: while all four wheels touch, P_A2 = P_B3 = Mg/4 + kv W/4 and
    P_A3 = P_B2 = Mg/4 - kv W/4; beyond W = Mg/kv (16.5 mm unsprung) the frame rests on A2 and
    B3, Mg/2 each. Differential (no slips), 10 s: the weight transfer of the rolling
    resistance, about 0.2 %, is all that differs."""
    mg4 = 168000 * G / 4
    sprung, unsprung, beyond = _runs(vehicle, 10.0, "differential", [(30.0, 1e7), (10.0, 1e8), (20.0, 1e8)])
    for row, kv, warp in [(sprung, 1e7, 0.030), (unsprung, 1e8, 0.010)]:
        for wheel, sign in zip(WHEELS, (1, -1, -1, 1)):
            assert row[f"{wheel}.P"] == pytest.approx(mg4 + sign * kv * warp / 4, rel=3e-3), (kv, wheel)
        assert row["lift_offs"] == 0 and row["P_min"] > 0
    assert beyond["A3.P"] == beyond["B2.P"] == beyond["P_min"] == 0
    assert beyond["A2.P"] == pytest.approx(2 * mg4, rel=1e-3) and beyond["B3.P"] == pytest.approx(2 * mg4, rel=1e-3)


def test_a_lifted_wheel_on_each_axle_stalls_the_differential_not_the_rigid_axle(vehicle):
    """Beyond the lift-off warp an open differential sends its torque to the lifted wheel,
    which turns freely: the vehicle does not move, and has no rates per km. The rigid axle
    drives on the two loaded wheels; its start-up slips (of the wheels touching at zero
    load) die out, and no redundant constraint is left to wind up: 0 slips per km."""
    (stalled,) = _runs(vehicle, 30.0, "differential", [(20.0, 1e8)])
    assert stalled["distance"] < 1e-3 and stalled["final_speed"] == 0
    assert math.isnan(stalled["slips_per_km"]) and math.isnan(stalled["E_motor_per_km"])
    (rigid,) = _runs(vehicle, 30.0, "rigid_axle", [(20.0, 1e8)])
    assert rigid["distance"] > 3 and rigid["slips"] > 0 and rigid["slips_stopped"] == 1
    assert rigid["slips_per_km"] == 0 and rigid["W_slip_per_km"] == pytest.approx(0, abs=1e3)


def test_vehicle_cycle_rates_do_not_depend_on_the_horizon(vehicle):
    """Unsprung, no warp: the two groups slip with slightly different periods (the rear axle
    carries the weight transfer); counted over 100 s and 120 s the rates are 4 % apart, and
    over one window for both wheels 3.5 %; each wheel over its own cycle they agree to 1e-3."""
    short, long = [_runs(vehicle, stop, "rigid_axle", [(0.0, 1e8)])[0] for stop in (100.0, 120.0)]
    window = [r["slips"] / r["distance"] for r in (short, long)]
    assert abs(window[0] / window[1] - 1) > 0.03
    for name in ["slips_per_km", "W_slip_per_km", "E_motor_per_km"]:
        assert short[name] == pytest.approx(long[name], rel=1e-3), name
