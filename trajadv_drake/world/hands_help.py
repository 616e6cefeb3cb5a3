"""The helper at the stand-up's hands: who pulls, and what the robot reads.

``Help`` is the human of a stand-up: scripted pushes (``human.Push``, Drake
order, the total on both hands, half on each) or a spring person
(``spring_human.Spring``, pulling the CoM towards the plan run faster, at
most ``max_force`` however stiff the grip) or a recorded pull
(``recorded_pull.Recording``: the wrenches at each hand, replayed), and
the hands' reading: ``ideal`` (the applied wrench itself) or ``ft``. The
whole-body model has no F/T weld at the wrists (its arm sensors sit in the
upper arms and are lumped with the fixed links), so ``ft`` is the applied
wrench through the F/T sensor's noise, bias and low-pass
(``hands_human.AddWrenchReading``), then the dropouts
(``sensor_dropouts``): the reading ``wrench_measured_input`` gets, 12
values, ``[torque; force]`` per hand at the hand frame's origin, world
orientation.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.framework import DiagramBuilder

from .hands_human import AddHumanAtFrames, AddWrenchReading, SpringPull, split_wrench
from .human import Human, Push
from .recorded_pull import RecordedPull, Recording
from .sensor_dropouts import AddSensorDropouts
from .spring_human import Spring


@dataclass
class Help:
    """The helper and the hands' sensor (noise, bias: 6 per hand, Drake order)."""

    pushes: list[Push] = field(default_factory=list)
    spring: Spring | None = None
    recording: Recording | None = None
    ideal: bool = True
    noise_std: np.ndarray = field(default_factory=lambda: np.zeros(6))
    bias: np.ndarray = field(default_factory=lambda: np.zeros(6))
    cutoff: float = 0.0
    dropouts: list = field(default_factory=list)


@dataclass
class AddedHelp:
    """The helper's systems: the human, the applied and measured ports, the noise."""

    human: object
    applied: object
    measured: object
    noise: object | None


def add_help(builder: DiagramBuilder, plant, hands, path, help: Help,
             period: float, max_force: float) -> AddedHelp:
    """Adds ``help``'s human at ``hands`` and the hands' reading; a spring
    person pulls at most ``max_force`` N."""
    if help.spring is not None:
        human = builder.AddNamedSystem("human", SpringPull(
            plant, path, help.spring, len(hands), max_force=max_force))
        builder.Connect(plant.get_state_output_port(), human.GetInputPort("plant_state"))
        wrench = human.GetOutputPort("wrench")
    elif help.recording is not None:
        human = builder.AddNamedSystem("human", RecordedPull(help.recording))
        wrench = human.GetOutputPort("wrench")
    else:
        human = builder.AddNamedSystem("human", Human(help.pushes))
        wrench = split_wrench(builder, human.GetOutputPort("wrench"), len(hands))
    applied = AddHumanAtFrames(builder, plant=plant, frames=hands, wrench=wrench,
                               period=period)
    noise = None
    measured = applied
    if not help.ideal:
        measured, noise = AddWrenchReading(
            builder, applied, period=period, noise_std=np.tile(help.noise_std, len(hands)),
            bias=np.tile(help.bias, len(hands)), cutoff=help.cutoff)
    if help.dropouts:
        measured = AddSensorDropouts(builder, measured, help.dropouts, period)
    return AddedHelp(human, applied, measured, noise)


def hands_power(plant, plant_context, hands, applied: np.ndarray) -> float:
    """The power (W) of ``applied`` (``[tau; f]`` per frame of ``hands``).

    Each wrench acts at its frame's origin: its power is ``tau . w + f . v``.
    """
    power = 0.0
    for i, frame in enumerate(hands):
        V = frame.CalcSpatialVelocityInWorld(plant_context)
        w = applied[6 * i:6 * i + 6]
        power += float(w[:3] @ V.rotational() + w[3:] @ V.translational())
    return power
