"""Fixed-context checks of every LeafSystem against the paper's equations.

Each system is given fixed input values (``FixValue``) at a seeded, non-home
plant state with nonzero velocities, and its outputs or its one periodic
discrete update are compared with the paper's equations evaluated here, with
numpy and MultibodyPlant calls on a separate plant context. Nothing in
``trajadv_drake`` computes an expected value: the library's helpers
(``FrameTask.calc``, ``advancement_rate``, ``classify``,
``pose_error``, ``desired_acceleration``, ``control_torques``, ``lyapunov``,
``wrench_at``, ...) are what is under test. The ``task_terms`` that the
classifier and the controller read are the library's ``TaskTerms`` (checked
against independent calls first); their expected values use only the
independent ones.

Spatial vectors on ports are Drake's ``[angular; linear]``: a wrench is
``[tx, ty, tz, fx, fy, fz]``, a twist ``[wx, wy, wz, vx, vy, vz]``. The
paper's ``[linear; angular]`` appears only where a user writes it (YAML).

Equations (labels of the paper, Tirupachuri et al., RO-MAN 2019):
update-rule, trajectory-first/second-derivative, the classifier's
``alpha = xdot_d^T Omega f / ||xdot_d||``, normal-control-torques-compact,
control-objective-updated, lyapunov-function.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from pydrake.common.eigen_geometry import Quaternion
from pydrake.common.value import AbstractValue
from pydrake.math import RollPitchYaw, RotationMatrix
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import DiscreteDerivative

from trajadv_drake.method.controllers.controller import Controller
from trajadv_drake.method.core.advancement import Advancement
from trajadv_drake.method.core.classifier import Classifier
from trajadv_drake.method.core.config import Gains
from trajadv_drake.method.core.laws import advancement_rate
from trajadv_drake.method.core.path import Sinusoid
from trajadv_drake.method.core.reference import Reference
from trajadv_drake.method.tasks.frame_task import FrameTask
from trajadv_drake.method.tasks.masks import MASKS
from trajadv_drake.method.tasks.task import TaskTerms
from trajadv_drake.method.tasks.task_space import TaskSpace
from trajadv_drake.method.trajectory_advancement import _add_low_pass
from trajadv_drake.robots.icub_leg import FOOT, HOME, make_leg_plant
from trajadv_drake.runs.scenario import load_scenario
from trajadv_drake.world.applied_force import AppliedForce
from trajadv_drake.world.human import Human, Push

H = 0.001  # s, a control period; every system takes it as an argument
SEED = 20190

# Tolerances. The library and the test evaluate the same formulas in double
# precision, but in a different order and with different Drake calls (e.g.
# CalcMassMatrix against CalcMassMatrixViaInverseDynamics), so results agree
# to round-off: ~1e-15 relative for plain arithmetic, up to cond(A) * 1e-16
# after a linear solve.
SAME_ARITHMETIC = 1e-10  # relative; plain products and sums of O(1) terms
AFTER_SOLVE = 1e-8  # relative; through solves with M and Delta (cond(M) ~70,
#                     cond(Delta) ~140 at the test state): 1e-8 leaves a
#                     wide margin above cond * 1e-16 yet catches any wrong term.


# --------------------------------------------------------------------------
# Fixtures and independent reference computations
# --------------------------------------------------------------------------

@pytest.fixture(scope="module")
def plant():
    """The discrete leg plant that the systems use (as in the closed loop)."""
    return make_leg_plant(time_step=H)


@pytest.fixture(scope="module")
def continuous_plant():
    """The same leg, continuous: its EvalTimeDerivatives is the physics."""
    return make_leg_plant(time_step=0.0)


@pytest.fixture(scope="module")
def state(plant):
    """A seeded non-home state: q = home + offsets up to 0.15 rad, v != 0."""
    rng = np.random.default_rng(SEED)
    q = np.asarray(HOME) + rng.uniform(-0.15, 0.15, plant.num_positions())
    v = rng.uniform(-0.6, 0.6, plant.num_velocities())
    return np.concatenate([q, v])


def task_space_terms(plant, state) -> TaskTerms:
    """The ``task_terms`` output of a TaskSpace at ``state`` (the systems' input)."""
    system = TaskSpace(FrameTask(plant, plant.GetFrameByName(FOOT)))
    context = system.CreateDefaultContext()
    system.GetInputPort("plant_state").FixValue(context, state)
    return system.GetOutputPort("task_terms").Eval(context)


@pytest.fixture(scope="module")
def terms(plant, state) -> TaskTerms:
    return task_space_terms(plant, state)


def _damping(plant) -> np.ndarray:
    """Per-velocity viscous damping, read joint by joint from the model."""
    d = np.zeros(plant.num_velocities())
    for index in plant.GetJointIndices():
        joint = plant.get_joint(index)
        if joint.num_velocities() == 1:
            d[joint.velocity_start()] = joint.default_damping()
    return d


@dataclasses.dataclass
class Expected:
    """Terms of eq. equations-of-motion at one state, computed in the test."""

    q: np.ndarray
    v: np.ndarray
    p_WF: np.ndarray
    R_WF: np.ndarray
    J: np.ndarray
    Jdot_v: np.ndarray
    M: np.ndarray
    h: np.ndarray
    B: np.ndarray

    @property
    def twist(self) -> np.ndarray:
        return self.J @ self.v

    @property
    def Minv(self) -> np.ndarray:
        return np.linalg.inv(self.M)

    @property
    def Omega(self) -> np.ndarray:
        return self.J @ self.Minv @ self.J.T

    @property
    def Delta(self) -> np.ndarray:
        return self.J @ self.Minv @ self.B

    @property
    def Lambda(self) -> np.ndarray:
        return self.J @ self.Minv @ self.h - self.Jdot_v


def expected_terms(plant, state) -> Expected:
    """M, J, Jdot v, h = C v - tau_g + damping v, foot pose, on a new context."""
    context = plant.CreateDefaultContext()
    plant.SetPositionsAndVelocities(context, state)
    nq = plant.num_positions()
    foot = plant.GetFrameByName(FOOT)
    world = plant.world_frame()
    X_WF = plant.CalcRelativeTransform(context, world, foot)
    J = plant.CalcJacobianSpatialVelocity(
        context, JacobianWrtVariable.kV, foot, np.zeros(3), world, world)
    Jdot_v = plant.CalcBiasSpatialAcceleration(
        context, JacobianWrtVariable.kV, foot, np.zeros(3), world,
        world).get_coeffs()
    v = np.asarray(state[nq:], dtype=float)
    h = (plant.CalcBiasTerm(context) - plant.CalcGravityGeneralizedForces(context)
         + _damping(plant) * v)
    return Expected(
        q=np.asarray(state[:nq], dtype=float), v=v,
        p_WF=X_WF.translation().copy(), R_WF=X_WF.rotation().matrix().copy(),
        J=J, Jdot_v=Jdot_v, M=plant.CalcMassMatrixViaInverseDynamics(context),
        h=h, B=plant.MakeActuationMatrix())


def rotation_log(R: np.ndarray) -> np.ndarray:
    """The rotation vector of R (angle < pi), from its skew part, in numpy."""
    angle = math.acos(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0))
    vee = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0],
                          R[1, 0] - R[0, 1]])
    if angle < 1e-12:
        return vee
    return angle / math.sin(angle) * vee


def paper_to_drake_by_hand(w) -> np.ndarray:
    """[fx, fy, fz, tx, ty, tz] -> [tx, ty, tz, fx, fy, fz], written out."""
    fx, fy, fz, tx, ty, tz = w
    return np.array([tx, ty, tz, fx, fy, fz], dtype=float)


def step(system, context):
    """One periodic discrete update, written back into the context."""
    values = system.EvalUniquePeriodicDiscreteUpdate(context).Clone()
    context.SetDiscreteState(values)
    context.SetTime(context.get_time() + H)


def assert_no_feedthrough(system, output_names):
    for name in output_names:
        out = system.GetOutputPort(name).get_index()
        for i in range(system.num_input_ports()):
            assert not system.HasDirectFeedthrough(i, out), (
                f"{system.get_input_port(i).get_name()} -> {name}")


# Drake-order gains with distinct entries, so a swapped half is caught.
KP = np.array([310.0, 320.0, 330.0, 410.0, 420.0, 430.0])
KD = np.array([31.0, 32.0, 33.0, 41.0, 42.0, 43.0])
LINEAR = [3, 4, 5]  # a position task's rows, [angular; linear]


def make_gains(**changes) -> Gains:
    """``Gains`` whose kp(), kd() are KP, KD: angular halves first in Drake order."""
    gains = Gains(kp_angular=list(KP[:3]), kp_linear=list(KP[3:]),
                  kd_angular=list(KD[:3]), kd_linear=list(KD[3:]),
                  torque_limit=1e6)  # 1e6 N m: never saturates
    return dataclasses.replace(gains, **changes)


# --------------------------------------------------------------------------
# 0. TaskSpace: the terms that the advancement, classifier and controller read
# --------------------------------------------------------------------------

def _assert_terms_match(terms: TaskTerms, ref: Expected):
    # Same Drake kinematics: agreement to round-off.
    np.testing.assert_array_equal(terms.q, ref.q)
    np.testing.assert_array_equal(terms.v, ref.v)
    np.testing.assert_allclose(terms.position, ref.p_WF, atol=1e-12)
    np.testing.assert_allclose(terms.rotation, ref.R_WF, atol=1e-12)
    np.testing.assert_allclose(terms.J, ref.J, atol=1e-12)
    np.testing.assert_allclose(terms.twist, ref.J @ ref.v, atol=1e-12)
    np.testing.assert_allclose(terms.Jdot_v, ref.Jdot_v, atol=1e-12)
    # M by two algorithms (CRB vs inverse dynamics): round-off of O(1) sums.
    np.testing.assert_allclose(terms.M, ref.M, rtol=SAME_ARITHMETIC,
                               atol=SAME_ARITHMETIC * np.abs(ref.M).max())
    np.testing.assert_allclose(terms.h, ref.h, atol=1e-10)
    np.testing.assert_array_equal(terms.B, ref.B)
    # The task-space terms go through a solve with M: 1e-8 relative to scale.
    for name in ("Delta", "Omega", "Lambda"):
        got, expected = getattr(terms, name), getattr(ref, name)
        np.testing.assert_allclose(
            got, expected, rtol=AFTER_SOLVE,
            atol=AFTER_SOLVE * np.abs(expected).max(), err_msg=name)


def test_task_space_terms_match_plant(plant, state):
    """TaskSpace's outputs (read by three systems) against independent calls."""
    frame = plant.GetFrameByName(FOOT)
    system = TaskSpace(FrameTask(plant, frame))
    context = system.CreateDefaultContext()
    system.GetInputPort("plant_state").FixValue(context, state)
    terms = system.GetOutputPort("task_terms").Eval(context)
    assert isinstance(terms, TaskTerms)
    ref = expected_terms(plant, state)
    _assert_terms_match(terms, ref)
    np.testing.assert_allclose(system.GetOutputPort("twist").Eval(context),
                               ref.J @ ref.v, atol=1e-12)
    assert np.abs(_damping(plant)).max() > 0  # the damping term is exercised
    assert np.abs(ref.v).min() > 1e-3  # and the velocity terms
    # A new plant_state invalidates the cached plant context and terms.
    other = state + np.concatenate([np.full(6, 0.05), np.full(6, -0.2)])
    system.GetInputPort("plant_state").FixValue(context, other)
    ref_other = expected_terms(plant, other)
    _assert_terms_match(system.GetOutputPort("task_terms").Eval(context),
                        ref_other)
    np.testing.assert_allclose(system.GetOutputPort("twist").Eval(context),
                               ref_other.J @ ref_other.v, atol=1e-12)
    assert np.abs(ref_other.J @ ref_other.v - ref.J @ ref.v).max() > 1e-2
    # The calculator alone, on a plant context, gives the same terms.
    plant_context = plant.CreateDefaultContext()
    plant.SetPositionsAndVelocities(plant_context, state)
    _assert_terms_match(FrameTask(plant, frame).calc(plant_context),
                        ref)
    _assert_terms_match(system.task.calc(plant_context), ref)


# --------------------------------------------------------------------------
# 1. The advancement law (eq. update-rule) and the Advancement system
# --------------------------------------------------------------------------

D_PSI = np.array([0.0, 0.0, 0.0, 0.0314, 0.0, 0.0])  # [ang; lin], 2 pi f A


def test_rate_clamps_at_one_when_pushed_against_motion():
    xdot = np.array([0.1, -0.2, 0.05, -0.02, 0.01, 0.03])  # vx < 0
    assert advancement_rate(xdot, D_PSI, psi_dot_upper=10.0,
                            regularization=0.0) == 1.0
    assert advancement_rate(xdot, D_PSI, psi_dot_upper=10.0,
                            regularization=1e-4) == 1.0


def test_rate_clamps_at_upper_bound_for_large_along_path_velocity():
    xdot = 50.0 * D_PSI + np.array([0.3, 0, 0, 0, 0.2, -0.1])
    assert advancement_rate(xdot, D_PSI, psi_dot_upper=10.0,
                            regularization=0.0) == 10.0
    assert advancement_rate(xdot, D_PSI, psi_dot_upper=7.5,
                            regularization=1e-4) == 7.5


@pytest.mark.parametrize("reg", [0.0, 1e-5, 1e-4, 3e-4])
def test_rate_interior_value_and_regularization(reg):
    rng = np.random.default_rng(SEED + 1)
    d = rng.normal(size=6) * 0.05
    # xdot = 4 d + a part perpendicular to d, which must not matter.
    perpendicular = rng.normal(size=6)
    perpendicular -= (perpendicular @ d) / (d @ d) * d
    xdot = 4.0 * d + perpendicular
    expected = float(xdot @ d) / (float(d @ d) + reg)
    assert 1.0 < expected < 10.0  # the interior branch
    got = advancement_rate(xdot, d, psi_dot_upper=10.0, regularization=reg)
    # The same few flops: round-off only.
    assert got == pytest.approx(expected, rel=1e-12)
    # The closed form psi_dot r / (r + reg), r = ||d||^2, with psi_dot = 4.
    r = float(d @ d)
    assert got == pytest.approx(4.0 * r / (r + reg), rel=1e-12)
    if reg > 0:
        assert got < 4.0  # regularization lowers the ratio


def test_rate_at_turning_point_is_one_not_nan():
    xdot = np.array([0.1, 0.0, -0.2, 0.05, 0.01, 0.0])
    zero = np.zeros(6)
    for reg in (0.0, 1e-4):
        got = advancement_rate(xdot, zero, psi_dot_upper=10.0,
                               regularization=reg)
        assert got == 1.0 and not math.isnan(got)


ASSISTING = np.array([0.0, 0.0, 0.0, 0.4, 0.0, 0.0])  # a nonzero correction
ADV_UPPER, ADV_REG = 10.0, 1e-5  # psi_dot_upper, regularization (m^2)


def _advancement_case(plant, state, k):
    """A foot twist of k d_psi x_d(psi0) plus sideways motion.

    Returns (xdot, d_psi x_d(psi0), psi0, expected psi_dot of eq. update-rule):
    d_psi x_d of the paper's sinusoid along x, written out here, and xdot the
    foot's twist J v at a plant state with the joint velocities that give it.
    """
    amplitude, frequency = 0.05, 0.1
    psi0 = 1.3
    omega = 2 * np.pi * frequency
    d = np.zeros(6)
    d[3] = amplitude * omega * np.cos(omega * psi0)  # d_psi x_d along x
    twist = k * d + np.array([0.05, -0.04, 0.03, 0.0, 0.02, -0.03])
    home = expected_terms(plant, state)
    v = np.linalg.solve(home.J, twist)
    x = np.concatenate([state[:plant.num_positions()], v])
    ref = expected_terms(plant, x)
    xdot = ref.J @ ref.v  # the foot's twist, independently
    ratio = float(xdot @ d) / (float(d @ d) + ADV_REG)
    return xdot, d, psi0, min(ADV_UPPER, max(1.0, ratio))


def _advance_once(xdot, d, psi0, correction, **kwargs):
    system = Advancement(period=H, psi_dot_upper=ADV_UPPER,
                         regularization=ADV_REG, **kwargs)
    context = system.CreateDefaultContext()
    # Initial state [psi, psi_dot] = [0, 1] is the documented start.
    assert system.GetOutputPort("psi").Eval(context)[0] == 0.0
    assert system.GetOutputPort("psi_dot").Eval(context)[0] == 1.0
    context.SetDiscreteState(0, [psi0])
    system.GetInputPort("xdot").FixValue(context, xdot)
    system.GetInputPort("d_psi_x_d").FixValue(context, d)
    system.GetInputPort("correction").FixValue(context, correction)
    step(system, context)
    return (system.GetOutputPort("psi").Eval(context)[0],
            system.GetOutputPort("psi_dot").Eval(context)[0])


@pytest.mark.parametrize("gate", [True, False])
@pytest.mark.parametrize("k, expected_branch", [
    (-2.0, "lower"),  # foot moving against the path: psi_dot = 1
    (3.7, "interior"),
    (60.0, "upper"),
])
def test_advancement_update(plant, state, k, expected_branch, gate):
    """psi_{k+1} = psi_k + h psi_dot, psi_dot from xdot and d_psi x_d.

    With a nonzero correction the gate is open, so the gated and the literal
    (gate=False) law agree.
    """
    xdot, d, psi0, expected_psi_dot = _advancement_case(plant, state, k)
    branch = ("lower" if expected_psi_dot == 1.0 else
              "upper" if expected_psi_dot == ADV_UPPER else "interior")
    assert branch == expected_branch
    psi, psi_dot = _advance_once(xdot, d, psi0, ASSISTING, gate=gate)
    # The same 6-term dot products on the same inputs: round-off only.
    assert psi_dot == pytest.approx(expected_psi_dot, rel=1e-9)
    assert psi == pytest.approx(psi0 + H * expected_psi_dot, rel=1e-12)


def test_advancement_gate_closed_without_correction(plant, state):
    """No correction (agnostic or no wrench): psi_dot = 1 whatever xdot is.

    The literal law (gate=False) still advances at the same inputs.
    """
    xdot, d, psi0, literal = _advancement_case(plant, state, 3.7)
    assert literal > 3.0
    psi, psi_dot = _advance_once(xdot, d, psi0, np.zeros(6), gate=True)
    assert psi_dot == 1.0
    assert psi == pytest.approx(psi0 + H, rel=1e-12)
    _, psi_dot = _advance_once(xdot, d, psi0, np.zeros(6), gate=False)
    assert psi_dot == pytest.approx(literal, rel=1e-9)


def test_advancement_outputs_do_not_feed_through():
    system = Advancement(period=H, psi_dot_upper=10.0, regularization=1e-4)
    assert_no_feedthrough(system, ["psi", "psi_dot"])
    assert system.GetUniquePeriodicDiscreteUpdateAttribute().period_sec() == H


# --------------------------------------------------------------------------
# 2. psi_ddot: Drake's DiscreteDerivative (the one-step-delayed difference)
#    and method._add_low_pass's optional first-order filter
# --------------------------------------------------------------------------

PSI_DOT_SEQUENCE = [1.0, 1.0, 1.3, 2.1, 2.6, 1.7, 1.0, 4.0, 4.0, 1.2]


def _psi_ddot_diagram(cutoff: float):
    """DiscreteDerivative(1, H), then the low-pass if cutoff > 0, as the method
    wires them; input ``psi_dot``, output ``psi_ddot``."""
    builder = DiagramBuilder()
    derivative = builder.AddSystem(DiscreteDerivative(1, H))
    psi_ddot = derivative.get_output_port()
    if cutoff > 0:
        psi_ddot = _add_low_pass(builder, psi_ddot, cutoff, H)
    builder.ExportInput(derivative.get_input_port(), "psi_dot")
    builder.ExportOutput(psi_ddot, "psi_ddot")
    return builder.Build()


def _run_delay(system):
    """Feeds the sequence, one value per update; returns output at each step.

    outputs[k] is the output at step k, i.e. after k updates; the input at
    step k is psi_dot_k = PSI_DOT_SEQUENCE[k].
    """
    context = system.CreateDefaultContext()
    port = system.get_input_port(0)
    out = system.get_output_port(0)
    outputs = [out.Eval(context)[0]]
    for psi_dot in PSI_DOT_SEQUENCE:
        port.FixValue(context, [psi_dot])
        # The output reads only state: the new input is not seen yet.
        assert out.Eval(context)[0] == outputs[-1]
        step(system, context)
        outputs.append(out.Eval(context)[0])
    return outputs


@pytest.mark.parametrize("leaf", [True, False], ids=["leaf", "diagram"])
def test_psi_ddot_delay_without_filter(leaf):
    system = DiscreteDerivative(1, H) if leaf else _psi_ddot_diagram(0.0)
    outputs = _run_delay(system)
    # The first two inputs are 1: Drake's suppressed initial transient (zero
    # output until two samples are taken) is then the same as a history
    # starting at rest, psi_dot = 1 (the advancement's initial state).
    assert PSI_DOT_SEQUENCE[:2] == [1.0, 1.0]
    history = [1.0] + PSI_DOT_SEQUENCE
    assert outputs[0] == 0.0
    for k in range(1, len(outputs)):
        # (psi_dot_{k-1} - psi_dot_{k-2}) / h, with psi_dot_{-1} = 1.
        expected = (history[k] - history[k - 1]) / H
        # One subtraction and division: round-off of 1/h-scaled numbers.
        assert outputs[k] == pytest.approx(expected, rel=1e-12, abs=1e-9)
    assert max(abs(o) for o in outputs) > 100  # nontrivial sequence


@pytest.mark.parametrize("cutoff", [5.0, 40.0])
def test_psi_ddot_delay_with_low_pass(cutoff):
    diagram = _psi_ddot_diagram(cutoff)
    outputs = _run_delay(diagram)
    a = 1.0 - np.exp(-2.0 * np.pi * cutoff * H)
    # The filter is the documented LinearSystem, named for the diagrams.
    low_pass = diagram.GetSubsystemByName("psi_ddot_filter")
    for matrix, value in (("A", 1 - a), ("B", a), ("C", 1 - a), ("D", a)):
        np.testing.assert_allclose(getattr(low_pass, matrix)(), [[value]],
                                   rtol=1e-15, err_msg=matrix)
    assert low_pass.time_period() == H
    history = [1.0] + PSI_DOT_SEQUENCE
    y = 0.0
    for k in range(1, len(outputs)):
        raw = (history[k] - history[k - 1]) / H
        y = y + a * (raw - y)
        # A few flops per step over 10 steps: round-off only.
        assert outputs[k] == pytest.approx(y, rel=1e-12, abs=1e-9)
    # The filter actually filters: its output differs from the raw difference.
    raw_last = (history[-1] - history[-2]) / H
    assert abs(outputs[-1] - raw_last) > 1.0


def test_psi_ddot_delay_does_not_feed_through():
    derivative = DiscreteDerivative(1, H)
    assert derivative.suppress_initial_transient()  # the default, relied on
    assert derivative.GetUniquePeriodicDiscreteUpdateAttribute().period_sec() == H
    assert_no_feedthrough(derivative, ["dudt"])
    # The low-pass has D = a, but reads the derivative's state: the pair has
    # no feedthrough either.
    diagram = _psi_ddot_diagram(5.0)
    assert_no_feedthrough(diagram, ["psi_ddot"])


# --------------------------------------------------------------------------
# 3. Reference: eqs. trajectory-first/second-derivative
# --------------------------------------------------------------------------

@pytest.mark.parametrize("axis", ["x", "y", "z"])
def test_reference_outputs(axis):
    center = np.array([0.02, -0.07, -0.45])
    R_WD = RollPitchYaw(0.3, -0.2, 0.5).ToRotationMatrix().matrix()
    A, f = 0.05, 0.1
    path = Sinusoid(center, R_WD, axis=axis, amplitude=A, frequency=f)
    system = Reference(path)
    context = system.CreateDefaultContext()
    psi, psi_dot, psi_ddot = 2.7, 1.8, -35.0
    system.GetInputPort("psi").FixValue(context, [psi])
    system.GetInputPort("psi_dot").FixValue(context, [psi_dot])
    system.GetInputPort("psi_ddot").FixValue(context, [psi_ddot])

    e = np.zeros(3)
    e["xyz".index(axis)] = 1.0
    w = 2 * np.pi * f
    p = center + A * np.sin(w * psi) * e
    d1 = np.concatenate([np.zeros(3), A * w * np.cos(w * psi) * e])
    d2 = np.concatenate([np.zeros(3), -A * w**2 * np.sin(w * psi) * e])
    x_d = system.GetOutputPort("x_d").Eval(context)
    xdot_d = system.GetOutputPort("xdot_d").Eval(context)
    xddot_d = system.GetOutputPort("xddot_d").Eval(context)
    d_psi_x_d = system.GetOutputPort("d_psi_x_d").Eval(context)
    # Same closed-form expressions: round-off only.
    np.testing.assert_allclose(x_d[4:], p, atol=1e-14)
    np.testing.assert_allclose(xdot_d, d1 * psi_dot, atol=1e-14)
    np.testing.assert_allclose(xddot_d, d2 * psi_dot**2 + d1 * psi_ddot,
                               atol=1e-13)
    np.testing.assert_allclose(d_psi_x_d, d1, atol=1e-14)
    assert abs(xddot_d["xyz".index(axis) + 3]) > 0.05  # nontrivial
    assert abs(d_psi_x_d["xyz".index(axis) + 3]) > 1e-3  # nontrivial (3.9e-3)
    # The pose's quaternion (w, x, y, z) is the held rotation.
    quaternion = x_d[:4]
    assert np.linalg.norm(quaternion) == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_allclose(
        RotationMatrix(Quaternion(quaternion)).matrix(), R_WD, atol=1e-12)
    # A new psi invalidates the cached path point.
    system.GetInputPort("psi").FixValue(context, [psi + 1.0])
    d1_next = np.concatenate([np.zeros(3), A * w * np.cos(w * (psi + 1.0)) * e])
    np.testing.assert_allclose(system.GetOutputPort("d_psi_x_d").Eval(context),
                               d1_next, atol=1e-14)
    assert np.abs(d1_next - d1).max() > 1e-3


def test_path_derivatives_by_finite_differences():
    R_WD = RollPitchYaw(0.1, 0.2, -0.3).ToRotationMatrix().matrix()
    path = Sinusoid(np.array([0.1, 0.0, -0.5]), R_WD, axis="y",
                    amplitude=0.08, frequency=0.35)
    eps = 1e-5
    for psi in (0.0, 0.4, 1.1, 2.9):
        point, plus, minus = (path.evaluate(psi + s) for s in (0.0, eps, -eps))
        fd1 = (plus.position - minus.position) / (2 * eps)
        fd2 = (plus.d_psi[3:] - minus.d_psi[3:]) / (2 * eps)
        # Central difference: truncation A w^3 eps^2 / 6 ~ 1e-10, round-off
        # 1e-16 / eps ~ 1e-11; 1e-8 is far above both, far below the values.
        np.testing.assert_allclose(point.d_psi[3:], fd1, atol=1e-8)
        np.testing.assert_allclose(point.d_psi2[3:], fd2, atol=1e-8)
        np.testing.assert_array_equal(point.d_psi[:3], 0.0)  # orientation held
        np.testing.assert_array_equal(point.d_psi2[:3], 0.0)
        np.testing.assert_allclose(
            RotationMatrix(Quaternion(point.quaternion)).matrix(), R_WD,
            atol=1e-12)


# --------------------------------------------------------------------------
# 4. Classifier: alpha = xdot_d^T Omega f / ||xdot_d||
# --------------------------------------------------------------------------

def _classify_context(terms, wrench, xdot_d, **kwargs):
    system = Classifier(**{"alpha_min": 0.0, **kwargs})  # the paper's: no dead band
    context = system.CreateDefaultContext()
    system.GetInputPort("task_terms").FixValue(context,
                                               AbstractValue.Make(terms))
    system.GetInputPort("wrench_measured").FixValue(context, wrench)
    system.GetInputPort("xdot_d").FixValue(context, xdot_d)
    alpha = system.GetOutputPort("alpha").Eval(context)[0]
    correction = system.GetOutputPort("correction").Eval(context).copy()
    return alpha, correction


def test_classifier_general_wrench(plant, terms, state):
    ref = expected_terms(plant, state)
    wrench = np.array([0.4, -0.3, 0.2, 6.0, -3.0, 8.0])  # [t; f], Drake order
    xdot_d = np.array([0.02, -0.01, 0.03, 0.025, 0.01, -0.015])
    omega_f = ref.Omega @ wrench
    expected = float(xdot_d @ omega_f) / np.linalg.norm(xdot_d)
    # The wrench is chosen assistive at this state, so that the correction
    # below is checked against a nonzero value.
    assert expected > 0
    alpha, correction = _classify_context(terms, wrench, xdot_d)
    # Through one solve with M (cond ~70): 1e-8 relative.
    assert alpha == pytest.approx(expected, rel=AFTER_SOLVE)
    np.testing.assert_allclose(
        correction, expected * xdot_d / np.linalg.norm(xdot_d),
        rtol=AFTER_SOLVE, atol=AFTER_SOLVE * abs(expected))
    # The opposite wrench flips alpha, and is agnostic: exactly no correction.
    alpha_neg, correction_neg = _classify_context(terms, -wrench, xdot_d)
    assert alpha_neg == pytest.approx(-expected, rel=AFTER_SOLVE)
    np.testing.assert_array_equal(correction_neg, np.zeros(6))


def test_classifier_x_push_along_x_motion_is_assistive(plant, terms, state):
    ref = expected_terms(plant, state)
    paper_wrench = [10.0, 0, 0, 0, 0, 0]  # +x force, the paper's order
    wrench = paper_to_drake_by_hand(paper_wrench)
    xdot_d = np.array([0, 0, 0, 0.0314, 0, 0])  # +x motion
    alpha, correction = _classify_context(terms, wrench, xdot_d)
    # Omega is positive definite, so a push along the motion has alpha > 0,
    # and here alpha = 10 Omega[vx, vx].
    assert alpha > 0
    assert alpha == pytest.approx(10.0 * ref.Omega[3, 3], rel=AFTER_SOLVE)
    expected = np.zeros(6)
    expected[3] = alpha  # correction = alpha * e_x, along xdot_d
    np.testing.assert_allclose(correction, expected, atol=1e-12 * alpha)


def test_classifier_push_against_motion_gives_zero_correction(
        plant, terms, state):
    ref = expected_terms(plant, state)
    wrench = paper_to_drake_by_hand([-10.0, 2.0, 0, 0, 0, 0])
    xdot_d = np.array([0, 0, 0, 0.0314, 0, 0])
    alpha, correction = _classify_context(terms, wrench, xdot_d)
    expected = float(xdot_d @ ref.Omega @ wrench) / np.linalg.norm(xdot_d)
    assert expected < 0
    assert alpha == pytest.approx(expected, rel=AFTER_SOLVE)
    np.testing.assert_array_equal(correction, np.zeros(6))  # exactly zero


def test_classifier_dead_band(plant, terms, state):
    """With alpha_min > 0: correction (alpha - alpha_min) xdot_d/||xdot_d||
    above the band, exactly zero inside it; alpha itself is unchanged."""
    ref = expected_terms(plant, state)
    xdot_d = np.array([0, 0, 0, 0.0314, 0, 0])
    wrench = paper_to_drake_by_hand([10.0, 0, 0, 0, 0, 0])
    alpha_expected = 10.0 * ref.Omega[3, 3]
    for alpha_min in (0.5 * alpha_expected, 2.0 * alpha_expected):
        alpha, correction = _classify_context(terms, wrench, xdot_d,
                                              alpha_min=alpha_min)
        assert alpha == pytest.approx(alpha_expected, rel=AFTER_SOLVE)
        expected = np.zeros(6)
        expected[3] = max(alpha_expected - alpha_min, 0.0)
        np.testing.assert_allclose(correction, expected,
                                   atol=AFTER_SOLVE * alpha_expected)
        if alpha_min > alpha_expected:
            np.testing.assert_array_equal(correction, 0.0)
        else:
            assert correction[3] > 0.4 * alpha_expected


def test_classifier_noise_band(plant, terms, state):
    """With a stated noise s: the correction is alpha - b^2/alpha - alpha_min
    (when positive) along u, b = 4 sigma_alpha, sigma_alpha^2 =
    u^T Omega diag(s^2) Omega^T u, the variance of u^T Omega n."""
    ref = expected_terms(plant, state)
    xdot_d = np.array([0.01, 0.0, -0.02, 0.0314, 0.01, 0.0])
    u = xdot_d / np.linalg.norm(xdot_d)
    noise_std = np.array([0.03, 0.03, 0.03, 1.0, 1.0, 1.0])  # [t; f]
    sigma = math.sqrt(u @ ref.Omega @ np.diag(noise_std**2) @ ref.Omega.T @ u)
    # A Monte Carlo check of that variance: 40,000 samples know the std to
    # 1/sqrt(2 n) = 0.35 %; 5 of those.
    n = np.random.default_rng(1).standard_normal((40_000, 6)) * noise_std
    assert (n @ ref.Omega.T @ u).std() == pytest.approx(sigma, rel=0.018)
    b = 4 * sigma
    wrench = paper_to_drake_by_hand([20.0, 0, 0, 0, 0, 0])
    alpha_expected = float(u @ ref.Omega @ wrench)
    assert alpha_expected > b > 0.1  # well above the noise, in its units
    for alpha_min in (0.0, 0.1, 0.2 * alpha_expected):
        alpha, correction = _classify_context(
            terms, wrench, xdot_d, alpha_min=alpha_min, noise_std=noise_std)
        assert alpha == pytest.approx(alpha_expected, rel=AFTER_SOLVE)
        expected = alpha_expected - b * b / alpha_expected - alpha_min
        assert expected > 0
        np.testing.assert_allclose(correction, expected * u,
                                   atol=AFTER_SOLVE * alpha_expected)
    # Pushes within the band, or whose garrote is below alpha_min: exactly
    # no correction.
    for scale, alpha_min in ((0.99 * b / alpha_expected, 0.0),
                             (1.1 * b / alpha_expected, 0.3 * b)):
        alpha, correction = _classify_context(
            terms, scale * wrench, xdot_d, alpha_min=alpha_min,
            noise_std=noise_std)
        assert alpha > alpha_min and alpha - b * b / alpha < alpha_min
        np.testing.assert_array_equal(correction, 0.0)


def test_classifier_zero_desired_velocity(terms):
    wrench = paper_to_drake_by_hand([10.0, 0, 0, 0, 0, 0])
    alpha, correction = _classify_context(terms, wrench, np.zeros(6))
    assert not np.isnan(alpha) and not np.isnan(correction).any()
    np.testing.assert_array_equal(correction, np.zeros(6))


# --------------------------------------------------------------------------
# 5. Controller: eq. normal-control-torques-compact, xddot* of eq.
#    control-objective-updated
# --------------------------------------------------------------------------

@dataclasses.dataclass
class ControllerCase:
    x_d: np.ndarray  # [qw, qx, qy, qz, x, y, z]
    R_WD: np.ndarray
    p_WD: np.ndarray
    xdot_d: np.ndarray
    xddot_d: np.ndarray
    correction: np.ndarray
    wrench: np.ndarray


@pytest.fixture(scope="module")
def case(plant, state) -> ControllerCase:
    """Inputs a little off the current foot pose and motion."""
    ref = expected_terms(plant, state)
    R_err = RollPitchYaw(0.02, -0.015, 0.03).ToRotationMatrix().matrix()
    R_WD = R_err.T @ ref.R_WF  # so that R_WF R_WD^T = R_err
    p_WD = ref.p_WF - np.array([0.006, -0.004, 0.003])
    quaternion = RotationMatrix(R_WD).ToQuaternion().wxyz()
    return ControllerCase(
        x_d=np.concatenate([quaternion, p_WD]), R_WD=R_WD, p_WD=p_WD,
        xdot_d=np.array([0.05, -0.03, 0.02, 0.031, -0.01, 0.02]),
        xddot_d=np.array([0.3, 0.1, -0.2, -0.05, 0.04, 0.12]),
        correction=np.array([0.0, 0.0, 0.0, 0.4, 0.0, 0.0]),
        wrench=np.array([0.3, -0.2, 0.1, 5.0, -3.0, 8.0]))


def pose_error_expected(ref: Expected, c: ControllerCase) -> np.ndarray:
    return np.concatenate([rotation_log(ref.R_WF @ c.R_WD.T), ref.p_WF - c.p_WD])


def xddot_star_expected(ref: Expected, c: ControllerCase, kp, kd) -> np.ndarray:
    return (c.xddot_d - kd * (ref.J @ ref.v - c.xdot_d)
            - kp * pose_error_expected(ref, c) + c.correction)


def _controller_context(gains, terms, c: ControllerCase, posture=HOME,
                        rows=range(6)):
    system = Controller(gains, actuation=np.eye(6), rows=rows,
                        posture=np.asarray(posture))
    context = system.CreateDefaultContext()
    system.GetInputPort("task_terms").FixValue(context,
                                               AbstractValue.Make(terms))
    fix = {"x_d": c.x_d, "xdot_d": c.xdot_d, "xddot_d": c.xddot_d,
           "correction": c.correction, "wrench_measured": c.wrench}
    for name, value in fix.items():
        system.GetInputPort(name).FixValue(context, value)
    return system, context


def _controller_tau(gains, terms, c, posture=HOME, rows=range(6)):
    system, context = _controller_context(gains, terms, c, posture, rows)
    return system.GetOutputPort("tau_commanded").Eval(context).copy()


def _physical_task_acceleration(continuous_plant, state, tau, wrench):
    """J vdot + Jdot v from the continuous plant's own dynamics.

    tau on the actuation port and the wrench as an ExternallyAppliedSpatialForce
    on r_foot at its origin, world-expressed; vdot from EvalTimeDerivatives.
    """
    plant = continuous_plant
    context = plant.CreateDefaultContext()
    plant.SetPositionsAndVelocities(context, state)
    plant.get_actuation_input_port().FixValue(context, tau)
    force = ExternallyAppliedSpatialForce()
    force.body_index = plant.GetBodyByName(FOOT).index()
    force.p_BoBq_B = np.zeros(3)
    force.F_Bq_W = SpatialForce(tau=wrench[:3], f=wrench[3:])
    plant.get_applied_spatial_force_input_port().FixValue(context, [force])
    derivatives = plant.EvalTimeDerivatives(context).CopyToVector()
    vdot = derivatives[plant.num_positions():]
    ref = expected_terms(plant, state)
    return ref.J @ vdot + ref.Jdot_v, vdot


def test_controller_pose_task_torques(plant, continuous_plant, terms, state,
                                      case):
    gains = make_gains()
    ref = expected_terms(plant, state)
    xddot_star = xddot_star_expected(ref, case, KP, KD)
    Minv = ref.Minv
    Delta = ref.J @ Minv @ ref.B
    rhs = (xddot_star - ref.J @ Minv @ ref.J.T @ case.wrench
           + ref.J @ Minv @ ref.h - ref.Jdot_v)
    expected_tau = np.linalg.solve(Delta, rhs)

    tau = _controller_tau(gains, terms, case)
    # Solves with M and Delta: 1e-8 relative to the torque scale.
    np.testing.assert_allclose(tau, expected_tau, rtol=AFTER_SOLVE,
                               atol=AFTER_SOLVE * np.abs(expected_tau).max())
    assert np.abs(tau).max() < gains.torque_limit  # nothing clipped
    # Every term is exercised: the pose error, the velocity error, the wrench.
    assert np.abs(pose_error_expected(ref, case)).min() > 1e-3
    assert np.abs(expected_tau).max() > 1.0

    # Physics: in the leg's own (continuous) dynamics with the same wrench,
    # these torques give the commanded task acceleration: the controller
    # cancels Omega f and Lambda, so J vdot + Jdot v = xddot*.
    achieved, vdot = _physical_task_acceleration(continuous_plant, state, tau,
                                                 case.wrench)
    np.testing.assert_allclose(
        vdot, Minv @ (ref.B @ tau + ref.J.T @ case.wrench - ref.h),
        atol=1e-8 * np.abs(vdot).max())  # two solves with M
    np.testing.assert_allclose(achieved, xddot_star, atol=1e-8)  # solves, O(1-10)


def test_controller_saturation(terms, case):
    free = _controller_tau(make_gains(), terms, case)
    magnitudes = np.sort(np.abs(free))
    # A limit between the 3rd and 4th largest |tau|: 3 joints clip, 3 do not,
    # none within round-off of the limit.
    limit = 0.5 * (magnitudes[2] + magnitudes[3])
    assert magnitudes[3] - magnitudes[2] > 1e-3
    tau = _controller_tau(make_gains(torque_limit=limit), terms, case)
    np.testing.assert_allclose(tau, np.clip(free, -limit, limit), rtol=1e-12)
    # The clipped joints sit exactly at the limit (how the log finds them),
    # the others strictly inside it.
    at_limit = np.abs(tau) == limit
    np.testing.assert_array_equal(at_limit, np.abs(free) > limit)
    assert at_limit.sum() == 3


def test_controller_position_task(plant, continuous_plant, terms, state, case):
    damping = 1e-6
    gains = make_gains(pinv_damping=damping)
    ref = expected_terms(plant, state)
    xddot_star = xddot_star_expected(ref, case, KP, KD)
    lin = slice(3, 6)
    Minv = ref.Minv
    J = ref.J[lin]
    Delta = J @ Minv @ ref.B
    assert Delta.shape == (3, 6)
    rhs = (xddot_star[lin] - J @ Minv @ ref.J.T @ case.wrench
           + J @ Minv @ ref.h - ref.Jdot_v[lin])
    Delta_pinv = Delta.T @ np.linalg.inv(Delta @ Delta.T + damping * np.eye(3))
    N = np.eye(6) - Delta_pinv @ Delta
    tau_0 = (np.linalg.solve(ref.B, ref.h) + gains.posture_kp * (HOME - ref.q)
             - gains.posture_kd * ref.v)
    expected_tau = Delta_pinv @ rhs + N @ tau_0

    tau = _controller_tau(gains, terms, case, rows=LINEAR)
    np.testing.assert_allclose(tau, expected_tau, rtol=AFTER_SOLVE,
                               atol=AFTER_SOLVE * np.abs(expected_tau).max())

    # The damped pseudo-inverse misses the task by
    # lambda (Delta Delta^T + lambda I)^-1 rhs <= lambda / sigma_min^2 |rhs|
    # (plus the null-space term's leak, <= lambda / sigma_min |tau_0|).
    sigma_min = np.linalg.svd(Delta, compute_uv=False).min()
    bound = damping / sigma_min**2 * (np.linalg.norm(rhs)
                                      + sigma_min * np.linalg.norm(tau_0))
    achieved, _ = _physical_task_acceleration(continuous_plant, state, tau,
                                              case.wrench)
    np.testing.assert_allclose(achieved[lin], xddot_star[lin],
                               atol=2 * bound + 1e-8)
    # N projects out of Delta's row space, to the damping's order.
    assert np.abs(Delta @ N).max() <= 2 * damping / sigma_min + 1e-12
    # Changing only the postural target changes tau (the null space acts) but
    # not the task acceleration.
    posture_2 = np.asarray(HOME) + np.array([0.2, -0.1, 0.15, 0.3, -0.2, 0.1])
    tau_2 = _controller_tau(gains, terms, case, posture_2, rows=LINEAR)
    assert np.abs(tau_2 - tau).max() > 1.0
    bound_2 = 2 * damping / sigma_min * np.linalg.norm(
        gains.posture_kp * (posture_2 - np.asarray(HOME))) + 1e-9
    assert np.linalg.norm(Delta @ (tau_2 - tau)) <= bound_2
    achieved_2, _ = _physical_task_acceleration(continuous_plant, state, tau_2,
                                                case.wrench)
    np.testing.assert_allclose(achieved_2[lin], achieved[lin],
                               atol=bound_2 + 1e-8)


def test_the_torque_is_held_one_control_period(plant):
    """The controller holds its torque a period; its initialization fills the hold."""
    from pydrake.systems.analysis import Simulator

    from trajadv_drake.runs.closed_loop import build_closed_loop
    from trajadv_drake.runs.scenario import Scenario

    loop = build_closed_loop(Scenario(duration=1.0))
    controller = loop.method.controller
    held = controller.GetOutputPort("tau")
    commanded = controller.GetOutputPort("tau_commanded")
    for i in range(controller.num_input_ports()):
        assert not controller.HasDirectFeedthrough(i, held.get_index())
    assert controller.HasDirectFeedthrough(
        controller.GetInputPort("task_terms").get_index(), commanded.get_index())
    simulator = Simulator(loop.diagram)
    context = simulator.get_mutable_context()
    own = controller.GetMyContextFromRoot(context)
    np.testing.assert_array_equal(held.Eval(own), np.zeros(6))  # before initialization
    loop.start(context, Scenario(duration=1.0))
    simulator.Initialize()  # the initialization event latches the torque
    tau = commanded.Eval(own).copy()
    assert np.abs(tau).max() > 1.0  # gravity is held up
    np.testing.assert_array_equal(held.Eval(own), tau)
    # Over the plant's steps within a control period the held torque stays.
    simulator.AdvanceTo(0.005)
    np.testing.assert_array_equal(held.Eval(own), tau)
    assert np.abs(commanded.Eval(own) - tau).max() > 0.0  # the state moved on
    simulator.AdvanceTo(0.0101)  # the next sample
    assert np.abs(held.Eval(own) - tau).max() > 0.0


def test_gains_assemble_drake_order_from_halves():
    gains = Gains(kp_linear=[1.0, 2, 3], kp_angular=[4.0, 5, 6],
                  kd_linear=[7.0, 8, 9], kd_angular=[10.0, 11, 12])
    # [angular; linear], each half in x, y, z order.
    np.testing.assert_array_equal(gains.kp(), [4, 5, 6, 1, 2, 3])
    np.testing.assert_array_equal(gains.kd(), [10, 11, 12, 7, 8, 9])
    # The frame task's rows by controller.task: "pose" all six, "position"
    # the linear three, "orientation" the angular three.
    assert gains.task == "pose"
    np.testing.assert_array_equal(np.flatnonzero(MASKS[gains.task]), range(6))
    np.testing.assert_array_equal(np.flatnonzero(MASKS["position"]), [3, 4, 5])
    np.testing.assert_array_equal(np.flatnonzero(MASKS["orientation"]), [0, 1, 2])
    np.testing.assert_array_equal(make_gains().kp(), KP)
    np.testing.assert_array_equal(make_gains().kd(), KD)


def test_gains_from_scenario_yaml_in_drake_order():
    scenario = load_scenario(
        data="controller: {kp_linear: [1,2,3], kp_angular: [4,5,6]}")
    np.testing.assert_array_equal(scenario.controller.kp(), [4, 5, 6, 1, 2, 3])
    scenario = load_scenario(data=(
        "controller: {kd_linear: [7, 8, 9], kd_angular: [10, 11, 12], "
        "torque_limit: 15.0, task: position}"))
    gains = scenario.controller
    np.testing.assert_array_equal(gains.kd(), [10, 11, 12, 7, 8, 9])
    assert gains.torque_limit == 15.0 and gains.task == "position"


# --------------------------------------------------------------------------
# 6. Human: sin^2 pushes at the foot origin, world orientation, held each
#    period by AddHuman
# --------------------------------------------------------------------------

def _human_outputs(plant, pushes, t):
    """The human's wrench at ``t``, and ``human_force``'s plant input of it."""
    system = Human(pushes)
    assert system.num_input_ports() == 0  # a function of time and the pushes
    context = system.CreateDefaultContext()
    context.SetTime(t)
    wrench = system.GetOutputPort("wrench").Eval(context).copy()
    applied = AppliedForce(plant.GetBodyByName(FOOT).index())
    applied_context = applied.CreateDefaultContext()
    applied.get_input_port().FixValue(applied_context, wrench)
    forces = applied.get_output_port().Eval(applied_context)
    return forces, wrench


PAPER_WRENCH = [10.0, -4.0, 2.0, 0.5, -0.3, 0.2]  # [fx, fy, fz, tx, ty, tz]


@pytest.mark.parametrize("t", [0.0, 0.99, 1.0, 1.1, 1.375, 1.6, 1.75, 1.9, 5.0])
def test_human_pulse_profile(plant, t):
    start, duration = 1.0, 0.75
    push = Push(start=start, duration=duration,
                wrench=paper_to_drake_by_hand(PAPER_WRENCH))
    forces, wrench = _human_outputs(plant, [push], t)
    inside = start < t < start + duration
    scale = np.sin(np.pi * (t - start) / duration) ** 2 if inside else 0.0
    expected = scale * paper_to_drake_by_hand(PAPER_WRENCH)
    np.testing.assert_allclose(wrench, expected, atol=1e-12)  # one sin, round-off
    if t == 1.375:  # the middle of the pulse: the full YAML wrench
        np.testing.assert_allclose(wrench, paper_to_drake_by_hand(PAPER_WRENCH),
                                   atol=1e-12)
    assert len(forces) == 1
    (force,) = forces
    assert force.body_index == plant.GetBodyByName(FOOT).index()
    np.testing.assert_array_equal(force.p_BoBq_B, np.zeros(3))
    np.testing.assert_allclose(force.F_Bq_W.rotational(), expected[:3],
                               atol=1e-12)
    np.testing.assert_allclose(force.F_Bq_W.translational(), expected[3:],
                               atol=1e-12)


def test_human_continuous_push_ramps_then_holds(plant):
    start, ramp = 0.5, 0.2
    full = paper_to_drake_by_hand(PAPER_WRENCH)
    push = Push(start=start, duration=math.inf, ramp=ramp, wrench=full)
    for t, scale in [(0.0, 0.0), (start, 0.0),
                     (start + 0.25 * ramp, np.sin(np.pi / 8) ** 2),
                     (start + 0.5 * ramp, 0.5),
                     (start + ramp, 1.0), (start + 3 * ramp, 1.0),
                     (start + 100.0, 1.0)]:
        _, wrench = _human_outputs(plant, [push], t)
        np.testing.assert_allclose(wrench, scale * full, atol=1e-12, err_msg=t)


def test_human_pulses_add(plant):
    a_paper, b_paper = [10.0, 0, 0, 0, 0, 0], [0, 0, -5.0, 0, 0, 1.0]
    a = Push(start=1.0, duration=1.0, wrench=paper_to_drake_by_hand(a_paper))
    b = Push(start=1.25, duration=0.5, wrench=paper_to_drake_by_hand(b_paper))
    forces, wrench = _human_outputs(plant, [a, b], 1.5)
    expected = (paper_to_drake_by_hand(a_paper) * np.sin(np.pi * 0.5) ** 2
                + paper_to_drake_by_hand(b_paper) * np.sin(np.pi * 0.5) ** 2)
    np.testing.assert_allclose(wrench, expected, atol=1e-12)
    np.testing.assert_allclose(forces[0].F_Bq_W.get_coeffs(), expected,
                               atol=1e-12)


def test_the_plant_feels_the_human_held_one_period():
    """``AddHuman``'s ZeroOrderHold: every plant step from ``t_k`` to
    ``t_{k+1}`` is driven by the human's wrench at ``t_k - h/2``."""
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import EventStatus
    from pydrake.systems.primitives import ConstantVectorSource

    from trajadv_drake.robots.icub_leg import add_leg_plant
    from trajadv_drake.world.human import AddHuman, wrench_at

    period = 0.01
    full = paper_to_drake_by_hand(PAPER_WRENCH)
    push = Push(start=1.0, duration=0.75, wrench=full)
    builder = DiagramBuilder()
    leg = add_leg_plant(builder)
    h = leg.time_step()
    foot = leg.GetBodyByName(FOOT)
    AddHuman(builder, plant=leg, body=foot, pushes=[push], period=period)
    zero = builder.AddSystem(ConstantVectorSource(np.zeros(6)))
    builder.Connect(zero.get_output_port(), leg.get_actuation_input_port())
    diagram = builder.Build()
    hold = diagram.GetSubsystemByName("human_hold")
    assert hold.period() == period
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    leg_context = leg.GetMyContextFromRoot(context)
    port = leg.get_applied_spatial_force_input_port()
    felt = {}  # plant step index -> the force its update reads

    def monitor(c):
        j = c.get_time() / h
        if abs(j - round(j)) < 1e-6:  # a plant step's time, not the hold's
            (force,) = port.Eval(leg_context)
            assert force.body_index == foot.index()
            felt[round(j)] = force.F_Bq_W.get_coeffs().copy()
        return EventStatus.DidNothing()

    simulator.set_monitor(monitor)
    simulator.AdvanceTo(1.4)
    # One Simulator step per plant step plus one per hold sample.
    assert simulator.get_num_steps_taken() == round(1.4 / h) + round(1.4 / period)
    steps = range(round(0.9 / h), round(1.4 / h))
    changed = 0
    for j in steps:
        k = math.floor(j * h / period + 1e-9)
        sample = k * period - 0.5 * h
        expected = np.sin(np.pi * (sample - 1.0) / 0.75) ** 2 * full \
            if sample > 1.0 else np.zeros(6)
        # The sample time's wrench, not the step's (1e-12: one sin).
        np.testing.assert_allclose(felt[j], expected, atol=1e-12, err_msg=j)
        changed += not np.array_equal(felt[j], felt[j - 1])
    # It changes at the control steps only: once a period during the push,
    # from t = 1.01 (its sample at 1.0095 s; the one at 0.9995 s is zero).
    assert changed == round((1.4 - 1.01) / period)
    assert np.abs(wrench_at([push], 1.105) - felt[round(1.105 / h)]).max() > 1e-3


def test_human_set_pushes_changes_the_schedule(plant):
    system = Human([])
    context = system.CreateDefaultContext()
    assert system.pushes(context) == ()
    full = paper_to_drake_by_hand(PAPER_WRENCH)
    push = Push(start=1.0, duration=0.75, wrench=full)
    system.set_pushes(context, [push])
    (stored,) = system.pushes(context)
    assert stored is push
    context.SetTime(1.375)
    np.testing.assert_allclose(system.GetOutputPort("wrench").Eval(context),
                               full, atol=1e-12)
    # The schedule is the context's: a new context has the constructor's.
    fresh = system.CreateDefaultContext()
    assert system.pushes(fresh) == ()
    fresh.SetTime(1.375)
    np.testing.assert_array_equal(system.GetOutputPort("wrench").Eval(fresh),
                                  np.zeros(6))
    # An emptied schedule pushes no more (the cached output is recomputed).
    system.set_pushes(context, [])
    np.testing.assert_array_equal(system.GetOutputPort("wrench").Eval(context),
                                  np.zeros(6))


# --------------------------------------------------------------------------
# 7. Lyapunov: V of eq. lyapunov-function
# --------------------------------------------------------------------------

@pytest.mark.parametrize("task, rows", [("pose", slice(0, 6)),
                                        ("position", slice(3, 6)),
                                        ("orientation", slice(0, 3))])
def test_lyapunov_output(plant, terms, state, case, task, rows):
    ref = expected_terms(plant, state)
    system, context = _controller_context(
        make_gains(), terms, case, rows=np.flatnonzero(MASKS[task]))
    V = system.GetOutputPort("lyapunov").Eval(context)[0]
    velocity_error = (ref.J @ ref.v - case.xdot_d)[rows]
    e = pose_error_expected(ref, case)[rows]
    expected = 0.5 * velocity_error @ velocity_error + 0.5 * e @ (KP[rows] * e)
    assert expected > 1e-3  # both terms nontrivial
    assert 0.5 * e @ (KP[rows] * e) > 1e-3
    # Products of O(1) numbers from the same kinematics: round-off only.
    assert pytest.approx(expected, rel=SAME_ARITHMETIC) == V
