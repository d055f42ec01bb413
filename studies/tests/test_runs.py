"""Execution: Dask gives exactly the serial results, failures are recorded, metrics are right."""

from __future__ import annotations

import math

import numpy as np
import pyarrow.parquet as pq
import pytest
from fmpy import simulate_fmu

from studies.cli import main
from studies.pipeline import run_study
from studies.schema import parse_study
from studies.tests.tables import assert_tables_equal

# 20 runs of 30 s: the larger radius differences slip (the first slip at 2 mm is near 28 s).
GRID = """
[study]
name = "small_grid"
stop_time = 30.0
mechanisms = ["rigid_axle", "differential"]
[grid]
dr_mm = { from = 0.0, to = 4.0, n = 10 }
[derived]
r2 = "0.5 - dr_mm / 2000"
r3 = "0.5 + dr_mm / 2000"
"""

# 20 runs, seeded; sd 1 mm so that some wheel pairs slip within 30 s.
MONTE_CARLO = """
[study]
name = "small_mc"
stop_time = 30.0
mechanisms = ["rigid_axle", "differential"]
[inputs]
f0_3 = 0.24
[monte_carlo]
seed = 7
samples = 10
r2 = { dist = "normal", mean = 0.5, sd = 0.001 }
r3 = { dist = "normal", mean = 0.5, sd = 0.001 }
"""

# sd = mean: about one radius in six is negative, which the FMU refuses at initialization.
INVALID_DRAWS = """
[study]
name = "invalid_draws"
stop_time = 5.0
mechanisms = ["rigid_axle"]
[monte_carlo]
seed = 3
samples = 12
r2 = { dist = "normal", mean = 0.5, sd = 0.5 }
"""


@pytest.fixture(scope="module")
def grid(model):
    return parse_study(GRID, model)


@pytest.fixture(scope="module")
def grid_serial(grid, model):
    return run_study(grid, model, scheduler="serial")


def test_small_grid_is_meaningful(grid_serial):
    """The comparison below is only worth something if some runs slip and some do not."""
    slips = np.array(grid_serial.column("slips").to_pylist())
    mechanisms = np.array(grid_serial.column("mechanism").to_pylist())
    assert grid_serial.num_rows == 20
    assert set(grid_serial.column("status").to_pylist()) == {"ok"}
    assert (slips[mechanisms == "rigid_axle"] > 0).sum() >= 3
    assert (slips[mechanisms == "rigid_axle"] == 0).sum() >= 3
    assert (slips[mechanisms == "differential"] == 0).all()


def test_two_worker_cluster_matches_serial(grid, grid_serial, model, cluster):
    # batch_size 3: several tasks per worker, so runs land on both workers' reused instances.
    parallel = run_study(grid, model, scheduler=cluster.scheduler_address, batch_size=3)
    assert_tables_equal(parallel, grid_serial)


def test_seeded_monte_carlo_repeats_exactly(model, cluster):
    study = parse_study(MONTE_CARLO, model)
    first = run_study(study, model, scheduler=cluster.scheduler_address, batch_size=4)
    second = run_study(study, model, scheduler=cluster.scheduler_address, batch_size=7)
    serial = run_study(study, model, scheduler="serial")
    assert_tables_equal(first, second)
    assert_tables_equal(first, serial)
    assert (np.array(first.column("slips").to_pylist()) > 0).any()


def test_invalid_draw_is_recorded_not_fatal(model, cluster):
    study = parse_study(INVALID_DRAWS, model)
    serial = run_study(study, model, scheduler="serial")
    rows = serial.to_pylist()
    bad = [r for r in rows if r["r2"] <= 0]
    good = [r for r in rows if r["r2"] > 0]
    assert bad and good, "the seed must draw both valid and invalid radii"
    for r in bad:
        assert r["status"] == "failed"
        assert "fmi2ExitInitializationMode" in r["error"] and "r2" in r["error"], r["error"]
        assert r["M_peak"] is None
    for r in good:  # the instance recovered from the failed runs (fmi2Reset) and went on
        assert r["status"] == "ok" and r["error"] == "" and r["M_peak"] > 0
    assert_tables_equal(run_study(study, model, scheduler=cluster.scheduler_address, batch_size=5), serial)


def test_cli_notes_failed_runs(tmp_path, model, capsys):
    study_file = tmp_path / "invalid_draws.toml"
    study_file.write_text(INVALID_DRAWS)
    assert main(["run", str(study_file), "--out", str(tmp_path), "--fmu", str(model.path),
                 "--scheduler", "serial", "--no-progress"]) == 3  # some runs failed
    out = capsys.readouterr().out
    assert "run(s) failed (see the error column)" in out and "parameter r2 = -" in out
    n_failed = pq.read_table(tmp_path / "invalid_draws.parquet").column("status").to_pylist().count("failed")
    assert out.splitlines()[-1] == f"{n_failed} of 12 runs failed, {12 - n_failed} ok (exit status 3)"


def test_cli_all_runs_failed_exits_1_with_the_first_error(tmp_path, model, capsys):
    study_file = tmp_path / "all_fail.toml"
    study_file.write_text('[study]\nstop_time = 1.0\n[grid]\nm = [-1.0, -2.0]\n')
    assert main(["run", str(study_file), "--out", str(tmp_path), "--fmu", str(model.path),
                 "--scheduler", "serial", "--no-progress"]) == 1
    captured = capsys.readouterr()
    (line,) = [line for line in captured.err.splitlines() if line.startswith("error:")]
    assert line.startswith("error: all 4 runs failed; first (run 0): fmi2ExitInitializationMode") and "m = -1" in line
    assert "runs (failed)" not in captured.out  # no table of dashes
    table = pq.read_table(tmp_path / "all_fail.parquet")  # the reasons are kept
    assert set(table.column("status").to_pylist()) == {"failed"}
    assert not list(tmp_path.glob("*.png"))  # and no figure of nothing


def test_invalid_grid_value_is_recorded(model):
    study = parse_study(
        '[study]\nstop_time = 2.0\nmechanisms = ["differential"]\n[grid]\nm = [95000.0, -1.0, 50000.0]\n', model
    )
    rows = run_study(study, model, scheduler="serial").to_pylist()
    assert [r["status"] for r in rows] == ["ok", "failed", "ok"]
    assert "m = -1" in rows[1]["error"], rows[1]["error"]


def test_derived_error_is_recorded(model):
    study = parse_study('[study]\nstop_time = 1.0\n[grid]\ng = [0.0, 1.0]\n[derived]\nk = "0.001 / g"\n', model)
    rows = run_study(study, model, scheduler="serial").to_pylist()
    assert [r["status"] for r in rows] == ["failed", "ok"] * 2
    assert "division by zero" in rows[0]["error"]


def test_communication_step_changes_nothing_but_cost(model):
    """The FMU locates events inside fmi2DoStep: the step (here 0.1 s, 1 s, and 7 s, which
    does not divide the 30 s horizon) moves no end-of-run metric, the first- and last-slip
    brackets stay within their resolution, and so the rates over the cycle between them
    move by no more than the brackets allow (v * 0.1 ms at each end of a 1.2 m cycle)."""
    tables = []
    for step in (0.1, 1.0, 7.0):
        text = f"[study]\nstop_time = 30.0\nmechanisms = ['rigid_axle']\n[run]\nstep = {step}\n" \
               "[parameters]\nr2 = 0.4985\nr3 = 0.5015\n"
        tables.append(run_study(parse_study(text, model), model, scheduler="serial").to_pylist()[0])
    reference = tables[0]
    assert reference["slips"] > 1 and reference["cycle_slips"] == reference["slips"] - 1
    for row in tables[1:]:
        for name in ["M_peak", "W_slip_2", "W_slip_3", "E_motor", "distance", "final_speed"]:
            assert row[name] == pytest.approx(reference[name], rel=1e-9), name
        assert row["slips"] == reference["slips"] and row["cycle_slips"] == reference["cycle_slips"]
        for name in ["first_slip_time", "last_slip_time"]:
            assert row[name] == pytest.approx(reference[name], abs=1e-4), name
        for name in ["slips_per_km", "W_slip_per_km", "E_motor_per_km", "cycle_distance"]:
            assert row[name] == pytest.approx(reference[name], rel=1e-4), name


def test_cycle_rates_do_not_depend_on_the_horizon(model):
    """The stair effect: the paper case (2.2 mm) slips every 13.8 s, so 100 s and 120 s hold
    6 and 7 whole slips, and counts / distance over the run differ by 2.7 %. The rates over
    the steady cycle (first to last slip) agree to 1e-5 (they do to 3e-7)."""
    rows = []
    for stop in (100.0, 120.0):
        text = f"[study]\nstop_time = {stop}\nmechanisms = ['rigid_axle']\n"
        rows.append(run_study(parse_study(text, model), model, scheduler="serial").to_pylist()[0])
    short, long = rows
    window = [r["slips"] / (r["distance"] / 1000) for r in rows]
    assert abs(window[0] / window[1] - 1) > 0.02, window  # the old definition's stairs
    assert long["slips"] > short["slips"] > 2
    for name in ["slips_per_km", "W_slip_per_km", "W_slip_2_per_km", "E_motor_per_km"]:
        assert short[name] == pytest.approx(long[name], rel=1e-5), name
    assert short["first_slip_time"] == long["first_slip_time"]


@pytest.mark.parametrize("mechanism", [1, 2])
def test_metrics_agree_with_simulate_fmu(model, mechanism):
    r2, r3 = 0.4985, 0.5015
    study = parse_study(
        f'[study]\nstop_time = 30.0\nmechanisms = ["{["rigid_axle", "differential"][mechanism - 1]}"]\n'
        f"[parameters]\nr2 = {r2}\nr3 = {r3}\n",
        model,
    )
    ours = run_study(study, model, scheduler="serial").to_pylist()[0]
    outputs = ["M12_peak", "M13_peak", "slips_2", "slips_3", "W_slip_2", "W_slip_3", "E_motor", "x", "v"]
    trace = simulate_fmu(
        str(model.path),
        fmi_type="CoSimulation",
        start_values={"mechanism": mechanism, "r2": r2, "r3": r3},
        stop_time=30.0,
        output_interval=0.01,
        output=outputs,
    )
    end = trace[-1]
    assert math.isclose(end["time"], 30.0)
    for ours_name, theirs in [("M12_peak", end["M12_peak"]), ("M13_peak", end["M13_peak"]),
                              ("M_peak", max(end["M12_peak"], end["M13_peak"])),
                              ("W_slip_2", end["W_slip_2"]), ("W_slip_3", end["W_slip_3"]),
                              ("E_motor", end["E_motor"]), ("distance", end["x"]), ("final_speed", end["v"])]:
        assert ours[ours_name] == pytest.approx(theirs, rel=1e-6, abs=1e-9), ours_name
    assert ours["slips_2"] == end["slips_2"] and ours["slips_3"] == end["slips_3"]
    count = trace["slips_2"] + trace["slips_3"]
    resolution = study.event_time_resolution  # ours lie in (t - resolution, t]
    if mechanism == 1:
        # The trace's samples just after the first and the last slip.
        first, last = np.argmax(count > 0), np.argmax(count == count[-1])
        assert count[last] >= 2, "the rigid-axle case must slip twice within 30 s"
        for ours_name, i in [("first_slip_time", first), ("last_slip_time", last)]:
            t_sim = trace["time"][i]  # the slip lies in (t_sim - 0.01, t_sim]
            assert t_sim - 0.01 - 1e-9 < ours[ours_name] <= t_sim + resolution + 1e-9, ours_name
        assert ours["cycle_slips"] == count[last] - count[first]
        # The cycle in the trace: x and E_motor (smooth) interpolated at our two slip times;
        # the slip work at the samples just before the two slips (no slip in progress there,
        # so W_slip then is the work of the whole cycles between them).
        at = [ours["first_slip_time"], ours["last_slip_time"]]
        km = np.diff(np.interp(at, trace["time"], trace["x"]))[0] / 1000
        assert ours["cycle_distance"] == pytest.approx(km * 1000, rel=1e-5)
        assert ours["slips_per_km"] == pytest.approx((count[last] - count[first]) / km, rel=1e-5)
        work = (trace["W_slip_2"][last - 1] - trace["W_slip_2"][first - 1]) / km
        assert ours["W_slip_2_per_km"] == pytest.approx(work, rel=1e-4)
        energy = np.diff(np.interp(at, trace["time"], trace["E_motor"]))[0] / km
        assert ours["E_motor_per_km"] == pytest.approx(energy, rel=1e-4)
    else:  # no slip: the rates are over the whole run
        km = end["x"] / 1000
        assert not (count > 0).any() and math.isnan(ours["first_slip_time"]) and math.isnan(ours["last_slip_time"])
        assert ours["slips_per_km"] == 0 and ours["cycle_slips"] == 0 and math.isnan(ours["cycle_distance"])
        assert ours["E_motor_per_km"] == pytest.approx(end["E_motor"] / km, rel=1e-6)


def test_cli_writes_results_and_figures(tmp_path, model, grid_serial):
    study_file = tmp_path / "small_grid.toml"
    study_file.write_text(GRID)
    out = tmp_path / "out"
    code = main(["run", str(study_file), "--out", str(out), "--fmu", str(model.path), "--workers", "2", "--no-progress"])
    assert code == 0
    assert_tables_equal(pq.read_table(out / "small_grid.parquet"), grid_serial)
    for name in ["small_grid.csv", "small_grid.png", "small_grid_summary.txt", "small_grid.toml"]:
        assert (out / name).stat().st_size > 0, name
    summary = (out / "small_grid_summary.txt").read_text()
    assert "rigid_axle mean" in summary and "differential mean" in summary
    assert summary.count("10 (0)") == 2  # runs (failed) per mechanism
    metadata = pq.read_schema(out / "small_grid.parquet").metadata
    assert metadata[b"fmu_sha256"].decode() == model.sha256


def test_cli_reports_study_errors(tmp_path, model, capsys):
    study_file = tmp_path / "bad.toml"
    study_file.write_text("[parameters]\nr4 = 0.5\n")
    assert main(["check", str(study_file), "--fmu", str(model.path)]) == 2
    assert "unknown parameter 'r4'" in capsys.readouterr().err
