"""The feedback-linearization controller (eq. normal-control-torques-compact).

``tau = Delta^+ [xddot* - Omega f + Lambda] + N_Delta tau_0`` with
``Delta = J M^-1 B``, ``Omega = J M^-1 J_c^T``, ``Lambda = J M^-1 h - Jdot nu``,
and the desired task acceleration of eq. control-objective-updated,

``xddot* = xddot_d - K_D xdot~ - K_P int_0^t xdot~ du + alpha xdot_d^par``

where ``alpha xdot_d^par`` is the classifier's correction (zero for an
agnostic wrench). The integral of the linear velocity error needs no
numerical integrator: ``int_0^t (pdot - pdot_d) du = (p - p_d) - (p(0) - p_d(0))``
because ``pdot_d = d/dt p_d(psi(t))``, and the loop starts the frame on the
reference (checked at initialization, ``task_controller``), so it is the
position error, free of drift. Its orientation part is taken on SO(3),
``log(R_WF R_WD^T)``, whose rate is ``w_F - w_D`` to first order.

Only the rows the task constrains (its mask, ``task.task_rows``) are
tracked: ``Delta``, ``Lambda``, ``Omega f``, ``xddot*`` and V are taken over
those rows. Where ``Delta`` is square and invertible (the 6D task of a
6-joint leg) the torques come from its inverse and ``N_Delta = 0``.
Otherwise (fewer rows than joints: a position or an orientation task)
``Delta^+`` is a damped pseudo-inverse and ``tau_0`` a postural task that
holds the posture in the null space (gravity and bias compensated). A
``Delta`` over the rows that is rank-deficient at the initial posture is
refused then (``task_controller.rank_violation``).
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.math import inv

from ..core.config import Gains
from ..tasks.task import TaskTerms
from .task_controller import GainsController, pose_error

# The gains vector's layout (a numeric parameter of the Context).
KP, KD = slice(0, 6), slice(6, 12)
LIMIT, POSTURE_KP, POSTURE_KD, PINV_DAMPING = 12, 13, 14, 15


def gains_vector(gains: Gains) -> np.ndarray:
    """``[K_P (6); K_D (6); torque_limit; posture_kp; posture_kd; pinv_damping]``."""
    return np.array([*gains.kp(), *gains.kd(), gains.torque_limit,
                     gains.posture_kp, gains.posture_kd, gains.pinv_damping])


def desired_acceleration(terms: TaskTerms, kp: np.ndarray, kd: np.ndarray,
                         x_d, xdot_d, xddot_d, correction) -> np.ndarray:
    """``xddot*`` of eq. control-objective-updated (``kp``, ``kd`` diagonals)."""
    return (xddot_d - kd * (terms.twist - xdot_d)
            - kp * pose_error(terms, x_d) + correction)


def lyapunov(terms: TaskTerms, rows, kp: np.ndarray, x_d, xdot_d) -> float:
    """V of eq. lyapunov-function, over the controlled task ``rows``."""
    velocity_error = (terms.twist - xdot_d)[rows]
    integral = pose_error(terms, x_d)[rows]
    return 0.5 * float(velocity_error @ velocity_error
                       + integral @ (kp[rows] * integral))


def control_torques(terms: TaskTerms, rows, xddot_star: np.ndarray,
                    wrench: np.ndarray, posture: np.ndarray, *,
                    posture_kp: float, posture_kd: float, pinv_damping: float,
                    B_pinv: np.ndarray) -> np.ndarray:
    """Eq. normal-control-torques-compact over the task's ``rows`` (a slice
    or indices), before saturation (``B_pinv`` is ``B^+``)."""
    Delta = terms.Delta[rows]
    rhs = (xddot_star - terms.Omega @ wrench + terms.Lambda)[rows]
    if Delta.shape[0] == Delta.shape[1]:
        return inv(Delta) @ rhs  # Drake's inverse of the small square Delta
    nu = Delta.shape[1]
    DDt = Delta @ Delta.T + pinv_damping * np.eye(Delta.shape[0])
    Delta_pinv = Delta.T @ inv(DDt)
    N = np.eye(nu) - Delta_pinv @ Delta
    # Holds the posture: B^+ h compensates gravity and bias, plus a PD.
    tau_0 = (B_pinv @ terms.h + posture_kp * (posture - terms.q)
             - posture_kd * terms.v)
    return Delta_pinv @ rhs + N @ tau_0


class Controller(GainsController):
    """The joint torques of eq. normal-control-torques-compact, saturated.

    ``tau_commanded`` (nu) is computed from the current inputs and clipped
    to the torque limit (a joint at its limit is saturated); ``tau`` (nu)
    holds it over each control period (``task_controller``). With
    ``corrects=False`` (``controller.mode: time``) the correction is not
    read: the classical controller of eq. cartesian-control-objective, which
    rejects every push. ``lyapunov`` (1) is V at the current inputs.
    ``task_terms`` is ``task_space``'s output; ``x_d`` (7) ``[qw, qx, qy,
    qz, x, y, z]``; ``xdot_d``, ``xddot_d``, ``correction`` (6) ``[angular;
    linear]``; ``wrench_measured`` (6 per interaction frame) ``[torque;
    force]`` at the task's interaction frames, world orientation; NaN (a
    sensor dropout) counts as no wrench. The gains are a numeric parameter
    of the Context (``set_parameters``).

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

    def __init__(self, gains: Gains, *, corrects: bool | None = None, **settings):
        """``corrects`` (default: ``gains.mode == "advancement"``) adds the
        correction to ``xddot*``; ``settings`` are ``GainsController``'s
        (``rows``: the task's; ``controller_name`` by default ``advancement``
        or ``time``, as ``corrects``)."""
        self._corrects = (gains.mode == "advancement" if corrects is None
                          else corrects)
        settings.setdefault("controller_name",
                            "advancement" if self._corrects else "time")
        self._zero = np.zeros(6)
        self._wrench_zero = np.zeros(settings.get("wrench_size", 6))
        super().__init__(gains, reads=(
            "task_terms", "x_d", "xdot_d", "xddot_d", "wrench_measured")
            + (("correction",) if self._corrects else ()), **settings)
        # As many task rows as actuators: no null space to hold a posture in.
        self._square = self._num_rows == self._B_pinv.shape[0]

    def torques(self, context, terms, gains, posture):
        if posture is None and not self._square:
            posture = self.posture(context)
        xddot_star = desired_acceleration(
            terms, gains[KP], gains[KD], self._x_d.Eval(context),
            self._xdot_d.Eval(context), self._xddot_d.Eval(context),
            self._correction.Eval(context) if self._corrects else self._zero)
        wrench = self._wrench.Eval(context)
        if not math.isfinite(wrench @ wrench):  # a sensor dropout: no push
            wrench = self._wrench_zero
        tau = control_torques(
            terms, self._rows, xddot_star, wrench, posture,
            posture_kp=gains[POSTURE_KP], posture_kd=gains[POSTURE_KD],
            pinv_damping=gains[PINV_DAMPING], B_pinv=self._B_pinv)
        limit = gains[LIMIT]
        return np.minimum(np.maximum(tau, -limit), limit)

    def lyapunov_value(self, context, terms, gains):
        return lyapunov(terms, self._rows, gains[KP], self._x_d.Eval(context),
                        self._xdot_d.Eval(context))
