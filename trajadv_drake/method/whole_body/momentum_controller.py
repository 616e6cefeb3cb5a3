"""The momentum-based whole-body torque controller (Nava et al. IROS 2016).

The authors' standup controller (``balancingControllerStandup.m`` of
Yeshasvitvs/whole-body-controllers, branch ``andy_standup``) and balancing
controller (``momentumBasedController.m`` of robotology/whole-body-controllers)
in Drake terms, for any floating-base plant with 6 unactuated velocities:

* the desired rate of centroidal momentum about the CoM, Drake order
  ``[angular; linear]``: ``Hdot*_lin = m (xddot_d - K_P (x - x_d) - K_D
  (xdot - xdot_d))``, ``Hdot*_ang = -K_D,ang H_ang - K_I,ang int H_ang``
  (their ``HDotDes``/``LDot_star``);
* the momentum equation ``Hdot = A f + W_g``, ``A_i = [I skew(p_i - x); 0 I]``
  for a wrench ``[tau_i; f_i]`` at contact point ``p_i`` (their ``A``);
* the torques as an affine map of the wrenches, from ``M vdot + h = B tau +
  J_c^T f`` and the rigid contacts ``J_c vdot + Jdot_c v = 0`` (eqs. 6-7 of
  ``momentumBasedController.m``, after Nava et al. 2016; their ``Sigma`` and
  ``tauModel``)::

      Lambda = J_c M^-1 B,  N = I - Lambda^+ Lambda,  Mbar = M_s - M_sb M_b^-1 M_bs
      tau = Lambda^+ (J_c M^-1 (h - J_c^T f) - Jdot_c v) + N tau_0
      tau_0 = h_s - M_sb M_b^-1 h_b - (J_s^T - M_sb M_b^-1 J_b^T) f + u_0

  (``b`` the 6 base velocities, ``s`` the actuated ones), with the postural
  task ``u_0 = -K_P,post (q_s - q_s,ref) - K_D,post qdot_s`` in the null space
  of ``Lambda`` (the authors' ``tau_0``; their gain map ``impedances *
  pinv(N Mbar) * N Mbar`` is this joint stiffness projected, so the stiffness
  is applied directly and the projection is ``N``);
* the QP of :class:`~.momentum_qp.MomentumQP` over the wrenches (momentum
  task, then the torques' norm, the authors' cost; friction cones, CoP
  rectangles, unilateral normals, torque limits).

Every dynamics term is a MultibodyPlant call: the mass matrix, bias term,
gravity forces and joint damping (in ``h``), the total mass, CoM and spatial
momentum about it (the CoM velocity is its linear part over ``m``), and the
contact frames' poses, Jacobians and bias accelerations.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import LeafSystem, ValueProducer

from ...common.errors import InputError
from ..core.config import MethodSettings
from ..tasks.task import TaskTerms
from .contacts import Contact
from .momentum_dynamics import MomentumDynamics, MomentumTerms
from .momentum_qp import MomentumQP

# Its period is the method's control period (the authors' Config.Ts).
PERIOD = MethodSettings().control_period


def _vector(value, size: int, name: str) -> np.ndarray:
    """``value`` as ``size`` finite floats (a scalar broadcasts)."""
    try:
        out = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        out = None
    if out is None or out.ndim > 1 or (out.ndim == 1 and out.size != size) \
            or not np.all(np.isfinite(out)):
        raise InputError(f"{name} must be a finite scalar or {size} values, got {value!r}")
    return np.broadcast_to(out, (size,)).copy()


@dataclass(frozen=True)
class MomentumGains:
    """Gains; scalars broadcast. Defaults: critically damped CoM, the authors' angular gains."""

    kp_com: object = 50.0  # 1/s^2 (the authors: 50-280, KD_COM = 2 sqrt(KP)/10)
    kd_com: object = 2.0 * np.sqrt(50.0)  # 1/s
    kd_angular: object = 2.0  # 1/s on H_ang (the authors' KD_AngularMomentum)
    ki_angular: object = 1.0  # 1/s^2 on int H_ang (the authors' KP_AngularMomentum)
    kp_posture: object = 20.0  # Nm/rad per actuated joint (the authors' impedances: 10-60)
    kd_posture: object = 2.0  # Nm s/rad (the authors: 0, with Gazebo's joint damping)


def desired_momentum_rate(terms: MomentumTerms, gains: MomentumGains, com_reference,
                          angular_integral) -> np.ndarray:
    """``Hdot*``, ``[angular; linear]`` about the CoM.

    The ``LDot_star`` of ``momentumBasedController.m``, ``HDotDes`` of
    ``balancingControllerStandup.m``.
    """
    x_d, xdot_d, xddot_d = com_reference[:3], com_reference[3:6], com_reference[6:9]
    lin = terms.mass * (xddot_d - np.asarray(gains.kp_com) * (terms.com - x_d)
                        - np.asarray(gains.kd_com) * (terms.com_velocity - xdot_d))
    ang = (-np.asarray(gains.kd_angular) * terms.momentum[:3]
           - np.asarray(gains.ki_angular) * angular_integral)
    return np.concatenate([ang, lin])


class MomentumController(LeafSystem):
    """Joint torques from the momentum-based QP, a periodic discrete update.

    Inputs: ``plant_state`` ``[q; v]``; with ``task_terms=True``,
    ``task_terms`` (the method's ``TaskTerms`` of a CoM task: ``M``, ``h``
    and the CoM are read from them); ``com_reference`` ``[x_d; xdot_d;
    xddot_d]`` (9, world); ``contacts_active`` (one weight per contact, in
    the order of ``contacts``: 1 active, 0 inactive, between a contact being
    released: active, its rigid-contact rows weighted so in ``Lambda``); ``posture_reference`` (the
    actuated joints' positions, actuator order); with ``force_limits=True``,
    ``contact_force_limits`` (N per contact, the most normal force it may
    carry, ``inf``: no bound). Outputs (all held in the
    discrete state, so no direct feedthrough and no algebraic loop with the
    plant): ``tau`` (nu); ``contact_wrenches`` (6 per contact, ``[tau; f]`` in
    the world at the contact frame's origin); ``momentum_rate`` (``A f + W_g``,
    what the wrenches make) and ``momentum_rate_desired`` (``Hdot*``), both
    ``[angular; linear]`` about the CoM; ``qp_info`` ``[success,
    solve_time_ms, torque_limits_relaxed]`` and ``qp_status`` the same
    without the time (the same in every run of a scenario). With ``external_frames``,
    ``external_wrench`` (6 per frame, ``[tau; f]``, world; NaN: no reading)
    is the measured wrench known to act there.

    Why a periodic discrete update holding ``tau`` (not a ZeroOrderHold after
    a feedthrough system): the QP runs once per 10 ms period (the authors'
    ``Ts``) whatever the plant's step, the wrenches, momentum rates and QP
    status shown are those of the torques applied, and the output depends on
    the state only, so the diagram has no algebraic loop. The update at
    ``t_k`` is simultaneous with the plant's step there, which sees it on its
    next step (one plant step of computation delay); an initialization update
    gives the initial state's torques for the plant's first step.

    ``joint_limits`` names the joints the QP keeps off their limits: their
    accelerations (affine in the wrenches, ``MomentumDynamics.calc``) are
    bounded by those that, held over ``limit_horizon`` s, bring the joint to
    ``limit_margin`` rad inside a limit, ``vdot <= 2 (q_max - margin - q - v
    T) / T^2`` and the same from below (an elastic row of the QP,
    ``MomentumQP``). The plant's joint limits are hard stops: a rise that
    runs an ankle into its stop jolts the foot on to its toe.

    The postural task is the authors' ``tau_0`` in the null space of
    ``Lambda``: it then cannot move the contacts or trade against the
    momentum task, and the QP keeps 6 variables per contact (and a slack
    per kept joint). With ``posture_weight`` > 0 it is also a cost of the QP
    (``MomentumQP``, on the joints' accelerations as torques on
    ``posture_inertia``), which reaches the joints the null space leaves
    none of: weighted by the least contact activity, in full while every
    contact is rigid (a seated iCub's thighs and feet leave the null space
    no torso direction) and fading with a released contact's weight, where
    the null space reaches them again. In full on the feet alone it trades
    the momentum task for the posture on a fast rise (a helped 3.7 s rise
    falls). The cost minimizes
    the torques' norm after the momentum error, the authors' choice
    (``momentumBasedController.m``, the two-feet QP). The QP object is
    shared by the system's contexts; it holds no state between steps but its
    warm start.

    .. pydrake_system::

        name: momentum_controller
        input_ports:
        - plant_state
        - task_terms
        - com_reference
        - contacts_active
        - posture_reference
        - contact_force_limits
        - external_wrench
        output_ports:
        - tau
        - contact_wrenches
        - momentum_rate
        - momentum_rate_desired
        - qp_info
        - qp_status
    """

    def __init__(self, plant: MultibodyPlant, contacts: Sequence[Contact], *,
                 gains: MomentumGains = MomentumGains(), period: float = PERIOD,
                 torque_limits=None, solver: str = "clarabel",
                 momentum_weight: float = 1.0, torque_weight: float = 1e-3,
                 wrench_regularization: float = 1e-6, pinv_damping: float = 1e-3,
                 external_frames: Sequence[str] = (), joint_limits: Sequence[str] = (),
                 limit_margin: float = 0.05, limit_horizon: float = 0.05,
                 task_terms: bool = False, force_limits: bool = False,
                 posture_weight: float = 0.0, posture_inertia=None):
        super().__init__()
        if not isinstance(gains, MomentumGains):
            raise InputError(f"gains must be a MomentumGains, got {type(gains).__name__}")
        if not (np.isfinite(period) and period > 0.0):
            raise InputError(f"period must be a positive number of seconds, got {period!r}")
        self._dyn = MomentumDynamics(plant, contacts, pinv_damping)
        nu = plant.num_actuated_dofs()
        if torque_limits is None:
            torque_limits = [plant.get_joint_actuator(a).effort_limit()
                             for a in plant.GetJointActuatorIndices()]
        self._tau_max = _vector(torque_limits, nu, "torque_limits")
        if np.any(self._tau_max <= 0.0):
            raise InputError("torque_limits must be positive")
        self._gains = MomentumGains(
            *(_vector(getattr(gains, k), size, f"gains.{k}") for k, size in (
                ("kp_com", 3), ("kd_com", 3), ("kd_angular", 3), ("ki_angular", 3),
                ("kp_posture", nu), ("kd_posture", nu))))
        self._keep_off_limits(plant, joint_limits, limit_margin, limit_horizon)
        self._qp = MomentumQP(contacts, nu, solver=solver, momentum_weight=momentum_weight,
                              torque_weight=torque_weight,
                              wrench_regularization=wrench_regularization,
                              joint_limits=len(self._kept), posture_weight=posture_weight)
        self._inertia = (None if posture_inertia is None
                         else _vector(posture_inertia, nu, "posture_inertia"))
        if posture_weight > 0.0 and self._inertia is None:
            raise InputError("posture_weight needs posture_inertia (kg m^2 per joint)")
        self._period = float(period)
        self._declare_ports(plant, external_frames, task_terms, force_limits)
        self.DeclarePeriodicDiscreteUpdateEvent(period_sec=self._period, offset_sec=0.0,
                                                update=self._update)
        # The torques of the initial state, for the plant's first step (the
        # periodic update at t = 0 is simultaneous with it, so seen one step on).
        self.DeclareInitializationDiscreteUpdateEvent(
            update=lambda context, state: self._update(context, state, integrate=False))

    def _keep_off_limits(self, plant, joint_limits, limit_margin, limit_horizon) -> None:
        """The kept joints (actuator order) and their limits less the margin."""
        names = [j.name() for j in self._dyn.joints]
        unknown = [j for j in joint_limits if j not in names]
        if unknown:
            raise InputError(f"joint_limits: no actuated joint named {unknown[0]!r}")
        if not (np.isfinite(limit_margin) and limit_margin >= 0.0):
            raise InputError(f"limit_margin must be >= 0 rad, got {limit_margin!r}")
        if not (np.isfinite(limit_horizon) and limit_horizon > 0.0):
            raise InputError(f"limit_horizon must be > 0 s, got {limit_horizon!r}")
        for j in joint_limits:
            joint = plant.GetJointByName(j)
            span = joint.position_upper_limits()[0] - joint.position_lower_limits()[0]
            if not 2.0 * limit_margin < span:
                raise InputError(f"limit_margin {limit_margin!r} rad leaves nothing of "
                                 f"{j!r}'s range ({span:.3g} rad)")
        self._kept = [names.index(j) for j in joint_limits]
        # Their positions' and velocities' indices in q and v.
        self._kept_q = self._dyn.act_q[self._kept]
        self._kept_v = self._dyn.act_v[self._kept]
        joints = [self._dyn.joints[i] for i in self._kept]
        self._q_limits = (
            np.array([j.position_lower_limits()[0] for j in joints]) + limit_margin,
            np.array([j.position_upper_limits()[0] for j in joints]) - limit_margin)
        self._horizon = float(limit_horizon)
        self.limit_margin = float(limit_margin)  # rad, inside each kept joint's limits

    def _declare_ports(self, plant, external_frames, task_terms: bool,
                       force_limits: bool) -> None:
        nu, n = plant.num_actuated_dofs(), len(self._dyn.contacts)
        self._state = self.DeclareVectorInputPort("plant_state", plant.num_multibody_states())
        # The method's task terms of a CoM task (M, h, the CoM), read instead of computed.
        self._terms = (self.DeclareAbstractInputPort(
            "task_terms", AbstractValue.Make(TaskTerms())) if task_terms else None)
        self._com_ref = self.DeclareVectorInputPort("com_reference", 9)
        self._active = self.DeclareVectorInputPort("contacts_active", n)
        self._posture = self.DeclareVectorInputPort("posture_reference", nu)
        self._limits = (self.DeclareVectorInputPort("contact_force_limits", n)
                        if force_limits else None)
        # A measured external wrench (6 per frame; NaN: no reading, taken as 0).
        self._external_frames = [plant.GetFrameByName(f) for f in external_frames]
        self._external = (self.DeclareVectorInputPort(
            "external_wrench", 6 * len(external_frames)) if external_frames else None)
        # The plant context for the dynamics calls, one per Context.
        self._plant_context = self.DeclareCacheEntry(
            "plant_context", ValueProducer(
                allocate=AbstractValue.Make(plant.CreateDefaultContext()).Clone,
                calc=self._set_plant_state),
            prerequisites_of_calc={self._state.ticket()})
        sizes = {"tau": nu, "contact_wrenches": 6 * n, "momentum_rate": 6,
                 "momentum_rate_desired": 6, "qp_info": 3}
        self._groups = {}
        for name, size in sizes.items():
            self._groups[name] = self.DeclareDiscreteState(num_state_variables=size)
            self.DeclareStateOutputPort(name=name, state_index=self._groups[name])
        self._integral = self.DeclareDiscreteState(num_state_variables=3)  # int H_ang dt
        # The QP's status without its wall-clock time: what a log may hold and
        # stay the same from run to run.
        self.DeclareVectorOutputPort(
            "qp_status", 2, lambda context, output: output.SetFromVector(
                context.get_discrete_state(self._groups["qp_info"]).get_value()[[0, 2]]),
            prerequisites_of_calc={self.xd_ticket()})

    @property
    def torque_limits(self) -> np.ndarray:
        """The joints' torque limits (N m, actuator order)."""
        return self._tau_max.copy()

    @property
    def qp(self) -> MomentumQP:
        return self._qp

    @property
    def dynamics(self) -> MomentumDynamics:
        return self._dyn

    def _set_plant_state(self, context, value):
        self._dyn.plant.SetPositionsAndVelocities(value.get_mutable_value(),
                                                  self._state.Eval(context))

    def compute(self, plant_context, com_reference, active, posture, integral,
                external=None, task_terms: TaskTerms | None = None, force_limits=None):
        """One step: ``(tau, QPSolution, terms, Hdot*)`` at ``plant_context``."""
        dyn, gains = self._dyn, self._gains
        q, v = dyn.plant.GetPositions(plant_context), dyn.plant.GetVelocities(plant_context)
        u0 = (-gains.kp_posture * (q[dyn.act_q] - posture) - gains.kd_posture * v[dyn.act_v])
        pairs = ()
        if external is not None:
            if not np.isfinite(external).all():
                external = np.nan_to_num(external, nan=0.0)
            pairs = [(f, external[6 * i:6 * i + 6]) for i, f in enumerate(self._external_frames)]
        posture_cost = self._qp.posture_weight > 0.0
        terms = dyn.calc(plant_context, active, u0, pairs,
                         accelerations=bool(self._kept) or posture_cost, task_terms=task_terms)
        target = desired_momentum_rate(terms, gains, com_reference, integral)
        accelerations = None
        if self._kept:
            k, T = self._kept, self._horizon
            qk, vk = q[self._kept_q], v[self._kept_v]
            low, high = ((2.0 / T**2) * (limit - qk - vk * T) for limit in self._q_limits)
            accelerations = (terms.vdot_map[k], terms.vdot_offset[k], low, high)
        self._qp.update(terms.A, target - terms.gravity_wrench, terms.Sigma, terms.tau_model,
                        terms.rotations, active, -self._tau_max, self._tau_max,
                        accelerations, force_limits,
                        (terms.vdot_map, terms.vdot_offset, u0, self._inertia,
                         float(np.min(active))) if posture_cost else None)
        solution = self._qp.solve()
        tau = np.clip(terms.tau_model + terms.Sigma @ solution.wrenches,
                      -self._tau_max, self._tau_max)
        return tau, solution, terms, target

    def _update(self, context, discrete_state, integrate=True):
        active = np.clip(self._active.Eval(context), 0.0, 1.0)
        integral = context.get_discrete_state(self._integral).get_value()
        tau, sol, terms, target = self.compute(
            self._plant_context.Eval(context), self._com_ref.Eval(context), active,
            self._posture.Eval(context), integral,
            None if self._external is None else self._external.Eval(context),
            None if self._terms is None else self._terms.Eval(context),
            None if self._limits is None else self._limits.Eval(context))
        g = self._groups
        discrete_state.set_value(g["tau"], tau)
        discrete_state.set_value(g["contact_wrenches"], sol.wrenches)
        discrete_state.set_value(g["momentum_rate"],
                                 terms.A @ sol.wrenches + terms.gravity_wrench)
        discrete_state.set_value(g["momentum_rate_desired"], target)
        discrete_state.set_value(g["qp_info"], [float(sol.success), 1e3 * sol.solve_time_s,
                                                float(sol.torque_limits_relaxed)])
        if integrate:  # int H_ang dt, the angular task's integral term
            discrete_state.set_value(self._integral,
                                     integral + self._period * terms.momentum[:3])
