"""A wrench at a point of a body, as the plant's ``applied_spatial_force`` input."""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.multibody.tree import BodyIndex
from pydrake.systems.framework import LeafSystem


class AppliedForce(LeafSystem):
    """``wrench`` (6, ``[torque; force]``, world orientation) at the point
    ``p_BoBq_B`` of a body, as one ``ExternallyAppliedSpatialForce``.

    .. pydrake_system::

        name: human_force
        input_ports:
        - wrench
        output_ports:
        - applied_spatial_force
    """

    def __init__(self, body_index: BodyIndex, p_BoBq_B=np.zeros(3)):
        super().__init__()
        self._body_index = body_index
        self._p_BoBq_B = np.asarray(p_BoBq_B, dtype=float)
        self._wrench = self.DeclareVectorInputPort("wrench", 6)
        self.DeclareAbstractOutputPort(
            "applied_spatial_force",
            lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
            self._calc, prerequisites_of_calc={self._wrench.ticket()})

    def _calc(self, context, output):
        # A new force each time: the system keeps nothing that a calc changes.
        wrench = self._wrench.Eval(context)
        force = ExternallyAppliedSpatialForce()
        force.body_index = self._body_index
        force.p_BoBq_B = self._p_BoBq_B
        force.F_Bq_W = SpatialForce(tau=wrench[:3], f=wrench[3:])
        output.set_value([force])
