"""The human: scripted wrench pushes on a body (EXPERIMENTS, Wrench Classification).

Each push is applied at the body's origin in world orientation, through the
plant's ``applied_spatial_force`` port. Its profile is smooth at both ends,
``sin^2(pi (t - start) / duration)``, as the paper's "smooth profile rather
than an impulse". A continuous push (``duration = inf``) rises over ``ramp``
seconds with the same ``sin^2`` edge and then stays.

The human acts at the control period: the wrench is sampled at each period
and held (a zero-order hold) over the plant's steps in between. The plant
reads the held value with no Python call per physics step. With the 10 ms
default, the held wrench of a 10 N, 0.75 s push is within
``10 N pi / 0.75 s * 10 ms = 0.42 N`` of the smooth profile.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.multibody.tree import BodyIndex
from pydrake.systems.framework import LeafSystem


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
    """Sums the scripted pushes into one wrench on ``body``, held per period.

    ``wrench`` (6) is ``[torque; force]`` (Drake order) at the body's origin
    with world orientation: the ground truth that a sensor measures. The
    pushes are a parameter of the Context (``set_pushes``), so one diagram
    runs any schedule.

    .. pydrake_system::

        name: human
        output_ports:
        - applied_spatial_force
        - wrench
    """

    def __init__(self, body_index: BodyIndex, pushes: Sequence[Push], *,
                 period: float):
        super().__init__()
        self._force = ExternallyAppliedSpatialForce()
        self._force.body_index = body_index
        self._force.p_BoBq_B = np.zeros(3)
        self._pushes = self.DeclareAbstractParameter(
            AbstractValue.Make(tuple(pushes)))
        self._wrench = self.DeclareDiscreteState(6)
        self.DeclareStateOutputPort("wrench", self._wrench)
        self.DeclareAbstractOutputPort(
            "applied_spatial_force",
            lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
            self._calc_spatial_force,
            prerequisites_of_calc={self.discrete_state_ticket(self._wrench)})
        self.DeclareInitializationDiscreteUpdateEvent(self._update)
        self.DeclarePeriodicDiscreteUpdateEvent(
            period_sec=period, offset_sec=0.0, update=self._update)

    def pushes(self, context) -> tuple[Push, ...]:
        return context.get_abstract_parameter(self._pushes).get_value()

    def set_pushes(self, context, pushes: Sequence[Push]) -> None:
        context.get_mutable_abstract_parameter(self._pushes).set_value(
            tuple(pushes))

    def _update(self, context, discrete_state):
        discrete_state.set_value(
            self._wrench, wrench_at(self.pushes(context), context.get_time()))

    def _calc_spatial_force(self, context, output):
        wrench = context.get_discrete_state(self._wrench).value()
        self._force.F_Bq_W = SpatialForce(tau=wrench[:3], f=wrench[3:])
        output.set_value([self._force])
