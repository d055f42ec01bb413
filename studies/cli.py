"""Command line: `python -m studies run STUDY.toml --out DIR` and `python -m studies check STUDY.toml`.

See studies/README.md for the study file and the options. Exit status: 0 every run ok;
1 the cluster cannot run the study (nothing ran), no run succeeded, or batches were lost;
2 a usage, study file or FMU file error; 3 some runs failed (the others are ok).
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
from pathlib import Path

from studies.executor import DEFAULT_TIMEOUT, LOST, SERIAL, ClusterError
from studies.model import Model, ModelError
from studies.pipeline import run_study, write_outputs
from studies.results import failures
from studies.sampling import expand
from studies.schema import StudyError, load_study, study_profile

OK, FAILED, USAGE, SOME_FAILED = 0, 1, 2, 3  # exit statuses (studies/README.md)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m studies", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    fmu_help = "the FMU file (default: $NAME_FMU, else target/fmu/NAME.fmu, NAME from [study] fmu, default RailDrive)"

    run = commands.add_parser("run", help="run a study and write its results and figures")
    run.add_argument("study", type=Path, help="the study file (TOML)")
    run.add_argument("--out", type=Path, required=True, help="directory for results and figures")
    run.add_argument("--fmu", type=Path, default=None, help=fmu_help)
    run.add_argument(
        "--scheduler",
        default=None,
        help=f"'{SERIAL}' (in this process, no cluster) or a Dask scheduler address "
        "tcp://HOST:PORT (default: a LocalCluster on this machine)",
    )
    run.add_argument("--workers", type=int, default=None, help="LocalCluster size (default: all cores)")
    run.add_argument("--batch-size", type=int, default=None, help="runs per Dask task (default: auto)")
    run.add_argument(
        "--timeout", type=float, default=DEFAULT_TIMEOUT,
        help=f"seconds to reach the scheduler, for a worker to join and for the probe run (default {DEFAULT_TIMEOUT:g})",
    )
    run.add_argument("--no-progress", action="store_true", help="no progress bar")
    run.add_argument("--figures", type=Path, default=None, help="also copy the figures into this directory")

    check = commands.add_parser("check", help="validate a study and count its runs")
    check.add_argument("study", type=Path)
    check.add_argument("--fmu", type=Path, default=None, help=fmu_help)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        profile = study_profile(args.study)
        model = Model.load(args.fmu or profile.default_path(), profile)
        study = load_study(args.study, model)
    except (ModelError, StudyError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return USAGE
    n_runs = len(expand(study, model.mechanisms))
    print(f"study {study.name}: {n_runs} runs of {study.stop_time:g} s on {profile.name}, "
          f"mechanisms {', '.join(study.mechanisms)}")
    if args.command == "check":
        return OK
    if (args.workers is not None and args.workers < 1) or (args.batch_size is not None and args.batch_size < 1) \
            or not args.timeout > 0:
        print("error: --workers and --batch-size must be >= 1, --timeout > 0", file=sys.stderr)
        return USAGE
    start = time.perf_counter()
    try:
        table = run_study(study, model, args.scheduler, args.workers, args.batch_size,
                          progress=not args.no_progress, timeout=args.timeout)
    except ClusterError as exc:
        print(f"error: the cluster cannot run the study, nothing ran: {exc}", file=sys.stderr)
        return FAILED
    elapsed = time.perf_counter() - start
    statuses, errors = table.column("status").to_pylist(), table.column("error").to_pylist()
    failed = [(run_id, e) for run_id, s, e in zip(table.column("run_id").to_pylist(), statuses, errors) if s != "ok"]
    lost = [(run_id, e) for run_id, e in failed if e.startswith(LOST)]
    any_ok = len(failed) < n_runs
    paths, summary = write_outputs(table, study, model, args.out, figures=any_ok)
    if args.figures:
        args.figures.mkdir(parents=True, exist_ok=True)
        paths += [Path(shutil.copy2(p, args.figures)) for p in paths if p.suffix == ".png"]
    where = "in this process" if args.scheduler == SERIAL else "including starting or connecting to the cluster"
    print(f"{n_runs} runs in {elapsed:.1f} s (wall time, {where})\n")
    if any_ok:
        print(summary)
    if note := failures(table):
        print("\n" + note)
    print("\nwrote:\n" + "\n".join(f"  {p}" for p in paths))
    if lost or not any_ok:
        run_id, error = (lost or failed)[0]
        what = f"{len(lost)} of {n_runs} runs lost with their batch" if lost else f"all {n_runs} runs failed"
        print(f"error: {what}; first (run {run_id}): {error}", file=sys.stderr)
        return FAILED
    if failed:
        print(f"{len(failed)} of {n_runs} runs failed, {n_runs - len(failed)} ok (exit status {SOME_FAILED})")
        return SOME_FAILED
    print(f"all {n_runs} runs ok")
    return OK
