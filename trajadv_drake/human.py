"""The human: scripted wrench pushes on a body (EXPERIMENTS, Wrench Classification).

Each push is applied at a point of the body (its origin, or the task frame's
origin) in world orientation, through the
plant's ``applied_spatial_force`` port. Its profile is smooth at both ends,
``sin^2(pi (t - start) / duration)``, as the paper's "smooth profile rather
than an impulse". A continuous push (``duration = inf``) rises over ``ramp``
seconds with the same ``sin^2`` edge and then stays.

The human acts at the control period: ``AddHuman`` samples its force at each
period and holds it (Drake's ZeroOrderHold) over the plant's steps in between.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import (ExternallyAppliedSpatialForce,
                                     MultibodyPlant)
from pydrake.multibody.tree import BodyIndex, RigidBody
from pydrake.systems.framework import DiagramBuilder, LeafSystem
from pydrake.systems.primitives import ZeroOrderHold


@dataclass(frozen=True, eq=False)  # eq=False: compared by identity (ndarray field)
class Push:
    """One push: ``wrench`` is ``[torque; force]`` (Drake order), N m and N."""

    start: float
    duration: float
    wrench: np.ndarray
    ramp: float = 0.0

    def profile(self, t: float) -> float:
        """The push's magnitude in [0, 1] at time ``t``."""
        elapsed = t - self.start
        if elapsed <= 0.0 or elapsed >= self.duration:
            return 0.0
        if math.isinf(self.duration):
            if self.ramp <= 0.0:
                return 1.0
            return math.sin(0.5 * math.pi * min(elapsed / self.ramp, 1.0)) ** 2
        return math.sin(math.pi * elapsed / self.duration) ** 2


def wrench_at(pushes: Sequence[Push], t: float) -> np.ndarray:
    """The sum of the pushes' wrenches ``[torque; force]`` at time ``t``."""
    total = np.zeros(6)
    for push in pushes:
        scale = push.profile(t)
        if scale:
            total += scale * push.wrench
    return total


class Human(LeafSystem):
    """Sums the scripted pushes into one wrench on ``body``, at the context's time.

    ``wrench`` (6) is ``[torque; force]`` (Drake order) at the point
    ``p_BoBq_B`` of the body (default its origin) with world orientation:
    the ground truth that a sensor measures;
    ``applied_spatial_force`` is the same wrench for the plant's
    ``applied_spatial_force`` input. Both depend on time and the pushes only.
    The pushes are a parameter of the Context (``set_pushes``), so one diagram
    runs any schedule. ``AddHuman`` holds the force over each control period
    with Drake's ZeroOrderHold, so the plant reads it with no Python call per
    physics step.

    .. pydrake_system::

        name: human
        output_ports:
        - applied_spatial_force
        - wrench
    """

    def __init__(self, body_index: BodyIndex, pushes: Sequence[Push], *,
                 p_BoBq_B=np.zeros(3)):
        super().__init__()
        self._force = ExternallyAppliedSpatialForce()
        self._force.body_index = body_index
        self._force.p_BoBq_B = np.asarray(p_BoBq_B, dtype=float)
        self._pushes = self.DeclareAbstractParameter(
            AbstractValue.Make(tuple(pushes)))
        inputs = {self.time_ticket(), self.all_parameters_ticket()}
        self.DeclareVectorOutputPort("wrench", 6, self._calc_wrench,
                                     prerequisites_of_calc=inputs)
        self.DeclareAbstractOutputPort(
            "applied_spatial_force",
            lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
            self._calc_spatial_force, prerequisites_of_calc=inputs)

    def pushes(self, context) -> tuple[Push, ...]:
        return context.get_abstract_parameter(self._pushes).get_value()

    def set_pushes(self, context, pushes: Sequence[Push]) -> None:
        context.get_mutable_abstract_parameter(self._pushes).set_value(
            tuple(pushes))

    def applied_wrench(self, context, t: float, plant_state) -> np.ndarray:
        """``wrench`` at time ``t`` with the pushes of ``context``.

        ``plant_state`` is not read: scripted pushes ignore the robot (the
        spring human's wrench depends on it).
        """
        return wrench_at(self.pushes(context), t)

    def _calc_wrench(self, context, output):
        output.SetFromVector(wrench_at(self.pushes(context), context.get_time()))

    def _calc_spatial_force(self, context, output):
        wrench = wrench_at(self.pushes(context), context.get_time())
        self._force.F_Bq_W = SpatialForce(tau=wrench[:3], f=wrench[3:])
        output.set_value([self._force])


def AddHuman(builder: DiagramBuilder, *, plant: MultibodyPlant, body: RigidBody,
             pushes: Sequence[Push], period: float, p_BoBq_B=np.zeros(3)
             ) -> Human:
    """Adds ``human`` pushing ``body`` of ``plant``, its force held each ``period``.

    The pushes act at the point ``p_BoBq_B`` of the body (default its origin).

    The force is sampled every ``period`` s (from t = 0) by a ZeroOrderHold
    named ``human_hold`` and drives the plant's ``applied_spatial_force``
    input until the next sample. With the 10 ms default, the held wrench of a
    10 N, 0.75 s push is within ``10 N pi / 0.75 s * 10 ms = 0.42 N`` of the
    smooth profile.
    """
    human = builder.AddNamedSystem("human", Human(body.index(), pushes,
                                                  p_BoBq_B=p_BoBq_B))
    AddHumanHold(builder, human=human, plant=plant, body=body, period=period)
    return human


def AddHumanHold(builder: DiagramBuilder, *, human: LeafSystem,
                 plant: MultibodyPlant, body: RigidBody, period: float) -> None:
    """``human_hold``: samples ``human``'s force every ``period``, drives ``plant``."""
    no_push = ExternallyAppliedSpatialForce()  # the hold's value before t = 0
    no_push.body_index = body.index()
    hold = builder.AddNamedSystem("human_hold", ZeroOrderHold(
        period, AbstractValue.Make([no_push])))
    builder.Connect(human.GetOutputPort("applied_spatial_force"),
                    hold.get_input_port())
    builder.Connect(hold.get_output_port(),
                    plant.get_applied_spatial_force_input_port())
