"""The foot force/torque sensor: compensation, noise model, and noise rejection.

Timing at ``Scenario()``'s rates (1 ms plant step, 10 ms control period
``h``): every block updates at ``t_k = k h``, and the logger records at
``t_k`` the state that the updates at ``t_k`` read. So

* ``wrench_applied[k]`` is the human's held wrench (``human_hold``'s
  state), sampled one plant step before ``t_k``, which acts from ``t_k``;
* ``wrench_measured[k]`` is the sensor's sample taken at ``t_{k-1}``, which
  reads the plant step that starts at ``t_{k-1}``: it is driven by the
  wrench held from ``t_{k-1}``, i.e. ``wrench_applied[k-1]``.

The sensor therefore reads the applied wrench one sample late. Its
``sin^2`` pushes change by at most ``|W| sin(pi h / T) <= |W| pi h / T``
between samples (``|sin^2(x + d) - sin^2 x| = |sin(2x + d) sin d|``).
"""

import math

import numpy as np
import pytest

from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import Scenario, SensorConfig, WrenchPulse, method_config
from trajadv_drake.studies.paper import PUSH_START, REALISTIC_SENSOR, TABLE_I
from trajadv_drake.world.ft_sensor import reading_noise_std

PUSH_DURATION = 0.75  # s, the pushes of pushed()
H = Scenario().control_period  # s, the sensor's and the human's sample period
# The compensation's residual: what the sensor reads beyond the wrench that
# drove the plant step it samples. Measured: ~0.2 mN and ~1e-5 N m in free
# motion, up to ~1.5 mN and ~1e-5 N m during the Table I pushes (it grows
# with the foot's acceleration). The bounds are those these tests have
# always used for the force (free motion) and the torque (during pushes):
# 1e-3 of a 10 N push, and 5x above the largest residual seen.
RESIDUAL_N = 1e-2
RESIDUAL_NM = 1e-2


def pushed(wrench, **kwargs) -> Scenario:
    return Scenario(duration=2.5, wrenches=[WrenchPulse(
        start=1.0, duration=PUSH_DURATION, wrench=[float(f) for f in wrench])],
        **kwargs)


def previous(samples: np.ndarray) -> np.ndarray:
    """``samples[k-1]`` at row k (zero at row 0, before any push)."""
    return np.vstack([np.zeros((1, samples.shape[1])), samples[:-1]])


def test_the_rates_these_bounds_are_derived_for():
    # The numbers in the comments below are for these defaults; the bounds
    # themselves are computed from H.
    assert Scenario().plant_time_step == 0.001
    assert H == 0.01


@pytest.fixture(scope="module")
def table_runs():
    return {name: simulate(pushed(wrench)) for name, (wrench, _) in TABLE_I.items()}


def test_free_motion_reads_about_zero(table_runs):
    for name, log in table_runs.items():
        applied = log["wrench_applied"]
        # Free: no push held at the sample, nor at the one the sensor read
        # (wrench_applied[k-1], see the module docstring). The sample right
        # after a push ends still reads its last held value, 10 N
        # sin^2(pi h / T) = 18 mN, so it is not free motion.
        free = np.all(applied == 0, axis=1) & np.all(previous(applied) == 0,
                                                      axis=1)
        assert free.sum() > 100, name  # 1 s before and 0.7 s after the push
        force = np.linalg.norm(log["wrench_measured"][free, :3], axis=1)
        # A 0.5 N bound (a twentieth of Table I's 10 N pushes); the
        # compensated weld reads ~0.2 mN here, while
        # the foot's uncompensated weight alone is 3.76 N.
        assert force.max() < 0.5, name
        assert force.max() < RESIDUAL_N, name
        torque = np.linalg.norm(log["wrench_measured"][free, 3:], axis=1)
        assert torque.max() < RESIDUAL_NM, name


def test_measured_matches_applied_during_the_papers_pushes(table_runs):
    for name, (wrench, _) in TABLE_I.items():
        log = table_runs[name]
        measured, applied = log["wrench_measured"], log["wrench_applied"]
        on = np.any(applied != 0, axis=1)
        error = measured[on] - applied[on]
        # Unaligned, the error is the one-sample lag: at most the push's
        # change over one period, |F| pi h / T (|F| = 10 N: 0.419 N; Table I
        # b and c, |F| = 11.2 N: 0.468 N), plus the residual. It is within
        # 0.5 N (a twentieth of the push) for every Table I push.
        lag_bound = np.linalg.norm(wrench[:3]) * math.pi * H / PUSH_DURATION
        assert lag_bound + RESIDUAL_N < 0.5, name
        assert np.linalg.norm(error[:, :3], axis=1).max() < 0.5, name
        assert (np.linalg.norm(error[:, :3], axis=1).max()
                < lag_bound + RESIDUAL_N), name
        # The pushes have no torque: the torque error is the residual only.
        assert np.linalg.norm(error[:, 3:], axis=1).max() < RESIDUAL_NM, name
        # Aligned with the wrench it read, the sensor is exact to the
        # residual, over the whole run.
        aligned = measured - previous(applied)
        assert np.linalg.norm(aligned[:, :3], axis=1).max() < RESIDUAL_N, name
        assert np.linalg.norm(aligned[:, 3:], axis=1).max() < RESIDUAL_NM, name
        # ... and the lag is really there: the unaligned error is the
        # push's slope, not round-off (half the bound is reached).
        assert (np.linalg.norm(error[:, :3], axis=1).max()
                > 0.5 * lag_bound), name


def test_without_inertia_compensation_the_push_reads_wrong():
    full = simulate(pushed([10, 0, 0, 0, 0, 0]))
    weight_only = simulate(pushed(
        [10, 0, 0, 0, 0, 0], sensor=SensorConfig(compensation="weight")))

    def error(log):
        # Against the wrench the sample read (wrench_applied[k-1]), over the
        # samples that read the push: the one-sample lag (up to 0.42 N here)
        # is taken out, so what is left is the compensation's error alone.
        read = previous(log["wrench_applied"])
        on = np.any(read != 0, axis=1)
        return np.abs(log["wrench_measured"][on, 0] - read[on, 0]).max()

    # The foot (0.38 kg) accelerates at several m/s^2 under the push: its
    # inertial force is over 1 N, which only the full compensation removes.
    assert error(weight_only) > 1.0
    assert error(full) < RESIDUAL_N


def test_noise_has_the_configured_statistics_and_is_seeded():
    std = np.array([0.5, 0.4, 0.3, 0.02, 0.03, 0.01])
    bias = np.array([0.2, -0.1, 0.05, 0.0, 0.01, -0.02])
    sensor = SensorConfig(noise_std=list(std), bias=list(bias))
    # 40 s at 10 ms: 4000 samples, as many as the 4 s at 1 ms this test
    # used to take, so the bounds below are as tight as before.
    log = simulate(Scenario(duration=40.0, sensor=sensor))
    noise = log["wrench_measured"][1:]  # row 0 is the state before any sample
    n = len(noise)
    assert n == 4000
    # The compensated reading is ~0 in free motion (at most 1e-3 of each
    # std), so the sample mean and std are the bias and std to within their
    # sampling error (5 sigma: std/sqrt(n) for the mean, per component,
    # std/sqrt(2n) for the std).
    mean_error = np.abs(noise.mean(axis=0) - bias)
    assert np.all(mean_error < 5 * std / math.sqrt(n)), mean_error
    np.testing.assert_allclose(noise.std(axis=0), std,
                               rtol=5 / math.sqrt(2 * n))
    # A fresh sample each period (the noise source runs at the sensor's
    # period): the lag-1 autocorrelation is 0 to within 5 / sqrt(n).
    centered = noise - noise.mean(axis=0)
    rho_1 = ((centered[1:] * centered[:-1]).sum(axis=0)
             / (centered * centered).sum(axis=0))
    assert np.abs(rho_1).max() < 5 / math.sqrt(n)
    # Seeded: the same seed gives the same samples (a shorter run is the
    # long one's prefix), another seed others.
    again = simulate(Scenario(duration=4.0, sensor=sensor))
    m = len(again["t"])
    np.testing.assert_array_equal(again["wrench_measured"],
                                  log["wrench_measured"][:m])
    other = simulate(Scenario(duration=4.0, sensor=sensor, seed=1))
    assert not np.array_equal(other["wrench_measured"],
                              log["wrench_measured"][:m])


def test_low_pass_reduces_the_noise_as_a_first_order_filter():
    cutoff = 10.0
    sensor = SensorConfig(noise_std=[0.5] * 3 + [0.0] * 3, cutoff=cutoff)
    log = simulate(Scenario(duration=10.0, sensor=sensor))
    # The filter runs at the sensor's period h = 10 ms: a = 0.467.
    a = 1 - math.exp(-2 * math.pi * cutoff * H)
    rho = 1 - a
    # White noise through y_k = (1-a) y_{k-1} + a u_k has the variance
    # a / (2 - a) of its input (in steady state, after the ~1/a = 2-sample
    # rise; the first 0.2 s are left out).
    expected = 0.5 * math.sqrt(a / (2 - a))
    # ... which is the noise the classifier's dead band is told of.
    assert reading_noise_std(sensor.noise_std, cutoff, H)[0] == pytest.approx(
        expected, rel=1e-12)
    assert method_config(Scenario(sensor=sensor)).wrench_noise_force \
        == pytest.approx([expected] * 3, rel=1e-12)
    filtered = log["wrench_measured"][20:, :3]
    n = len(filtered)
    std = filtered.std(axis=0)
    # The samples are an AR(1) series with coefficient rho: the sample
    # variance's error is that of n (1 - rho^2) / (1 + rho^2) independent
    # samples (~550 here, ~500 for the 8 s at 1 ms this test used to run),
    # so the std is known to 5 / sqrt(2 n_eff) (5 sigma; 15% here).
    n_eff = n * (1 - rho**2) / (1 + rho**2)
    np.testing.assert_allclose(std, expected, rtol=5 / math.sqrt(2 * n_eff))
    # First order: the lag-1 autocorrelation is rho (white noise: 0), known
    # to sqrt((1 - rho^2) / n) (5 sigma: 0.14).
    centered = filtered - filtered.mean(axis=0)
    rho_1 = ((centered[1:] * centered[:-1]).sum(axis=0)
             / (centered * centered).sum(axis=0))
    np.testing.assert_allclose(rho_1, rho,
                               atol=5 * math.sqrt((1 - rho**2) / n))


# The noisy sensor: 1 N and 0.03 N m of white noise per axis.
STATED_NOISE = [1.0, 1.0, 1.0, 0.03, 0.03, 0.03]


@pytest.mark.parametrize("period, cutoff, seed", [
    (0.01, 0.0, 3), (0.01, 0.0, 11), (0.01, 20.0, 3), (0.01, 20.0, 11),
    (0.001, 0.0, 3), (0.001, 20.0, 11)])
def test_stated_noise_never_advances_psi_and_push_a_still_does(period, cutoff,
                                                               seed):
    """The classifier's dead band follows the stated noise, at either rate,
    with or without the low-pass: the 8 s before Table I's push (a) are a
    run with no push, and the push still advances psi by over 1 s."""
    sensor = SensorConfig(noise_std=STATED_NOISE, cutoff=cutoff)
    log = simulate(Scenario(
        duration=PUSH_START + 1.5, control_period=period, seed=seed,
        sensor=sensor, wrenches=[WrenchPulse(start=PUSH_START,
                                             wrench=TABLE_I["a"][0])]))
    before = log["t"] < PUSH_START
    lead = log["psi"] - log["t"]
    # The promise: under 0.01 s in 60 s; over these 8 s, pro rata (1.3 ms).
    assert lead[before].max() < 0.01 * PUSH_START / 60
    # 4 sigma: the gate opens on noise on 3e-5 of the steps, expected; at
    # most 1 in 1000 here (8 of 8000 steps at 1 kHz).
    opened = np.any(log["correction"][before] != 0, axis=1)
    assert opened.mean() <= 1e-3
    assert lead[-1] > 1.0


def test_realistic_noise_does_not_advance_psi_in_60_s_at_10_ms():
    # The reproduction's sensor (0.2 N, 20 Hz): its dead band (4 sigma of
    # the alpha its noise gives) keeps the gate shut all but a few steps in
    # 60 s, and psi = t to well under a control step.
    log = simulate(Scenario(duration=60.0, sensor=REALISTIC_SENSOR))
    assert np.mean(np.any(log["correction"] != 0, axis=1)) <= 1e-3
    assert abs(log.summary()["advancement_s"]) < 1e-3


def test_noise_still_lets_an_assistive_push_advance():
    sensor = SensorConfig(noise_std=[0.5, 0.5, 0.5, 0.0, 0.0, 0.0])
    noisy = simulate(Scenario(duration=PUSH_START + 2.0, sensor=sensor,
                              wrenches=[WrenchPulse(start=PUSH_START)]))
    assert noisy.summary()["advancement_s"] > 0.1


def test_gaussian_noise_is_a_function_of_the_seed_and_the_sample_index():
    from trajadv_drake.world.sensor_noise import BLOCK, GaussianNoise

    h = 0.01
    noise = GaussianNoise(6, h)
    context = noise.CreateDefaultContext()
    noise.set_seed(context, 7)
    port = noise.get_output_port()

    def at(t, ctx=context):
        ctx.SetTime(t)
        return port.Eval(ctx).copy()

    # Held over the period: the same sample from t_k to just before t_{k+1}.
    k = BLOCK - 1  # the last sample of the first block, then the next block's first
    np.testing.assert_array_equal(at(k * h), at((k + 0.99) * h))
    assert not np.array_equal(at(k * h), at((k + 1) * h))
    # Sample k is row k % BLOCK of numpy's default_rng([seed, k // BLOCK]).
    first_block = np.random.default_rng([7, 0]).standard_normal((BLOCK, 6))
    second_block = np.random.default_rng([7, 1]).standard_normal((BLOCK, 6))
    np.testing.assert_array_equal(at(3 * h), first_block[3])
    np.testing.assert_array_equal(at(k * h), first_block[k])
    np.testing.assert_array_equal(at((k + 1) * h), second_block[0])
    # A copy of the context continues the same sequence; another seed differs.
    copy = context.Clone()
    np.testing.assert_array_equal(at(5 * h, copy), first_block[5])
    noise.set_seed(copy, 8)
    assert not np.array_equal(at(5 * h, copy), first_block[5])
    # Read out of order, the samples are the same (no state is updated).
    np.testing.assert_array_equal(at(3 * h), first_block[3])


def test_gaussian_noise_in_a_simulation_reads_its_block_from_its_state():
    """Initialized, the noise's state holds the current block's index, set again
    every BLOCK periods: the same samples as drawn on demand."""
    from pydrake.systems.analysis import Simulator

    from trajadv_drake.world.sensor_noise import BLOCK, GaussianNoise

    h = 0.01
    noise = GaussianNoise(6, h)
    simulator = Simulator(noise)
    context = simulator.get_mutable_context()
    noise.set_seed(context, 7)
    simulator.Initialize()
    port = noise.get_output_port()
    first_block = np.random.default_rng([7, 0]).standard_normal((BLOCK, 6))
    second_block = np.random.default_rng([7, 1]).standard_normal((BLOCK, 6))
    assert context.get_discrete_state(0).GetAtIndex(0) == 0.0  # block 0
    simulator.AdvanceTo(5 * h)
    np.testing.assert_array_equal(port.Eval(context), first_block[5])
    simulator.AdvanceTo((BLOCK + 2) * h)
    assert context.get_discrete_state(0).GetAtIndex(0) == 1.0  # the next block
    np.testing.assert_array_equal(port.Eval(context), second_block[2])
