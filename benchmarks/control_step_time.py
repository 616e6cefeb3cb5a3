"""The Python time of a 1 kHz control step, step by step.

    python benchmarks/control_step_time.py [--out FILE.json] [--quick] [--rounds N]

Each step of the 1 kHz closed loop (``Scenario(control_period=0.001)``, no
push) is timed: one ``AdvanceTo`` over ``steps`` steps after a 0.1 s
warm-up, a Simulator monitor timestamping each plant step with
``perf_counter_ns``; and each step of the bare plant the same way, in the
same round. The Python cost of a control step is ``closed_step_us[k] -
median(bare_step_us)``: the callbacks, the Drake framework work they cause
(port evaluations, caching, the pybind11 crossings) and the plant outputs
only the method asks for (reaction forces, accelerations, ...).

``python_us_per_control_step_median``, ``_p99``: the median and p99 of
those, per round, then the median over rounds; ``khz_closed_step_us_median``
and ``bare_step_us_median`` the two loops' own medians. Goal: the median
at most 100 us.
"""

from __future__ import annotations

import gc
import sys
import time

import numpy as np
from harness import (
    KHZ,
    PHYSICS_STEP,
    Benchmark,
    Goal,
    Measured,
    bare_simulator,
    loop_simulator,
    main,
)
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import EventStatus

from trajadv_drake.runs.scenario import Scenario

WARM_UP = 0.1  # s simulated before the per-step timing


def step_us(simulator: Simulator, steps: int) -> np.ndarray:
    """Wall microseconds of each of the simulator's next ``steps`` plant steps.

    One ``AdvanceTo`` runs them all; a monitor (called by the Simulator
    after each of its steps) takes a timestamp at each plant step's time, and
    a plant step's time is the difference of consecutive ones, so the
    Simulator step that ``human_hold``'s sample between two plant steps
    takes is counted in the plant step it falls in. (One ``AdvanceTo`` per
    step would add the per-call work, such as collecting every system's
    witness functions, to each.)
    """
    clock = time.perf_counter_ns
    stamps = np.empty(steps + 1, dtype=np.int64)
    taken = [0]

    def monitor(context):
        j = context.get_time() / PHYSICS_STEP
        if abs(j - round(j)) < 1e-6:
            if taken[0] <= steps:
                stamps[taken[0]] = clock()
            taken[0] += 1
        return EventStatus.Succeeded()

    simulator.set_monitor(monitor)
    start = simulator.get_context().get_time()
    gc.collect()
    simulator.AdvanceTo(start + (steps + 0.5) * PHYSICS_STEP)
    simulator.clear_monitor()
    return np.diff(stamps) / 1e3


def timed_steps(simulator: Simulator, steps: int) -> tuple[np.ndarray, int]:
    """``step_us`` after the warm-up, and the Simulator steps it took."""
    simulator.AdvanceTo(WARM_UP)
    taken = simulator.get_num_steps_taken()
    us = step_us(simulator, steps)
    return us, simulator.get_num_steps_taken() - taken


def python_step_us(settings: dict) -> Measured:
    """The 1 kHz loop's per-control-step wall time less the bare plant's."""
    steps = settings["steps"]
    closed_us, closed_steps = timed_steps(
        loop_simulator(Scenario(control_period=KHZ))[0], steps)
    bare_us, bare_steps = timed_steps(bare_simulator(), steps)
    python = closed_us - np.median(bare_us)
    return Measured(
        {"python_us_per_control_step_median": float(np.median(python)),
         "python_us_per_control_step_p99": float(np.percentile(python, 99)),
         "khz_closed_step_us_median": float(np.median(closed_us)),
         "bare_step_us_median": float(np.median(bare_us))},
        {"closed_steps_taken": closed_steps, "bare_steps_taken": bare_steps,
         "calls": steps, "warm_up_s": WARM_UP})


BENCHMARK = Benchmark(
    name="control_step_time",
    measures={"python_us_per_control_step": python_step_us},
    goals={"python_us_per_control_step_median": Goal(
        "<=", 100.0, "Python per 1 kHz control step, median <= 100 us")},
    table=("python_us_per_control_step_median", "python_us_per_control_step_p99",
           "khz_closed_step_us_median", "bare_step_us_median"))

if __name__ == "__main__":
    sys.exit(main([BENCHMARK], __doc__.splitlines()[0]))
