"""The iCub right arm, its base (the chest) welded to the world.

iCubGazeboV2_5's arm: 3 shoulder joints, the elbow, 3 wrist joints (7), from
the ``chest`` to the ``r_hand``. The chest is welded where it is when iCub
stands with its torso joints at zero, so the world frame ``A`` is the leg's
(docs/design.md): origin at the pelvis (``root_link``), x forward, y left, z
up. The task frame is ``r_hand`` (its origin, world orientation). The F/T
sensor is the ``r_arm_ft_sensor`` weld in the upper arm, between
``r_shoulder_3`` and ``r_upper_arm``: the five links beyond it, the upper
arm to the hand, are the distal links that its estimate compensates.
"""

from __future__ import annotations

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw

from ..world.robot import Robot
from .icub_leg import X_WRoot
from .icub_model import Limb, committed_model

MODEL_FILE = "icub_right_arm.urdf"
JOINTS = ("r_shoulder_pitch", "r_shoulder_roll", "r_shoulder_yaw", "r_elbow",
          "r_wrist_prosup", "r_wrist_pitch", "r_wrist_yaw")
BASE = "chest"
HAND = "r_hand"
FT_SENSOR_JOINT = "r_arm_ft_sensor"
# rad: the forearm forward, the hand in front of the belly, every joint at least
# 0.2 rad inside its limits along the pick-and-place path.
HOME = (-0.6, 0.6, 0.3, 1.3, 0.0, -0.4, -0.15)

# The origins (rpy, xyz) of the source's torso_pitch, torso_roll and
# torso_yaw joints, root_link -> torso_1 -> torso_2 -> chest: at zero
# angles they are the chest's pose in root_link.
TORSO_ORIGINS = (
    ((1.5707963267948961, 0, -1.5707963267948961), (0, 0.027046299999999992, 0)),
    ((0, 0, 0), (0.027046299809264998, 0.032, -0.05734460000000001)),
    ((0, 0, 0), (0, 0.05, 0.06284210000000001)),
)


def _X_WChest() -> RigidTransform:
    X = X_WRoot
    for rpy, xyz in TORSO_ORIGINS:
        X = X @ RigidTransform(RollPitchYaw(rpy), np.array(xyz, dtype=float))
    return X


LIMB = Limb(
    urdf=MODEL_FILE, robot="icub_right_arm", root=BASE, tip=HAND, frames=(),
    meshes="meshes_arm", subset="the right arm",
    options="the robot option set to arm and the out option set to models/",
    command="from trajadv_drake.robots import icub_arm, icub_model; "
            "icub_model.generate(Path('models'), icub_arm.LIMB{robot_arg})")

ROBOT = Robot(name="iCub right arm", model_file=committed_model(MODEL_FILE),
              base=BASE, frame=HAND, home=HOME, X_WBase=_X_WChest(),
              ft_joint=FT_SENSOR_JOINT)
