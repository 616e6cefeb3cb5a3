"""The plant: the leg on its pole, in docs/design.md's world frame (x forward,
y left, z up), and gravity compensation."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from trajadv_drake.robots.icub_leg import BASE, FOOT, HOME, JOINTS, add_leg_plant, make_leg_plant
from trajadv_drake.world.robot import frame_jacobian, gravity_compensation, joint_names


def foot_jacobian(plant, context):
    return frame_jacobian(plant, context, plant.GetFrameByName(FOOT))


@pytest.fixture(scope="module")
def plant():
    return make_leg_plant()


def test_discrete_plant_with_gravity_and_welded_base(plant):
    assert plant.time_step() == 0.001
    assert make_leg_plant(time_step=0.002).time_step() == 0.002
    np.testing.assert_array_equal(plant.gravity_field().gravity_vector(),
                                  [0, 0, -9.81])
    assert plant.num_positions() == plant.num_velocities() == 6  # fixed base
    assert joint_names(plant) == list(JOINTS)
    context = plant.CreateDefaultContext()
    # root_link's x points backward: the weld turns it by pi about z.
    R_WB = plant.GetFrameByName(BASE).CalcPoseInWorld(context).rotation().matrix()
    np.testing.assert_allclose(R_WB, np.diag([-1.0, -1.0, 1.0]), atol=1e-15)


def test_frames_foot_below_pelvis_on_the_right(plant):
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, np.zeros(6))
    p_WF = plant.GetFrameByName(FOOT).CalcPoseInWorld(context).translation()
    assert p_WF[2] < -0.5  # the leg hangs 0.6 m below the pelvis
    assert p_WF[1] < -0.05  # the right leg is on the right (y left)
    # At home the knee is bent and the foot still under the hip.
    plant.SetPositions(context, HOME)
    p_home = plant.GetFrameByName(FOOT).CalcPoseInWorld(context).translation()
    assert p_home[2] > p_WF[2]
    assert abs(p_home[0]) < 0.02


def test_home_is_away_from_singularity(plant):
    context = plant.CreateDefaultContext()
    np.testing.assert_array_equal(plant.GetPositions(context), HOME)
    assert HOME[3] < -0.5  # bent knee
    # cond(J) of the 6D foot Jacobian (mixed units) is ~30 here. The straight
    # leg is near-singular (only the model's small link offsets keep J
    # invertible there): cond(J) ~ 5e3.
    assert np.linalg.cond(foot_jacobian(plant, context)) < 50
    plant.SetPositions(context, np.zeros(6))
    assert np.linalg.cond(foot_jacobian(plant, context)) > 1e3


@pytest.mark.parametrize("q", [HOME, (0.6, 0.3, 0.2, -1.2, -0.4, 0.1)],
                         ids=["home", "other"])
def test_gravity_compensation_holds_the_leg_still(q):
    builder = DiagramBuilder()
    plant = add_leg_plant(builder, home=q)
    tau = gravity_compensation(plant, plant.CreateDefaultContext(), np.asarray(q))
    source = builder.AddSystem(ConstantVectorSource(tau))
    builder.Connect(source.get_output_port(), plant.get_actuation_input_port())
    simulator = Simulator(builder.Build())
    simulator.AdvanceTo(1.0)
    context = plant.GetMyContextFromRoot(simulator.get_context())
    drift = np.abs(plant.GetPositions(context) - np.asarray(q)).max()
    assert drift < 1e-6
    # Without it the leg falls: the check above can fail.
    builder = DiagramBuilder()
    limp = add_leg_plant(builder, home=q)
    zero = builder.AddSystem(ConstantVectorSource(np.zeros(6)))
    builder.Connect(zero.get_output_port(), limp.get_actuation_input_port())
    simulator = Simulator(builder.Build())
    simulator.AdvanceTo(1.0)
    fallen = limp.GetPositions(limp.GetMyContextFromRoot(simulator.get_context()))
    assert np.abs(fallen - np.asarray(q)).max() > 1e-2
