"""The study file: a small TOML schema, validated against the FMU before anything runs.

A typo in a parameter name would otherwise silently leave the FMU at its default and
produce a plausible but wrong study, so every name is checked against the FMU's
modelDescription.xml, every range and distribution is checked for sense, and all problems
are reported together with the table and key they belong to. The schema is documented in
studies/README.md.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from studies.expressions import Expression, ExpressionError
from studies.model import Model
from studies.profiles import DEFAULT_FMU_NAME, PROFILES, Profile

TABLES = ("study", "run", "parameters", "inputs", "grid", "monte_carlo", "derived", "plot")

# Distribution name -> its parameters, in the order numpy takes them.
DISTRIBUTIONS = {
    "normal": ("mean", "sd"),
    "uniform": ("low", "high"),
    "triangular": ("low", "mode", "high"),
}

# Result columns that a study variable must not shadow.
RESERVED_COLUMNS = ("run_id", "case", "mechanism", "status", "error")

DEFAULT_STEP = 1.0  # s: communication step; cost is per run, not per step (see runner.py)
# s (RailDrive: [run] slip_time_resolution). 0.1 ms: the rates over the cycle read the
# cumulative outputs at the bracket's end, and a slip's work grows as the square of the time
# since its onset, so at 0.1 ms each end of the cycle is off by about 0.01 J (at 1 ms: 1 J,
# of about 450 J per RailDrive slip). A bracket costs one fmi2DoStep per halving.
DEFAULT_EVENT_TIME_RESOLUTION = 1e-4


class StudyError(ValueError):
    """A study file that cannot be run; the message lists every problem found."""


@dataclass(frozen=True)
class Distribution:
    """A named distribution with its parameters (checked when the study is loaded)."""

    kind: str
    params: dict[str, float]


@dataclass(frozen=True)
class MonteCarlo:
    seed: int
    samples: int
    variables: dict[str, Distribution]


@dataclass(frozen=True)
class Study:
    """A validated study: everything needed to expand it into runs."""

    name: str
    profile: Profile  # the FMU the study runs ([study] fmu) and its metrics
    description: str
    text: str  # the TOML source, stored with the results for reproducibility
    stop_time: float
    step: float
    event_time_resolution: float  # [run] <profile.event_time_key>, e.g. slip_time_resolution
    tolerance: float | None
    mechanisms: tuple[str, ...]
    fixed: dict[str, float]  # [parameters] and [inputs]: the same value in every run
    grid: dict[str, tuple[float, ...]]
    monte_carlo: MonteCarlo | None
    derived: dict[str, Expression]
    metrics: tuple[str, ...]
    plot_x: str | None
    plot_metrics: tuple[str, ...]
    auxiliary: frozenset[str]  # grid/Monte Carlo names that only [derived] expressions read

    @property
    def varying(self) -> tuple[str, ...]:
        """Names that change from run to run, in column order: grid, Monte Carlo, derived."""
        mc = tuple(self.monte_carlo.variables) if self.monte_carlo else ()
        return (*self.grid, *mc, *self.derived)


def load_study(path: str | Path, model: Model) -> Study:
    """Read and validate a study file."""
    path = Path(path)
    return parse_study(_read(path), model, name=path.stem, source=str(path))


def _read(path: Path) -> str:
    try:
        return path.read_text()
    except OSError as exc:
        raise StudyError(f"{path}: cannot read: {exc.strerror}") from None


def study_profile(path: str | Path) -> Profile:
    """The FMU a study file names in [study] fmu (default RailDrive), read before the FMU
    is loaded (the rest of the file is validated against that FMU)."""
    path = Path(path)
    try:
        data = tomllib.loads(_read(path))
    except tomllib.TOMLDecodeError as exc:
        raise StudyError(f"{path}: not valid TOML: {exc}") from None
    head = data.get("study", {})
    name = head.get("fmu", DEFAULT_FMU_NAME) if isinstance(head, dict) else DEFAULT_FMU_NAME
    if name not in PROFILES:
        raise StudyError(f"{path}: 1 problem(s):\n  - [study] fmu: unknown FMU {name!r}; known: {', '.join(PROFILES)}")
    return PROFILES[name]


def parse_study(text: str, model: Model, name: str = "study", source: str = "<study>") -> Study:
    """Validate study TOML text against the model; raise StudyError listing all problems."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise StudyError(f"{source}: not valid TOML: {exc}") from None
    checker = _Checker(model)
    study = checker.study(data, text, name)
    if checker.problems:
        lines = "\n".join(f"  - {p}" for p in checker.problems)
        raise StudyError(f"{source}: {len(checker.problems)} problem(s):\n{lines}")
    return study


def _a(noun: str) -> str:
    return f"an {noun}" if noun[0] in "aeiou" else f"a {noun}"


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


class _Checker:
    """Collects every problem instead of stopping at the first, so one edit fixes them all."""

    def __init__(self, model: Model):
        self.model = model
        self.profile = model.profile
        self.metrics = model.profile.metrics
        self.selector = model.profile.selector
        self.problems: list[str] = []

    def problem(self, where: str, message: str) -> None:
        self.problems.append(f"{where}: {message}")

    def table(self, data: dict, name: str) -> dict:
        value = data.get(name, {})
        if not isinstance(value, dict):
            self.problem(f"[{name}]", "must be a table")
            return {}
        return value

    def keys(self, table: dict, name: str, allowed: tuple[str, ...]) -> None:
        for key in table:
            if key not in allowed:
                self.problem(f"[{name}] {key}", f"unknown key; allowed: {', '.join(allowed)}")

    def number(self, where: str, value: Any, positive: bool = False) -> float | None:
        if not _is_number(value):
            self.problem(where, f"must be a finite number, got {value!r}")
            return None
        if positive and value <= 0:
            self.problem(where, f"must be > 0, got {value!r}")
            return None
        return float(value)

    def name_list(self, where: str, value: Any, known: dict | tuple, what: str) -> tuple[str, ...]:
        if not isinstance(value, list) or not value or not all(isinstance(v, str) for v in value):
            self.problem(where, f"must be a non-empty list of {what} names")
            return ()
        for v in value:
            if v not in known:
                self.problem(where, f"unknown {what} {v!r}; known: {', '.join(known)}")
        if len(set(value)) != len(value):
            self.problem(where, "lists a name twice")
        return tuple(v for v in value if v in known)

    # --- tables -------------------------------------------------------------------------

    def study(self, data: dict, text: str, default_name: str) -> Study:
        for key in data:
            if key not in TABLES:
                self.problem(f"[{key}]", f"unknown table; allowed: {', '.join(TABLES)}")
        head = self.table(data, "study")
        self.keys(head, "study", ("name", "fmu", "description", "stop_time", "mechanisms", "metrics"))
        run = self.table(data, "run")
        resolution_key = self.profile.event_time_key
        self.keys(run, "run", ("step", resolution_key, "tolerance"))
        fmu = head.get("fmu", DEFAULT_FMU_NAME)
        if fmu != self.profile.name:
            self.problem("[study] fmu", f"names {fmu!r}, but the FMU given is {self.profile.name!r} "
                         f"(known: {', '.join(PROFILES)})")

        name = head.get("name", default_name)
        if not isinstance(name, str) or not name or any(c in name for c in "/\\"):
            self.problem("[study] name", f"must be a non-empty file-name-safe string, got {name!r}")
            name = default_name
        description = head.get("description", "")
        if not isinstance(description, str):
            self.problem("[study] description", "must be a string")
            description = ""

        stop_time = self.model.default_stop_time
        if "stop_time" in head or stop_time is None:
            stop_time = self.number("[study] stop_time", head.get("stop_time"), positive=True)
        mechanisms = tuple(self.model.mechanisms)
        if "mechanisms" in head:
            mechanisms = self.name_list(
                "[study] mechanisms", head["mechanisms"], self.model.mechanisms, "mechanism"
            )
        metrics = tuple(self.metrics)
        if "metrics" in head:
            metrics = self.name_list("[study] metrics", head["metrics"], self.metrics, "metric")

        step = self.number("[run] step", run.get("step", DEFAULT_STEP), positive=True)
        resolution = self.number(
            f"[run] {resolution_key}",
            run.get(resolution_key, DEFAULT_EVENT_TIME_RESOLUTION),
            positive=True,
        )
        if step and resolution and resolution > step:
            self.problem(f"[run] {resolution_key}", f"must not exceed step ({step} s)")
        tolerance = None
        if "tolerance" in run:
            tolerance = self.number("[run] tolerance", run["tolerance"], positive=True)

        fixed = {
            **self.fixed(self.table(data, "parameters"), "parameters", "parameter"),
            **self.fixed(self.table(data, "inputs"), "inputs", "input"),
        }
        grid = self.grid(self.table(data, "grid"))
        monte_carlo = self.monte_carlo(data)
        derived = self.derived(self.table(data, "derived"), fixed, grid, monte_carlo)
        self.sections_disjoint(data)
        self.auxiliary(grid, monte_carlo, derived)
        plot_x, plot_metrics = self.plot(self.table(data, "plot"), grid, metrics)

        return Study(
            name=name,
            profile=self.profile,
            description=description,
            text=text,
            stop_time=stop_time or 0.0,
            step=step or DEFAULT_STEP,
            event_time_resolution=resolution or DEFAULT_EVENT_TIME_RESOLUTION,
            tolerance=tolerance,
            mechanisms=mechanisms,
            fixed=fixed,
            grid=grid,
            monte_carlo=monte_carlo,
            derived=derived,
            metrics=metrics,
            plot_x=plot_x,
            plot_metrics=plot_metrics,
            auxiliary=frozenset(n for n in (*grid, *(monte_carlo.variables if monte_carlo else ()))
                                if n not in self.model.variables),
        )

    def settable(self, where: str, name: str, causality: str | None = None) -> bool:
        """Is `name` a Real model variable a study may set (of `causality`, if given)?"""
        variable = self.model.variables.get(name)
        if name == self.selector:
            self.problem(where, f"set the {name} with [study] mechanisms = [...]")
            return False
        if variable is None:
            return False
        wanted = (causality,) if causality else ("parameter", "input")
        if variable.causality not in wanted:
            if variable.settable:
                other = "parameters" if variable.causality == "parameter" else "inputs"
                self.problem(where, f"is {_a(variable.causality)} of the FMU: put it in [{other}]")
            else:
                self.problem(where, f"is {_a(variable.causality)} of the FMU and cannot be set")
            return False
        if variable.type != "Real":
            self.problem(where, f"is of type {variable.type}; only Real variables can be set")
            return False
        return True

    def names(self, *causalities: str) -> list[str]:
        """Names a study may set, for error messages (the mechanism has its own key)."""
        return [n for c in causalities for n in self.model.names(c) if n != self.selector]

    def unknown(self, where: str, name: str, causality: str) -> None:
        valid = self.names(causality)
        self.problem(where, f"unknown {causality} {name!r}; the FMU's {causality}s: {', '.join(valid)}")

    def fixed(self, table: dict, section: str, causality: str) -> dict[str, float]:
        values = {}
        for name, value in table.items():
            where = f"[{section}] {name}"
            if name not in self.model.variables and name != self.selector:
                self.unknown(where, name, causality)
            elif self.settable(where, name, causality):
                number = self.number(where, value)
                if number is not None:
                    values[name] = number
        return values

    def grid(self, table: dict) -> dict[str, tuple[float, ...]]:
        grid = {}
        for name, spec in table.items():
            where = f"[grid] {name}"
            self.variable_name(where, name)
            values = self.grid_values(where, spec)
            if values:
                grid[name] = values
        return grid

    def grid_values(self, where: str, spec: Any) -> tuple[float, ...]:
        if isinstance(spec, list):
            if not spec or not all(_is_number(v) for v in spec):
                self.problem(where, f"a list of values must be non-empty finite numbers, got {spec!r}")
                return ()
            return tuple(float(v) for v in spec)
        if not isinstance(spec, dict) or set(spec) != {"from", "to", "n"}:
            self.problem(where, "must be a range {from = ..., to = ..., n = ...} or a list of values")
            return ()
        start, stop, n = spec["from"], spec["to"], spec["n"]
        if not (_is_number(start) and _is_number(stop)):
            self.problem(where, f"from and to must be finite numbers, got {start!r}, {stop!r}")
            return ()
        if not isinstance(n, int) or isinstance(n, bool) or n < 1:
            self.problem(where, f"n must be an integer >= 1, got {n!r}")
            return ()
        if n == 1:
            if start != stop:
                self.problem(where, "n = 1 needs from == to (or give a list of values)")
                return ()
            return (float(start),)
        if not start < stop:
            self.problem(where, f"from must be < to, got from = {start!r}, to = {stop!r}")
            return ()
        # Endpoints exact, interior points evenly spaced (what numpy.linspace gives).
        return tuple(
            float(stop) if i == n - 1 else start + (stop - start) * i / (n - 1) for i in range(n)
        )

    def monte_carlo(self, data: dict) -> MonteCarlo | None:
        if "monte_carlo" not in data:
            return None
        table = self.table(data, "monte_carlo")
        seed, samples = table.get("seed"), table.get("samples")
        if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
            self.problem("[monte_carlo] seed", f"must be an integer >= 0 (required), got {seed!r}")
        if not isinstance(samples, int) or isinstance(samples, bool) or samples < 1:
            self.problem("[monte_carlo] samples", f"must be an integer >= 1 (required), got {samples!r}")
        variables = {}
        for name, spec in table.items():
            if name in ("seed", "samples"):
                continue
            where = f"[monte_carlo] {name}"
            self.variable_name(where, name)
            distribution = self.distribution(where, spec)
            if distribution:
                variables[name] = distribution
        if all(name in ("seed", "samples") for name in table):
            self.problem("[monte_carlo]", "names no variable to sample")
        return MonteCarlo(seed if isinstance(seed, int) else 0, samples if isinstance(samples, int) else 1, variables)

    def distribution(self, where: str, spec: Any) -> Distribution | None:
        if not isinstance(spec, dict) or "dist" not in spec:
            self.problem(where, 'must be a table {dist = "normal", mean = ..., sd = ...}')
            return None
        kind = spec["dist"]
        if not isinstance(kind, str) or kind not in DISTRIBUTIONS:
            known = "; ".join(f"{k} ({', '.join(p)})" for k, p in DISTRIBUTIONS.items())
            self.problem(where, f"unknown distribution {kind!r}; known: {known}")
            return None
        names = DISTRIBUTIONS[kind]
        given = set(spec) - {"dist"}
        if given != set(names):
            self.problem(where, f"{kind} takes exactly {', '.join(names)}, got {', '.join(sorted(given)) or 'nothing'}")
            return None
        params = {}
        for p in names:
            value = self.number(f"{where}.{p}", spec[p])
            if value is None:
                return None
            params[p] = value
        if kind == "normal" and params["sd"] <= 0:
            self.problem(where, f"sd must be > 0, got {params['sd']}")
        elif kind in ("uniform", "triangular") and not params["low"] < params["high"]:
            self.problem(where, f"low must be < high, got {params['low']}, {params['high']}")
        elif kind == "triangular" and not params["low"] <= params["mode"] <= params["high"]:
            self.problem(where, f"mode must lie in [low, high], got {params['mode']}")
        else:
            return Distribution(kind, params)
        return None

    def variable_name(self, where: str, name: str) -> None:
        """A swept or sampled name is a settable model variable or an auxiliary study variable."""
        if name in self.model.variables:
            self.settable(where, name)
        elif name in RESERVED_COLUMNS or name in self.metrics:
            self.problem(where, f"{name!r} is a result column and cannot name a study variable")
        elif not name.isidentifier():
            self.problem(where, f"{name!r} is not a model variable, nor a valid auxiliary name")

    def derived(self, table: dict, fixed: dict, grid: dict, mc: MonteCarlo | None) -> dict[str, Expression]:
        readable = set(fixed) | set(grid) | set(mc.variables if mc else ())
        derived = {}
        for name, text in table.items():
            where = f"[derived] {name}"
            if name not in self.model.variables and name != self.selector:
                self.problem(where, f"unknown variable {name!r}; [derived] sets parameters or inputs of the FMU: "
                             f"{', '.join(self.names('parameter', 'input'))}")
                continue
            if not self.settable(where, name):
                continue
            try:
                expression = Expression(text)
            except ExpressionError as exc:
                self.problem(where, str(exc))
                continue
            missing = sorted(expression.names - readable)
            if missing:
                self.problem(
                    where,
                    f"reads undefined name(s) {', '.join(missing)}; an expression can read grid and "
                    "Monte Carlo variables, fixed parameters and inputs, and derived values defined above it",
                )
            derived[name] = expression
            readable.add(name)
        return derived

    def sections_disjoint(self, data: dict) -> None:
        seen: dict[str, str] = {}
        for section in ("parameters", "inputs", "grid", "monte_carlo", "derived"):
            table = data.get(section)
            if not isinstance(table, dict):
                continue
            for name in table:
                if section == "monte_carlo" and name in ("seed", "samples"):
                    continue
                if name in seen:
                    self.problem(f"[{section}] {name}", f"is already given in [{seen[name]}]")
                else:
                    seen[name] = section

    def auxiliary(self, grid: dict, mc: MonteCarlo | None, derived: dict[str, Expression]) -> None:
        """An auxiliary (non-model) variable that no expression reads is almost surely a typo."""
        read = set().union(*(e.names for e in derived.values()))
        for section, names in (("grid", grid), ("monte_carlo", mc.variables if mc else {})):
            for name in names:
                if name not in self.model.variables and name not in read and name.isidentifier():
                    self.problem(
                        f"[{section}] {name}",
                        f"unknown variable {name!r}: not a parameter or input of the FMU "
                        f"({', '.join(self.names('parameter', 'input'))}), and no [derived] expression reads it",
                    )

    def plot(self, table: dict, grid: dict, metrics: tuple[str, ...]) -> tuple[str | None, tuple[str, ...]]:
        self.keys(table, "plot", ("x", "metrics"))
        x = table.get("x", next(iter(grid), None))
        if "x" in table and x not in grid:
            self.problem("[plot] x", f"must be a [grid] variable ({', '.join(grid) or 'none'}), got {x!r}")
            x = next(iter(grid), None)
        if "metrics" in table:
            chosen = self.name_list("[plot] metrics", table["metrics"], metrics, "kept metric")
        else:
            chosen = tuple(m for m in self.profile.key_metrics if m in metrics) or metrics[:4]
        return x, chosen
