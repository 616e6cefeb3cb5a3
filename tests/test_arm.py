"""iCub's right arm: its F/T sensor's estimate of the hand's wrench, the
null-space posture task on 7 joints, and the pick-and-place scenario.

The scenario runs are cut short (2 to 3 s of the 8 s scenario): the push
acts from 0.5 to 1.25 s, and the place pose is at psi = 3 s.
"""

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput

from trajadv_drake.robots import icub_arm
from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import SensorConfig, load_scenario
from trajadv_drake.world.ft_sensor import AddForceTorqueSensor
from trajadv_drake.world.human import AddHuman, Push
from trajadv_drake.world.robot import (
    add_robot_plant,
    frame_jacobian,
    ft_joint,
    gravity_compensation,
    task_frame,
)
from trajadv_drake.world.wrench_estimation import distal_bodies

SCENARIO = Path(__file__).resolve().parents[1] / "scenarios" / "arm_pick_place.yaml"
H = 0.01  # s, the sensor's and the human's period


def previous(samples):
    """``samples[k-1]`` at row k: what the sensor's sample at row k read
    (see test_ft_sensor.py's module docstring)."""
    return np.vstack([np.zeros((1, samples.shape[1])), samples[:-1]])


def test_the_distal_links_are_the_upper_arm_to_the_hand():
    plant = add_robot_plant(DiagramBuilder(), icub_arm.ROBOT)
    names = [b.name() for b in distal_bodies(plant, ft_joint(plant, icub_arm.ROBOT))]
    assert names == ["r_upper_arm", "r_elbow_1", "r_forearm", "r_wrist_1",
                     "r_hand"]


def _open_loop_estimate(compensation):
    """The arm driven by constant torques (gravity compensation plus an
    offset, so every joint accelerates) and a constant wrench at the hand;
    the sensor's readings and the wrench it read, 0.3 s."""
    builder = DiagramBuilder()
    plant = add_robot_plant(builder, icub_arm.ROBOT)
    hand = task_frame(plant, icub_arm.ROBOT)
    u = gravity_compensation(plant, plant.CreateDefaultContext(),
                             np.asarray(icub_arm.HOME))
    u += [0.5, -0.5, 0.3, 0.4, 0.05, -0.05, 0.05]
    torques = builder.AddSystem(ConstantVectorSource(u))
    builder.Connect(torques.get_output_port(), plant.get_actuation_input_port())
    wrench = np.array([0.2, -0.1, 0.3, 2.0, -3.0, 4.0])  # [torque; force]
    AddHuman(builder, plant=plant, body=hand.body(), pushes=[Push(
        start=0.0, duration=np.inf, wrench=wrench, ramp=0.05)], period=H)
    reading = AddForceTorqueSensor(
        builder, plant=plant, joint=ft_joint(plant, icub_arm.ROBOT), period=H,
        compensation=compensation, frame=hand)
    measured = LogVectorOutput(reading, builder, publish_period=H)
    # What acts on the plant: the human's wrench as human_hold holds it.
    applied = LogVectorOutput(
        builder.GetSubsystemByName("human_hold").get_output_port(), builder,
        publish_period=H)
    state = LogVectorOutput(plant.get_state_output_port(), builder,
                            publish_period=H)
    simulator = Simulator(builder.Build())
    simulator.AdvanceTo(0.3)
    context = simulator.get_context()
    v = state.FindLog(context).data()[7:]
    return (measured.FindLog(context).data().T,
            previous(applied.FindLog(context).data().T), np.abs(v).max())


def test_the_hand_wrench_is_estimated_with_the_distal_links_compensated():
    measured, read, speed = _open_loop_estimate("full")
    assert speed > 0.5  # rad/s: the distal links really move
    error = np.abs(measured - read).max(axis=0)
    # Exact to round-off (measured 1e-14): the plant's reaction force and
    # body accelerations come from the same step, so the distal links'
    # Newton-Euler sum balances. 1e-9 N (N m) is far above round-off and far
    # below any modelling error (a 1 g mass, say, is 10 mN).
    assert error.max() < 1e-9
    # Without the distal links' inertial forces the estimate is off by
    # newtons (measured 2.2 N), without their weight too by 20 N: the
    # compensation is what makes the check above pass.
    weight_only, read, _ = _open_loop_estimate("weight")
    assert np.abs(weight_only - read)[:, 3:].max() > 1.0
    bare, read, _ = _open_loop_estimate("none")
    assert np.abs(bare - read)[:, 3:].max() > 15.0


@pytest.fixture(scope="module")
def pick_place():
    """The committed scenario's first 2 s, with its F/T sensor and ideal."""
    scenario = dataclasses.replace(load_scenario(SCENARIO), duration=2.0)
    ideal = dataclasses.replace(scenario, sensor=SensorConfig(kind="ideal"))
    return simulate(scenario), simulate(ideal)


def test_the_arm_sensor_reads_the_push_at_the_hand(pick_place):
    log, _ = pick_place
    applied = log["wrench_applied"]  # paper order [force; torque]
    assert np.abs(applied[:, 1]).max() > 2.9  # the 3 N push to the left
    aligned = log["wrench_measured"] - previous(applied)
    # Exact to round-off, as in the open-loop test, while the arm moves fast
    # (psi_dot up to 6.3): one sample late, the sensor reads the push.
    assert np.abs(aligned).max() < 1e-9


def test_a_helpful_push_brings_the_hand_to_the_place_pose_earlier(pick_place):
    for log in pick_place:
        t, psi = log["t"], log["psi"]
        # Without the push psi = t (the place pose, psi = 3 s, at t = 3 s).
        before = t < 0.5
        np.testing.assert_allclose(psi[before], t[before], atol=1e-9)
        # The push advances psi by more than a second: the place pose is
        # reached before t = 2 s (measured 1.49 s), a second early at least.
        assert psi[-1] >= 3.0
        assert t[np.argmax(psi >= 3.0)] < 2.0
        assert log.summary()["max_tracking_error_m"] < 0.01
        assert log.summary()["saturated_steps"] == 0
    ft, ideal = pick_place
    assert ft.summary()["sensor_kind"] == "ft"
    assert ideal.summary()["sensor_kind"] == "ideal"
    # The ideal sensor is the applied wrench, with no lag.
    np.testing.assert_array_equal(ideal["wrench_measured"],
                                  ideal["wrench_applied"])


def _no_push(posture_kp, posture_kd):
    scenario = load_scenario(SCENARIO)
    gains = dataclasses.replace(scenario.controller, posture_kp=posture_kp,
                                posture_kd=posture_kd)
    return simulate(dataclasses.replace(scenario, duration=3.0, wrenches=[],
                                        controller=gains))


def test_the_null_space_posture_task_keeps_the_arm_near_home():
    # A 6D pose task on 7 joints leaves one self-motion; tau_0 acts there.
    plant = add_robot_plant(DiagramBuilder(), icub_arm.ROBOT)
    context = plant.CreateDefaultContext()
    hand = task_frame(plant, icub_arm.ROBOT)
    home = np.asarray(icub_arm.HOME)

    def self_motion(log):
        """|N (q - home)| at each sample, N the projector onto J's null space."""
        out = []
        for q in log["q"][::10]:
            plant.SetPositions(context, q)
            J = frame_jacobian(plant, context, hand)
            out.append(np.linalg.norm((np.eye(7) - np.linalg.pinv(J) @ J)
                                      @ (q - home)))
        return np.array(out)

    gains = load_scenario(SCENARIO).controller
    held = _no_push(gains.posture_kp, gains.posture_kd)
    unheld = _no_push(0.0, 0.0)
    # Measured: 0.19 rad at the place pose with the posture task; 1.2 rad
    # without it, where the arm drifts into a joint limit and the task
    # suffers (3.2 mm tracking error against 0.10 mm).
    assert self_motion(held).max() < 0.25
    assert self_motion(unheld).max() > 0.75
    assert held.tracking_error().max() < 2e-4
    # Without disturbing the task: with its stiffness off (damping kept, so
    # the self-motion stays bounded), the joints take another path (0.095 rad
    # apart) while the hand follows the same one to within 5 um, 5% of the
    # 0.10 mm tracking error (the pseudo-inverse's damping and the 10 ms
    # hold couple the two a little; the bound is 4x that).
    soft = _no_push(0.0, gains.posture_kd)
    assert np.abs(held["q"] - soft["q"]).max() > 0.05
    assert np.abs(held["x"] - soft["x"]).max() < 2e-5


def test_the_arms_defaults_run_and_an_unreachable_sinusoid_says_what_passes():
    """``model: {robot: arm}`` alone brings a path within the hand's reach
    (checked over the whole default run); along x its 5 cm are not, and the
    error gives the largest amplitude there that passes, to the millimetre."""
    from trajadv_drake.method.core.path import Sinusoid
    from trajadv_drake.method.core.rotations import rotation_of
    from trajadv_drake.runs.closed_loop import build_closed_loop
    from trajadv_drake.runs.reachability import (
        UnreachableError,
        check_scenario_reference,
        first_unreachable,
        scenario_psi_end,
    )

    scenario = load_scenario(data="model: {robot: arm}\n")
    loop = build_closed_loop(scenario)
    check_scenario_reference(loop.plant, loop.station.frame, loop.path, [scenario])
    assert simulate(dataclasses.replace(scenario, duration=0.5)).summary()[
        "max_tracking_error_m"] < 1e-3
    along_x = load_scenario(data="model: {robot: arm}\nreference: {axis: x}\n")
    loop = build_closed_loop(along_x)
    with pytest.raises(UnreachableError, match=r"^reference\.amplitude: .*; the "
                       r"largest amplitude along x that passes is (0\.\d{3}) m$") as e:
        check_scenario_reference(loop.plant, loop.station.frame, loop.path,
                                 [along_x])
    largest = float(str(e.value).rsplit(" ", 2)[-2])
    assert 0 < largest < along_x.reference.amplitude

    start = loop.path.evaluate(0.0)  # the hand at home

    def passes(amplitude):
        path = Sinusoid(start.position, rotation_of(tuple(start.quaternion.tolist())),
                        axis="x", amplitude=amplitude,
                        frequency=along_x.reference.frequency)
        return first_unreachable(loop.plant, loop.station.frame, path,
                                 scenario_psi_end(along_x)) is None

    assert passes(largest) and not passes(largest + 0.001)
