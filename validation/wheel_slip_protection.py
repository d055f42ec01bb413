"""A wheel-slip protection loop, as a worked example of FMI 3.0 early return and Event Mode.

The master cuts the motor torque when a wheel starts to slip (tau_ext = -M_motor at that
instant: the motor's total torque drops to zero there) and restores it HOLD seconds after the
wheel sticks again. It runs the paper case (rigid axle, 60 s) twice:

- through FMI 3.0 (fmpy FMU3Slave, eventModeUsed and earlyReturnAllowed): fmi3DoStep returns
  at the slip onset itself, the master sets tau_ext in Event Mode at the event time;
- through FMI 2.0 (fmpy FMU2Slave) at 10 ms communication steps: the master sees the slip at
  the end of the step it happened in and cuts the torque from there on.

Both report, per slip, when it started, how late the torque was cut, how long the wheel
slipped, and at the end the slip work, the peak branch moments and the motor energy.

    .venv/bin/python validation/wheel_slip_protection.py [--figure validation/figures/wheel_slip_protection.png]

The FMUs: RAILDRIVE_FMU (FMI 2.0) and the FMI 3.0 one beside it in fmi3/ (RAILDRIVE_FMU3).
"""

from __future__ import annotations

import argparse
import re
from dataclasses import dataclass, field

STOP = 60.0
STEP = 0.01       # s, the FMI 2.0 master's communication step (and the FMI 3.0 one's grid)
HOLD = 0.5        # s, the torque stays cut this long after the wheel sticks again
EVENT = re.compile(r"t = ([-+0-9.eE]+) s: wheel (\d) contact (\w+) -> (\w+)")


@dataclass
class Result:
    label: str
    t: list = field(default_factory=list)
    m12: list = field(default_factory=list)
    m13: list = field(default_factory=list)
    m_motor: list = field(default_factory=list)
    onsets: list = field(default_factory=list)      # slip onsets (FMU's logged event times)
    sticks: list = field(default_factory=list)      # re-sticks
    cuts: list = field(default_factory=list)        # when the master cut the torque
    finals: dict = field(default_factory=dict)

    def summary(self) -> dict:
        durations = [s - o for o, s in zip(self.onsets, self.sticks)]
        delays = [c - o for o, c in zip(self.onsets, self.cuts)]
        return dict(slips=len(self.onsets), first_onset=self.onsets[0] if self.onsets else None,
                    max_cut_delay=max(delays) if delays else None,
                    total_slip_duration=sum(durations),
                    mean_slip_duration=sum(durations) / len(durations) if durations else None,
                    **self.finals)


def _paths():
    import os
    import fmu_support as fs
    fmu2 = fs.fmu_path()
    fmu3 = os.environ.get("RAILDRIVE_FMU3") or os.path.join(os.path.dirname(fmu2), "fmi3",
                                                             "RailDrive.fmu")
    return fmu2, fmu3


NAMES = ["M12", "M13", "M_motor", "tau_ext", "W_slip_2", "W_slip_3", "M12_peak", "M13_peak",
         "E_motor"]


def _logger(result):
    def on_message(message):
        m = EVENT.search(message)
        if not m:
            return
        t, old, new = float(m.group(1)), m.group(3), m.group(4)
        if old == "stick" and new != "stick":
            result.onsets.append(t)
        elif old != "stick" and new == "stick":
            result.sticks.append(t)
    return on_message


def run_fmi3(fmu3: str) -> Result:
    """Early return and Event Mode: the torque is cut at the slip onset itself."""
    from fmpy import extract, read_model_description
    from fmpy.fmi3 import FMU3Slave
    md = read_model_description(fmu3)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(fmu3),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="wsp3")
    r = Result("FMI 3.0, early return at the event")
    on_message = _logger(r)
    fmu.instantiate(loggingOn=True, eventModeUsed=True, earlyReturnAllowed=True,
                    logMessage=lambda env, status, category, message:
                    on_message(message.decode()))
    fmu.enterInitializationMode(startTime=0.0, stopTime=STOP)
    fmu.exitInitializationMode()
    fmu.updateDiscreteStates()
    fmu.enterStepMode()
    reals = [vr[n] for n in NAMES]
    t, k, restore = 0.0, 0, None

    def sample():
        m12, m13, mm = fmu.getFloat64([vr["M12"], vr["M13"], vr["M_motor"]])
        r.t.append(t), r.m12.append(m12), r.m13.append(m13), r.m_motor.append(mm)

    sample()
    while t < STOP - 1e-12:
        target = min((k + 1) * STEP, STOP)
        if restore is not None and t < restore < target:
            target = restore
        event, terminate, early, last = fmu.doStep(t, target - t)
        t = last
        if not early and abs(t - (k + 1) * STEP) < 1e-9:
            k += 1
        sample()
        if restore is not None and abs(t - restore) < 1e-12:
            fmu.setFloat64([vr["tau_ext"]], [0.0])
            restore = None
        if event:
            fmu.enterEventMode()
            modes = fmu.getInt32([vr["mode_2"], vr["mode_3"]])
            if any(modes) and len(r.cuts) < len(r.onsets):
                # A slip started at t: cut the torque now, at the event.
                m_motor = fmu.getFloat64([vr["M_motor"]])[0]
                fmu.setFloat64([vr["tau_ext"]], [-m_motor])
                r.cuts.append(t)
                restore = None
            elif not any(modes) and len(r.sticks) == len(r.onsets) and r.cuts and restore is None \
                    and len(r.cuts) == len(r.sticks):
                restore = t + HOLD
            fmu.updateDiscreteStates()
            fmu.enterStepMode()
    r.finals = dict(zip(NAMES, fmu.getFloat64(reals)))
    fmu.terminate()
    fmu.freeInstance()
    return r


def run_fmi2(fmu2: str) -> Result:
    """10 ms steps: the slip is seen at the end of the step it started in."""
    from fmpy import extract, read_model_description
    from fmpy import calloc, free
    from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                           fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
    md = read_model_description(fmu2)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu2),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="wsp2")
    r = Result(f"FMI 2.0, {STEP * 1e3:g} ms steps")
    on_message = _logger(r)
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(
        lambda env, name, status, category, message: on_message(message.decode()))
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    fmu.instantiate(loggingOn=True, callbacks=callbacks)
    fmu.setupExperiment(startTime=0.0, stopTime=STOP)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    reals = [vr[n] for n in NAMES]
    t, restore, slipping = 0.0, None, False
    n = round(STOP / STEP)
    for k in range(n + 1):
        t = k * STEP
        m12, m13, mm = fmu.getReal([vr["M12"], vr["M13"], vr["M_motor"]])
        r.t.append(t), r.m12.append(m12), r.m13.append(m13), r.m_motor.append(mm)
        modes = fmu.getInteger([vr["mode_2"], vr["mode_3"]])
        if any(modes) and not slipping:
            fmu.setReal([vr["tau_ext"]], [-mm])
            r.cuts.append(t)
            restore = None
        if slipping and not any(modes):
            restore = t + HOLD
        slipping = any(modes)
        if restore is not None and t >= restore - 1e-9:
            fmu.setReal([vr["tau_ext"]], [0.0])
            restore = None
        if k < n:
            fmu.doStep(t, (k + 1) * STEP - t)
    r.finals = dict(zip(NAMES, fmu.getReal(reals)))
    fmu.terminate()
    fmu.freeInstance()
    return r


def table(a: Result, b: Result) -> str:
    sa, sb = a.summary(), b.summary()
    rows = [("slips", "{:d}", 1), ("first_onset", "{:.6f} s", 1), ("max_cut_delay", "{:.2f} ms", 1e3),
            ("total_slip_duration", "{:.2f} ms", 1e3), ("mean_slip_duration", "{:.2f} ms", 1e3),
            ("W_slip_2", "{:.1f} J", 1), ("W_slip_3", "{:.1f} J", 1),
            ("M12_peak", "{:.2f} kN.m", 1e-3), ("M13_peak", "{:.2f} kN.m", 1e-3),
            ("E_motor", "{:.1f} J", 1)]
    out = [f"| quantity | {a.label} | {b.label} |", "|---|---|---|"]
    for key, fmt, scale in rows:
        cell = lambda s: fmt.format(s[key] * scale if key != "slips" else s[key])
        out.append(f"| {key} | {cell(sa)} | {cell(sb)} |")
    return "\n".join(out)


def figure(a: Result, b: Result, path: str):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    onset = a.onsets[0]
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for r, style in ((a, "-"), (b, "--")):
        t = [x - onset for x in r.t]
        axes[0].plot(t, [m / 1e3 for m in r.m12], style, label=f"M12, {r.label}")
        axes[1].plot(t, [m / 1e3 for m in r.m_motor], style, label=f"M_motor, {r.label}")
    for ax in axes:
        ax.axvline(0.0, color="grey", lw=0.5)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("M12 [kN.m]")
    axes[1].set_ylabel("motor torque [kN.m]")
    axes[1].set_xlabel(f"time after the first slip onset ({onset:.4f} s) [s]")
    axes[1].set_xlim(-0.05, 0.15)
    fig.suptitle("Wheel-slip protection: torque cut at the slip onset (FMI 3.0) or at the next "
                 "10 ms step (FMI 2.0)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--figure", help="write the figure to this PNG file")
    args = p.parse_args()
    fmu2, fmu3 = _paths()
    a, b = run_fmi3(fmu3), run_fmi2(fmu2)
    print(table(a, b))
    if args.figure:
        figure(a, b, args.figure)
        print(f"wrote {args.figure}")


if __name__ == "__main__":
    main()
