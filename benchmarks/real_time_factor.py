"""The closed loop's real-time factor, against its bare plant.

    python benchmarks/real_time_factor.py [--out FILE.json] [--quick] [--rounds N]

A real-time factor (RTF) is simulated seconds over the wall seconds of
``Simulator.AdvanceTo`` alone: the diagram is built (``closed_loop_for``),
its Context started (``ClosedLoop.start``) and the simulator initialized
before the clock starts, and no log is collected after it stops. The
default scenario (``Scenario()``) steps the plant every 1 ms and runs every
block of the method, the human and the F/T sensor once per 10 ms control
period. Measures, each round back to back (``harness``):

``bare_plant_rtf``
    The leg plant alone (``add_leg_plant``, discrete at 1 ms, gravity on),
    zero actuation from a ConstantVectorSource, from HOME at rest;
    ``bare_duration_s`` simulated seconds.
``closed_loop_rtf``, ``closed_loop_rtf_wrench_a``
    The default closed loop for ``loop_duration_s``, without a push and
    with Table I's wrench (a) (10 N along +x for 0.75 s at t = 8 s; at a
    third of the run when it is shorter than 9.5 s).
    ``closed_loop_over_bare`` = ``closed_loop_rtf / bare_plant_rtf``.
``khz_closed_loop_rtf``, ``khz_over_bare``
    As ``closed_loop_rtf`` with ``Scenario(control_period=0.001)``: every
    block at 1 kHz, one control step per physics step.
``simulate_rtf``
    For information: ``duration / wall`` of the whole ``simulate(scenario)``
    on the default scenario (its diagram already built), running and
    rebuilding the log.
``*_us_per_step``
    Wall microseconds per 1 ms physics step, ``1 ms / RTF * 1e6``, of the
    bare plant and the default and the 1 kHz closed loop.

Goals: ``closed_loop_over_bare >= 0.5``, ``khz_over_bare >= 0.15``.
"""

from __future__ import annotations

import gc
import sys
import time

from harness import KHZ, Benchmark, Goal, bare_plant_rtf, closed_loop_rtf, main, ratio, us_per_step

from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import Scenario, WrenchPulse

PUSH_START = 8.0  # s, Table I's push start (in the reference's +x phase)
WRENCH_A = [10.0, 0, 0, 0, 0, 0]  # Table I (a), paper order, N


def push_start(settings: dict) -> float:
    loop_s = settings["loop_duration_s"]
    return PUSH_START if loop_s >= PUSH_START + 1.5 else loop_s / 3


def default_loop_rtf(settings: dict) -> float:
    return closed_loop_rtf(Scenario(duration=settings["loop_duration_s"]))


def khz_loop_rtf(settings: dict) -> float:
    return closed_loop_rtf(Scenario(duration=settings["loop_duration_s"],
                                    control_period=KHZ))


def wrench_a_rtf(settings: dict) -> float:
    push = WrenchPulse(start=push_start(settings), duration=0.75, wrench=WRENCH_A)
    return closed_loop_rtf(Scenario(duration=settings["loop_duration_s"],
                                    wrenches=[push]))


def simulate_rtf(settings: dict) -> float:
    """``duration / wall`` of ``simulate(scenario)``: run, rebuild the logs."""
    scenario = Scenario(duration=settings["loop_duration_s"])
    gc.collect()
    start = time.perf_counter()
    simulate(scenario)
    return scenario.duration / (time.perf_counter() - start)


BENCHMARK = Benchmark(
    name="real_time_factor",
    measures={"bare_plant_rtf": bare_plant_rtf,
              "closed_loop_rtf": default_loop_rtf,
              "khz_closed_loop_rtf": khz_loop_rtf,
              "closed_loop_rtf_wrench_a": wrench_a_rtf,
              "simulate_rtf": simulate_rtf},
    derived={"closed_loop_over_bare": ratio("closed_loop_rtf", "bare_plant_rtf"),
             "khz_over_bare": ratio("khz_closed_loop_rtf", "bare_plant_rtf"),
             "bare_plant_us_per_step": us_per_step("bare_plant_rtf"),
             "closed_loop_us_per_step": us_per_step("closed_loop_rtf"),
             "khz_closed_loop_us_per_step": us_per_step("khz_closed_loop_rtf")},
    goals={"closed_loop_over_bare": Goal(
               ">=", 0.5, "default closed-loop RTF >= 0.5 x bare plant"),
           "khz_over_bare": Goal(
               ">=", 0.15, "1 kHz closed-loop RTF >= 0.15 x bare plant")},
    table=("bare_plant_rtf", "closed_loop_rtf", "closed_loop_rtf_wrench_a",
           "simulate_rtf", "khz_closed_loop_rtf", "closed_loop_over_bare",
           "khz_over_bare", "bare_plant_us_per_step", "closed_loop_us_per_step",
           "khz_closed_loop_us_per_step"))

if __name__ == "__main__":
    sys.exit(main([BENCHMARK], __doc__.splitlines()[0]))
