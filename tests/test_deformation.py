"""Trajectory deformation (``controller.mode: deformation``), Losey and O'Malley (T-RO 2018).

The shape against the paper's closed form, built here from the jerk's
finite differences; the block's update and outputs on a fixed Context; the
closed loop, where a push deforms the next second of the trajectory and the
foot returns to the path after it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from trajadv_drake.method.controllers.choices import DeformationSettings
from trajadv_drake.method.controllers.deformation import Deformation, deformation_shape
from trajadv_drake.method.core.config import Gains
from trajadv_drake.runs.closed_loop import build_closed_loop, simulate
from trajadv_drake.runs.scenario import Scenario, ScenarioError, WrenchPulse, load_scenario
from trajadv_drake.studies.paper import PUSH_START

H = 0.01


def jerk_energy_matrix(n: int) -> np.ndarray:
    """R = A^T A, A's columns the third differences of the zero-padded unit vectors."""
    A = np.column_stack([np.diff(np.pad(np.eye(n)[j], 3), 3) for j in range(n)])
    return A.T @ A


@pytest.mark.parametrize("n", [5, 41, 101])
def test_the_shape_is_the_papers_constrained_least_jerk(n):
    """H solves min 1/2 G^T R G - U^T G s.t. B G = 0 (U ones, B the first two
    and last two waypoints), here by its KKT system, scaled to ||H|| = sqrt(n)."""
    R = jerk_energy_matrix(n)
    B = np.zeros((4, n))
    B[[0, 1, 2, 3], [0, 1, n - 2, n - 1]] = 1.0
    kkt = np.block([[R, B.T], [B, np.zeros((4, 4))]])
    G = np.linalg.solve(kkt, np.concatenate([np.ones(n), np.zeros(4)]))[:n]
    expected = math.sqrt(n) * G / np.linalg.norm(G)
    shape = deformation_shape(n)
    # Two solves of the same small well-posed system: round-off.
    np.testing.assert_allclose(shape, expected, rtol=1e-8, atol=1e-10)
    assert np.linalg.norm(shape) == pytest.approx(math.sqrt(n), rel=1e-12)
    # The window's ends stay put, and the shape is symmetric about its middle.
    assert np.abs(shape[[0, 1, -2, -1]]).max() < 1e-9
    np.testing.assert_allclose(shape, shape[::-1], atol=1e-9)
    # Least jerk energy for its spread: any other variation with the same
    # U^T G and fixed ends has more (n = 5 has one free waypoint: no other).
    rng = np.random.default_rng(n)
    energy = shape @ R @ shape
    for _ in range(5 if n > 5 else 0):
        step = np.concatenate([[0.0, 0.0], rng.normal(0, 0.1, n - 4), [0.0, 0.0]])
        step -= step.sum() / (n - 4) * np.r_[0, 0, np.ones(n - 4), 0, 0]
        other = shape + step
        assert other.sum() == pytest.approx(shape.sum())
        assert other @ R @ other > energy


def fixed_context(system, gamma, offset, force):
    context = system.CreateDefaultContext()
    context.SetDiscreteState(0, gamma.reshape(-1))
    context.SetDiscreteState(1, offset)
    x_d = np.array([1.0, 0, 0, 0, 0.1, -0.2, 0.3])
    xdot_d = np.array([0, 0, 0, 0.02, 0, 0.0])
    xddot_d = np.array([0, 0, 0, -0.01, 0, 0.0])
    for name, value in (("x_d", x_d), ("xdot_d", xdot_d), ("xddot_d", xddot_d),
                        ("wrench_measured", np.concatenate([[0.1, 0, 0], force]))):
        system.GetInputPort(name).FixValue(context, value)
    return context, (x_d, xdot_d, xddot_d)


def test_the_update_moves_on_one_waypoint_and_adds_the_force():
    mu, window = 0.004, 0.2
    n = 21  # window / delta + 1
    system = Deformation(period=H, window=window, admittance=mu)
    assert system.num_waypoints == n
    rng = np.random.default_rng(3)
    gamma = rng.normal(0, 1e-3, (n, 3))
    offset = np.concatenate([gamma[0] - 1e-4, np.zeros(6)])
    offset[:3] = 2e-4  # the waypoint in use now
    force = np.array([4.0, -2.0, 1.0])
    context, _ = fixed_context(system, gamma, offset, force)
    values = system.EvalUniquePeriodicDiscreteUpdate(context)
    # Algorithm 1's gamma_d + mu delta H U_h on the window moved on by one.
    moved = np.vstack([gamma[1:], np.zeros((1, 3))])
    expected = moved + mu * H * np.outer(deformation_shape(n), force)
    np.testing.assert_allclose(values.get_vector(0).value().reshape(n, 3),
                               expected, rtol=1e-12, atol=1e-15)
    d, after, previous = expected[0], expected[1], offset[:3]
    np.testing.assert_allclose(values.get_vector(1).value(), np.concatenate([
        d, (after - previous) / (2 * H), (after - 2 * d + previous) / H**2]),
        rtol=1e-12, atol=1e-12)
    # A dropout (NaN) is no force: the window only moves on.
    context, _ = fixed_context(system, gamma, offset, np.full(3, np.nan))
    np.testing.assert_array_equal(
        system.EvalUniquePeriodicDiscreteUpdate(context).get_vector(0).value(),
        moved.reshape(-1))


def test_the_outputs_are_the_reference_plus_the_deformation():
    system = Deformation(period=H, window=0.1, admittance=0.004)
    offset = np.array([1e-3, -2e-3, 3e-3, 0.01, 0.02, -0.03, 0.5, 0.0, -0.5])
    context, (x_d, xdot_d, xddot_d) = fixed_context(
        system, np.zeros((11, 3)), offset, np.ones(3))
    expected = {"x_d": x_d + np.r_[0, 0, 0, 0, offset[:3]],
                "xdot_d": xdot_d + np.r_[0, 0, 0, offset[3:6]],
                "xddot_d": xddot_d + np.r_[0, 0, 0, offset[6:]],
                "offset": offset}
    for name, value in expected.items():
        np.testing.assert_allclose(system.GetOutputPort(name).Eval(context), value,
                                   rtol=0, atol=1e-15, err_msg=name)
    # The force drives the state only: no feedthrough to any output.
    wrench = system.GetInputPort("wrench_measured").get_index()
    for name in expected:
        assert not system.HasDirectFeedthrough(
            wrench, system.GetOutputPort(name).get_index())


def test_the_keys_are_checked():
    scenario = load_scenario(data="controller: {mode: deformation, deformation: "
                                  "{admittance: 0.01, window: 0.5}}")
    assert scenario.controller.deformation == DeformationSettings(0.01, 0.5)
    with pytest.raises(ScenarioError, match="^controller.deformation.window must "
                                            "be at least four control periods"):
        load_scenario(data="controller: {mode: deformation, deformation: "
                           "{window: 0.035}}")
    with pytest.raises(ScenarioError,
                       match="^controller.deformation.admittance must be >= 0"):
        load_scenario(data="controller: {mode: deformation, deformation: {admittance: -1}}")
    # The deformation's section is its controller's: under another it is refused.
    with pytest.raises(ScenarioError, match="^controller.deformation does not apply to "
                                            "controller.mode advancement"):
        load_scenario(data="controller: {deformation: {admittance: 0.01}}")


def test_a_push_deforms_the_next_second_and_the_foot_returns():
    push = [WrenchPulse(start=PUSH_START, duration=0.75,
                        wrench=[10.0, 0, 0, 0, 0, 0])]
    logs = {mode: simulate(Scenario(duration=PUSH_START + 2.5, wrenches=push,
                                    controller=Gains(mode=mode)))
            for mode in ("impedance", "deformation")}
    log = logs["deformation"]
    assert build_closed_loop(log.scenario).system("deformation") is not None
    d = log["deformation"][:, :3]
    # The logged trajectory is the path plus the deformation (the same sum).
    np.testing.assert_allclose(log["x_d"], log["x_path"] + d, rtol=0, atol=1e-15)
    # The default admittance: some 2 cm for 10 N over 0.75 s, along the
    # push, twice the impedance's own yield (choices.DeformationSettings).
    assert 1.5e-2 < np.abs(d[:, 0]).max() < 2.5e-2
    assert np.abs(d[:, 1:]).max() < 1e-3
    impedance = logs["impedance"].summary()["path_deviation_m"]
    assert log.summary()["path_deviation_m"] > 2 * impedance
    # A second after the push the window has moved past it: back on the path
    # (under a micrometre: what the F/T estimate reads with no push deforms
    # it; 0.1 mm for the foot, which has had 0.75 s to settle).
    after = log["t"] >= PUSH_START + 0.75 + 1.0
    assert np.abs(d[after]).max() < 1e-6
    assert np.linalg.norm(log["x"] - log["x_path"], axis=1)[after][-1] < 1e-4
    # psi = t throughout, as for the other baselines.
    assert np.abs(log["psi"] - log["t"]).max() < 1e-9
