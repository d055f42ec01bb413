"""Real `dask scheduler` and `dask worker` processes on loopback, for the cluster tests.

The processes are started the way a user starts them by hand, but without this checkout:
the working directory is a temporary directory and PYTHONPATH holds only what the test
puts there (a shim that hides a package, for the broken environments). The scheduler
picks its own port (`--port 0`) and writes its address to a scheduler file, so no port is
guessed; everything binds 127.0.0.1. Each process runs in its own session and is stopped
with its whole process group (the worker's nanny and its child), SIGTERM then SIGKILL,
whatever the test did. Every wait is bounded.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

DASK = str(Path(sys.executable).with_name("dask"))
START_TIMEOUT = 30.0  # s, for the scheduler file and for the workers to connect

# A sitecustomize that makes `import fmpy` fail as in an environment without fmpy, while
# the package metadata (what version checks read) still says it is installed: only the
# probe run can find this out.
HIDE_FMPY = '''\
# studies/tests: this Python behaves as if fmpy were not installed.
import sys


class _NoFmpy:
    def find_spec(self, name, path=None, target=None):
        if name == "fmpy" or name.startswith("fmpy."):
            raise ModuleNotFoundError(f"No module named {name!r}", name=name)
        return None


sys.meta_path.insert(0, _NoFmpy())
'''


def hide_fmpy(directory: Path) -> Path:
    """A PYTHONPATH directory whose sitecustomize hides fmpy."""
    directory.mkdir(parents=True, exist_ok=True)
    (directory / "sitecustomize.py").write_text(HIDE_FMPY)
    return directory


def fake_fmpy_version(directory: Path, version: str) -> Path:
    """A PYTHONPATH directory with fmpy metadata of another version (imports are untouched):
    what a worker with a different fmpy reports."""
    info = directory / f"fmpy-{version}.dist-info"
    info.mkdir(parents=True, exist_ok=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: fmpy\nVersion: {version}\n")
    return directory


class DaskProcesses:
    """A scheduler and workers; `stop()` ends them all (also called by the fixtures)."""

    def __init__(self, workdir: Path):
        self.workdir = workdir
        self.workdir.mkdir(parents=True, exist_ok=True)
        self._processes: list[tuple[subprocess.Popen, Path]] = []
        self.address: str | None = None

    def _env(self, pythonpath: Path | None) -> dict[str, str]:
        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH" and not k.startswith("DASK_")}
        if pythonpath is not None:
            env["PYTHONPATH"] = str(pythonpath)
        return env

    def _start(self, name: str, args: list[str], pythonpath: Path | None) -> subprocess.Popen:
        log = self.workdir / f"{name}.log"
        with open(log, "wb") as out:
            process = subprocess.Popen(
                [DASK, *args], cwd=self.workdir, env=self._env(pythonpath),
                stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT, start_new_session=True,
            )
        self._processes.append((process, log))
        return process

    def scheduler(self, pythonpath: Path | None = None) -> str:
        """Start the scheduler; return its address once it is listening."""
        file = self.workdir / "scheduler.json"
        process = self._start("scheduler", ["scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                            "--scheduler-file", str(file)], pythonpath)
        deadline = time.monotonic() + START_TIMEOUT
        while time.monotonic() < deadline:
            if process.poll() is not None:
                raise RuntimeError(f"dask scheduler exited with {process.returncode}:\n{self.logs()}")
            try:
                self.address = json.loads(file.read_text())["address"]
                return self.address
            except (OSError, ValueError, KeyError):
                time.sleep(0.1)
        raise TimeoutError(f"dask scheduler did not start within {START_TIMEOUT:g} s:\n{self.logs()}")

    def worker(self, name: str, pythonpath: Path | None = None) -> None:
        """Start one `dask worker` process (with its nanny) of one thread."""
        self._start(name, ["worker", self.address, "--host", "127.0.0.1", "--nthreads", "1", "--no-dashboard",
                           "--name", name, "--death-timeout", "60",
                           "--local-directory", str(self.workdir / name)], pythonpath)

    def wait_for_workers(self, n: int) -> None:
        from distributed import Client

        with Client(self.address, timeout=START_TIMEOUT) as client:
            try:
                client.wait_for_workers(n, timeout=START_TIMEOUT)
            except TimeoutError:
                raise TimeoutError(f"{n} workers did not connect within {START_TIMEOUT:g} s:\n{self.logs()}") from None

    def logs(self) -> str:
        return "\n".join(f"--- {log.name}\n{log.read_text(errors='replace')[-3000:]}" for _, log in self._processes)

    def stop(self) -> None:
        """SIGTERM each process group (workers first), then SIGKILL what is left after 10 s."""
        for process, _ in reversed(self._processes):
            _signal(process, signal.SIGTERM)
        deadline = time.monotonic() + 10.0
        for process, _ in self._processes:
            try:
                process.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                pass
            _signal(process, signal.SIGKILL)  # the group: a nanny's child outliving it, too
            try:
                process.wait(timeout=5.0)
            except subprocess.TimeoutExpired:
                pass
        self._processes.clear()


def _signal(process: subprocess.Popen, sig: int) -> None:
    try:
        os.killpg(process.pid, sig)
    except (ProcessLookupError, PermissionError):
        pass
