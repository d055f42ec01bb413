"""What the runner knows about each FMU it can run: the one model-specific place.

Everything else in `studies` is generic: the variables, their causalities and units, the
mechanism enumeration and the default stop time are read from the FMU's own
modelDescription.xml (model.py), and the worker-side run loop (runner.py) is told what to
set and read. A `Profile` adds what a model description cannot say: which enumeration
selects the mechanism, which outputs are read at the end of a run, which event counters
have their first event located in time, and how the per-run metrics are computed from
those outputs (on the client, so the workers need none of this).

A study picks its FMU with `[study] fmu = "NAME"` (default "RailDrive"); the file is
`--fmu PATH`, else `$NAME_FMU` (upper case, e.g. $RAILDRIVE_FMU), else
`target/fmu/NAME.fmu` in this checkout. To add an FMU, add a Profile to PROFILES.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
DEFAULT_FMU_NAME = "RailDrive"


@dataclass(frozen=True)
class Metric:
    """A result column: unit and meaning for the docs, a display scale for plots and tables."""

    name: str
    unit: str
    description: str
    integer: bool = False
    display_unit: str | None = None
    display_scale: float = 1.0

    def label(self) -> str:
        unit = self.display_unit or self.unit
        return f"{self.name} [{unit}]" if unit != "1" else self.name


@dataclass(frozen=True)
class Profile:
    """One FMU as far as the study runner is concerned (see the module docstring)."""

    name: str  # the FMU's modelName, and the value of [study] fmu
    build_hint: str  # how to get the FMU file
    selector: str  # Enumeration parameter that [study] mechanisms sets
    real_outputs: tuple[str, ...]  # read once at the end of a run
    integer_outputs: tuple[str, ...]
    counters: tuple[str, ...]  # Integer outputs whose first increase is located in time
    event_time_key: str  # [run] key of the resolution of that time
    metrics: dict[str, Metric]  # result columns, in order
    key_metrics: tuple[str, ...]  # summary table and default plots
    compute: Callable[[dict[str, float], float], dict[str, float | int]]  # outputs, first event time

    @property
    def env_var(self) -> str:
        return f"{self.name.upper()}_FMU"

    def default_path(self) -> Path:
        """The FMU file when none is named: $NAME_FMU, else the build's output."""
        return Path(os.environ.get(self.env_var, REPO / "target" / "fmu" / f"{self.name}.fmu"))


# --- RailDrive ------------------------------------------------------------------------------

_RAILDRIVE_METRICS = (
    Metric("M_peak", "N.m", "max of M12_peak and M13_peak", display_unit="kN.m", display_scale=1e-3),
    Metric("M12_peak", "N.m", "peak abs(M12) over the run", display_unit="kN.m", display_scale=1e-3),
    Metric("M13_peak", "N.m", "peak abs(M13) over the run", display_unit="kN.m", display_scale=1e-3),
    Metric("first_slip_time", "s", "time of the first stick -> slip transition (NaN: none)"),
    Metric("slips", "1", "stick -> slip transitions, both wheels", integer=True),
    Metric("slips_2", "1", "stick -> slip transitions of wheel 2", integer=True),
    Metric("slips_3", "1", "stick -> slip transitions of wheel 3", integer=True),
    Metric("slips_per_km", "1/km", "slips / distance travelled"),
    Metric("W_slip_per_km", "J/km", "slip work of both contacts per km", display_unit="kJ/km", display_scale=1e-3),
    Metric("W_slip_2_per_km", "J/km", "slip work at contact 2 per km", display_unit="kJ/km", display_scale=1e-3),
    Metric("W_slip_3_per_km", "J/km", "slip work at contact 3 per km", display_unit="kJ/km", display_scale=1e-3),
    Metric("W_slip_2", "J", "slip work at contact 2 over the run"),
    Metric("W_slip_3", "J", "slip work at contact 3 over the run"),
    Metric("E_motor_per_km", "J/km", "motor work per km", display_unit="kJ/km", display_scale=1e-3),
    Metric("E_motor", "J", "motor work over the run"),
    Metric("distance", "m", "distance travelled (x at the end)"),
    Metric("final_speed", "m/s", "vehicle speed v at the end"),
)


def _raildrive_metrics(outputs: dict[str, float], first_slip_time: float) -> dict[str, float | int]:
    """All RailDrive metrics of one run from its final outputs and its first-slip time.

    The FMU integrates peaks, slip counts and energies exactly between communication
    points, so the values at the end of the horizon are all a run needs. Per-km values
    compare runs of different length and speed.
    """
    km = outputs["x"] / 1000.0

    def per_km(value: float) -> float:
        # A vehicle that did not move has no per-km figures: NaN, not a division by zero.
        return value / km if km > 0 else math.nan

    slips = int(outputs["slips_2"]) + int(outputs["slips_3"])
    return {
        "M_peak": max(outputs["M12_peak"], outputs["M13_peak"]),
        "M12_peak": outputs["M12_peak"],
        "M13_peak": outputs["M13_peak"],
        "first_slip_time": first_slip_time,
        "slips": slips,
        "slips_2": int(outputs["slips_2"]),
        "slips_3": int(outputs["slips_3"]),
        "slips_per_km": per_km(slips),
        "W_slip_per_km": per_km(outputs["W_slip_2"] + outputs["W_slip_3"]),
        "W_slip_2_per_km": per_km(outputs["W_slip_2"]),
        "W_slip_3_per_km": per_km(outputs["W_slip_3"]),
        "W_slip_2": outputs["W_slip_2"],
        "W_slip_3": outputs["W_slip_3"],
        "E_motor_per_km": per_km(outputs["E_motor"]),
        "E_motor": outputs["E_motor"],
        "distance": outputs["x"],
        "final_speed": outputs["v"],
    }


RAILDRIVE = Profile(
    name="RailDrive",
    build_hint="build it with `cargo run --release -p fmu-build` (writes target/fmu/RailDrive.fmu)",
    selector="mechanism",
    real_outputs=("M12_peak", "M13_peak", "W_slip_2", "W_slip_3", "E_motor", "x", "v"),
    integer_outputs=("slips_2", "slips_3"),
    counters=("slips_2", "slips_3"),
    event_time_key="slip_time_resolution",
    metrics={m.name: m for m in _RAILDRIVE_METRICS},
    key_metrics=("M_peak", "slips_per_km", "W_slip_per_km", "E_motor_per_km", "first_slip_time"),
    compute=_raildrive_metrics,
)

# --- the registry ---------------------------------------------------------------------------

PROFILES: dict[str, Profile] = {p.name: p for p in (RAILDRIVE,)}
