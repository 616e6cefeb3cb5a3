"""The dynamics terms of the momentum-based controller, from a plant context.

``MomentumDynamics.calc`` gives ``MomentumTerms`` (``momentum_controller``'s
module docstring has the equations): the momentum equation's ``A`` and the
gravity wrench, the torques as an affine map of the contact wrenches
(``Sigma``, ``tau_model``), and where asked for the actuated joints'
accelerations in the wrenches. Every dynamics term is a MultibodyPlant call:
the mass matrix, bias term, gravity forces and joint damping (in ``h``), the
total mass, CoM and spatial momentum about it, and the contact frames' poses,
Jacobians and bias accelerations; or, from a CoM task's ``TaskTerms``, its
``M``, ``h`` and CoM.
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
        self.damping2 = float(pinv_damping) ** 2
        self._bb, self._bs = np.ix_(self.base_v, self.base_v), np.ix_(self.base_v, self.act_v)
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
        kV = JacobianWrtVariable.kV
        if task_terms is None:
            M = plant.CalcMassMatrix(ctx)
            h = plant.CalcBiasTerm(ctx) - plant.CalcGravityGeneralizedForces(ctx)
            # The plant's joint damping is a generalized force -D v on the actuated
            # joints (Drake applies it apart from the bias term): part of h here.
            h[self.act_v] += self._damping(ctx) * plant.GetVelocities(ctx)[self.act_v]
            com = plant.CalcCenterOfMassPositionInWorld(ctx)
        else:
            M, h, com = task_terms.M, task_terms.h.copy(), task_terms.position
        known = np.zeros(6)  # their wrench about the CoM, [angular; linear]
        for frame, w in external:
            h -= plant.CalcJacobianSpatialVelocity(ctx, kV, frame, self._zero, W, W).T @ w
            r = frame.CalcPoseInWorld(ctx).translation() - com
            known += np.concatenate([w[:3] + np.cross(r, w[3:]), w[3:]])
        mass = plant.CalcTotalMass(ctx)
        L = plant.CalcSpatialMomentumInWorldAboutPoint(ctx, com)
        momentum = np.concatenate([L.rotational(), L.translational()])
        com_dot = momentum[3:] / mass  # the CoM velocity is the linear momentum over m
        A, rotations, jac, bias, cols, weights = self._contacts(ctx, com, active)
        Sigma, tau_model, Jc = self._torque_map(M, h, u0, jac, bias, cols, weights)
        gravity_wrench = np.concatenate([np.zeros(3), mass * self._g]) + known
        terms = MomentumTerms(mass=mass, com=com, com_velocity=com_dot, momentum=momentum,
                              gravity_wrench=gravity_wrench, A=A, Sigma=Sigma,
                              tau_model=tau_model, rotations=rotations)
        if accelerations:
            self._accelerations(terms, M, h, Jc, cols)
        return terms

    def _torque_map(self, M, h, u0, jac, bias, cols, weights):
        """``(Sigma, tau_model, J_c)``: the torques affine in the wrenches
        (``momentum_controller``'s equations), ``J_c`` the active contacts'
        stacked Jacobian (None without one)."""
        s, b = self.act_v, self.base_v
        Mb_inv_Mbs = np.linalg.solve(M[self._bb], np.column_stack([M[self._bs], h[b]]))
        M_sb_Mb_inv_hb = M[self._bs].T @ Mb_inv_Mbs[:, -1]
        nu = len(s)
        Sigma = np.zeros((nu, 6 * len(self.contacts)))
        if not jac:
            return Sigma, h[s] - M_sb_Mb_inv_hb + u0, None
        Jc, Jdv = np.vstack(jac), np.concatenate(bias)
        Minv_rhs = np.linalg.solve(M, np.column_stack([Jc.T, h]))  # M^-1 [Jc^T, h]
        Jc_Minv_JcT, Jc_Minv_h = Jc @ Minv_rhs[:, :-1], Jc @ Minv_rhs[:, -1]
        # Each contact's rigid-contact rows weighted by its activity
        # (1 but while it is released): the damped pseudo-inverse makes
        # the torques continuous as a weight goes to 0.
        w = np.repeat(weights, 6)[:, None]
        Lam = w * Minv_rhs[s, :-1].T  # W J_c M^-1 B (M symmetric)
        Lam_pinv = Lam.T @ np.linalg.inv(Lam @ Lam.T + self.damping2 * np.eye(len(Lam)))
        N = np.eye(nu) - Lam_pinv @ Lam
        # J_s^T - M_sb M_b^-1 J_b^T, the wrench's map in the joint dynamics (Jbar).
        Jbar_T = Jc[:, s].T - Mb_inv_Mbs[:, :-1].T @ Jc[:, b].T
        Sigma[:, cols] = -(Lam_pinv @ (w * Jc_Minv_JcT) + N @ Jbar_T)
        tau_model = (Lam_pinv @ (w[:, 0] * (Jc_Minv_h - Jdv))
                     + N @ (h[s] - M_sb_Mb_inv_hb + u0))
        return Sigma, tau_model, Jc

    def _contacts(self, ctx, com, active):
        """``A``, the contacts' rotations, and the active ones' Jacobians,
        bias accelerations, wrench columns and weights."""
        plant, W, kV = self.plant, self.plant.world_frame(), JacobianWrtVariable.kV
        A = np.zeros((6, 6 * len(self.contacts)))
        rotations, jac, bias, cols, weights = [], [], [], [], []
        for i, frame in enumerate(self._frames):
            X_WC = frame.CalcPoseInWorld(ctx)
            rotations.append(X_WC.rotation().matrix())
            A[:3, 6 * i:6 * i + 3] = A[3:, 6 * i + 3:6 * i + 6] = np.eye(3)
            A[:3, 6 * i + 3:6 * i + 6] = _skew(X_WC.translation() - com)
            if active[i] > 0.0:
                weights.append(min(float(active[i]), 1.0))
                jac.append(plant.CalcJacobianSpatialVelocity(ctx, kV, frame, self._zero, W, W))
                bias.append(plant.CalcBiasSpatialAcceleration(
                    ctx, kV, frame, self._zero, W, W).get_coeffs())
                cols.extend(range(6 * i, 6 * i + 6))
        return A, rotations, jac, bias, cols, np.array(weights)

    def _accelerations(self, terms: MomentumTerms, M, h, Jc, cols) -> None:
        """Fills ``terms``' actuated accelerations, affine in the wrenches."""
        s, nu, n = self.act_v, len(self.act_v), len(self.contacts)
        JcT = np.zeros((len(h), 6 * n))
        if Jc is not None:
            JcT[:, cols] = Jc.T
        rhs = np.zeros((len(h), nu + 1 + 6 * n))
        rhs[s, np.arange(nu)] = 1.0  # B
        rhs[:, nu], rhs[:, nu + 1:] = -h, JcT
        X = np.linalg.solve(M, rhs)[s]  # the actuated rows of M^-1 [B, -h, J_c^T]
        terms.vdot_offset = X[:, :nu] @ terms.tau_model + X[:, nu]
        terms.vdot_map = X[:, :nu] @ terms.Sigma + X[:, nu + 1:]
