"""The dynamics terms of the momentum-based controller, from a plant context.

``MomentumDynamics.calc`` gives ``MomentumTerms`` (``momentum_controller``'s
module docstring has the equations): the momentum equation's ``A`` and the
gravity wrench, the torques as an affine map of the contact wrenches
(``Sigma``, ``tau_model``), and where asked for the actuated joints'
accelerations in the wrenches. Every dynamics term is a MultibodyPlant call:
the mass matrix, bias term, gravity forces and joint damping (in ``h``), the
total mass, CoM and spatial momentum about it, and the contact frames' poses,
Jacobians and bias accelerations; or, from a CoM task's ``TaskTerms``, its
``M``, ``h`` and CoM. Every ``M^-1`` product of a step comes from one solve
with one factorization of ``M``, ``M^-1 [J_c^T, h, B]``.

The damped pseudo-inverse enters only through ``Lambda^+ Y`` and ``N Y =
Y - Lambda^+ Lambda Y``, so with ``K = Lambda Lambda^T + d^2 I`` (``d`` the
damping) the torque map is one solve with ``K``::

    [-Sigma, -tau_model] = Z + Lambda^T K^-1 (R - Lambda Z)
    Z = [Jbar^T, -tau_0'],  R = W [J_c M^-1 J_c^T, -(J_c M^-1 h - Jdot_c v)]

(``tau_0' = h_s - M_sb M_b^-1 h_b + u_0``, ``W`` the contacts' weights on
their rows), the same as ``Lambda^+ R + N Z`` of the controller's equations.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import JacobianWrtVariable

from ...common.errors import InputError
from ..tasks.task import TaskTerms
from .contacts import Contact


def _skew(r: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


@dataclass
class MomentumTerms:
    """The dynamics terms of one step (world frame, Drake's [angular; linear])."""

    mass: float
    com: np.ndarray  # x (3)
    com_velocity: np.ndarray  # xdot (3)
    momentum: np.ndarray  # H about the CoM (6)
    gravity_wrench: np.ndarray  # W_g (6)
    A: np.ndarray  # 6 x 6n
    Sigma: np.ndarray  # nu x 6n (zero columns for inactive contacts)
    tau_model: np.ndarray  # nu
    rotations: list  # R_WC per contact
    # The actuated joints' accelerations, vdot_s = vdot_offset + vdot_map f
    # (nu, nu x 6n), where asked for (``calc(..., accelerations=True)``).
    vdot_offset: np.ndarray | None = None
    vdot_map: np.ndarray | None = None


class MomentumDynamics:
    """Computes :class:`MomentumTerms` from a plant context (no state of its own)."""

    def __init__(self, plant: MultibodyPlant, contacts: Sequence[Contact],
                 pinv_damping: float = 1e-3):
        if not isinstance(plant, MultibodyPlant) or not plant.is_finalized():
            raise InputError("plant must be a finalized MultibodyPlant")
        if not (np.isfinite(pinv_damping) and pinv_damping >= 0.0):
            raise InputError(f"pinv_damping must be >= 0, got {pinv_damping!r}")
        if not contacts or not all(isinstance(c, Contact) for c in contacts):
            raise InputError("contacts must be a non-empty sequence of Contact")
        self.plant = plant
        self.contacts = tuple(contacts)
        self._frames = []
        for c in self.contacts:
            if not plant.HasFrameNamed(c.frame):
                raise InputError(f"contacts: the plant has no frame named {c.frame!r}")
            self._frames.append(plant.GetFrameByName(c.frame))
        nv, nu = plant.num_velocities(), plant.num_actuated_dofs()
        self.act_v, self.act_q, self.joints = [], [], []
        for a in plant.GetJointActuatorIndices():
            joint = plant.get_joint_actuator(a).joint()
            self.joints.append(joint)
            if joint.num_velocities() != 1 or joint.num_positions() != 1:
                raise InputError(f"plant: actuated joint {joint.name()!r} is not 1-dof")
            self.act_v.append(joint.velocity_start())
            self.act_q.append(joint.position_start())
        self.base_v = [i for i in range(nv) if i not in set(self.act_v)]
        if len(self.base_v) != 6 or nu + 6 != nv:
            raise InputError(f"plant must have exactly 6 unactuated velocities (a floating "
                             f"base), has {len(self.base_v)}")
        # The actuated joints' velocity and position indices (actuator order).
        self.act_v, self.act_q = np.array(self.act_v), np.array(self.act_q)
        self.damping2 = float(pinv_damping) ** 2
        self._s, self._b = self.act_v, np.array(self.base_v)
        self._bb, self._bs = np.ix_(self.base_v, self.base_v), np.ix_(self.base_v, self.act_v)
        self._B = np.eye(nv)[:, self._s]  # the actuation matrix (actuator order)
        n = len(self.contacts)
        self._A = np.zeros((6, 6 * n))  # A's constant blocks (the skews are set per step)
        for i in range(n):
            self._A[:3, 6 * i:6 * i + 3] = self._A[3:, 6 * i + 3:6 * i + 6] = np.eye(3)
        self._cols = [np.arange(6 * i, 6 * i + 6) for i in range(n)]
        self._zero = np.zeros(3)
        g = plant.gravity_field().gravity_vector()
        self._g = np.asarray(g, dtype=float)

    def _damping(self, ctx) -> np.ndarray:
        return np.array([j.GetDampingVector(ctx)[0] for j in self.joints])

    def calc(self, ctx, active: Sequence[float], u0: np.ndarray,
             external=(), accelerations: bool = False,
             task_terms: TaskTerms | None = None) -> MomentumTerms:
        """The terms at ``ctx``; ``active``: per contact, 0 (inactive) to 1
        (active), between for one being released (its rigid-contact rows
        weighted so); ``external``: ``(frame, [tau; f])`` wrenches
        known to act (world, at the frame's origin), in ``h`` and in the
        momentum rate the contacts need not make. ``accelerations``: also the
        actuated joints' accelerations as an affine map of the wrenches, from
        ``M vdot + h = B (tau_model + Sigma f) + J_c^T f``. ``task_terms``: the
        method's terms of a CoM task at this state, whose ``M``, ``h`` (with
        the joints' damping) and CoM position are taken instead of computed."""
        plant, W = self.plant, self.plant.world_frame()
        if task_terms is None:
            M = plant.CalcMassMatrix(ctx)
            h = plant.CalcBiasTerm(ctx) - plant.CalcGravityGeneralizedForces(ctx)
            # The plant's joint damping is a generalized force -D v on the actuated
            # joints (Drake applies it apart from the bias term): part of h here.
            h[self._s] += self._damping(ctx) * plant.GetVelocities(ctx)[self._s]
            com = plant.CalcCenterOfMassPositionInWorld(ctx)
        else:  # the task's arrays are shared: h is replaced below, never modified
            M, h, com = task_terms.M, task_terms.h, task_terms.position
        known = np.zeros(6)  # their wrench about the CoM, [angular; linear]
        for frame, w in external:
            if not w.any():
                continue  # a zero wrench adds nothing
            h = h - plant.CalcJacobianSpatialVelocity(
                ctx, JacobianWrtVariable.kV, frame, self._zero, W, W).T @ w
            r = frame.CalcPoseInWorld(ctx).translation() - com
            known[:3] += w[:3] + _skew(r) @ w[3:]
            known[3:] += w[3:]
        mass = plant.CalcTotalMass(ctx)
        L = plant.CalcSpatialMomentumInWorldAboutPoint(ctx, com)
        momentum = np.concatenate([L.rotational(), L.translational()])
        A, rotations, jac, bias, cols, weights = self._contacts(ctx, com, active)
        Jc = np.vstack(jac) if jac else None
        solves = self._solves(M, h, Jc, accelerations)
        Sigma, tau_model = self._torque_map(M, h, u0, Jc, bias, cols, weights, solves)
        gravity_wrench = np.concatenate([np.zeros(3), mass * self._g]) + known
        terms = MomentumTerms(mass=mass, com=com, com_velocity=momentum[3:] / mass,
                              momentum=momentum, gravity_wrench=gravity_wrench, A=A,
                              Sigma=Sigma, tau_model=tau_model, rotations=rotations)
        if accelerations:  # vdot_s = (M^-1 (B tau + J_c^T f - h))_s, tau = tau_model + Sigma f
            Minv_JcT, Minv_h, Minv_B = solves
            terms.vdot_offset = Minv_B[self._s] @ tau_model - Minv_h[self._s]
            terms.vdot_map = Minv_B[self._s] @ Sigma
            if Jc is not None:
                terms.vdot_map[:, cols] += Minv_JcT[self._s]
        return terms

    def _solves(self, M, h, Jc, accelerations: bool):
        """``(M^-1 J_c^T, M^-1 h, M^-1 B)`` from one factorization of ``M``
        (``None`` for ``J_c^T`` without an active contact, for ``B`` unless
        ``accelerations``)."""
        blocks = ([] if Jc is None else [Jc.T]) + [h[:, None]] + (
            [self._B] if accelerations else [])
        if Jc is None and not accelerations:
            return None, None, None  # the torque map needs no M^-1 then
        X = np.linalg.solve(M, np.hstack(blocks))
        j = 0 if Jc is None else len(Jc)
        return (None if Jc is None else X[:, :j], X[:, j],
                X[:, j + 1:] if accelerations else None)

    def _torque_map(self, M, h, u0, Jc, bias, cols, weights, solves):
        """``(Sigma, tau_model)``: the torques affine in the wrenches
        (``momentum_controller``'s equations; the module docstring's
        one-solve form)."""
        s, b = self._s, self._b
        Mb_inv_Mbs = np.linalg.solve(M[self._bb], np.column_stack([M[self._bs], h[b]]))
        tau0 = h[s] - M[self._bs].T @ Mb_inv_Mbs[:, -1] + u0
        Sigma = np.zeros((len(s), 6 * len(self.contacts)))
        if Jc is None:
            return Sigma, tau0
        Minv_JcT, Minv_h, _ = solves
        # Each contact's rigid-contact rows weighted by its activity
        # (1 but while it is released): the damped pseudo-inverse makes
        # the torques continuous as a weight goes to 0.
        w = np.repeat(weights, 6)[:, None]
        Lam = w * Minv_JcT[s].T  # W J_c M^-1 B (M symmetric)
        R = Jc @ np.column_stack([Minv_JcT, Minv_h])  # J_c M^-1 [J_c^T, h]
        R[:, -1] = np.concatenate(bias) - R[:, -1]
        R *= w
        # [Jbar^T, -tau_0']: Jbar^T = J_s^T - M_sb M_b^-1 J_b^T, the wrench's
        # map in the joint dynamics.
        Z = np.empty((len(s), len(Jc) + 1))
        Z[:, :-1] = (Jc[:, s] - Jc[:, b] @ Mb_inv_Mbs[:, :-1]).T
        Z[:, -1] = -tau0
        K = Lam @ Lam.T
        K.flat[::len(K) + 1] += self.damping2
        T = Z + Lam.T @ np.linalg.solve(K, R - Lam @ Z)
        Sigma[:, cols] = -T[:, :-1]
        return Sigma, -T[:, -1]

    def _contacts(self, ctx, com, active):
        """``A``, the contacts' rotations, and the active ones' Jacobians,
        bias accelerations, wrench columns and weights."""
        plant, W, kV = self.plant, self.plant.world_frame(), JacobianWrtVariable.kV
        A = self._A.copy()
        rotations, jac, bias, cols, weights = [], [], [], [], []
        for i, frame in enumerate(self._frames):
            X_WC = frame.CalcPoseInWorld(ctx)
            rotations.append(X_WC.rotation().matrix())
            A[:3, 6 * i + 3:6 * i + 6] = _skew(X_WC.translation() - com)
            if active[i] > 0.0:
                weights.append(min(float(active[i]), 1.0))
                jac.append(plant.CalcJacobianSpatialVelocity(ctx, kV, frame, self._zero, W, W))
                bias.append(plant.CalcBiasSpatialAcceleration(
                    ctx, kV, frame, self._zero, W, W).get_coeffs())
                cols.append(self._cols[i])
        return (A, rotations, jac, bias, np.concatenate(cols) if cols else cols,
                np.array(weights))
