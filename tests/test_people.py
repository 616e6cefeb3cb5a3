"""People with other intents: the spring human who wants the path slower or displaced.

The wrench of ``SpringHuman`` at fixed states and times against its formula
written out here, and closed loops in which the offset person pulls the foot
off the path and the slower person holds it back.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_laws import kinematics

from trajadv_drake.method.core.config import Gains
from trajadv_drake.method.core.path import Sinusoid
from trajadv_drake.robots.icub_leg import FOOT, HOME, make_leg_plant
from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import HumanConfig, Scenario, ScenarioError, load_scenario
from trajadv_drake.world.spring_human import Spring, SpringHuman

SLOW_AND_AWAY = Spring(stiffness=500.0, damping=20.0, speed=0.5, start=1.0,
                       duration=2.0, offset=(0.0, 0.02, -0.01), offset_time=0.8)


def test_the_wrench_pulls_towards_the_slower_displaced_path():
    plant = make_leg_plant(time_step=0.001)
    rng = np.random.default_rng(7)
    state = np.concatenate([np.asarray(HOME) + rng.uniform(-0.1, 0.1, 6),
                            rng.uniform(-0.5, 0.5, 6)])
    foot = plant.GetFrameByName(FOOT)
    X_WF = foot.CalcPoseInWorld(plant.CreateDefaultContext())
    path = Sinusoid(X_WF.translation(), X_WF.rotation(), axis="x",
                    amplitude=0.05, frequency=0.1)
    system = SpringHuman(plant, foot, path, SLOW_AND_AWAY)
    context = system.CreateDefaultContext()
    system.GetInputPort("plant_state").FixValue(context, state)
    p_WF, _, J, _, _ = kinematics(plant, state)
    v_WF = (J @ state[6:])[3:]
    offset = np.array([0.0, 0.02, -0.01])
    w = 2 * math.pi * 0.1
    for t in (1.0, 1.3, 1.8, 2.5):
        context.SetTime(t)
        tau = min((t - 1.0) / 0.8, 1.0)
        s = 6 * tau**5 - 15 * tau**4 + 10 * tau**3  # minimum jerk
        ds = (30 * tau**4 - 60 * tau**3 + 30 * tau**2) / 0.8
        psi_h = 1.0 + 0.5 * (t - 1.0)  # the path at half speed
        x_h = X_WF.translation() + [0.05 * math.sin(w * psi_h), 0, 0] + s * offset
        v_h = np.array([0.5 * 0.05 * w * math.cos(w * psi_h), 0, 0]) + ds * offset
        force = 500.0 * (x_h - p_WF) + 20.0 * (v_h - v_WF)
        # Kinematics on two contexts, same Drake calls: round-off.
        np.testing.assert_allclose(system.GetOutputPort("wrench").Eval(context),
                                   np.concatenate([np.zeros(3), force]),
                                   atol=1e-9, err_msg=t)
    # At t = 1.8 s (tau = 1) the ramp is over: the whole offset, at rest.
    assert s == 1.0 and ds == 0.0


def test_the_keys_are_checked():
    human = load_scenario(data="human: {model: spring, offset: [0, 0.02, 0], "
                               "offset_time: 0.5, speed: 0.6}").human
    assert human.offset == [0.0, 0.02, 0.0] and human.offset_time == 0.5
    with pytest.raises(ScenarioError, match=r"^human.offset must have 3 components"):
        load_scenario(data="human: {offset: [0, 1]}")
    with pytest.raises(ScenarioError, match="^human.offset_time must be > 0"):
        load_scenario(data="human: {offset_time: 0}")


def test_the_offset_person_pulls_the_foot_off_the_path():
    # 2 cm sideways (y), which no law follows: the paper's controller rejects
    # it (across the path, no correction); the impedance yields, by about
    # K_h / (K_h + K) of it (the person's 500 N/m against its 1000 N/m).
    person = HumanConfig(model="spring", speed=1.0, offset=[0.0, 0.02, 0.0],
                         start=1.0, duration=2.0)
    logs = {mode: simulate(Scenario(duration=3.0, human=person,
                                    controller=Gains(mode=mode)))
            for mode in ("advancement", "impedance")}
    for log in logs.values():
        assert np.abs(log["wrench_applied"][:, 1]).max() > 3.0  # it pulls along y
    yielded = np.abs(logs["impedance"]["x"][:, 1] - logs["impedance"]["x"][0, 1])
    assert 0.5e-2 < yielded.max() < 0.9e-2
    rejected = np.abs(logs["advancement"]["x"][:, 1] - logs["advancement"]["x"][0, 1])
    assert rejected.max() < 2e-3
