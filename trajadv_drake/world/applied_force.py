"""Wrenches at points of bodies, as the plant's ``applied_spatial_force`` input."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.multibody.tree import BodyIndex, Frame
from pydrake.systems.framework import LeafSystem


class AppliedForces(LeafSystem):
    """``wrench`` (``6 k``: ``[torque; force]`` per point, world orientation)
    at ``k`` points ``(body_index, p_BoBq_B)``, as ``k``
    ``ExternallyAppliedSpatialForce``.

    .. pydrake_system::

        name: human_force
        input_ports:
        - wrench
        output_ports:
        - applied_spatial_force
    """

    def __init__(self, points: Sequence[tuple[BodyIndex, np.ndarray]]):
        super().__init__()
        self._at = [(body, np.asarray(point, dtype=float)) for body, point in points]
        self._wrench = self.DeclareVectorInputPort("wrench", 6 * len(self._at))
        self.DeclareAbstractOutputPort(
            "applied_spatial_force",
            lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
            self._calc, prerequisites_of_calc={self._wrench.ticket()})

    @classmethod
    def at_frames(cls, frames: Sequence[Frame]) -> AppliedForces:
        """At the origins of ``frames``."""
        return cls([(f.body().index(), f.GetFixedPoseInBodyFrame().translation())
                    for f in frames])

    def _calc(self, context, output):
        # New forces each time: the system keeps nothing that a calc changes.
        wrench = self._wrench.Eval(context)
        forces = []
        for i, (body, point) in enumerate(self._at):
            force = ExternallyAppliedSpatialForce()
            force.body_index, force.p_BoBq_B = body, point
            force.F_Bq_W = SpatialForce(tau=wrench[6 * i:6 * i + 3],
                                        f=wrench[6 * i + 3:6 * i + 6])
            forces.append(force)
        output.set_value(forces)


class AppliedForce(AppliedForces):
    """``wrench`` (6) at the point ``p_BoBq_B`` of one body (``AppliedForces``)."""

    def __init__(self, body_index: BodyIndex, p_BoBq_B=np.zeros(3)):
        super().__init__([(body_index, p_BoBq_B)])
