"""The external wrench on a robot's distal links, estimated from an F/T sensor weld.

An F/T sensor is a weld; the plant's ``reaction_forces`` output gives the
force ``F_weld`` of the weld's parent on its child body. The links beyond it
(the child and every body outboard of it, the *distal links*) move under
that force, their weights and the external wrench ``F_ext``; their joint
torques and internal forces cancel in the sum. So, as iCub's own wrench
estimation does for a subtree beyond a sensor, with every wrench taken at the
contact point ``Q`` (where the external wrench is assumed to act: the task
frame's origin) and world-expressed:

``F_ext = sum_B (F_net,B - F_gravity,B) - F_weld``

Each body's Newton-Euler wrench at its origin ``Bo`` comes from its spatial
acceleration ``A`` (the plant's ``body_spatial_accelerations`` output) and
angular velocity ``w``: ``F_net = M_Bo A + [w x (I_Bo w); m w x (w x p)]``,
with ``M_Bo`` its spatial inertia about ``Bo`` and ``p`` the offset of its
centre of mass; its weight is ``F_gravity = M_Bo [0; g]``. A wrench moves from
``Bo`` to ``Q`` as ``tau_Q = tau_Bo + p_QBo x f``. For the leg the distal links
are the foot alone (and its massless sole frame), and ``Q`` is the foot's
origin; for the arm they are the upper arm, elbow, forearm, wrist and hand,
and ``Q`` is the hand's origin.

``compensation`` is ``full`` (the above), ``weight`` (gravity only, no
inertial force) or ``none`` (the bare weld force), to study the estimate.
"""

from __future__ import annotations

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import Frame, Joint

from ..common.errors import InputError

COMPENSATIONS = ("full", "weight", "none")


def _cross(a, b) -> list:
    """``a x b`` for 3-sequences of floats (``np.cross``'s overhead is far larger)."""
    a0, a1, a2 = a
    b0, b1, b2 = b
    return [a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0]


def distal_bodies(plant: MultibodyPlant, joint: Joint) -> list:
    """``joint``'s child body and every body outboard of it, in index order."""
    children = {}
    for index in plant.GetJointIndices():
        j = plant.get_joint(index)
        children.setdefault(j.parent_body().index(), []).append(j.child_body())
    found, todo = [], [joint.child_body()]
    while todo:
        body = todo.pop()
        found.append(body)
        todo.extend(children.get(body.index(), []))
    return sorted(found, key=lambda body: body.index())


class _Link:
    """One distal body's constant terms."""

    __slots__ = ("index", "mass", "p_BoBcm_B", "I_Bo_B", "M_Bo_B")

    def __init__(self, body):
        inertia = body.default_spatial_inertia()
        self.index = int(body.index())
        self.mass = inertia.get_mass()
        self.p_BoBcm_B = inertia.get_com().tolist()
        self.I_Bo_B = inertia.CalcRotationalInertia().CopyToFullMatrix3()
        self.M_Bo_B = inertia.CopyToFullMatrix6()

    def gyroscopic(self, w_B: np.ndarray) -> np.ndarray:
        """``[w x (I_Bo w); m w x (w x p_BoBcm)]``, in B, for ``w`` in B."""
        w = w_B.tolist()
        return np.array(_cross(w, (self.I_Bo_B @ w_B).tolist()) + [
            self.mass * e for e in _cross(w, _cross(w, self.p_BoBcm_B))])


class ExternalWrenchEstimate:
    """``F_ext`` at ``frame``'s origin (world orientation) from a sensor weld.

    Called with the plant's ``reaction_forces``, ``body_poses``,
    ``body_spatial_velocities`` and ``body_spatial_accelerations`` values; it
    returns ``[torque; force]`` (Drake order), N m and N.
    """

    def __init__(self, plant: MultibodyPlant, joint: Joint, frame: Frame, *,
                 compensation: str = "full"):
        if compensation not in COMPENSATIONS:
            raise InputError(f"compensation must be one of {COMPENSATIONS}, "
                             f"got {compensation!r}")
        bodies = distal_bodies(plant, joint)
        if frame.body().index() not in [b.index() for b in bodies]:
            raise InputError(f"the wrench frame {frame.name()} is not on a link "
                             f"beyond the sensor {joint.name()}")
        self._joint = int(joint.index())
        child = joint.child_body()
        self._child = int(child.index())
        # The weld's force on the child, [torque; force] in Jc about Jc's
        # origin (the reaction's coefficients), to the child's origin, in C:
        # [R, [p]x R; 0, R] with R = R_CJc, p = p_CoJc_C.
        X_CJc = joint.frame_on_child().GetFixedPoseInBodyFrame()
        R, (p0, p1, p2) = X_CJc.rotation().matrix(), X_CJc.translation()
        skew = np.array([[0.0, -p2, p1], [p2, 0.0, -p0], [-p1, p0, 0.0]])
        self._weld_to_C = np.block([[R, skew @ R], [np.zeros((3, 3)), R]])
        self._contact_body = int(frame.body().index())
        self._p_BQ_B = frame.GetFixedPoseInBodyFrame().translation()
        self._Q_offset = bool(self._p_BQ_B.any())  # else Q is the body's origin
        # Massless links (frames such as the leg's r_sole) add nothing.
        self._links = [_Link(b) for b in bodies
                       if b.default_mass() > 0 or b.index() == child.index()]
        # -[0; g], minus gravity's spatial acceleration in world, if the
        # weight is compensated.
        self._minus_G_W = np.zeros(6)
        if compensation in ("full", "weight"):
            self._minus_G_W[3:] = -plant.gravity_field().gravity_vector()
        self._inertial = compensation == "full"

    def __call__(self, reactions, poses, velocities, accelerations
                 ) -> np.ndarray:
        p_WQ = None  # computed if a link's origin is not Q
        total = np.zeros(6)
        for link in self._links:
            X_WB = poses[link.index].GetAsMatrix34()
            R_WB = X_WB[:, :3]
            # The body's acceleration less gravity's, world; both halves to B
            # at once: rows [t; f] of a (2 x 3) times R_WB are (R_BW t)^T, (R_BW f)^T.
            acceleration = self._minus_G_W
            if self._inertial:
                acceleration = acceleration + accelerations[
                    link.index].get_coeffs()
            wrench_B = link.M_Bo_B @ (acceleration.reshape(2, 3) @ R_WB).ravel()
            if link.index == self._child:
                wrench_B -= self._weld_to_C @ reactions[self._joint].get_coeffs()
            if self._inertial:
                wrench_B += link.gyroscopic(velocities[link.index].rotational()
                                            @ R_WB)
            wrench_W = (wrench_B.reshape(2, 3) @ R_WB.T).ravel()
            if link.index != self._contact_body or self._Q_offset:
                if p_WQ is None:
                    X_WQ = poses[self._contact_body].GetAsMatrix34()
                    p_WQ = X_WQ[:, 3] + X_WQ[:, :3] @ self._p_BQ_B
                wrench_W[:3] += _cross((X_WB[:, 3] - p_WQ).tolist(),
                                       wrench_W[3:].tolist())
            total += wrench_W
        return total
