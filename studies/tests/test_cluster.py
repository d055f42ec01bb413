"""The multi-node path with real processes: `dask scheduler` and `dask worker` started by hand
(on loopback, see processes.py), without this checkout, and `python -m studies run
--scheduler tcp://...` against them: correct results, or exit status 1 and one line that
says what is wrong and what to do."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from studies.cli import main
from studies.profiles import REPO
from studies.pipeline import run_study
from studies.schema import parse_study
from studies.tests.processes import DaskProcesses, fake_fmpy_version, hide_fmpy
from studies.tests.tables import assert_tables_equal
from studies.tests.test_runs import GRID

CLI_TIMEOUT = 120.0  # s, bound on one `python -m studies` subprocess


@pytest.fixture(scope="module")
def hand_started(tmp_path_factory):
    """A scheduler that cannot even import fmpy and two workers, none with the checkout."""
    cluster = DaskProcesses(tmp_path_factory.mktemp("cluster"))
    try:
        cluster.scheduler(pythonpath=hide_fmpy(cluster.workdir / "no-fmpy"))
        cluster.worker("worker-a")
        cluster.worker("worker-b")
        cluster.wait_for_workers(2)
        yield cluster
    finally:
        cluster.stop()


@pytest.fixture
def processes(tmp_path):
    cluster = DaskProcesses(tmp_path / "cluster")
    yield cluster
    cluster.stop()


def _cli(*args: str, cwd: Path = REPO) -> subprocess.CompletedProcess:
    """`python -m studies ...` as a user runs it (from the checkout, FMU from $RAILDRIVE_FMU)."""
    return subprocess.run([sys.executable, "-m", "studies", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=CLI_TIMEOUT, env={**os.environ, "PYTHONPATH": str(REPO)})


def _error_lines(stderr: str) -> list[str]:
    return [line for line in stderr.splitlines() if line.startswith("error:")]


def test_cluster_processes_have_no_checkout(hand_started):
    from distributed import Client

    def can_import(name):
        import importlib

        try:
            importlib.import_module(name)
            return True
        except ImportError:
            return False

    with Client(hand_started.address, timeout=10) as client:
        assert set(client.run(can_import, "studies").values()) == {False}
        assert client.run_on_scheduler(can_import, "studies") is False
        assert client.run_on_scheduler(can_import, "fmpy") is False  # the scheduler needs dask only
        assert set(client.run(can_import, "fmpy").values()) == {True}


def test_study_on_hand_started_cluster_matches_serial(hand_started, model, tmp_path):
    study_file = tmp_path / "small_grid.toml"
    study_file.write_text(GRID)
    result = _cli("run", str(study_file), "--out", str(tmp_path / "out"), "--fmu", str(model.path),
                  "--scheduler", hand_started.address, "--batch-size", "3", "--no-progress")
    assert result.returncode == 0, result.stdout + result.stderr + hand_started.logs()
    assert result.stdout.splitlines()[-1] == "all 20 runs ok"
    serial = run_study(parse_study(GRID, model, name="small_grid"), model, scheduler="serial")
    assert_tables_equal(pq.read_table(tmp_path / "out" / "small_grid.parquet"), serial)


def test_worker_without_fmpy_fails_before_any_run(processes, model, tmp_path):
    processes.scheduler()
    processes.worker("worker-no-fmpy", pythonpath=hide_fmpy(tmp_path / "no-fmpy"))
    processes.wait_for_workers(1)
    study_file = tmp_path / "small_grid.toml"
    study_file.write_text(GRID)
    out = tmp_path / "out"
    result = _cli("run", str(study_file), "--out", str(out), "--fmu", str(model.path),
                  "--scheduler", processes.address, "--no-progress", "--timeout", "20")
    assert result.returncode == 1, result.stdout + result.stderr
    (line,) = _error_lines(result.stderr)
    assert line == result.stderr.strip().splitlines()[-1]
    assert "the cluster cannot run the study, nothing ran" in line
    assert "probe run failed on the worker" in line and "No module named 'fmpy'" in line
    assert "ModuleNotFoundError" in line and "install the missing package in the workers' environment" in line
    assert "pip install" in line and "fmpy==" in line
    assert not out.exists()  # nothing ran, nothing written


def _run_small_grid(tmp_path, model, scheduler, timeout):
    """The small grid study run in this process against `scheduler`; its exit status."""
    study_file = tmp_path / "small_grid.toml"
    study_file.write_text(GRID)
    return main(["run", str(study_file), "--out", str(tmp_path / "out"), "--fmu", str(model.path),
                 "--scheduler", scheduler, "--no-progress", "--timeout", str(timeout)])


def test_worker_with_other_fmpy_version_is_named(processes, model, tmp_path, capsys):
    processes.scheduler()
    processes.worker("worker-old-fmpy", pythonpath=fake_fmpy_version(tmp_path / "old-fmpy", "0.0.1"))
    processes.wait_for_workers(1)
    code = _run_small_grid(tmp_path, model, processes.address, timeout=20)
    assert code == 1
    (line,) = _error_lines(capsys.readouterr().err)
    assert "version mismatch" in line and "has fmpy 0.0.1, this client" in line and "pip install" in line


def test_unreachable_scheduler(model, tmp_path, capsys):
    with socket.socket() as s:  # a port nobody listens on (closed again before the run)
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    code = _run_small_grid(tmp_path, model, f"tcp://127.0.0.1:{port}", timeout=2)
    assert code == 1
    (line,) = _error_lines(capsys.readouterr().err)
    assert f"cannot reach a Dask scheduler at tcp://127.0.0.1:{port} within 2 s" in line


def test_scheduler_without_workers(processes, model, tmp_path, capsys):
    processes.scheduler()
    code = _run_small_grid(tmp_path, model, processes.address, timeout=2)
    assert code == 1
    (line,) = _error_lines(capsys.readouterr().err)
    assert "no Dask worker joined the scheduler" in line and "dask worker" in line
