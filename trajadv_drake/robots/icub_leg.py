"""The iCub right leg, its base welded to the pole: the paper's robot.

World frame ``A`` (docs/design.md): origin at the pelvis (``root_link``), x forward,
y left, z up. iCub's own ``root_link`` has x backward, so the weld to the pole
turns it by pi about z. The task frame is ``r_foot``; the F/T sensor is the
``r_foot_ft_sensor`` weld between ``r_ankle_2`` and ``r_foot``.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import DiagramBuilder

from ..world.robot import Robot, add_robot_plant
from .icub_model import Limb, committed_model

MODEL_FILE = "icub_right_leg.urdf"
JOINTS = ("r_hip_pitch", "r_hip_roll", "r_hip_yaw", "r_knee", "r_ankle_pitch",
          "r_ankle_roll")
BASE = "root_link"
FOOT = "r_foot"
FT_SENSOR_JOINT = "r_foot_ft_sensor"
HOME = (0.35, 0.1, 0.0, -0.7, -0.35, -0.1)  # rad, bent knee, foot level
X_WRoot = RigidTransform(RotationMatrix.MakeZRotation(np.pi), [0.0, 0.0, 0.0])

# What `trajadv model` keeps of icub-models' iCubGazeboV2_5.
LIMB = Limb(
    urdf=MODEL_FILE, robot="icub_right_leg", root=BASE, tip=FOOT,
    frames=("r_sole",), meshes="meshes", subset="the right leg",
    options="the out option set to models/",
    command="from trajadv_drake.robots import icub_leg, icub_model; "
            "icub_model.generate(Path('models'), icub_leg.LIMB{robot_arg})")

ROBOT = Robot(name="iCub right leg", model_file=committed_model(MODEL_FILE),
              base=BASE, frame=FOOT, home=HOME, X_WBase=X_WRoot,
              ft_joint=FT_SENSOR_JOINT)


def add_leg_plant(builder: DiagramBuilder, *, time_step: float = 0.001,
                  model_file=None, home: tuple[float, ...] = HOME
                  ) -> MultibodyPlant:
    """Adds the leg on its pole to ``builder``; see ``robot.add_robot_plant``.

    ``model_file`` replaces the committed URDF (it must have the leg's frames).
    """
    robot = ROBOT
    if model_file is not None:
        robot = dataclasses.replace(ROBOT, model_file=model_file)
    return add_robot_plant(builder, robot, time_step=time_step, home=home)


def make_leg_plant(**kwargs) -> MultibodyPlant:
    """A standalone leg plant (for analysis); see ``add_leg_plant``."""
    return add_leg_plant(DiagramBuilder(), **kwargs)
