"""Comparing result tables in tests."""

from __future__ import annotations

import math


def assert_tables_equal(a, b) -> None:
    """Exact equality, value by value, with NaN equal to NaN (Arrow's equals says NaN != NaN)."""
    assert a.column_names == b.column_names
    assert a.num_rows == b.num_rows
    for name in a.column_names:
        for i, (x, y) in enumerate(zip(a.column(name).to_pylist(), b.column(name).to_pylist())):
            same = x == y or (isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y))
            assert same, f"column {name}, row {i}: {x!r} != {y!r}"
