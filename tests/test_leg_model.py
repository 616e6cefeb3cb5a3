"""Tests of the generated iCub right-leg model (models/) and its generator.

The expected values come from the *source* icub-models URDF, parsed here
with xml.etree independently of trajadv_drake.robots.icub_model, and are compared
with what pydrake reports for the committed models/icub_right_leg.urdf.
"""

import pathlib
import xml.etree.ElementTree as ET

import icub_models
import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import BodyIndex

from trajadv_drake.robots import icub_leg, icub_model

MODELS = pathlib.Path(__file__).resolve().parents[1] / "models"
URDF = MODELS / "icub_right_leg.urdf"
SOURCE = icub_models.get_model_file("iCubGazeboV2_5")

LINKS = [
    "root_link", "r_hip_1", "r_hip_2", "r_hip_3", "r_upper_leg",
    "r_lower_leg", "r_ankle_1", "r_ankle_2", "r_foot", "r_sole",
]
REVOLUTE = [
    "r_hip_pitch", "r_hip_roll", "r_hip_yaw",
    "r_knee", "r_ankle_pitch", "r_ankle_roll",
]
JOINTS = [  # every joint of the generated URDF, in chain order
    "r_hip_pitch", "r_hip_roll", "r_leg_ft_sensor", "r_hip_yaw", "r_knee",
    "r_ankle_pitch", "r_ankle_roll", "r_foot_ft_sensor", "r_sole_fixed_joint",
]

# Both sides are computed in double precision from the very same decimal
# strings, so they differ only by round-off of a few ulps (~1e-16 relative);
# 1e-9 is far above that yet catches any altered digit, axis or rotation.
RTOL = 1e-9


def _by_name(root, tag):
    return {e.get("name"): e for e in root.findall(tag)}


@pytest.fixture(scope="module")
def source():
    return ET.parse(SOURCE).getroot()


@pytest.fixture(scope="module")
def generated():
    return ET.parse(URDF).getroot()


@pytest.fixture(scope="module")
def plant():
    plant = MultibodyPlant(time_step=0.001)
    parser = Parser(plant)
    parser.SetStrictParsing()  # any parser warning becomes an error
    (model,) = parser.AddModels(URDF)
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("root_link", model))
    plant.Finalize()
    return plant


def _rpy_matrix(rpy):
    """URDF rpy (fixed axes x, y, z) as a rotation matrix: Rz @ Ry @ Rx."""
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def _floats(text):
    return np.array([float(v) for v in text.split()])


def test_plant_loads_without_warnings_and_welds(plant):
    assert plant.is_finalized()
    assert plant.num_positions() == plant.num_velocities() == 6
    assert plant.num_actuators() == 6
    welded = {b.name() for b in plant.GetBodiesWeldedTo(plant.world_body())}
    assert welded == {"world", "root_link"}


def test_joint_and_actuator_order(plant, source):
    joints = [plant.get_joint(i) for i in plant.GetJointIndices()]
    assert [j.name() for j in joints if j.type_name() == "revolute"] == REVOLUTE
    src_joints = _by_name(source, "joint")
    actuators = [plant.get_joint_actuator(i) for i in plant.GetJointActuatorIndices()]
    assert [a.name() for a in actuators] == [f"{j}_motor" for j in REVOLUTE]
    assert [a.joint().name() for a in actuators] == REVOLUTE
    for actuator in actuators:
        limit = src_joints[actuator.joint().name()].find("limit")
        assert actuator.effort_limit() == float(limit.get("effort"))


def test_bodies_mass_and_inertia_match_source(plant, source):
    names = [plant.get_body(BodyIndex(i)).name() for i in range(plant.num_bodies())]
    assert names == ["world"] + LINKS
    src_links = _by_name(source, "link")
    for name in LINKS:
        body = plant.GetBodyByName(name)
        inertial = src_links[name].find("inertial")
        if inertial is None:  # the r_sole frame link is massless
            assert body.default_mass() == 0.0
            continue
        m = float(inertial.find("mass").get("value"))
        origin = inertial.find("origin")
        p = _floats(origin.get("xyz"))
        R = _rpy_matrix(_floats(origin.get("rpy")))
        i = {k: float(v) for k, v in inertial.find("inertia").attrib.items()}
        I_cm = np.array([
            [i["ixx"], i["ixy"], i["ixz"]],
            [i["ixy"], i["iyy"], i["iyz"]],
            [i["ixz"], i["iyz"], i["izz"]],
        ])
        # Parallel-axis theorem: inertia about the body origin Bo, in B.
        I_Bo = R @ I_cm @ R.T + m * (p @ p * np.eye(3) - np.outer(p, p))

        M = body.default_spatial_inertia()
        assert body.default_mass() == m, name
        np.testing.assert_allclose(
            M.get_com(), p, rtol=RTOL, atol=RTOL * np.abs(p).max(), err_msg=name
        )
        actual = M.CalcRotationalInertia().CopyToFullMatrix3()
        # Scale the absolute tolerance by the largest entry: tiny products of
        # inertia would make a purely element-wise relative test meaningless.
        np.testing.assert_allclose(
            actual, I_Bo, rtol=RTOL, atol=RTOL * np.abs(I_Bo).max(), err_msg=name
        )


def test_joints_copied_verbatim(source, generated):
    src = _by_name(source, "joint")
    gen = _by_name(generated, "joint")
    assert list(gen) == JOINTS
    for name, joint in gen.items():
        assert joint.attrib == src[name].attrib, name  # name and type
        for tag in ("origin", "axis", "parent", "child", "limit", "dynamics"):
            s, g = src[name].find(tag), joint.find(tag)
            assert (s is None) == (g is None), (name, tag)
            if s is not None:
                assert g.attrib == s.attrib, (name, tag)


def test_plant_joint_values_match_source(plant, source):
    src = _by_name(source, "joint")
    for name in REVOLUTE:
        joint = plant.GetJointByName(name)
        limit, dynamics = src[name].find("limit"), src[name].find("dynamics")
        assert joint.default_damping() == float(dynamics.get("damping"))
        assert joint.position_lower_limits()[0] == float(limit.get("lower"))
        assert joint.position_upper_limits()[0] == float(limit.get("upper"))
        assert joint.velocity_upper_limits()[0] == float(limit.get("velocity"))
        axis = _floats(src[name].find("axis").get("xyz"))
        np.testing.assert_allclose(joint.revolute_axis(), axis / np.linalg.norm(axis),
                                   rtol=RTOL, atol=RTOL)


def test_visuals_without_collisions(source, generated):
    assert generated.find(".//collision") is None
    assert generated.find(".//gazebo") is None
    src = _by_name(source, "link")
    for name, link in _by_name(generated, "link").items():
        src_visuals = src[name].findall("visual")
        visuals = link.findall("visual")
        assert len(visuals) == len(src_visuals), name
        for v, s in zip(visuals, src_visuals):
            assert v.find("origin").attrib == s.find("origin").attrib, name
            assert v.find("material/color").attrib == s.find("material/color").attrib
            mesh = v.find("geometry/mesh")
            stl = pathlib.Path(s.find("geometry/mesh").get("filename"))
            assert mesh.attrib == {"filename": f"meshes/{stl.stem}.obj"}, name


def _stl_corners(path):
    data = path.read_bytes()
    count = int.from_bytes(data[80:84], "little")
    records = np.frombuffer(data, np.uint8, count * 50, 84).reshape(count, 50)
    return records[:, 12:48].copy().view("<f4").reshape(-1, 3), count


def test_obj_meshes_match_scaled_stl(source, generated):
    src = _by_name(source, "link")
    for name, link in _by_name(generated, "link").items():
        for v, s in zip(link.findall("visual"), src[name].findall("visual")):
            src_mesh = s.find("geometry/mesh")
            stl = icub_models.get_models_path().parent / src_mesh.get(
                "filename").removeprefix("package://iCub/")
            corners, count = _stl_corners(stl)
            corners = corners * _floats(src_mesh.get("scale"))
            obj = URDF.parent / v.find("geometry/mesh").get("filename")
            lines = obj.read_text().splitlines()
            verts = np.array(
                [line.split()[1:] for line in lines if line.startswith("v ")], float
            )
            faces = [line for line in lines if line.startswith("f ")]
            assert len(faces) == count, stl.name
            # Written with 6 significant digits: <= 0.5 um error below 1 m.
            np.testing.assert_allclose(verts.min(0), corners.min(0), rtol=0, atol=1e-6)
            np.testing.assert_allclose(verts.max(0), corners.max(0), rtol=0, atol=1e-6)


def test_foot_weld_and_sole_frame(plant, source):
    weld = plant.GetJointByName("r_foot_ft_sensor")
    assert weld.type_name() == "weld"
    assert weld.parent_body().name() == "r_ankle_2"
    assert weld.child_body().name() == "r_foot"
    assert plant.HasFrameNamed("r_sole")
    assert plant.GetJointByName("r_sole_fixed_joint").type_name() == "weld"
    origin = _by_name(source, "joint")["r_sole_fixed_joint"].find("origin")
    expected = RigidTransform(RollPitchYaw(_floats(origin.get("rpy"))),
                              _floats(origin.get("xyz")))
    context = plant.CreateDefaultContext()
    X_FootSole = plant.CalcRelativeTransform(
        context, plant.GetFrameByName("r_foot"), plant.GetFrameByName("r_sole"))
    np.testing.assert_allclose(X_FootSole.GetAsMatrix4(), expected.GetAsMatrix4(),
                               rtol=0, atol=1e-12)


def test_committed_model_is_up_to_date(tmp_path):
    out = tmp_path / "models"
    urdf = icub_model.generate(out, icub_leg.LIMB)
    assert urdf == out / "icub_right_leg.urdf"
    assert urdf.read_bytes() == URDF.read_bytes(), "run: trajadv model --out models/"
    fresh = sorted(p.name for p in (out / "meshes").iterdir())
    committed = sorted(p.name for p in (MODELS / "meshes").iterdir())
    assert fresh == committed
    for name in fresh:
        fresh_bytes = (out / "meshes" / name).read_bytes()
        assert fresh_bytes == (MODELS / "meshes" / name).read_bytes(), name
    assert sorted(p.name for p in tmp_path.iterdir()) == ["models"]  # no temp left


def test_unknown_robot_raises_one_line_value_error(tmp_path):
    with pytest.raises(ValueError) as info:
        icub_model.generate(tmp_path / "out", icub_leg.LIMB, robot="iCubNoSuchRobot")
    message = str(info.value)
    assert "iCubNoSuchRobot" in message
    assert "iCubGazeboV2_5" in message  # lists the available robots
    assert "\n" not in message
    assert not (tmp_path / "out").exists()


def test_missing_mesh_raises_and_writes_nothing(tmp_path, monkeypatch):
    fake = tmp_path / "iCub"
    (fake / "robots" / "iCubGazeboV2_5").mkdir(parents=True)
    (fake / "robots" / "iCubGazeboV2_5" / "model.urdf").write_bytes(SOURCE.read_bytes())
    monkeypatch.setattr(icub_models, "get_models_path", lambda: fake / "robots")
    out = tmp_path / "out"
    with pytest.raises(FileNotFoundError, match=r"root_link_prt-binary\.stl"):
        icub_model.generate(out, icub_leg.LIMB)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["iCub"]
