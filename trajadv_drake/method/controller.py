"""The feedback-linearization controller (eq. normal-control-torques-compact).

``tau = Delta^+ [xddot* - Omega f + Lambda] + N_Delta tau_0`` with
``Delta = J M^-1 B``, ``Omega = J M^-1 J_c^T``, ``Lambda = J M^-1 h - Jdot nu``,
and the desired task acceleration of eq. control-objective-updated,

``xddot* = xddot_d - K_D xdot~ - K_P int_0^t xdot~ du + alpha xdot_d^par``

where ``alpha xdot_d^par`` is the classifier's correction (zero for an
agnostic wrench). The integral of the linear velocity error needs no
numerical integrator: ``int_0^t (pdot - pdot_d) du = (p - p_d) - (p(0) - p_d(0))``
because ``pdot_d = d/dt p_d(psi(t))``, and the loop starts the frame on the
reference, so it is the position error, free of drift. Its orientation part
is taken on SO(3), ``log(R_WF R_WD^T)``, whose rate is ``w_F - w_D`` to first
order.

Where ``Delta`` is square and invertible (the 6D task of a 6-joint leg) the
torques come from its inverse and ``N_Delta = 0``. Otherwise ``Delta^+``
is a damped pseudo-inverse and ``tau_0`` a postural task that holds the home
posture in the null space (gravity and bias compensated).
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import inv
from pydrake.systems.framework import LeafSystem

from .config import Gains
from .rotations import rotation_log, rotation_of
from .task_space import TaskTerms


def pose_error(terms: TaskTerms, x_d: np.ndarray) -> np.ndarray:
    """``[log(R_WF R_WD^T); p_WF - p_WD]``, the integral of the velocity error."""
    R_WD = rotation_of(tuple(x_d[:4].tolist()))
    return np.concatenate([rotation_log(terms.rotation @ R_WD.T),
                           terms.position - x_d[4:]])


def desired_acceleration(terms: TaskTerms, kp: np.ndarray, kd: np.ndarray,
                         x_d, xdot_d, xddot_d, correction) -> np.ndarray:
    """``xddot*`` of eq. control-objective-updated (``kp``, ``kd`` diagonals)."""
    return (xddot_d - kd * (terms.twist - xdot_d)
            - kp * pose_error(terms, x_d) + correction)


def lyapunov(terms: TaskTerms, gains: Gains, x_d, xdot_d) -> float:
    """V of eq. lyapunov-function, over the controlled task rows."""
    rows = gains.rows()
    velocity_error = (terms.twist - xdot_d)[rows]
    integral = pose_error(terms, x_d)[rows]
    return 0.5 * float(velocity_error @ velocity_error
                       + integral @ (gains.kp()[rows] * integral))


def control_torques(terms: TaskTerms, gains: Gains, xddot_star: np.ndarray,
                    wrench: np.ndarray, posture: np.ndarray,
                    B_pinv: np.ndarray | None = None) -> np.ndarray:
    """Eq. normal-control-torques-compact, before saturation.

    ``B_pinv`` is ``B^+`` (computed here if not given; the controller
    computes it once).
    """
    rows = gains.rows()
    Delta = terms.Delta[rows]
    rhs = (xddot_star - terms.Omega @ wrench + terms.Lambda)[rows]
    if Delta.shape[0] == Delta.shape[1]:
        return inv(Delta) @ rhs  # Drake's: ~4x faster than np.linalg.solve
    nu = Delta.shape[1]
    DDt = Delta @ Delta.T + gains.pinv_damping * np.eye(Delta.shape[0])
    Delta_pinv = Delta.T @ inv(DDt)
    N = np.eye(nu) - Delta_pinv @ Delta
    if B_pinv is None:
        B_pinv = np.linalg.pinv(terms.B)
    # Holds the posture: B^+ h compensates gravity and bias, plus a PD.
    tau_0 = (B_pinv @ terms.h + gains.posture_kp * (posture - terms.q)
             - gains.posture_kd * terms.v)
    return Delta_pinv @ rhs + N @ tau_0


CONTROLLER_INPUTS = ("task_terms", "x_d", "xdot_d", "xddot_d", "correction",
                     "wrench_measured")


def declare_controller_inputs(system: LeafSystem) -> list:
    """Declares ``CONTROLLER_INPUTS`` on ``system`` and returns the ports.

    Every ``controller.mode`` takes the place of ``controller`` in the same
    diagram, so each declares these, in this order, with these sizes.
    """
    return [system.DeclareAbstractInputPort("task_terms",
                                            AbstractValue.Make(None)),
            system.DeclareVectorInputPort("x_d", 7)] + [
        system.DeclareVectorInputPort(name, 6)
        for name in CONTROLLER_INPUTS[2:]]


class Controller(LeafSystem):
    """The joint torques of eq. normal-control-torques-compact, saturated.

    ``tau`` (nu) is computed from the current inputs and clipped to
    ``gains.torque_limit`` (a joint at its limit is saturated);
    ``AddTrajectoryAdvancement`` samples it once per control period with a
    ZeroOrderHold (``tau_hold``), which drives the plant until the next
    sample. With ``gains.mode: time`` the correction is not read: the
    classical controller of eq. cartesian-control-objective, which rejects
    every push. ``lyapunov`` (1) is V at the current inputs. ``task_terms`` is
    ``task_space``'s output; ``x_d`` (7) ``[qw, qx, qy, qz, x, y, z]``;
    ``xdot_d``, ``xddot_d``, ``correction`` (6) ``[angular; linear]``;
    ``wrench_measured`` (6) ``[torque; force]`` at the task frame's origin,
    world orientation; NaN (a sensor dropout) counts as no wrench.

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
        num_actuators = actuation.shape[1]
        self._gains = gains
        self._kp, self._kd = gains.kp(), gains.kd()
        self._corrects = gains.mode == "advancement"
        self._zero = np.zeros(6)
        self._minus_limit = -gains.torque_limit
        self._limit = gains.torque_limit
        self._posture = np.asarray(posture, dtype=float)
        (self._terms, self._x_d, self._xdot_d, self._xddot_d, self._correction,
         self._wrench) = declare_controller_inputs(self)
        inputs = {self.all_input_ports_ticket()}
        self.DeclareVectorOutputPort("tau", num_actuators, self._calc_tau,
                                     prerequisites_of_calc=inputs)
        self.DeclareVectorOutputPort("lyapunov", 1, self._calc_lyapunov,
                                     prerequisites_of_calc=inputs)

    def _calc_tau(self, context, output):
        terms = self._terms.Eval(context)
        xddot_star = desired_acceleration(
            terms, self._kp, self._kd, self._x_d.Eval(context),
            self._xdot_d.Eval(context), self._xddot_d.Eval(context),
            self._correction.Eval(context) if self._corrects
            else self._zero)
        wrench = self._wrench.Eval(context)
        if not math.isfinite(wrench @ wrench):  # a sensor dropout: no push
            wrench = self._zero
        tau = control_torques(terms, self._gains, xddot_star, wrench,
                              self._posture, self._B_pinv)
        output.SetFromVector(
            np.minimum(np.maximum(tau, self._minus_limit), self._limit))

    def _calc_lyapunov(self, context, output):
        output.SetAtIndex(0, lyapunov(
            self._terms.Eval(context), self._gains, self._x_d.Eval(context),
            self._xdot_d.Eval(context)))
