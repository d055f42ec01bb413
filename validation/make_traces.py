#!/usr/bin/env python3
"""Regenerate the reference traces in validation/traces/ from the Python reference model.

Usage (from the repository root):  .venv/bin/python validation/make_traces.py [case ...]

Per case, in the FMI cross-check layout:
    <case>_ref.csv     reference outputs on a 1 ms grid ("time", then the output names)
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
MAX_BYTES = 8_000_000


def _fmt(x, prec):
    s = "%.*g" % (prec, x)
    return "0" if s == "-0" else s


def write_ref(path, t, out, prec):
    cols = ["time"] + OUTPUT_NAMES
    data = [t] + [out[n] for n in OUTPUT_NAMES]
    ints = [False] + [n in INT_COLUMNS for n in OUTPUT_NAMES]
    with open(path, "w") as f:
        f.write(",".join('"%s"' % c for c in cols) + "\n")
        for j in range(t.size):
            row = []
            for col, isint in zip(data, ints):
                x = col[j]
                row.append("%d" % int(round(x)) if isint else _fmt(x, prec))
            row[0] = _fmt(t[j], 12)
            f.write(",".join(row) + "\n")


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
    for prec in (9, 7):
        write_ref(base + "_ref.csv", result.t, result.out, prec)
        if os.path.getsize(base + "_ref.csv") <= MAX_BYTES:
            break
    with open(base + "_ref.opt", "w") as f:
        f.write("StartTime, 0.0\nStopTime, %s\nStepSize, 0.001\nRelTol, 1e-8\n"
                % repr(float(case["t_end"])))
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
    return prec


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
        res = simulate(case["params"], case["inputs"], t_end=case["t_end"])
        t_sim = time.time() - t0
        prec = write_case(name, case, res)
        s = res.summary()
        s["description"] = case["description"]
        s["csv_precision_digits"] = prec
        summary[name] = s
        first = ("%.6f s, wheel %d (%s)" % (s["first_slip_time"], s["first_slip_wheel"],
                                            "skid" if s["first_slip_direction"] > 0 else "spin")
                 if s["first_slip_time"] is not None else "none")
        print("%-22s %5.1f s  first slip %-28s slips %d/%d  peaks %.1f/%.1f N m  "
              "v_end %.6f m/s  E_motor %.2f J  energy residual %.1e"
              % (name, t_sim, first, s["slips_2"], s["slips_3"], s["M12_peak"], s["M13_peak"],
                 s["final_v"], s["E_motor"], s["energy_residual_rel"]))
        if s["settle"]["inconsistent"]:
            print("   WARNING: %d event(s) without a consistent mode" % s["settle"]["inconsistent"])
    with open(summary_path, "w") as f:
        json.dump({k: summary[k] for k in CASES if k in summary}, f, indent=2)
        f.write("\n")
    print("total %.1f s" % (time.time() - t_all))


if __name__ == "__main__":
    main(sys.argv[1:])
