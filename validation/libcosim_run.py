"""Run an FMU through libcosim (the Open Simulation Platform's co-simulation engine, PyPI
`libcosimpy`) and save what libcosim saw and computed. Used by test_libcosim.py, which runs it
in a subprocess: libcosim writes its log from native code to the process's stdout, and its log
level is global to the process, so a child process is the one way to capture the whole log
(its "... variable with name X will be ignored" warnings) and to keep a crash in native code
out of pytest.

    python libcosim_run.py FMU OUT.npz [--set NAME=INT ...] [--steps N] [--step-ns NS]
                           [--observe NAME,NAME,...]

One slave ("drive"), fixed steps of NS nanoseconds (default 1 ms), N steps (default 60,000:
the DefaultExperiment's 60 s). Every --set is an Integer initial value, set by name through
libcosim's own variable list (a name libcosim does not list is an error, exit 3). OUT.npz holds:
`variables` (one "name|reference|type|causality|variability" string per variable libcosim
lists), `time` (s, steps 1..N), and one array per observed Real or Integer variable (the values
after steps 1..N, Real as float64 as libcosim read them). Exit 0 when all N steps ran.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fmu")
    ap.add_argument("out")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=INT")
    ap.add_argument("--steps", type=int, default=60_000)
    ap.add_argument("--step-ns", type=int, default=1_000_000)
    ap.add_argument("--observe", default="M12,M13,slips_2,slips_3")
    a = ap.parse_args(argv)

    from libcosimpy.CosimEnums import (CosimVariableCausality, CosimVariableType,
                                       CosimVariableVariability)
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    from libcosimpy._internal import get_last_error_message

    # Warnings and worse: that is where libcosim says which variables it ignores.
    log_output_level(CosimLogLevel.WARNING)
    sys.stdout.flush()

    execution = CosimExecution.from_step_size(step_size=a.step_ns)
    slave = CosimLocalSlave(fmu_path=a.fmu, instance_name="drive")
    index = execution.add_local_slave(local_slave=slave)
    if index < 0:
        print("libcosim could not add the FMU as a slave: %s" % get_last_error_message(),
              file=sys.stderr)
        return 2
    variables = {v.name.decode(): v for v in execution.slave_variables(index)}
    listing = ["%s|%d|%s|%s|%s" % (n, v.reference, CosimVariableType(v.type).name,
                                   CosimVariableCausality(v.causality).name,
                                   CosimVariableVariability(v.variability).name)
               for n, v in variables.items()]

    for item in a.set:
        name, value = item.split("=", 1)
        v = variables.get(name)
        if v is None:
            print("libcosim lists no variable %r, so it cannot be set (libcosim's variables: %s)"
                  % (name, ", ".join(variables)), file=sys.stderr)
            return 3
        if v.type != CosimVariableType.INTEGER.value:
            print("libcosim lists %r with type %s, not Integer" % (name, CosimVariableType(v.type)),
                  file=sys.stderr)
            return 3
        if not execution.integer_initial_value(index, v.reference, int(value)):
            print("libcosim refused the initial value %s = %s: %s"
                  % (name, value, get_last_error_message()), file=sys.stderr)
            return 3

    observed = [n for n in a.observe.split(",") if n]
    observer = CosimObserver.create_time_series(buffer_size=a.steps + 1)
    execution.add_observer(observer)
    for n in observed:
        v = variables[n]
        observer.start_time_series(index, v.reference, CosimVariableType(v.type))

    if not execution.step(a.steps):
        print("libcosim stopped: %s" % get_last_error_message(), file=sys.stderr)
        return 4

    # Samples of steps 1..N. (libcosimpy 0.0.6 trims its sample lists by counting step numbers
    # equal to 0 as empty slots, which drops the last sample of a read that starts at step 0.)
    out = {"variables": np.array(listing)}
    time_ns = None
    for n in observed:
        v = variables[n]
        read = (observer.time_series_real_samples if v.type == CosimVariableType.REAL.value
                else observer.time_series_integer_samples)
        t, steps, values = read(index, v.reference, 1, a.steps)
        if list(steps) != list(range(1, a.steps + 1)):
            print("libcosim returned %d samples of %s (steps %s..%s), not steps 1..%d"
                  % (len(steps), n, steps[:1], steps[-1:], a.steps), file=sys.stderr)
            return 5
        if time_ns is None:
            time_ns = np.asarray(t, dtype=np.int64)
        out[n] = np.asarray(values, dtype=float if v.type == CosimVariableType.REAL.value
                            else np.int64)
    out["time"] = (time_ns if time_ns is not None else np.zeros(0, np.int64)) / 1e9
    np.savez(a.out, **out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
