"""The human: scripted wrench pulses at the foot (EXPERIMENTS, Wrench Classification).

Each pulse is applied at the ``r_foot`` origin in world orientation, through
the plant's ``applied_spatial_force`` port. Its profile is smooth at both ends,
``sin^2(pi (t - start) / duration)``, as the paper's "smooth profile rather
than an impulse". A continuous push (``duration = inf``) rises over ``ramp``
seconds with the same ``sin^2`` edge and then stays.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.systems.framework import LeafSystem

from .conventions import paper_to_drake
from .scenario import WrenchPulse


def pulse_profile(t: float, pulse: WrenchPulse) -> float:
    """The pulse's magnitude in [0, 1] at time ``t``."""
    elapsed = t - pulse.start
    if elapsed <= 0.0 or elapsed >= pulse.duration:
        return 0.0
    if math.isinf(pulse.duration):
        if pulse.ramp <= 0.0:
            return 1.0
        return math.sin(0.5 * math.pi * min(elapsed / pulse.ramp, 1.0)) ** 2
    return math.sin(math.pi * elapsed / pulse.duration) ** 2


class Human(LeafSystem):
    """Sums the scripted pulses into one wrench on the foot.

    ``wrench`` is ``[torque; force]`` (Drake order) at the foot origin with
    world orientation: the ground truth that the sensor measures.

    .. pydrake_system::

        name: human
        output_ports:
        - applied_spatial_force
        - wrench
    """

    def __init__(self, foot_body_index, pulses: Sequence[WrenchPulse]):
        super().__init__()
        self._pulses = list(pulses)
        self._wrenches = [paper_to_drake(p.wrench) for p in self._pulses]
        self._force = ExternallyAppliedSpatialForce()
        self._force.body_index = foot_body_index
        self._force.p_BoBq_B = np.zeros(3)
        self._memo_time = self._memo_wrench = None  # see _wrench_now
        self.DeclareAbstractOutputPort(
            "applied_spatial_force",
            lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
            self._calc_spatial_force,
            prerequisites_of_calc={self.time_ticket()})
        self.DeclareVectorOutputPort(
            "wrench", 6, self._calc_wrench,
            prerequisites_of_calc={self.time_ticket()})

    def wrench_at(self, t: float) -> np.ndarray:
        """The applied wrench ``[torque; force]`` at time ``t``."""
        total = np.zeros(6)
        for pulse, wrench in zip(self._pulses, self._wrenches):
            total += pulse_profile(t, pulse) * wrench
        return total

    def _wrench_now(self, context) -> np.ndarray:
        """``wrench_at`` the context's time, computed once for both outputs."""
        t = context.get_time()
        if t != self._memo_time:
            self._memo_time, self._memo_wrench = t, self.wrench_at(t)
        return self._memo_wrench

    def _calc_wrench(self, context, output):
        output.SetFromVector(self._wrench_now(context))

    def _calc_spatial_force(self, context, output):
        wrench = self._wrench_now(context)
        self._force.F_Bq_W = SpatialForce(tau=wrench[:3], f=wrench[3:])
        output.set_value([self._force])
