"""The RailDrive FMU in libcosim (Open Simulation Platform, PyPI `libcosimpy`): an importer
that reads less of the model description than fmpy.

libcosim (through the FMI Library) does not support FMI 2.0 Enumeration variables: it logs
"FMI 2.0 Enumeration variable type not supported, variable with name mechanism will be ignored"
and leaves `mechanism` out of the slave's variables, so without more its users cannot choose the
differential (an Integer initial value for value reference 0 is refused: "Variable with value
reference 0 and type integer not found in model description"). The FMU keeps the Enumeration
for the tools that show its item names, and offers the same choice as a plain Integer parameter,
MECHANISM_CODE (1 rigid_axle, 2 differential), which libcosim lists and sets.

Run:  .venv/bin/python -m pytest validation/test_libcosim.py -q   (RAILDRIVE_FMU as in
test_fmu.py). libcosim runs in a child process (libcosim_run.py), so its native log is captured.

- libcosim ignores no variable but the Enumeration `mechanism` (that warning cannot go while
  the Enumeration stays), and lists MECHANISM_CODE as an Integer parameter;
- both mechanisms, selected through MECHANISM_CODE, 1 ms steps over the DefaultExperiment's
  60 s: the rigid axle slips (slips_2 >= 1) with a peak |M12| near 51 kN.m, the differential
  never slips and its peak |M12| stays below 6 kN.m;
- libcosim's results equal, bit for bit, fmpy's (FMU2Slave, the mechanism chosen through the
  Enumeration, as a tool that shows names does) making the same FMI calls on the same grid; and
  fmpy's simulate_fmu at 1 ms to 1e-8 of each signal's maximum, counters and modes equal
  (simulate_fmu's communication points are k*0.001, libcosim's k*1e6 ns / 1e9: they differ in
  the last bit from k = 9 on, and the FMU's solution depends on them in the last bits);
- MECHANISM_CODE is no alias (shared value reference) of another settable variable: FMI 2.0
  section 2.2.7 forbids aliases between variables that can both be set with fmi2SetXXX;
- the model description carries the crate's version (`version`, the FMU Compliance Checker's
  "Model version").
"""

import functools
import os
import re
import subprocess
import sys
import tempfile
import tomllib

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import fmu_support as fs  # noqa: E402

MECHANISM_CODE = "mechanism_code"      # the libcosim-visible Integer parameter
MECHANISMS = {1: "rigid_axle", 2: "differential"}
STEP = 1e-3                            # s, the DefaultExperiment's stepSize
STOP = 60.0                            # s, the DefaultExperiment's stopTime (about 1 s a run)
N_STEPS = int(round(STOP / STEP))
REAL_OUT = ("M12", "M13", "w1", "w2", "v", "F2", "E_motor", "W_slip_2")
INT_OUT = ("slips_2", "slips_3", "mode_2", "mode_3")
RIGID_PEAK, RIGID_PEAK_TOL = 51e3, 2.5e3   # N.m: the paper case's wind-up peak (50.89 kN.m)
DIFFERENTIAL_PEAK_MAX = 6e3                # N.m (4.93 kN.m)

pytestmark = pytest.mark.filterwarnings(
    "ignore:Please import .* from the `scipy.ndimage` namespace:DeprecationWarning")


fmu = fs.fmu_or_fail


class LibcosimRun:
    def __init__(self, proc, data):
        self.returncode = proc.returncode
        self.log = proc.stdout          # libcosim's native log goes to stdout
        self.stderr = proc.stderr
        self.data = data

    @property
    def ignored(self):
        """Names of the variables libcosim said it ignores."""
        return re.findall(r"variable with name (\S+) will be ignored", self.log)

    @property
    def variables(self):
        """{name: (reference, type, causality, variability)} as libcosim lists them."""
        if self.data is None:
            return {}
        out = {}
        for row in self.data["variables"]:
            name, ref, typ, causality, variability = str(row).split("|")
            out[name] = (int(ref), typ, causality, variability)
        return out


@functools.lru_cache(maxsize=None)
def libcosim(mechanism=None):
    """One libcosim run of the FMU (child process); mechanism None: nothing set."""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run.npz")
        cmd = [sys.executable, os.path.join(HERE, "libcosim_run.py"), fmu(), out,
               "--steps", str(N_STEPS), "--step-ns", str(int(round(STEP * 1e9))),
               "--observe", ",".join(REAL_OUT + INT_OUT)]
        if mechanism is not None:
            cmd += ["--set", "%s=%d" % (MECHANISM_CODE, mechanism)]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        if "No module named 'libcosimpy'" in proc.stderr:
            pytest.fail("libcosimpy is not installed in %s: pip install -r "
                        "validation/requirements.txt" % sys.executable, pytrace=False)
        data = None
        if proc.returncode == 0:
            with np.load(out) as z:
                data = {k: z[k] for k in z.files}
        return LibcosimRun(proc, data)


def selected(mechanism):
    """A completed libcosim run with the mechanism chosen through MECHANISM_CODE; fails with
    what is missing when libcosim cannot choose it."""
    r = libcosim(mechanism)
    if r.returncode == 3 and "lists no variable %r" % MECHANISM_CODE in r.stderr:
        pytest.fail(
            "libcosim cannot select the mechanism %d (%s): the model description has no "
            "libcosim-visible Integer parameter %r (libcosim ignores the Enumeration %s: %s). "
            "Add the Integer parameter %r (1 rigid_axle, 2 differential) beside the Enumeration."
            % (mechanism, MECHANISMS[mechanism], MECHANISM_CODE, r.ignored or "-",
               "; ".join(line.split("] ")[-1] for line in r.log.splitlines()
                         if "will be ignored" in line) or "no warning logged", MECHANISM_CODE),
            pytrace=False)
    assert r.returncode == 0, "libcosim run of %s (%s = %d) exited %d:\n%s\n%s" % (
        fmu(), MECHANISM_CODE, mechanism, r.returncode, r.stderr[-3000:], r.log[-2000:])
    return r


@functools.lru_cache(maxsize=None)
def fmpy_run(mechanism):
    """fmpy.simulate_fmu with the mechanism chosen through the Enumeration `mechanism`."""
    from fmpy import simulate_fmu
    return simulate_fmu(fmu(), fmi_type="CoSimulation", start_time=0.0, stop_time=STOP,
                        output_interval=STEP, start_values={"mechanism": mechanism},
                        output=list(REAL_OUT + INT_OUT))


def libcosim_grid(k):
    """libcosim's communication points: integer nanoseconds, as double k*1e6 ns / 1e9 (the
    correctly rounded k/1000 s); its step sizes are differences of these. fmpy's simulate_fmu
    uses k*0.001, which differs in the last bit at 8278 of the 60,001 points (first k = 9)."""
    return (np.asarray(k, dtype=np.int64) * int(round(STEP * 1e9))) / 1e9


@functools.lru_cache(maxsize=None)
def fmpy_replay(mechanism):
    """fmpy's FMU2Slave making libcosim's FMI calls: the Enumeration `mechanism` set, then
    fmi2SetupExperiment without tolerance and stop time (libcosim defines neither), fmi2DoStep
    from t_k to t_k+1 on libcosim's grid. Rows: the outputs after steps 1..N."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    md = read_model_description(fmu())
    vars_ = {v.name: v for v in md.modelVariables}
    unzipdir = extract(fmu())
    try:
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="replay")
        s.instantiate(loggingOn=False)
        s.setupExperiment(tolerance=None, startTime=0.0, stopTime=None)
        s.setInteger([vars_["mechanism"].valueReference], [mechanism])
        s.enterInitializationMode()
        s.exitInitializationMode()
        real = [vars_[n].valueReference for n in REAL_OUT]
        ints = [vars_[n].valueReference for n in INT_OUT]
        t = libcosim_grid(np.arange(N_STEPS + 1))
        rows = np.empty((N_STEPS, len(real) + len(ints)))
        for k in range(N_STEPS):
            s.doStep(currentCommunicationPoint=float(t[k]),
                     communicationStepSize=float(t[k + 1] - t[k]))
            rows[k, :len(real)] = s.getReal(real)
            rows[k, len(real):] = s.getInteger(ints)
        s.terminate()
        s.freeInstance()
    finally:
        import shutil
        shutil.rmtree(unzipdir, ignore_errors=True)
    return t[1:], rows


# --------------------------------------------------------------------------------------------


def test_libcosim_sees_a_mechanism_parameter():
    r = libcosim()
    assert r.returncode == 0, "libcosim run of %s exited %d:\n%s" % (fmu(), r.returncode,
                                                                    r.stderr[-3000:])
    others = [n for n in r.ignored if n != "mechanism"]
    assert not others, "libcosim ignores variables besides the Enumeration mechanism: %s\n%s" % (
        others, r.log)
    v = r.variables.get(MECHANISM_CODE)
    assert v is not None, (
        "libcosim lists no %r: it ignores the Enumeration `mechanism` (%s) and sees no other "
        "variable that selects the mechanism, so its users cannot choose the differential. "
        "libcosim's variables: %s" % (MECHANISM_CODE, "logged" if r.ignored else "not logged",
                                      ", ".join(r.variables)))
    assert v[1:3] == ("INTEGER", "PARAMETER"), \
        "libcosim lists %s as %s %s, not as an Integer parameter" % (MECHANISM_CODE, v[1], v[2])


@pytest.mark.parametrize("mechanism", sorted(MECHANISMS))
def test_libcosim_runs_the_mechanism(mechanism):
    d = selected(mechanism).data
    t = d["time"]
    assert t.size == N_STEPS and abs(t[-1] - STOP) < 1e-9, \
        "libcosim returned %d samples up to t = %r s, not %d up to %g s" % (
            t.size, t[-1] if t.size else None, N_STEPS, STOP)
    peak = float(np.max(np.abs(d["M12"])))
    j = int(np.argmax(np.abs(d["M12"])))
    slips = (int(d["slips_2"][-1]), int(d["slips_3"][-1]))
    what = "libcosim, %s = %d (%s), 1 ms steps, 0..%g s" % (MECHANISM_CODE, mechanism,
                                                           MECHANISMS[mechanism], STOP)
    if MECHANISMS[mechanism] == "rigid_axle":
        assert slips[0] >= 1, "%s: wheel 2 never slips (slips_2 = %d); the rigid axle's first " \
            "slip is at 25.34 s" % (what, slips[0])
        assert abs(peak - RIGID_PEAK) <= RIGID_PEAK_TOL, \
            "%s: peak |M12| %.1f N.m at t = %.3f s, expected %.0f +- %.0f N.m" % (
                what, peak, t[j], RIGID_PEAK, RIGID_PEAK_TOL)
    else:
        assert slips == (0, 0), "%s: the wheels slip (slips_2, slips_3 = %s); the " \
            "differential never does in the paper case" % (what, slips)
        assert peak < DIFFERENTIAL_PEAK_MAX, \
            "%s: peak |M12| %.1f N.m at t = %.3f s, the differential stays below %.0f N.m " \
            "(the rigid axle's 51 kN.m: was the mechanism set at all?)" % (
                what, peak, t[j], DIFFERENTIAL_PEAK_MAX)


@pytest.mark.parametrize("mechanism", sorted(MECHANISMS))
def test_libcosim_equals_fmpy_bit_for_bit(mechanism):
    """libcosim (mechanism_code) against fmpy's FMU2Slave (the Enumeration) making the same
    FMI calls on the same grid: every sample bit for bit."""
    d = selected(mechanism).data
    t, ref = fmpy_replay(mechanism)
    assert np.array_equal(d["time"], t), "libcosim's grid is not k*1e6 ns / 1e9 (%d samples)" \
        % d["time"].size
    names = list(REAL_OUT + INT_OUT)
    a = np.column_stack([np.asarray(d[n], float) for n in names])
    msg = fs.first_difference(
        "%s %d (%s)" % (MECHANISM_CODE, mechanism, MECHANISMS[mechanism]),
        "libcosim (%s) vs fmpy FMU2Slave (mechanism = %d), same FMI calls and grid"
        % (MECHANISM_CODE, mechanism), t, a, ref, names)
    assert msg is None, msg


@pytest.mark.parametrize("mechanism", sorted(MECHANISMS))
def test_libcosim_agrees_with_fmpy_simulate_fmu(mechanism):
    """Against fmpy.simulate_fmu at 1 ms: its communication points are k*0.001 (not libcosim's
    k/1000, see libcosim_grid) and it passes the DefaultExperiment tolerance, so the Real
    outputs differ in the last bits (measured: 3.4e-10 of the signal's maximum for the rigid
    axle, 2e-16 for the differential, over 60 s); the counters and modes are equal."""
    d = selected(mechanism).data
    ref = fmpy_run(mechanism)
    k_lc = np.rint(d["time"] / STEP).astype(np.int64)
    k_fp = np.rint(np.asarray(ref["time"], float) / STEP).astype(np.int64)
    assert k_fp.size == N_STEPS + 1 and np.array_equal(k_fp[1:], k_lc), \
        "fmpy's grid (%d rows) and libcosim's (%d samples) are not the same 1 ms grid" % (
            k_fp.size, k_lc.size)
    what = "%s = %d (%s): libcosim vs fmpy.simulate_fmu (mechanism = %d)" % (
        MECHANISM_CODE, mechanism, MECHANISMS[mechanism], mechanism)
    problems = []
    for n in INT_OUT:
        a, b = np.asarray(d[n]), np.rint(np.asarray(ref[n], float)[1:]).astype(np.int64)
        if not np.array_equal(a, b):
            j = int(np.flatnonzero(a != b)[0])
            problems.append("%s: %s differs first at t = %.3f s: %d vs %d" % (
                what, n, d["time"][j], a[j], b[j]))
    for n in REAL_OUT:
        a, b = np.asarray(d[n], float), np.asarray(ref[n], float)[1:]
        scale = max(float(np.max(np.abs(b))), 1e-300)
        dev = np.abs(a - b) / scale
        j = int(np.argmax(dev))
        if not dev[j] <= 1e-8:
            problems.append("%s: %s at t = %.3f s: %r vs %r, %.3g of its maximum (limit 1e-8)"
                            % (what, n, d["time"][j], a[j], b[j], dev[j]))
    assert not problems, "\n".join(problems)


def test_mechanism_code_is_no_alias_of_a_settable_variable():
    """FMI 2.0.5 section 2.2.7: variables that can both be set with fmi2SetXXX (here: two
    parameters) must not share a value reference within a base type (Integer/Enumeration is
    one), and at most one variable of an alias set may have a start value. An Integer
    parameter aliasing the Enumeration `mechanism` (valueReference 0) breaks both: the value
    then depends on the order in which an importer writes the two parameters."""
    from fmpy import read_model_description
    md = read_model_description(fmu())
    base = {"Enumeration": "Integer"}
    seen, problems = {}, []
    for v in md.modelVariables:
        settable = v.variability != "constant" and (
            v.causality in ("parameter", "input") or v.initial in ("exact", "approx"))
        key = (base.get(v.type, v.type), v.valueReference)
        if not settable:
            continue
        if key in seen:
            problems.append("%s (%s) and %s (%s) are both settable and share the %s value "
                            "reference %d" % (seen[key].name, seen[key].type, v.name, v.type,
                                              key[0], key[1]))
        else:
            seen[key] = v
    assert not problems, "FMI 2.0 section 2.2.7 forbids aliases between settable variables: " \
        + "; ".join(problems)


def test_model_description_has_the_crate_version():
    from fmpy import read_model_description
    with open(os.path.join(fs.REPO, "Cargo.toml"), "rb") as f:
        crate = tomllib.load(f)["package"]["version"]
    got = read_model_description(fmu()).version
    assert got == crate, (
        "modelDescription.xml of %s has version=%r; it should carry the crate's version %r "
        "(Cargo.toml [package] version; the FMU Compliance Checker prints it as 'Model "
        "version')" % (fmu(), got, crate))
