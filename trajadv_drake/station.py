"""The iCub experiment's world: the leg on its pole, the human, the foot F/T sensor.

``AddIcubLegStation`` builds what the paper's experiment has besides the
method (manipulation's ``MakeHardwareStation`` plays the same part): the
right leg as a discrete MultibodyPlant stepping every ``plant_time_step``,
its root welded to the pole; the scripted human pushing the foot, its force
held over each control period; the F/T sensor at the ``r_foot_ft_sensor``
weld with its noise, read every control period. The scenario's
user-facing 6-vectors (paper order) become Drake's order here, where the
scenario enters the diagram.
"""

from __future__ import annotations

from dataclasses import dataclass

from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import DiagramBuilder, OutputPort

from .conventions import paper_to_drake
from .ft_sensor import AddForceTorqueSensor, ForceTorqueSensor
from .human import AddHuman, Human, Push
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
    human = AddHuman(builder, plant=plant, body=plant.GetBodyByName(FOOT),
                     pushes=pushes(scenario.wrenches), period=period)
    s = scenario.sensor
    wrench_measured = AddForceTorqueSensor(
        builder, plant=plant, joint=plant.GetJointByName(FT_SENSOR_JOINT),
        period=period, noise_std=paper_to_drake(s.noise_std),
        bias=paper_to_drake(s.bias), cutoff=s.cutoff,
        compensation=s.compensation)
    return Station(plant=plant, human=human,
                   ft_sensor=builder.GetSubsystemByName("ft_sensor"),
                   wrench_measured_output=wrench_measured)


def paper_path(X_WF: RigidTransform, scenario: Scenario) -> Sinusoid:
    """The scenario's sinusoid about the foot's home pose ``X_WF``."""
    r = scenario.reference
    return Sinusoid(X_WF.translation(), X_WF.rotation().matrix(), axis=r.axis,
                    amplitude=r.amplitude, frequency=r.frequency)
