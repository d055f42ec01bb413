"""The FMI 3.0 RailDrive FMU through fmpy's FMI 3.0 support (an importer no one here wrote).

- `fmpy.validation.validate_fmu` reports no problem;
- on every validation case, `simulate_fmu` of the FMI 3.0 FMU gives the FMI 2.0 FMU's results
  bit for bit (same 1 ms steps, no early return; inputs without derivatives, which FMI 3.0
  co-simulation does not have);
- `FMU3Slave` with early return, stepping 1 s at a time, gets back at every event of the paper
  case at the independent reference's event times (within 1e-6 s), and the results after
  going on equal the uninterrupted run's bit for bit;
- `simulate_fmu` with Event Mode and early return records a row at every event.

The FMU is RAILDRIVE_FMU3, else <target>/fmu/fmi3/RailDrive.fmu beside RAILDRIVE_FMU's
directory, else target/fmu/fmi3/RailDrive.fmu.
"""

import os

import numpy as np
import pytest

import fmu_support as fs

OUTPUTS = ["M12", "M13", "v20", "v30", "w1", "w2", "w3", "v", "x", "F2", "F3", "M_motor",
           "mode_2", "mode_3", "at_rest", "M12_peak", "M13_peak", "slips_2", "slips_3",
           "W_slip_2", "W_slip_3", "E_motor", "E_kinetic", "E_elastic", "E_damping", "E_rolling"]


def fmu3_path():
    path = os.environ.get("RAILDRIVE_FMU3")
    if not path:
        fmu2 = os.environ.get("RAILDRIVE_FMU") or fs.DEFAULT_FMU
        path = os.path.join(os.path.dirname(fmu2), "fmi3", "RailDrive.fmu")
    if not os.path.isfile(path):
        raise fs.FmuMissing(f"FMI 3.0 RailDrive FMU not found at {path}: build it with "
                            "`cargo run --release -p fmu-build` or set RAILDRIVE_FMU3")
    return path


@pytest.fixture(scope="module")
def fmu3():
    return fmu3_path()


@pytest.fixture(scope="module")
def fmu2():
    return fs.fmu_path()


def test_fmpy_validate_reports_no_problems(fmu3):
    from fmpy.validation import validate_fmu
    assert validate_fmu(fmu3) == []


def _simulate(fmu, case, **kw):
    from fmpy import simulate_fmu
    return simulate_fmu(fmu, fmi_type="CoSimulation", start_time=case.start, stop_time=case.stop,
                        relative_tolerance=case.rtol, output_interval=1e-3,
                        start_values=dict(case.params), input=case.inputs, output=OUTPUTS, **kw)


@pytest.mark.parametrize("name", fs.case_names())
def test_fmi3_results_equal_fmi2_bit_for_bit(fmu2, fmu3, name):
    case = fs.load_case(name)
    r2, r3 = _simulate(fmu2, case), _simulate(fmu3, case)
    assert len(r2) == len(r3)
    for n in ["time"] + OUTPUTS:
        a, b = np.asarray(r2[n], dtype=float), np.asarray(r3[n], dtype=float)
        differs = np.flatnonzero(a.view(np.uint64) != b.view(np.uint64))
        assert differs.size == 0, (f"{name}: {n} differs first at t = {r2['time'][differs[0]]}: "
                                   f"{a[differs[0]]!r} (FMI 2.0) vs {b[differs[0]]!r} (FMI 3.0)")


def _reference_event_times(case):
    times = []
    for e in case.events:
        if e.time > 0 and not (times and abs(e.time - times[-1]) < 1e-6):
            times.append(e.time)
    return times


def _stepped(fmu3, early_return):
    """Paper case in 1 s steps through FMU3Slave; returns early-return times and outputs at
    every whole second."""
    from fmpy import extract, read_model_description
    from fmpy.fmi3 import FMU3Slave
    md = read_model_description(fmu3)
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = extract(fmu3)
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="early")
    fmu.instantiate(earlyReturnAllowed=early_return)
    fmu.enterInitializationMode(startTime=0.0, stopTime=60.0)
    fmu.exitInitializationMode()
    reals = [vrs[n] for n in ("M12", "M13", "v20", "w1", "x", "W_slip_2", "E_motor")]
    times, rows, t = [], [], 0.0
    for k in range(1, 61):
        while True:
            event, terminate, early, last = fmu.doStep(t, k - t)
            assert not terminate and not event
            t = last
            if not early:
                assert t == k
                break
            assert early_return and t < k
            times.append(t)
        rows.append(fmu.getFloat64(reals) + fmu.getInt32([vrs["slips_2"], vrs["mode_2"]]))
    fmu.terminate()
    fmu.freeInstance()
    return times, rows


def test_early_return_at_every_slip_onset_and_re_stick(fmu3):
    case = fs.load_case("paper_rigid")
    reference = _reference_event_times(case)
    times, rows = _stepped(fmu3, early_return=True)
    assert len(times) == len(reference) >= 7, (times, reference)
    for t, r in zip(times, reference):
        assert abs(t - r) < 1e-6, f"early return at {t}, reference event at {r}"
    _, whole = _stepped(fmu3, early_return=False)
    assert rows == whole, "the results after the early returns differ from the uninterrupted run"


def test_simulate_with_event_mode_and_early_return(fmu3):
    from fmpy import simulate_fmu
    case = fs.load_case("paper_rigid")
    r = simulate_fmu(fmu3, stop_time=60.0, output_interval=1.0, use_event_mode=True,
                     early_return_allowed=True, output=["M12", "slips_2", "mode_2"])
    t = np.asarray(r["time"])
    for e in _reference_event_times(case):
        assert np.min(np.abs(t - e)) < 1e-6, f"no row at the reference event {e}"
    assert r["slips_2"][-1] == 3
