"""The foot force/torque sensor: compensation, noise model, and noise rejection."""

import math

import numpy as np
import pytest

from trajadv_drake.reproduction import PUSH_START, TABLE_I
from trajadv_drake.scenario import Scenario, SensorConfig, WrenchPulse
from trajadv_drake.simulation import simulate


def pushed(wrench, **kwargs) -> Scenario:
    return Scenario(duration=2.5, wrenches=[WrenchPulse(
        start=1.0, duration=0.75, wrench=[float(f) for f in wrench])], **kwargs)


@pytest.fixture(scope="module")
def table_runs():
    return {name: simulate(pushed(wrench)) for name, (wrench, _) in TABLE_I.items()}


def test_free_motion_reads_about_zero(table_runs):
    for name, log in table_runs.items():
        free = np.all(log["wrench_applied"] == 0, axis=1)
        force = np.linalg.norm(log["wrench_measured"][free, :3], axis=1)
        # The bound; the compensated weld reads ~0.2 mN here, while
        # the foot's uncompensated weight alone is 3.76 N.
        assert force.max() < 0.5, name
        assert force.max() < 1e-2, name


def test_measured_matches_applied_during_the_papers_pushes(table_runs):
    for name, log in table_runs.items():
        on = np.any(log["wrench_applied"] != 0, axis=1)
        error = log["wrench_measured"][on] - log["wrench_applied"][on]
        # The sensor is sampled one control period after the push it reads:
        # its lag is the pulse's slope times 1 ms, at most 10 N * pi / 0.75 s
        # * 1 ms = 0.042 N, far below the 0.5 N.
        assert np.linalg.norm(error[:, :3], axis=1).max() < 0.5, name
        assert np.linalg.norm(error[:, :3], axis=1).max() < 0.05, name
        assert np.linalg.norm(error[:, 3:], axis=1).max() < 0.01, name


def test_without_inertia_compensation_the_push_reads_wrong():
    full = simulate(pushed([10, 0, 0, 0, 0, 0]))
    weight_only = simulate(pushed(
        [10, 0, 0, 0, 0, 0], sensor=SensorConfig(compensation="weight")))
    on = np.any(full["wrench_applied"] != 0, axis=1)
    error = lambda log: np.abs(log["wrench_measured"][on, 0]
                               - log["wrench_applied"][on, 0]).max()
    # The foot (0.38 kg) accelerates at several m/s^2 under the push: its
    # inertial force is over 1 N, which only the full compensation removes.
    assert error(weight_only) > 1.0
    assert error(full) < 0.05


def test_noise_has_the_configured_statistics_and_is_seeded():
    std = [0.5, 0.4, 0.3, 0.02, 0.03, 0.01]
    bias = [0.2, -0.1, 0.05, 0.0, 0.01, -0.02]
    sensor = SensorConfig(noise_std=std, bias=bias)
    log = simulate(Scenario(duration=4.0, sensor=sensor))
    noise = log["wrench_measured"][1:]  # the first sample precedes any step
    n = len(noise)
    # The compensated reading is ~0 in free motion (1e-3 of the std), so the
    # sample mean and std are the bias and std to within their sampling error
    # (5 sigma: std/sqrt(n) for the mean, std/sqrt(2n) for the std).
    np.testing.assert_allclose(noise.mean(axis=0), bias,
                               atol=5 * max(std) / math.sqrt(n))
    np.testing.assert_allclose(noise.std(axis=0), std,
                               rtol=5 / math.sqrt(2 * n))
    again = simulate(Scenario(duration=4.0, sensor=sensor))
    np.testing.assert_array_equal(again["wrench_measured"], log["wrench_measured"])
    other = simulate(Scenario(duration=4.0, sensor=sensor, seed=1))
    assert not np.array_equal(other["wrench_measured"], log["wrench_measured"])


def test_low_pass_reduces_the_noise_as_a_first_order_filter():
    cutoff, h = 10.0, 1e-3
    sensor = SensorConfig(noise_std=[0.5] * 3 + [0.0] * 3, cutoff=cutoff)
    log = simulate(Scenario(duration=8.0, sensor=sensor))
    a = 1 - math.exp(-2 * math.pi * cutoff * h)
    # White noise through y_k = (1-a) y_{k-1} + a u_k has the variance
    # a / (2 - a) of its input (in steady state, after the 16 ms rise).
    expected = 0.5 * math.sqrt(a / (2 - a))
    std = log["wrench_measured"][200:, :3].std(axis=0)
    # The samples are correlated over ~1/a = 16 steps: 8000 samples hold ~500
    # independent ones, so the std is known to ~5/sqrt(2*500) = 16%.
    np.testing.assert_allclose(std, expected, rtol=0.16)


def test_half_newton_noise_does_not_advance_psi_in_60_s():
    sensor = SensorConfig(noise_std=[0.5, 0.5, 0.5, 0.0, 0.0, 0.0])
    log = simulate(Scenario(duration=60.0, sensor=sensor))
    # The noisy wrench does open the classifier (positive alpha about half
    # of the time), so the rejection is the regularization's, not a switch.
    assert np.mean(np.any(log["correction"] != 0, axis=1)) > 0.2
    assert log.summary()["advancement_s"] < 0.01


def test_noise_still_lets_an_assistive_push_advance():
    sensor = SensorConfig(noise_std=[0.5, 0.5, 0.5, 0.0, 0.0, 0.0])
    noisy = simulate(Scenario(duration=PUSH_START + 2.0, sensor=sensor,
                              wrenches=[WrenchPulse(start=PUSH_START)]))
    assert noisy.summary()["advancement_s"] > 0.1
