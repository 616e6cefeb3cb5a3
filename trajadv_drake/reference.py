"""The reference trajectory in time (eqs. trajectory-first/second-derivative).

``xdot_d = d_psi x_d(psi) psi_dot`` and
``xddot_d = d_psi^2 x_d(psi) psi_dot^2 + d_psi x_d(psi) psi_ddot``.
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem, ValueProducer

from .path import PathPoint, ReferencePath


def pose_vector(point: PathPoint) -> np.ndarray:
    """``x_d`` as ``[qw, qx, qy, qz, x, y, z]``."""
    return np.concatenate([point.quaternion, point.position])


def velocity(point: PathPoint, psi_dot: float) -> np.ndarray:
    """``xdot_d``, eq. trajectory-first-derivative."""
    return point.d_psi * psi_dot


def acceleration(point: PathPoint, psi_dot: float, psi_ddot: float
                 ) -> np.ndarray:
    """``xddot_d``, eq. trajectory-second-derivative."""
    return point.d_psi2 * psi_dot**2 + point.d_psi * psi_ddot


class Reference(LeafSystem):
    """Samples a ``ReferencePath`` at psi and scales it into time derivatives.

    ``x_d`` is the pose as ``[qw, qx, qy, qz, x, y, z]`` (Drake's free-body
    order: R_WD and p_WD, 7); ``xdot_d``, ``xddot_d`` and ``d_psi_x_d``
    (``d_psi x_d(psi)``, for the advancement law) are ``[angular; linear]``
    in world (6). The path is evaluated once per value of psi, in a cache
    entry. The outputs feed through from the inputs, which come from state
    outputs (``advancement``, ``psi_ddot_delay``; the optional
    ``psi_ddot_filter`` feeds through from the delay's state), so no loop.
    With ``psi_ddot_feedforward=False`` (the Remark's psi_ddot law) the
    reference acceleration is not compensated: ``xddot_d`` leaves out the
    ``d_psi x_d psi_ddot`` term and ``psi_ddot`` is not read.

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
        - d_psi_x_d
    """

    def __init__(self, path: ReferencePath, *,
                 psi_ddot_feedforward: bool = True):
        super().__init__()
        self._path = path
        self._feedforward = psi_ddot_feedforward
        self._psi = self.DeclareVectorInputPort("psi", 1)
        self._psi_dot = self.DeclareVectorInputPort("psi_dot", 1)
        self._psi_ddot = self.DeclareVectorInputPort("psi_ddot", 1)
        self._point = self.DeclareCacheEntry(
            "path_point", ValueProducer(
                allocate=AbstractValue.Make(path.evaluate(0.0)).Clone,
                calc=self._calc_point),
            prerequisites_of_calc={self._psi.ticket()})
        self.DeclareVectorOutputPort(
            "x_d", 7, self._calc_pose, prerequisites_of_calc={self._psi.ticket()})
        self.DeclareVectorOutputPort(
            "xdot_d", 6, self._calc_velocity,
            prerequisites_of_calc={self._psi.ticket(), self._psi_dot.ticket()})
        self.DeclareVectorOutputPort("xddot_d", 6, self._calc_acceleration)
        self.DeclareVectorOutputPort(
            "d_psi_x_d", 6, self._calc_tangent,
            prerequisites_of_calc={self._psi.ticket()})

    def _calc_point(self, context, value):
        value.set_value(self._path.evaluate(self._psi.Eval(context)[0]))

    def _calc_pose(self, context, output):
        output.SetFromVector(pose_vector(self._point.Eval(context)))

    def _calc_velocity(self, context, output):
        output.SetFromVector(velocity(self._point.Eval(context),
                                      self._psi_dot.Eval(context)[0]))

    def _calc_acceleration(self, context, output):
        psi_ddot = self._psi_ddot.Eval(context)[0] if self._feedforward else 0.0
        output.SetFromVector(acceleration(
            self._point.Eval(context), self._psi_dot.Eval(context)[0], psi_ddot))

    def _calc_tangent(self, context, output):
        output.SetFromVector(self._point.Eval(context).d_psi)
