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
# over the cycle itself. For each event counter c (a wheel's slips) the runner locates its
# first and its last event in time (to [run] slip_time_resolution) and reads every output at
# those two instants; the window of c is the distance between them, and
#
#     rate of Q per km = (Q(t_last,c) - Q(t_first,c)) / ((x(t_last,c) - x(t_first,c)) / 1000)
#
# for a cumulative output Q paired with c (its own events; the slip work at its wheel): the
# events after the first, up to and including the last, over the distance between them. For a
# periodic wheel this window spans whole periods, so the rate is its cycle's exactly, whatever
# the horizon (up to the bracket's resolution: at most v * resolution in each end's position).
# Rates over several wheels are the sums of the wheels' rates, each over its own window, so
# two drive groups that slip with different periods (RailVehicle with a warp) are each
# measured exactly. Outputs paired with no wheel (motor work, lift-offs) are measured over the
# longest window of a wheel in its cycle (the cycle_distance column): exact when the whole
# machine is periodic, otherwise off by at most one period's fluctuation over that window.
#
# Events that die out are no cycle. A periodic wheel's next event comes within one period of
# its last, so a wheel whose run goes on after its last event for longer than T (the longer of
# the time from the start to its first event and its mean interval) has left its events
# behind, a start-up transient (RailVehicle: a wheel that touches at zero load slips at once,
# and a warped frame rocks onto its diagonal); its steady state is the tail after its last
# event, and its rates are over that tail, (Q(end) - Q(t_last)) / (x(end) - x(t_last)): 0 events
# per km. A wheel with no event is the same with the tail from rest: Q(end) / x(end) (0 events
# per km: none within the horizon). When no wheel is in its cycle, the unpaired outputs are over
# the run after the last event of any wheel (`slips_stopped` = 1), or over the whole run if
# nothing slipped. A wheel with one event, or with all of them inside one bracket, whose tail
# is not that long, has an event but no cycle to measure: NaN, lengthen the run. A cycle
# longer than the run cannot be seen in it. A vehicle at rest at the end (v = 0: it did not
# move, or it stalled, like an open differential with a lifted wheel on each axle) has no
# steady motion to measure per km: NaN.

CYCLE_NOTE = ("over the steady cycle, first to last slip (no slip, or slips that died out: over the run after the "
              "last; one slip, or at rest at the end: NaN)")


def _total(values: dict[str, float], names: tuple[str, ...]) -> float:
    return sum(float(values[n]) for n in names)


def _window(final: dict[str, float], event: dict | None, counter: str, end_time: float):
    """Counter c's window as (start outputs, end outputs, cycle events, in_cycle), None: no cycle
    to measure. No event: the whole run from rest; events that died out: the tail after the last."""
    if event is None:
        return None, final, 0, False
    a, b = event["at_first"], event["at_last"]
    n = int(b[counter] - a[counter])
    interval = max(event["first_time"], (event["last_time"] - event["first_time"]) / max(n, 1))
    if end_time - event["last_time"] > interval:
        return b, final, n, False  # died out
    if n > 0:
        return a, b, n, True
    return None


def _per_km(start: dict | None, end: dict, names: tuple[str, ...], position: str) -> float:
    start = start or {}
    km = (end[position] - start.get(position, 0.0)) / 1000.0
    return (_total(end, names) - sum(float(start.get(n, 0.0)) for n in names)) / km if km > 0 else math.nan


def cycle_metrics(
    final: dict[str, float], events: dict, counters: tuple[str, ...], position: str, speed: str,
    paired: dict[str, dict[str, str]], unpaired: dict[str, tuple[str, ...]],
) -> dict[str, float | int]:
    """The cycle's columns (first_slip_time, last_slip_time, cycle_slips, cycle_distance,
    slips_stopped) and the per-km rates defined above: `paired` name -> {counter: output},
    the outputs' rates summed, each over its counter's own window; `unpaired`
    name -> outputs summed, over the longest window in a cycle. `final`: the outputs at the
    end; `events`: the runner's (end time, and per counter that fired the first and last
    event's times and outputs)."""
    by_counter = events["counters"]
    windows = {c: _window(final, by_counter.get(c), c, events["end_time"]) for c in counters}
    cycles = [w for w in windows.values() if w is not None and w[3]]
    longest = max(cycles, key=lambda w: w[1][position] - w[0][position], default=None)
    fired = [by_counter[c] for c in counters if c in by_counter]
    row: dict[str, float | int] = {
        "first_slip_time": min((e["first_time"] for e in fired), default=math.nan),
        "last_slip_time": max((e["last_time"] for e in fired), default=math.nan),
        "cycle_slips": sum(w[2] for w in cycles),
        "cycle_distance": longest[1][position] - longest[0][position] if longest else math.nan,
        "slips_stopped": int(bool(fired) and all(w is not None and not w[3] for w in windows.values())),
    }
    at_rest = final[speed] == 0  # at rest at the end: no steady motion
    for name, terms in paired.items():
        rates = [math.nan if windows[c] is None else _per_km(windows[c][0], windows[c][1], (q,), position)
                 for c, q in terms.items()]
        row[name] = math.nan if at_rest else sum(rates)
    if longest is not None:
        start, end = longest[0], longest[1]
    elif any(w is None for w in windows.values()):
        start = end = None
    else:  # every wheel without events, or with events that died out: after the last of them
        last = max(fired, key=lambda e: e["last_time"], default=None)
        start, end = (last["at_last"] if last else None), final
    for name, outputs in unpaired.items():
        row[name] = math.nan if at_rest or end is None else _per_km(start, end, outputs, position)
    return row


def _cycle_metric_catalog(event: str) -> tuple[Metric, ...]:
    return (
        Metric("first_slip_time", "s", f"time of the first {event} (NaN: none)"),
        Metric("last_slip_time", "s", f"time of the last {event} (NaN: none)"),
        Metric("cycle_slips", "1", f"{event}s after the first, up to the last: the steady cycle's", integer=True),
        Metric("cycle_distance", "m", f"distance from the first to the last {event} (NaN: fewer than two)"),
        Metric("slips_stopped", "1", f"1: the {event}s died out (none for n times the longest interval; the "
               "rates are over the run after the last)", integer=True),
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
        cycle = cycle_metrics(outputs, events, self.slips, self.position, self.speed, paired={
            "slips_per_km": dict(zip(self.slips, self.slips)),
            "W_slip_per_km": dict(zip(self.slips, self.slip_work)),
            **{f"{w}_per_km": {c: w} for c, w in zip(self.slips, self.slip_work)},
        }, unpaired={**(extra_per_km or {}), "E_motor_per_km": (self.energy,)})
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
# The whole machine (docs/vehicle.md): a rigid frame on four wheels A2, A3 (front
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
