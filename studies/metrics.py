"""Per-run metrics: what an engineer asks of a tolerance study, computed from the FMU's outputs.

The FMU integrates peaks, slip counts and energies exactly between communication points, so
the values at the end of the horizon are all a run needs; the only time-resolved metric is
the first-slip time, which the runner brackets (see runner.py). Distances are normalised
per kilometre travelled so that runs of different length and speed compare.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

# FMU outputs read once at the end of a run.
REAL_OUTPUTS = ("M12_peak", "M13_peak", "W_slip_2", "W_slip_3", "E_motor", "x", "v")
INTEGER_OUTPUTS = ("slips_2", "slips_3")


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


_CATALOG = (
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
METRICS: dict[str, Metric] = {m.name: m for m in _CATALOG}

# Shown in the summary table and, unless the study says otherwise, in the plots.
KEY_METRICS = ("M_peak", "slips_per_km", "W_slip_per_km", "E_motor_per_km", "first_slip_time")


def compute(outputs: dict[str, float], first_slip_time: float) -> dict[str, float | int]:
    """All metrics of one run from its final outputs and its bracketed first-slip time."""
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
