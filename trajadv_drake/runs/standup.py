"""The whole-body iCub stands up from the seat under momentum-based control.

``build_standup`` wires, in one diagram:

    plant (icub_seated, 1 ms SAP) -> trajectory_advancement (CoMTask, no
        controller): x_d, xdot_d, xddot_d of the CoM along the plan's path
    -> com_adapter (Demultiplexers, a Multiplexer): [x_d; xdot_d; xddot_d] (9)
    -> momentum_controller (the QP every control period) -> tau -> plant actuation
    psi -> posture (the plan's postures at psi) -> momentum_controller
    plant contact results -> foot_load -> seat_off (with psi) -> contacts_active
    plant contact results -> seat_load (the thighs: what the seat carries, logged)

``simulate`` runs it from the seated start and samples every control
period what the verdict reads (``StandupLog``); ``summarize`` gives the
verdict: stood up (the CoM within ``STAND_TOL`` of the standing CoM from
some time on to the end), and if not why not (``why_not``, one line), the
seat-off time, the least CoP margin of a loaded foot, the largest foot slip.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import BasicVector, DiagramBuilder, LeafSystem
from pydrake.systems.primitives import Adder, ConstantVectorSource, Demultiplexer, Multiplexer

from ..common.errors import InputError
from ..method.com_task import CoMTask
from ..method.config import Config
from ..method.minimum_jerk import MinimumJerk, MinimumJerkProfile
from ..method.momentum_controller import MomentumController, MomentumGains
from ..method.trajectory_advancement import AddTrajectoryAdvancement
from ..robots import icub_seated, icub_standup
from ..robots import icub_whole_body as wb
from ..world.contact_load import ContactLoad
from ..world.standup_scene import add_standup_visualization
from .standup_help import AddedHelp, Help, add_help, hands_power

TORQUE_LIMIT = 60.0  # N m, the authors' Gazebo saturation (Sat.torque)
# The damping of Lambda's pseudo-inverse: thighs and feet together make 24
# contact rows for 23 joints, Lambda nearly singular (the authors' pinvDamp is 1).
PINV_DAMPING = 0.1
CONTROL_PERIOD = 0.01  # s, the QP's period (the authors' Ts)
DAMPING_RATIO = 0.1  # s, postural damping over stiffness where the period allows
STAND_TOL = 0.01  # m, the CoM from the standing CoM to count as standing
LOADED = 20.0  # N, a foot carrying more is loaded (its CoP and slip count)
FELL_DROP = 0.08  # m, a CoM this far below the seated one has fallen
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
                  advances: bool = True, meshcat=None) -> Standup:
    """The stand-up's diagram (see the module docstring).

    With ``meshcat``, the robot, the CoM, its reference and the contact
    forces are drawn there (``world.standup_scene``).

    ``reflected_inertia`` (kg m^2, every joint; ``icub_standup.
    add_reflected_inertia``): the motors' inertia, none in the model.
    ``help``: the helper at the hands (``standup_help``); none: a zero reading.
    ``Hdot*_lin += m correction_lin`` unless ``advances`` is False (psi = t).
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
        joint_limits=icub_standup.LIMITED_JOINTS))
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


@dataclass
class StandupLog:
    """Samples every control period (rows), world frame."""

    time: list = field(default_factory=list)
    com: list = field(default_factory=list)
    com_d: list = field(default_factory=list)
    psi: list = field(default_factory=list)
    psi_dot: list = field(default_factory=list)
    foot_force: list = field(default_factory=list)  # 2 x 3 per row
    seat_force: list = field(default_factory=list)  # 3 per row: on both thighs
    cop_local: list = field(default_factory=list)  # 2 x 2 per row, sole frames
    sole_xy: list = field(default_factory=list)  # 2 x 2 per row
    tau: list = field(default_factory=list)
    contact_wrenches: list = field(default_factory=list)
    qp_ms: list = field(default_factory=list)
    qp_ok: list = field(default_factory=list)
    hands_applied: list = field(default_factory=list)  # 12 per row, [tau; f] per hand
    hands_measured: list = field(default_factory=list)  # 12 per row, NaN: no reading
    human_power: list = field(default_factory=list)  # W, the human's at the hands
    seat_off_time: float = -1.0
    error: str | None = None

    def arrays(self) -> dict:
        out = {k: np.asarray(v) for k, v in vars(self).items() if isinstance(v, list)}
        out["seat_off_time"] = self.seat_off_time
        out["error"] = self.error
        return out


def simulate(standup: Standup, duration: float, *, sample: float = 0.01,
             simulator: Simulator | None = None, seed: int = 0) -> StandupLog:
    """Runs ``standup`` from the seated start for ``duration`` s; the samples."""
    if not duration > 0.0:
        raise InputError(f"standup.duration must be > 0 s, got {duration!r}")
    sim = simulator or Simulator(standup.diagram)
    context = sim.get_mutable_context()
    plant, ctrl = standup.plant, standup.controller
    pctx = plant.GetMyMutableContextFromRoot(context)
    plant.SetPositions(pctx, standup.plan.q_start)
    if (help := standup.help) is not None and help.noise is not None:
        help.noise.set_seed(help.noise.GetMyMutableContextFromRoot(context), seed)
    sim.Initialize()
    log = StandupLog()
    soles = [plant.GetFrameByName(f) for f in icub_standup.SOLES]
    hands = [plant.GetFrameByName(f) for f in icub_standup.HANDS]
    cctx = ctrl.GetMyContextFromRoot(context)
    lctx = standup.foot_load.GetMyContextFromRoot(context)
    tctx = standup.seat_load.GetMyContextFromRoot(context)
    mctx = standup.method.diagram.GetMyContextFromRoot(context)
    steps = int(round(duration / sample))
    for k in range(steps + 1):
        if k:
            try:
                sim.AdvanceTo(k * sample)
            except RuntimeError as error:  # the plant's solver on a non-finite torque
                log.error = f"t = {context.get_time():.3f} s: {error}".splitlines()[0]
                break
        log.time.append(context.get_time())
        log.com.append(plant.CalcCenterOfMassPositionInWorld(pctx))
        log.com_d.append(standup.method.x_d_output.Eval(mctx)[4:7])
        log.psi.append(standup.method.psi_output.Eval(mctx)[0])
        log.psi_dot.append(standup.method.psi_dot_output.Eval(mctx)[0])
        force = standup.foot_load.GetOutputPort("force").Eval(lctx).reshape(2, 3)
        cop = standup.foot_load.GetOutputPort("cop").Eval(lctx).reshape(2, 3)
        local, xy = [], []
        for i, sole in enumerate(soles):
            X = sole.CalcPoseInWorld(pctx)
            local.append((X.inverse() @ cop[i])[:2] if force[i, 2] > 0 else [np.nan] * 2)
            xy.append(X.translation()[:2])
        log.foot_force.append(force)
        log.seat_force.append(standup.seat_load.GetOutputPort("force").Eval(tctx)
                              .reshape(2, 3).sum(axis=0))
        log.cop_local.append(np.array(local))
        log.sole_xy.append(np.array(xy))
        log.tau.append(ctrl.GetOutputPort("tau").Eval(cctx))
        log.contact_wrenches.append(ctrl.GetOutputPort("contact_wrenches").Eval(cctx))
        info = ctrl.GetOutputPort("qp_info").Eval(cctx)
        log.qp_ok.append(info[0])
        log.qp_ms.append(info[1])
        if help is not None:
            applied = _eval(help.applied, context)
            log.hands_applied.append(applied)
            log.hands_measured.append(_eval(help.measured, context))
            log.human_power.append(hands_power(plant, pctx, hands, applied))
    sctx = standup.seat_off.GetMyContextFromRoot(context)
    log.seat_off_time = float(standup.seat_off.GetOutputPort("seat_off_time").Eval(sctx)[0])
    return log


def _eval(port, root_context) -> np.ndarray:  # a port of a subsystem
    return port.Eval(port.get_system().GetMyContextFromRoot(root_context))


def cop_margin(cop_local: np.ndarray, side: str) -> float:
    """Distance of a CoP (sole frame) inside the sole's sphere polygon (< 0 outside)."""
    (x0, x1), (y0, y1) = wb.SOLE_X, wb.sole_y(side)
    x, y = cop_local
    return float(min(x - x0, x1 - x, y - y0, y1 - y))


def _why_not(standup: Standup, log: StandupLog, err: np.ndarray, fell: bool) -> str:
    """Why a run did not stand up, as one line."""
    if log.error:
        return f"the simulation stopped ({log.error})"
    drop = standup.plan.com_start[2] - np.asarray(log.com)[:, 2].min()
    if fell:
        return f"fell: the CoM went {drop * 1e3:.0f} mm below the seated CoM"
    if log.seat_off_time < 0:
        return "the seat was never released"
    return (f"the CoM ended {err[-1] * 1e3:.0f} mm from the standing CoM "
            f"(at most {STAND_TOL * 1e3:g} mm counts as standing)")


def summarize(standup: Standup, log: StandupLog) -> dict:
    """The verdict of a run (see the module docstring)."""
    a = log.arrays()
    t, com = a["time"], a["com"]
    err = np.linalg.norm(com - standup.plan.com_stand, axis=1)
    outside = np.nonzero(err > STAND_TOL)[0]
    stood_from = (None if len(outside) and outside[-1] == len(t) - 1
                  else (t[outside[-1] + 1] if len(outside) else t[0]))
    loaded = a["foot_force"][:, :, 2] > LOADED
    margins = [cop_margin(a["cop_local"][k, i], side)
               for k in range(len(t)) for i, side in enumerate("lr") if loaded[k, i]]
    slip = np.linalg.norm(a["sole_xy"] - a["sole_xy"][0], axis=2)
    slip = np.where(loaded, slip, 0.0)
    legs = [i for i, a_ in enumerate(standup.plant.GetJointActuatorIndices())
            if standup.plant.get_joint_actuator(a_).joint().name()[2:] in wb.LEG]
    if log.error:
        stood_from = None
    weight = 9.81 * standup.plant.CalcTotalMass(standup.plant.CreateDefaultContext())
    fell = bool(com[:, 2].min() < standup.plan.com_start[2] - FELL_DROP)
    off = np.nonzero(t >= log.seat_off_time)[0] if log.seat_off_time >= 0 else []
    feet_share = (float(a["foot_force"][off[0] - 1, :, 2].sum() / weight)
                  if len(off) and off[0] > 0 else None)
    return {
        "stood_up": stood_from is not None,
        "fell": fell,
        "why_not": None if stood_from is not None else _why_not(standup, log, err, fell),
        "time_to_stand_s": None if stood_from is None else float(stood_from),
        "seat_off_s": None if log.seat_off_time < 0 else log.seat_off_time,
        # The weight's share on the feet at the last sample before the seat-off.
        "feet_load_at_seat_off": feet_share,
        "min_cop_margin_m": float(min(margins)) if margins else None,
        "max_foot_slip_m": float(slip.max()),
        "final_com_error_m": float(err[-1]),
        "leg_torque_rms_nm": float(np.sqrt(np.mean(a["tau"][:, legs] ** 2))),
        "qp_failures": int(np.sum(a["qp_ok"] < 0.5)),
        # The human's work at the hands (trapezoids over the samples).
        "human_work_j": (float(np.sum(0.5 * (a["human_power"][1:] + a["human_power"][:-1])
                                      * np.diff(t))) if len(a["human_power"]) else 0.0),
        "error": log.error,
    }
