#!/usr/bin/env python3
"""Regenerate the reference traces in validation/traces/ from the Python reference model.

Usage (from the repository root):  .venv/bin/python validation/make_traces.py [case ...]

Per case, in the FMI cross-check layout:
    <case>_ref.csv     reference outputs ("time", then the output names) on a lean subset of
                       the 1 ms grid: linear interpolation between its rows gives every 1 ms
                       sample within TRACE_TOL of the column's peak (see select_rows)
    <case>_ref.opt     StartTime, StopTime, StepSize, RelTol
    <case>_in.csv      inputs (only for cases with inputs; a step = two rows, same time)
    <case>_params.json parameter values by FMU variable name
    <case>_events.csv  mode changes: time, wheel, kind, old, new
and summary.json with the figures of every case.
"""

from __future__ import annotations

import json
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from cases import CASES  # noqa: E402
from reference.model import INPUT_NAMES, OUTPUT_NAMES, simulate  # noqa: E402

TRACES = os.path.join(HERE, "traces")
INT_COLUMNS = {"mode_2", "mode_3", "at_rest", "slips_2", "slips_3"}

# The lean trace (see the validation README, "Reference traces: the lean form").
GRID = 1e-3          # s: the reference is sampled on this grid (= StepSize of _ref.opt)
TRACE_TOL = 1e-5     # of max |column|: interpolation error allowed at any 1 ms sample
MAX_GAP = 0.1        # s: at most this far between two rows
DIGITS = 9           # significant digits of the real columns
MAX_TRACE_BYTES = 1_000_000     # per _ref.csv: a guard against a trace that stops being lean


def _fmt(x, prec):
    s = "%.*g" % (prec, x)
    return "0" if s == "-0" else s


def select_rows(y, tol, max_len):
    """Indices of the rows of y (n samples x m columns, uniform grid) to keep: the first, the
    last, and in between as few as a greedy pass finds such that linear interpolation between
    consecutive kept rows reproduces every row in between within tol (per column; 0 = exactly)
    and kept rows are at most max_len samples apart.

    From each kept row i the next one is the farthest j found by doubling and then bisecting
    j - i; every accepted span is checked in full, so the bound holds whatever the signal."""
    n = y.shape[0]

    def fits(i, j):
        if j - i <= 1:
            return True
        s = (np.arange(1, j - i) / (j - i))[:, None]
        return bool(np.all(np.abs(y[i] + s * (y[j] - y[i]) - y[i + 1:j]) <= tol))

    keep, i = [0], 0
    while i < n - 1:
        good, bad = 1, 2
        while bad <= max_len and i + bad < n and fits(i, i + bad):
            good, bad = bad, 2 * bad
        bad = min(bad, max_len + 1, n - i)
        while bad - good > 1:
            mid = (good + bad) // 2
            if fits(i, i + mid):
                good = mid
            else:
                bad = mid
        i += good
        keep.append(i)
    return np.array(keep)


def column_tolerances(names, table):
    """Absolute interpolation tolerance per column: TRACE_TOL of its peak, 0 for integers."""
    peak = np.max(np.abs(table), axis=0)
    return np.array([0.0 if n in INT_COLUMNS else TRACE_TOL * p for n, p in zip(names, peak)])


def write_ref(path, t, out):
    """The lean reference trace; returns what summary.json records about it."""
    cols = ["time"] + OUTPUT_NAMES
    text = [[_fmt(x, 12) for x in t]]
    for n in OUTPUT_NAMES:
        if n in INT_COLUMNS:
            text.append(["%d" % int(round(x)) for x in out[n]])
        else:
            text.append([_fmt(x, DIGITS) for x in out[n]])
    # select on the values as written, so the bound holds for the file itself
    written = np.array([[float(x) for x in col] for col in text[1:]]).T
    tol = column_tolerances(OUTPUT_NAMES, written)
    rows = select_rows(written, tol, int(round(MAX_GAP / GRID)))
    with open(path, "w") as f:
        f.write(",".join('"%s"' % c for c in cols) + "\n")
        for j in rows:
            f.write(",".join(col[j] for col in text) + "\n")
    return verify_ref(path, t, out)


def verify_ref(path, t, out):
    """Read the trace back as the tests do (fmpy.util.read_csv, fmu_support.on_grid) and check
    it against the full-precision 1 ms samples; returns its figures for summary.json."""
    from fmpy.util import read_csv
    from fmu_support import on_grid
    trace = read_csv(path)
    full = on_grid(trace, 0.0, float(t[-1]), GRID)
    if not np.array_equal(full["time"], t):
        raise AssertionError("%s: the 1 ms grid of the reader differs from the reference's" % path)
    worst = 0.0
    for n in OUTPUT_NAMES:
        peak = float(np.max(np.abs(out[n])))
        err = float(np.max(np.abs(full[n] - out[n])))
        # interpolation (TRACE_TOL) plus rounding to DIGITS digits
        limit = 0.0 if n in INT_COLUMNS else (TRACE_TOL + 10.0 ** (1 - DIGITS)) * peak
        if err > limit:
            raise AssertionError("%s: %s off by %.3g on the 1 ms grid (limit %.3g)"
                                 % (path, n, err, limit))
        if peak > 0:
            worst = max(worst, err / peak)
    size = os.path.getsize(path)
    if size > MAX_TRACE_BYTES:
        raise AssertionError("%s: %d bytes, more than %d: not lean any more (raise TRACE_TOL or "
                             "MAX_GAP, or shorten the case)" % (path, size, MAX_TRACE_BYTES))
    return {"rows": int(trace.size), "bytes": size, "grid": GRID, "tolerance_rel": TRACE_TOL,
            "max_gap": MAX_GAP, "digits": DIGITS, "max_error_rel": worst}


def write_inputs(path, inputs, t_end):
    sigs = inputs.signals()
    times = sorted({0.0, t_end} | {b for b in inputs.breakpoints() if 0.0 < b < t_end})
    rows = []
    for tb in times:
        left = [s.left(tb) for s in sigs]
        right = [s.right(tb) for s in sigs]
        if tb == 0.0:
            rows.append((tb, right))
        elif tb == t_end:
            rows.append((tb, left))
        elif left != right:
            rows.append((tb, left))
            rows.append((tb, right))
        else:
            rows.append((tb, left))
    with open(path, "w") as f:
        f.write("time," + ",".join(INPUT_NAMES) + "\n")
        for tb, vals in rows:
            f.write(",".join([_fmt(tb, 12)] + [_fmt(v, 12) for v in vals]) + "\n")


def write_case(name, case, result):
    base = os.path.join(TRACES, name)
    trace = write_ref(base + "_ref.csv", result.t, result.out)
    with open(base + "_ref.opt", "w") as f:
        f.write("StartTime, 0.0\nStopTime, %s\nStepSize, %s\nRelTol, 1e-8\n"
                % (repr(float(case["t_end"])), repr(GRID)))
    if case["inputs"] is not None:
        write_inputs(base + "_in.csv", case["inputs"], case["t_end"])
    elif os.path.exists(base + "_in.csv"):
        os.remove(base + "_in.csv")
    with open(base + "_params.json", "w") as f:
        json.dump(result.params.to_fmu(), f, indent=2)
        f.write("\n")
    with open(base + "_events.csv", "w") as f:
        f.write("time,wheel,kind,old,new\n")
        for (te, wheel, kind, old, new) in result.events:
            f.write("%s,%d,%s,%d,%d\n" % (_fmt(te, 15), wheel, kind, old, new))
    return trace


def main(argv):
    names = argv or list(CASES)
    unknown = [n for n in names if n not in CASES]
    if unknown:
        raise SystemExit("unknown case(s): %s (known: %s)" % (unknown, ", ".join(CASES)))
    os.makedirs(TRACES, exist_ok=True)
    summary_path = os.path.join(TRACES, "summary.json")
    summary = {}
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            summary = json.load(f)
    t_all = time.time()
    for name in names:
        case = CASES[name]
        t0 = time.time()
        res = simulate(case["params"], case["inputs"], t_end=case["t_end"], dt_out=GRID)
        t_sim = time.time() - t0
        trace = write_case(name, case, res)
        s = res.summary()
        s["description"] = case["description"]
        s["trace"] = trace
        summary[name] = s
        first = ("%.6f s, wheel %d (%s)" % (s["first_slip_time"], s["first_slip_wheel"],
                                            "skid" if s["first_slip_direction"] > 0 else "spin")
                 if s["first_slip_time"] is not None else "none")
        print("%-22s %5.1f s  first slip %-28s slips %d/%d  peaks %.1f/%.1f N m  "
              "v_end %.6f m/s  E_motor %.2f J  energy residual %.1e  trace %d rows, %d bytes"
              % (name, t_sim, first, s["slips_2"], s["slips_3"], s["M12_peak"], s["M13_peak"],
                 s["final_v"], s["E_motor"], s["energy_residual_rel"], trace["rows"],
                 trace["bytes"]))
        if s["settle"]["inconsistent"]:
            print("   WARNING: %d event(s) without a consistent mode" % s["settle"]["inconsistent"])
    with open(summary_path, "w") as f:
        json.dump({k: summary[k] for k in CASES if k in summary}, f, indent=2)
        f.write("\n")
    print("total %.1f s" % (time.time() - t_all))


if __name__ == "__main__":
    main(sys.argv[1:])
