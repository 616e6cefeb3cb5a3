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
    in world (6). All four are computed at once per value of the inputs, in
    a cache entry. The inputs come from state outputs (``advancement``,
    ``psi_ddot_delay``; the optional ``psi_ddot_filter`` feeds through from
    the delay's state), so no loop. With ``psi_ddot_feedforward=False`` (the
    Remark's psi_ddot law) the reference acceleration is not compensated:
    ``xddot_d`` leaves out the ``d_psi x_d psi_ddot`` term and ``psi_ddot``
    is not read.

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
        self._signals = self.DeclareCacheEntry(
            "signals", ValueProducer(allocate=AbstractValue.Make(None).Clone,
                                     calc=self._calc_signals),
            prerequisites_of_calc={self.all_input_ports_ticket()})
        signals = {self._signals.ticket()}
        for name, size, calc in (("x_d", 7, self._calc_pose),
                                 ("xdot_d", 6, self._calc_velocity),
                                 ("xddot_d", 6, self._calc_acceleration),
                                 ("d_psi_x_d", 6, self._calc_tangent)):
            self.DeclareVectorOutputPort(name, size, calc,
                                         prerequisites_of_calc=signals)

    def _calc_pose(self, context, output):
        output.SetFromVector(self._signals.Eval(context)[0])

    def _calc_velocity(self, context, output):
        output.SetFromVector(self._signals.Eval(context)[1])

    def _calc_acceleration(self, context, output):
        output.SetFromVector(self._signals.Eval(context)[2])

    def _calc_tangent(self, context, output):
        output.SetFromVector(self._signals.Eval(context)[3])

    def _calc_signals(self, context, value):
        point = self._path.evaluate(self._psi.Eval(context)[0])
        psi_dot = self._psi_dot.Eval(context)[0]
        psi_ddot = self._psi_ddot.Eval(context)[0] if self._feedforward else 0.0
        value.set_value((pose_vector(point), velocity(point, psi_dot),
                         acceleration(point, psi_dot, psi_ddot), point.d_psi))
