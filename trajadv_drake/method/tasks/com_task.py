"""A centre-of-mass task of a floating-base plant, pushed at given frames.

``CoMTask`` computes the terms of eq. equations-of-motion that the method
reads (``task.TaskTerms``) for the plant's centre of mass, with MultibodyPlant
calls only:

- ``mask`` = ``masks.POSITION``: only the linear rows are constrained;
- ``position`` = ``p_WCcm`` (``CalcCenterOfMassPositionInWorld``), ``rotation``
  = identity (a point has no orientation: the path holds it);
- ``J`` (6 x nv): rows 0-2 zero, rows 3-5 the CoM Jacobian ``J_cm``
  (``CalcJacobianCenterOfMassTranslationalVelocity``), so ``twist = J v =
  [0; v_cm]`` and ``Jdot_v = [0; Jdot_cm v]``
  (``CalcBiasCenterOfMassTranslationalAcceleration``). The angular rows are
  zero rather than the centroidal momentum over the mass: that is not the
  derivative of any pose, and the laws compare the twist with
  ``d_psi x_d`` of a path whose orientation is held;
- ``M``, ``h`` (``C v - tau_g`` and the force elements, by inverse dynamics
  at zero acceleration), ``B`` (``MakeActuationMatrix``, zero rows for the
  base), ``Delta = J M^-1 B``, ``Lambda = J M^-1 h - Jdot nu``;
- ``Omega = J M^-1 J_c^T`` with ``J_c`` the spatial-velocity Jacobians of the
  interaction frames' origins (world), stacked: 6 x 6k for k frames, the
  human's wrenches ``[torque; force]`` at those origins, world orientation.
  For the free-floating plant its linear rows are ``[0 I/m]`` per frame
  (Newton: a force anywhere accelerates the CoM by ``f / m``); the contacts
  of a seated or standing robot are not in it, as the paper's ``Omega`` has
  none either.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from pydrake.math import inv
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import Frame, JacobianWrtVariable, MultibodyForces

from ...common.errors import InputError
from .masks import POSITION
from .task import TaskTerms


class CoMTask:
    """The centre of mass of ``plant`` (a ``task.Task``), pushed at ``frames``.

    Holds only what never changes (the frames, ``B``), so one task serves
    any context of its plant. Its ``mask`` is the linear rows (a point has
    no orientation).
    """

    mask = POSITION

    def __init__(self, plant: MultibodyPlant, interaction_frames: Sequence[Frame]):
        if not isinstance(plant, MultibodyPlant) or not plant.is_finalized():
            raise InputError("CoMTask: plant must be a finalized MultibodyPlant")
        frames = tuple(interaction_frames)
        if not frames:
            raise InputError("CoMTask: interaction_frames must name at least one frame")
        for frame in frames:
            if frame.GetParentPlant() is not plant:
                raise InputError(f"CoMTask: frame '{frame.name()}' is not a frame "
                                 "of plant")
        self.plant = plant
        self.interaction_frames = frames
        self.interaction_size = 6 * len(frames)
        self.name = "centre of mass"
        self._world = plant.world_frame()
        self._nq = plant.num_positions()
        self._forces = MultibodyForces(plant)
        self._zero_vdot = np.zeros(plant.num_velocities())
        self._origin = np.zeros(3)
        self._rotation = np.eye(3)
        self._rotation.setflags(write=False)
        self._B = plant.MakeActuationMatrix()
        self._B.setflags(write=False)

    def calc(self, plant_context) -> TaskTerms:
        """The terms at the state in ``plant_context``."""
        plant, world = self.plant, self._world
        kV = JacobianWrtVariable.kV
        state = plant.GetPositionsAndVelocities(plant_context)
        nv = plant.num_velocities()
        J = np.zeros((6, nv))
        J[3:] = plant.CalcJacobianCenterOfMassTranslationalVelocity(
            plant_context, kV, world, world)
        Jdot_v = np.zeros(6)
        Jdot_v[3:] = plant.CalcBiasCenterOfMassTranslationalAcceleration(
            plant_context, kV, world, world)
        # h = C v - tau_g + damping v: inverse dynamics at zero acceleration
        # under the force elements (as frame_task.FrameTask).
        plant.CalcForceElementsContribution(plant_context, self._forces)
        h = plant.CalcInverseDynamics(plant_context, self._zero_vdot, self._forces)
        M = plant.CalcMassMatrix(plant_context)
        J_Minv = J @ inv(M)  # Drake's inverse of the SPD M
        J_c = np.vstack([plant.CalcJacobianSpatialVelocity(
            plant_context, kV, frame, self._origin, world, world)
            for frame in self.interaction_frames])
        v = state[self._nq:]
        return TaskTerms(
            q=state[:self._nq], v=v,
            position=plant.CalcCenterOfMassPositionInWorld(plant_context),
            rotation=self._rotation, twist=J @ v, J=J, Jdot_v=Jdot_v, M=M, h=h,
            B=self._B, Delta=J_Minv @ self._B, Omega=J_Minv @ J_c.T,
            Lambda=J_Minv @ h - Jdot_v)
