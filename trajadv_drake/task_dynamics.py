"""The dynamics of the task frame, computed once per plant state.

The advancement law, the classifier and the controller all need terms of the
paper's eq. normal-control-torques at the same plant state: the foot pose and
twist, ``J``, ``Jdot nu``, ``M``, ``h``, and the task-space terms
``Delta``, ``Omega`` and ``Lambda`` (``J M^-1`` applied to ``B``, ``J^T`` and
``h``: one linear solve). ``TaskDynamics`` owns one plant context,
computes every term with MultibodyPlant calls when the state changes, and
hands the same result to each system that asks in that step.

Task frame (DESIGN.md): the origin of ``r_foot`` with world orientation.
Spatial vectors are Drake's ``[angular; linear]``, world-expressed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import JacobianWrtVariable, MultibodyForces

from .plant import FOOT


# Not frozen: a frozen dataclass's __init__ sets each field through
# object.__setattr__ (~1.5 us more, once a step). Shared: do not modify.
@dataclass(slots=True)
class TaskTerms:
    """Eq. equations-of-motion terms at one state, fixed base (nu = v)."""

    q: np.ndarray
    v: np.ndarray
    position: np.ndarray  # p_WF (3)
    rotation: np.ndarray  # R_WF (3x3)
    twist: np.ndarray  # xdot = J v (6)
    J: np.ndarray  # 6 x n, at the foot origin
    Jdot_v: np.ndarray  # 6
    M: np.ndarray  # n x n
    h: np.ndarray  # C(q, v) v - tau_g(q) + joint damping (n)
    B: np.ndarray  # n x nu, the actuation matrix
    # J M^-1 [B, J_c^T, h] from one solve (J_c = J: wrenches act at the task frame):
    Delta: np.ndarray  # J M^-1 B (6 x nu)
    Omega: np.ndarray  # J M^-1 J_c^T (6 x 6)
    Lambda: np.ndarray  # J M^-1 h - Jdot nu (6)

    def wrench_acceleration(self, wrench: np.ndarray) -> np.ndarray:
        """``Omega f`` for a wrench ``f = [torque; force]`` at the task frame."""
        return self.Omega @ wrench


class TaskDynamics:
    """Computes ``TaskTerms`` from the plant's state, caching the last one."""

    def __init__(self, plant: MultibodyPlant):
        self._plant = plant
        self._context = plant.CreateDefaultContext()
        self._foot = plant.GetBodyByName(FOOT)
        self._frame = self._foot.body_frame()
        self._world = plant.world_frame()
        self._nq = plant.num_positions()
        self._forces = MultibodyForces(plant)
        self._zero = np.zeros(plant.num_velocities())
        self._B = plant.MakeActuationMatrix()
        self._origin = np.zeros(3)  # the point of the foot where J is taken
        # The right-hand sides [B, J^T, h] of the one solve, filled in place;
        # B never changes.
        nu = self._B.shape[1]
        self._rhs = np.zeros((plant.num_velocities(), nu + 6 + 1))
        self._rhs[:, :nu] = self._B
        self._key: bytes | None = None
        self._terms: TaskTerms | None = None

    @property
    def plant(self) -> MultibodyPlant:
        return self._plant

    def at(self, state: np.ndarray) -> TaskTerms:
        """The terms at plant ``state = [q; v]``, recomputed only on change."""
        key = state.tobytes()
        if key == self._key:
            return self._terms
        plant, context = self._plant, self._context
        plant.SetPositionsAndVelocities(context, state)
        # [R_WF | p_WF] in one call: cheaper than rotation() and translation().
        pose = plant.EvalBodyPoseInWorld(context, self._foot).GetAsMatrix34()
        J = plant.CalcJacobianSpatialVelocity(
            context, JacobianWrtVariable.kV, self._frame, self._origin,
            self._world, self._world)
        Jdot_v = plant.CalcBiasSpatialAcceleration(
            context, JacobianWrtVariable.kV, self._frame, self._origin,
            self._world, self._world).get_coeffs()
        # h = C v - tau_g + damping v: inverse dynamics at zero acceleration
        # under the force elements (gravity and joint damping).
        plant.CalcForceElementsContribution(context, self._forces)
        h = plant.CalcInverseDynamics(context, self._zero, self._forces)
        M = plant.CalcMassMatrix(context)
        nu, nc = self._B.shape[1], J.shape[0]
        self._rhs[:, nu:nu + nc] = J.T
        self._rhs[:, nu + nc] = h
        J_solved = J @ np.linalg.solve(M, self._rhs)
        state = state.copy()  # q and v below are views of it, kept
        v = state[self._nq:]
        self._terms = TaskTerms(
            q=state[:self._nq], v=v, position=pose[:, 3],
            rotation=pose[:, :3], twist=J @ v, J=J, Jdot_v=Jdot_v, M=M, h=h,
            B=self._B, Delta=J_solved[:, :nu], Omega=J_solved[:, nu:nu + nc],
            Lambda=J_solved[:, nu + nc] - Jdot_v)
        self._key = key
        return self._terms
