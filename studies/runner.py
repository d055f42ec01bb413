"""Worker side: one reused FMU instance per process and thread, and the run loop.

A RailDrive run of 60 s costs about a millisecond inside the FMU, while extracting the
archive and loading the shared library costs far more; so each worker extracts the FMU
once and keeps its instance, and a run is fmi2Reset, set values, fmi2SetupExperiment,
initialization and a few fmi2DoStep calls.

A run advances the whole horizon in communication steps of `step` seconds: the FMU locates
every event inside fmi2DoStep and integrates its peaks, slip counters and energies as
states, so the values read at the end are exact however long the steps are. The one
time-resolved metric, the first-slip time, is bracketed: before each step the FMU state is
saved; when a step ends with a slip counted, the step is bisected from the saved state
(fmi2SetFMUstate, shorter fmi2DoStep) down to `slip_time_resolution`, then the state at the
end of the step is restored and the run goes on. The reported time is the end of the final
bracket: the wheel slipped in (t - resolution, t].
"""

from __future__ import annotations

import atexit
import math
import shutil
import tempfile
import threading
from ctypes import byref
from dataclasses import dataclass

from fmpy import extract, read_model_description
from fmpy.fmi1 import calloc, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2FMUstate,
)

from studies import metrics
from studies.sampling import Run


@dataclass(frozen=True)
class Settings:
    """The numerics shared by all runs of a study (see schema.Study)."""

    stop_time: float
    step: float
    slip_time_resolution: float
    tolerance: float | None


# FMU key (hash prefix) -> (local path of the .fmu file, directory to extract it in).
_FMU_FILES: dict[str, tuple[str, str | None]] = {}
# (FMU key, thread id) -> live instance: instances are not shared between threads.
_INSTANCES: dict[tuple[str, int], Instance] = {}


def register_fmu(key: str, path: str, workdir: str | None = None) -> None:
    """Make the FMU file known to this process (done by the Dask worker plugin, or serially).

    workdir: where to extract it (a Dask worker's local directory, which Dask cleans up even
    when the worker is killed); None for a temporary directory.
    """
    _FMU_FILES[key] = (path, workdir)


def run_batch(key: str, runs: list[Run], settings: Settings) -> list[dict]:
    """Run a batch with this process's cached instance; one result row per run, never raises."""
    return [_run_one(key, run, settings) for run in runs]


def _run_one(key: str, run: Run, settings: Settings) -> dict:
    row = {"run_id": run.run_id}
    if run.error:
        return {**row, "status": "failed", "error": run.error}
    cache_key = (key, threading.get_ident())
    try:
        instance = _INSTANCES.get(cache_key)
        if instance is None:
            if key not in _FMU_FILES:
                raise RuntimeError(f"FMU {key} was not registered in this process")
            instance = _INSTANCES[cache_key] = Instance(*_FMU_FILES[key])
        outputs, first_slip = instance.run(run, settings)
    except Exception as exc:  # an FMU error ends this run, not the study
        message = _error_message(exc, _INSTANCES.get(cache_key))
        _discard_if_broken(cache_key)
        return {**row, "status": "failed", "error": message}
    return {**row, "status": "ok", "error": "", **metrics.compute(outputs, first_slip)}


def _error_message(exc: Exception, instance: Instance | None) -> str:
    """Which call failed (fmpy's exception) and why (the FMU's own messages, which name
    the variable and the value)."""
    what = str(exc).rstrip(".")
    why = "; ".join(instance.errors) if instance else ""
    return f"{what}: {why}" if why else what


def _discard_if_broken(cache_key: tuple[str, int]) -> None:
    """Keep an instance that fmi2Reset can recover; free one that cannot be reset."""
    instance = _INSTANCES.get(cache_key)
    if instance is not None and not instance.recover():
        del _INSTANCES[cache_key]
        instance.close()


class Instance:
    """An extracted FMU with one co-simulation instance, reset between runs."""

    def __init__(self, fmu_path: str, workdir: str | None = None):
        md = read_model_description(fmu_path)
        self._dir = tempfile.mkdtemp(prefix="raildrive-", dir=workdir)
        extract(fmu_path, unzipdir=self._dir)
        self._vr = {v.name: v.valueReference for v in md.modelVariables}
        self._real_out = [self._vr[n] for n in metrics.REAL_OUTPUTS]
        self._int_out = [self._vr[n] for n in metrics.INTEGER_OUTPUTS]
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
        # Two FMU states, updated in place: the start and the end of the current step.
        self._state_start = fmi2FMUstate()
        self._state_end = fmi2FMUstate()
        atexit.register(self.close)

    def _make_callbacks(self) -> fmi2CallbackFunctions:
        """Collect error messages per instance (fmpy's default logger only prints them)."""

        def log(_env, _name, status, _category, message):
            if status >= 2:  # fmi2Discard, fmi2Error, fmi2Fatal
                # The FMU sends the finished text as a printf format: '%' comes as '%%'.
                self.errors.append(message.decode("utf-8", "replace").replace("%%", "%"))

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(log)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        return callbacks

    def run(self, run: Run, settings: Settings) -> tuple[dict[str, float], float]:
        """Simulate one run; return the final outputs and the first-slip time (NaN: none)."""
        s = self._slave
        if not self._fresh:
            s.reset()
        self._fresh = False
        self.errors.clear()
        s.setInteger([self._vr["mechanism"]], [run.mechanism_value])
        if run.settings:
            s.setReal([self._vr[n] for n in run.settings], list(run.settings.values()))
        s.setupExperiment(tolerance=settings.tolerance, startTime=0.0, stopTime=settings.stop_time)
        s.enterInitializationMode()
        s.exitInitializationMode()

        # Step ends at k * step and exactly at the stop time: no drift, no sliver of a last step.
        n_steps = max(1, math.ceil(settings.stop_time / settings.step - 1e-9))
        t, first_slip = 0.0, math.nan
        for k in range(1, n_steps + 1):
            h = (settings.stop_time if k == n_steps else k * settings.step) - t
            if math.isnan(first_slip):
                s.fmi2GetFMUstate(s.component, byref(self._state_start))
            s.doStep(t, h)
            if math.isnan(first_slip) and self._slips() > 0:
                first_slip = self._bracket_first_slip(t, t + h, settings.slip_time_resolution)
            t += h
        outputs = dict(zip(metrics.REAL_OUTPUTS, s.getReal(self._real_out)))
        outputs.update(zip(metrics.INTEGER_OUTPUTS, s.getInteger(self._int_out)))
        s.terminate()
        return outputs, first_slip

    def _slips(self) -> int:
        return sum(self._slave.getInteger(self._int_out))

    def _bracket_first_slip(self, lo: float, hi: float, resolution: float) -> float:
        """Bisect (lo, hi] for the first slip; leave the instance at the end of the step."""
        s = self._slave
        s.fmi2GetFMUstate(s.component, byref(self._state_end))
        while hi - lo > resolution:
            h = 0.5 * (hi - lo)
            s.fmi2SetFMUstate(s.component, self._state_start)
            s.doStep(lo, h)
            if self._slips() > 0:
                hi = lo + h
            else:
                lo += h  # the FMU's time after the step, to the last bit
                s.fmi2GetFMUstate(s.component, byref(self._state_start))
        s.fmi2SetFMUstate(s.component, self._state_end)
        return hi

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
        if self._slave is None:
            return
        slave, self._slave = self._slave, None
        try:
            for state in (self._state_start, self._state_end):
                if state:
                    slave.fmi2FreeFMUstate(slave.component, byref(state))
            slave.freeInstance()
        except Exception:
            pass  # the process is going away or the instance is broken: nothing to save
        shutil.rmtree(self._dir, ignore_errors=True)
        atexit.unregister(self.close)
