"""Phase stopping (``law: phase_stopping``): ``psi_dot = 1 / (1 + k ||x - x_d||^2)``.

The rate against the formula, the Advancement system with fixed inputs (no
gate: it slows whatever the push), and the closed loop: a person holding
the foot back by a few millimetres visibly slows the task.
"""

from __future__ import annotations

import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from test_laws import task_terms

from trajadv_drake.method.core.advancement import Advancement
from trajadv_drake.method.core.config import MethodSettings
from trajadv_drake.method.core.laws import phase_stopping_rate
from trajadv_drake.robots.icub_leg import HOME, make_leg_plant
from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import Scenario, ScenarioError, WrenchPulse, load_scenario
from trajadv_drake.studies.paper import PUSH_START

H = 0.01
K = MethodSettings().phase_stopping_gain


def test_the_rate_is_the_formula():
    error = np.array([0.003, -0.001, 0.002])
    assert phase_stopping_rate(error, gain=2e5) == pytest.approx(
        1.0 / (1.0 + 2e5 * 14e-6), rel=1e-12)
    assert phase_stopping_rate(np.zeros(3), gain=K) == 1.0
    # The default: 3 mm off the path halves the phase's rate, or nearly
    # (1 / (1 + 0.9)); 0.1 mm (a noisy sensor's tracking error) costs 0.1 %.
    assert phase_stopping_rate(np.array([0.003, 0, 0]), gain=K) == pytest.approx(
        1 / 1.9, rel=1e-12)
    assert phase_stopping_rate(np.array([1e-4, 0, 0]), gain=K) > 0.999


def test_the_system_slows_by_the_tracking_error_whatever_the_gate():
    plant = make_leg_plant(time_step=0.001)
    state = np.concatenate([HOME, np.zeros(plant.num_velocities())])
    terms = task_terms(plant, state)
    offset = np.array([-0.004, 0.001, 0.0])
    x_d = np.concatenate([[1.0, 0, 0, 0], terms.position - offset])
    system = Advancement(period=H, psi_dot_upper=10.0, regularization=1e-4,
                         law="phase_stopping", phase_stopping_gain=K)
    context = system.CreateDefaultContext()
    context.SetDiscreteState(0, [2.0])
    system.GetInputPort("task_terms").FixValue(context, AbstractValue.Make(terms))
    system.GetInputPort("x_d").FixValue(context, x_d)
    # No correction connected at all: the law reads only the error.
    values = system.EvalUniquePeriodicDiscreteUpdate(context)
    expected = 1.0 / (1.0 + K * float(offset @ offset))
    assert values.get_vector(1).GetAtIndex(0) == pytest.approx(expected, rel=1e-12)
    assert values.get_vector(0).GetAtIndex(0) == pytest.approx(2.0 + H * expected,
                                                               rel=1e-12)


def test_the_key_is_checked():
    assert load_scenario(data="law: phase_stopping").law == "phase_stopping"
    with pytest.raises(ScenarioError, match="^phase_stopping_gain must be >= 0"):
        load_scenario(data="phase_stopping_gain: -1")


@pytest.fixture(scope="module")
def runs():
    """No push, and a 3 N push against the motion at t = 8 s for 0.75 s."""
    push = [WrenchPulse(start=PUSH_START, duration=0.75,
                        wrench=[-3.0, 0, 0, 0, 0, 0])]
    return {name: simulate(Scenario(duration=PUSH_START + 2.0,
                                    law="phase_stopping", wrenches=wrenches))
            for name, wrenches in (("quiet", []), ("held", push))}


def test_holding_the_foot_back_a_few_millimetres_slows_the_task(runs):
    quiet, held = runs["quiet"], runs["held"]
    # On the path, the phase runs with time: the loop's own tracking error
    # (some 10 um) costs under a millisecond over 10 s.
    assert abs(quiet["psi"][-1] - quiet["t"][-1]) < 1e-3
    # Held back by a few mm (the correction lets the hindering push move the
    # foot), psi_dot drops below one half and the task falls 0.1 s behind
    # (10 control periods) at least; it never runs ahead.
    error = held.tracking_error().max()
    assert 2e-3 < error < 6e-3
    assert held["psi_dot"].min() < 0.5 and held["psi_dot"].max() <= 1.0
    assert held["psi"][-1] - held["t"][-1] < -0.1
