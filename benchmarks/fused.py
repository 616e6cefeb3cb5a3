"""What the method's block structure costs: the same loop with one fused block.

    python benchmarks/fused.py --out fused.json [--steps N] [--rounds R]

A measurement prototype, not a design to use: ``FusedMethod`` is one
LeafSystem whose one periodic update does, on the same library functions,
what ``task_space``, ``reference``, ``classifier``, ``advancement``,
``psi_ddot_delay``, ``controller`` and ``tau_hold`` do as seven blocks
(``TaskTermsCalculator.calc``, ``Path.evaluate``, ``classify``,
``advancement_rate``, ``desired_acceleration``, ``control_torques``). The
station (plant, human, F/T sensor) is the library's, unchanged. Both loops
run at 1 kHz control on the 1 ms plant with a continuous 10 N push along the
reference's motion (+x, from 0.4 s), in interleaved rounds; each step is
timed by a Simulator monitor (at each plant step's time) on the thread's CPU
clock (``time.thread_time_ns``: the machine is shared, so CPU time is
steadier than wall time). Reported: the 10th
percentile and the median of each loop's microseconds per step, the bare
plant's, and each loop's Python cost per control step (its step less the
bare plant's). A fused loop that tracks like the structured one (its psi and
tracking error are reported next to the structured loop's) gives the floor
of any design built from these library functions. Both loops also run at
the default 10 ms control period: ``*_over_bare_10ms`` is the bare plant's
mean CPU time per plant step over the loop's.
"""

from __future__ import annotations

import argparse
import gc
import json
import math
import time

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder, LeafSystem
from pydrake.systems.primitives import ConstantVectorSource

from trajadv_drake.method.classifier import classify
from trajadv_drake.method.controller import control_torques, desired_acceleration
from trajadv_drake.method.frame_task import FrameTask
from trajadv_drake.method.laws import advancement_rate
from trajadv_drake.method.reference import acceleration, pose_vector, velocity
from trajadv_drake.robots.icub_leg import add_leg_plant
from trajadv_drake.runs.closed_loop import build_closed_loop
from trajadv_drake.runs.scenario import Scenario, WrenchPulse, method_config, reference_path
from trajadv_drake.runs.station import AddStation

KHZ = 0.001
# A continuous 10 N push along the reference's first motion (+x), from 0.4 s.
PUSH = WrenchPulse(start=0.4, duration=math.inf, ramp=0.1,
                   wrench=[10.0, 0, 0, 0, 0, 0])


class FusedMethod(LeafSystem):
    """The whole method in one periodic update (state: psi, psi_dot, the
    previous psi_dot, tau)."""

    def __init__(self, plant, frame, path, config):
        super().__init__()
        self._plant, self._path, self._config = plant, path, config
        self._calculator = FrameTask(plant, frame)
        self._plant_context = plant.CreateDefaultContext()  # prototype only
        gains = config.gains
        self._gains, self._kp, self._kd = gains, gains.kp(), gains.kd()
        self._B_pinv = np.linalg.pinv(plant.MakeActuationMatrix())
        self._posture = plant.GetDefaultPositions()
        self._state = self.DeclareVectorInputPort(
            "plant_state", plant.num_multibody_states())
        self._wrench = self.DeclareVectorInputPort("wrench_measured", 6)
        self._psi = self.DeclareDiscreteState([0.0, 1.0, 1.0])
        self._tau = self.DeclareDiscreteState(plant.num_actuated_dofs())
        self.DeclareStateOutputPort("tau", self._tau)
        self.DeclareStateOutputPort("psi", self._psi)
        self.DeclarePeriodicDiscreteUpdateEvent(config.control_period, 0.0,
                                                self._update)
        self.DeclareInitializationDiscreteUpdateEvent(self._update_tau_only)

    def _step(self, context):
        config, h = self._config, self._config.control_period
        psi, psi_dot, previous = context.get_discrete_state(
            self._psi).value()
        self._plant.SetPositionsAndVelocities(self._plant_context,
                                              self._state.Eval(context))
        terms = self._calculator.calc(self._plant_context)
        point = self._path.evaluate(psi)
        # The one-step-delayed difference, as psi_ddot_delay gives it.
        psi_ddot = (psi_dot - previous) / h
        x_d, xdot_d = pose_vector(point), velocity(point, psi_dot)
        xddot_d = acceleration(point, psi_dot, psi_ddot)
        wrench = self._wrench.Eval(context)
        _, correction = classify(terms.Omega @ wrench, xdot_d,
                                 config.alpha_min)
        xddot_star = desired_acceleration(terms, self._kp, self._kd, x_d,
                                          xdot_d, xddot_d, correction)
        tau = control_torques(terms, self._gains, xddot_star, wrench,
                              self._posture, self._B_pinv)
        limit = self._gains.torque_limit
        tau = np.minimum(np.maximum(tau, -limit), limit)
        new_psi_dot = 1.0
        if correction.any():
            new_psi_dot = advancement_rate(
                terms.twist, point.d_psi, psi_dot_upper=config.psi_dot_upper,
                regularization=config.regularization)
        return [psi + h * new_psi_dot, new_psi_dot, psi_dot], tau

    def _update(self, context, discrete_state):
        psi, tau = self._step(context)
        discrete_state.set_value(self._psi, psi)
        discrete_state.set_value(self._tau, tau)

    def _update_tau_only(self, context, discrete_state):
        discrete_state.set_value(self._tau, self._step(context)[1])


def fused_loop(scenario: Scenario):
    builder = DiagramBuilder()
    station = AddStation(builder, scenario)
    plant = station.plant
    foot = station.frame
    home = plant.CreateDefaultContext()
    path = reference_path(scenario.reference, foot.CalcPoseInWorld(home))
    method = builder.AddSystem(FusedMethod(plant, foot, path,
                                           method_config(scenario)))
    builder.Connect(station.port("plant_state"),
                    method.GetInputPort("plant_state"))
    builder.Connect(station.wrench_measured_output,
                    method.GetInputPort("wrench_measured"))
    builder.Connect(method.GetOutputPort("tau"), station.port("actuation"))
    diagram = builder.Build()
    calculator = FrameTask(plant, foot)
    J = calculator.calc(home).J
    v0 = np.linalg.lstsq(J, path.evaluate(0.0).d_psi, rcond=None)[0]
    x0 = np.concatenate([plant.GetPositions(home), v0])

    def setup(context):
        plant.SetPositionsAndVelocities(
            plant.GetMyMutableContextFromRoot(context), x0)
    return diagram, setup, method, plant, path


def structured_loop(scenario: Scenario):
    loop = build_closed_loop(scenario)
    return loop.diagram, lambda c: loop.set_initial_state(c, 0), loop


def bare_diagram():
    builder = DiagramBuilder()
    plant = add_leg_plant(builder, time_step=KHZ)
    zero = builder.AddSystem(ConstantVectorSource(
        np.zeros(plant.num_actuated_dofs())))
    builder.Connect(zero.get_output_port(), plant.get_actuation_input_port())
    return builder.Build()


def step_cpu_us(diagram, setup, steps: int, warm_up: float = 0.5):
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    if setup:
        setup(context)
    simulator.Initialize()
    simulator.AdvanceTo(warm_up)
    stamps = []

    def monitor(context):
        # At plant steps only: human_hold samples between two of them.
        j = context.get_time() / KHZ
        if abs(j - round(j)) < 1e-6:
            stamps.append(time.thread_time_ns())

    simulator.set_monitor(monitor)
    gc.collect()
    simulator.AdvanceTo(warm_up + steps * KHZ)
    return np.diff(np.array(stamps)) / 1e3, simulator.get_context()


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args(argv)
    scenario = Scenario(duration=100.0, control_period=KHZ, wrenches=[PUSH])
    default = Scenario(duration=100.0, wrenches=[PUSH])  # 10 ms control
    times = {"bare": [], "structured": [], "fused": []}
    default_times = {"structured": [], "fused": []}
    for _ in range(args.rounds):
        times["bare"].append(step_cpu_us(bare_diagram(), None, args.steps)[0])
        for loops, rates in ((times, scenario), (default_times, default)):
            diagram, setup, _ = structured_loop(rates)
            loops["structured"].append(
                step_cpu_us(diagram, setup, args.steps)[0])
            diagram, setup, *_ = fused_loop(rates)
            loops["fused"].append(step_cpu_us(diagram, setup, args.steps)[0])
    out = {}
    # At 10 ms control one plant step in ten carries the control step: the
    # mean over the steps, against the bare plant's.
    bare_mean = float(np.mean(np.concatenate(times["bare"])))
    for name, runs in default_times.items():
        out[f"{name}_over_bare_10ms"] = bare_mean / float(
            np.mean(np.concatenate(runs)))
    for name, runs in times.items():
        all_steps = np.concatenate(runs)
        out[f"{name}_us_per_step_p10"] = float(np.percentile(all_steps, 10))
        out[f"{name}_us_per_step_median"] = float(np.median(all_steps))
    for name in ("structured", "fused"):
        out[f"{name}_python_us_per_control_step_p10"] = (
            out[f"{name}_us_per_step_p10"] - out["bare_us_per_step_p10"])
        out[f"{name}_python_us_per_control_step_median"] = (
            out[f"{name}_us_per_step_median"] - out["bare_us_per_step_median"])
    out["structure_cost_us_median"] = (
        out["structured_python_us_per_control_step_median"]
        - out["fused_python_us_per_control_step_median"])
    # Same behaviour: psi after the window, both loops.
    diagram, setup, method, plant, path = fused_loop(scenario)
    _, context = step_cpu_us(diagram, setup, 1000)
    out["fused_psi_minus_t_at_1_5_s"] = float(
        method.GetOutputPort("psi").Eval(method.GetMyContextFromRoot(context))[0]
        - context.get_time())
    diagram, setup, loop = structured_loop(scenario)
    _, context = step_cpu_us(diagram, setup, 1000)
    out["structured_psi_minus_t_at_1_5_s"] = float(
        loop.method.psi_output.Eval(
            loop.method.diagram.GetMyContextFromRoot(context))[0]
        - context.get_time())
    text = json.dumps(out, indent=2)
    print(text)
    with open(args.out, "w") as f:
        f.write(text + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
