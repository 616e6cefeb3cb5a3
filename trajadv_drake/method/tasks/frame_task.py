"""The paper's task: a frame of a welded-base plant (BACKGROUND, eq. normal-control-torques).

``FrameTask`` computes the terms of eq. equations-of-motion that the method
reads (``task.TaskTerms``) with MultibodyPlant calls: the task frame's pose
and twist, ``J``, ``Jdot nu``, ``M``, ``h``, and the task-space terms of eq.
normal-control-torques-compact, ``Delta = J M^-1 B``, ``Omega = J M^-1
J_c^T`` and ``Lambda = J M^-1 h - Jdot nu`` (``J M^-1`` once, with Drake's
Eigen inverse of the small, symmetric positive definite ``M``).

The terms are taken at the task frame's origin with world orientation (the
paper's Wrench Classification). The human's wrench is measured at the
*interaction frame*'s origin, world orientation: by default the task frame
(``J_c = J``, the paper's case); another frame gives ``J_c`` its Jacobian.
The base is welded (``nu = v``). ``mask`` picks the rows the task
constrains (``masks.POSE``, the paper's, by default; ``masks.POSITION``,
``masks.ORIENTATION`` or any 6 booleans): the terms keep all six rows.
"""

from __future__ import annotations

import numpy as np
from pydrake.math import inv
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import Frame, JacobianWrtVariable, MultibodyForces

from .masks import POSE, check_mask
from .task import TaskTerms


class FrameTask:
    """The pose of ``frame`` (a ``task.Task``), pushed at ``interaction_frame``.

    ``mask`` (6 booleans, ``[wx, wy, wz, vx, vy, vz]``): the rows it
    constrains. Holds only what never changes (the frames, ``B``), so one
    task serves any context of its plant.
    """

    interaction_size = 6

    def __init__(self, plant: MultibodyPlant, frame: Frame,
                 interaction_frame: Frame | None = None, *,
                 mask=POSE):
        self.plant = plant
        self.frame = frame
        self.interaction_frame = interaction_frame or frame
        self.name = f"frame '{frame.name()}'"
        self.mask = check_mask(mask, f"FrameTask {self.name}")
        self._world = plant.world_frame()
        self._nq = plant.num_positions()
        self._forces = MultibodyForces(plant)
        self._zero_vdot = np.zeros(plant.num_velocities())
        self._origin = np.zeros(3)
        self._B = plant.MakeActuationMatrix()
        self._B.setflags(write=False)
        # A joint per actuator, in order (iCub's limbs): Delta = J M^-1.
        self._B_is_identity = bool(np.array_equal(self._B, np.eye(*self._B.shape)))
        self._same_frame = self.interaction_frame is frame

    def calc(self, plant_context) -> TaskTerms:
        """The terms at the state in ``plant_context``."""
        plant, frame, world = self.plant, self.frame, self._world
        state = plant.GetPositionsAndVelocities(plant_context)
        pose = frame.CalcPoseInWorld(plant_context).GetAsMatrix34()
        J = plant.CalcJacobianSpatialVelocity(
            plant_context, JacobianWrtVariable.kV, frame, self._origin, world, world)
        Jdot_v = plant.CalcBiasSpatialAcceleration(
            plant_context, JacobianWrtVariable.kV, frame, self._origin, world,
            world).get_coeffs()
        # h = C v - tau_g + damping v: inverse dynamics at zero acceleration
        # under the force elements (gravity and joint damping).
        plant.CalcForceElementsContribution(plant_context, self._forces)
        h = plant.CalcInverseDynamics(plant_context, self._zero_vdot,
                                      self._forces)
        M = plant.CalcMassMatrix(plant_context)
        J_Minv = J @ inv(M)  # Drake's inverse of the small SPD M
        J_c = J if self._same_frame else plant.CalcJacobianSpatialVelocity(
            plant_context, JacobianWrtVariable.kV, self.interaction_frame,
            self._origin, world, world)
        v = state[self._nq:]
        return TaskTerms(
            q=state[:self._nq], v=v, position=pose[:, 3], rotation=pose[:, :3],
            twist=J @ v, J=J, Jdot_v=Jdot_v, M=M, h=h, B=self._B,
            Delta=J_Minv if self._B_is_identity else J_Minv @ self._B,
            Omega=J_Minv @ J_c.T,
            Lambda=J_Minv @ h - Jdot_v)
