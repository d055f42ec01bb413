#!/usr/bin/env python3
"""Plot reference traces (and optionally an FMU result in the same layout) for inspection.

Usage:  .venv/bin/python validation/plot_traces.py [--out DIR] [--fmu-dir DIR] [case ...]

Reads validation/traces/<case>_ref.csv (its lean rows, joined by straight lines: the linear
interpolation the tests use); with --fmu-dir also <case>_out.csv from that folder (e.g. an
fmpy result) and draws it dashed over the reference.  Writes <case>.png to --out
(default validation/traces/plots, which git ignores).
"""

import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def read_csv(path):
    with open(path) as f:
        header = [h.strip().strip('"') for h in f.readline().split(",")]
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {h: data[:, j] for j, h in enumerate(header)}


def plot_case(name, ref, other, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = ref["time"]
    panels = [
        ("branch moments [kN m]", [("M12", 1e-3), ("M13", 1e-3)]),
        ("slip velocity [m/s]", [("v20", 1), ("v30", 1)]),
        ("speeds [rad/s], v [m/s]", [("w1", 1), ("w2", 1), ("w3", 1), ("v", 1)]),
        ("rail forces [kN]", [("F2", 1e-3), ("F3", 1e-3)]),
        ("modes / at rest", [("mode_2", 1), ("mode_3", 1), ("at_rest", 1)]),
    ]
    fig, axes = plt.subplots(len(panels), 1, figsize=(11, 12), sharex=True)
    for ax, (title, series) in zip(axes, panels):
        for col, scale in series:
            line, = ax.plot(t, ref[col] * scale, lw=0.9, label=col)
            if other is not None and col in other:
                ax.plot(other["time"], other[col] * scale, "--", lw=0.9,
                        color=line.get_color(), label=col + " (FMU)")
        ax.set_ylabel(title)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", fontsize=7, ncol=4)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(name)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(HERE, "traces", "plots"))
    ap.add_argument("--fmu-dir", default=None)
    ap.add_argument("cases", nargs="*")
    args = ap.parse_args()
    sys.path.insert(0, HERE)
    from cases import CASES
    names = args.cases or list(CASES)
    os.makedirs(args.out, exist_ok=True)
    for name in names:
        ref = read_csv(os.path.join(HERE, "traces", name + "_ref.csv"))
        other = None
        if args.fmu_dir:
            p = os.path.join(args.fmu_dir, name + "_out.csv")
            if os.path.exists(p):
                other = read_csv(p)
        out = os.path.join(args.out, name + ".png")
        plot_case(name, ref, other, out)
        print(out)


if __name__ == "__main__":
    main()
