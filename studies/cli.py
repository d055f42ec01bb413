"""Command line: `python -m studies run STUDY.toml --out DIR` and `python -m studies check STUDY.toml`.

See studies/README.md for the study file and the options.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
from pathlib import Path

from studies.executor import SERIAL
from studies.model import Model, default_fmu_path
from studies.pipeline import run_study, write_outputs
from studies.results import failures
from studies.sampling import expand
from studies.schema import StudyError, load_study


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m studies", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    fmu_help = f"the FMU to run (default: $RAILDRIVE_FMU or {default_fmu_path()})"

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
    run.add_argument("--no-progress", action="store_true", help="no progress bar")
    run.add_argument("--figures", type=Path, default=None, help="also copy the figures into this directory")

    check = commands.add_parser("check", help="validate a study and count its runs")
    check.add_argument("study", type=Path)
    check.add_argument("--fmu", type=Path, default=None, help=fmu_help)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        model = Model.load(args.fmu or default_fmu_path())
        study = load_study(args.study, model)
    except (FileNotFoundError, StudyError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    n_runs = len(expand(study, model.mechanisms))
    print(f"study {study.name}: {n_runs} runs of {study.stop_time:g} s, mechanisms {', '.join(study.mechanisms)}")
    if args.command == "check":
        return 0
    if (args.workers is not None and args.workers < 1) or (args.batch_size is not None and args.batch_size < 1):
        print("error: --workers and --batch-size must be >= 1", file=sys.stderr)
        return 2
    start = time.perf_counter()
    table = run_study(study, model, args.scheduler, args.workers, args.batch_size, progress=not args.no_progress)
    elapsed = time.perf_counter() - start
    paths, summary = write_outputs(table, study, model, args.out)
    if args.figures:
        args.figures.mkdir(parents=True, exist_ok=True)
        paths += [Path(shutil.copy2(p, args.figures)) for p in paths if p.suffix == ".png"]
    where = "in this process" if args.scheduler == SERIAL else "including starting or connecting to the cluster"
    print(f"{n_runs} runs in {elapsed:.1f} s (wall time, {where})\n")
    print(summary)
    if note := failures(table):
        print("\n" + note)
    print("\nwrote:\n" + "\n".join(f"  {p}" for p in paths))
    return 0
