#!/usr/bin/env python3
"""Figures from fmpy runs of the RailDrive FMU.

Usage (from the repository root, with the FMU built):
    .venv/bin/python validation/figures.py [--fmu PATH] [--out DIR] [figure3] [case ...]

Without names it draws everything:
- figures/figure3.png: the paper's Figure 3 (Omarov et al., MJSS 5(23), 2014) from the FMU:
  the paper case 0..60 s, M12 and M13 of the rigid axle (the paper's items 1 and 2), the
  contact-point velocity v20 of wheel 2, and M12 with the differential (item 3);
- figures/<case>.png: every validation case, the FMU drawn over its reference trace, with the
  deviation of the branch moments.

The FMU is --fmu, else $RAILDRIVE_FMU, else target/fmu/RailDrive.fmu. fmu-build embeds
figures/figure3.png into the FMU's documentation/index.html when it exists.
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import fmu_support as fs  # noqa: E402

FIGURES = os.path.join(HERE, "figures")
DPI = 100
KN = 1e-3


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _col(result, name):
    return np.asarray(result[name], dtype=float)


def render_figure3(rigid, differential, path, params=None):
    """rigid, differential: fmpy results of the paper case with mechanism 1 and 2."""
    plt = _plt()
    from matplotlib.ticker import MaxNLocator
    p = params or {}
    r2, r3 = p.get("r2", 0.4989), p.get("r3", 0.5011)
    f0, P = 0.25, 412000.0
    t = _col(rigid, "time")
    fig, axes = plt.subplots(3, 1, figsize=(9, 8.2), sharex=True,
                             gridspec_kw=dict(height_ratios=[2.2, 1.1, 1.4]))

    ax = axes[0]
    ax.plot(t, _col(rigid, "M12") * KN, color="C0", lw=1.0, label=r"$M_{12}^R$ (1), left branch")
    ax.plot(t, _col(rigid, "M13") * KN, color="C3", lw=1.0, label=r"$M_{13}^R$ (2), right branch")
    for lim, c, lab in ((f0 * P * r2, "C0", r"$\pm f_0 P_2 r_2$"),
                        (f0 * P * r3, "C3", r"$\pm f_0 P_3 r_3$")):
        for s in (1, -1):
            ax.axhline(s * lim * KN, color=c, lw=0.6, ls=":", label=lab if s > 0 else None)
    ax.set_ylabel("branch moment [kN m]")
    ax.set_ylim(-62, 72)
    ax.set_title("rigid axle (statically indeterminate): wind-up, slip of wheel 2, again",
                 fontsize=10, loc="left")
    ax.legend(loc="upper center", fontsize=8, ncol=4, framealpha=0.9)
    ax.grid(alpha=0.3)

    ax = axes[1]
    ax.plot(t, _col(rigid, "v20"), color="C2", lw=1.0, label=r"$v_{20}$, wheel 2")
    ax.set_ylabel(r"$v_{20}$ [m/s]")
    ax.set_title("rigid axle: velocity of the contact point of wheel 2 relative to its rail "
                 "(> 0: skids)", fontsize=10, loc="left")
    ax.grid(alpha=0.3)
    # zoom on the first slip
    v20 = _col(rigid, "v20")
    slipping = np.flatnonzero(np.abs(v20) > 1e-6)
    if slipping.size:
        t_s = t[slipping[0]]
        k = (t >= t_s - 0.03) & (t <= t_s + 0.12)
        ins = ax.inset_axes([0.08, 0.32, 0.3, 0.6])
        ins.plot(t[k], v20[k], color="C2", lw=1.0)
        ins.set_xlim(t_s - 0.03, t_s + 0.12)
        ins.xaxis.set_major_locator(MaxNLocator(5))
        ins.tick_params(labelsize=7)
        ins.set_xlabel("time [s], the first slip (m/s as the main axis)", fontsize=7, labelpad=1)
        ins.grid(alpha=0.3)

    ax = axes[2]
    td = _col(differential, "time")
    m12d = _col(differential, "M12") * KN
    ax.plot(td, m12d, color="C4", lw=1.0, label=r"$M_{12}^{det}$ (3)")
    j = int(np.argmax(np.abs(m12d)))
    ax.annotate("%.2f kN m at %.2f s" % (m12d[j], td[j]), xy=(td[j], m12d[j]),
                xytext=(3.0, 0.8 * m12d[j]), fontsize=8, arrowprops=dict(arrowstyle="->", lw=0.6))
    kP = 0.0012 * P * KN
    ax.axhline(kP, color="0.4", lw=0.6, ls=":")
    ax.text(59, kP, r"$kP$ = %.3f kN m" % kP, ha="right", va="bottom", fontsize=8, color="0.3")
    ax.set_ylabel(r"$M_{12}$ [kN m]")
    ax.set_xlabel("time [s]")
    ax.set_title("ideal differential (statically determinate): start-up peak, then "
                 r"$M_{12} = M_{13} = kP$, no self-oscillation", fontsize=10, loc="left")
    ax.grid(alpha=0.3)
    ins = ax.inset_axes([0.42, 0.35, 0.3, 0.55])
    k = td <= 0.3
    ins.plot(td[k], m12d[k], color="C4", lw=1.0)
    ins.set_xlim(0, 0.3)
    ins.tick_params(labelsize=7)
    ins.set_xlabel("time [s]", fontsize=7, labelpad=1)
    ins.set_ylabel("kN m", fontsize=7, labelpad=1)
    ins.grid(alpha=0.3)
    axes[0].set_xlim(t[0], t[-1])

    fig.suptitle("RailDrive FMU: the paper case (Omarov et al. 2014, Figure 3), "
                 "fmpy co-simulation, 1 ms steps", fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def render_case(case: fs.Case, result, path):
    """The FMU (thin, dark) over the reference trace (wide, light) of one validation case; the
    deviation on the FMU's grid, against the trace interpolated there (fs.Case.ref)."""
    plt = _plt()
    trace, ref = case.trace, case.ref
    t, tr = _col(result, "time"), _col(trace, "time")
    panels = [
        ("branch moments [kN m]", [("M12", KN, "C0"), ("M13", KN, "C3")]),
        ("slip velocity [m/s]", [("v20", 1, "C0"), ("v30", 1, "C3")]),
        ("rail forces [kN]", [("F2", KN, "C0"), ("F3", KN, "C3")]),
        ("speeds [rad/s], v [m/s]", [("w1", 1, "C1"), ("w2", 1, "C0"), ("w3", 1, "C3"),
                                      ("v", 1, "k")]),
        ("contact modes, at rest", [("mode_2", 1, "C0"), ("mode_3", 1, "C3"),
                                     ("at_rest", 1, "0.5")]),
    ]
    fig, axes = plt.subplots(len(panels) + 1, 1, figsize=(10, 11), sharex=True)
    for ax, (label, series) in zip(axes, panels):
        for name, scale, color in series:
            ax.plot(tr, _col(trace, name) * scale, color=color, lw=3.0, alpha=0.3)
            ax.plot(t, _col(result, name) * scale, color=color, lw=0.8, label=name)
        ax.set_ylabel(label, fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=7, ncol=4)
    axes[0].plot([], [], color="0.5", lw=3.0, alpha=0.3, label="reference")
    axes[0].plot([], [], color="0.2", lw=0.8, label="FMU")
    axes[0].legend(loc="upper right", fontsize=7, ncol=4)
    ax = axes[-1]
    if t.shape == ref.shape:
        for name, color in (("M12", "C0"), ("M13", "C3")):
            peak = np.max(np.abs(_col(ref, name)))
            ax.plot(t, 100 * (_col(result, name) - _col(ref, name)) / peak, color=color, lw=0.8,
                    label=name)
        for s in (1, -1):
            ax.axhline(s * 100 * fs.MOMENT_TOL, color="k", lw=0.6, ls=":")
        ax.legend(loc="upper right", fontsize=7, ncol=2)
    ax.set_ylabel("FMU - reference\n[% of peak]", fontsize=9)
    ax.set_xlabel("time [s]")
    ax.grid(alpha=0.3)
    for e in case.contact_events:
        for a in axes:
            a.axvline(e.time, color="0.6", lw=0.5, ls="--")
    axes[0].set_xlim(tr[0], tr[-1])
    fig.suptitle("%s: FMU (fmpy, 1 ms steps) over the reference trace; dashed: reference contact "
                 "events" % case.name, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", default=None)
    ap.add_argument("--out", default=FIGURES)
    ap.add_argument("names", nargs="*", help="figure3 and/or case names (default: all)")
    args = ap.parse_args(argv)
    if args.fmu:
        os.environ["RAILDRIVE_FMU"] = args.fmu
    fmu = fs.fmu_path()
    names = args.names or ["figure3"] + fs.case_names()
    os.makedirs(args.out, exist_ok=True)
    runs = {}

    def result(name):
        if name not in runs:
            runs[name] = fs.simulate(fs.load_case(name), fmu, debug_logging=False).result
        return runs[name]

    for name in names:
        path = os.path.join(args.out, name + ".png")
        if name == "figure3":
            render_figure3(result("paper_rigid"), result("paper_differential"), path,
                           fs.load_case("paper_rigid").params)
        else:
            render_case(fs.load_case(name), result(name), path)
        print(path)


if __name__ == "__main__":
    main()
