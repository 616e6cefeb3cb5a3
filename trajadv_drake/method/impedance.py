"""The impedance baseline (``controller.mode: impedance``): a spring-damper in task space.

``tau = B^+ (J^T F + h)``, ``F = K (x_d - x) + D (xdot_d - xdot)``

on the time-parametrized reference (the advancement block holds ``psi = t``
in this mode). ``K``, ``D`` are diagonal (``Gains.impedance``, physical
units) and ``x_d - x`` is taken on SE(3) as ``-pose_error``: the rotation
vector ``log(R_WF R_WD^T)`` and ``p_WF - p_WD``. ``h = C v - tau_g +``
joint damping (``task_space``'s, MultibodyPlant's inverse dynamics at zero
acceleration) compensates gravity and the bias forces; ``M`` is not used, so
there is no inertia shaping: ``M vdot = J^T (F + f)`` under a wrench ``f``
at the task frame. A push moves the frame by about ``K^-1 f`` and it springs
back to the reference when the push ends; the controller neither cancels the
wrench nor advances along the path.

With fewer task rows than joints (``task: position``) the postural task of
``controller`` acts in the static null space of ``J^T``.
"""

from __future__ import annotations

import numpy as np
from pydrake.math import inv
from pydrake.systems.framework import LeafSystem

from .config import Gains
from .controller import declare_controller_inputs, lyapunov, pose_error
from .task_space import TaskTerms


def impedance_torques(terms: TaskTerms, gains: Gains, x_d, xdot_d,
                      posture: np.ndarray, B_pinv: np.ndarray) -> np.ndarray:
    """``B^+ (J^T F + h)`` (plus the null-space posture), before saturation."""
    rows = gains.rows()
    stiffness = gains.impedance.stiffness()[rows]
    damping = gains.impedance.damping()[rows]
    J = terms.J[rows]
    F = (-stiffness * pose_error(terms, x_d)[rows]
         - damping * (terms.twist - xdot_d)[rows])
    joint = J.T @ F + terms.h
    if J.shape[0] < J.shape[1]:
        tau_0 = (gains.posture_kp * (posture - terms.q)
                 - gains.posture_kd * terms.v)
        JJt = J @ J.T + gains.pinv_damping * np.eye(J.shape[0])
        joint += tau_0 - J.T @ (inv(JJt) @ (J @ tau_0))
    return B_pinv @ joint


class ImpedanceController(LeafSystem):
    """The joint torques of the impedance baseline, saturated.

    The same ports as ``controller.Controller``, so the diagram keeps its
    shape (its name is ``controller`` too): ``tau`` (nu) is computed from
    ``task_terms``, ``x_d`` (7, ``[qw, qx, qy, qz, x, y, z]``) and
    ``xdot_d`` (6, ``[angular; linear]``), clipped to ``gains.torque_limit``;
    ``xddot_d``, ``correction`` and ``wrench_measured`` are connected and not
    read (no feedforward, no classifier, no wrench cancellation).
    ``lyapunov`` (1) is V of eq. lyapunov-function with the feedback
    linearization's ``K_P``, as the logs of the other modes have it.

    .. pydrake_system::

        name: controller
        input_ports:
        - task_terms
        - x_d
        - xdot_d
        - xddot_d
        - correction
        - wrench_measured
        output_ports:
        - tau
        - lyapunov
    """

    def __init__(self, gains: Gains, *, actuation: np.ndarray,
                 posture: np.ndarray):
        """``actuation`` is the plant's actuation matrix ``B`` (nv x nu)."""
        super().__init__()
        self._B_pinv = np.linalg.pinv(actuation)
        self._gains = gains
        self._limit = gains.torque_limit
        self._posture = np.asarray(posture, dtype=float)
        self._terms, self._x_d, self._xdot_d, *_ = declare_controller_inputs(
            self)
        read = {self._terms.ticket(), self._x_d.ticket(), self._xdot_d.ticket()}
        self.DeclareVectorOutputPort("tau", actuation.shape[1], self._calc_tau,
                                     prerequisites_of_calc=read)
        self.DeclareVectorOutputPort("lyapunov", 1, self._calc_lyapunov,
                                     prerequisites_of_calc=read)

    def _calc_tau(self, context, output):
        tau = impedance_torques(
            self._terms.Eval(context), self._gains, self._x_d.Eval(context),
            self._xdot_d.Eval(context), self._posture, self._B_pinv)
        output.SetFromVector(np.clip(tau, -self._limit, self._limit))

    def _calc_lyapunov(self, context, output):
        output.SetAtIndex(0, lyapunov(
            self._terms.Eval(context), self._gains, self._x_d.Eval(context),
            self._xdot_d.Eval(context)))
