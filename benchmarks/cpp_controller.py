"""The closed loop against a 1 kHz controller with no Python in the loop.

    python benchmarks/cpp_controller.py [--out FILE.json] [--quick] [--rounds N]

``cpp_controller_rtf``: the leg plant under Drake's C++
``InverseDynamicsController`` (its model a second copy of the plant), behind
a 1 ms ZeroOrderHold, tracking a joint sinusoid from a C++
TrajectorySource, for ``loop_duration_s``. ``closed_loop_over_cpp`` is the
default closed loop's RTF (``real_time_factor``) over it (10 ms control
against 1 ms), ``khz_over_cpp`` the 1 kHz loop's; each ratio is taken
within a round (``harness``).
"""

from __future__ import annotations

import sys

import numpy as np
from harness import PHYSICS_STEP, Benchmark, Measured, advance_rtf, main, ratio
from pydrake.systems.analysis import ResetIntegratorFromFlags, Simulator
from pydrake.systems.controllers import InverseDynamicsController
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import TrajectorySource, ZeroOrderHold
from pydrake.trajectories import PiecewisePolynomial
from real_time_factor import default_loop_rtf, khz_loop_rtf

from trajadv_drake.robots.icub_leg import HOME, add_leg_plant

KP, KD = 100.0, 20.0
NOTE = {"kp": KP, "kd": KD, "integrator": "explicit_euler 1 ms",
        "hold": "1 ms ZeroOrderHold",
        "trajectory": "HOME + 0.1 sin(2 pi 0.5 t + phase_j) rad"}


def joint_sinusoid(duration: float, amplitude=0.1, frequency=0.5
                   ) -> PiecewisePolynomial:
    """``q_d(t) = HOME + a sin(2 pi f t + phase_j)``, cubic, sampled every 10 ms."""
    t = np.arange(0.0, duration + 0.5, 0.01)
    phase = np.linspace(0.0, np.pi, len(HOME))
    w = 2 * np.pi * frequency
    q = np.asarray(HOME)[:, None] + amplitude * np.sin(w * t + phase[:, None])
    qdot = amplitude * w * np.cos(w * t + phase[:, None])
    return PiecewisePolynomial.CubicHermite(t, q, qdot)


def cpp_controller_rtf(settings: dict) -> Measured:
    """The leg under Drake's InverseDynamicsController, all C++.

    The controller's model is a second copy of the same plant. Its PID
    integral is continuous state (ki = 0), integrated by explicit Euler at
    1 ms; its torque is held by a 1 ms ZeroOrderHold (1 kHz control).
    """
    duration = settings["loop_duration_s"]
    builder = DiagramBuilder()
    plant = add_leg_plant(builder, time_step=PHYSICS_STEP)
    model_builder = DiagramBuilder()  # owns the controller's model plant
    model = add_leg_plant(model_builder, time_step=PHYSICS_STEP)
    n = plant.num_positions()
    controller = builder.AddSystem(InverseDynamicsController(
        model, kp=np.full(n, KP), ki=np.zeros(n), kd=np.full(n, KD),
        has_reference_acceleration=False))
    hold = builder.AddSystem(ZeroOrderHold(PHYSICS_STEP, plant.num_actuators()))
    trajectory = joint_sinusoid(duration)
    desired = builder.AddSystem(TrajectorySource(trajectory, 1))
    builder.Connect(plant.get_state_output_port(),
                    controller.get_input_port_estimated_state())
    builder.Connect(desired.get_output_port(),
                    controller.get_input_port_desired_state())
    builder.Connect(controller.get_output_port_control(), hold.get_input_port())
    builder.Connect(hold.get_output_port(), plant.get_actuation_input_port())
    simulator = Simulator(builder.Build())
    ResetIntegratorFromFlags(simulator, "explicit_euler", PHYSICS_STEP)
    x0 = np.concatenate([trajectory.value(0.0).ravel(),
                         trajectory.derivative(1).value(0.0).ravel()])
    plant.SetPositionsAndVelocities(
        plant.GetMyMutableContextFromRoot(simulator.get_mutable_context()), x0)
    simulator.Initialize()
    return Measured({"cpp_controller_rtf": advance_rtf(simulator, duration)}, NOTE)


BENCHMARK = Benchmark(
    name="cpp_controller",
    measures={"closed_loop_rtf": default_loop_rtf,
              "khz_closed_loop_rtf": khz_loop_rtf,
              "cpp_controller_rtf": cpp_controller_rtf},
    derived={"closed_loop_over_cpp": ratio("closed_loop_rtf", "cpp_controller_rtf"),
             "khz_over_cpp": ratio("khz_closed_loop_rtf", "cpp_controller_rtf")},
    table=("cpp_controller_rtf", "closed_loop_over_cpp", "khz_over_cpp"))

if __name__ == "__main__":
    sys.exit(main([BENCHMARK], __doc__.splitlines()[0]))
