"""Scale benchmark: throughput of the paper case on a LocalCluster of 1 and 2 workers.

    .venv/bin/python -m studies.bench_scale [--runs 1000] [--repeat 5] [--workers 1 2]

Each configuration gets its own cluster, all started first and prepared once (executor.prepare:
cluster checks, the FMU shipped, the probe); a warm-up round creates each worker's
instance, so the timed part is what a study costs once the
cluster is up: submitting the batches (the runs are built beforehand), running them and
collecting the rows. The configurations are timed in alternating rounds and the best of
`--repeat` timings is reported (the machine is shared; the best run is the least
disturbed one), with the median beside it. The serial in-process throughput is the FMU's
own cost, the ceiling a single worker can approach.
The 1-minute load average before and after is printed: on a shared 2-core machine, two
workers can only be twice as fast as one while nobody else holds a core.
"""

from __future__ import annotations

import argparse
import logging
import os
import statistics
import time
from contextlib import ExitStack

from distributed import Client, LocalCluster

from studies import executor
from studies.executor import QUIET_SCHEDULER
from studies.model import Model, default_fmu_path
from studies.pipeline import settings
from studies.sampling import expand
from studies.schema import parse_study

PAPER_CASE = '[study]\nname = "paper_case"\nstop_time = 60.0\nmechanisms = ["rigid_axle"]\n'


def _label(n: int) -> str:
    return f"Dask, {n} worker{'s' if n > 1 else ''}"


def _cluster(n: int) -> LocalCluster:
    return LocalCluster(
        n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
        scheduler_kwargs=QUIET_SCHEDULER, silence_logs=logging.ERROR,
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--fmu", default=None, help="default: $RAILDRIVE_FMU or target/fmu/RailDrive.fmu")
    args = parser.parse_args()

    load_before = os.getloadavg()[0]
    model = Model.load(args.fmu or default_fmu_path())
    study = parse_study(PAPER_CASE, model)
    runs = expand(study, model.mechanisms) * args.runs  # the same case, run_ids repeat
    run_settings = settings(study)

    def serial():
        executor.execute(model, runs, run_settings, scheduler=executor.SERIAL, batch_size=len(runs), progress=False)

    with ExitStack() as stack:
        configurations = {"serial (in process)": serial}
        for n in args.workers:
            client = stack.enter_context(Client(stack.enter_context(_cluster(n))))
            executor.prepare(client, model, run_settings)  # once per study: checks, FMU, probe

            def dask(client=client):
                rows = executor.run_batches(client, model, runs, run_settings)
                assert len(rows) == len(runs) and all(r["status"] == "ok" for r in rows)

            configurations[_label(n)] = dask
        for function in configurations.values():  # warm-up: extraction, instantiation
            function()
        # Rounds alternate the configurations, so that load from others on a shared machine
        # falls on all of them alike instead of on whichever happened to run at that moment.
        times: dict[str, list[float]] = {name: [] for name in configurations}
        for _ in range(args.repeat):
            for name, function in configurations.items():
                start = time.perf_counter()
                function()
                times[name].append(time.perf_counter() - start)

    print(f"{args.runs} runs of the {study.stop_time:g} s paper case, best (median) of {args.repeat}, "
          f"{os.cpu_count()} cores, load average {load_before:.2f} before, {os.getloadavg()[0]:.2f} after:\n")
    print("| configuration | time [s] | runs/s |")
    print("|---|---|---|")
    throughput = {}
    for name, samples in times.items():
        best, median = min(samples), statistics.median(samples)
        throughput[name] = args.runs / best
        print(f"| {name} | {best:.3f} ({median:.3f}) | {args.runs / best:.0f} ({args.runs / median:.0f}) |")
    names = [_label(n) for n in args.workers]
    for name in names[1:]:
        print(f"\nspeed-up {name} / {names[0]}: {throughput[name] / throughput[names[0]]:.2f}x")


if __name__ == "__main__":
    main()
