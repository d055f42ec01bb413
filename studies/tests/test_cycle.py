"""Rates per km over the steady cycle (profiles.cycle_metrics) on synthetic runs, no FMU."""

from __future__ import annotations

import math

import pytest

from studies.profiles import cycle_metrics

COUNTERS = ("slips_2", "slips_3")
PER_KM = {"slips_per_km": COUNTERS, "W_per_km": ("W",), "E_per_km": ("E",)}


def periodic_run(horizon: float):
    """A self-oscillation from rest: 40 m of start-up to the first slip, then one slip (of
    wheel 2 or 3, alternately) every 1.25 m, each costing 450 J of slip work; the motor
    spends 2 kJ/m rolling plus 300 J per slip, and 5 kJ once on the start-up. The run ends
    at x = horizon (mid-cycle in general). Returns the final outputs and the events."""
    x0, period = 40.0, 1.25

    def outputs(x: float) -> dict[str, float]:
        n = 0 if x < x0 else 1 + math.floor((x - x0) / period + 1e-12)
        return {"x": x, "slips_2": (n + 1) // 2, "slips_3": n // 2, "W": 450.0 * n,
                "E": 5e3 * (x > 0) + 2e3 * x + 300.0 * n}

    n = 0 if horizon < x0 else 1 + math.floor((horizon - x0) / period)
    if n == 0:
        events = {"first_time": math.nan, "last_time": math.nan, "at_first": None, "at_last": None}
    else:
        x_last = x0 + (n - 1) * period
        events = {"first_time": 1.0, "last_time": 2.0, "at_first": outputs(x0), "at_last": outputs(x_last)}
    return outputs(horizon), events


@pytest.mark.parametrize("horizon", [46.3, 51.0, 77.7, 140.2])
def test_periodic_cycle_rates_are_exact_whatever_the_horizon(horizon):
    final, events = periodic_run(horizon)
    row = cycle_metrics(final, events, COUNTERS, "x", PER_KM)
    assert row["slips_per_km"] == pytest.approx(1000 / 1.25, rel=1e-12)  # 800 slips/km
    assert row["W_per_km"] == pytest.approx(450.0 * 800, rel=1e-12)
    assert row["E_per_km"] == pytest.approx(2e6 + 300.0 * 800, rel=1e-12)  # no start-up in it
    assert row["cycle_slips"] == final["slips_2"] + final["slips_3"] - 1
    assert row["cycle_distance"] == pytest.approx(1.25 * row["cycle_slips"])
    # Counted over the run instead, the same runs give anything from 130 to 578 slips/km.
    window = (final["slips_2"] + final["slips_3"]) / (horizon / 1000)
    assert abs(window / 800 - 1) > 0.25


def test_no_event_is_measured_over_the_run():
    final, events = periodic_run(30.0)
    row = cycle_metrics(final, events, COUNTERS, "x", PER_KM)
    assert row["slips_per_km"] == 0 and row["W_per_km"] == 0 and row["cycle_slips"] == 0
    assert row["E_per_km"] == pytest.approx((5e3 + 2e3 * 30) / 0.030)
    assert math.isnan(row["first_slip_time"]) and math.isnan(row["cycle_distance"])


def test_one_event_has_no_cycle():
    final, events = periodic_run(40.5)
    assert final["slips_2"] + final["slips_3"] == 1
    row = cycle_metrics(final, events, COUNTERS, "x", PER_KM)
    assert all(math.isnan(row[name]) for name in PER_KM)
    assert row["cycle_slips"] == 0 and math.isnan(row["cycle_distance"]) and row["first_slip_time"] == 1.0


def test_events_within_one_bracket_have_no_cycle():
    """Both wheels slip within the bracket's resolution and never again: the outputs at the
    first event already count both, so there is no cycle, not a cycle of zero length."""
    at = {"x": 10.0, "slips_2": 1, "slips_3": 1, "W": 1.0, "E": 100.0}
    events = {"first_time": 5.0, "last_time": 5.0, "at_first": at, "at_last": dict(at)}
    row = cycle_metrics({**at, "x": 20.0}, events, COUNTERS, "x", PER_KM)
    assert all(math.isnan(row[name]) for name in PER_KM) and row["cycle_slips"] == 0


def test_a_vehicle_that_did_not_move_has_no_rates():
    final = {"x": 0.0, "slips_2": 0, "slips_3": 0, "W": 0.0, "E": 50.0}
    events = {"first_time": math.nan, "last_time": math.nan, "at_first": None, "at_last": None}
    row = cycle_metrics(final, events, COUNTERS, "x", PER_KM)
    assert all(math.isnan(row[name]) for name in PER_KM)
