#!/usr/bin/env python3
"""A wheel losing its rail: the RailVehicle figure of the README and the FMU's documentation.

Usage (from the repository root, with the FMU built):
    .venv/bin/python validation/vehicle_figure.py [--fmu PATH] [--out FILE]

Two tracks under the left rail, the same vehicle (the paper's drives with the faster motor of
the reference cases, motor.a = 40 kN m, so that it reaches the dips within a second or two):

- left, `tracks/drop_left.csv`: the rail drops 40 mm within 3 cm and comes back 27 cm later;
  at about 0.75 m/s the front left wheel A2 leaves its rail for a few tenths of a second. The
  frame falls onto it and the touch-down load is several times the static M g / 4, and the
  unsprung frame bounces on its other wheels;
- right, `tracks/dip_left.csv`: a 40 mm dip with 40 cm ramps. The frame follows it slowly
  enough to rock onto its diagonal: A2 and its diagonal partner B3 lift, A3 and B2 carry the
  vehicle, and the touch-downs are far gentler.

Rows: the four wheel loads (the reference's as thin dashed lines, the FMU's solid), the
branch moments of drive group A, and the slip velocity v0 of wheel A2. Lift-offs and
touch-downs of A2 are marked, and the largest load with its ratio to the static load.

The FMU is --fmu, else $RAILVEHICLE_FMU, else target/fmu/RailVehicle.fmu; fmpy runs it in
co-simulation with 1 ms steps. The reference is validation/reference (no code shared).
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from reference.frame import GRAVITY, WHEELS  # noqa: E402
from reference.vehicle import VehicleInputs, VehicleParams, simulate  # noqa: E402
from vehicle_cases import DIP_TRACK, FAST  # noqa: E402

REPO = os.path.dirname(HERE)
DROP_TRACK = os.path.join(HERE, "tracks", "drop_left.csv")
OUT = os.path.join(HERE, "figures", "vehicle_lift_off.png")
PANELS = (
    ("a rail that drops 40 mm and comes back: touch-down shock", DROP_TRACK, 3.0),
    ("a long gentle dip: the frame rocks onto its diagonal", DIP_TRACK, 3.0),
)
OUTPUTS = [f"{j}.{n}" for j in WHEELS for n in ("P", "P_peak", "contact", "v0")] + ["A.M12", "A.M13"]
MN = 1e-6
KN = 1e-3


def fmu_path(given: str | None) -> str:
    path = given or os.environ.get("RAILVEHICLE_FMU") or os.path.join(
        REPO, "target", "fmu", "RailVehicle.fmu")
    if not os.path.isfile(path):
        sys.exit(f"RailVehicle FMU not found at {path}: build it with "
                 "`cargo run --release -p fmu-build` or pass --fmu")
    return path


def run_fmu(path: str, track: str, t_end: float) -> dict:
    from fmpy import simulate_fmu
    params = VehicleParams(track=track, **FAST)
    r = simulate_fmu(path, stop_time=t_end, output_interval=1e-3, step_size=1e-3,
                     start_values=params.to_fmu(), output=OUTPUTS)
    return {name: np.asarray(r[name], dtype=float) for name in ("time", *OUTPUTS)}


def run_reference(track: str, t_end: float):
    return simulate(VehicleParams(track=track, **FAST), VehicleInputs(), t_end=t_end)


def edges(t, contact):
    """Times where a contact flag drops (lift-off) and rises again (touch-down)."""
    c = np.asarray(contact) > 0.5
    change = np.flatnonzero(c[1:] != c[:-1]) + 1
    return ([t[i] for i in change if not c[i]], [t[i] for i in change if c[i]])


def render(runs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    static = VehicleParams().M * GRAVITY / 4
    fig, axes = plt.subplots(3, len(runs), figsize=(12, 8.6), sharex="col",
                             gridspec_kw=dict(height_ratios=[2.0, 1.2, 1.0]))
    colors = dict(zip(WHEELS, ("C0", "C3", "C2", "C1")))
    for col, (title, fmu, ref) in enumerate(runs):
        t = fmu["time"]
        ax = axes[0, col]
        for j in WHEELS:
            ax.plot(ref.t, ref.out[f"{j}.P"] * MN, color=colors[j], lw=0.8, ls="--", alpha=0.7)
            ax.plot(t, fmu[f"{j}.P"] * MN, color=colors[j], lw=1.1, label=f"{j}.P")
        ax.axhline(static * MN, color="0.5", lw=0.6, ls=":")
        ax.text(t[0], static * MN, "  M g / 4", va="bottom", fontsize=8, color="0.4")
        # The shock: the largest running peak of the loads over the internal solution (the
        # 1 ms samples miss the top of a touch-down spike), where it was reached.
        peaks = np.array([fmu[f"{j}.P_peak"] for j in WHEELS])
        wheel = int(np.argmax(peaks[:, -1]))
        peak = peaks[wheel, -1]
        i = int(np.argmax(peaks[wheel] >= peak))
        ax.annotate(f"{WHEELS[wheel]}.P_peak {peak * MN:.2f} MN = {peak / static:.1f} x static",
                    (t[i], fmu[f"{WHEELS[wheel]}.P"][i] * MN), xytext=(0.55, 0.93),
                    textcoords="axes fraction", fontsize=8,
                    arrowprops=dict(arrowstyle="->", lw=0.6))
        lifts, touches = edges(t, fmu["A2.contact"])
        for row in range(3):
            for x in lifts:
                axes[row, col].axvline(x, color="C0", lw=0.6, ls="-.")
            for x in touches:
                axes[row, col].axvline(x, color="C0", lw=0.6, ls=":")
        ax.set_title(title, fontsize=10)
        ax.set_ylabel("wheel load [MN]")
        ax.legend(fontsize=8, ncol=2, loc="upper left")

        ax = axes[1, col]
        ax.plot(t, fmu["A.M12"] * KN, color="C0", lw=1.0, label="A.M12 (left branch)")
        ax.plot(t, fmu["A.M13"] * KN, color="C3", lw=1.0, label="A.M13 (right branch)")
        ax.set_ylabel("branch moment [kN m]")
        ax.legend(fontsize=8, loc="lower right")

        ax = axes[2, col]
        ax.plot(t, fmu["A2.v0"], color="C0", lw=1.0, label="A2.v0 (slip velocity)")
        ax.set_ylabel("v0 of A2 [m/s]")
        ax.set_xlabel("t [s]   (A2: dash-dot lift-off, dotted touch-down)")
        ax.legend(fontsize=8, loc="upper right")
    fig.suptitle("RailVehicle: a wheel losing its rail (FMU solid, independent reference dashed)",
                 fontsize=11)
    fig.tight_layout()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=90)
    print(f"wrote {path}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu")
    ap.add_argument("--out", default=OUT)
    args = ap.parse_args(argv)
    path = fmu_path(args.fmu)
    runs = [(title, run_fmu(path, track, t_end), run_reference(track, t_end))
            for title, track, t_end in PANELS]
    render(runs, args.out)


if __name__ == "__main__":
    main()
