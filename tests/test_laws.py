"""Fixed-context checks of the laws, the baselines and the spring human.

As in ``test_systems``: each system gets fixed inputs at a seeded non-home
plant state and is compared with the equations evaluated here, with numpy and
MultibodyPlant calls on a separate context. Ports carry Drake's
``[angular; linear]``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from pydrake.math import RollPitchYaw, RotationMatrix
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.multibody.tree import JacobianWrtVariable

from trajadv_drake.common.errors import InputError
from trajadv_drake.method.controllers.choices import ImpedanceGains
from trajadv_drake.method.controllers.controller import Controller
from trajadv_drake.method.controllers.impedance import ImpedanceController
from trajadv_drake.method.core.advancement import Advancement
from trajadv_drake.method.core.classifier import Classifier
from trajadv_drake.method.core.config import Gains
from trajadv_drake.method.core.laws import authors_rate, psi_ddot_rate
from trajadv_drake.method.core.path import Sinusoid
from trajadv_drake.method.core.reference import Reference
from trajadv_drake.method.tasks.frame_task import FrameTask
from trajadv_drake.method.tasks.masks import POSE
from trajadv_drake.robots.icub_leg import FOOT, HOME, make_leg_plant
from trajadv_drake.runs.closed_loop import build_closed_loop
from trajadv_drake.runs.scenario import dump_scenario, load_scenario
from trajadv_drake.world.spring_human import Spring, SpringHuman

H = 0.01  # s, the default control period
ALL_ROWS = np.flatnonzero(POSE)  # the leg's pose task: all six rows
SEED = 1907


@pytest.fixture(scope="module")
def plant():
    return make_leg_plant(time_step=0.001)


@pytest.fixture(scope="module")
def continuous_plant():
    return make_leg_plant(time_step=0.0)


@pytest.fixture(scope="module")
def state(plant):
    rng = np.random.default_rng(SEED)
    q = np.asarray(HOME) + rng.uniform(-0.15, 0.15, plant.num_positions())
    v = rng.uniform(-0.6, 0.6, plant.num_velocities())
    return np.concatenate([q, v])


def kinematics(plant, state):
    """p_WF, R_WF, J (at the foot origin, world), M, h, on a new context."""
    context = plant.CreateDefaultContext()
    plant.SetPositionsAndVelocities(context, state)
    foot, world = plant.GetFrameByName(FOOT), plant.world_frame()
    X_WF = plant.CalcRelativeTransform(context, world, foot)
    J = plant.CalcJacobianSpatialVelocity(
        context, JacobianWrtVariable.kV, foot, np.zeros(3), world, world)
    damping = np.zeros(plant.num_velocities())
    for index in plant.GetJointIndices():
        joint = plant.get_joint(index)
        if joint.num_velocities() == 1:
            damping[joint.velocity_start()] = joint.default_damping()
    v = state[plant.num_positions():]
    h = (plant.CalcBiasTerm(context) - plant.CalcGravityGeneralizedForces(context)
         + damping * v)
    return (X_WF.translation(), X_WF.rotation().matrix(), J,
            plant.CalcMassMatrixViaInverseDynamics(context), h)


def task_terms(plant, state):
    """The library's ``task_terms`` (the systems' input; test_systems checks it)."""
    context = plant.CreateDefaultContext()
    plant.SetPositionsAndVelocities(context, state)
    return FrameTask(plant, plant.GetFrameByName(FOOT)).calc(context)


# --------------------------------------------------------------------------
# The laws (pure functions)
# --------------------------------------------------------------------------

def test_authors_rate_matches_the_twist_along_omega_f():
    rng = np.random.default_rng(SEED)
    d = rng.normal(size=6) * 0.03
    a = rng.normal(size=6) * 3.0
    if d @ a < 0:
        a = -a
    # xdot = 4 d plus a part orthogonal to a, which must not matter.
    orthogonal = rng.normal(size=6)
    orthogonal -= (orthogonal @ a) / (a @ a) * a
    xdot = 4.0 * d + orthogonal
    # eps = 0: the psi_dot at which a^T (xdot - d psi_dot) = 0.
    got = authors_rate(xdot, d, a, psi_dot_upper=10.0, regularization=0.0)
    assert got == pytest.approx(4.0, rel=1e-12)
    assert abs(a @ (xdot - d * got)) < 1e-12 * np.abs(a).max()
    # eps > 0: the regularized ratio n d / (d^2 + eps), written out.
    for eps in (1e-6, 1e-4, 1e-2):
        n, den = float(xdot @ a), float(d @ a)
        expected = min(10.0, max(1.0, n * den / (den**2 + eps)))
        assert authors_rate(xdot, d, a, psi_dot_upper=10.0,
                            regularization=eps) == pytest.approx(expected,
                                                                 rel=1e-12)


def test_authors_rate_bounds():
    d = np.array([0, 0, 0, 0.03, 0, 0])
    a = np.array([1.0, -2.0, 0.5, 4.0, 0.0, 0.0])
    against = -d
    assert authors_rate(against, d, a, psi_dot_upper=10.0,
                        regularization=1e-4) == 1.0
    assert authors_rate(100 * d, d, a, psi_dot_upper=7.5,
                        regularization=1e-4) == 7.5
    # A wrench that accelerates the frame across the path: d^T a = 0, no NaN.
    across = np.array([1.0, 0, 0, 0, 2.0, 0])
    got = authors_rate(5 * d + across, d, across, psi_dot_upper=10.0,
                       regularization=0.0)
    assert got == 1.0 and not math.isnan(got)


@pytest.mark.parametrize("time_constant", [0.003, 0.05, 2.0])
def test_psi_ddot_rate_is_the_exact_first_order_step(time_constant):
    psi_dot, target = 1.0, 6.0
    for _ in range(40):
        rate = psi_ddot_rate(psi_dot, target, time_constant=time_constant,
                             period=H)
        expected = target + (psi_dot - target) * math.exp(-H / time_constant)
        assert psi_dot + H * rate == pytest.approx(expected, rel=1e-12)
        psi_dot = psi_dot + H * rate
        assert 1.0 <= psi_dot <= target
    # After 40 steps of 10 ms the gap is exp(-0.4 / T) of the first.
    assert target - psi_dot == pytest.approx(
        5.0 * math.exp(-40 * H / time_constant), rel=1e-9, abs=1e-12)
    # At the target: no psi_ddot at all.
    assert psi_ddot_rate(1.0, 1.0, time_constant=time_constant, period=H) == 0.0


# --------------------------------------------------------------------------
# Advancement choosing its law
# --------------------------------------------------------------------------

ASSISTING = np.array([0, 0, 0, 0.4, 0, 0])
D_PSI = np.array([0, 0, 0, 0.025, 0, 0])
XDOT = np.array([0.05, -0.02, 0.01, 0.1, 0.004, -0.003])
OMEGA_F = np.array([3.0, -1.0, 2.0, 4.0, 0.3, -0.2])


def advance(law, psi_dot0=1.0, correction=ASSISTING, **kwargs):
    system = Advancement(period=H, psi_dot_upper=10.0, regularization=1e-4,
                         law=law, **kwargs)
    context = system.CreateDefaultContext()
    context.SetDiscreteState(0, [2.0])
    context.SetDiscreteState(1, [psi_dot0])
    fixed = {"xdot": XDOT, "d_psi_x_d": D_PSI, "correction": correction}
    if law == "authors":
        fixed["omega_f"] = OMEGA_F
    for name, value in fixed.items():
        system.GetInputPort(name).FixValue(context, value)
    values = system.EvalUniquePeriodicDiscreteUpdate(context)
    return values.get_vector(0).GetAtIndex(0), values.get_vector(1).GetAtIndex(0)


def test_advancement_authors_law():
    n, den = XDOT @ OMEGA_F, D_PSI @ OMEGA_F
    expected = min(10.0, max(1.0, n * den / (den**2 + 1e-3)))
    assert 1.0 < expected < 10.0
    psi, psi_dot = advance("authors", authors_regularization=1e-3)
    assert psi_dot == pytest.approx(expected, rel=1e-12)
    assert psi == pytest.approx(2.0 + H * expected, rel=1e-12)
    # Gate closed: psi_dot = 1 (omega_f is not even read: it is unconnected).
    system = Advancement(period=H, psi_dot_upper=10.0, regularization=1e-4,
                         law="authors")
    context = system.CreateDefaultContext()
    for name, value in (("xdot", XDOT), ("d_psi_x_d", D_PSI),
                        ("correction", np.zeros(6))):
        system.GetInputPort(name).FixValue(context, value)
    values = system.EvalUniquePeriodicDiscreteUpdate(context)
    assert values.get_vector(1).GetAtIndex(0) == 1.0


def test_advancement_psi_ddot_law_integrates_twice():
    target = min(10.0, max(1.0, (XDOT @ D_PSI) / (D_PSI @ D_PSI + 1e-4)))
    assert target > 2.0
    T, psi_dot0 = 0.05, 1.5
    psi, psi_dot = advance("psi_ddot", psi_dot0=psi_dot0, psi_ddot_time_constant=T)
    # psi_ddot drives psi_dot towards eq. update-rule's value; then psi.
    expected_psi_dot = target + (psi_dot0 - target) * math.exp(-H / T)
    assert psi_dot == pytest.approx(expected_psi_dot, rel=1e-12)
    assert psi == pytest.approx(2.0 + H * expected_psi_dot, rel=1e-12)
    # Gate closed: the target is 1, so psi_dot relaxes to it.
    _, relaxed = advance("psi_ddot", psi_dot0=3.0, correction=np.zeros(6),
                         psi_ddot_time_constant=T)
    assert relaxed == pytest.approx(1.0 + 2.0 * math.exp(-H / T), rel=1e-12)


def test_advancement_rejects_an_unknown_law():
    with pytest.raises(InputError, match="law"):
        Advancement(period=H, psi_dot_upper=10.0, regularization=1e-4,
                    law="fastest")


def test_classifier_gives_omega_f(plant, state):
    terms = task_terms(plant, state)
    _, _, J, M, _ = kinematics(plant, state)
    wrench = np.array([0.3, -0.2, 0.1, 5.0, -3.0, 8.0])
    system = Classifier(alpha_min=0.1)
    context = system.CreateDefaultContext()
    system.GetInputPort("task_terms").FixValue(context, AbstractValue.Make(terms))
    system.GetInputPort("wrench_measured").FixValue(context, wrench)
    system.GetInputPort("xdot_d").FixValue(context, XDOT)
    np.testing.assert_allclose(  # solves with M: 1e-8 relative
        system.GetOutputPort("omega_f").Eval(context),
        J @ np.linalg.solve(M, J.T @ wrench), rtol=1e-8, atol=1e-8)
    # It reads no xdot_d (no loop through the reference).
    index = system.GetOutputPort("omega_f").get_index()
    assert not system.HasDirectFeedthrough(
        system.GetInputPort("xdot_d").get_index(), index)


def test_reference_without_the_psi_ddot_term():
    path = Sinusoid([0.1, 0.0, -0.5], np.eye(3), axis="x", amplitude=0.05,
                    frequency=0.1)
    psi, psi_dot, psi_ddot = 1.7, 2.5, 40.0
    out = {}
    for feedforward in (True, False):
        system = Reference(path, psi_ddot_feedforward=feedforward)
        context = system.CreateDefaultContext()
        for name, value in (("psi", psi), ("psi_dot", psi_dot),
                            ("psi_ddot", psi_ddot)):
            system.GetInputPort(name).FixValue(context, [value])
        out[feedforward] = system.GetOutputPort("xddot_d").Eval(context).copy()
    w = 2 * math.pi * 0.1
    d = 0.05 * w * math.cos(w * psi)
    d2 = -0.05 * w * w * math.sin(w * psi)
    assert out[True][3] == pytest.approx(d2 * psi_dot**2 + d * psi_ddot)
    assert out[False][3] == pytest.approx(d2 * psi_dot**2)  # the Remark's


# --------------------------------------------------------------------------
# Baselines: controller.mode time and impedance
# --------------------------------------------------------------------------

X_D_OFFSET = np.array([0.006, -0.004, 0.003])
XDOT_D = np.array([0.05, -0.03, 0.02, 0.031, -0.01, 0.02])
WRENCH = np.array([0.3, -0.2, 0.1, 5.0, -3.0, 8.0])


def reference_pose(plant, state):
    p_WF, R_WF, *_ = kinematics(plant, state)
    R_err = RollPitchYaw(0.02, -0.015, 0.03).ToRotationMatrix().matrix()
    R_WD = R_err.T @ R_WF
    p_WD = p_WF - X_D_OFFSET
    x_d = np.concatenate([RotationMatrix(R_WD).ToQuaternion().wxyz(), p_WD])
    return x_d, R_err  # R_err = R_WF R_WD^T


def controller_output(kind, gains, plant, state, correction, port="tau_commanded"):
    x_d, _ = reference_pose(plant, state)
    system = kind(gains, actuation=np.eye(6), rows=ALL_ROWS,
                  posture=np.asarray(HOME))
    context = system.CreateDefaultContext()
    system.GetInputPort("task_terms").FixValue(
        context, AbstractValue.Make(task_terms(plant, state)))
    for name, value in (("x_d", x_d), ("xdot_d", XDOT_D),
                        ("xddot_d", np.array([0.3, 0.1, -0.2, -0.05, 0.04, 0.1])),
                        ("correction", correction), ("wrench_measured", WRENCH)):
        system.GetInputPort(name).FixValue(context, value)
    return system.GetOutputPort(port).Eval(context).copy()


def test_time_mode_ignores_the_correction(plant, state):
    unlimited = dict(torque_limit=1e6)
    time_mode = Gains(mode="time", **unlimited)
    paper = Gains(**unlimited)
    corrected = controller_output(Controller, paper, plant, state, ASSISTING)
    plain = controller_output(Controller, paper, plant, state, np.zeros(6))
    assert np.abs(corrected - plain).max() > 1e-3  # the correction matters...
    np.testing.assert_array_equal(  # ...but not in time mode
        controller_output(Controller, time_mode, plant, state, ASSISTING), plain)


def test_impedance_torques(plant, continuous_plant, state):
    gains = Gains(mode="impedance", torque_limit=1e6, impedance=ImpedanceGains(
        stiffness_linear=[900.0, 1000.0, 1100.0],
        stiffness_angular=[18.0, 20.0, 22.0],
        damping_linear=[90.0, 100.0, 110.0], damping_angular=[0.9, 1.0, 1.1]))
    K = np.array([18.0, 20.0, 22.0, 900.0, 1000.0, 1100.0])
    D = np.array([0.9, 1.0, 1.1, 90.0, 100.0, 110.0])
    p_WF, R_WF, J, M, h = kinematics(plant, state)
    _, R_err = reference_pose(plant, state)
    angle_axis = RotationMatrix(R_err).ToAngleAxis()
    error = np.concatenate([angle_axis.angle() * angle_axis.axis(), X_D_OFFSET])
    v = state[plant.num_positions():]
    F = -K * error - D * (J @ v - XDOT_D)
    expected = J.T @ F + h
    tau = controller_output(ImpedanceController, gains, plant, state, ASSISTING)
    np.testing.assert_allclose(tau, expected, rtol=1e-9,
                               atol=1e-9 * np.abs(expected).max())
    # Physics: no inertia shaping, M vdot = J^T (F + f) under a wrench f.
    context = continuous_plant.CreateDefaultContext()
    continuous_plant.SetPositionsAndVelocities(context, state)
    continuous_plant.get_actuation_input_port().FixValue(context, tau)
    force = ExternallyAppliedSpatialForce()
    force.body_index = continuous_plant.GetBodyByName(FOOT).index()
    force.p_BoBq_B = np.zeros(3)
    force.F_Bq_W = SpatialForce(tau=WRENCH[:3], f=WRENCH[3:])
    continuous_plant.get_applied_spatial_force_input_port().FixValue(
        context, [force])
    vdot = continuous_plant.EvalTimeDerivatives(context).CopyToVector()[6:]
    np.testing.assert_allclose(M @ vdot, J.T @ (F + WRENCH), atol=1e-8)
    # The same ports as the controller; it reads neither the correction, nor
    # the measured wrench, nor xddot_d.
    system = ImpedanceController(gains, actuation=np.eye(6), rows=ALL_ROWS,
                                 posture=np.asarray(HOME))
    reference = Controller(gains, actuation=np.eye(6), rows=ALL_ROWS,
                           posture=np.asarray(HOME))
    for ports in ("input", "output"):
        count = getattr(system, f"num_{ports}_ports")()
        names = [getattr(system, f"get_{ports}_port")(i).get_name()
                 for i in range(count)]
        assert names == [getattr(reference, f"get_{ports}_port")(i).get_name()
                         for i in range(count)]
    tau_index = system.GetOutputPort("tau_commanded").get_index()
    for name in ("xddot_d", "correction", "wrench_measured"):
        assert not system.HasDirectFeedthrough(
            system.GetInputPort(name).get_index(), tau_index), name


# --------------------------------------------------------------------------
# The spring human
# --------------------------------------------------------------------------

SPRING = Spring(stiffness=500.0, damping=20.0, speed=1.5, start=1.0,
                duration=2.0, offset=(0.0, 0.0, 0.0), offset_time=1.0)


def test_spring_human_wrench(plant, state):
    foot = plant.GetFrameByName(FOOT)
    X_WF = foot.CalcPoseInWorld(plant.CreateDefaultContext())
    path = Sinusoid(X_WF.translation(), X_WF.rotation(), axis="x",
                    amplitude=0.05, frequency=0.1)
    system = SpringHuman(plant, foot, path, SPRING)
    context = system.CreateDefaultContext()
    system.GetInputPort("plant_state").FixValue(context, state)
    p_WF, _, J, _, _ = kinematics(plant, state)
    v_WF = (J @ state[plant.num_positions():])[3:]
    for t in (0.99, 1.0, 1.7, 2.99, 3.0, 5.0):
        context.SetTime(t)
        wrench = system.GetOutputPort("wrench").Eval(context)
        if 1.0 <= t < 3.0:
            # The path 1.5 times faster from t = 1 s, written out.
            psi_h = 1.0 + 1.5 * (t - 1.0)
            w = 2 * math.pi * 0.1
            x_h = X_WF.translation() + [0.05 * math.sin(w * psi_h), 0, 0]
            v_h = np.array([1.5 * 0.05 * w * math.cos(w * psi_h), 0, 0])
            force = 500.0 * (x_h - p_WF) + 20.0 * (v_h - v_WF)
            expected = np.concatenate([np.zeros(3), force])
            assert np.abs(force).max() > 1.0
        else:
            expected = np.zeros(6)
        # Kinematics on two contexts, same Drake calls: round-off.
        np.testing.assert_allclose(wrench, expected, atol=1e-9, err_msg=t)
    # It depends on the robot: the state feeds through.
    assert system.HasDirectFeedthrough(
        system.GetInputPort("plant_state").get_index(),
        system.GetOutputPort("wrench").get_index())


# --------------------------------------------------------------------------
# The scenario keys
# --------------------------------------------------------------------------

# The new keys' ranges and the spring's rule (no wrenches) are checked with
# every other key's in test_scenario_reference.


def test_new_keys_round_trip_and_build_one_diagram_shape():
    text = ("law: psi_ddot\npsi_ddot_time_constant: 0.08\n"
            "controller: {mode: impedance, impedance: {stiffness_linear: "
            "[800, 900, 1000]}}\nhuman: {model: spring, speed: 2.0}\n")
    scenario = load_scenario(data=text)
    assert load_scenario(data=dump_scenario(scenario)) == scenario
    assert scenario.controller.impedance.stiffness()[3:].tolist() == [
        800.0, 900.0, 1000.0]
    # Every mode and human builds the same named systems and connections,
    # with no algebraic loop; only the controller block's kind changes.
    shapes = {}
    for mode in ("advancement", "time", "impedance"):
        for human in ("scripted", "spring"):
            loop = build_closed_loop(load_scenario(
                data=f"duration: 1\ncontroller: {{mode: {mode}}}\n"
                     f"human: {{model: {human}}}\n"))
            diagram = loop.diagram
            names = sorted(s.get_name() for s in diagram.GetSystems())
            kind = type(loop.system("controller")).__name__
            assert kind == ("ImpedanceController" if mode == "impedance"
                            else "Controller")
            shapes[mode, human] = (names, len(diagram.connection_map()))
    assert len({str(shape) for key, shape in shapes.items()
                if key[1] == "scripted"}) == 1
    assert len({str(shape) for key, shape in shapes.items()
                if key[1] == "spring"}) == 1
