"""The generated iCub right-arm model (models/icub_right_arm.urdf) against its source.

As for the leg (test_leg_model.py), the expected values come from the source
icub-models URDF parsed here with xml.etree, independently of the generator,
and are compared with what pydrake reports for the committed model.
"""

import pathlib
import xml.etree.ElementTree as ET

import icub_models
import numpy as np
import pytest
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import MultibodyPlant

from trajadv_drake.robots import icub_arm, icub_model
from trajadv_drake.world.robot import joint_names

MODELS = pathlib.Path(__file__).resolve().parents[1] / "models"
URDF = MODELS / "icub_right_arm.urdf"
SOURCE = icub_models.get_model_file("iCubGazeboV2_5")
LINKS = ["chest", "r_shoulder_1", "r_shoulder_2", "r_shoulder_3", "r_upper_arm",
         "r_elbow_1", "r_forearm", "r_wrist_1", "r_hand"]
REVOLUTE = ["r_shoulder_pitch", "r_shoulder_roll", "r_shoulder_yaw", "r_elbow",
            "r_wrist_prosup", "r_wrist_pitch", "r_wrist_yaw"]
# Both sides parse the same decimal strings: they differ by round-off only.
RTOL = 1e-9


def _by_name(root, tag):
    return {e.get("name"): e for e in root.findall(tag)}


def _floats(text):
    return np.array([float(v) for v in text.split()])


def _rpy_matrix(rpy):
    """URDF rpy (fixed axes x, y, z) as a rotation matrix: Rz @ Ry @ Rx."""
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def _transform(origin):
    X = np.eye(4)
    X[:3, :3] = _rpy_matrix(_floats(origin.get("rpy", "0 0 0")))
    X[:3, 3] = _floats(origin.get("xyz", "0 0 0"))
    return X


@pytest.fixture(scope="module")
def source():
    return ET.parse(SOURCE).getroot()


@pytest.fixture(scope="module")
def plant():
    plant = MultibodyPlant(time_step=0.001)
    parser = Parser(plant)
    parser.SetStrictParsing()  # any parser warning becomes an error
    parser.AddModels(URDF)
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("chest"))
    plant.Finalize()
    return plant


def test_seven_actuated_joints_in_chain_order(plant):
    assert plant.num_positions() == plant.num_actuators() == 7
    assert joint_names(plant) == REVOLUTE == list(icub_arm.JOINTS)
    weld = plant.GetJointByName("r_arm_ft_sensor")
    assert weld.type_name() == "weld"
    assert (weld.parent_body().name(), weld.child_body().name()) == (
        "r_shoulder_3", "r_upper_arm")


def test_masses_inertias_and_joint_origins_are_the_sources(plant, source):
    src_links, src_joints = _by_name(source, "link"), _by_name(source, "joint")
    for name in LINKS:
        inertial = src_links[name].find("inertial")
        m = float(inertial.find("mass").get("value"))
        X = _transform(inertial.find("origin"))
        p, R = X[:3, 3], X[:3, :3]
        i = {k: float(v) for k, v in inertial.find("inertia").attrib.items()}
        I_cm = np.array([[i["ixx"], i["ixy"], i["ixz"]],
                         [i["ixy"], i["iyy"], i["iyz"]],
                         [i["ixz"], i["iyz"], i["izz"]]])
        # Parallel-axis theorem: the inertia about the body origin, in B.
        I_Bo = R @ I_cm @ R.T + m * (p @ p * np.eye(3) - np.outer(p, p))
        M = plant.GetBodyByName(name).default_spatial_inertia()
        assert M.get_mass() == m, name
        np.testing.assert_allclose(M.get_com(), p, rtol=RTOL,
                                   atol=RTOL * np.abs(p).max(), err_msg=name)
        np.testing.assert_allclose(
            M.CalcRotationalInertia().CopyToFullMatrix3(), I_Bo, rtol=RTOL,
            atol=RTOL * np.abs(I_Bo).max(), err_msg=name)
    # Each joint's frame on its parent is the source's <origin>.
    for name in REVOLUTE + ["r_arm_ft_sensor"]:
        joint = plant.GetJointByName(name)
        expected = _transform(src_joints[name].find("origin"))
        actual = joint.frame_on_parent().GetFixedPoseInBodyFrame().GetAsMatrix4()
        np.testing.assert_allclose(actual, expected, rtol=0, atol=1e-12,
                                   err_msg=name)
        limit = src_joints[name].find("limit")
        if limit is not None:
            assert joint.position_lower_limits()[0] == float(limit.get("lower"))
            assert joint.position_upper_limits()[0] == float(limit.get("upper"))


def test_chest_is_welded_where_the_standing_robot_has_it(source):
    # root_link -> torso_1 -> torso_2 -> chest, torso joints at zero, then
    # the leg's pi turn about z (root_link's x points backward).
    joints = _by_name(source, "joint")
    X = np.diag([-1.0, -1.0, 1.0, 1.0])
    for name in ("torso_pitch", "torso_roll", "torso_yaw"):
        X = X @ _transform(joints[name].find("origin"))
    np.testing.assert_allclose(icub_arm.ROBOT.X_WBase.GetAsMatrix4(), X,
                               rtol=0, atol=1e-12)
    # The hand is in front of the robot, on its right, at home.
    from pydrake.systems.framework import DiagramBuilder

    from trajadv_drake.world.robot import add_robot_plant
    arm = add_robot_plant(DiagramBuilder(), icub_arm.ROBOT)
    p = arm.GetFrameByName("r_hand").CalcPoseInWorld(
        arm.CreateDefaultContext()).translation()
    assert p[0] > 0.2 and p[1] < -0.1


def test_committed_arm_is_up_to_date_and_leaves_the_leg_alone(tmp_path):
    out = tmp_path / "models"
    out.mkdir()
    (out / "icub_right_leg.urdf").write_text("the leg")
    (out / "meshes").mkdir()
    urdf = icub_model.generate(out, icub_arm.LIMB)
    assert urdf.read_bytes() == URDF.read_bytes(), \
        "run: trajadv model --robot arm --out models/"
    fresh = sorted(p.name for p in (out / "meshes_arm").iterdir())
    assert fresh == sorted(p.name for p in (MODELS / "meshes_arm").iterdir())
    for name in fresh:
        assert ((out / "meshes_arm" / name).read_bytes()
                == (MODELS / "meshes_arm" / name).read_bytes()), name
    assert (out / "icub_right_leg.urdf").read_text() == "the leg"
    assert (out / "meshes").is_dir()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["models"]
