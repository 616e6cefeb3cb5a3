"""The controller's torque and the task's terms, one evaluation at a time.

    python benchmarks/controller_step.py [--out FILE.json] [--quick] [--rounds N]

On the default closed loop, started and initialized (``harness.loop_simulator``),
at ``steps`` plant states perturbed by ~1e-6 each so that nothing is cached:

``controller_step_us_median``, ``_p99``
    One evaluation of the controller's ``tau_commanded`` output (the torque
    at the current inputs; ``tau`` is its hold), its inputs (task terms,
    reference, classifier) included.
``controller_own_us_median``
    ``TaskController.torques`` alone, its inputs already cached (the last
    state's).
``task_dynamics_us_median``
    The task's ``calc`` (``FrameTask.calc``) alone on the same states.
"""

from __future__ import annotations

import gc
import statistics
import sys
import time

import numpy as np
from harness import Benchmark, Measured, loop_simulator, main

from trajadv_drake.runs.scenario import Scenario


def controller_step_us(settings: dict, seed: int = 0) -> Measured:
    steps = settings["steps"]
    simulator, loop = loop_simulator(Scenario())
    context = simulator.get_mutable_context()
    plant = loop.plant
    plant_context = plant.GetMyMutableContextFromRoot(context)
    controller = loop.method.controller
    controller_context = controller.GetMyContextFromRoot(context)
    commanded = controller.GetOutputPort("tau_commanded")
    terms_port = controller.GetInputPort("task_terms")
    rng = np.random.default_rng(seed)
    states = loop.initial_state + 1e-6 * rng.standard_normal(
        (steps, loop.initial_state.size))
    clock = time.perf_counter_ns
    step, own, dynamics = [], [], []
    gc.collect()
    for x in states:
        plant.SetPositionsAndVelocities(plant_context, x)
        start = clock()
        commanded.Eval(controller_context)
        step.append((clock() - start) / 1e3)
    # The torques alone, their inputs cached for the last state.
    terms = terms_port.Eval(controller_context)
    gains = controller.gains(controller_context)
    posture = controller.posture(controller_context)
    for _ in range(steps):
        start = clock()
        controller.torques(controller_context, terms, gains, posture)
        own.append((clock() - start) / 1e3)
    task = loop.method.task
    scratch = plant.CreateDefaultContext()
    for x in states[::-1]:
        plant.SetPositionsAndVelocities(scratch, x)
        start = clock()
        task.calc(scratch)
        dynamics.append((clock() - start) / 1e3)
    return Measured({"controller_step_us_median": statistics.median(step),
                     "controller_step_us_p99": float(np.percentile(step, 99)),
                     "controller_own_us_median": statistics.median(own),
                     "task_dynamics_us_median": statistics.median(dynamics)})


BENCHMARK = Benchmark(
    name="controller_step", measures={"controller_step": controller_step_us},
    table=("controller_step_us_median", "controller_step_us_p99",
           "controller_own_us_median", "task_dynamics_us_median"))

if __name__ == "__main__":
    sys.exit(main([BENCHMARK], __doc__.splitlines()[0]))
