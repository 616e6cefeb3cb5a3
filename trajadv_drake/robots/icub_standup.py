"""The whole-body iCub's stand-up: its frames, contacts, phases and postures.

Everything the stand-up names of iCub lives here; ``icub_standup_world`` builds it.

The start: seated on the seat with the feet drawn back (``FEET_X``), the
pelvis where ``icub_seated.seated_posture`` puts it. The authors' Gazebo
start has the same tuck (knee -1.8176, ankle -0.2142 rad); this posture's is
about -1.90 and -0.24 at ``FEET_X`` = 0.18 m, which puts the heels 14 mm in
front of the seat's edge.

The plan (psi in seconds at ``psi_dot = 1``), the authors' four states
(``stateMachineStandup.m``) as psi intervals of a ``MinimumJerk`` path and
``MinimumJerkProfile`` postures:

1. balance seated: the CoM and posture held, ``[0, balance]``;
2. CoM forward over the heels (``FORWARD_COM``) by leaning the torso and the
   pelvis (``LEAN``: torso pitch +0.7, hips +0.25, shoulder pitch to -1.35;
   the authors' ``joints_standUpPositions(2,:)``: torso 0.44, shoulder pitch
   -1.36): the thighs and feet are all contacts, so the legs hold still;
3. weight transfer: the CoM on to ``TRANSFER_X`` in front of the heels; the
   seat is released (``SeatOff``) once the feet's measured load exceeds
   ``standup.seat_off_load`` at least ``standup.seat_off_dwell`` into the
   lean, or psi passes ``seat_off`` (the end of this phase), and unloaded
   gradually;
4. rise: CoM and posture to the standing ones (``standing_posture``) on the
   feet alone;
5. stand: held.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.multibody.inverse_kinematics import ComPositionConstraint, InverseKinematics
from pydrake.multibody.plant import MultibodyPlant
from pydrake.solvers import Solve

from ..common.errors import InputError
from ..method.whole_body.contacts import Contact
from ..world.human import peak_during
from ..world.recorded_pull import read_recording
from . import icub_seated, icub_variants
from . import icub_whole_body as wb

FEET_X = 0.18  # m, world x of the soles' contact frames when seated
# The seat heights (m) it stands up from (run at 0.17, 0.20, 0.21): at 0.15 the
# tucked knees sit 2 deg from their limit (-2.125 of -2.164 rad) and the loop
# falls at once; above 0.215 the feet do not reach the ground at FEET_X.
SEAT_RANGE = (0.17, 0.215)
HANDS = ("l_hand_dh_frame", "r_hand_dh_frame")  # the interaction frames
MAX_HELP = 300.0  # N, the most a helper's pull may be: about the robot's weight
SOLES = ("l_sole_contact", "r_sole_contact")
THIGHS = ("l_upper_leg_contact", "r_upper_leg_contact")
FOOT_BODIES = ("l_ankle_2", "r_ankle_2")  # the bodies the soles are on
# The controller's CoP rectangles: the sole's sphere polygon less 15 mm at the
# heel and toe and 10 mm at the sides (the authors' feet_size is narrower
# still); the thighs' the rows of spheres that touch the seat.
SOLE_RECT = ((wb.SOLE_X[0] + 0.015, wb.SOLE_X[1] - 0.015), (-0.035, 0.035))
THIGH_RECT = (wb.THIGH_X, wb.THIGH_Y)
MU = 1.0 / 3.0  # the controller's default friction (the authors' Gazebo); the scene has 1
# The joints the controller keeps off their limits, which the stand-up would
# otherwise run into their stops: the hips' pitch in the lean, the ankles'
# mid-rise (the stop's jolt puts a foot's load on its toe), the knees at the
# end of a fast rise (the legs straighten into the stops and it hops), the
# torso's pitch as the rise ends (iCubGenova02's runs into its forward stop
# and falls).
LIMITED_JOINTS = ("torso_pitch",) + tuple(
    f"{s}_{j}" for s in "lr" for j in ("hip_pitch", "knee", "ankle_pitch"))
# The postural stiffness (N m/rad), the authors' impedances
# (initStateMachineStandup.m, icubGazeboSim).
POSTURE_STIFFNESS = {"torso_pitch": 10, "torso_roll": 30, "torso_yaw": 20} | {
    f"{s}_{j}": v for s in "lr" for j, v in zip(wb.ARM, (10, 10, 10, 8))} | {
    f"{s}_{j}": v for s in "lr" for j, v in zip(wb.LEG, (30, 50, 30, 60, 50, 50))}


FORWARD_SHARE, TRANSFER_SHARE = 2.5 / 6.5, 1.0 / 6.5


@dataclass(frozen=True)
class Phases:
    """Psi (s) at the end of each phase; see the module docstring."""

    balance: float = 1.0
    forward: float = 3.5
    seat_off: float = 4.5
    rise: float = 7.5

    @classmethod
    def of(cls, start: float, rise_time: float, durations=()) -> Phases:
        """The phases that lean at ``start`` and stand at ``start + rise_time``.

        The forward and transfer phases take ``durations[:2]`` (the lean's,
        the transfer's and the rise's, summing to ``rise_time``) if given,
        else ``FORWARD_SHARE`` and ``TRANSFER_SHARE`` of ``rise_time``, the
        default plan's (2.5 and 1 of 6.5 s).
        """
        if durations:
            forward, transfer = durations[0], durations[1]
        else:
            forward, transfer = FORWARD_SHARE * rise_time, TRANSFER_SHARE * rise_time
        return cls(start, start + forward, start + forward + transfer, start + rise_time)

    @classmethod
    def of_section(cls, standup) -> Phases:
        """The phases of a scenario's ``standup`` section."""
        return cls.of(standup.start, standup.rise_time, standup.phases)

    def __post_init__(self):
        times = (self.balance, self.forward, self.seat_off, self.rise)
        if not (times[0] > 0.0 and all(a < b for a, b in zip(times, times[1:]))):
            raise InputError(f"standup phases must increase from > 0 s, got {times}")


# CoM offsets from the seated CoM at the end of phases 2 and 3 (m, world), and
# the joints' offsets from the seated posture at the end of phase 2 (rad).
FORWARD_COM = np.array([0.075, 0.0, -0.03])
TRANSFER_X = 0.035  # m, the CoM in front of the heels at seat-off
LEAN = {"torso_pitch": 0.7, "l_hip_pitch": 0.25, "r_hip_pitch": 0.25,
        "l_shoulder_pitch": -0.65, "r_shoulder_pitch": -0.65}
# The standing posture the rise ends in, near the authors' state 4
# (hip 0.2094, knee -0.1745, ankle -0.0349, shoulder pitch -0.35).
STANDING_NOMINAL = {f"{s}_{j}": v for s in "lr" for j, v in (
    ("hip_pitch", 0.25), ("knee", -0.35), ("ankle_pitch", -0.1),
    ("shoulder_pitch", -0.35))} | {"torso_pitch": 0.1}


GEAR_RATIO = 100.0  # the harmonic drives' (an assumption for every joint)


def add_reflected_inertia(plant: MultibodyPlant, inertia: float) -> None:
    """Gives every actuator the reflected rotor inertia ``inertia`` (kg m^2).

    The generated model has none (the CAD links alone); iCub's motors have
    some, not identified here: ``inertia`` is ``rotor_inertia
    gear_ratio^2`` with ``GEAR_RATIO``. Call before ``Finalize``.
    """
    if not inertia >= 0.0:
        raise InputError(f"standup.reflected_inertia must be >= 0 kg m^2, got {inertia!r}")
    for index in plant.GetJointActuatorIndices():
        actuator = plant.get_joint_actuator(index)
        actuator.set_default_gear_ratio(GEAR_RATIO)
        actuator.set_default_rotor_inertia(inertia / GEAR_RATIO**2)


def contacts(mu: float = MU) -> list[Contact]:
    """The controller's contacts, friction ``mu``: soles then thighs
    (``contacts_active`` order)."""
    sole = [Contact(f, *SOLE_RECT, mu=mu) for f in SOLES]
    thigh = [Contact(f, *THIGH_RECT, mu=mu) for f in THIGHS]
    return sole + thigh


def seated_start(plant: MultibodyPlant, seat_height: float) -> np.ndarray:
    """The seated q the stand-up starts from (feet drawn back to ``FEET_X``)."""
    return icub_seated.seated_posture(plant, seat_height, feet_x=FEET_X)


def actuated(plant: MultibodyPlant, q: np.ndarray) -> np.ndarray:
    """The actuated joints' positions of q, in actuator order."""
    return np.array([q[plant.get_joint_actuator(a).joint().position_start()]
                     for a in plant.GetJointActuatorIndices()])


def with_offsets(plant: MultibodyPlant, posture: np.ndarray, offsets: dict) -> np.ndarray:
    """``posture`` (actuator order) with ``offsets`` (rad, by joint name) added."""
    out = posture.copy()
    names = [plant.get_joint_actuator(a).joint().name()
             for a in plant.GetJointActuatorIndices()]
    for name, delta in offsets.items():
        out[names.index(name)] += delta
    return out


def standing_posture(plant: MultibodyPlant, q_seated: np.ndarray) -> np.ndarray:
    """The standing q on the seated feet: CoM over the soles' middle, near ``STANDING_NOMINAL``.

    Drake's InverseKinematics: the soles where they are in ``q_seated``, the
    CoM above the midpoint of their polygons' centres, the joints the seated
    posture's but ``STANDING_NOMINAL`` (a cost).
    """
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, q_seated)
    world = plant.world_frame()
    ik = InverseKinematics(plant, with_joint_limits=True)
    prog, q = ik.prog(), ik.q()
    centre = np.zeros(3)
    for name in SOLES:
        X = plant.GetFrameByName(name).CalcPoseInWorld(ctx)
        ik.AddPositionConstraint(plant.GetFrameByName(name), np.zeros(3), world,
                                 X.translation(), X.translation())
        ik.AddOrientationConstraint(plant.GetFrameByName(name), X.rotation(), world,
                                    X.rotation(), 0.0)
        centre += X @ np.array([0.5 * sum(wb.SOLE_X), 0.0, 0.0]) / len(SOLES)
    com = prog.NewContinuousVariables(3, "com")
    prog.AddConstraint(ComPositionConstraint(plant, None, world, ik.context()),
                       np.concatenate([q, com]))
    prog.AddBoundingBoxConstraint(centre[:2], centre[:2], com[:2])
    nominal = q_seated.copy()
    weights = np.zeros(plant.num_positions())
    for index in plant.GetJointActuatorIndices():
        joint = plant.get_joint_actuator(index).joint()
        nominal[joint.position_start()] = STANDING_NOMINAL.get(
            joint.name(), q_seated[joint.position_start()])
        weights[joint.position_start()] = 1.0
    base = plant.GetBodyByName(wb.BASE).floating_positions_start()
    nominal[base + 6] += 0.25  # up from the seat: the solver's start
    prog.AddQuadraticErrorCost(np.diag(weights), nominal, q)
    prog.SetInitialGuess(q, nominal)
    result = Solve(prog)
    if not result.is_success():
        raise InputError("standup: no standing posture over the seated feet")
    return result.GetSolution(q)



# scenarios/standup.yaml's settings: the default stand-up (a test keeps them equal).
DEFAULT_SCENARIO = """\
duration: 10.0
psi_dot_upper: 2.5
control_period: 0.01
model: {robot: icub}
standup: {seat_height: 0.20, start: 1.0, rise_time: 6.5, reflected_inertia: 0.0}
"""


def scenario_violation(scenario) -> str | None:
    """Why ``scenario`` cannot stand the iCub up (one line naming the field), or None.

    A pull on both hands is at most ``MAX_HELP``, alone and with the pulls
    acting with it (their peaks' sum); the rise ends before the run.
    """
    pulls = [(w.start, w.duration, w.wrench[:3]) for w in scenario.wrenches]
    for i, w in enumerate(scenario.wrenches):
        if np.linalg.norm(w.wrench[:3]) > MAX_HELP:
            return f"wrenches[{i}].wrench must pull at most {MAX_HELP:g} N, got {w.wrench!r}"
        total = peak_during(pulls, w.start, w.duration)
        if total > MAX_HELP:
            return (f"wrenches[{i}] and the pulls acting with it must pull at most "
                    f"{MAX_HELP:g} N in all (their peaks' sum), got {round(total, 1)!r}")
    if scenario.human.model == "recorded":
        try:
            read_recording(scenario.human.recording, 6 * len(HANDS))
        except InputError as e:
            return str(e)
    variant = icub_variants.variant_violation(scenario.model.variant)
    if variant:
        return variant
    s = scenario.standup
    if s.phases and not (len(s.phases) == 3
                         and math.isclose(sum(s.phases), s.rise_time, abs_tol=1e-9)):
        return (f"standup.phases must be empty, or three durations summing to "
                f"standup.rise_time ({s.rise_time:g} s), got {s.phases!r}")
    if not s.start + s.rise_time < scenario.duration:
        return (f"standup.rise_time must end before the run (duration "
                f"{scenario.duration:g} s, standup.start {s.start:g} s), got {s.rise_time!r}")
    return None
