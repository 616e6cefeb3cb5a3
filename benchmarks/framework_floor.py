"""The framework floor: the closed loop's diagram with no math in its Python.

    python benchmarks/framework_floor.py [--out FILE.json] [--quick] [--rounds N]

``framework_floor_rtf`` is the RTF (``real_time_factor``) of a diagram of
the default closed loop's shape (the same systems by name and ports, checked
against ``build_closed_loop``'s in ``notes``, the same rates and logger)
whose Python does no math, for ``loop_duration_s``: what Drake's framework
and the Python crossings cost for this diagram's shape, the ceiling of any
Python body. It is built through the public builders, from stubs:

- the method is ``AddTrajectoryAdvancement`` with a ``task.Task`` that
  returns one ``TaskTerms`` computed at the initial state (``HeldTask``), a
  path that stays at the task's initial pose (``HeldPath``: the reference's
  and the classifier's math reduce to constants) and a ``ControllerChoice``
  (``ZeroTorque``) whose ``TaskController`` evaluates the controller's six
  inputs and holds zero torque, so the leg falls as the bare plant does;
  ``task_space``, ``reference``, ``classifier`` and ``advancement`` are the
  package's own, on those constant inputs;
- the station is its Diagram rebuilt (``AddStation`` takes no systems):
  the plant, and in place of the human, the force it applies, the F/T
  sensor and its noise, LeafSystems of the same ports that evaluate the
  same inputs and write constants, with Drake's ``human_hold``,
  ``ft_inputs`` and ``ft_reading`` as ``AddHumanHold`` and
  ``AddForceTorqueSensor`` add them;
- the logger is ``AddRunLogger`` on ``recorded_ports``.

``framework_floor_over_bare`` is its RTF over the bare plant's of the same
round; ``framework_floor_us_per_step`` its wall microseconds per 1 ms step.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from harness import (
    Benchmark,
    Measured,
    advance_rtf,
    bare_plant_rtf,
    leaf_systems,
    main,
    ratio,
    us_per_step,
)
from pydrake.common.value import AbstractValue
from pydrake.math import RotationMatrix
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import Diagram, DiagramBuilder, LeafSystem
from pydrake.systems.primitives import AffineSystem, Multiplexer, ZeroOrderHold

from trajadv_drake.common.spatial import paper_to_drake
from trajadv_drake.method.controllers.choices import (
    REFERENCE_OUTPUTS,
    AddedController,
    ControllerChoice,
    Wiring,
)
from trajadv_drake.method.controllers.task_controller import CONTROLLER_INPUTS, TaskController
from trajadv_drake.method.core.path import PathPoint, ReferencePath
from trajadv_drake.method.tasks.frame_task import FrameTask
from trajadv_drake.method.trajectory_advancement import AddTrajectoryAdvancement
from trajadv_drake.robots.registry import robot_entry
from trajadv_drake.runs.closed_loop import build_closed_loop
from trajadv_drake.runs.logger import AddRunLogger, recorded_ports
from trajadv_drake.runs.scenario import Scenario, method_config
from trajadv_drake.world.ft_sensor import SENSED, low_pass_gain
from trajadv_drake.world.robot import add_robot_plant, task_frame

# ------------------------------------------------------- the method's stubs


class HeldTask:
    """A ``task.Task`` whose terms are the same at every state."""

    interaction_size = 6

    def __init__(self, plant, terms):
        self.plant, self.terms = plant, terms
        self.name = "the held task"

    def calc(self, plant_context):
        return self.terms


class HeldPath(ReferencePath):
    """A path at rest at one pose: the same point at every psi."""

    def __init__(self, position, rotation):
        zero = np.zeros(6)
        self.point = PathPoint(
            position=np.array(position),
            quaternion=RotationMatrix(np.array(rotation)).ToQuaternion().wxyz(),
            d_psi=zero, d_psi2=zero)

    def evaluate(self, psi):
        return self.point


class ZeroController(TaskController):
    """Evaluates the controller's six inputs; its torque is zero."""

    LIMIT = 0

    def __init__(self, *, num_actuators: int, num_positions: int, period: float):
        super().__init__(actuation=np.eye(num_positions, num_actuators),
                         num_positions=num_positions, period=period,
                         gains=np.zeros(1), rows=np.arange(6))
        self.inputs = [self.GetInputPort(name) for name in CONTROLLER_INPUTS[1:]]
        self.zero = np.zeros(num_actuators)

    def torques(self, context, terms, gains, posture):
        for port in self.inputs:
            port.Eval(context)
        return self.zero

    def lyapunov_value(self, context, terms, gains):
        return 0.0


@dataclass(frozen=True)
class ZeroTorque(ControllerChoice):
    """The choice that adds ``ZeroController`` where the controller goes."""

    name: ClassVar[str] = "zero_torque"
    advances: ClassVar[bool] = True

    def add(self, wiring: Wiring) -> AddedController:
        plant = wiring.task.plant
        controller = wiring.builder.AddNamedSystem("controller", ZeroController(
            num_actuators=plant.num_actuators(),
            num_positions=plant.num_positions(),
            period=wiring.config.control_period))
        wiring.builder.Connect(wiring.terms, controller.GetInputPort("task_terms"))
        for name in REFERENCE_OUTPUTS:
            wiring.builder.Connect(wiring.reference.GetOutputPort(name),
                                   controller.GetInputPort(name))
        wiring.builder.Connect(wiring.correction, controller.GetInputPort("correction"))
        wiring.connect_wrench(controller.GetInputPort("wrench_measured"))
        return AddedController(controller, wiring.reference)

    def set_parameters(self, added, root_context, config) -> None:
        pass  # no gains


# ----------------------------------------------------- the station's stubs


class ZeroWrench(LeafSystem):
    """The human's place: ``wrench`` (6), zero, read at the Context's time."""

    def __init__(self):
        super().__init__()
        self.DeclareVectorOutputPort(
            "wrench", 6, self.calc,
            prerequisites_of_calc={self.time_ticket(), self.all_parameters_ticket()})

    def calc(self, context, output):
        context.get_time()
        output.SetFromVector(np.zeros(6))


class HeldForce(LeafSystem):
    """``human_force``'s place: evaluates ``wrench``, gives a zero force."""

    def __init__(self, body_index):
        super().__init__()
        force = ExternallyAppliedSpatialForce()
        force.body_index = body_index
        force.F_Bq_W = SpatialForce(tau=np.zeros(3), f=np.zeros(3))
        self.forces = [force]
        self.wrench = self.DeclareVectorInputPort("wrench", 6)
        self.DeclareAbstractOutputPort(
            "applied_spatial_force",
            lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
            self.calc, prerequisites_of_calc={self.wrench.ticket()})

    def calc(self, context, output):
        self.wrench.Eval(context)
        output.set_value(self.forces)


class ZeroSensor(LeafSystem):
    """``ft_sensor``'s place: evaluates the four plant outputs, gives zero."""

    def __init__(self, plant):
        super().__init__()
        self.sensed = [self.DeclareAbstractInputPort(
            name, plant.GetOutputPort(name).Allocate()) for name in SENSED]
        self.DeclareVectorOutputPort(
            "wrench", 6, self.calc,
            prerequisites_of_calc={port.ticket() for port in self.sensed})

    def calc(self, context, output):
        for port in self.sensed:
            port.Eval(context)
        output.SetFromVector(np.zeros(6))


class ZeroNoise(LeafSystem):
    """``ft_noise``'s place: ``output`` (6), zero, read at the Context's time."""

    def __init__(self):
        super().__init__()
        self.DeclareVectorOutputPort(
            "output", 6, self.calc,
            prerequisites_of_calc={self.time_ticket(), self.all_parameters_ticket(),
                                   self.all_state_ticket()})

    def calc(self, context, output):
        context.get_time()
        output.SetFromVector(np.zeros(6))


def add_floor_station(outer: DiagramBuilder, scenario: Scenario):
    """The station's Diagram with the stubs: ``(diagram, plant, frame)``."""
    builder = DiagramBuilder()
    period = scenario.control_period
    robot = robot_entry(scenario.model.robot).robot  # a fixed-base robot's description
    plant = add_robot_plant(builder, robot, time_step=scenario.plant_time_step,
                            home=tuple(scenario.model.home) or None)
    plant.set_name("plant")
    frame = task_frame(plant, robot)
    human = builder.AddNamedSystem("human", ZeroWrench())
    hold = builder.AddNamedSystem("human_hold", ZeroOrderHold(
        period, 6, offset_sec=period - 0.5 * plant.time_step()))
    force = builder.AddNamedSystem("human_force", HeldForce(frame.body().index()))
    builder.Connect(human.get_output_port(), hold.get_input_port())
    builder.Connect(hold.get_output_port(), force.get_input_port())
    builder.Connect(force.get_output_port(), plant.get_applied_spatial_force_input_port())
    sensor = builder.AddNamedSystem("ft_sensor", ZeroSensor(plant))
    for name in SENSED:
        builder.Connect(plant.GetOutputPort(name), sensor.GetInputPort(name))
    noise = builder.AddNamedSystem("ft_noise", ZeroNoise())
    inputs = builder.AddNamedSystem("ft_inputs", Multiplexer([6, 6]))
    builder.Connect(sensor.get_output_port(), inputs.get_input_port(0))
    builder.Connect(noise.get_output_port(), inputs.get_input_port(1))
    s = scenario.sensor
    a = low_pass_gain(s.cutoff, period)
    identity = np.eye(6)
    reading = builder.AddNamedSystem("ft_reading", AffineSystem(
        A=(1.0 - a) * identity,
        B=a * np.hstack([identity, np.diag(paper_to_drake(s.noise_std))]),
        f0=a * paper_to_drake(s.bias), C=identity, D=np.zeros((6, 12)),
        y0=np.zeros(6), time_period=period))
    builder.Connect(inputs.get_output_port(), reading.get_input_port())
    builder.ExportInput(plant.get_actuation_input_port(), "actuation")
    builder.ExportOutput(plant.get_state_output_port(), "plant_state")
    builder.ExportOutput(reading.get_output_port(), "wrench_measured")
    builder.ExportOutput(hold.get_output_port(), "wrench_applied")
    builder.ExportOutput(plant.get_body_poses_output_port(), "body_poses")
    builder.ExportOutput(builder.GetSubsystemByName("scene_graph")
                         .get_query_output_port(), "query_object")
    return outer.AddNamedSystem("station", builder.Build()), plant, frame


def floor_diagram(scenario: Scenario) -> Diagram:
    """The framework floor's diagram for ``scenario`` (its default sensor and human)."""
    builder = DiagramBuilder()
    station, plant, frame = add_floor_station(builder, scenario)
    terms = FrameTask(plant, frame).calc(plant.CreateDefaultContext())
    method = AddTrajectoryAdvancement(
        builder, plant=plant, task=HeldTask(plant, terms),
        path=HeldPath(terms.position, terms.rotation),
        config=method_config(scenario), controller=ZeroTorque(),
        plant_state=station.GetOutputPort("plant_state"),
        actuation=station.GetInputPort("actuation"))
    builder.Connect(station.GetOutputPort("wrench_measured"),
                    method.wrench_measured_input)
    AddRunLogger(builder, recorded_ports(
        station.GetOutputPort("plant_state"), method,
        station.GetOutputPort("wrench_measured"),
        station.GetOutputPort("wrench_applied")), period=scenario.control_period)
    diagram = builder.Build()
    diagram.set_name("closed_loop")
    return diagram


def shape(diagram: Diagram) -> dict:
    """Each leaf system's path of names -> its ports' names and sizes."""
    return {system.GetSystemPathname(): [
        (port.get_name(), port.size()) for port in
        [system.get_input_port(i) for i in range(system.num_input_ports())]
        + [system.get_output_port(i) for i in range(system.num_output_ports())]]
        for system in leaf_systems(diagram)}


def shape_differences(scenario: Scenario) -> list[str]:
    """Where the floor's diagram differs from ``build_closed_loop``'s."""
    floor, loop = shape(floor_diagram(scenario)), shape(build_closed_loop(scenario).diagram)
    return ([f"{name}: {floor.get(name)} in the floor, {loop.get(name)} in the loop"
             for name in sorted(set(floor) | set(loop)) if floor.get(name) != loop.get(name)])


_FLOORS: dict[float, Diagram] = {}


def framework_floor_rtf(settings: dict) -> Measured:
    """The RTF of the floor's diagram from its initial state (at rest)."""
    scenario = Scenario()
    diagram = _FLOORS.get(scenario.control_period)
    note = None
    if diagram is None:
        diagram = _FLOORS[scenario.control_period] = floor_diagram(scenario)
        note = {"shape_differences_from_the_closed_loop": shape_differences(scenario)}
    simulator = Simulator(diagram)
    simulator.Initialize()
    return Measured({"framework_floor_rtf": advance_rtf(
        simulator, settings["loop_duration_s"])}, note)


BENCHMARK = Benchmark(
    name="framework_floor",
    measures={"bare_plant_rtf": bare_plant_rtf,
              "framework_floor_rtf": framework_floor_rtf},
    derived={"framework_floor_over_bare": ratio("framework_floor_rtf", "bare_plant_rtf"),
             "framework_floor_us_per_step": us_per_step("framework_floor_rtf")},
    table=("framework_floor_rtf", "framework_floor_over_bare",
           "framework_floor_us_per_step"))

if __name__ == "__main__":
    sys.exit(main([BENCHMARK], __doc__.splitlines()[0]))
