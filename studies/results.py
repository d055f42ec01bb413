"""The result table (one row per run), its files, and the per-mechanism summary.

Columns: run_id, case, mechanism, the varying study values (grid, Monte Carlo, derived),
status ("ok" / "failed"), error (the FMU's message for a failed run), then the kept
metrics (null for failed runs). The study's TOML text, the FMU's SHA-256 and the fixed
values go into the Parquet schema metadata, so a result file says what produced it.
"""

from __future__ import annotations

import json
import math
from collections import Counter
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv
import pyarrow.parquet as pq

from studies.model import Model
from studies.sampling import Run
from studies.schema import Study


def build_table(study: Study, model: Model, runs: list[Run], rows: list[dict]) -> pa.Table:
    """Join the runs' inputs with their result rows (both ordered by run_id)."""
    metrics = study.profile.metrics
    by_id = {row["run_id"]: row for row in rows}
    ordered = [by_id[run.run_id] for run in runs]
    columns = {
        "run_id": pa.array([r.run_id for r in runs], pa.int64()),
        "case": pa.array([r.case for r in runs], pa.int64()),
        "mechanism": pa.array([r.mechanism for r in runs], pa.string()),
    }
    for name in study.varying:
        columns[name] = pa.array([r.values[name] for r in runs], pa.float64())
    columns["status"] = pa.array([row["status"] for row in ordered], pa.string())
    columns["error"] = pa.array([row["error"] for row in ordered], pa.string())
    for name in study.metrics:
        kind = pa.int64() if metrics[name].integer else pa.float64()
        columns[name] = pa.array([row.get(name) for row in ordered], kind)
    metadata = {
        "study": study.text,
        "study_name": study.name,
        "fmu": study.profile.name,
        "fmu_sha256": model.sha256,
        "fixed": json.dumps(study.fixed),
        "units": json.dumps({m: metrics[m].unit for m in study.metrics}),
    }
    return pa.table(columns).replace_schema_metadata(metadata)


def write(table: pa.Table, out_dir: Path, name: str) -> list[Path]:
    """Write `name`.parquet and `name`.csv into out_dir; return their paths."""
    out_dir.mkdir(parents=True, exist_ok=True)
    parquet, csv = out_dir / f"{name}.parquet", out_dir / f"{name}.csv"
    pq.write_table(table, parquet)
    pyarrow.csv.write_csv(table, csv)
    return [parquet, csv]


def _stats(values: np.ndarray) -> tuple[float, float, float]:
    finite = values[np.isfinite(values)]
    if finite.size == 0:
        return (math.nan,) * 3
    return float(finite.mean()), float(np.percentile(finite, 95)), float(finite.max())


def summary(table: pa.Table, study: Study) -> str:
    """Per mechanism: run and failure counts, then mean / p95 / max of the key metrics.

    Statistics are over the successful runs with a finite value (first_slip_time is NaN
    for a run that never slipped, per-km values for a vehicle that never moved).
    """
    metrics = study.profile.metrics
    mechanisms = table.column("mechanism").to_pylist()
    ok = np.array([s == "ok" for s in table.column("status").to_pylist()])
    header = ["metric"]
    counts = ["runs (failed)"]
    cells: dict[str, list[str]] = {m: [metrics[m].label()] for m in study.profile.key_metrics if m in study.metrics}
    for mechanism in study.mechanisms:
        rows = np.array([m == mechanism for m in mechanisms])
        header += [f"{mechanism} mean", "p95", "max"]
        counts += [f"{rows.sum()} ({(rows & ~ok).sum()})", "", ""]
        for name in cells:
            scale = metrics[name].display_scale
            values = np.array(table.column(name).to_pylist(), dtype=float)[rows & ok] * scale
            cells[name] += [f"{v:.4g}" if math.isfinite(v) else "-" for v in _stats(values)]
    lines = [header, counts, *cells.values()]
    widths = [max(len(line[i]) for line in lines) for i in range(len(header))]
    text = ["  ".join(c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(line, widths)))
            for line in lines]
    text.insert(1, "-" * len(text[0]))
    return "\n".join(text)


def failures(table: pa.Table, limit: int = 3) -> str:
    """A note on failed runs for the console: how many, and the most frequent messages."""
    errors = [e for s, e in zip(table.column("status").to_pylist(), table.column("error").to_pylist()) if s == "failed"]
    if not errors:
        return ""
    lines = [f"{len(errors)} run(s) failed (see the error column); most frequent messages:"]
    lines += [f"  {n} x {message}" for message, n in Counter(errors).most_common(limit)]
    return "\n".join(lines)
