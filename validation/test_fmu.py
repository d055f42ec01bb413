"""Validation of the built RailDrive FMU with fmpy against the independent reference traces.

Run (with the FMU built):  .venv/bin/python -m pytest validation -q
The FMU is $RAILDRIVE_FMU, else target/fmu/RailDrive.fmu; without it every test here fails
and says how to build it.

Per case in traces/ (fmpy.simulate_fmu, co-simulation, 1 ms output = communication steps,
start/stop/tolerance from <case>_ref.opt, parameters from <case>_params.json, inputs from
<case>_in.csv as piecewise-linear signals with set_input_derivatives=True, see
fmu_support.inputs_for_derivatives):

- fmpy.cross_check.validate_result against <case>_ref.csv (the lean trace itself);
- the sequence of contact-mode changes (mode_2, mode_3) is that of <case>_events.csv and every
  change lies within 2 ms of the reference's;
- M12, M13 within 0.5 % of their peak, except within 5 ms of an event, at every 1 ms point
  (the trace interpolated there: fmu_support.Case.ref); final slips_2, slips_3 equal; final E_motor, W_slip_2, W_slip_3 (and M12_peak, M13_peak) within 0.5 %;
- 50 ms communication steps give the moments of the 1 ms run within 0.2 % of the peak at the
  common points (away from events), and the same peaks, slip counts and energies (0.2 %);
- no FMI call returns anything but OK, and the FMU logs nothing above OK.

Besides: fmpy.validation.validate_fmu, get/set/serialize of the FMU state (bitwise), two
instances in one process, a resource path with a space, bit-identical repeated runs.
"""

import functools
import os
import shutil
import sys
import zipfile

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import fmu_support as fs  # noqa: E402

CASES = fs.case_names()

# fmpy.cross_check imports scipy.ndimage.filters (deprecated namespace); not our concern here
pytestmark = pytest.mark.filterwarnings(
    "ignore:Please import .* from the `scipy.ndimage` namespace:DeprecationWarning")


fmu = fs.fmu_or_fail


@functools.lru_cache(maxsize=None)
def case(name):
    return fs.load_case(name)


@functools.lru_cache(maxsize=None)
def run(name, interval=0.001):
    """The runs shared by several tests (with the FMI calls and the FMU's log recorded)."""
    return fs.simulate(case(name), fmu(), interval=interval)


def report(problems):
    assert not problems, "\n".join(problems)


def table(result):
    """All result columns as one float64 matrix (rows = samples), for bitwise comparisons."""
    names = list(result.dtype.names)
    return names, np.column_stack([np.asarray(result[n], dtype=float) for n in names])


# --------------------------------------------------------------------------------------------


def test_fmu_passes_fmpy_validation():
    from fmpy.validation import validate_fmu
    problems = validate_fmu(fmu())
    assert problems == [], "fmpy.validation.validate_fmu(%s):\n%s" % (fmu(), "\n".join(problems))


def test_all_traces_are_validated():
    # every case of cases.py has committed traces, so none is silently left out here
    from cases import CASES as DEFINED
    assert sorted(DEFINED) == CASES


@pytest.mark.parametrize("name", CASES)
def test_fmpy_cross_check(name):
    problems, _ = fs.check_cross_check(case(name), run(name).result)
    report(problems)


@pytest.mark.parametrize("name", CASES)
def test_contact_events(name):
    problems, _ = fs.check_contact_events(case(name), run(name))
    report(problems)


@pytest.mark.parametrize("name", CASES)
def test_moments_counters_energies(name):
    problems, _ = fs.check_against_reference(case(name), run(name).result)
    report(problems)


@pytest.mark.parametrize("name", CASES)
def test_step_size_independence(name):
    problems, _ = fs.check_step_independence(case(name), run(name).result,
                                             run(name, 0.05).result)
    report(problems)


@pytest.mark.parametrize("name", CASES)
def test_fmi_calls_return_ok(name):
    r = run(name)
    assert r.calls > 1000, "%s: the fmi_call_logger saw only %d calls" % (name, r.calls)
    bad = r.calls_not_ok[:5] + ["FMU log [status %d, %s]: %s" % x for x in r.log_not_ok[:5]]
    assert not bad, "%s: %d FMI calls with a status other than OK, %d log messages above OK; " \
        "first:\n%s" % (name, len(r.calls_not_ok), len(r.log_not_ok), "\n".join(bad))


@pytest.mark.parametrize("name", ["paper_rigid", "liftoff"])
def test_repeated_runs_are_bit_identical(name):
    c = case(name)
    a = fs.simulate(c, fmu(), debug_logging=False).result
    b = fs.simulate(c, fmu(), debug_logging=False).result
    names, ta = table(a)
    _, tb = table(b)
    msg = fs.first_difference(name, "two identical fmpy runs", ta[:, 0], ta, tb, names)
    assert msg is None, msg


# --------------------------------------------------------------------------------------------
# raw FMI through fmpy.fmi2.FMU2Slave


@pytest.fixture(scope="module")
def unzipped(tmp_path_factory):
    from fmpy import extract, read_model_description
    d = str(tmp_path_factory.mktemp("fmu"))
    extract(fmu(), d)
    return d, read_model_description(d)


def run_slaves(slaves, t_stop, h=1e-3, record=True):
    """Step several instances in lockstep (interleaved) to t_stop; the outputs after every
    step, per instance."""
    n = int(round((t_stop - slaves[0].time) / h))
    t0 = [s.time for s in slaves]
    rows = [[] for _ in slaves]
    for k in range(1, n + 1):
        for s, r, t in zip(slaves, rows, t0):
            s.set_inputs(s.time)
            t_next = t + k * h
            s.fmu.doStep(currentCommunicationPoint=s.time, communicationStepSize=t_next - s.time)
            s.time = t_next
            if record:
                r.append(s.outputs())
    times = [np.array([t + k * h for k in range(1, n + 1)]) for t in t0]
    return [(tt, np.array(r)) for tt, r in zip(times, rows)]


def test_fmu_state_get_set_and_serialize(unzipped):
    d, md = unzipped
    c = case("paper_rigid")
    t_save, t_end = 25.3, 25.6           # the first slip of wheel 2 (about 25.34 s) lies inside
    s = fs.Slave(d, md, c, "first")
    try:
        run_slaves([s], t_save, record=False)
        at_save = s.outputs()
        state = s.fmu.getFMUstate()
        (t, a), = run_slaves([s], t_end)
        modes = a[:, s.out_names.index("mode_2")]
        assert np.any(modes != 0), "no slip between %g and %g s: the test would prove little" \
            % (t_save, t_end)
        s.fmu.setFMUstate(state)
        s.time = t_save
        msg = fs.first_difference(c.name, "outputs right after fmi2SetFMUstate", [t_save],
                                  s.outputs()[None, :], at_save[None, :], s.out_names)
        assert msg is None, msg
        (_, b), = run_slaves([s], t_end)
        msg = fs.first_difference(c.name, "continuation after fmi2SetFMUstate vs the first "
                                  "continuation", t, b, a, s.out_names)
        assert msg is None, msg
        blob = s.fmu.serializeFMUstate(state)
        s.fmu.freeFMUstate(state)
    finally:
        s.free()

    s2 = fs.Slave(d, md, c, "second")
    try:
        state2 = s2.fmu.deSerializeFMUstate(blob)
        assert s2.fmu.serializeFMUstate(state2) == blob, \
            "%s: serialize(deserialize(blob)) differs from blob (%d bytes)" % (c.name, len(blob))
        s2.fmu.setFMUstate(state2)
        s2.fmu.freeFMUstate(state2)
        s2.time = t_save
        (_, b2), = run_slaves([s2], t_end)
        msg = fs.first_difference(c.name, "continuation in a second instance from the "
                                  "serialized state vs the original", t, b2, a, s2.out_names)
        assert msg is None, msg
    finally:
        s2.free()


def test_two_instances_do_not_interfere(unzipped):
    d, md = unzipped
    names, t_end = ("paper_rigid", "torque_pulse"), 30.0   # different parameters and inputs
    alone = []
    for i, n in enumerate(names):
        s = fs.Slave(d, md, case(n), "alone%d" % i)
        try:
            alone += run_slaves([s], t_end)
        finally:
            s.free()
    slaves = [fs.Slave(d, md, case(n), "together%d" % i) for i, n in enumerate(names)]
    try:
        together = run_slaves(slaves, t_end)
    finally:
        for s in slaves:
            s.free()
    for n, s, (t, a), (_, b) in zip(names, slaves, alone, together):
        msg = fs.first_difference(n, "two instances stepped interleaved vs one alone", t, b, a,
                                  s.out_names)
        assert msg is None, msg


def test_resource_path_with_a_space(tmp_path):
    c = case("liftoff")
    d = tmp_path / "dir with space" / "Rail Drive"
    d.mkdir(parents=True)
    with zipfile.ZipFile(fmu()) as z:
        z.extractall(d)
    from_dir = fs.simulate(c, str(d))
    assert "%20with%20space" in from_dir.instantiate_call, \
        "the resource location did not contain the space: %s" % from_dir.instantiate_call
    bad = from_dir.calls_not_ok[:3] + ["FMU log: %r" % (x,) for x in from_dir.log_not_ok[:3]]
    assert not bad, "instance from %s:\n%s" % (d, "\n".join(bad))
    names, ta = table(from_dir.result)
    _, tb = table(run(c.name).result)
    msg = fs.first_difference(c.name, "FMU extracted to a path with spaces vs the .fmu file",
                              ta[:, 0], ta, tb, names)
    assert msg is None, msg
    shutil.rmtree(tmp_path / "dir with space")


# --------------------------------------------------------------------------------------------
# the tests' own machinery


def test_failure_messages_name_case_signal_time_and_size():
    c = case("paper_rigid")
    ref = c.ref.copy()
    good, _ = fs.check_against_reference(c, ref)
    assert good == []
    bad = ref.copy()
    j = 12345                                      # t = 12.345 s, far from every event
    bad["M13"][j] += 0.02 * np.max(np.abs(ref["M13"]))
    bad["E_motor"][-1] *= 1.01
    problems, _ = fs.check_against_reference(c, bad)
    text = "\n".join(problems)
    assert len(problems) == 2, text
    assert "paper_rigid" in problems[0] and "M13" in problems[0] and "t = 12.3450 s" in problems[0]
    assert "2.000 % of the peak" in problems[0], text
    assert "E_motor" in problems[1] and "1.000 %" in problems[1] and "t = 60.0000 s" in problems[1]
    # a contact event 3 ms late
    late = ref.copy()
    e = c.contact_events[0]
    i = int(np.ceil(e.time / 1e-3))
    late["mode_2"][i:i + 3] = late["mode_2"][i - 1]
    problems, _ = fs.check_contact_events(c, late)
    assert len(problems) == 1 and "paper_rigid" in problems[0] and "wheel 2" in problems[0] \
        and "ms (limit 2.0 ms)" in problems[0], problems
    # a step-size mismatch
    coarse = ref[::50].copy()
    coarse["M12"][400] += 0.01 * np.max(np.abs(ref["M12"]))        # t = 20 s
    problems, _ = fs.check_step_independence(c, ref, coarse)
    assert len(problems) == 1 and "50 ms steps" in problems[0] and "M12" in problems[0] \
        and "t = 20.0000 s" in problems[0] and "1.000 % of the peak" in problems[0], problems


def test_input_table_for_derivatives():
    inp = case("liftoff").inputs
    out = fs.inputs_for_derivatives(inp)
    # kinks at 5.0 and 5.05 are written twice; the step at 5.06 and the ends stay as they are
    assert list(out["time"]) == [0.0, 5.0, 5.0, 5.05, 5.05, 5.06, 5.06, 15.0]
    assert list(out["P3"]) == [412000.0, 412000.0, 412000.0, 0.0, 0.0, 0.0, 412000.0, 412000.0]
    assert fs.inputs_for_derivatives(None) is None


def test_figures_render(tmp_path):
    import figures
    figures.render_figure3(run("paper_rigid").result, run("paper_differential").result,
                           str(tmp_path / "figure3.png"))
    figures.render_case(case("liftoff"), run("liftoff").result, str(tmp_path / "liftoff.png"))
    for name in ("figure3.png", "liftoff.png"):
        with open(tmp_path / name, "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n", name
