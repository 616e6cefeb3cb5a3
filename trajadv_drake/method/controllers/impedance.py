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

Only the rows the task constrains (its mask, ``task.task_rows``) are
tracked: ``J``, ``K``, ``D`` and the errors over those rows. With fewer of
them than joints (a position or an orientation task) the postural task of
``controller`` acts in the static null space of ``J^T``.
"""

from __future__ import annotations

import numpy as np
from pydrake.math import inv

from ..core.config import Gains
from ..tasks.task import TaskTerms
from .controller import lyapunov
from .task_controller import GainsController, pose_error

# The gains vector's layout (a numeric parameter of the Context); K_P is the
# feedback linearization's, for V.
STIFFNESS, DAMPING, KP = slice(0, 6), slice(6, 12), slice(12, 18)
LIMIT, POSTURE_KP, POSTURE_KD, PINV_DAMPING = 18, 19, 20, 21


def gains_vector(gains: Gains) -> np.ndarray:
    """``[K (6); D (6); K_P (6); torque_limit; posture_kp; posture_kd; pinv_damping]``."""
    return np.array([*gains.impedance.stiffness(), *gains.impedance.damping(),
                     *gains.kp(), gains.torque_limit, gains.posture_kp,
                     gains.posture_kd, gains.pinv_damping])


def impedance_torques(terms: TaskTerms, rows, x_d, xdot_d,
                      posture: np.ndarray, *, stiffness: np.ndarray,
                      damping: np.ndarray, posture_kp: float, posture_kd: float,
                      pinv_damping: float, B_pinv: np.ndarray) -> np.ndarray:
    """``B^+ (J^T F + h)`` (plus the null-space posture) over the task's
    ``rows`` (a slice or indices), before saturation."""
    J = terms.J[rows]
    F = (-stiffness[rows] * pose_error(terms, x_d)[rows]
         - damping[rows] * (terms.twist - xdot_d)[rows])
    joint = J.T @ F + terms.h
    if J.shape[0] < J.shape[1]:
        tau_0 = posture_kp * (posture - terms.q) - posture_kd * terms.v
        JJt = J @ J.T + pinv_damping * np.eye(J.shape[0])
        joint += tau_0 - J.T @ (inv(JJt) @ (J @ tau_0))
    return B_pinv @ joint


class ImpedanceController(GainsController):
    """The joint torques of the impedance baseline, saturated.

    The same ports as ``controller.Controller``, so the diagram keeps its
    shape (its name is ``controller`` too): ``tau_commanded`` (nu) is
    computed from ``task_terms``, ``x_d`` (7, ``[qw, qx, qy, qz, x, y, z]``)
    and ``xdot_d`` (6, ``[angular; linear]``), clipped to the torque limit,
    and ``tau`` holds it over each period; ``xddot_d``, ``correction`` and
    ``wrench_measured`` are connected and not read (no feedforward, no
    classifier, no wrench cancellation). ``lyapunov`` (1) is V of eq.
    lyapunov-function with the feedback linearization's ``K_P``, as the logs
    of the other modes have it. The gains are a numeric parameter of the
    Context (``set_parameters``).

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
        - tau_commanded
        - tau
        - lyapunov
    """

    gains_vector = staticmethod(gains_vector)
    LIMIT = LIMIT

    def __init__(self, gains: Gains, **settings):
        """``settings`` are ``GainsController``'s (``rows``: the task's;
        ``controller_name`` by default ``impedance``)."""
        settings.setdefault("controller_name", "impedance")
        super().__init__(gains, reads=("task_terms", "x_d", "xdot_d"), **settings)
        # As many task rows as joints: no null space to hold a posture in.
        self._square = self._num_rows >= self._B_pinv.shape[1]

    def torques(self, context, terms, gains, posture):
        if posture is None and not self._square:
            posture = self.posture(context)
        tau = impedance_torques(
            terms, self._rows, self._x_d.Eval(context), self._xdot_d.Eval(context),
            posture, stiffness=gains[STIFFNESS], damping=gains[DAMPING],
            posture_kp=gains[POSTURE_KP], posture_kd=gains[POSTURE_KD],
            pinv_damping=gains[PINV_DAMPING], B_pinv=self._B_pinv)
        limit = gains[LIMIT]
        return np.clip(tau, -limit, limit)

    def lyapunov_value(self, context, terms, gains):
        return lyapunov(terms, self._rows, gains[KP], self._x_d.Eval(context),
                        self._xdot_d.Eval(context))
