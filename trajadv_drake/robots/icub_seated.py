"""The whole-body iCub on a seat: its plant, scene and seated posture (issue 31).

``add_standup_plant`` builds a discrete MultibodyPlant (1 ms, SAP, point
contact) with the ground, a seat of the given height and the floating iCub of
``models/icub_whole_body.urdf``. Point contact because every contact of the
robot is a sphere (``icub_whole_body.contact_spheres``) against a box or a
half-space: one exact contact point each, the cheapest problem for SAP;
hydroelastic contact would need compliant meshes for spheres and seat and
gives no better answer for these shapes.

``seated_posture`` solves Drake's InverseKinematics for a posture seated on
that seat: the pelvis upright and facing +x, the torso, arms, hip roll and
yaw and ankle roll at ``SEATED_FIXED``, both soles flat on the ground, the
thigh spheres nearest the hip resting on the seat top, the others not in it,
and the rest nearest ``SEATED_NOMINAL`` (thighs level, knees at 90 deg).
"""

from __future__ import annotations

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import (
    AddMultibodyPlant,
    MultibodyPlant,
    MultibodyPlantConfig,
)
from pydrake.solvers import Solve
from pydrake.systems.framework import DiagramBuilder

from ..common.errors import InputError
from ..world.seat import Seat, add_ground, add_seat
from . import icub_whole_body as wb
from .icub_model import committed_model

MODEL_FILE = committed_model(wb.MODEL_FILE)
KEY = "standup.seat_height"
DEFAULT_SEAT_HEIGHT = 0.20  # m; the authors' chair top is at 0.2075
TIME_STEP = 0.001  # s
# The authors' arms (their Gazebo world's initial configuration), but the
# shoulder yaw: their 1.3963 is beyond its limit 1.39626, and the posture task
# held at the stop rests the joint on it; 1.30 is 0.1 rad inside. The rest 0.
SEATED_FIXED = {"torso_pitch": 0.0, "torso_roll": 0.0, "torso_yaw": 0.0} | {
    f"{s}_{j}": v for s in "lr" for j, v in zip(
        wb.ARM + ("hip_roll", "hip_yaw", "ankle_roll"),
        (-0.6981, 0.2094, 1.30, 0.5585, 0.0, 0.0, 0.0))}
SEATED_NOMINAL = {f"{s}_{j}": v for s in "lr" for j, v in
                  (("hip_pitch", np.pi / 2), ("knee", -np.pi / 2),
                   ("ankle_pitch", 0.0))}
# The seat heights seated_posture solves, found by bisection (m): below, the
# joint limits of hips, knees and ankles; above, shanks vertical and thighs level.
REACH = (0.07, 0.223)
SEAT_MARGIN = 0.03  # m, the rear thigh spheres at least this behind the seat's front
X_WROOT_YAW = np.pi  # iCub's root_link has x backward: turned to face +x


def standup_seat(height: float = DEFAULT_SEAT_HEIGHT) -> Seat:
    """The seat of the stand-up, ``height`` m high."""
    return Seat(height=float(height))


def add_standup_plant(builder: DiagramBuilder, seat_height: float = DEFAULT_SEAT_HEIGHT,
                      *, model_file=None, time_step: float = TIME_STEP
                      ) -> MultibodyPlant:
    """Adds the plant and scene graph of the stand-up to ``builder``; the plant.

    Not finalized, so that a caller may still set actuator gains; call
    ``plant.Finalize()``. The robot's model instance is named ``icub``.
    """
    config = MultibodyPlantConfig(time_step=time_step,
                                  discrete_contact_approximation="sap",
                                  contact_model="point")
    plant, _ = AddMultibodyPlant(config, builder)
    add_ground(plant)
    add_seat(plant, standup_seat(seat_height), KEY)
    path = MODEL_FILE if model_file is None else model_file
    if not path.is_file():
        raise InputError(f"model file {path} is missing; run `trajadv model "
                         "--robot icub`")
    Parser(plant).AddModels(str(path))
    return plant


def make_standup_plant(seat_height: float = DEFAULT_SEAT_HEIGHT) -> MultibodyPlant:
    """A finalized standalone stand-up plant (for analysis)."""
    plant = add_standup_plant(DiagramBuilder(), seat_height)
    plant.Finalize()
    return plant


def _thigh_points(side: str) -> list[tuple[np.ndarray, bool]]:
    """Bottom points of one thigh's spheres in its contact frame; True: rear row."""
    rear = min(wb.THIGH_X)
    return [(np.array([x, y, 0.0]), x == rear)
            for _, frame, (x, y, _), _ in wb.contact_spheres()
            if frame == f"{side}_upper_leg_contact"]


def seated_posture(plant: MultibodyPlant, seat_height: float = DEFAULT_SEAT_HEIGHT,
                   seat: Seat | None = None, *, feet_x: float | None = None
                   ) -> np.ndarray:
    """The generalized positions q of the robot seated on the seat.

    ``plant`` is finalized and holds the robot (e.g. ``make_standup_plant``).
    ``feet_x`` (m), if given, is the most forward world x of the soles'
    contact frames: the feet drawn back under the knees, as one sits before
    rising.
    Raises InputError, one line naming ``standup.seat_height``, when the legs
    cannot reach the ground and the seat at once.
    """
    seat = seat or standup_seat(seat_height)
    ik = InverseKinematics(plant, with_joint_limits=True)
    prog, q = ik.prog(), ik.q()
    world = plant.world_frame()
    root = plant.GetBodyByName(wb.BASE)
    start = root.floating_positions_start()
    quat = RollPitchYaw(0.0, 0.0, X_WROOT_YAW).ToQuaternion().wxyz()
    prog.AddBoundingBoxConstraint(quat, quat, q[start:start + 4])
    prog.AddBoundingBoxConstraint(0.0, 0.0, q[start + 5])  # root y
    if feet_x is not None:  # the pelvis stays where it sits; the shanks tilt back
        prog.AddBoundingBoxConstraint(0.0, 0.0, q[start + 4])
    for name, value in SEATED_FIXED.items():
        index = plant.GetJointByName(name).position_start()
        prog.AddBoundingBoxConstraint(value, value, q[index])
    inf = np.inf
    for s in "lr":
        sole = plant.GetFrameByName(f"{s}_sole_contact")
        ik.AddPositionConstraint(sole, np.zeros(3), world, [-inf, -inf, 0.0],
                                 [inf if feet_x is None else feet_x, inf, 0.0])
        ik.AddOrientationConstraint(sole, RigidTransform().rotation(), world,
                                    RigidTransform().rotation(), 0.0)
        thigh = plant.GetFrameByName(f"{s}_upper_leg_contact")
        for point, rear in _thigh_points(s):
            if rear:  # resting on the seat top, in front of its back
                lower = [seat.front - seat.depth + SEAT_MARGIN, -inf, seat.height]
                upper = [seat.front - SEAT_MARGIN, inf, seat.height]
            else:  # above the seat top
                lower, upper = [-inf, -inf, seat.height], [inf, inf, inf]
            ik.AddPositionConstraint(thigh, point, world, lower, upper)
    nominal = np.zeros(plant.num_positions())
    nominal[start:start + 4] = quat
    nominal[start + 6] = seat.height + 0.3
    weights = np.zeros(plant.num_positions())
    for name, value in SEATED_NOMINAL.items():
        index = plant.GetJointByName(name).position_start()
        nominal[index], weights[index] = value, 1.0
    for name, value in SEATED_FIXED.items():
        nominal[plant.GetJointByName(name).position_start()] = value
    prog.AddQuadraticErrorCost(np.diag(weights), nominal, q)
    result = Solve(prog, nominal)
    if not result.is_success():
        raise InputError(f"{KEY} {seat.height} m: the legs cannot reach the ground "
                         f"with the thighs on the seat (reachable: {REACH[0]} to "
                         f"{REACH[1]} m)")
    return result.GetSolution(q)
