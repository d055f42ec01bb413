"""What the runner knows about each FMU it can run: the one model-specific place.

Everything else in `studies` is generic: the variables, their causalities and units, the
mechanism enumeration and the default stop time are read from the FMU's own
modelDescription.xml (model.py), and the worker-side run loop (runner.py) is told what to
set and read. A `Profile` adds what a model description cannot say: which enumeration
selects the mechanism, which outputs are read at the end of a run, which event counters
have their first and last events located in time (the steady cycle the rates per km are
measured over, see cycle_metrics), and how the per-run metrics are computed from those
outputs (on the client, so the workers need none of this).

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
    real_outputs: tuple[str, ...]  # read at the end of a run (and at the first and last counted event)
    integer_outputs: tuple[str, ...]
    counters: tuple[str, ...]  # Integer outputs whose first and last increases are located in time
    event_time_key: str  # [run] key of the resolution of those times
    metrics: dict[str, Metric]  # result columns, in order
    key_metrics: tuple[str, ...]  # summary table and default plots
    compute: Callable[[dict[str, float], dict], dict[str, float | int]]  # final outputs, events (runner.py)

    @property
    def env_var(self) -> str:
        return f"{self.name.upper()}_FMU"

    def default_path(self) -> Path:
        """The FMU file when none is named: $NAME_FMU, else the build's output."""
        return Path(os.environ.get(self.env_var, REPO / "target" / "fmu" / f"{self.name}.fmu"))


# --- rates over the steady cycle, shared by the profiles ----------------------------------------
#
# A rigid axle with unequal wheel radii is a self-oscillation: the shafts wind up until a wheel
# slips, the slip relieves them, they wind up again. Counting slips over a fixed horizon and
# dividing by the distance measures the horizon as much as the cycle: a 120 s run holds whole
# slips only, so the rate climbs in stairs of one slip per run distance, and the start-up
# (rest to the first slip, with no slip at all) is averaged in. The rates here are measured
# over the cycle itself: from the first counted event to the last, both located in time by
# the runner (to [run] slip_time_resolution), with every output read at those two instants.
#
#     rate of Q per km = (Q(t_last) - Q(t_first)) / ((x(t_last) - x(t_first)) / 1000)
#
# for any cumulative output Q (an event counter, a slip work, the motor energy): the events
# after the first, up to and including the last, over the distance between them. For a
# periodic cycle with its events at the same phase, this window spans whole periods, so the
# rate is the cycle's exactly, whatever the horizon (up to the bracket's resolution: an error
# of at most v * resolution in each end's position). A run with no counted event has no cycle:
# its per-km values are over the whole run from rest, Q(end) / x(end) (0 events per km: no
# event within the horizon). A run with one event, or with all of them inside one bracket, has
# an event but no cycle to measure: NaN, lengthen the run.

CYCLE_NOTE = "over the steady cycle, first to last slip (no slip: over the run; one slip: NaN)"


def _total(values: dict[str, float], names: tuple[str, ...]) -> float:
    return sum(float(values[n]) for n in names)


def cycle_metrics(
    final: dict[str, float], events: dict, counters: tuple[str, ...], position: str, per_km: dict[str, tuple[str, ...]]
) -> dict[str, float | int]:
    """The cycle's columns (first_slip_time, last_slip_time, cycle_slips, cycle_distance) and,
    for each name of `per_km`, the per-km rate of the sum of its cumulative outputs, as
    defined above. `final`: the outputs at the end; `events`: the runner's first and last
    counted events (times and outputs at them)."""
    a, b = events["at_first"], events["at_last"]
    cycle_events = int(_total(b, counters) - _total(a, counters)) if a is not None else 0
    distance = b[position] - a[position] if a is not None else math.nan
    row: dict[str, float | int] = {
        "first_slip_time": events["first_time"],
        "last_slip_time": events["last_time"],
        "cycle_slips": cycle_events,
        "cycle_distance": distance if cycle_events > 0 else math.nan,
    }
    for name, names in per_km.items():
        if a is None:  # no event: over the whole run from rest (a vehicle that did not move: NaN)
            km = final[position] / 1000.0
            row[name] = _total(final, names) / km if km > 0 else math.nan
        elif cycle_events > 0 and distance > 0:
            row[name] = (_total(b, names) - _total(a, names)) / (distance / 1000.0)
        else:
            row[name] = math.nan
    return row


def _cycle_metric_catalog(event: str) -> tuple[Metric, ...]:
    return (
        Metric("first_slip_time", "s", f"time of the first {event} (NaN: none)"),
        Metric("last_slip_time", "s", f"time of the last {event} (NaN: none)"),
        Metric("cycle_slips", "1", f"{event}s after the first, up to the last: the steady cycle's", integer=True),
        Metric("cycle_distance", "m", f"distance from the first to the last {event} (NaN: fewer than two)"),
    )


# --- the drive's metrics, shared by the FMUs built on RailDrive's drive -------------------------


@dataclass(frozen=True)
class DriveOutputs:
    """The output names of an FMU built on RailDrive's drive (one drive group, or several):
    what the drive metrics (peak branch moments, slips, slip work, motor work, over the run
    and per km over the steady cycle) are read from. One catalog and one computation for
    every such FMU; a profile adds what its model has beyond the drive."""

    branch_peaks: tuple[str, ...]  # running peaks of abs(branch moment)
    wheels: tuple[str, ...]  # wheel labels, for the descriptions
    slips: tuple[str, ...]  # stick -> slip counters, one per wheel: the events of the cycle
    slip_work: tuple[str, ...]  # slip work, one per wheel
    energy: str = "E_motor"  # motor work
    position: str = "x"
    speed: str = "v"

    def catalog(self, extra_per_km: tuple[Metric, ...] = ()) -> tuple[Metric, ...]:
        kilo = {"display_scale": 1e-3}
        peaks = " and ".join(self.branch_peaks) if len(self.branch_peaks) == 2 else ", ".join(self.branch_peaks)
        return (
            Metric("M_peak", "N.m", f"max of {peaks}", display_unit="kN.m", **kilo),
            *(Metric(p, "N.m", f"peak abs({p.removesuffix('_peak')}) over the run", display_unit="kN.m", **kilo)
              for p in self.branch_peaks),
            *_cycle_metric_catalog(_SLIP),
            Metric("slips", "1", f"{_SLIP}s over the run, all wheels", integer=True),
            *(Metric(n, "1", f"{_SLIP}s of wheel {w} over the run", integer=True) for n, w in zip(self.slips, self.wheels)),
            Metric("slips_per_km", "1/km", f"slips per km {CYCLE_NOTE}"),
            *extra_per_km,
            Metric("W_slip_per_km", "J/km", f"slip work of all contacts per km {CYCLE_NOTE}", display_unit="kJ/km", **kilo),
            *(Metric(f"{n}_per_km", "J/km", f"slip work at contact {w} per km {CYCLE_NOTE}", display_unit="kJ/km", **kilo)
              for n, w in zip(self.slip_work, self.wheels)),
            *(Metric(n, "J", f"slip work at contact {w} over the run") for n, w in zip(self.slip_work, self.wheels)),
            Metric("E_motor_per_km", "J/km", f"motor work per km {CYCLE_NOTE}", display_unit="kJ/km", **kilo),
            Metric("E_motor", "J", "motor work over the run"),
            Metric("distance", "m", f"distance travelled ({self.position} at the end)"),
            Metric("final_speed", "m/s", f"vehicle speed {self.speed} at the end"),
        )

    def compute(self, outputs: dict[str, float], events: dict,
                extra_per_km: dict[str, tuple[str, ...]] | None = None) -> dict[str, float | int]:
        """The drive metrics of one run from its final outputs and its first and last slips
        (extra_per_km: further per-km rates over the same cycle, name -> summed outputs)."""
        cycle = cycle_metrics(outputs, events, self.slips, self.position, {
            "slips_per_km": self.slips,
            **(extra_per_km or {}),
            "W_slip_per_km": self.slip_work,
            **{f"{n}_per_km": (n,) for n in self.slip_work},
            "E_motor_per_km": (self.energy,),
        })
        return {
            "M_peak": max(outputs[p] for p in self.branch_peaks),
            **{p: outputs[p] for p in self.branch_peaks},
            "slips": sum(int(outputs[n]) for n in self.slips),
            **{n: int(outputs[n]) for n in self.slips},
            **{n: outputs[n] for n in self.slip_work},
            "E_motor": outputs[self.energy],
            "distance": outputs[self.position],
            "final_speed": outputs[self.speed],
            **cycle,
        }

    @property
    def real_outputs(self) -> tuple[str, ...]:
        return (*self.branch_peaks, *self.slip_work, self.energy, self.position, self.speed)


_SLIP = "stick -> slip transition"


def _ordered(metrics: tuple[Metric, ...]) -> dict[str, Metric]:
    return {m.name: m for m in metrics}


# --- RailDrive ------------------------------------------------------------------------------

_RAILDRIVE = DriveOutputs(
    branch_peaks=("M12_peak", "M13_peak"),
    wheels=("2", "3"),
    slips=("slips_2", "slips_3"),
    slip_work=("W_slip_2", "W_slip_3"),
)


def _raildrive_metrics(outputs: dict[str, float], events: dict) -> dict[str, float | int]:
    """All RailDrive metrics of one run from its final outputs and its first and last slips.

    The FMU integrates peaks, slip counts and energies exactly between communication
    points, so the values at the end of the horizon and at the two slips are all a run
    needs. Per-km values are over the steady cycle (cycle_metrics).
    """
    return _RAILDRIVE.compute(outputs, events)


RAILDRIVE = Profile(
    name="RailDrive",
    build_hint="build it with `cargo run --release -p fmu-build` (writes target/fmu/RailDrive.fmu)",
    selector="mechanism",
    real_outputs=_RAILDRIVE.real_outputs,
    integer_outputs=_RAILDRIVE.slips,
    counters=_RAILDRIVE.slips,
    event_time_key="slip_time_resolution",
    metrics=_ordered(_RAILDRIVE.catalog()),
    key_metrics=("M_peak", "slips_per_km", "W_slip_per_km", "E_motor_per_km", "first_slip_time"),
    compute=_raildrive_metrics,
)

# --- RailVehicle -----------------------------------------------------------------------------
#
# The whole machine (shared/spec VEHICLE.md): a rigid frame on four wheels A2, A3 (front
# pair, drive group A), B2, B3 (rear, group B), two drive groups with RailDrive's drive, the
# wheel loads from the frame resting on the track. Its drive metrics are the shared ones over
# both groups; the supporting mechanism adds the loads and lift-offs.

_VEHICLE_WHEELS = ("A2", "A3", "B2", "B3")

_RAILVEHICLE = DriveOutputs(
    branch_peaks=("A.M12_peak", "A.M13_peak", "B.M12_peak", "B.M13_peak"),
    wheels=_VEHICLE_WHEELS,
    slips=tuple(f"{w}.slips" for w in _VEHICLE_WHEELS),
    slip_work=tuple(f"{w}.W_slip" for w in _VEHICLE_WHEELS),
)
_LIFT_OFFS = tuple(f"{w}.lift_offs" for w in _VEHICLE_WHEELS)
_LOADS = tuple(f"{w}.{q}" for w in _VEHICLE_WHEELS for q in ("P", "P_min", "P_peak"))

_KN = {"display_unit": "kN", "display_scale": 1e-3}
_SUPPORT_METRICS = (
    Metric("P_min", "N", "smallest load of any wheel over the run (0: a wheel lost contact)", **_KN),
    Metric("P_peak", "N", "largest load of any wheel over the run (touch-down shocks included)", **_KN),
    Metric("lift_offs", "1", "lift-offs over the run, all wheels", integer=True),
    *(m for w in _VEHICLE_WHEELS for m in (
        Metric(f"{w}.P", "N", f"load on wheel {w} at the end of the run (0: lifted)", **_KN),
        Metric(f"{w}.P_min", "N", f"smallest load on wheel {w} over the run", **_KN),
        Metric(f"{w}.P_peak", "N", f"largest load on wheel {w} over the run", **_KN),
        Metric(f"{w}.lift_offs", "1", f"lift-offs of wheel {w} over the run", integer=True),
    )),
)
_LIFT_OFFS_PER_KM = Metric("lift_offs_per_km", "1/km", f"lift-offs of all wheels per km {CYCLE_NOTE}")


def _railvehicle_metrics(outputs: dict[str, float], events: dict) -> dict[str, float | int]:
    """The drive metrics over both groups (shared with RailDrive), lift-offs per km over the
    same steady cycle, and the loads: extremes over the run and the values at its end."""
    row = _RAILVEHICLE.compute(outputs, events, {"lift_offs_per_km": _LIFT_OFFS})
    row["P_min"] = min(outputs[f"{w}.P_min"] for w in _VEHICLE_WHEELS)
    row["P_peak"] = max(outputs[f"{w}.P_peak"] for w in _VEHICLE_WHEELS)
    row["lift_offs"] = sum(int(outputs[n]) for n in _LIFT_OFFS)
    row.update({n: outputs[n] for n in _LOADS})
    row.update({n: int(outputs[n]) for n in _LIFT_OFFS})
    return row


RAILVEHICLE = Profile(
    name="RailVehicle",
    build_hint="build it with `cargo run --release -p fmu-build` (writes target/fmu/RailVehicle.fmu)",
    selector="mechanism",
    real_outputs=(*_RAILVEHICLE.real_outputs, *_LOADS),
    integer_outputs=(*_RAILVEHICLE.slips, *_LIFT_OFFS),
    counters=_RAILVEHICLE.slips,
    event_time_key="slip_time_resolution",
    metrics=_ordered((*_RAILVEHICLE.catalog(extra_per_km=(_LIFT_OFFS_PER_KM,)), *_SUPPORT_METRICS)),
    key_metrics=("P_min", "P_peak", "lift_offs_per_km", "M_peak", "slips_per_km", "first_slip_time"),
    compute=_railvehicle_metrics,
)

# --- the registry ---------------------------------------------------------------------------

PROFILES: dict[str, Profile] = {p.name: p for p in (RAILDRIVE, RAILVEHICLE)}
