"""The reference trajectory in time (eqs. trajectory-first/second-derivative).

``xdot_d = d_psi x_d(psi) psi_dot`` and
``xddot_d = d_psi^2 x_d(psi) psi_dot^2 + d_psi x_d(psi) psi_ddot``.
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import LeafSystem

from .path import ReferencePath


class Reference(LeafSystem):
    """Samples a ``ReferencePath`` at psi and scales it into time derivatives.

    ``x_d`` is the pose as ``[qw, qx, qy, qz, x, y, z]`` (Drake's free-body
    order, R_WD and p_WD); ``xdot_d`` and ``xddot_d`` are ``[angular; linear]``
    in world. The outputs feed through from the inputs, which are state
    outputs of ``advancement`` and ``psi_ddot_delay``.

    .. pydrake_system::

        name: reference
        input_ports:
        - psi
        - psi_dot
        - psi_ddot
        output_ports:
        - x_d
        - xdot_d
        - xddot_d
    """

    def __init__(self, path: ReferencePath):
        super().__init__()
        self._path = path
        self._psi = self.DeclareVectorInputPort("psi", 1)
        self._psi_dot = self.DeclareVectorInputPort("psi_dot", 1)
        self._psi_ddot = self.DeclareVectorInputPort("psi_ddot", 1)
        # The path point at the last psi, shared by the three outputs: a plain
        # memo is cheaper than a Drake cache entry (~2 us an Eval) here.
        self._memo_psi, self._memo_point = None, None
        self.DeclareVectorOutputPort("x_d", 7, self._calc_pose)
        self.DeclareVectorOutputPort("xdot_d", 6, self._calc_velocity)
        self.DeclareVectorOutputPort("xddot_d", 6, self._calc_acceleration)

    def _point(self, context):
        """``path.evaluate(psi)``, computed once per value of psi."""
        psi = self._psi.Eval(context)[0]
        if psi != self._memo_psi:
            self._memo_psi, self._memo_point = psi, self._path.evaluate(psi)
        return self._memo_point

    def _calc_pose(self, context, output):
        point = self._point(context)
        output.SetFromVector(np.concatenate([point.quaternion, point.position]))

    def _calc_velocity(self, context, output):
        psi_dot = self._psi_dot.Eval(context)[0]
        output.SetFromVector(self._point(context).d_psi * psi_dot)

    def _calc_acceleration(self, context, output):
        point = self._point(context)
        psi_dot = self._psi_dot.Eval(context)[0]
        psi_ddot = self._psi_ddot.Eval(context)[0]
        output.SetFromVector(point.d_psi2 * psi_dot**2 + point.d_psi * psi_ddot)
