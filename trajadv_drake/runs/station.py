"""The experiment's world: the robot, the human, the F/T sensor.

``AddStation`` builds what the paper's experiment has besides the method
(manipulation's ``MakeHardwareStation`` plays the same part): the scenario's
robot (``model.robot``: iCub's right leg on its pole, its right arm, or any
URDF; a ``robot.Robot``) as a discrete MultibodyPlant stepping every
``plant_time_step``, its base welded; the human pushing the task frame
(``human.model``: scripted pushes, or a spring-damper towards the path run
faster, ``spring_human``), its force held over each control period; the F/T sensor at the
robot's sensor weld with its noise, read every control period, or an ideal
sensor (``sensor.kind: ideal``: the human's held wrench, as it acts); either
loses its reading during ``sensor.dropouts`` (``sensor_dropouts``). The
scenario's user-facing 6-vectors (paper order) become Drake's order here,
where the scenario enters the diagram.

They are one Diagram, ``station``, whose ports are what the method, the
logger and a viewer connect to:

.. pydrake_system::

    name: station
    input_ports:
    - actuation
    output_ports:
    - plant_state
    - wrench_measured
    - wrench_applied
    - body_poses
    - query_object
"""

from __future__ import annotations

from dataclasses import dataclass

from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import Frame
from pydrake.systems.framework import Context, Diagram, DiagramBuilder, OutputPort

from ..common.spatial import paper_to_drake
from ..method.core.path import ReferencePath
from ..robots import registry
from ..world.ft_sensor import AddForceTorqueSensor, ForceTorqueSensor
from ..world.human import AddHuman, Human, Push
from ..world.robot import add_robot_plant, ft_joint, task_frame
from ..world.sensor_dropouts import AddSensorDropouts
from ..world.sensor_noise import GaussianNoise
from ..world.spring_human import AddSpringHuman, Spring, SpringHuman
from .scenario import HumanConfig, ModelConfig, Scenario, WrenchPulse, reference_path


@dataclass
class Station:
    """The station's Diagram, its systems and the ports the method connects to."""

    diagram: Diagram
    plant: MultibodyPlant
    entry: registry.Entry  # the robot and what the viewer needs of it
    frame: Frame  # the task frame
    path: ReferencePath  # the task frame's reference
    human: Human | SpringHuman
    ft_sensor: ForceTorqueSensor | None  # None for an ideal sensor
    noise: GaussianNoise | None  # the F/T sensor's; None for an ideal sensor

    def port(self, name: str):
        """The station's input or output port called ``name``."""
        if self.diagram.HasInputPort(name):
            return self.diagram.GetInputPort(name)
        return self.diagram.GetOutputPort(name)

    @property
    def wrench_measured_output(self) -> OutputPort:
        """``[torque; force]`` at the task frame's origin, world orientation."""
        return self.diagram.GetOutputPort("wrench_measured")

    @property
    def wrench_applied_output(self) -> OutputPort:
        """The human's held wrench: what acts on the plant."""
        return self.diagram.GetOutputPort("wrench_applied")

    def set_seed(self, root_context: Context, seed: int) -> None:
        """Seeds the sensor's noise in ``root_context``."""
        if self.noise is not None:
            self.noise.set_seed(self.noise.GetMyMutableContextFromRoot(
                root_context), seed)


def pushes(pulses: list[WrenchPulse]) -> list[Push]:
    """The scenario's pushes (paper order) as the human's (Drake order)."""
    return [Push(start=p.start, duration=p.duration, ramp=p.ramp,
                 wrench=paper_to_drake(p.wrench)) for p in pulses]


def spring_plan(human: HumanConfig) -> Spring:
    """The spring person's plan of a scenario's ``human`` section."""
    return Spring(human.stiffness, human.damping, human.speed, human.start,
                  human.duration, tuple(human.offset), human.offset_time)


def scenario_robot(model: ModelConfig) -> registry.Entry:
    """The robot of a scenario's ``model`` section, with what the viewer needs."""
    if model.robot != "urdf":
        return registry.icub(model.robot, "model.robot")
    return registry.urdf(model.urdf, base=model.base, frame=model.frame,
                         home=tuple(model.home), ft_joint=model.ft_joint or None)


def AddStation(outer: DiagramBuilder, scenario: Scenario,
               path: ReferencePath | None = None) -> Station:
    """Adds the station for ``scenario``: the robot, the human, the sensor.

    ``path`` (default: the scenario's, about the task frame's home pose) is
    the reference, which a spring human runs faster.
    """
    builder = DiagramBuilder()
    period = scenario.control_period
    entry = scenario_robot(scenario.model)
    robot = entry.robot
    plant = add_robot_plant(builder, robot, time_step=scenario.plant_time_step,
                            home=tuple(scenario.model.home) or None)
    plant.set_name("plant")
    frame = task_frame(plant, robot)
    path = path or reference_path(
        scenario.reference, frame.CalcPoseInWorld(plant.CreateDefaultContext()))
    h = scenario.human
    if h.model == "spring":
        human = AddSpringHuman(builder, plant=plant, frame=frame, path=path,
                               spring=spring_plan(h), period=period)
    else:
        human = AddHuman(builder, plant=plant, body=frame.body(),
                         pushes=pushes(scenario.wrenches), period=period,
                         p_BoBq_B=frame.GetFixedPoseInBodyFrame().translation())
    wrench_applied = builder.GetSubsystemByName("human_hold").get_output_port()
    s = scenario.sensor
    if s.kind == "ideal":  # the held wrench, as it acts on the plant
        ft_sensor, noise, wrench_measured = None, None, wrench_applied
    else:
        wrench_measured = AddForceTorqueSensor(
            builder, plant=plant, joint=ft_joint(plant, robot), period=period,
            noise_std=paper_to_drake(s.noise_std), bias=paper_to_drake(s.bias),
            cutoff=s.cutoff, compensation=s.compensation, frame=frame)
        ft_sensor = builder.GetSubsystemByName("ft_sensor")
        noise = builder.GetSubsystemByName("ft_noise")
    if s.dropouts:
        wrench_measured = AddSensorDropouts(builder, wrench_measured,
                                            s.dropouts, period)
    builder.ExportInput(plant.get_actuation_input_port(), "actuation")
    builder.ExportOutput(plant.get_state_output_port(), "plant_state")
    builder.ExportOutput(wrench_measured, "wrench_measured")
    builder.ExportOutput(wrench_applied, "wrench_applied")
    builder.ExportOutput(plant.get_body_poses_output_port(), "body_poses")
    builder.ExportOutput(builder.GetSubsystemByName("scene_graph")
                         .get_query_output_port(), "query_object")
    diagram = outer.AddNamedSystem("station", builder.Build())
    return Station(diagram=diagram, plant=plant, entry=entry, frame=frame,
                   path=path, human=human, ft_sensor=ft_sensor, noise=noise)
