"""The iCub experiment's world: the leg on its pole, the human, the foot F/T sensor.

``AddIcubLegStation`` builds what the paper's experiment has besides the
method (manipulation's ``MakeHardwareStation`` plays the same part): the
right leg as a discrete MultibodyPlant stepping every ``plant_time_step``,
its root welded to the pole; the scripted human pushing the foot; the F/T
sensor at the ``r_foot_ft_sensor`` weld with its noise source. The scenario's
user-facing 6-vectors (paper order) become Drake's order here, where the
scenario enters the diagram.
"""

from __future__ import annotations

from dataclasses import dataclass

from pydrake.common import RandomDistribution
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import DiagramBuilder, OutputPort
from pydrake.systems.primitives import RandomSource

from .conventions import paper_to_drake
from .ft_sensor import ForceTorqueSensor
from .human import Human, Push
from .icub_leg import FOOT, FT_SENSOR_JOINT, add_leg_plant
from .path import Sinusoid
from .scenario import Scenario, WrenchPulse


@dataclass
class Station:
    """The station's systems and the ports the method connects to."""

    plant: MultibodyPlant
    human: Human
    ft_sensor: ForceTorqueSensor
    wrench_measured_output: OutputPort  # [torque; force] at the foot origin, world


def pushes(pulses: list[WrenchPulse]) -> list[Push]:
    """The scenario's pushes (paper order) as the human's (Drake order)."""
    return [Push(start=p.start, duration=p.duration, ramp=p.ramp,
                 wrench=paper_to_drake(p.wrench)) for p in pulses]


def AddIcubLegStation(builder: DiagramBuilder, scenario: Scenario) -> Station:
    """Adds the leg, the human, the sensor and its noise for ``scenario``."""
    period = scenario.control_period
    plant = add_leg_plant(builder, time_step=scenario.plant_time_step,
                          home=tuple(scenario.model.home))
    plant.set_name("plant")
    foot = plant.GetBodyByName(FOOT)
    human = builder.AddNamedSystem("human", Human(
        foot.index(), pushes(scenario.wrenches), period=period))
    s = scenario.sensor
    sensor = builder.AddNamedSystem("ft_sensor", ForceTorqueSensor(
        plant, plant.GetJointByName(FT_SENSOR_JOINT), period=period,
        noise_std=paper_to_drake(s.noise_std), bias=paper_to_drake(s.bias),
        cutoff=s.cutoff, compensation=s.compensation))
    noise = builder.AddNamedSystem("ft_noise", RandomSource(
        RandomDistribution.kGaussian, 6, period))
    connect = builder.Connect
    connect(human.GetOutputPort("applied_spatial_force"),
            plant.get_applied_spatial_force_input_port())
    for name, port in (
            ("reaction_forces", plant.get_reaction_forces_output_port()),
            ("body_poses", plant.get_body_poses_output_port()),
            ("body_spatial_velocities",
             plant.get_body_spatial_velocities_output_port()),
            ("body_spatial_accelerations",
             plant.get_body_spatial_accelerations_output_port())):
        connect(port, sensor.GetInputPort(name))
    connect(noise.get_output_port(), sensor.GetInputPort("noise"))
    return Station(plant=plant, human=human, ft_sensor=sensor,
                   wrench_measured_output=sensor.GetOutputPort("wrench_measured"))


def paper_path(X_WF: RigidTransform, scenario: Scenario) -> Sinusoid:
    """The scenario's sinusoid about the foot's home pose ``X_WF``."""
    r = scenario.reference
    return Sinusoid(X_WF.translation(), X_WF.rotation().matrix(), axis=r.axis,
                    amplitude=r.amplitude, frequency=r.frequency)
