"""The whole-body iCub stands up from the seat under momentum-based control.

``build_standup`` wires, in one diagram:

    plant (icub_seated, 1 ms SAP) -> trajectory_advancement (CoMTask, no
        controller): x_d, xdot_d, xddot_d of the CoM along the plan's path
    -> com_adapter (Demultiplexers, a Multiplexer): [x_d; xdot_d; xddot_d] (9)
    -> momentum_controller (the QP every control period) -> tau -> plant actuation
    psi -> posture (the plan's postures at psi) -> momentum_controller
    plant contact results -> foot_load -> seat_off (with psi) -> contacts_active
    plant contact results -> seat_load (the thighs: what the seat carries, logged)

``runs.standup_log`` runs it, samples the run and gives its verdict.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from pydrake.systems.framework import BasicVector, DiagramBuilder, LeafSystem
from pydrake.systems.primitives import Adder, ConstantVectorSource, Demultiplexer, Multiplexer

from ..method.core.config import Config
from ..method.core.minimum_jerk import MinimumJerk, MinimumJerkProfile
from ..method.tasks.com_task import CoMTask
from ..method.trajectory_advancement import AddTrajectoryAdvancement
from ..method.whole_body.momentum_controller import MomentumController, MomentumGains
from ..robots import icub_seated, icub_standup
from ..robots import icub_whole_body as wb
from ..world.contact_load import ContactLoad
from ..world.standup_scene import add_standup_visualization
from .standup_help import AddedHelp, Help, add_help

TORQUE_LIMIT = 60.0  # N m, the authors' Gazebo saturation (Sat.torque)
# The damping of Lambda's pseudo-inverse: thighs and feet together make 24
# contact rows for 23 joints, Lambda nearly singular (the authors' pinvDamp is 1).
PINV_DAMPING = 0.1
CONTROL_PERIOD = 0.01  # s, the QP's period (the authors' Ts)
DAMPING_RATIO = 0.1  # s, postural damping over stiffness where the period allows
THIGH_BODIES = ("l_upper_leg", "r_upper_leg")  # the bodies the thigh contacts are on


class SeatOff(LeafSystem):
    """Which contacts the controller uses: the soles always, the thighs until seat-off.

    ``contacts_active`` = ``[1, 1, t, t]`` (soles, thighs), ``t = 1`` until
    the seat-off, latched (discrete state) at the first update where the
    feet's vertical load ``sum f_z`` (``foot_force``, 3 per foot) exceeds
    ``load`` N or ``psi`` passes ``psi_off``; ``seat_off_time`` is that
    update's time (-1 before).

    .. pydrake_system::

        name: seat_off
        input_ports:
        - psi
        - foot_force
        output_ports:
        - contacts_active
        - seat_off_time
    """

    def __init__(self, load: float, psi_off: float, period: float, feet: int = 2):
        super().__init__()
        self._load, self._psi_off = float(load), float(psi_off)
        self._psi = self.DeclareVectorInputPort("psi", 1)
        self._force = self.DeclareVectorInputPort("foot_force", 3 * feet)
        self._off = self.DeclareDiscreteState(BasicVector([-1.0]))
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._update)
        self.DeclareVectorOutputPort(
            "contacts_active", 4, self._calc_active,
            prerequisites_of_calc={self.xd_ticket()})
        self.DeclareStateOutputPort("seat_off_time", self._off)

    def _update(self, context, discrete_state):
        if context.get_discrete_state(self._off).GetAtIndex(0) >= 0.0:
            return
        fz = self._force.Eval(context)[2::3].sum()
        if fz > self._load or self._psi.Eval(context)[0] >= self._psi_off:
            discrete_state.get_mutable_vector(self._off).SetAtIndex(0, context.get_time())

    def _calc_active(self, context, output):
        seated = context.get_discrete_state(self._off).GetAtIndex(0) < 0.0
        output.SetFromVector([1.0, 1.0, float(seated), float(seated)])


class PsiProfile(LeafSystem):
    """A ``MinimumJerkProfile`` at the input psi: ``value = x(psi)``.

    .. pydrake_system::

        name: posture
        input_ports:
        - psi
        output_ports:
        - value
    """

    def __init__(self, profile: MinimumJerkProfile):
        super().__init__()
        self._profile = profile
        self._psi = self.DeclareVectorInputPort("psi", 1)
        self.DeclareVectorOutputPort(
            "value", profile.size,
            lambda c, o: o.SetFromVector(self._profile.evaluate(
                self._psi.Eval(c)[0])[0]))


@dataclass
class Plan:
    """The CoM path, the posture profile and the targets of one stand-up."""

    phases: icub_standup.Phases
    q_start: np.ndarray
    q_stand: np.ndarray
    com_start: np.ndarray
    com_stand: np.ndarray
    path: MinimumJerk
    posture: MinimumJerkProfile


def make_plan(plant, seat_height: float, phases: icub_standup.Phases) -> Plan:
    """The stand-up plan for ``plant`` (finalized) from the seated start."""
    q0 = icub_standup.seated_start(plant, seat_height)
    q1 = icub_standup.standing_posture(plant, q0)
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, q0)
    c0 = plant.CalcCenterOfMassPositionInWorld(ctx)
    heel = min(plant.GetFrameByName(f).CalcPoseInWorld(ctx).translation()[0]
               for f in icub_standup.SOLES) + wb.SOLE_X[0]
    plant.SetPositions(ctx, q1)
    c1 = plant.CalcCenterOfMassPositionInWorld(ctx)
    forward = c0 + icub_standup.FORWARD_COM
    transfer = forward.copy()
    transfer[0] = max(forward[0], heel + icub_standup.TRANSFER_X)
    p = phases
    path = MinimumJerk(c0, np.eye(3), [c0, forward, transfer, c1],
                       [p.balance, p.forward, p.seat_off, p.rise])
    seated = icub_standup.actuated(plant, q0)
    lean = icub_standup.with_offsets(plant, seated, icub_standup.LEAN)
    posture = MinimumJerkProfile(
        [0.0, p.balance, p.forward, p.seat_off, p.rise],
        [seated, seated, lean, lean, icub_standup.actuated(plant, q1)],
        name="standup posture")
    return Plan(phases, q0, q1, c0, c1, path, posture)


@dataclass
class Standup:
    """The built stand-up: its diagram, the parts a run reads, the plan."""

    diagram: object
    plant: object
    method: object
    controller: MomentumController
    seat_off: SeatOff
    foot_load: ContactLoad
    seat_load: ContactLoad
    plan: Plan
    help: AddedHelp | None = None


def build_standup(seat_height: float = icub_seated.DEFAULT_SEAT_HEIGHT, *,
                  phases: icub_standup.Phases | None = None,
                  gains: MomentumGains | None = None,
                  solver: str = "clarabel", pinv_damping: float = PINV_DAMPING,
                  control_period: float = CONTROL_PERIOD,
                  reflected_inertia: float = 0.0,
                  time_step: float = icub_seated.TIME_STEP,
                  config: Config | None = None, help: Help | None = None,
                  advances: bool = True, meshcat=None,
                  joint_limits=icub_standup.LIMITED_JOINTS) -> Standup:
    """The stand-up's diagram (see the module docstring).

    With ``meshcat``, the robot, the CoM, its reference and the contact
    forces are drawn there (``world.standup_scene``).

    ``reflected_inertia`` (kg m^2, every joint; ``icub_standup.
    add_reflected_inertia``): the motors' inertia, none in the model.
    ``help``: the helper at the hands (``standup_help``); none: a zero reading.
    ``Hdot*_lin += m correction_lin`` unless ``advances`` is False (psi = t).
    ``joint_limits``: the joints the controller keeps off their limits.
    """
    phases = phases or icub_standup.Phases()
    builder = DiagramBuilder()
    plant = icub_seated.add_standup_plant(builder, seat_height, time_step=time_step)
    if reflected_inertia:
        icub_standup.add_reflected_inertia(plant, reflected_inertia)
    plant.Finalize()
    plan = make_plan(plant, seat_height, phases)
    hands = [plant.GetFrameByName(n) for n in icub_standup.HANDS]
    task = CoMTask(plant, hands)
    # No config: psi_dot at most 1; the baseline holds psi = t whatever the config.
    config = dataclasses.replace(config or Config(psi_dot_upper=1.0),
                                 control_period=control_period)
    if not advances:
        config = dataclasses.replace(config, psi_dot_upper=1.0, psi_dot_lower=1.0)
    method = AddTrajectoryAdvancement(builder, plant=plant, path=plan.path, task=task,
                                      config=config, controller=None)
    added = None
    if help is None:  # no human: the hands' measured wrench is zero
        zero = builder.AddNamedSystem("hands_wrench", ConstantVectorSource(
            np.zeros(task.interaction_size)))
        builder.Connect(zero.get_output_port(), method.wrench_measured_input)
    else:
        added = add_help(builder, plant, hands, plan.path, help, config.control_period)
        builder.Connect(added.measured, method.wrench_measured_input)
    ctrl = builder.AddNamedSystem("momentum_controller", MomentumController(
        plant, icub_standup.contacts(),
        gains=gains or standup_gains(plant, plan.q_start, config.control_period),
        period=config.control_period, solver=solver, pinv_damping=pinv_damping,
        torque_limits=torque_limits(plant),
        external_frames=icub_standup.HANDS if help else (),
        joint_limits=joint_limits))
    if added is not None:  # the measured help, compensated in h and the momentum
        builder.Connect(added.measured, ctrl.GetInputPort("external_wrench"))
    # The CoM rows: x_d[4:7], xdot_d[3:6], xddot_d[3:6] plus the correction's
    # linear rows where psi advances (the paper's xddot* + alpha xdot_d^par).
    mux = builder.AddNamedSystem("com_adapter", Multiplexer([3, 3, 3]))
    for k, (port, sizes) in enumerate(((method.x_d_output, [4, 3]),
                                       (method.xdot_d_output, [3, 3]),
                                       (method.xddot_d_output, [3, 3]))):
        demux = builder.AddSystem(Demultiplexer(sizes))
        builder.Connect(port, demux.get_input_port())
        row = demux.get_output_port(1)
        if k == 2 and advances:
            split = builder.AddSystem(Demultiplexer([3, 3]))
            builder.Connect(method.correction_output, split.get_input_port())
            total = builder.AddNamedSystem("com_correction", Adder(2, 3))
            builder.Connect(row, total.get_input_port(0))
            builder.Connect(split.get_output_port(1), total.get_input_port(1))
            row = total.get_output_port()
        builder.Connect(row, mux.get_input_port(k))
    builder.Connect(mux.get_output_port(), ctrl.GetInputPort("com_reference"))
    posture = builder.AddNamedSystem("posture", PsiProfile(plan.posture))
    builder.Connect(method.psi_output, posture.get_input_port())
    builder.Connect(posture.get_output_port(), ctrl.GetInputPort("posture_reference"))
    load = builder.AddNamedSystem("foot_load", ContactLoad(plant, icub_standup.FOOT_BODIES))
    builder.Connect(plant.get_contact_results_output_port(), load.GetInputPort("contact_results"))
    # Only the thighs touch the seat: their contact force is the seat's load.
    seat_load = builder.AddNamedSystem("seat_load", ContactLoad(plant, THIGH_BODIES))
    builder.Connect(plant.get_contact_results_output_port(),
                    seat_load.GetInputPort("contact_results"))
    weight = 9.81 * plant.CalcTotalMass(plant.CreateDefaultContext())
    seat_off = builder.AddNamedSystem("seat_off", SeatOff(
        icub_standup.SEAT_OFF_LOAD * weight, phases.seat_off, config.control_period))
    builder.Connect(method.psi_output, seat_off.GetInputPort("psi"))
    builder.Connect(load.GetOutputPort("force"), seat_off.GetInputPort("foot_force"))
    builder.Connect(seat_off.GetOutputPort("contacts_active"),
                    ctrl.GetInputPort("contacts_active"))
    builder.Connect(plant.get_state_output_port(), ctrl.GetInputPort("plant_state"))
    builder.Connect(ctrl.GetOutputPort("tau"), plant.get_actuation_input_port())
    if meshcat is not None:
        add_standup_visualization(builder, plant, meshcat, mux.get_output_port())
    return Standup(builder.Build(), plant, method, ctrl, seat_off, load, seat_load, plan,
                   added)


def torque_limits(plant) -> np.ndarray:
    """The URDF's effort limits, at most ``TORQUE_LIMIT`` (the arms' are 5e4)."""
    return np.minimum([plant.get_joint_actuator(a).effort_limit()
                       for a in plant.GetJointActuatorIndices()], TORQUE_LIMIT)


def standup_gains(plant, q: np.ndarray, period: float) -> MomentumGains:
    """The CoM gains, the authors' postural stiffness and a damping the period allows.

    ``kp_posture``: ``icub_standup.POSTURE_STIFFNESS`` (N m/rad). The damping
    is ``DAMPING_RATIO kp`` but at most ``I_i / T`` with ``I_i = 1 /
    (M^-1)_ii`` the joint's inertia at ``q`` with the others free (Drake's
    mass matrix) and ``T`` the period: a damping torque held over a period
    reverses a joint's velocity once ``kd T / I > 2``, so ``I / T`` keeps a
    factor 2. It binds on the light arm and ankle joints (the shoulder yaw's
    ``I`` is 0.002 kg m^2: 0.2 N m s/rad at 10 ms, where 1 made the loop go
    unstable as the lean starts).
    """
    names = [plant.get_joint_actuator(a).joint().name()
             for a in plant.GetJointActuatorIndices()]
    kp = np.array([icub_standup.POSTURE_STIFFNESS[n] for n in names], dtype=float)
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q)
    inverse = np.diag(np.linalg.inv(plant.CalcMassMatrix(context)))
    inertia = np.array([1.0 / inverse[plant.get_joint_actuator(a).joint().velocity_start()]
                        for a in plant.GetJointActuatorIndices()])
    return MomentumGains(kp_com=50.0, kd_com=2.0 * np.sqrt(50.0), kp_posture=kp,
                         kd_posture=np.minimum(DAMPING_RATIO * kp, inertia / period))
