"""What the method's block structure costs: the same loop with one fused block.

    python benchmarks/fused.py [--out fused.json] [--quick] [--rounds R]

A measurement prototype, not a design to use: ``FusedMethod`` is one
LeafSystem whose one periodic update does, on the same library functions,
what ``task_space``, ``reference``, ``classifier``, ``advancement``,
``psi_ddot_delay`` and ``controller`` (which holds its torque) do as six
blocks (``FrameTask.calc``, ``ReferencePath.evaluate``, ``classify``,
``advancement_rate``, ``desired_acceleration``, ``control_torques``). The
station (plant, human, F/T sensor) is the library's, unchanged. Both loops
run at 1 kHz control on the 1 ms plant with a continuous 10 N push along the
reference's motion (+x, from 0.4 s), in interleaved rounds (``harness``);
each of ``steps`` steps after a 0.5 s warm-up is timed by a Simulator
monitor (at each plant step's time) on the thread's CPU clock
(``time.thread_time_ns``: the machine is shared, so CPU time is steadier
than wall time). Reported, each the median over the rounds: the 10th
percentile and the median of each loop's microseconds per step
(``*_us_per_step_p10``, ``_median``), the bare plant's, and each loop's
Python cost per control step (``*_python_us_per_control_step_*``: its step
less the bare plant's), and ``structure_cost_us_median``, the structured
loop's Python cost less the fused one's. A fused loop that tracks like the
structured one (``*_psi_minus_t_at_1_5_s``, both loops, once) gives the
floor of any design built from these library functions. Both loops also
run at the default 10 ms control period: ``*_over_bare_10ms`` is the bare
plant's mean CPU time per plant step over the loop's.
"""

from __future__ import annotations

import gc
import math
import sys
import time

import numpy as np
from harness import KHZ, Benchmark, Measured, bare_plant, main
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder, LeafSystem

from trajadv_drake.method.controllers.controller import control_torques, desired_acceleration
from trajadv_drake.method.core.classifier import classify
from trajadv_drake.method.core.laws import advancement_rate
from trajadv_drake.method.core.reference import acceleration, pose_vector, velocity
from trajadv_drake.method.tasks.frame_task import FrameTask
from trajadv_drake.method.tasks.masks import MASKS, row_index
from trajadv_drake.method.tasks.task import task_rows
from trajadv_drake.runs.closed_loop import closed_loop_for
from trajadv_drake.runs.scenario import Scenario, WrenchPulse, method_config, reference_path
from trajadv_drake.runs.station import AddStation

WARM_UP = 0.5  # s simulated before the timed steps
# A continuous 10 N push along the reference's first motion (+x), from 0.4 s.
PUSH = WrenchPulse(start=0.4, duration=math.inf, ramp=0.1,
                   wrench=[10.0, 0, 0, 0, 0, 0])
KHZ_SCENARIO = Scenario(duration=100.0, control_period=KHZ, wrenches=[PUSH])
DEFAULT_SCENARIO = Scenario(duration=100.0, wrenches=[PUSH])  # 10 ms control


class FusedMethod(LeafSystem):
    """The whole method in one periodic update (state: psi, psi_dot, the
    previous psi_dot, tau)."""

    def __init__(self, plant, frame, path, config):
        super().__init__()
        self.plant, self.path, self.config = plant, path, config
        self.task = FrameTask(plant, frame, mask=MASKS[config.gains.task])
        self.plant_context = plant.CreateDefaultContext()  # prototype only
        gains = config.gains
        self.gains, self.kp, self.kd = gains, gains.kp(), gains.kd()
        self.rows = row_index(task_rows(self.task))
        self.B_pinv = np.linalg.pinv(plant.MakeActuationMatrix())
        self.posture = plant.GetDefaultPositions()
        self.state = self.DeclareVectorInputPort("plant_state", plant.num_multibody_states())
        self.wrench = self.DeclareVectorInputPort("wrench_measured", 6)
        self.psi = self.DeclareDiscreteState([0.0, 1.0, 1.0])
        self.tau = self.DeclareDiscreteState(plant.num_actuated_dofs())
        self.DeclareStateOutputPort("tau", self.tau)
        self.DeclareStateOutputPort("psi", self.psi)
        self.DeclarePeriodicDiscreteUpdateEvent(config.control_period, 0.0, self.update)
        self.DeclareInitializationDiscreteUpdateEvent(self.update_tau_only)

    def step(self, context):
        config, gains, h = self.config, self.gains, self.config.control_period
        psi, psi_dot, previous = context.get_discrete_state(self.psi).value()
        self.plant.SetPositionsAndVelocities(self.plant_context, self.state.Eval(context))
        terms = self.task.calc(self.plant_context)
        point = self.path.evaluate(psi)
        # The one-step-delayed difference, as psi_ddot_delay gives it.
        psi_ddot = (psi_dot - previous) / h
        x_d, xdot_d = pose_vector(point), velocity(point, psi_dot)
        xddot_d = acceleration(point, psi_dot, psi_ddot)
        wrench = self.wrench.Eval(context)
        _, correction = classify(terms.Omega @ wrench, xdot_d, config.alpha_min)
        xddot_star = desired_acceleration(terms, self.kp, self.kd, x_d,
                                          xdot_d, xddot_d, correction)
        tau = control_torques(
            terms, self.rows, xddot_star, wrench, self.posture,
            posture_kp=gains.posture_kp, posture_kd=gains.posture_kd,
            pinv_damping=gains.pinv_damping, B_pinv=self.B_pinv)
        limit = gains.torque_limit
        tau = np.minimum(np.maximum(tau, -limit), limit)
        new_psi_dot = 1.0
        if correction.any():
            new_psi_dot = advancement_rate(
                terms.twist, point.d_psi, psi_dot_upper=config.psi_dot_upper,
                regularization=config.regularization)
        return [psi + h * new_psi_dot, new_psi_dot, psi_dot], tau

    def update(self, context, discrete_state):
        psi, tau = self.step(context)
        discrete_state.set_value(self.psi, psi)
        discrete_state.set_value(self.tau, tau)

    def update_tau_only(self, context, discrete_state):
        discrete_state.set_value(self.tau, self.step(context)[1])


_FUSED: dict = {}


def fused_loop(scenario: Scenario):
    """``(diagram, setup, method)`` of the fused loop for ``scenario`` (built once)."""
    key = scenario.control_period
    if key in _FUSED:
        return _FUSED[key]
    builder = DiagramBuilder()
    station = AddStation(builder, scenario)
    plant, foot = station.plant, station.frame
    home = plant.CreateDefaultContext()
    path = reference_path(scenario.reference, foot.CalcPoseInWorld(home))
    method = builder.AddSystem(FusedMethod(plant, foot, path, method_config(scenario)))
    builder.Connect(station.port("plant_state"), method.GetInputPort("plant_state"))
    builder.Connect(station.wrench_measured_output, method.GetInputPort("wrench_measured"))
    builder.Connect(method.GetOutputPort("tau"), station.port("actuation"))
    diagram = builder.Build()
    J = FrameTask(plant, foot).calc(home).J
    v0 = np.linalg.lstsq(J, path.evaluate(0.0).d_psi, rcond=None)[0]
    x0 = np.concatenate([plant.GetPositions(home), v0])

    def setup(context):  # the pushes are the station's defaults
        plant.SetPositionsAndVelocities(plant.GetMyMutableContextFromRoot(context), x0)

    _FUSED[key] = diagram, setup, method
    return _FUSED[key]


def structured_loop(scenario: Scenario):
    loop = closed_loop_for(scenario)
    return loop.diagram, lambda context: loop.start(context, scenario), loop


def step_cpu_us(diagram, setup, steps: int):
    """CPU microseconds of each of ``steps`` plant steps after the warm-up."""
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    if setup:
        setup(context)
    simulator.Initialize()
    simulator.AdvanceTo(WARM_UP)
    stamps = []

    def monitor(context):
        # At plant steps only: human_hold samples between two of them.
        j = context.get_time() / KHZ
        if abs(j - round(j)) < 1e-6:
            stamps.append(time.thread_time_ns())

    simulator.set_monitor(monitor)
    gc.collect()
    simulator.AdvanceTo(WARM_UP + steps * KHZ)
    return np.diff(np.array(stamps)) / 1e3, simulator.get_context()


def loops_cpu_us(settings: dict) -> Measured:
    """The bare plant, then each loop at 1 kHz and at 10 ms, one round."""
    steps = settings["steps"]
    bare = step_cpu_us(bare_plant(), None, steps)[0]
    out = {"bare_us_per_step_p10": float(np.percentile(bare, 10)),
           "bare_us_per_step_median": float(np.median(bare))}
    for scenario, khz in ((KHZ_SCENARIO, True), (DEFAULT_SCENARIO, False)):
        for name, build in (("structured", structured_loop), ("fused", fused_loop)):
            diagram, setup, _ = build(scenario)
            us = step_cpu_us(diagram, setup, steps)[0]
            if khz:
                out[f"{name}_us_per_step_p10"] = float(np.percentile(us, 10))
                out[f"{name}_us_per_step_median"] = float(np.median(us))
            else:
                # At 10 ms control one plant step in ten carries the control
                # step: the mean over the steps, against the bare plant's.
                out[f"{name}_over_bare_10ms"] = float(np.mean(bare) / np.mean(us))
    return Measured(out)


def python_cost(name: str, statistic: str):
    return lambda r: r[f"{name}_us_per_step_{statistic}"] - r[f"bare_us_per_step_{statistic}"]


def same_behaviour(settings: dict) -> Measured:
    """psi - t at 1.5 s under the push, both loops at 1 kHz."""
    out = {}
    for name, build in (("fused", fused_loop), ("structured", structured_loop)):
        diagram, setup, system = build(KHZ_SCENARIO)
        _, context = step_cpu_us(diagram, setup, 1000)
        psi = (system.GetOutputPort("psi").Eval(system.GetMyContextFromRoot(context))
               if name == "fused" else system.method.psi_output.Eval(
                   system.method.diagram.GetMyContextFromRoot(context)))
        out[f"{name}_psi_minus_t_at_1_5_s"] = float(psi[0] - context.get_time())
    return Measured(out)


BENCHMARK = Benchmark(
    name="fused", measures={"loops_cpu_us": loops_cpu_us},
    derived={f"{name}_python_us_per_control_step_{s}": python_cost(name, s)
             for name in ("structured", "fused") for s in ("p10", "median")}
    | {"structure_cost_us_median": lambda r: (
        r["structured_us_per_step_median"] - r["fused_us_per_step_median"])},
    once=same_behaviour,
    table=("bare_us_per_step_median", "structured_us_per_step_median",
           "fused_us_per_step_median", "structured_python_us_per_control_step_median",
           "fused_python_us_per_control_step_median", "structure_cost_us_median",
           "structured_over_bare_10ms", "fused_over_bare_10ms",
           "structured_psi_minus_t_at_1_5_s", "fused_psi_minus_t_at_1_5_s"))

if __name__ == "__main__":
    sys.exit(main([BENCHMARK], __doc__.splitlines()[0]))
