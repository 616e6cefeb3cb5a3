"""The whole-body iCub of the stand-up: its generated model, scene and posture."""

import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import icub_models
import numpy as np
import pytest
from pydrake.math import RotationMatrix
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.analysis import Simulator

from trajadv_drake.apps.cli import main
from trajadv_drake.common.errors import InputError
from trajadv_drake.robots import icub_seated
from trajadv_drake.robots import icub_whole_body as wb

ROOT = Path(__file__).resolve().parents[1]
MODELS = ROOT / "models"
SOURCE = icub_models.get_models_path() / wb.SOURCE_ROBOT / "model.urdf"
sys.path.insert(0, str(ROOT / "benchmarks"))


def same_tree(a: Path, b: Path) -> None:
    assert (a / wb.MODEL_FILE).read_bytes() == (b / wb.MODEL_FILE).read_bytes()
    names = sorted(p.name for p in (a / wb.MESHES).iterdir())
    assert names == sorted(p.name for p in (b / wb.MESHES).iterdir())
    for name in names:
        assert ((a / wb.MESHES / name).read_bytes()
                == (b / wb.MESHES / name).read_bytes()), name


@pytest.fixture(scope="module")
def fresh(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("icub")
    assert main(["model", "--robot", "icub", "--out", str(out)]) == 0
    return out


def test_generation_is_byte_stable_and_committed(fresh, tmp_path):
    wb.generate(tmp_path)
    same_tree(fresh, tmp_path)
    same_tree(fresh, MODELS)


def test_the_limbs_models_are_unchanged(tmp_path):
    for robot, urdf in (("leg", "icub_right_leg.urdf"), ("arm", "icub_right_arm.urdf")):
        assert main(["model", "--robot", robot, "--out", str(tmp_path)]) == 0
        assert (tmp_path / urdf).read_bytes() == (MODELS / urdf).read_bytes()


def load(path: Path) -> MultibodyPlant:
    plant = MultibodyPlant(0.0)
    Parser(plant).AddModels(str(path))
    plant.Finalize()
    return plant


def source_plant() -> MultibodyPlant:
    """The source URDF in Drake, without meshes, sensors or gazebo tags."""
    root = ET.parse(SOURCE).getroot()
    for link in root.findall("link"):
        for tag in ("visual", "collision"):
            for element in link.findall(tag):
                link.remove(element)
    for element in [e for e in root if e.tag in ("gazebo", "sensor")]:
        root.remove(element)
    plant = MultibodyPlant(0.0)
    Parser(plant).AddModelsFromString(ET.tostring(root, encoding="unicode"), "urdf")
    plant.Finalize()
    return plant


def test_actuators_their_order_and_effort_limits():
    limits = {j.get("name"): float(j.find("limit").get("effort"))
              for j in ET.parse(SOURCE).getroot().findall("joint")
              if j.get("type") == "revolute"}
    plant = load(MODELS / wb.MODEL_FILE)
    actuators = [plant.get_joint_actuator(i) for i in plant.GetJointActuatorIndices()]
    assert len(actuators) == 23
    assert [a.joint().name() for a in actuators] == list(wb.ACTUATED)
    assert [a.name() for a in actuators] == [f"{j}_motor" for j in wb.ACTUATED]
    for actuator in actuators:
        assert actuator.effort_limit() == limits[actuator.joint().name()]
    # The authors' 23 joints: torso 3, each arm 4, each leg 6.
    assert sum(j.startswith("torso") for j in wb.ACTUATED) == 3
    assert sum("shoulder" in j or "elbow" in j for j in wb.ACTUATED) == 8
    # Every other joint is a weld and the base floats.
    moving = [plant.get_joint(i) for i in plant.GetJointIndices()
              if plant.get_joint(i).num_velocities() > 0]
    assert {j.name() for j in moving if j.num_velocities() == 1} == set(wb.ACTUATED)
    assert plant.GetBodyByName("root_link").is_floating_base_body()
    assert plant.num_velocities() == 6 + 23


def test_mass_properties_equal_the_source_at_the_welded_posture():
    model, source = load(MODELS / wb.MODEL_FILE), source_plant()
    mc, sc = model.CreateDefaultContext(), source.CreateDefaultContext()
    for name, angle in wb.WELDED_POSTURE.items():
        source.GetJointByName(name).set_angle(sc, angle)
    q = {"torso_pitch": 0.2, "l_knee": -1.0, "r_hip_pitch": 1.2, "r_elbow": 0.8,
         "l_shoulder_yaw": 0.4, "r_ankle_roll": 0.1}  # any joint posture
    for name, angle in q.items():
        model.GetJointByName(name).set_angle(mc, angle)
        source.GetJointByName(name).set_angle(sc, angle)
    assert model.CalcTotalMass(mc) == pytest.approx(source.CalcTotalMass(sc), abs=1e-9)
    np.testing.assert_allclose(model.CalcCenterOfMassPositionInWorld(mc),
                               source.CalcCenterOfMassPositionInWorld(sc), atol=1e-9)
    M = model.CalcSpatialInertia(mc, model.world_frame(),
                                 model.GetBodyIndices(model.GetModelInstanceByName("icub")))
    S = source.CalcSpatialInertia(sc, source.world_frame(), source.GetBodyIndices(
        source.GetModelInstanceByName("iCub")))
    np.testing.assert_allclose(M.CopyToFullMatrix6(), S.CopyToFullMatrix6(), atol=1e-9)
    # The welded links are frames, where the source has them.
    for name in ("r_sole", "l_sole", "r_foot", "r_hand_dh_frame", "l_hand", "head"):
        assert not model.HasBodyNamed(name)
        X_m = model.GetFrameByName(name).CalcPoseInWorld(mc)
        X_s = source.GetFrameByName(name).CalcPoseInWorld(sc)
        assert X_m.IsNearlyEqualTo(X_s, 1e-9), name
    assert model.num_bodies() == 25  # the world and 24 bodies


@pytest.fixture(scope="module")
def seated():
    plant = icub_seated.make_standup_plant()
    return plant, icub_seated.seated_posture(plant)


def test_seated_posture(seated):
    plant, q = seated
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q)
    seat = icub_seated.standup_seat()
    for side in "lr":
        X = plant.GetFrameByName(f"{side}_sole_contact").CalcPoseInWorld(context)
        assert abs(X.translation()[2]) < 1e-3
        assert X.rotation().IsNearlyIdentity(1e-3)  # flat, facing forward
        thigh = plant.GetFrameByName(f"{side}_upper_leg_contact").CalcPoseInWorld(context)
        for point, rear in icub_seated._thigh_points(side):
            p = thigh @ point
            if rear:
                assert p[2] == pytest.approx(seat.height, abs=1e-4)
                assert seat.front - seat.depth < p[0] < seat.front
            else:
                assert p[2] > seat.height - 1e-4
        knee = plant.GetJointByName(f"{side}_knee").get_angle(context)
        assert abs(knee + np.pi / 2) < np.radians(15)  # knees near 90 deg
    root = plant.GetFrameByName("root_link").CalcPoseInWorld(context)
    assert (root.rotation().inverse() @ RotationMatrix.MakeZRotation(np.pi)
            ).IsNearlyIdentity(1e-9)  # upright, facing +x


def test_seated_robot_rests_under_its_pd_actuators():
    import standup_bare

    diagram, context, plant, _ = standup_bare.build(icub_seated.DEFAULT_SEAT_HEIGHT)
    plant_context = plant.GetMyContextFromRoot(context)
    simulator = Simulator(diagram, context)
    simulator.AdvanceTo(0.05)
    com0 = plant.CalcCenterOfMassPositionInWorld(plant_context)
    simulator.AdvanceTo(1.05)
    com1 = plant.CalcCenterOfMassPositionInWorld(plant_context)
    assert np.linalg.norm(com1 - com0) < 0.01
    seat, feet = standup_bare.contact_loads(plant, plant_context)
    weight = plant.CalcTotalMass(plant_context) * 9.81
    assert seat > 0.5 * weight and feet > 0.05 * weight
    assert seat + feet == pytest.approx(weight, rel=0.02)


@pytest.mark.parametrize("height", [0.30, 0.02, -0.1])
def test_a_seat_out_of_reach_is_refused(height):
    plant = icub_seated.make_standup_plant(0.2)
    with pytest.raises(InputError) as error:
        icub_seated.seated_posture(plant, height)
    message = str(error.value)
    assert "\n" not in message and "standup.seat_height" in message


def test_a_seat_height_a_few_centimetres_either_side(seated):
    plant, _ = seated
    for height in (icub_seated.DEFAULT_SEAT_HEIGHT - 0.03,
                   icub_seated.DEFAULT_SEAT_HEIGHT + 0.02):
        icub_seated.seated_posture(plant, height)


def test_a_non_positive_seat_is_refused_when_building():
    with pytest.raises(InputError, match="standup.seat_height"):
        icub_seated.make_standup_plant(0.0)
