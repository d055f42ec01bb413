"""A study from file to results: load, expand, execute, tabulate, write, summarise, plot.

The CLI is a thin shell over these functions, and the tests call them directly.
"""

from __future__ import annotations

from pathlib import Path

import pyarrow as pa

from studies import executor, plots, results
from studies.model import Model
from studies.runner import Settings
from studies.sampling import expand
from studies.schema import Study


def settings(study: Study) -> Settings:
    profile = study.profile
    return Settings(
        stop_time=study.stop_time,
        step=study.step,
        event_time_resolution=study.event_time_resolution,
        tolerance=study.tolerance,
        selector=profile.selector,
        real_outputs=profile.real_outputs,
        integer_outputs=profile.integer_outputs,
        counters=profile.counters,
    )


def with_metrics(row: dict, study: Study) -> dict:
    """A worker's raw row (final outputs, the first and last counted events) with the
    profile's metrics."""
    if row["status"] != "ok":
        return row
    return {**row, **study.profile.compute(row["outputs"], row["events"])}


def run_study(
    study: Study,
    model: Model,
    scheduler: str | None = None,
    workers: int | None = None,
    batch_size: int | None = None,
    progress: bool = False,
    timeout: float = executor.DEFAULT_TIMEOUT,
) -> pa.Table:
    """Execute every run of the study (see executor.execute for the scheduler choices and
    the ClusterError raised before any run when the cluster cannot run the study)."""
    runs = expand(study, model.mechanisms)
    rows = executor.execute(model, runs, settings(study), scheduler, workers, batch_size, progress, timeout)
    return results.build_table(study, model, runs, [with_metrics(row, study) for row in rows])


def write_outputs(
    table: pa.Table, study: Study, model: Model, out_dir: Path, figures: bool = True
) -> tuple[list[Path], str]:
    """Results (Parquet, CSV), the study file, the summary and (if `figures`) the figures
    into out_dir."""
    out_dir = Path(out_dir)
    paths = results.write(table, out_dir, study.name)
    text = results.summary(table, study)
    (out_dir / f"{study.name}.toml").write_text(study.text)
    (out_dir / f"{study.name}_summary.txt").write_text(text + "\n")
    paths += [out_dir / f"{study.name}.toml", out_dir / f"{study.name}_summary.txt"]
    if figures:
        paths += plots.write_plots(table, study, model, out_dir)
    return paths, text
