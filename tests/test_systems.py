"""Fixed-context checks of every LeafSystem against the paper's equations.

Each system is given fixed input values (``FixValue``) at a seeded, non-home
plant state with nonzero velocities, and its outputs or its one periodic
discrete update are compared with the paper's equations evaluated here, with
numpy and MultibodyPlant calls on a separate plant context. Nothing in
``trajadv_drake`` computes an expected value: the library's helpers
(``TaskDynamics.at``, ``wrench_acceleration``, ``classify``, ``pose_error``,
``desired_acceleration``, ``control_torques``, ``lyapunov``, ...) are what is
under test.

Spatial vectors on ports are Drake's ``[angular; linear]``: a wrench is
``[tx, ty, tz, fx, fy, fz]``, a twist ``[wx, wy, wz, vx, vy, vz]``. The
paper's ``[linear; angular]`` appears only where a user writes it (YAML).

Equations (labels of the paper, ../shared/seed/000_4fd6c6e3cdae1a38.txt):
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
from pydrake.math import RollPitchYaw, RotationMatrix
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.multibody.tree import JacobianWrtVariable

from trajadv_drake.advancement import Advancement, advancement_rate
from trajadv_drake.classifier import Classifier
from trajadv_drake.controller import Controller, Gains
from trajadv_drake.diagram import gains_from
from trajadv_drake.human import Human
from trajadv_drake.path import Sinusoid
from trajadv_drake.plant import FOOT, HOME, make_leg_plant
from trajadv_drake.psi_ddot import PsiDdotDelay
from trajadv_drake.reference import Reference
from trajadv_drake.scenario import ControllerConfig, Scenario, WrenchPulse
from trajadv_drake.task_dynamics import TaskDynamics

H = 0.001  # s, the control period of Scenario()
SEED = 20190

# Tolerances. The library and the test evaluate the same formulas in double
# precision, but in a different order and with different Drake calls (e.g.
# CalcMassMatrixViaInverseDynamics against CalcMassMatrix), so results agree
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
def dynamics(plant):
    return TaskDynamics(plant)


@pytest.fixture(scope="module")
def state(plant):
    """A seeded non-home state: q = home + offsets up to 0.15 rad, v != 0."""
    rng = np.random.default_rng(SEED)
    q = np.asarray(HOME) + rng.uniform(-0.15, 0.15, plant.num_positions())
    v = rng.uniform(-0.6, 0.6, plant.num_velocities())
    return np.concatenate([q, v])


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


def make_gains(**changes) -> Gains:
    gains = Gains(kp=KP, kd=KD, torque_limit=1e6)  # 1e6 N m: never saturates
    return dataclasses.replace(gains, **changes)


def test_task_dynamics_terms_match_plant(plant, dynamics, state):
    """TaskDynamics (shared by three systems) against independent calls."""
    terms = dynamics.at(state)
    ref = expected_terms(plant, state)
    # Same Drake kinematics: agreement to round-off.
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
    assert np.abs(_damping(plant)).max() > 0  # the damping term is exercised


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


def _sinusoid(ref: Expected, axis="x", amplitude=0.05, frequency=0.1):
    return Sinusoid(ref.p_WF, ref.R_WF, axis=axis, amplitude=amplitude,
                    frequency=frequency)


ASSISTING = np.array([0.0, 0.0, 0.0, 0.4, 0.0, 0.0])  # a nonzero correction
ADV_UPPER, ADV_REG = 10.0, 1e-5  # psi_dot_upper, regularization (m^2)


def _advancement_case(plant, state, k):
    """A state whose foot twist is k d_psi x_d(psi0) plus sideways motion.

    Returns (path, psi0, plant state, expected psi_dot of eq. update-rule).
    """
    amplitude, frequency = 0.05, 0.1
    home = expected_terms(plant, state)
    path = _sinusoid(home, amplitude=amplitude, frequency=frequency)
    psi0 = 1.3
    omega = 2 * np.pi * frequency
    d = np.zeros(6)
    d[3] = amplitude * omega * np.cos(omega * psi0)  # d_psi x_d along x
    twist = k * d + np.array([0.05, -0.04, 0.03, 0.0, 0.02, -0.03])
    v = np.linalg.solve(home.J, twist)
    x = np.concatenate([state[:plant.num_positions()], v])
    ref = expected_terms(plant, x)
    xdot = ref.J @ ref.v  # the foot's twist, independently
    ratio = float(xdot @ d) / (float(d @ d) + ADV_REG)
    return path, psi0, x, min(ADV_UPPER, max(1.0, ratio))



def _advance_once(dynamics, path, psi0, x, correction, **kwargs):
    system = Advancement(dynamics, path, period=H, psi_dot_upper=ADV_UPPER,
                         regularization=ADV_REG, **kwargs)
    context = system.CreateDefaultContext()
    # Initial state [psi, psi_dot] = [0, 1] is the documented start.
    assert system.GetOutputPort("psi").Eval(context)[0] == 0.0
    assert system.GetOutputPort("psi_dot").Eval(context)[0] == 1.0
    context.SetDiscreteState(0, [psi0])
    system.GetInputPort("plant_state").FixValue(context, x)
    if system.HasInputPort("correction"):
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
def test_advancement_update(plant, dynamics, state, k, expected_branch, gate):
    """psi_{k+1} = psi_k + h psi_dot, psi_dot from J v at the fixed state.

    With a nonzero correction the gate is open, so the gated and the literal
    (gate=False) law agree.
    """
    path, psi0, x, expected_psi_dot = _advancement_case(plant, state, k)
    branch = ("lower" if expected_psi_dot == 1.0 else
              "upper" if expected_psi_dot == ADV_UPPER else "interior")
    assert branch == expected_branch
    psi, psi_dot = _advance_once(dynamics, path, psi0, x, ASSISTING, gate=gate)
    # J from the same Drake call, then a 6-term dot product: round-off only.
    assert psi_dot == pytest.approx(expected_psi_dot, rel=1e-9)
    assert psi == pytest.approx(psi0 + H * expected_psi_dot, rel=1e-12)


def test_advancement_gate_closed_without_correction(plant, dynamics, state):
    """No correction (agnostic or no wrench): psi_dot = 1 whatever xdot is.

    The literal law (gate=False) still advances at the same state.
    """
    path, psi0, x, literal = _advancement_case(plant, state, 3.7)
    assert literal > 3.0
    psi, psi_dot = _advance_once(dynamics, path, psi0, x, np.zeros(6),
                                 gate=True)
    assert psi_dot == 1.0
    assert psi == pytest.approx(psi0 + H, rel=1e-12)
    _, psi_dot = _advance_once(dynamics, path, psi0, x, np.zeros(6),
                               gate=False)
    assert psi_dot == pytest.approx(literal, rel=1e-9)


def test_advancement_outputs_do_not_feed_through(dynamics, plant, state):
    path = _sinusoid(expected_terms(plant, state))
    system = Advancement(dynamics, path, period=H, psi_dot_upper=10.0,
                         regularization=1e-4)
    assert_no_feedthrough(system, ["psi", "psi_dot"])
    assert system.GetUniquePeriodicDiscreteUpdateAttribute().period_sec() == H


# --------------------------------------------------------------------------
# 2. PsiDdotDelay: one-step-delayed difference, optional low-pass
# --------------------------------------------------------------------------

PSI_DOT_SEQUENCE = [1.0, 1.0, 1.3, 2.1, 2.6, 1.7, 1.0, 4.0, 4.0, 1.2]


def _run_delay(system):
    """Feeds the sequence, one value per update; returns output at each step.

    outputs[k] is the output at step k, i.e. after k updates; the input at
    step k is psi_dot_k = PSI_DOT_SEQUENCE[k].
    """
    context = system.CreateDefaultContext()
    port = system.GetInputPort("psi_dot")
    out = system.GetOutputPort("psi_ddot")
    outputs = [out.Eval(context)[0]]
    for psi_dot in PSI_DOT_SEQUENCE:
        port.FixValue(context, [psi_dot])
        # The output reads only state: the new input is not seen yet.
        assert out.Eval(context)[0] == outputs[-1]
        step(system, context)
        outputs.append(out.Eval(context)[0])
    return outputs


def test_psi_ddot_delay_without_filter():
    outputs = _run_delay(PsiDdotDelay(period=H, cutoff=0.0))
    history = [1.0] + PSI_DOT_SEQUENCE  # the state starts at rest, psi_dot = 1
    assert outputs[0] == 0.0
    for k in range(1, len(outputs)):
        # (psi_dot_{k-1} - psi_dot_{k-2}) / h, with psi_dot_{-1} = 1.
        expected = (history[k] - history[k - 1]) / H
        # One subtraction and division: round-off of 1/h-scaled numbers.
        assert outputs[k] == pytest.approx(expected, rel=1e-12, abs=1e-9)
    assert max(abs(o) for o in outputs) > 100  # nontrivial sequence


@pytest.mark.parametrize("cutoff", [5.0, 40.0])
def test_psi_ddot_delay_with_low_pass(cutoff):
    outputs = _run_delay(PsiDdotDelay(period=H, cutoff=cutoff))
    a = 1.0 - np.exp(-2.0 * np.pi * cutoff * H)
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
    assert_no_feedthrough(PsiDdotDelay(period=H, cutoff=5.0), ["psi_ddot"])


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
    # Same closed-form expressions: round-off only.
    np.testing.assert_allclose(x_d[4:], p, atol=1e-14)
    np.testing.assert_allclose(xdot_d, d1 * psi_dot, atol=1e-14)
    np.testing.assert_allclose(xddot_d, d2 * psi_dot**2 + d1 * psi_ddot,
                               atol=1e-13)
    assert abs(xddot_d["xyz".index(axis) + 3]) > 0.05  # nontrivial
    # The pose's quaternion (w, x, y, z) is the held rotation.
    quaternion = x_d[:4]
    assert np.linalg.norm(quaternion) == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_allclose(
        RotationMatrix(Quaternion(quaternion)).matrix(), R_WD, atol=1e-12)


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

def _classify_context(dynamics, state, wrench, xdot_d, **kwargs):
    system = Classifier(dynamics, **kwargs)
    context = system.CreateDefaultContext()
    system.GetInputPort("plant_state").FixValue(context, state)
    system.GetInputPort("wrench_measured").FixValue(context, wrench)
    system.GetInputPort("xdot_d").FixValue(context, xdot_d)
    alpha = system.GetOutputPort("alpha").Eval(context)[0]
    correction = system.GetOutputPort("correction").Eval(context).copy()
    return alpha, correction


def test_classifier_general_wrench(plant, dynamics, state):
    ref = expected_terms(plant, state)
    wrench = np.array([0.4, -0.3, 0.2, 6.0, -3.0, 8.0])  # [t; f], Drake order
    xdot_d = np.array([0.02, -0.01, 0.03, 0.025, 0.01, -0.015])
    alpha, correction = _classify_context(dynamics, state, wrench, xdot_d)
    omega_f = ref.Omega @ wrench
    expected = float(xdot_d @ omega_f) / np.linalg.norm(xdot_d)
    # Through one solve with M (cond ~70): 1e-8 relative.
    assert alpha == pytest.approx(expected, rel=AFTER_SOLVE)
    if expected > 0:
        np.testing.assert_allclose(
            correction, expected * xdot_d / np.linalg.norm(xdot_d),
            rtol=AFTER_SOLVE, atol=AFTER_SOLVE * abs(expected))
    else:
        np.testing.assert_array_equal(correction, 0.0)
    # The opposite wrench flips alpha and so the branch.
    alpha_neg, correction_neg = _classify_context(dynamics, state, -wrench,
                                                  xdot_d)
    assert alpha_neg == pytest.approx(-expected, rel=AFTER_SOLVE)
    # Exactly one of f and -f is assistive.
    assert correction.any() != correction_neg.any()


def test_classifier_x_push_along_x_motion_is_assistive(plant, dynamics, state):
    ref = expected_terms(plant, state)
    paper_wrench = [10.0, 0, 0, 0, 0, 0]  # +x force, the paper's order
    wrench = paper_to_drake_by_hand(paper_wrench)
    xdot_d = np.array([0, 0, 0, 0.0314, 0, 0])  # +x motion
    alpha, correction = _classify_context(dynamics, state, wrench, xdot_d)
    # Omega is positive definite, so a push along the motion has alpha > 0,
    # and here alpha = 10 Omega[vx, vx].
    assert alpha > 0
    assert alpha == pytest.approx(10.0 * ref.Omega[3, 3], rel=AFTER_SOLVE)
    expected = np.zeros(6)
    expected[3] = alpha  # correction = alpha * e_x, along xdot_d
    np.testing.assert_allclose(correction, expected, atol=1e-12 * alpha)


def test_classifier_push_against_motion_gives_zero_correction(
        plant, dynamics, state):
    ref = expected_terms(plant, state)
    wrench = paper_to_drake_by_hand([-10.0, 2.0, 0, 0, 0, 0])
    xdot_d = np.array([0, 0, 0, 0.0314, 0, 0])
    alpha, correction = _classify_context(dynamics, state, wrench, xdot_d)
    expected = float(xdot_d @ ref.Omega @ wrench) / np.linalg.norm(xdot_d)
    assert expected < 0
    assert alpha == pytest.approx(expected, rel=AFTER_SOLVE)
    np.testing.assert_array_equal(correction, np.zeros(6))  # exactly zero


def test_classifier_dead_band(plant, dynamics, state):
    """With alpha_min > 0: correction (alpha - alpha_min) xdot_d/||xdot_d||
    above the band, exactly zero inside it; alpha itself is unchanged."""
    ref = expected_terms(plant, state)
    xdot_d = np.array([0, 0, 0, 0.0314, 0, 0])
    wrench = paper_to_drake_by_hand([10.0, 0, 0, 0, 0, 0])
    alpha_expected = 10.0 * ref.Omega[3, 3]
    for alpha_min in (0.5 * alpha_expected, 2.0 * alpha_expected):
        alpha, correction = _classify_context(dynamics, state, wrench, xdot_d,
                                              alpha_min=alpha_min)
        assert alpha == pytest.approx(alpha_expected, rel=AFTER_SOLVE)
        expected = np.zeros(6)
        expected[3] = max(alpha_expected - alpha_min, 0.0)
        np.testing.assert_allclose(correction, expected,
                                   atol=AFTER_SOLVE * alpha_expected)
        if alpha_min > alpha_expected:
            np.testing.assert_array_equal(correction, 0.0)


def test_classifier_zero_desired_velocity(dynamics, state):
    wrench = paper_to_drake_by_hand([10.0, 0, 0, 0, 0, 0])
    alpha, correction = _classify_context(dynamics, state, wrench, np.zeros(6))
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


def _controller_context(dynamics, gains, state, c: ControllerCase,
                        q_home=HOME):
    system = Controller(dynamics, gains, period=H, q_home=np.asarray(q_home))
    context = system.CreateDefaultContext()
    fix = {"plant_state": state, "x_d": c.x_d, "xdot_d": c.xdot_d,
           "xddot_d": c.xddot_d, "correction": c.correction,
           "wrench_measured": c.wrench}
    for name, value in fix.items():
        system.GetInputPort(name).FixValue(context, value)
    return system, context


def _controller_tau(dynamics, gains, state, c, q_home=HOME):
    system, context = _controller_context(dynamics, gains, state, c, q_home)
    step(system, context)
    return (system.GetOutputPort("tau").Eval(context).copy(),
            system.GetOutputPort("saturated").Eval(context).copy())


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


def test_controller_pose_task_torques(plant, continuous_plant, dynamics, state,
                                      case):
    gains = make_gains()
    ref = expected_terms(plant, state)
    xddot_star = xddot_star_expected(ref, case, KP, KD)
    Minv = ref.Minv
    Delta = ref.J @ Minv @ ref.B
    rhs = (xddot_star - ref.J @ Minv @ ref.J.T @ case.wrench
           + ref.J @ Minv @ ref.h - ref.Jdot_v)
    expected_tau = np.linalg.solve(Delta, rhs)

    tau, saturated = _controller_tau(dynamics, gains, state, case)
    # Solves with M and Delta: 1e-8 relative to the torque scale.
    np.testing.assert_allclose(tau, expected_tau, rtol=AFTER_SOLVE,
                               atol=AFTER_SOLVE * np.abs(expected_tau).max())
    np.testing.assert_array_equal(saturated, np.zeros(6))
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


def test_controller_saturation(plant, dynamics, state, case):
    free, _ = _controller_tau(dynamics, make_gains(), state, case)
    magnitudes = np.sort(np.abs(free))
    # A limit between the 3rd and 4th largest |tau|: 3 joints clip, 3 do not,
    # none within round-off of the limit.
    limit = 0.5 * (magnitudes[2] + magnitudes[3])
    assert magnitudes[3] - magnitudes[2] > 1e-3
    tau, saturated = _controller_tau(dynamics, make_gains(torque_limit=limit),
                                     state, case)
    np.testing.assert_allclose(tau, np.clip(free, -limit, limit), rtol=1e-12)
    np.testing.assert_array_equal(saturated,
                                  (np.abs(free) > limit).astype(float))
    assert saturated.sum() == 3
    assert np.all(np.abs(tau) <= limit)


def test_controller_position_task(plant, continuous_plant, dynamics, state,
                                  case):
    damping = 1e-6
    gains = make_gains(task="position", pinv_damping=damping)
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

    tau, _ = _controller_tau(dynamics, gains, state, case)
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
    q_home_2 = np.asarray(HOME) + np.array([0.2, -0.1, 0.15, 0.3, -0.2, 0.1])
    tau_2, _ = _controller_tau(dynamics, gains, state, case, q_home_2)
    assert np.abs(tau_2 - tau).max() > 1.0
    bound_2 = 2 * damping / sigma_min * np.linalg.norm(
        gains.posture_kp * (q_home_2 - np.asarray(HOME))) + 1e-9
    assert np.linalg.norm(Delta @ (tau_2 - tau)) <= bound_2
    achieved_2, _ = _physical_task_acceleration(continuous_plant, state, tau_2,
                                                case.wrench)
    np.testing.assert_allclose(achieved_2[lin], achieved[lin],
                               atol=bound_2 + 1e-8)


def test_controller_outputs_do_not_feed_through(dynamics):
    system = Controller(dynamics, make_gains(), period=H, q_home=np.asarray(HOME))
    assert_no_feedthrough(system, ["tau", "saturated"])


def test_gains_from_scenario_swaps_to_drake_order():
    config = ControllerConfig(kp=[1.0, 2, 3, 4, 5, 6], kd=[7.0, 8, 9, 10, 11, 12],
                              torque_limit=15.0, task="position")
    gains = gains_from(Scenario(controller=config))
    np.testing.assert_array_equal(gains.kp, [4, 5, 6, 1, 2, 3])
    np.testing.assert_array_equal(gains.kd, [10, 11, 12, 7, 8, 9])
    assert gains.torque_limit == 15.0 and gains.task == "position"


# --------------------------------------------------------------------------
# 6. Human: sin^2 pulses at the foot origin, world orientation
# --------------------------------------------------------------------------

def _human_outputs(plant, pulses, t):
    system = Human(plant.GetBodyByName(FOOT).index(), pulses)
    context = system.CreateDefaultContext()
    context.SetTime(t)
    forces = system.GetOutputPort("applied_spatial_force").Eval(context)
    wrench = system.GetOutputPort("wrench").Eval(context).copy()
    return forces, wrench


PAPER_WRENCH = [10.0, -4.0, 2.0, 0.5, -0.3, 0.2]  # [fx, fy, fz, tx, ty, tz]


@pytest.mark.parametrize("t", [0.0, 0.99, 1.0, 1.1, 1.375, 1.6, 1.75, 1.9, 5.0])
def test_human_pulse_profile(plant, t):
    start, duration = 1.0, 0.75
    pulse = WrenchPulse(start=start, duration=duration, wrench=PAPER_WRENCH)
    forces, wrench = _human_outputs(plant, [pulse], t)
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
    pulse = WrenchPulse(start=start, duration=math.inf, ramp=ramp,
                        wrench=PAPER_WRENCH)
    full = paper_to_drake_by_hand(PAPER_WRENCH)
    for t, scale in [(0.0, 0.0), (start, 0.0),
                     (start + 0.25 * ramp, np.sin(np.pi / 8) ** 2),
                     (start + 0.5 * ramp, 0.5),
                     (start + ramp, 1.0), (start + 3 * ramp, 1.0),
                     (start + 100.0, 1.0)]:
        _, wrench = _human_outputs(plant, [pulse], t)
        np.testing.assert_allclose(wrench, scale * full, atol=1e-12, err_msg=t)


def test_human_pulses_add(plant):
    a = WrenchPulse(start=1.0, duration=1.0, wrench=[10.0, 0, 0, 0, 0, 0])
    b = WrenchPulse(start=1.25, duration=0.5, wrench=[0, 0, -5.0, 0, 0, 1.0])
    forces, wrench = _human_outputs(plant, [a, b], 1.5)
    expected = (paper_to_drake_by_hand(a.wrench) * np.sin(np.pi * 0.5) ** 2
                + paper_to_drake_by_hand(b.wrench) * np.sin(np.pi * 0.5) ** 2)
    np.testing.assert_allclose(wrench, expected, atol=1e-12)
    np.testing.assert_allclose(forces[0].F_Bq_W.get_coeffs(), expected,
                               atol=1e-12)


# --------------------------------------------------------------------------
# 7. Lyapunov: V of eq. lyapunov-function
# --------------------------------------------------------------------------

@pytest.mark.parametrize("task, rows", [("pose", slice(0, 6)),
                                        ("position", slice(3, 6))])
def test_lyapunov_output(plant, dynamics, state, case, task, rows):
    ref = expected_terms(plant, state)
    system, context = _controller_context(dynamics, make_gains(task=task),
                                          state, case)
    V = system.GetOutputPort("lyapunov").Eval(context)[0]
    velocity_error = (ref.J @ ref.v - case.xdot_d)[rows]
    e = pose_error_expected(ref, case)[rows]
    expected = 0.5 * velocity_error @ velocity_error + 0.5 * e @ (KP[rows] * e)
    assert expected > 1e-3  # both terms nontrivial
    assert 0.5 * e @ (KP[rows] * e) > 1e-3
    # Products of O(1) numbers from the same kinematics: round-off only.
    assert V == pytest.approx(expected, rel=SAME_ARITHMETIC)
    # task_position / task_velocity report the foot at the current state.
    np.testing.assert_allclose(
        system.GetOutputPort("task_position").Eval(context), ref.p_WF,
        atol=1e-12)
    np.testing.assert_allclose(
        system.GetOutputPort("task_velocity").Eval(context), ref.J @ ref.v,
        atol=1e-12)
