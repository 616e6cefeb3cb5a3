"""The protocol's metrics of summary.json, each against an independent computation.

Synthetic logs with values worked out here (a minimum-jerk movement's
dimensionless jerk in closed form), then a run's summary.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import Scenario, WrenchPulse
from trajadv_drake.world import metrics

H = 0.01


def test_forces_over_the_hold():
    wrench = np.zeros((6, 6))
    wrench[1, :3] = [3.0, 4.0, 0.0]  # 5 N
    wrench[2, :3] = [0.0, 0.0, -1.0]  # 1 N
    wrench[3, 3:] = [0.2, 0.0, 0.0]  # a torque only: held, 0 N of force
    assert metrics.hold(wrench).tolist() == [False, True, True, True, False, False]
    assert metrics.rms_force(wrench) == pytest.approx(math.sqrt((25 + 1 + 0) / 3))
    assert metrics.peak_force(wrench) == 5.0
    assert metrics.rms_force(np.zeros((4, 6))) == 0.0


def test_work_is_split_by_sign():
    t = np.arange(5) * H
    x = np.array([[0, 0, 0], [1, 0, 0], [3, 0, 0], [2, 0, 0], [2, 1, 0]]) * 1e-3
    xdot = np.zeros((5, 6))
    xdot[:, 3:] = [[0, 0, 1.0]] * 5  # turning about z at 1 rad/s
    wrench = np.zeros((5, 6))
    wrench[:, 0] = [10.0, 10.0, 10.0, 10.0, 0.0]  # along +x
    wrench[:, 5] = [0.0, -0.5, 0.0, 0.0, 0.0]  # a torque against the turn
    # Per period: 10 N x 1 mm, 10 N x 2 mm - 0.5 N m x 1 rad/s x 10 ms,
    # 10 N x -1 mm, 10 N x 0 m.
    expected = [0.01, 0.02 - 0.005, -0.01, 0.0]
    np.testing.assert_allclose(metrics.work_steps(t, x, xdot, wrench), expected,
                               atol=1e-15)


def test_path_deviation():
    x = np.array([[0.0, 0, 0], [0.003, 0.004, 0], [0.001, 0, 0]])
    assert metrics.path_deviation(x, np.zeros((3, 3))) == pytest.approx(0.005)


def test_log_dimensionless_jerk_of_a_minimum_jerk_movement():
    # v = D/T 30 tau^2 (1 - tau)^2: v_peak = 1.875 D/T and
    # int |d^2v/dt^2|^2 dt = 720 D^2 / T^5, so the dimensionless jerk is
    # 720 / 1.875^2 = 204.8 whatever D and T.
    T, D = 1.5, 0.04
    t = np.arange(0.0, T + H / 2, H)
    tau = t / T
    speed = D / T * 30 * tau**2 * (1 - tau) ** 2
    on = np.ones(t.size, dtype=bool)
    ldlj = metrics.log_dimensionless_jerk(t, speed, on)
    # Central differences at 100 samples per T: O(h^2), 0.5 % of 204.8.
    assert ldlj == pytest.approx(-math.log(204.8), abs=5e-3)
    # A tremor on the same movement is jerkier: more negative.
    tremor = speed + 0.002 * np.sin(2 * math.pi * 8 * t)
    assert metrics.log_dimensionless_jerk(t, tremor, on) < ldlj - 1.0
    # Only the hold counts; too short a hold, or no motion: undefined.
    padded = np.concatenate([np.full(20, 0.3), speed, np.full(20, 0.3)])
    t_padded = np.arange(padded.size) * H
    on_padded = np.zeros(padded.size, dtype=bool)
    on_padded[20:20 + speed.size] = True
    assert metrics.log_dimensionless_jerk(t_padded, padded, on_padded) == ldlj
    assert metrics.log_dimensionless_jerk(t, speed, on & (t < 2 * H)) is None
    assert metrics.log_dimensionless_jerk(t, 0 * speed, on) is None


def test_a_runs_summary_has_the_metrics():
    log = simulate(Scenario(duration=9.0, wrenches=[
        WrenchPulse(start=8.0, duration=0.75, wrench=[10.0, 0, 0, 0, 0, 0])]))
    s = log.summary()
    force = np.linalg.norm(log["wrench_applied"][:, :3], axis=1)
    assert s["peak_force_n"] == float(force.max())
    assert s["rms_force_n"] == pytest.approx(
        math.sqrt(np.mean(force[force > 0] ** 2)), rel=1e-12)
    # The sin^2 pulse: its RMS over the pulse is sqrt(3/8) of its peak
    # (the held samples of a 10 N pulse; 1 % for the sampling).
    assert s["rms_force_n"] == pytest.approx(10.0 * math.sqrt(3 / 8), rel=1e-2)
    work = float(np.sum(np.einsum("ij,ij->i", log["wrench_applied"][:-1, :3],
                                  np.diff(log["x"], axis=0))))
    assert s["human_work_positive_j"] + s["human_work_negative_j"] == pytest.approx(
        work, rel=1e-12)
    assert s["human_work_positive_j"] > 0.1 >= -s["human_work_negative_j"]
    # Off the deformation mode the tracked path is the scenario's.
    assert s["path_deviation_m"] == s["max_tracking_error_m"]
    assert s["log_dimensionless_jerk"] < 0.0
