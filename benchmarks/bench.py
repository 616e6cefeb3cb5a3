"""Speed of the closed loop, side by side with its plant and a C++ peer.

    python benchmarks/bench.py --out bench.json [--skip-reproduce]

On one plant (``add_leg_plant``, discrete at the 1 ms control period) it
measures:

1. ``bare_plant_rtf``: the plant alone, zero actuation, gravity on;
2. ``cpp_controller_rtf``: the plant under Drake's C++
   ``InverseDynamicsController``, behind a 1 ms ZeroOrderHold, tracking a
   joint sinusoid from a C++ TrajectorySource: no Python in the loop;
3. ``closed_loop_rtf``, ``closed_loop_rtf_wrench_a``: ``simulate`` of the
   paper's closed loop, without and with the paper's wrench (a);
4. ``controller_step_us_*``: one discrete update of the ``controller``
   system, its inputs (reference, classifier) and the task dynamics included,
   at a slightly different plant state each call so nothing is cached;
5. ``framework_floor_rtf``: the same closed loop with every Python system's
   per-step math replaced by a constant write (same diagram, ports, input
   Evals, events and loggers): what Drake's framework and the Python
   callbacks cost for this diagram's shape, the ceiling of any Python body;
6. ``peak_rss_mb`` of this process and ``reproduce_wall_s`` of
   ``trajadv reproduce`` in a subprocess.

A real-time factor is simulated seconds over wall seconds, the median of
``REPEATS`` runs; the machine is shared, so medians throughout. Writes the
numbers, their ratios, the machine and the goals (pass/fail) as JSON and
prints a table.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import platform
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from importlib.metadata import version
from pathlib import Path

import numpy as np
from pydrake.systems.analysis import ResetIntegratorFromFlags, Simulator
from pydrake.systems.controllers import InverseDynamicsController
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import (ConstantVectorSource, TrajectorySource,
                                        ZeroOrderHold)
from pydrake.trajectories import PiecewisePolynomial

from trajadv_drake.advancement import Advancement
from trajadv_drake.classifier import Classifier
from trajadv_drake.controller import Controller
from trajadv_drake.diagram import build_closed_loop
from trajadv_drake.ft_sensor import ForceTorqueSensor
from trajadv_drake.human import Human
from trajadv_drake.plant import HOME, add_leg_plant
from trajadv_drake.psi_ddot import PsiDdotDelay
from trajadv_drake.reference import Reference
from trajadv_drake.scenario import Scenario, WrenchPulse
from trajadv_drake.simulation import simulate

PERIOD = 0.001  # s, the control period and the plant's step
DURATION = 20.0  # s simulated per real-time-factor run
REPEATS = 3
STEPS = 2000  # controller updates timed
WRENCH_A = WrenchPulse(start=9.0, duration=0.75, wrench=[10, 0, 0, 0, 0, 0])
GOALS = {  # key: (comparison, threshold, what)
    "controller_step_us_median": ("<=", 40.0, "controller step median <= 40 us"),
    "closed_loop_over_bare": (">=", 0.3, "closed-loop RTF >= 0.3 x bare plant"),
    "reproduce_wall_s": ("<=", 20.0, "trajadv reproduce <= 20 s"),
}


def real_time_factor(diagram, set_state, *, integrator: str | None = None
                     ) -> float:
    """Simulated over wall seconds of one ``DURATION`` run, from ``set_state``."""
    simulator = Simulator(diagram)
    if integrator:
        ResetIntegratorFromFlags(simulator, integrator, PERIOD)
    set_state(simulator.get_mutable_context())
    simulator.Initialize()
    start = time.perf_counter()
    simulator.AdvanceTo(DURATION)
    return DURATION / (time.perf_counter() - start)


def bare_plant_rtf() -> float:
    """The leg alone: zero actuation from a ConstantVectorSource, gravity on."""
    builder = DiagramBuilder()
    plant = add_leg_plant(builder, time_step=PERIOD)
    zero = builder.AddSystem(ConstantVectorSource(np.zeros(plant.num_actuators())))
    builder.Connect(zero.get_output_port(), plant.get_actuation_input_port())
    diagram = builder.Build()
    return real_time_factor(diagram, lambda context: None)


def joint_sinusoid(amplitude=0.1, frequency=0.5) -> PiecewisePolynomial:
    """``q_d(t) = HOME + a sin(2 pi f t + phase_j)``, cubic, sampled every 10 ms."""
    t = np.arange(0.0, DURATION + 0.5, 0.01)
    phase = np.linspace(0.0, np.pi, len(HOME))
    w = 2 * np.pi * frequency
    q = np.asarray(HOME)[:, None] + amplitude * np.sin(w * t + phase[:, None])
    qdot = amplitude * w * np.cos(w * t + phase[:, None])
    return PiecewisePolynomial.CubicHermite(t, q, qdot)


def cpp_controller_rtf() -> tuple[float, dict]:
    """The leg under Drake's InverseDynamicsController, all C++.

    The controller's model is a second copy of the same plant. Its PID
    integral is continuous state (ki = 0), integrated by explicit Euler at
    the 1 ms period; its torque is held by a 1 ms ZeroOrderHold, so it is
    computed once per control period like ``controller``'s.
    """
    builder = DiagramBuilder()
    plant = add_leg_plant(builder, time_step=PERIOD)
    model_builder = DiagramBuilder()  # owns the controller's model plant
    model = add_leg_plant(model_builder, time_step=PERIOD)
    n = plant.num_positions()
    controller = builder.AddSystem(InverseDynamicsController(
        model, kp=np.full(n, 100.0), ki=np.zeros(n), kd=np.full(n, 20.0),
        has_reference_acceleration=False))
    hold = builder.AddSystem(ZeroOrderHold(PERIOD, plant.num_actuators()))
    trajectory = joint_sinusoid()
    desired = builder.AddSystem(TrajectorySource(trajectory, 1))
    builder.Connect(plant.get_state_output_port(),
                    controller.get_input_port_estimated_state())
    builder.Connect(desired.get_output_port(),
                    controller.get_input_port_desired_state())
    builder.Connect(controller.get_output_port_control(), hold.get_input_port())
    builder.Connect(hold.get_output_port(), plant.get_actuation_input_port())
    diagram = builder.Build()

    def start_on_trajectory(context):
        x0 = np.concatenate([trajectory.value(0.0).ravel(),
                             trajectory.derivative(1).value(0.0).ravel()])
        plant.SetPositionsAndVelocities(
            plant.GetMyMutableContextFromRoot(context), x0)

    rtf = real_time_factor(diagram, start_on_trajectory,
                           integrator="explicit_euler")
    return rtf, {"kp": 100.0, "kd": 20.0, "integrator": "explicit_euler 1 ms",
                 "trajectory": "HOME + 0.1 sin(2 pi 0.5 t + phase_j) rad"}


def closed_loop_rtf(scenario: Scenario) -> float:
    """``DURATION / wall`` of ``simulate(scenario)``: build, run, collect logs."""
    start = time.perf_counter()
    simulate(scenario)
    return scenario.duration / (time.perf_counter() - start)


@contextlib.contextmanager
def constant_bodies():
    """Replaces each Python system's per-step math by a constant write.

    Every replaced handler evaluates the same input ports as the real one, so
    upstream outputs are computed and cached as in the real loop; only the
    numpy and MultibodyPlant work of the bodies themselves is gone. The
    human's force on the plant stays as it is (a memoized time lookup).
    """
    zeros = {n: np.zeros(n) for n in (1, 3, 6)}
    pose = np.array([1.0, 0, 0, 0, 0, 0, 0])  # the identity quaternion, origin

    def vector(size):
        value = pose if size == 7 else zeros[size]
        return lambda self, context, output: output.SetFromVector(value)

    def update(*states):  # (attribute of the state index, size, held value)
        held = [(name, np.full(size, value)) for name, size, value in states]

        def write(self, context, discrete_state):
            for name, value in held:
                discrete_state.set_value(getattr(self, name), value)
        return write

    def evaluating(body, *ports):
        def handler(self, context, out):
            for port in ports:
                getattr(self, port).Eval(context)
            body(self, context, out)
        return handler

    patches = {
        (Controller, "_update"): evaluating(
            update(("_tau", 6, 0.0), ("_saturated", 6, 0.0)), "_state", "_x_d",
            "_xdot_d", "_xddot_d", "_correction", "_wrench"),
        (Controller, "_calc_position"): evaluating(vector(3), "_state"),
        (Controller, "_calc_velocity"): evaluating(vector(6), "_state"),
        (Controller, "_calc_lyapunov"): evaluating(
            vector(1), "_state", "_x_d", "_xdot_d"),
        (Classifier, "_calc_split"): evaluating(
            lambda self, context, value: value.set_value((0.0, zeros[6])),
            "_state", "_wrench", "_xdot_d"),
        (Advancement, "_update"): evaluating(
            update(("_psi", 1, 0.0), ("_psi_dot", 1, 1.0)),
            "_correction_port", "_state_port"),
        (ForceTorqueSensor, "_update"): evaluating(
            update(("_reading", 6, 0.0)), "_state", "_reactions",
            "_accelerations", "_noise"),
        (Reference, "_calc_pose"): evaluating(vector(7), "_psi"),
        (Reference, "_calc_velocity"): evaluating(vector(6), "_psi", "_psi_dot"),
        (Reference, "_calc_acceleration"): evaluating(
            vector(6), "_psi", "_psi_dot", "_psi_ddot"),
        (Human, "_calc_wrench"): vector(6),
        (PsiDdotDelay, "_update"): evaluating(
            update(("_history", 2, 1.0), ("_psi_ddot", 1, 0.0)), "_input"),
    }
    saved = {key: getattr(*key) for key in patches}
    try:
        for (cls, name), body in patches.items():
            setattr(cls, name, body)
        yield
    finally:
        for (cls, name), body in saved.items():
            setattr(cls, name, body)


def framework_floor_rtf() -> float:
    """The RTF of the closed loop whose Python bodies do no math."""
    with constant_bodies():
        loop = build_closed_loop(Scenario(duration=DURATION))

    def start_on_reference(context):
        loop.plant.SetPositionsAndVelocities(
            loop.plant.GetMyMutableContextFromRoot(context), loop.initial_state)

    return real_time_factor(loop.diagram, start_on_reference)


def controller_step_us(steps: int = STEPS, seed: int = 0) -> dict[str, float]:
    """Wall time of the controller's discrete update, in microseconds.

    Each call perturbs the plant state by ~1e-6 so that the inputs (reference,
    classifier) and TaskDynamics recompute, as in a simulation step.
    ``task_dynamics_us_median`` times ``TaskDynamics.at`` alone on the same
    states; ``controller_own_us_median`` the controller's update handler with
    its inputs and the dynamics already computed.
    """
    loop = build_closed_loop(Scenario())
    context = loop.diagram.CreateDefaultContext()
    plant_context = loop.plant.GetMyMutableContextFromRoot(context)
    controller = loop.system("controller")
    controller_context = controller.GetMyContextFromRoot(context)
    rng = np.random.default_rng(seed)
    states = loop.initial_state + 1e-6 * rng.standard_normal(
        (steps, loop.initial_state.size))
    step, dynamics = [], []
    for x in states:
        loop.plant.SetPositionsAndVelocities(plant_context, x)
        start = time.perf_counter_ns()
        controller.EvalUniquePeriodicDiscreteUpdate(controller_context)
        step.append((time.perf_counter_ns() - start) / 1e3)
    for x in states[::-1]:  # reversed: each differs from the cached one
        start = time.perf_counter_ns()
        loop.dynamics.at(x)
        dynamics.append((time.perf_counter_ns() - start) / 1e3)
    # The controller's own work: its update handler, called directly, with its
    # inputs and the shared dynamics already computed (cached) for this state.
    discrete = controller.AllocateDiscreteVariables()
    own = []
    for _ in range(steps):
        start = time.perf_counter_ns()
        controller._update(controller_context, discrete)
        own.append((time.perf_counter_ns() - start) / 1e3)
    return {"controller_step_us_median": statistics.median(step),
            "controller_step_us_p99": float(np.percentile(step, 99)),
            "controller_own_us_median": statistics.median(own),
            "task_dynamics_us_median": statistics.median(dynamics)}


def reproduce_wall_s(timeout: float = 1800.0) -> tuple[float | None, str]:
    """Wall seconds of ``trajadv reproduce --out TMP``, or None and why."""
    trajadv = shutil.which("trajadv", path=os.path.dirname(sys.executable))
    command = ([trajadv] if trajadv else
               [sys.executable, "-m", "trajadv_drake.cli"]) + ["reproduce", "--out"]
    with tempfile.TemporaryDirectory(prefix="trajadv-bench-") as tmp:
        start = time.perf_counter()
        try:
            done = subprocess.run(command + [str(Path(tmp) / "out")],
                                  capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return None, f"timed out after {timeout:.0f} s"
        wall = time.perf_counter() - start
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["no output"])[-1]
        return None, f"exit {done.returncode}: {last[:200]}"
    return wall, "ok"


def median_of(measure, *args) -> tuple[float, list[float]]:
    runs = [measure(*args) for _ in range(REPEATS)]
    return statistics.median(runs), runs


def check(results: dict) -> dict:
    goals = {}
    for key, (op, threshold, what) in GOALS.items():
        value = results.get(key)
        ok = None if value is None else (
            value <= threshold if op == "<=" else value >= threshold)
        goals[key] = {"goal": what, "value": value, "threshold": threshold,
                      "pass": ok}
    return goals


def machine() -> dict:
    return {"cores": os.cpu_count(), "python": platform.python_version(),
            "drake": version("drake"), "numpy": np.__version__,
            "platform": platform.platform(), "processor": platform.machine(),
            "load_average_after": os.getloadavg()}


def table(results: dict) -> str:
    rows = [(key, results[key]) for key in (
        "bare_plant_rtf", "cpp_controller_rtf", "closed_loop_rtf",
        "closed_loop_rtf_wrench_a", "closed_loop_over_bare",
        "closed_loop_over_cpp", "framework_floor_rtf",
        "framework_floor_over_bare", "bare_plant_us_per_step",
        "framework_floor_us_per_step", "closed_loop_us_per_step",
        "controller_step_us_median",
        "controller_step_us_p99", "controller_own_us_median",
        "task_dynamics_us_median", "peak_rss_mb",
        "reproduce_wall_s")]
    lines = [f"{'measure':<28} {'value':>10}"]
    for key, value in rows:
        text = "null" if value is None else f"{value:10.3f}"
        lines.append(f"{key:<28} {text:>10}")
    lines.append("")
    for goal in results["goals"].values():
        verdict = {True: "PASS", False: "FAIL", None: "n/a"}[goal["pass"]]
        lines.append(f"{verdict:<5} {goal['goal']}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("--out", required=True, help="JSON file to write")
    args.add_argument("--skip-reproduce", action="store_true",
                      help="do not time `trajadv reproduce`")
    args = args.parse_args(argv)

    results, runs, notes = {}, {}, {}
    load_before = os.getloadavg()
    results["bare_plant_rtf"], runs["bare_plant_rtf"] = median_of(bare_plant_rtf)
    cpp = [cpp_controller_rtf() for _ in range(REPEATS)]
    runs["cpp_controller_rtf"] = [rtf for rtf, _ in cpp]
    results["cpp_controller_rtf"] = statistics.median(runs["cpp_controller_rtf"])
    notes["cpp_controller"] = cpp[0][1]
    results["closed_loop_rtf"], runs["closed_loop_rtf"] = median_of(
        closed_loop_rtf, Scenario(duration=DURATION))
    results["closed_loop_rtf_wrench_a"], runs["closed_loop_rtf_wrench_a"] = \
        median_of(closed_loop_rtf, Scenario(duration=DURATION, wrenches=[WRENCH_A]))
    results["closed_loop_over_bare"] = (results["closed_loop_rtf"]
                                        / results["bare_plant_rtf"])
    results["closed_loop_over_cpp"] = (results["closed_loop_rtf"]
                                       / results["cpp_controller_rtf"])
    results["framework_floor_rtf"], runs["framework_floor_rtf"] = median_of(
        framework_floor_rtf)
    results["framework_floor_over_bare"] = (results["framework_floor_rtf"]
                                            / results["bare_plant_rtf"])
    # Wall time per 1 ms step.
    for key in ("bare_plant", "framework_floor", "closed_loop"):
        results[f"{key}_us_per_step"] = PERIOD / results[f"{key}_rtf"] * 1e6
    results.update(controller_step_us())
    results["peak_rss_mb"] = resource.getrusage(
        resource.RUSAGE_SELF).ru_maxrss / 1024  # KiB on Linux
    if args.skip_reproduce:
        results["reproduce_wall_s"], notes["reproduce"] = None, "skipped"
    else:
        results["reproduce_wall_s"], notes["reproduce"] = reproduce_wall_s()
    results["runs"] = runs
    results["notes"] = notes
    results["machine"] = machine() | {"load_average_before": load_before}
    results["settings"] = {"period_s": PERIOD, "duration_s": DURATION,
                           "repeats": REPEATS, "controller_steps": STEPS}
    results["goals"] = check(results)

    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(results, indent=2) + "\n")
    print(table(results))
    print(f"\nwrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
