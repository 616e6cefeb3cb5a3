"""The Drake-calls floor: the plant under only the Drake calls a control step needs.

    python benchmarks/drake_calls_floor.py [--out FILE.json] [--quick] [--rounds N]

``drake_calls_floor_rtf``, ``drake_calls_floor_khz_rtf``: the RTF
(``real_time_factor``) of the 1 ms plant under one Python callback per
control step (10 ms; 1 ms), for ``loop_duration_s``, that makes only the
Drake calls a control step needs (``DrakeCallsOnly``: the plant outputs the
F/T sensor reads and ``FrameTask.calc``'s plant calls) and writes zero
torque, held by a ZeroOrderHold: the floor of any Python design that uses
these calls, whatever its structure. ``*_over_bare``: over the bare plant's
RTF of the same round; ``drake_calls_floor_khz_us_per_step``: the 1 kHz
floor's wall microseconds per 1 ms step.
"""

from __future__ import annotations

import sys

import numpy as np
from harness import (
    KHZ,
    PHYSICS_STEP,
    Benchmark,
    advance_rtf,
    bare_plant_rtf,
    main,
    ratio,
    us_per_step,
)
from pydrake.math import inv
from pydrake.multibody.tree import JacobianWrtVariable, MultibodyForces
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder, LeafSystem
from pydrake.systems.primitives import ZeroOrderHold

from trajadv_drake.robots.icub_leg import FOOT, add_leg_plant
from trajadv_drake.runs.scenario import Scenario
from trajadv_drake.world.ft_sensor import SENSED


class DrakeCallsOnly(LeafSystem):
    """The Drake calls of a control step and nothing else, in one callback.

    Its ``tau`` (zero) reads the plant's state and the four outputs the F/T
    sensor reads (``ft_sensor.SENSED``), sets its own plant context and
    makes ``FrameTask.calc``'s plant calls (pose, J, Jdot v, force elements,
    inverse dynamics, mass matrix) and its inverse.
    """

    def __init__(self, plant, frame):
        super().__init__()
        self.plant, self.frame = plant, frame
        self.plant_context = plant.CreateDefaultContext()
        self.forces = MultibodyForces(plant)
        self.zero = np.zeros(plant.num_velocities())
        self.state = self.DeclareVectorInputPort(
            "plant_state", plant.num_multibody_states())
        self.sensed = [self.DeclareAbstractInputPort(
            name, plant.GetOutputPort(name).Allocate()) for name in SENSED]
        self.DeclareVectorOutputPort(
            "tau", plant.num_actuators(), self.calc,
            prerequisites_of_calc={self.all_input_ports_ticket()})

    def calc(self, context, output):
        plant, frame, ctx = self.plant, self.frame, self.plant_context
        world, origin = plant.world_frame(), self.zero[:3]
        plant.SetPositionsAndVelocities(ctx, self.state.Eval(context))
        for port in self.sensed:
            port.Eval(context)
        frame.CalcPoseInWorld(ctx).GetAsMatrix34()
        plant.CalcJacobianSpatialVelocity(ctx, JacobianWrtVariable.kV, frame,
                                          origin, world, world)
        plant.CalcBiasSpatialAcceleration(ctx, JacobianWrtVariable.kV, frame,
                                          origin, world, world).get_coeffs()
        plant.CalcForceElementsContribution(ctx, self.forces)
        plant.CalcInverseDynamics(ctx, self.zero, self.forces)
        inv(plant.CalcMassMatrix(ctx))
        output.SetFromVector(self.zero)


def drake_calls_floor_rtf(duration: float, period: float) -> float:
    """RTF of the 1 ms plant under ``DrakeCallsOnly``, held every ``period``."""
    builder = DiagramBuilder()
    plant = add_leg_plant(builder, time_step=PHYSICS_STEP)
    floor = builder.AddSystem(DrakeCallsOnly(plant, plant.GetFrameByName(FOOT)))
    builder.Connect(plant.get_state_output_port(), floor.get_input_port(0))
    for name in SENSED:
        builder.Connect(plant.GetOutputPort(name), floor.GetInputPort(name))
    hold = builder.AddSystem(ZeroOrderHold(period, plant.num_actuators()))
    builder.Connect(floor.get_output_port(), hold.get_input_port())
    builder.Connect(hold.get_output_port(), plant.get_actuation_input_port())
    simulator = Simulator(builder.Build())
    simulator.Initialize()
    return advance_rtf(simulator, duration)


def default_floor_rtf(settings: dict) -> float:
    return drake_calls_floor_rtf(settings["loop_duration_s"], Scenario().control_period)


def khz_floor_rtf(settings: dict) -> float:
    return drake_calls_floor_rtf(settings["loop_duration_s"], KHZ)


BENCHMARK = Benchmark(
    name="drake_calls_floor",
    measures={"bare_plant_rtf": bare_plant_rtf,
              "drake_calls_floor_rtf": default_floor_rtf,
              "drake_calls_floor_khz_rtf": khz_floor_rtf},
    derived={"drake_calls_floor_over_bare": ratio("drake_calls_floor_rtf",
                                                  "bare_plant_rtf"),
             "drake_calls_floor_khz_over_bare": ratio("drake_calls_floor_khz_rtf",
                                                      "bare_plant_rtf"),
             "drake_calls_floor_khz_us_per_step": us_per_step("drake_calls_floor_khz_rtf")},
    table=("drake_calls_floor_rtf", "drake_calls_floor_over_bare",
           "drake_calls_floor_khz_rtf", "drake_calls_floor_khz_over_bare",
           "drake_calls_floor_khz_us_per_step"))

if __name__ == "__main__":
    sys.exit(main([BENCHMARK], __doc__.splitlines()[0]))
