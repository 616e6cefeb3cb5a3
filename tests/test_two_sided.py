"""Two-sided advancement (``psi_dot_lower < 1``): the law, the classifier, the loop.

Fixed inputs against the formulas written out here, then a closed loop in
which a push against the path slows the task (the one-sided paper's law
rejects it and keeps psi = t).
"""

from __future__ import annotations

import numpy as np
import pytest

from trajadv_drake.method.core.advancement import Advancement
from trajadv_drake.method.core.classifier import classify
from trajadv_drake.method.core.laws import advancement_rate, authors_rate, hindering_rate
from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import Scenario, ScenarioError, WrenchPulse, load_scenario
from trajadv_drake.studies.paper import PUSH_START, REALISTIC_SENSOR

H = 0.01
D_PSI = np.array([0, 0, 0, 0.025, 0, 0])  # d_psi x_d along +x, m per unit psi


def test_the_rate_is_clamped_to_the_lower_bound():
    # The frame at 0.3 and at -2 times the path's speed (held back, pushed
    # backwards): the least-squares ratio xdot^T d / (|d|^2 + reg).
    for k, expected in ((0.3, 0.3 / (1 + 1e-4 / 0.025**2)), (-2.0, 0.2)):
        xdot = k * D_PSI
        rate = advancement_rate(xdot, D_PSI, psi_dot_upper=10.0,
                                regularization=1e-4, psi_dot_lower=0.2)
        assert rate == pytest.approx(expected, rel=1e-12)
    # The paper's law (psi_dot_lower = 1) gives 1 at both.
    assert advancement_rate(0.3 * D_PSI, D_PSI, psi_dot_upper=10.0,
                            regularization=1e-4) == 1.0
    omega_f = np.array([0, 0, 0, -3.0, 0, 0])
    n, d = 0.3 * D_PSI @ omega_f, D_PSI @ omega_f
    assert authors_rate(0.3 * D_PSI, D_PSI, omega_f, psi_dot_upper=10.0,
                        regularization=1e-6, psi_dot_lower=0.1) == pytest.approx(
        n * d / (d * d + 1e-6), rel=1e-12)


def test_the_hindering_rate():
    # The least-squares rate xdot^T d / |d|^2, clamped to [psi_dot_lower, 1].
    for k, expected in ((0.6, 0.6), (0.1, 0.2), (1.7, 1.0), (-1.0, 0.2)):
        xdot = k * D_PSI + np.array([0.1, 0, 0, 0, 0.01, 0])  # and across
        assert hindering_rate(xdot, D_PSI, psi_dot_lower=0.2, band=1e-4) == \
            pytest.approx(expected, rel=1e-12)
    # Within the turning-point band |d|^2 <= reg the ratio is not taken: 1.
    slow = 0.009 * D_PSI / 0.025  # |d|^2 = 8.1e-5 m^2
    assert hindering_rate(0.3 * slow, slow, psi_dot_lower=0.2, band=1e-4) == 1.0
    assert hindering_rate(0.3 * slow, slow, psi_dot_lower=0.2, band=0.0) == \
        pytest.approx(0.3, rel=1e-12)


def test_the_classifier_lets_a_hindering_push_through():
    xdot_d = np.array([0, 0, 0, 0.2, 0, 0])
    omega_f = np.array([0.5, 0, 0, -3.0, 1.0, 0])  # against the motion
    alpha, correction = classify(omega_f, xdot_d, 0.1, two_sided=True)
    assert alpha == -3.0
    # (alpha + alpha_min) along xdot_d / |xdot_d|: -2.9 m/s^2 along x.
    np.testing.assert_array_equal(correction, [0, 0, 0, -2.9, 0, 0])
    # One-sided (the paper's): no correction; inside the dead band: none.
    assert not classify(omega_f, xdot_d, 0.1)[1].any()
    assert not classify(0.02 * omega_f, xdot_d, 0.1, two_sided=True)[1].any()
    # A helpful push is let through as before.
    np.testing.assert_array_equal(
        classify(-omega_f, xdot_d, 0.1, two_sided=True)[1], [0, 0, 0, 2.9, 0, 0])


def advance(xdot, correction, **kwargs):
    system = Advancement(period=H, psi_dot_upper=10.0, regularization=1e-4,
                         psi_dot_lower=0.2, **kwargs)
    context = system.CreateDefaultContext()
    for name, value in (("xdot", xdot), ("d_psi_x_d", D_PSI),
                        ("correction", correction)):
        system.GetInputPort(name).FixValue(context, value)
    return system.EvalUniquePeriodicDiscreteUpdate(context).get_vector(
        1).GetAtIndex(0)


def test_the_correction_sets_the_side_of_the_clamp():
    hindering, helping = -0.4 * D_PSI / 0.025, 0.4 * D_PSI / 0.025
    ratio = lambda k: k / (1 + 1e-4 / 0.025**2)  # noqa: E731
    # Held back by a hindering push: the unregularized ratio, in
    # [psi_dot_lower, 1] (hindering_rate), the frame at half the path's speed.
    assert advance(0.5 * D_PSI, hindering) == pytest.approx(0.5, rel=1e-12)
    assert advance(0.1 * D_PSI, hindering) == 0.2
    # Running ahead while a hindering push is on (its recoil): 1, not a lead.
    assert advance(4.0 * D_PSI, hindering) == 1.0
    # A helpful push with the frame slower than the path: 1, not a slowdown.
    assert advance(0.5 * D_PSI, helping) == 1.0
    assert advance(4.0 * D_PSI, helping) == pytest.approx(ratio(4.0), rel=1e-12)
    # No correction: 1 (the gate); the literal law takes the ratio either way.
    assert advance(0.5 * D_PSI, np.zeros(6)) == 1.0
    assert advance(0.5 * D_PSI, np.zeros(6), gate=False) == pytest.approx(
        ratio(0.5), rel=1e-12)


def test_the_key_is_checked():
    assert load_scenario(data="psi_dot_lower: 0.25").psi_dot_lower == 0.25
    for bad in ("0", "1.5", "-0.1"):
        with pytest.raises(ScenarioError, match=r"^psi_dot_lower must be in \(0, 1\]"):
            load_scenario(data=f"psi_dot_lower: {bad}")


HOLD_BACK = [WrenchPulse(start=PUSH_START, duration=0.75,
                         wrench=[-10.0, 0, 0, 0, 0, 0])]


@pytest.fixture(scope="module")
def held_back():
    """A 10 N push against the path's motion at t = 8 s, one- and two-sided."""
    runs = {}
    for lower in (1.0, 0.5):
        runs[lower] = simulate(Scenario(duration=PUSH_START + 2.0,
                                        psi_dot_lower=lower, wrenches=HOLD_BACK))
    return runs


def test_a_person_holding_the_robot_back_slows_the_task(held_back):
    paper, two_sided = held_back[1.0], held_back[0.5]
    # The paper's law rejects the push: psi = t (round-off of a sum of steps).
    assert np.abs(paper["psi"] - paper["t"]).max() < 1e-9
    # Two-sided: the task falls behind, by 0.1 s (10 control periods) at
    # least, psi_dot within [0.5, 1] throughout and at 0.5 somewhere.
    lag = two_sided["psi"] - two_sided["t"]
    assert lag[-1] < -0.1
    assert two_sided["psi_dot"].min() == 0.5 and two_sided["psi_dot"].max() == 1.0
    # The person moved the foot: the correction let the push through.
    assert two_sided.tracking_error().max() > 5 * paper.tracking_error().max()


def test_sensor_noise_alone_does_not_slow_the_task():
    """With the reproduction's sensor noise and no push, psi = t.

    The classifier's noise band (``noise_band``, from the sensor's stated
    noise) keeps the gate shut on either side: the hindering side no more
    opens on noise than the helpful one.
    """
    log = simulate(Scenario(duration=PUSH_START, psi_dot_lower=0.25,
                            sensor=REALISTIC_SENSOR))
    assert log["psi_dot"].min() == 1.0 and log["psi_dot"].max() == 1.0
    # psi is a sum of control periods: round-off only.
    assert np.abs(log["psi"] - log["t"]).max() < 1e-9
