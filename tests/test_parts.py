"""The method as parts: a controller of the caller's, a task pushed at
another frame, a new law in one class, settings in the Context."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import (
    AddMultibodyPlantSceneGraph,
    ExternallyAppliedSpatialForce,
    MultibodyPlant,
)
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

import trajadv_drake as ta
from trajadv_drake.common.errors import InputError
from trajadv_drake.method.core import laws
from trajadv_drake.method.core.reference import pose_vector

ARM = Path(__file__).with_name("six_joint_arm.urdf")
HOME = [0.0, 0.5, -1.0, 0.3, 0.6, 0.2]
PUSH = np.array([0.0, 0, 0, 5.0, 0, 0])  # [torque; force], along +x


def arm(builder=None, time_step=0.001):
    plant = (AddMultibodyPlantSceneGraph(builder, time_step=time_step)[0]
             if builder is not None else MultibodyPlant(time_step))
    Parser(plant).AddModels(str(ARM))
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base"))
    plant.Finalize()
    plant.SetDefaultPositions(HOME)
    return plant


def hand_path(plant):
    X_WH = plant.GetFrameByName("hand").CalcPoseInWorld(plant.CreateDefaultContext())
    return ta.Sinusoid(X_WH.translation(), X_WH.rotation().matrix(), axis="x",
                       amplitude=0.05, frequency=0.1)


def test_without_a_controller_the_method_exports_the_reference_it_advances():
    """``controller=None``: no torque, the plant's actuation left to the
    caller, and the exported reference is the path at the method's psi."""
    builder = DiagramBuilder()
    plant = arm(builder)
    path = hand_path(plant)
    method = ta.AddTrajectoryAdvancement(builder, plant=plant,
                                         frame=plant.GetFrameByName("hand"),
                                         path=path, controller=None)
    assert method.tau_output is None and method.controller is None
    assert not method.diagram.HasOutputPort("tau")
    # The caller drives the plant: here, nothing but gravity's hold from a source.
    hold = builder.AddSystem(ConstantVectorSource(np.zeros(6)))
    builder.Connect(hold.get_output_port(), plant.get_actuation_input_port())
    push = builder.AddSystem(ConstantVectorSource(PUSH))
    builder.Connect(push.get_output_port(), method.wrench_measured_input)
    simulator = Simulator(builder.Build())
    simulator.AdvanceTo(0.3)
    own = method.diagram.GetMyContextFromRoot(simulator.get_context())
    psi = method.psi_output.Eval(own)[0]
    psi_dot = method.psi_dot_output.Eval(own)[0]
    point = path.evaluate(psi)
    np.testing.assert_array_equal(method.x_d_output.Eval(own), pose_vector(point))
    np.testing.assert_array_equal(method.xdot_d_output.Eval(own), point.d_psi * psi_dot)
    assert method.xddot_d_output.size() == 6


def test_a_task_pushed_at_another_frame_maps_the_wrench_through_its_jacobian():
    """``FrameTask(plant, frame, interaction_frame)``: ``Omega = J M^-1 J_c^T``
    with ``J_c`` the interaction frame's; in the plant's own dynamics a
    wrench there changes the task's acceleration by ``Omega f``."""
    plant = arm(time_step=0.0)
    hand = plant.GetFrameByName("hand")
    elbow = plant.GetBodyByName("forearm").body_frame()
    task = ta.FrameTask(plant, hand, interaction_frame=elbow)
    assert task.interaction_size == 6
    context = plant.CreateDefaultContext()
    plant.SetPositionsAndVelocities(context, np.concatenate([HOME, 0.3 * np.ones(6)]))
    terms = task.calc(context)
    world = plant.world_frame()
    J = plant.CalcJacobianSpatialVelocity(context, JacobianWrtVariable.kV, hand,
                                          np.zeros(3), world, world)
    J_c = plant.CalcJacobianSpatialVelocity(context, JacobianWrtVariable.kV, elbow,
                                            np.zeros(3), world, world)
    M = plant.CalcMassMatrix(context)
    np.testing.assert_allclose(terms.Omega, J @ np.linalg.solve(M, J_c.T),
                               rtol=1e-9, atol=1e-12)
    assert np.abs(terms.Omega - J @ np.linalg.solve(M, J.T)).max() > 1e-3

    def task_acceleration(wrench):
        plant.get_actuation_input_port().FixValue(context, np.zeros(6))
        force = ExternallyAppliedSpatialForce()
        force.body_index = elbow.body().index()
        force.p_BoBq_B = elbow.GetFixedPoseInBodyFrame().translation()
        force.F_Bq_W = SpatialForce(tau=wrench[:3], f=wrench[3:])
        plant.get_applied_spatial_force_input_port().FixValue(context, [force])
        vdot = plant.EvalTimeDerivatives(context).CopyToVector()[6:]
        return J @ vdot

    wrench = np.array([0.2, -0.1, 0.3, 4.0, -2.0, 3.0])
    # Linear in the wrench, so the difference is exact up to round-off.
    np.testing.assert_allclose(task_acceleration(wrench) - task_acceleration(0 * wrench),
                               terms.Omega @ wrench, rtol=1e-8, atol=1e-10)


class _Constant(laws.Law):
    """A test law: ``psi_dot = min(c, psi_dot_upper)`` while the gate is open."""

    name = "test_constant"
    settings = {"test_constant_rate": laws.setting(
        2.0, unit="-", doc="the rate", low=0.0)}

    def rate(self, step):
        return min(step.own[0], step.upper)


@pytest.fixture
def registered():
    laws.register(_Constant)
    yield laws.LAWS["test_constant"]
    laws.unregister("test_constant")


def test_a_new_law_is_one_registered_class(registered):
    """The advancement runs any registered law with its own settings, which
    are numbers of the Context."""
    system = ta.Advancement(period=0.01, psi_dot_upper=10.0, regularization=1e-4,
                            law="test_constant", test_constant_rate=3.0)
    context = system.CreateDefaultContext()
    for name, value in (("xdot", np.zeros(6)), ("d_psi_x_d", np.ones(6)),
                        ("correction", np.ones(6))):
        system.GetInputPort(name).FixValue(context, value)
    step = system.EvalUniquePeriodicDiscreteUpdate(context)
    assert step.get_vector(1).GetAtIndex(0) == 3.0
    system.set_parameters(context, psi_dot_upper=2.5, psi_dot_lower=1.0,
                          regularization=1e-4, test_constant_rate=3.0)
    assert system.EvalUniquePeriodicDiscreteUpdate(context).get_vector(1).GetAtIndex(0) == 2.5
    system.GetInputPort("correction").FixValue(context, np.zeros(6))  # gate closed
    assert system.EvalUniquePeriodicDiscreteUpdate(context).get_vector(1).GetAtIndex(0) == 1.0
    with pytest.raises(InputError, match="has no setting 'rate'"):
        ta.Advancement(period=0.01, psi_dot_upper=10.0, regularization=1e-4,
                       law="test_constant", rate=3.0)


def test_settings_are_numbers_of_the_context_and_the_rest_is_the_diagram_s():
    """``set_config`` writes a config's numbers into a Context; what would
    need another diagram is one line naming it."""
    builder = DiagramBuilder()
    plant = arm(builder)
    method = ta.AddTrajectoryAdvancement(builder, plant=plant,
                                         frame=plant.GetFrameByName("hand"),
                                         path=hand_path(plant))
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    config = dataclasses.replace(method.config, psi_dot_upper=3.0, alpha_min=0.4,
                                 gains=ta.Gains(torque_limit=7.0))
    method.set_config(context, config)
    controller = method.controller
    assert controller.torque_limit(controller.GetMyContextFromRoot(context)) == 7.0
    own = method.classifier.GetMyContextFromRoot(context)
    assert own.get_numeric_parameter(0).GetAtIndex(0) == 0.4
    with pytest.raises(InputError, match="^law is 'authors', the diagram was built"):
        method.set_config(context, dataclasses.replace(config, law="authors"))
    with pytest.raises(InputError, match="^controller: its mode"):
        method.set_config(context, dataclasses.replace(
            config, gains=ta.Gains(mode="impedance")))
    with pytest.raises(InputError, match="psi_dot_upper must be >= 1"):
        method.set_config(context, dataclasses.replace(config, psi_dot_upper=0.5))
