"""RailVehicle's profile and the support study: the interface (a stand-in FMU holding only the
contract's model description, fake_fmu.py) and the metrics on synthetic runs."""

from __future__ import annotations

import math

import pytest

from studies.model import Model
from studies.profiles import RAILDRIVE, RAILVEHICLE, REPO
from studies.sampling import expand
from studies.schema import StudyError, parse_study
from studies.tests.fake_fmu import WHEELS, vehicle_fmu

SUPPORT = REPO / "studies" / "examples" / "support_warp.toml"


@pytest.fixture(scope="module")
def fake_vehicle(tmp_path_factory) -> Model:
    return Model.load(vehicle_fmu(tmp_path_factory.mktemp("fake") / "RailVehicle.fmu"), RAILVEHICLE)


def test_support_study_expands_to_warp_times_stiffness(fake_vehicle):
    study = parse_study(SUPPORT.read_text(), fake_vehicle, name="support_warp")
    runs = expand(study, fake_vehicle.mechanisms)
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
    assert common == ["M_peak", "first_slip_time", "last_slip_time", "cycle_slips", "cycle_distance", "slips",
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


def test_vehicle_metrics_over_the_steady_cycle():
    # First slip at x = 20 m, then one every 0.8 m; the run ends mid-cycle at 33.1 m.
    x_first, period, n = 20.0, 0.8, 17
    final = _outputs(33.1, n, (n + 1) // 2)
    events = {"first_time": 30.0, "last_time": 100.0, "at_first": _outputs(x_first, 1, 1),
              "at_last": _outputs(x_first + (n - 1) * period, n, (n + 1) // 2)}
    row = RAILVEHICLE.compute(final, events)
    assert set(row) == set(RAILVEHICLE.metrics)
    assert row["M_peak"] == 4e3 and row["B.M13_peak"] == 4e3  # the largest of the four branches
    assert row["slips"] == n and row["cycle_slips"] == n - 1 and row["A3.slips"] == 9
    assert row["slips_per_km"] == pytest.approx(1000 / period)
    assert row["lift_offs_per_km"] == pytest.approx(500 / period)  # one with every other slip
    assert row["W_slip_per_km"] == pytest.approx(400e3 / period) == row["A3.W_slip_per_km"]
    assert row["E_motor_per_km"] == pytest.approx(2.5e6)
    assert row["P_min"] == 0.0 and row["P_peak"] == 7e5 and row["lift_offs"] == 9 and row["A2.P"] == 4e5


def test_vehicle_without_slips_is_measured_over_the_run():
    final = _outputs(14.0, 0, 2)
    row = RAILVEHICLE.compute(final, {"first_time": math.nan, "last_time": math.nan, "at_first": None,
                                      "at_last": None})
    assert row["slips_per_km"] == 0 and row["lift_offs_per_km"] == pytest.approx(2 / 0.014)
    assert math.isnan(row["first_slip_time"]) and row["cycle_slips"] == 0
