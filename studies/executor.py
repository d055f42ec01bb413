"""Client side: run the batches serially in this process, or on a Dask cluster.

Both paths call the same `runner.run_batch` on the same deterministic list of runs, so
their results are identical; the serial path is the reference the tests compare against
and starts no cluster.

On Dask the FMU travels once per worker, as bytes inside a WorkerPlugin that writes it to
the worker's local directory when the worker starts (or joins later): workers need no
shared file system. Runs are submitted in batches because a run costs about a
millisecond, less than the scheduler's per-task overhead; the auto batch size gives each
worker a few tasks, enough for load balancing and a moving progress bar.
"""

from __future__ import annotations

import logging
import math
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from distributed import Client, LocalCluster, as_completed
from distributed.diagnostics.plugin import WorkerPlugin
from tqdm import tqdm

from studies import runner
from studies.model import Model
from studies.runner import Settings
from studies.sampling import Run

SERIAL = "serial"
TASKS_PER_WORKER = 4
MAX_AUTO_BATCH = 250
# No dashboard, and the scheduler's health endpoint on a free port rather than 8787,
# which another cluster on the machine may hold.
QUIET_SCHEDULER = {"dashboard_address": ":0"}


def auto_batch_size(n_runs: int, n_workers: int) -> int:
    """About TASKS_PER_WORKER tasks per worker, at most MAX_AUTO_BATCH runs each."""
    return max(1, min(MAX_AUTO_BATCH, math.ceil(n_runs / (TASKS_PER_WORKER * max(1, n_workers)))))


def batches(runs: list[Run], size: int) -> list[list[Run]]:
    return [runs[i : i + size] for i in range(0, len(runs), size)]


def execute(
    model: Model,
    runs: list[Run],
    settings: Settings,
    scheduler: str | None = None,
    workers: int | None = None,
    batch_size: int | None = None,
    progress: bool = True,
) -> list[dict]:
    """Run everything; return one result row per run, ordered by run_id.

    scheduler: "serial" (this process, no Dask), None (a LocalCluster of `workers`
    processes, default all cores, one thread each) or a scheduler address
    ("tcp://host:port") of a running cluster.
    """
    if scheduler == SERIAL:
        rows = _execute_serial(model, runs, settings, batch_size or 1, progress)
    else:
        with _client(scheduler, workers) as client:
            rows = execute_on_client(client, model, runs, settings, batch_size, progress)
    return sorted(rows, key=lambda row: row["run_id"])


def _progress(total: int, enabled: bool) -> tqdm:
    return tqdm(total=total, unit="run", disable=not enabled, dynamic_ncols=True)


def _execute_serial(model, runs, settings, batch_size, progress) -> list[dict]:
    runner.register_fmu(model.key, str(model.path))
    rows = []
    with _progress(len(runs), progress) as bar:
        for batch in batches(runs, batch_size):
            rows += runner.run_batch(model.key, batch, settings)
            bar.update(len(batch))
    return rows


@contextmanager
def _client(scheduler: str | None, workers: int | None) -> Iterator:
    """A client of the given cluster, or of a LocalCluster that lives as long as the client."""
    if scheduler is not None:
        with Client(scheduler) as client:
            yield client
        return
    with LocalCluster(
        n_workers=workers or os.cpu_count() or 1,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        scheduler_kwargs=QUIET_SCHEDULER,
        silence_logs=logging.ERROR,
    ) as cluster, Client(cluster) as client:
        yield client


def execute_on_client(client, model, runs, settings, batch_size=None, progress=False) -> list[dict]:
    """Run the batches on the client's cluster (unordered rows; the FMU is shipped first)."""
    client.register_plugin(ShipFmu(model.key, Path(model.path).read_bytes()), name=f"raildrive-fmu-{model.key}")
    n_workers = len(client.scheduler_info().get("workers", {})) or 1
    size = batch_size or auto_batch_size(len(runs), n_workers)
    futures = {
        client.submit(runner.run_batch, model.key, batch, settings, pure=False): batch
        for batch in batches(runs, size)
    }
    rows = []
    with _progress(len(runs), progress) as bar:
        for future in as_completed(futures):
            batch = futures[future]
            try:
                rows += future.result()
            except Exception as exc:  # a worker died (e.g. the FMU crashed the process)
                message = f"batch lost: {type(exc).__name__}: {exc}"
                rows += [{"run_id": r.run_id, "status": "failed", "error": message} for r in batch]
            bar.update(len(batch))
    return rows


class ShipFmu(WorkerPlugin):
    """Carries the FMU's bytes to each worker once and registers the local copy there."""

    def __init__(self, key: str, data: bytes):
        self.key = key
        self.data = data

    def setup(self, worker) -> None:
        path = Path(worker.local_directory) / f"RailDrive-{self.key}.fmu"
        path.write_bytes(self.data)
        runner.register_fmu(self.key, str(path), workdir=worker.local_directory)
