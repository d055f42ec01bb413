"""Rates per km over the steady cycle (profiles.cycle_metrics) on synthetic runs, no FMU."""

from __future__ import annotations

import math

import pytest

from studies.profiles import cycle_metrics

COUNTERS = ("slips_2", "slips_3")
PAIRED = {"slips_per_km": {"slips_2": "slips_2", "slips_3": "slips_3"},
          "W_per_km": {"slips_2": "W_2", "slips_3": "W_3"}, "W_2_per_km": {"slips_2": "W_2"}}
UNPAIRED = {"E_per_km": ("E",)}
RATES = (*PAIRED, *UNPAIRED)
V = 0.1  # m/s: every synthetic vehicle runs at a constant speed, x = V * t


def run(slips: dict[str, list[float]], end: float, w: float = 450.0, e: float = 2e3, e0: float = 0.0):
    """A run to `end` with slips of each wheel at the given times, `w` J of slip work per slip
    (at that wheel), `e` J/m of motor work (plus `e0` once, on the start-up): the final
    outputs and the events as the runner gives them."""
    def outputs(t: float) -> dict[str, float]:
        out = {"x": V * t, "v": V, "E": e0 + e * V * t}
        for wheel in ("2", "3"):
            n = sum(1 for s in slips.get(f"slips_{wheel}", []) if s <= t)
            out.update({f"slips_{wheel}": n, f"W_{wheel}": w * n})
        return out

    counters = {c: {"first_time": ts[0], "last_time": ts[-1], "at_first": outputs(ts[0]), "at_last": outputs(ts[-1])}
                for c, ts in slips.items() if ts}
    return outputs(end), {"end_time": end, "counters": counters}


def metrics(final, events):
    return cycle_metrics(final, events, COUNTERS, "x", "v", PAIRED, UNPAIRED)


@pytest.mark.parametrize("end", [463.0, 510.0, 777.0, 1402.0])
def test_periodic_cycle_rates_are_exact_whatever_the_horizon(end):
    """400 s of start-up, then the wheels slip in turn every 12.5 s (1.25 m): 800 slips/km."""
    times = [400.0 + 12.5 * k for k in range(200) if 400.0 + 12.5 * k <= end]
    final, events = run({"slips_2": times[0::2], "slips_3": times[1::2]}, end, e0=5e3)
    row = metrics(final, events)
    assert row["slips_per_km"] == pytest.approx(800, rel=1e-12)
    assert row["W_per_km"] == pytest.approx(450.0 * 800, rel=1e-12) and row["W_2_per_km"] == pytest.approx(450 * 400)
    assert row["E_per_km"] == pytest.approx(2e6, rel=1e-12)  # no start-up in it
    assert row["first_slip_time"] == 400.0 and row["last_slip_time"] == times[-1] and row["slips_stopped"] == 0
    # Counted over the run instead, the same runs give anything from 130 to 578 slips/km.
    window = (final["slips_2"] + final["slips_3"]) / (final["x"] / 1000)
    assert abs(window / 800 - 1) > 0.25


def test_two_wheels_with_different_periods_are_each_measured_exactly():
    """Two drive groups out of step: wheel 2 every 10 s, wheel 3 every 13.7 s. One window for
    both would cut one of them mid-cycle; each over its own is exact at any horizon."""
    for end in (100.0, 120.0, 137.0):
        slips = {"slips_2": [5.0 + 10 * k for k in range(20) if 5 + 10 * k <= end],
                 "slips_3": [8.0 + 13.7 * k for k in range(20) if 8 + 13.7 * k <= end]}
        row = metrics(*run(slips, end))
        assert row["slips_per_km"] == pytest.approx(1000 / (10 * V) + 1000 / (13.7 * V), rel=1e-12), end


def test_no_event_is_measured_over_the_run():
    final, events = run({}, 300.0, e0=5e3)
    row = metrics(final, events)
    assert row["slips_per_km"] == 0 and row["W_per_km"] == 0 and row["cycle_slips"] == 0
    assert row["E_per_km"] == pytest.approx((5e3 + 2e3 * 30) / 0.030)
    assert math.isnan(row["first_slip_time"]) and math.isnan(row["cycle_distance"]) and row["slips_stopped"] == 0


def test_one_event_has_no_cycle():
    """RailDrive at 0.5 mm over 120 s: one slip at 106.7 s; the next would come at 166 s. The
    13 s after it do not show that the slips stopped (the start took 106.7 s): NaN."""
    row = metrics(*run({"slips_2": [106.7]}, 120.0))
    assert all(math.isnan(row[name]) for name in RATES)
    assert row["cycle_slips"] == 0 and math.isnan(row["cycle_distance"]) and row["first_slip_time"] == 106.7


def test_events_within_one_bracket_have_no_cycle():
    """Wheel 2 slips twice within the bracket's resolution and never again, soon before the
    end: the outputs at its first event already count both, so there is no cycle."""
    final, events = run({"slips_2": [50.0, 50.0]}, 60.0)
    row = metrics(final, events)
    assert all(math.isnan(row[name]) for name in RATES) and row["cycle_slips"] == 0


def test_slips_that_died_out_leave_a_steady_tail_without_slips():
    """Five slips in the first 2 s (mean interval 0.45 s), then 118 s without: no cycle, and
    the steady state after them is measured over the tail."""
    row = metrics(*run({"slips_3": [0.2, 0.6, 1.1, 1.5, 2.0]}, 120.0, w=300.0))
    assert row["slips_stopped"] == 1 and row["cycle_slips"] == 0
    assert row["slips_per_km"] == 0 and row["W_per_km"] == 0
    assert row["E_per_km"] == pytest.approx(2e6)
    # One start-up slip at 0.3 s and 100 s without one: stopped too (a tail > 0.3 s).
    row = metrics(*run({"slips_2": [0.3]}, 100.0))
    assert row["slips_stopped"] == 1 and row["slips_per_km"] == 0 and row["E_per_km"] == pytest.approx(2e6)


def test_a_wheel_whose_slips_died_out_adds_nothing_to_a_cycling_one():
    """Wheel 3 slips once at the start (a wheel touching at zero load), wheel 2 cycles."""
    row = metrics(*run({"slips_3": [0.01], "slips_2": [20.0 + 8 * k for k in range(12)]}, 112.0))
    assert row["slips_per_km"] == pytest.approx(1000 / (8 * V)) and row["slips_stopped"] == 0
    assert row["cycle_slips"] == 11 and row["cycle_distance"] == pytest.approx(88 * V)


def test_a_vehicle_that_stalled_has_no_rates():
    """A start-up slip, then the vehicle stops for good after 0.2 mm (an open differential with
    a lifted wheel on each axle): the tail's 'rates' would be thousands per km of nothing."""
    final, events = run({"slips_2": [0.001]}, 120.0)
    final.update(x=0.0002, v=0.0)
    row = metrics(final, events)
    assert row["slips_stopped"] == 1 and all(math.isnan(row[name]) for name in RATES)


def test_a_vehicle_that_did_not_move_has_no_rates():
    final, events = run({}, 60.0)
    final.update(x=0.0, v=0.0)
    assert all(math.isnan(metrics(final, events)[name]) for name in RATES)
