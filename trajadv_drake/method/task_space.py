"""The task frame's dynamics terms, as a Drake system (BACKGROUND, eq. normal-control-torques).

The advancement law, the classifier and the controller all need terms of the
paper's eq. equations-of-motion at the same plant state: the task frame's pose
and twist, ``J``, ``Jdot nu``, ``M``, ``h``, and the task-space terms of eq.
normal-control-torques-compact, ``Delta = J M^-1 B``, ``Omega = J M^-1 J_c^T``
and ``Lambda = J M^-1 h - Jdot nu`` (``J M^-1`` once, with Drake's Eigen
inverse of the small, symmetric positive definite ``M``). ``TaskSpace``
computes them with MultibodyPlant calls on its own plant context, kept in a
Drake cache entry (as Drake's ``InverseDynamics`` does), and gives them on
one output port, cached by Drake: every system that reads it in one control
step gets the same value.

The task frame is any frame of the plant; the terms are taken at its origin,
with world orientation (the paper's Wrench Classification). The wrench acts
at that frame, so ``J_c = J``. The base is welded (``nu = v``). Spatial
vectors are Drake's ``[angular; linear]``, world-expressed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import inv
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import Frame, JacobianWrtVariable, MultibodyForces
from pydrake.systems.framework import LeafSystem, ValueProducer


# Not frozen: a frozen dataclass's __init__ sets each field through
# object.__setattr__, which is slower, and this is made every control step.
@dataclass(slots=True)
class TaskTerms:
    """Eq. equations-of-motion terms at one plant state. Shared: do not modify."""

    q: np.ndarray  # nq
    v: np.ndarray  # nv
    position: np.ndarray  # p_WF (3)
    rotation: np.ndarray  # R_WF (3x3)
    twist: np.ndarray  # xdot = J v (6)
    J: np.ndarray  # 6 x nv, at the frame origin
    Jdot_v: np.ndarray  # 6
    M: np.ndarray  # nv x nv
    h: np.ndarray  # C(q, v) v - tau_g(q) + joint damping v (nv)
    B: np.ndarray  # nv x nu, the actuation matrix
    Delta: np.ndarray  # J M^-1 B (6 x nu)
    Omega: np.ndarray  # J M^-1 J_c^T (6 x 6)
    Lambda: np.ndarray  # J M^-1 h - Jdot nu (6)


class TaskTermsCalculator:
    """``TaskTerms`` of one plant and frame, from a plant context.

    Holds only what never changes (the frame, ``B``), so one calculator
    serves any context.
    """

    def __init__(self, plant: MultibodyPlant, frame: Frame):
        self._plant = plant
        self._frame = frame
        self._world = plant.world_frame()
        self._nq = plant.num_positions()
        self._forces = MultibodyForces(plant)
        self._zero_vdot = np.zeros(plant.num_velocities())
        self._origin = np.zeros(3)
        self._B = plant.MakeActuationMatrix()
        self._B.setflags(write=False)
        # A joint per actuator, in order (iCub's limbs): Delta = J M^-1.
        self._B_is_identity = bool(np.array_equal(self._B, np.eye(*self._B.shape)))

    def calc(self, plant_context) -> TaskTerms:
        """The terms at the state in ``plant_context``."""
        plant, frame, world = self._plant, self._frame, self._world
        state = plant.GetPositionsAndVelocities(plant_context)
        pose = frame.CalcPoseInWorld(plant_context).GetAsMatrix34()
        J = plant.CalcJacobianSpatialVelocity(
            plant_context, JacobianWrtVariable.kV, frame, self._origin, world,
            world)
        Jdot_v = plant.CalcBiasSpatialAcceleration(
            plant_context, JacobianWrtVariable.kV, frame, self._origin, world,
            world).get_coeffs()
        # h = C v - tau_g + damping v: inverse dynamics at zero acceleration
        # under the force elements (gravity and joint damping).
        plant.CalcForceElementsContribution(plant_context, self._forces)
        h = plant.CalcInverseDynamics(plant_context, self._zero_vdot,
                                      self._forces)
        M = plant.CalcMassMatrix(plant_context)
        # Drake's inverse: on a 6 x 6 it is ~4x faster than np.linalg.solve.
        J_Minv = J @ inv(M)
        v = state[self._nq:]
        return TaskTerms(
            q=state[:self._nq], v=v, position=pose[:, 3], rotation=pose[:, :3],
            twist=J @ v, J=J, Jdot_v=Jdot_v, M=M, h=h, B=self._B,
            Delta=J_Minv if self._B_is_identity else J_Minv @ self._B,
            Omega=J_Minv @ J.T,
            Lambda=J_Minv @ h - Jdot_v)


class TaskSpace(LeafSystem):
    """The task frame's terms at the plant's current state.

    ``task_terms`` is a ``TaskTerms`` value; ``twist`` is its ``xdot = J v``
    (``[angular; linear]``, 6). Both read only ``plant_state``
    (``[q; v]``, the plant's state output).

    .. pydrake_system::

        name: task_space
        input_ports:
        - plant_state
        output_ports:
        - task_terms
        - twist
    """

    def __init__(self, plant: MultibodyPlant, frame: Frame):
        super().__init__()
        self._plant = plant
        self._calculator = TaskTermsCalculator(plant, frame)
        self._state = self.DeclareVectorInputPort(
            "plant_state", plant.num_multibody_states())
        state_ticket = {self._state.ticket()}
        # The plant context for the dynamics calls, per Context (Drake's
        # InverseDynamics keeps one the same way).
        self._plant_context = self.DeclareCacheEntry(
            "plant_context", ValueProducer(
                allocate=AbstractValue.Make(plant.CreateDefaultContext()).Clone,
                calc=self._set_plant_state),
            prerequisites_of_calc=state_ticket)
        self._terms = self.DeclareAbstractOutputPort(
            "task_terms", lambda: AbstractValue.Make(None), self._calc_terms,
            prerequisites_of_calc=state_ticket)
        self.DeclareVectorOutputPort("twist", 6, self._calc_twist,
                                     prerequisites_of_calc=state_ticket)

    @property
    def calculator(self) -> TaskTermsCalculator:
        return self._calculator

    def _set_plant_state(self, context, value):
        self._plant.SetPositionsAndVelocities(value.get_mutable_value(),
                                              self._state.Eval(context))

    def _calc_terms(self, context, value):
        value.set_value(self._calculator.calc(self._plant_context.Eval(context)))

    def _calc_twist(self, context, output):
        output.SetFromVector(self._terms.Eval(context).twist)
