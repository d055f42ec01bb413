"""Expanding a study into independent runs: grid points x samples x mechanisms.

The expansion is deterministic and done once, on the client, so that a serial run, a
local cluster and a remote cluster execute exactly the same list of runs and their
results can be compared bit for bit.

- The grid is the Cartesian product of its variables, first variable outermost.
- Monte Carlo samples are drawn once and crossed with every grid point and every
  mechanism (common random numbers): the differential and the rigid axle see the same
  wheels, so their difference is the mechanism's effect, not sampling noise.
- Each sampled variable has its own random stream, seeded from (seed, crc32 of its name),
  so adding or reordering variables does not change the draws of the others.
"""

from __future__ import annotations

import itertools
import zlib
from dataclasses import dataclass

import numpy as np

from studies.expressions import ExpressionError
from studies.schema import MonteCarlo, Study


@dataclass(frozen=True)
class Run:
    """One FMU run: what goes into the result row and what is set in the FMU."""

    run_id: int
    case: int  # index of the parameter set, shared by the mechanisms that run it
    mechanism: str
    mechanism_value: int
    values: dict[str, float]  # the varying columns: grid, Monte Carlo, derived
    settings: dict[str, float]  # model variables to set: fixed values and varying ones
    error: str | None = None  # set when a derived value could not be computed


def draw(mc: MonteCarlo) -> dict[str, list[float]]:
    """`mc.samples` values of each sampled variable, reproducible from the seed."""
    draws = {}
    for name, dist in mc.variables.items():
        stream = np.random.default_rng(np.random.SeedSequence([mc.seed, zlib.crc32(name.encode())]))
        sampler = getattr(stream, dist.kind)  # normal(mean, sd), uniform(low, high), ...
        draws[name] = [float(v) for v in sampler(*dist.params.values(), size=mc.samples)]
    return draws


def cases(study: Study) -> list[tuple[dict[str, float], str | None]]:
    """The parameter sets of the study (without mechanism), with derived values evaluated."""
    grid_points = [dict(zip(study.grid, point)) for point in itertools.product(*study.grid.values())]
    if study.monte_carlo:
        draws = draw(study.monte_carlo)
        samples = [{n: v[i] for n, v in draws.items()} for i in range(study.monte_carlo.samples)]
    else:
        samples = [{}]
    result = []
    for point, sample in itertools.product(grid_points, samples):
        values = {**point, **sample}
        scope = {**study.fixed, **values}
        error = None
        for name, expression in study.derived.items():
            try:
                scope[name] = values[name] = expression.evaluate(scope)
            except ExpressionError as exc:
                values[name] = float("nan")
                error = error or f"[derived] {name}: {exc}"
        result.append((values, error))
    return result


def expand(study: Study, mechanisms: dict[str, int]) -> list[Run]:
    """All runs of the study, mechanism outermost; run_id is the position in this list."""
    parameter_sets = cases(study)
    runs = []
    for mechanism in study.mechanisms:
        for case, (values, error) in enumerate(parameter_sets):
            settings = {**study.fixed, **{n: v for n, v in values.items() if n not in study.auxiliary}}
            runs.append(Run(len(runs), case, mechanism, mechanisms[mechanism], values, settings, error))
    return runs
