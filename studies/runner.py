"""Worker side: one reused FMU instance per process and thread, and the run loop.

This module is what runs on a Dask worker, and it is shipped there by value (cloudpickle,
see executor.py): a cluster needs the third-party packages only, never a checkout of this
repository. Keep it self-contained:

- at module level it imports the standard library and `distributed` (for the WorkerPlugin
  base class) only; fmpy is imported inside the functions that drive the FMU, so the
  scheduler, which unpickles every task, needs nothing but dask;
- it imports nothing from `studies`, and its inputs and outputs are plain data: `Job`s and
  `Settings` (defined here, so they travel by value too) in, dicts of numbers out;
- it knows no model: which variable selects the mechanism and which outputs to read come
  in `Settings`; the metrics are computed from those outputs on the client (profiles.py).

The worker-side state (the FMU file and its instances) lives in a `ShipFmu` plugin object
on the worker, not in module globals: code shipped by value gets fresh globals with every
task, the plugin lives as long as the worker.

A RailDrive run of 60 s costs about a millisecond inside the FMU, while extracting the
archive and loading the shared library costs far more; so each worker extracts the FMU
once and keeps its instance, and a run is fmi2Reset, set values, fmi2SetupExperiment,
initialization and a few fmi2DoStep calls.

A run advances the whole horizon in communication steps of `step` seconds: the FMU locates
every event inside fmi2DoStep and integrates its peaks, event counters and energies as
states, so the values read at the end are exact however long the steps are. The instants
that are time-resolved are each counter's (`Settings.counters`: RailDrive's wheels' slips)
first and last event, so that rates can be measured over each wheel's cycle between them
(profiles.py). Before each step the FMU state is saved; when a step counts an event, its
start state is kept for that counter (one state handle per counter, refilled from the saved
start), and a counter's first event is bisected at once from that start state
(fmi2SetFMUstate, shorter fmi2DoStep) down to `event_time_resolution`; then the state at
the end of the step is restored and the run goes on. After the final outputs are read, each
counter's last event step is bisected the same way, for the instant the counter reaches its
final value. The reported time of each is the end of its final bracket, t: the event
happened in (t - resolution, t]; all outputs are also read at that t (`at_first`,
`at_last`), which is where the cycle's cumulative values come from.
"""

from __future__ import annotations

import atexit
import math
import shutil
import tempfile
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

from distributed.diagnostics.plugin import WorkerPlugin


@dataclass(frozen=True)
class Settings:
    """What all runs of a study share: the numerics and what to set and read in the FMU."""

    stop_time: float
    step: float
    event_time_resolution: float
    tolerance: float | None
    selector: str  # Integer/Enumeration variable set from Job.selector_value (RailDrive: mechanism)
    real_outputs: tuple[str, ...]  # read once at the end of a run
    integer_outputs: tuple[str, ...]
    counters: tuple[str, ...]  # Integer outputs whose first and last increases are bracketed in time


class Job(NamedTuple):
    """One run as the worker sees it (sampling.Run minus what only the client needs)."""

    run_id: int
    selector_value: int
    reals: dict[str, float]  # Real parameters and inputs to set
    error: str | None  # set on the client when a derived value could not be computed


def plugin_name(key: str) -> str:
    return f"studies-fmu-{key}"


def run_batch_on_worker(key: str, jobs: list[Job], settings: Settings) -> list[dict]:
    """The Dask task: run a batch with the instances of this worker's ShipFmu plugin."""
    from distributed import get_worker

    plugin = get_worker().plugins.get(plugin_name(key))
    if plugin is None or plugin.files is None:
        raise RuntimeError(f"FMU {key} was not shipped to this worker (no {plugin_name(key)} plugin)")
    return plugin.files.run_batch(jobs, settings)


class ShipFmu(WorkerPlugin):
    """Carries the FMU's bytes to each worker once (also to workers that join later) and
    keeps that worker's FmuFiles: the local copy and its instances."""

    def __init__(self, key: str, data: bytes):
        self.key = key
        self.data = data
        self.files: FmuFiles | None = None

    def __getstate__(self):
        return {"key": self.key, "data": self.data, "files": None}

    def setup(self, worker) -> None:
        path = Path(worker.local_directory) / f"study-{self.key}.fmu"
        path.write_bytes(self.data)
        self.files = FmuFiles(str(path), workdir=worker.local_directory)

    def teardown(self, worker) -> None:
        if self.files is not None:
            self.files.close()
            self.files = None


class FmuFiles:
    """One FMU file in this process and its live instances, one per thread (instances
    are not shared between threads)."""

    def __init__(self, path: str, workdir: str | None = None):
        """workdir: where to extract (a Dask worker's local directory, which Dask cleans up
        even when the worker is killed); None for a temporary directory."""
        self.path = path
        self.workdir = workdir
        self._instances: dict[int, Instance] = {}

    def run_batch(self, jobs: list[Job], settings: Settings) -> list[dict]:
        """One result row per job, never raises: {run_id, status, error, outputs, events}."""
        return [self._run_one(job, settings) for job in jobs]

    def _run_one(self, job: Job, settings: Settings) -> dict:
        row = {"run_id": job.run_id}
        if job.error:
            return {**row, "status": "failed", "error": job.error}
        thread = threading.get_ident()
        try:
            instance = self._instances.get(thread)
            if instance is None:
                instance = self._instances[thread] = Instance(self.path, self.workdir)
            outputs, events = instance.run(job, settings)
        except Exception as exc:  # an FMU error ends this run, not the study
            message = _error_message(exc, self._instances.get(thread))
            self._discard_if_broken(thread)
            return {**row, "status": "failed", "error": message}
        return {**row, "status": "ok", "error": "", "outputs": outputs, "events": events}

    def _discard_if_broken(self, thread: int) -> None:
        """Keep an instance that fmi2Reset can recover; free one that cannot be reset."""
        instance = self._instances.get(thread)
        if instance is not None and not instance.recover():
            del self._instances[thread]
            instance.close()

    def close(self) -> None:
        for instance in self._instances.values():
            instance.close()
        self._instances.clear()


def _error_message(exc: Exception, instance: Instance | None) -> str:
    """Which call failed (fmpy's exception) and why (the FMU's own messages, which name
    the variable and the value)."""
    what = str(exc).rstrip(".")
    if type(exc).__name__ != "FMICallException":  # not an FMU call: say what kind of failure
        what = f"{type(exc).__name__}: {what}" if what else type(exc).__name__
    why = "; ".join(instance.errors) if instance else ""
    return f"{what}: {why}" if why else what


class Instance:
    """An extracted FMU with one co-simulation instance, reset between runs."""

    def __init__(self, fmu_path: str, workdir: str | None = None):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave, fmi2FMUstate

        md = read_model_description(fmu_path)
        self._slave = None
        self._dir = tempfile.mkdtemp(prefix="study-fmu-", dir=workdir)
        extract(fmu_path, unzipdir=self._dir)
        self._vr = {v.name: v.valueReference for v in md.modelVariables}
        self.errors: list[str] = []
        self._callbacks = self._make_callbacks()
        self._slave = FMU2Slave(
            guid=md.guid,
            unzipDirectory=self._dir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="study",
        )
        self._slave.instantiate(callbacks=self._callbacks)
        self._fresh = True
        # FMU states, updated in place: the start and the end of the current step, the start
        # of the latest step that counted an event, and the bisection's lower end.
        self._state_start = fmi2FMUstate()
        self._state_end = fmi2FMUstate()
        self._state_last: dict = {}  # counter index -> fmi2FMUstate
        self._state_scratch = fmi2FMUstate()
        atexit.register(self.close)

    def _make_callbacks(self):
        """Collect error messages per instance (fmpy's default logger only prints them)."""
        from fmpy.fmi1 import calloc, free
        from fmpy.fmi2 import (
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
        )

        def log(_env, _name, status, _category, message):
            if status >= 2:  # fmi2Discard, fmi2Error, fmi2Fatal
                # The FMU sends the finished text as a printf format: '%' comes as '%%'.
                self.errors.append(message.decode("utf-8", "replace").replace("%%", "%"))

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(log)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        return callbacks

    def run(self, job: Job, settings: Settings) -> tuple[dict[str, float], dict]:
        """Simulate one run; return the final outputs and the counted events: a dict with
        `end_time` and `counters`: for each counter that counted an event, its `first_time`,
        `last_time` and `at_first`, `at_last` (all outputs at those instants)."""
        from ctypes import byref

        s = self._slave
        if not self._fresh:
            s.reset()
        self._fresh = False
        self.errors.clear()
        counters = [self._vr[n] for n in settings.counters]
        s.setInteger([self._vr[settings.selector]], [job.selector_value])
        if job.reals:
            s.setReal([self._vr[n] for n in job.reals], list(job.reals.values()))
        s.setupExperiment(tolerance=settings.tolerance, startTime=0.0, stopTime=settings.stop_time)
        s.enterInitializationMode()
        s.exitInitializationMode()

        # Step ends at k * step and exactly at the stop time: no drift, no sliver of a last step.
        n_steps = max(1, math.ceil(settings.stop_time / settings.step - 1e-9))
        resolution = settings.event_time_resolution
        t = 0.0
        seen = [0] * len(counters)  # each counter's value at t
        first: dict[int, tuple[float, dict]] = {}  # counter -> (time, outputs) of its first event
        last_step: dict[int, tuple[float, float]] = {}  # counter -> (lo, hi) of its last event's step
        for k in range(1, n_steps + 1):
            h = (settings.stop_time if k == n_steps else k * settings.step) - t
            if counters:
                s.fmi2GetFMUstate(s.component, byref(self._state_start))
            s.doStep(t, h)
            if counters:
                values = s.getInteger(counters)
                fired = [i for i, value in enumerate(values) if value > seen[i]]
                if fired:
                    s.fmi2GetFMUstate(s.component, byref(self._state_end))
                    for i in fired:
                        # Keep this step's start as counter i's latest event step.
                        s.fmi2SetFMUstate(s.component, self._state_start)
                        s.fmi2GetFMUstate(s.component, byref(self._last_state(i)))
                        if i not in first:
                            first[i] = self._locate([counters[i]], self._state_start, t, t + h, 1, resolution,
                                                    settings)
                        last_step[i], seen[i] = (t, t + h), values[i]
                    s.fmi2SetFMUstate(s.component, self._state_end)
            t += h
        outputs = self._outputs(settings)
        events = {}
        for i, name in enumerate(settings.counters):
            if i not in first:
                continue
            last = first[i]
            if seen[i] > 1:
                last = self._locate([counters[i]], self._state_last[i], *last_step[i], seen[i], resolution, settings)
            events[name] = {"first_time": first[i][0], "last_time": last[0], "at_first": first[i][1],
                            "at_last": last[1]}
        s.terminate()
        return outputs, {"end_time": t, "counters": events}

    def _last_state(self, i: int):
        """The FMU state handle of counter i's latest event step (made on first use)."""
        from fmpy.fmi2 import fmi2FMUstate

        return self._state_last.setdefault(i, fmi2FMUstate())

    def _outputs(self, settings: Settings) -> dict[str, float]:
        s = self._slave
        outputs = dict(zip(settings.real_outputs, s.getReal([self._vr[n] for n in settings.real_outputs])))
        outputs.update(zip(settings.integer_outputs, s.getInteger([self._vr[n] for n in settings.integer_outputs])))
        return outputs

    def _locate(self, counters: list[int], start, lo: float, hi: float, target: int, resolution: float,
                settings: Settings) -> tuple[float, dict[str, float]]:
        """Bisect (lo, hi] for the instant the counters' sum reaches `target`, from the FMU
        state `start` at lo (left unchanged); return the end t of the final bracket and the
        outputs at t. Leaves the instance at t: the caller restores the state it needs."""
        from ctypes import byref

        s = self._slave
        at, at_hi = start, False  # the state at lo; whether the instance is at hi
        while hi - lo > resolution:
            h = 0.5 * (hi - lo)
            s.fmi2SetFMUstate(s.component, at)
            s.doStep(lo, h)
            if sum(s.getInteger(counters)) >= target:
                hi, at_hi = lo + h, True
            else:
                lo += h  # the FMU's time after the step, to the last bit
                s.fmi2GetFMUstate(s.component, byref(self._state_scratch))
                at, at_hi = self._state_scratch, False
        if not at_hi:
            s.fmi2SetFMUstate(s.component, at)
            s.doStep(lo, hi - lo)
        return hi, self._outputs(settings)

    def recover(self) -> bool:
        """After a failed run: fmi2Reset (allowed after fmi2Error); False if that fails too."""
        try:
            self._slave.reset()
        except Exception:
            return False
        self._fresh = True
        return True

    def close(self) -> None:
        """Free the FMU states and the instance, unload the library, delete the extraction."""
        from ctypes import byref

        if self._slave is None:
            shutil.rmtree(self._dir, ignore_errors=True)
            return
        slave, self._slave = self._slave, None
        try:
            for state in (self._state_start, self._state_end, *self._state_last.values(), self._state_scratch):
                if state:
                    slave.fmi2FreeFMUstate(slave.component, byref(state))
            slave.freeInstance()
        except Exception:
            pass  # the process is going away or the instance is broken: nothing to save
        shutil.rmtree(self._dir, ignore_errors=True)
        atexit.unregister(self.close)
