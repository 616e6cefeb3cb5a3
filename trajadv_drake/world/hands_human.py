"""A human at several frames at once (a helper holding both hands), and its reading.

The wrenches are stacked per frame, Drake order ``[torque; force]`` at each
frame's origin, world orientation (``6 k`` for ``k`` frames), as the
method's ``wrench_measured_input`` of a task with those interaction frames.

- ``split_wrench``: one wrench (6, e.g. ``human.Human``'s scripted pushes)
  shared equally, ``1/k`` of it on each frame (Drake's ``MatrixGain``).
- ``SpringPull``: the spring person (``spring_human``'s model) holding the
  frames, pulling the plant's centre of mass towards where the plan would
  have it run ``speed`` times as fast: the frames are carried with the CoM,
  so the person's target for them is their place displaced by the CoM's
  error, ``x_h - p_com``, and the pull ``K (x_h - p_com) + D (v_h -
  v_com)`` (``x_h``, ``v_h`` from ``spring_human.spring_target`` on the
  CoM path), at most ``max_force`` in magnitude (a person's strength), is
  shared equally between the frames, no torque.
- ``AddHumanAtFrames``: the wrench held each control period (the scripted
  human's ``human_hold`` timing) and applied to the plant at the frames.
- ``AddWrenchReading``: the robot's reading of a held wrench with the F/T
  sensor's noise model (``ft_sensor``): white noise, bias, low-pass,
  sampled each period; the ideal reading of the applied wrench stands in
  for the sensor's estimate where no weld carries a sensor.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import Frame, JacobianWrtVariable
from pydrake.systems.framework import DiagramBuilder, OutputPort
from pydrake.systems.primitives import AffineSystem, MatrixGain, Multiplexer, ZeroOrderHold

from ..common.errors import InputError
from ..method.core.path import ReferencePath
from .applied_force import AppliedForces
from .ft_sensor import low_pass_gain
from .sensor_noise import GaussianNoise
from .spring_human import Spring, SpringPerson, holds, spring_force


def split_wrench(builder: DiagramBuilder, wrench: OutputPort, frames: int,
                 name: str = "human_split") -> OutputPort:
    """``wrench`` (6) as ``frames`` equal shares, stacked (``6 frames``)."""
    gain = builder.AddNamedSystem(name, MatrixGain(
        np.vstack([np.eye(6) / frames] * frames)))
    builder.Connect(wrench, gain.get_input_port())
    return gain.get_output_port()


class SpringPull(SpringPerson):
    """The spring person's pull on the CoM, shared between ``frames`` frames.

    ``plant_state`` ``[q; v]``; ``wrench`` (``6 frames``), each
    ``[0; f / frames]``; zero outside ``[start, start + duration)``. With
    ``max_force`` (N), the pull's magnitude is at most that: a person's
    strength, however stiff their grip or far the robot from where they want it.

    .. pydrake_system::

        name: human
        input_ports:
        - plant_state
        output_ports:
        - wrench
    """

    def __init__(self, plant: MultibodyPlant, path: ReferencePath, spring: Spring,
                 frames: int, max_force: float = np.inf):
        if not float(max_force) > 0.0:
            raise InputError(f"max_force must be > 0 N, got {max_force!r}")
        super().__init__(plant, path, spring, 6 * frames)
        self._frames, self._max_force = frames, float(max_force)

    def pull(self, spring: Spring, ctx, t: float) -> np.ndarray:
        """The person's force (3, world) at the plant state in ``ctx`` and ``t``."""
        if not holds(spring, t):
            return np.zeros(3)
        plant = self._plant
        state = plant.GetPositionsAndVelocities(ctx)
        com = plant.CalcCenterOfMassPositionInWorld(ctx)
        v_com = plant.CalcJacobianCenterOfMassTranslationalVelocity(
            ctx, JacobianWrtVariable.kV, plant.world_frame(),
            plant.world_frame()) @ state[plant.num_positions():]
        force = spring_force(spring, self._path, t, com, v_com)
        norm = np.linalg.norm(force)
        return force * (self._max_force / norm) if norm > self._max_force else force

    def _wrench_at(self, spring: Spring, plant_context, t: float) -> np.ndarray:
        force = self.pull(spring, plant_context, t) / self._frames
        return np.tile(np.concatenate([np.zeros(3), force]), self._frames)


def AddHumanAtFrames(builder: DiagramBuilder, *, plant: MultibodyPlant,
                     frames: Sequence[Frame], wrench: OutputPort,
                     period: float) -> OutputPort:
    """Holds ``wrench`` (``6 k``) each ``period`` and applies it at ``frames``.

    The hold (``human_hold``) samples half a plant step before each control
    step, as ``human.AddHumanHold``'s; returns the held (applied) wrench.
    """
    hold = builder.AddNamedSystem("human_hold", ZeroOrderHold(
        period, wrench.size(), offset_sec=period - 0.5 * plant.time_step()))
    force = builder.AddNamedSystem("human_force", AppliedForces.at_frames(frames))
    builder.Connect(wrench, hold.get_input_port())
    builder.Connect(hold.get_output_port(), force.get_input_port())
    builder.Connect(force.get_output_port(),
                    plant.get_applied_spatial_force_input_port())
    return hold.get_output_port()


def AddWrenchReading(builder: DiagramBuilder, wrench: OutputPort, *, period: float,
                     noise_std, bias, cutoff: float) -> tuple[OutputPort, GaussianNoise]:
    """The reading of ``wrench`` (size ``n``) with ``ft_sensor``'s noise model.

    ``y_k = (1 - a) y_{k-1} + a (w + noise_std * n_k + bias)``, ``n_k`` unit
    Gaussian samples (``hands_ft_noise``), ``a = low_pass_gain(cutoff,
    period)``: a discrete AffineSystem (``hands_ft_reading``), zero before
    its first sample. Returns the reading and the noise (to seed).
    """
    n = wrench.size()
    noise = builder.AddNamedSystem("hands_ft_noise", GaussianNoise(n, period))
    inputs = builder.AddNamedSystem("hands_ft_inputs", Multiplexer([n, n]))
    builder.Connect(wrench, inputs.get_input_port(0))
    builder.Connect(noise.get_output_port(), inputs.get_input_port(1))
    a = low_pass_gain(cutoff, period)
    identity = np.eye(n)
    reading = builder.AddNamedSystem("hands_ft_reading", AffineSystem(
        A=(1.0 - a) * identity,
        B=a * np.hstack([identity, np.diag(np.asarray(noise_std, float))]),
        f0=a * np.asarray(bias, float), C=identity, D=np.zeros((n, 2 * n)),
        y0=np.zeros(n), time_period=period))
    builder.Connect(inputs.get_output_port(), reading.get_input_port())
    return reading.get_output_port(), noise
