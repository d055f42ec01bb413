"""Client side: run the batches serially in this process, or on a Dask cluster.

Both paths call the same runner code on the same deterministic list of runs, so their
results are identical; the serial path is the reference the tests compare against and
starts no cluster.

What a cluster needs. The task code is `studies.runner`, shipped by value: cloudpickle
pickles its functions and classes with their code, so the scheduler and the workers need
the third-party packages only (dask and distributed everywhere; fmpy and numpy on the
workers, at the client's versions), not this repository. Dask's own pickling tries plain
pickle first, which would send `studies.runner.run_batch_on_worker` by reference, so each
task goes out wrapped in `ByValue`, which always pickles by value.

Before the first batch, `prepare` checks the cluster and fails with one `ClusterError`
line that says what is wrong and what to do: the scheduler must answer and have a worker
within the timeout, the versions that matter must match (`check_versions`), the FMU is
shipped, and a probe (one short run with the FMU's default values on every worker, sent
through the scheduler like the batches) must succeed. An environment problem then costs
seconds and gives one message, not a table of identical failures.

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
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import replace
from functools import partial
from pathlib import Path

import cloudpickle
from distributed import Client, LocalCluster, as_completed, wait
from tqdm import tqdm

from studies import runner
from studies.model import Model
from studies.runner import Job, Settings
from studies.sampling import Run

SERIAL = "serial"
TASKS_PER_WORKER = 4
MAX_AUTO_BATCH = 250
DEFAULT_TIMEOUT = 30.0  # s: to reach the scheduler, for a worker to join, for the probe
# No dashboard, and the scheduler's health endpoint on a free port rather than 8787,
# which another cluster on the machine may hold.
QUIET_SCHEDULER = {"dashboard_address": ":0"}
LOST = "batch lost"  # starts the error of the runs of a batch whose task failed (not the FMU)
CLUSTER_DOCS = "studies/README.md, 'On a multi-node Dask cluster'"

cloudpickle.register_pickle_by_value(runner)


class ClusterError(RuntimeError):
    """The cluster cannot run the study; one line: what is wrong and what to do."""


class ByValue:
    """Pickles `obj` with cloudpickle (by value for `studies.runner`), whatever pickler
    Dask picks; unpickles as `obj` itself, with nothing but the standard library."""

    def __init__(self, obj):
        self.obj = obj

    def __call__(self, *args, **kwargs):
        return self.obj(*args, **kwargs)

    def __reduce__(self):
        return (cloudpickle.loads, (cloudpickle.dumps(self.obj),))


def auto_batch_size(n_runs: int, n_workers: int) -> int:
    """About TASKS_PER_WORKER tasks per worker, at most MAX_AUTO_BATCH runs each."""
    return max(1, min(MAX_AUTO_BATCH, math.ceil(n_runs / (TASKS_PER_WORKER * max(1, n_workers)))))


def batches(items: list, size: int) -> list[list]:
    return [items[i : i + size] for i in range(0, len(items), size)]


def jobs(model: Model, runs: list[Run]) -> list[Job]:
    """What the workers get of each run: plain values, no `studies` classes."""
    return [Job(r.run_id, r.mechanism_value, dict(r.settings), r.error) for r in runs]


def execute(
    model: Model,
    runs: list[Run],
    settings: Settings,
    scheduler: str | None = None,
    workers: int | None = None,
    batch_size: int | None = None,
    progress: bool = True,
    timeout: float = DEFAULT_TIMEOUT,
) -> list[dict]:
    """Run everything; return one raw result row per run, ordered by run_id.

    scheduler: "serial" (this process, no Dask), None (a LocalCluster of `workers`
    processes, default all cores, one thread each) or a scheduler address
    ("tcp://host:port") of a running cluster. Raises ClusterError before any run if the
    cluster cannot run the study.
    """
    if scheduler == SERIAL:
        rows = _execute_serial(model, runs, settings, batch_size or 1, progress)
    else:
        with _client(scheduler, workers, timeout) as client:
            rows = execute_on_client(client, model, runs, settings, batch_size, progress, timeout)
    return sorted(rows, key=lambda row: row["run_id"])


def _progress(total: int, enabled: bool) -> tqdm:
    return tqdm(total=total, unit="run", disable=not enabled, dynamic_ncols=True)


def _execute_serial(model, runs, settings, batch_size, progress) -> list[dict]:
    files = runner.FmuFiles(str(model.path))
    rows = []
    try:
        with _progress(len(runs), progress) as bar:
            for batch in batches(jobs(model, runs), batch_size):
                rows += files.run_batch(batch, settings)
                bar.update(len(batch))
    finally:
        files.close()
    return rows


@contextmanager
def _client(scheduler: str | None, workers: int | None, timeout: float) -> Iterator:
    """A client of the given cluster, or of a LocalCluster that lives as long as the client."""
    if scheduler is not None:
        try:
            client = Client(scheduler, timeout=timeout)
        except (OSError, TimeoutError, ValueError) as exc:
            raise ClusterError(
                f"cannot reach a Dask scheduler at {scheduler} within {timeout:g} s ({_one_line(exc)}); "
                f"start one there with `dask scheduler --port PORT`, or check the address and the firewall"
            ) from None
        with client:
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


def execute_on_client(client, model, runs, settings, batch_size=None, progress=False, timeout=DEFAULT_TIMEOUT):
    """Check the cluster, ship the FMU, probe, then run the batches (unordered rows)."""
    name = prepare(client, model, settings, timeout)
    try:
        return run_batches(client, model, runs, settings, batch_size, progress)
    finally:
        try:
            client.unregister_worker_plugin(name)  # a long-lived scheduler keeps no stale FMU
        except Exception:
            pass


def run_batches(client, model, runs, settings, batch_size=None, progress=False) -> list[dict]:
    """The batches on a prepared cluster (see prepare); unordered rows."""
    n_workers = len(client.scheduler_info().get("workers", {})) or 1
    size = batch_size or auto_batch_size(len(runs), n_workers)
    futures = {
        _submit(client, model, batch, settings, f"study-batch-{batch[0].run_id}"): batch
        for batch in batches(jobs(model, runs), size)
    }
    rows = []
    with _progress(len(runs), progress) as bar:
        for future in as_completed(futures):
            batch = futures[future]
            try:
                rows += future.result()
            except Exception as exc:  # a worker died (e.g. the FMU crashed the process)
                message = f"{LOST}: {type(exc).__name__}: {_one_line(exc)}"
                rows += [{"run_id": job.run_id, "status": "failed", "error": message} for job in batch]
            bar.update(len(batch))
    return rows


def _submit(client, model, batch, settings, key, **where):
    task = partial(runner.run_batch_on_worker, model.key, batch, settings)
    return client.submit(ByValue(task), key=f"{key}-{uuid.uuid4().hex[:8]}", pure=False, **where)


def prepare(client, model: Model, settings: Settings, timeout: float = DEFAULT_TIMEOUT) -> str:
    """Everything before the first batch; returns the FMU plugin's name. Raises ClusterError."""
    address = client.scheduler.address
    try:
        client.wait_for_workers(1, timeout=timeout)
    except TimeoutError:
        raise ClusterError(
            f"no Dask worker joined the scheduler at {address} within {timeout:g} s; start workers with "
            f"`dask worker {address} --nthreads 1` (see {CLUSTER_DOCS})"
        ) from None
    check_versions(client)
    name = runner.plugin_name(model.key)
    responses = client.register_plugin(runner.ShipFmu(model.key, Path(model.path).read_bytes()), name=name)
    for worker, response in (responses or {}).items():
        if isinstance(response, dict) and response.get("status") == "error":
            raise ClusterError(f"the FMU could not be shipped to worker {worker}: {_one_line(response.get('exception'))}")
    probe(client, model, settings, timeout)
    return name


# Packages whose versions must match the client's (where: s = scheduler, w = workers).
# The scheduler unpickles the tasks, whose code travels by value: Python (major.minor) and
# cloudpickle must match there too. fmpy and numpy run the FMU on the workers. Other
# differences Dask reports (msgpack, tornado, toolz, lz4) are printed as a warning.
MUST_MATCH = {"python": "sw", "dask": "sw", "distributed": "sw", "cloudpickle": "sw", "fmpy": "w", "numpy": "w"}


def check_versions(client) -> list[str]:
    """Raise ClusterError naming every mismatch of MUST_MATCH; return other differences."""
    versions = client.get_versions(packages=["fmpy", "numpy"])
    mine = _packages(versions["client"])
    nodes = [("scheduler", _packages(versions["scheduler"]), "s")]
    nodes += [(f"worker {w}", _packages(v), "w") for w, v in sorted(versions["workers"].items())]
    problems, warnings = [], []
    for package in sorted({p for _, found, _ in nodes for p in found} | set(mine)):
        for node, found, kind in nodes:
            theirs, ours = found.get(package), mine.get(package)
            if theirs == ours:
                continue
            if kind in MUST_MATCH.get(package, ""):
                problems.append(f"{node} has {package} {theirs or 'not installed'}, this client {ours or 'none'}")
            elif package in ("lz4", "msgpack", "tornado", "toolz"):
                warnings.append(f"{node} has {package} {theirs or 'not installed'}, this client {ours or 'none'}")
    if problems:
        raise ClusterError(
            f"version mismatch: {'; '.join(problems)}; give the scheduler and the workers the client's "
            f"Python {mine.get('python')} and `{_pip_install()}` (see {CLUSTER_DOCS})"
        )
    for warning in dict.fromkeys(warnings):
        logging.getLogger("studies").warning("version difference (not fatal): %s", warning)
    return warnings


def _pip_install() -> str:
    """The pip command that gives a node the client's versions of the cluster packages."""
    from importlib.metadata import version

    pins = []
    for package in ("dask", "distributed", "cloudpickle", "fmpy", "numpy"):
        try:
            pins.append(f"{package}=={version(package)}")
        except Exception:
            pass
    return "pip install " + " ".join(pins)


def _packages(info) -> dict[str, str | None]:
    packages = dict((info or {}).get("packages", {}))
    if packages.get("python"):
        packages["python"] = ".".join(packages["python"].split(".")[:2])
    return packages


def probe(client, model: Model, settings: Settings, timeout: float = DEFAULT_TIMEOUT) -> None:
    """One short run (the FMU's default values, one step) on every worker, through the
    scheduler like the batches; raise ClusterError with the first failure and what to do."""
    short = replace(settings, stop_time=min(settings.step, settings.stop_time))
    job = Job(-1, next(iter(model.mechanisms.values()), 0), {}, None)
    workers = sorted(client.scheduler_info().get("workers", {}))
    futures = {
        _submit(client, model, [job], short, "study-probe", workers=[w], allow_other_workers=False): w
        for w in workers
    }
    done, not_done = wait(list(futures), timeout=timeout)
    failures = []
    for future, worker in futures.items():
        if future in not_done:
            failures.append((worker, f"no answer within {timeout:g} s"))
            continue
        try:
            (row,) = future.result()
        except Exception as exc:
            failures.append((worker, f"{type(exc).__name__}: {_one_line(exc)}"))
            continue
        if row["status"] != "ok":
            failures.append((worker, f"the run failed: {row['error']}"))
    for future in not_done:
        future.cancel()
    if failures:
        worker, reason = failures[0]
        where = f"on {len(failures)} of {len(workers)} workers" if len(workers) > 1 else "on the worker"
        raise ClusterError(f"the probe run failed {where} (first: {worker}): {reason}; {_advice(reason)}")


def _advice(reason: str) -> str:
    """What to do about a probe failure."""
    if "deserializ" in reason or "unpickl" in reason:
        return ("the scheduler or a worker cannot unpickle the tasks: start them from a Python environment with the "
                f"client's Python and dask, distributed and cloudpickle versions (see {CLUSTER_DOCS})")
    if "ModuleNotFoundError" in reason or "ImportError" in reason or "No module named" in reason:
        return (f"install the missing package in the workers' environment at the client's version, "
                f"`{_pip_install()}` (see {CLUSTER_DOCS})")
    if reason.startswith("the run failed"):
        return "the FMU cannot run there: the workers need the platform the FMU was built for (see the worker's log)"
    return f"see the scheduler's and the worker's logs ({CLUSTER_DOCS})"


def _one_line(exc) -> str:
    """An exception's message on one line (Dask's can span several paragraphs)."""
    text = " ".join(str(exc).split())
    return text if len(text) <= 400 else text[:397] + "..."
