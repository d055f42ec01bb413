"""Side-by-side speed of the FMU and the independent Python reference at equal accuracy.

One run measures, on the 60 s paper case (rigid axle) with outputs every 1 ms:
  - the FMU under fmpy (`simulate_fmu`, co-simulation, 1 ms communication steps);
  - the FMU through its C ABI (criterion's `c_abi/paper_60s_1ms_dostep_getreal`: 60,000
    fmi2DoStep + fmi2GetReal of all outputs, run here with `cargo bench`);
  - the same with 1 s communication steps (criterion's `growth/communication_step_s/1`):
    the FMU's integration with hardly any interface work, as in a parameter sweep;
  - the Python reference (validation/reference, scipy DOP853 with terminal events) at the
    cheapest setting of a ladder (relative tolerance, maximum step) whose accuracy is at
    least the FMU's;
and prints the ratios, each against the reference doing the same job (outputs every 1 ms, or
every 1 s). Accuracy is the largest error of the three slip times against the
reference at rtol 1e-12 and steps of at most 2 ms (the converged solution). Usage:

    .venv/bin/python validation/bench.py [--quick]

--quick skips the criterion run (uses its last result if there is one); BENCHMARKS.md
quotes a full run.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time

import fmpy

sys.path.insert(0, os.path.dirname(__file__))
from fmu_support import fmu_path  # noqa: E402
from reference.model import Params, simulate  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STOP = 60.0
DT = 1e-3


def slip_times_reference(rtol: float, max_step: float, dt: float = DT
                         ) -> tuple[list[float], float]:
    t0 = time.perf_counter()
    res = simulate(Params(), None, STOP, dt, rtol=rtol, max_step=max_step)
    elapsed = time.perf_counter() - t0
    slips = [e[0] for e in res.events if e[2] == "contact" and e[3] == 0 and e[4] != 0]
    return slips, elapsed


def slip_times_fmpy(path: str) -> tuple[list[float], float]:
    messages: list[str] = []

    def logger(_env, _name, _status, _category, message):
        messages.append(message.decode() if isinstance(message, bytes) else message)

    t0 = time.perf_counter()
    fmpy.simulate_fmu(path, fmi_type="CoSimulation", stop_time=STOP, output_interval=DT,
                      debug_logging=True, logger=logger)
    elapsed = time.perf_counter() - t0
    slips = [float(m.split(" s:")[0].split("= ")[1]) for m in messages
             if "contact stick ->" in m]
    return slips, elapsed


C_ABI_1MS = ("c_abi", "paper_60s_1ms_dostep_getreal")
C_ABI_1S = ("growth", "communication_step_s", "1")


def criterion_seconds(run: bool) -> dict[tuple, float | None]:
    """Mean times of the C-ABI benches from criterion's estimates (running them if asked)."""
    if run:
        subprocess.run(["cargo", "bench", "--bench", "fmi", "--",
                        "c_abi|growth/communication_step_s/1$"],
                       cwd=REPO, check=True, stdout=subprocess.DEVNULL)
    meta = json.loads(subprocess.run(["cargo", "metadata", "--format-version", "1", "--no-deps"],
                                     cwd=REPO, check=True, capture_output=True).stdout)
    times: dict[tuple, float | None] = {}
    for bench in (C_ABI_1MS, C_ABI_1S):
        est = os.path.join(meta["target_directory"], "criterion", *bench, "new",
                           "estimates.json")
        if os.path.exists(est):
            with open(est) as f:
                times[bench] = json.load(f)["mean"]["point_estimate"] * 1e-9
        else:
            times[bench] = None
    return times


def error(slips: list[float], truth: list[float]) -> float:
    if len(slips) != len(truth):
        return float("inf")
    return max(abs(a - b) for a, b in zip(slips, truth))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()

    truth, t_truth = slip_times_reference(1e-12, 2e-3)
    print(f"converged reference (rtol 1e-12): slips at {[round(t, 9) for t in truth]}, "
          f"{t_truth:.2f} s")
    fmu_slips, t_fmpy = slip_times_fmpy(fmu_path())
    fmu_err = error(fmu_slips, truth)
    print(f"FMU (default tolerance), slip-time error {fmu_err:.2e} s")

    # From cheap to accurate: the first setting at least as accurate as the FMU is the
    # cheapest one (checked: the cost grows along the ladder).
    ladder = [(1e-6, 0.05), (1e-7, 0.05), (1e-8, 0.05), (1e-9, 0.05), (1e-10, 0.05),
              (1e-10, 5e-3), (1e-11, 5e-3)]
    chosen = None
    for rtol, max_step in ladder:
        slips, elapsed = slip_times_reference(rtol, max_step)
        err = error(slips, truth)
        print(f"reference rtol {rtol:.0e}, max step {max_step} s: slip-time error {err:.2e} s, "
              f"{elapsed:.2f} s")
        chosen = (f"rtol {rtol:.0e}, max step {max_step} s", elapsed, rtol, max_step)
        if err <= fmu_err:
            break
    else:
        print("no setting of the ladder is as accurate as the FMU; the last one is used")
    setting, t_ref, rtol, max_step = chosen
    # The same job as the FMU's 1 s communication steps: outputs every second only.
    _, t_ref_1s = slip_times_reference(rtol, max_step, dt=1.0)

    c_abi = criterion_seconds(run=not args.quick)
    print()
    print(f"{'run':<70}{'time':>12}{'reference / run':>18}")
    rows = [(f"Python reference, {setting}, outputs every 1 ms", t_ref, t_ref),
            ("FMU under fmpy (simulate_fmu, 1 ms steps)", t_fmpy, t_ref),
            ("FMU through the C ABI (60,000 steps of 1 ms)", c_abi[C_ABI_1MS], t_ref),
            (f"Python reference, {setting}, outputs every 1 s", t_ref_1s, t_ref_1s),
            ("FMU through the C ABI (60 steps of 1 s)", c_abi[C_ABI_1S], t_ref_1s)]
    for name, t, ref in rows:
        if t is None:
            print(f"{name:<70}{'(no criterion result: run without --quick)':>30}")
        else:
            print(f"{name:<70}{t * 1e3:>10.2f} ms{ref / t:>16.0f}x")

if __name__ == "__main__":
    main()
