"""The stand-up's parts: the CoM task against Drake's dynamics, the minimum-jerk
plan, the seat-off rule, and the method on a floating base with a CoM task.

The CoM task is checked on a continuous (time_step = 0) plant of the floating
iCub alone (no ground, no seat): with no contact, Newton's law fixes the CoM's
acceleration, ``J vdot + Jdot v = g + sum f / m``, which checks ``J`` and
``Jdot v`` together; a wrench pushed at the hands by
``ExternallyAppliedSpatialForce`` must change ``J vdot + Jdot v`` by ``Omega f``
(``vdot`` from ``EvalTimeDerivatives``).
"""

from __future__ import annotations

import numpy as np
import pytest
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import ExternallyAppliedSpatialForce, MultibodyPlant
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from trajadv_drake.common.errors import InputError
from trajadv_drake.method.core.classifier import classify
from trajadv_drake.method.core.config import Config
from trajadv_drake.method.core.minimum_jerk import MinimumJerk, MinimumJerkProfile
from trajadv_drake.method.tasks.com_task import CoMTask
from trajadv_drake.method.trajectory_advancement import AddTrajectoryAdvancement
from trajadv_drake.method.whole_body.contact_switch import ContactSwitch, SeatOff
from trajadv_drake.robots import icub_seated, icub_standup
from trajadv_drake.robots.icub_standup_verdict import cop_margin
from trajadv_drake.runs.closed_loop import build_closed_loop, run_on
from trajadv_drake.runs.scenario import load_scenario

G = np.array([0.0, 0.0, -9.81])
# The stand-up's phases compressed to 5 s: the lean at 0.3 s, standing at 4 s.
SHORT_RISE = ("duration: 5.0\npsi_dot_upper: 1.0\nmodel: {robot: icub}\n"
              "standup: {start: 0.3, rise_time: 3.7}\n")


@pytest.fixture(scope="module")
def free_icub():
    """A continuous plant of the floating iCub, a seated q and a random v."""
    plant = MultibodyPlant(0.0)
    Parser(plant).AddModels(str(icub_seated.MODEL_FILE))
    plant.Finalize()
    q = icub_standup.seated_start(icub_seated.make_standup_plant(), 0.20)
    v = np.random.default_rng(7).standard_normal(plant.num_velocities())  # ~1 rad/s
    return plant, q, v


def _vdot(plant, q, v, wrenches=()):
    """vdot of the plant (zero actuation) under ``(frame, [tau; f])`` pushes."""
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q)
    plant.SetVelocities(context, v)
    plant.get_actuation_input_port().FixValue(context, np.zeros(plant.num_actuators()))
    forces = []
    for frame, w in wrenches:
        force = ExternallyAppliedSpatialForce()
        force.body_index = frame.body().index()
        force.p_BoBq_B = frame.GetFixedPoseInBodyFrame().translation()
        force.F_Bq_W = SpatialForce(w[:3], w[3:])
        forces.append(force)
    plant.get_applied_spatial_force_input_port().FixValue(context, forces)
    return plant.EvalTimeDerivatives(context).CopyToVector()[plant.num_positions():], context


def test_com_task_terms_obey_newton_and_omega_is_the_push(free_icub):
    plant, q, v = free_icub
    hands = [plant.GetFrameByName(n) for n in icub_standup.HANDS]
    task = CoMTask(plant, hands)
    assert task.interaction_size == 12
    vdot0, context = _vdot(plant, q, v)
    terms = task.calc(context)
    mass = plant.CalcTotalMass(context)
    assert terms.J.shape == (6, plant.num_velocities()) and terms.Omega.shape == (6, 12)
    assert np.all(terms.J[:3] == 0.0) and np.all(terms.Jdot_v[:3] == 0.0)
    assert np.allclose(terms.position, plant.CalcCenterOfMassPositionInWorld(context))
    # The CoM velocity from the momentum (independent of J): L / m.
    L = plant.CalcSpatialMomentumInWorldAboutPoint(context, terms.position)
    assert np.allclose(terms.twist[3:], L.translational() / mass, atol=1e-12)
    # No contact: the CoM falls at g whatever the joints do (J and Jdot v together;
    # Jdot v is about 0.16 m/s^2 here, so 1e-9 m/s^2 leaves only round-off).
    assert np.abs(terms.Jdot_v).max() > 0.05
    assert np.allclose(terms.J[3:] @ vdot0 + terms.Jdot_v[3:], G, atol=1e-9)
    # Unactuated and unpushed, M vdot + h = 0: h holds gravity, the bias and the
    # joints' damping (about 0.5 N m here); the residual is round-off on |h| of
    # some 300 N m.
    assert np.allclose(terms.M @ vdot0 + terms.h, 0.0, atol=1e-8 * np.abs(terms.h).max())
    f = np.array([0.3, -0.5, 0.2, 12.0, -4.0, 30.0, -0.2, 0.1, 0.4, 8.0, 5.0, 25.0])
    vdot_f, _ = _vdot(plant, q, v, [(hands[0], f[:6]), (hands[1], f[6:])])
    change = terms.J @ (vdot_f - vdot0)
    assert np.allclose(change, terms.Omega @ f, atol=1e-9)
    assert np.allclose(change[3:], (f[3:6] + f[9:]) / mass, atol=1e-9)  # Newton
    assert np.allclose(terms.Delta, terms.J @ np.linalg.solve(terms.M, terms.B))


def test_the_classifier_reads_the_com_task(free_icub):
    plant, q, v = free_icub
    task = CoMTask(plant, [plant.GetFrameByName(n) for n in icub_standup.HANDS])
    _, context = _vdot(plant, q, v)
    terms = task.calc(context)
    up = np.array([0, 0, 0, 0, 0, 0.1])
    lift = np.zeros(12)
    lift[5] = lift[11] = 40.0  # both hands lift 40 N: helps a rising CoM
    alpha, correction = classify(terms.Omega @ lift, up, 0.1)
    mass = plant.CalcTotalMass(context)
    assert alpha == pytest.approx(80.0 / mass, rel=1e-9)
    assert correction[5] == pytest.approx(80.0 / mass - 0.1, rel=1e-9)
    alpha, correction = classify(terms.Omega @ -lift, up, 0.1)  # pushing down: agnostic
    assert alpha < 0 and not correction.any()


def test_bad_com_task_arguments_are_input_errors(free_icub):
    plant, _, _ = free_icub
    with pytest.raises(InputError, match="interaction_frames"):
        CoMTask(plant, [])
    other = icub_seated.make_standup_plant()
    with pytest.raises(InputError, match="not a frame of plant"):
        CoMTask(plant, [other.GetFrameByName("r_hand_dh_frame")])


def test_minimum_jerk_rests_at_waypoints_and_matches_its_derivatives():
    path = MinimumJerk([0, 0, 0.3], np.eye(3), [[0.1, 0, 0.3], [0.1, 0, 0.5]], [2.0, 5.0])
    assert path.end == 5.0
    for psi, x in ((0.0, [0, 0, 0.3]), (2.0, [0.1, 0, 0.3]), (5.0, [0.1, 0, 0.5]),
                   (9.0, [0.1, 0, 0.5])):
        point = path.evaluate(psi)
        assert np.allclose(point.position, x) and not point.d_psi.any()
    assert np.allclose(path.evaluate(1.0).position, [0.05, 0, 0.3])  # the midpoint
    h = 1e-6  # central differences: errors ~h^2 x''' ~ 1e-12
    for psi in (0.3, 1.7, 3.1, 4.6):
        p = path.evaluate(psi)
        ahead, behind = path.evaluate(psi + h), path.evaluate(psi - h)
        assert np.allclose(p.d_psi[3:], (ahead.position - behind.position) / (2 * h),
                           atol=1e-7)
        assert np.allclose(p.d_psi2[3:], (ahead.d_psi[3:] - behind.d_psi[3:]) / (2 * h),
                           atol=1e-6)
        assert np.allclose(p.quaternion, [1, 0, 0, 0]) and not p.d_psi[:3].any()
    with pytest.raises(InputError, match="minimum jerk"):
        MinimumJerk([0, 0, 0], np.eye(3), [[1, 0, 0], [2, 0, 0]], [2.0, 1.0])
    with pytest.raises(InputError, match="posture"):
        MinimumJerkProfile([0.0, 1.0], np.zeros((3, 2)), name="posture")


SWITCH = ContactSwitch(kept=2, released=2, load=200.0, psi_off=4.5, measured=2,
                       dwell=0.05, psi_on=1.0, release_time=0.1)


def _seat_off(load_per_foot, psi, t, seat=(60.0, 40.0), psi_rate=0.0):
    """The stand-up's switch (the soles kept, the thighs released) at ``t``
    under constant inputs but psi (``psi + psi_rate t``): ``(contacts_active,
    force_limits, release)``."""
    builder = DiagramBuilder()
    system = builder.AddSystem(SeatOff(SWITCH, period=0.01))
    inputs = {"contact_forces": [0, 0, load_per_foot] * 2,
              "released_forces": [0, 0, seat[0], 0, 0, seat[1]]}
    for name, value in inputs.items():
        source = builder.AddSystem(ConstantVectorSource(value))
        builder.Connect(source.get_output_port(), system.GetInputPort(name))
    clock = builder.AddSystem(TrajectorySource(PiecewisePolynomial.FirstOrderHold(
        [0.0, 10.0], [[psi, psi + 10.0 * psi_rate]])))
    builder.Connect(clock.get_output_port(), system.GetInputPort("psi"))
    sim = Simulator(builder.Build())
    sim.AdvanceTo(t)
    context = system.GetMyContextFromRoot(sim.get_context())
    return tuple(system.GetOutputPort(name).Eval(context)
                 for name in ("contacts_active", "force_limits", "release"))


def test_the_seat_is_released_on_the_feet_load_after_the_dwell_or_by_psi():
    from trajadv_drake.method.whole_body.contact_switch import RULES, WEIGHT_END

    # 180 N on the feet, below the 200 N rule: seated, every contact active.
    active, limits, release = _seat_off(90.0, 1.0, 0.5)
    assert release[0] == -1.0 and RULES[int(release[1])] == "none"
    np.testing.assert_array_equal(active, [1.0] * 4)
    assert np.isinf(limits).all()
    # 220 N > 200 N: psi reached psi_on at the first update (t = 0); the
    # release waits for the dwell, the first update with t >= 0.05 s.
    assert _seat_off(110.0, 1.0, 0.035)[2][0] == -1.0
    active, limits, release = _seat_off(110.0, 1.0, 0.075)
    assert release[0] == pytest.approx(0.05) and RULES[int(release[1])] == "load"
    # psi standing still (the plan's CoM not moving on): the bound stays each
    # thigh's measured force at the release, its rows' weight 1.
    np.testing.assert_array_equal(limits[2:], [60.0, 40.0])
    np.testing.assert_array_equal(active, [1.0] * 4)
    # psi at 40/s, released at psi 3 (t = 0.05): at t = 0.075 psi is two
    # thirds of its way to psi_off, s = 2/3, the bound each thigh's force
    # times 1 - s, its weight WEIGHT_END^s.
    active, limits, release = _seat_off(110.0, 1.0, 0.075, psi_rate=40.0)
    s = 2.0 / 3.0
    np.testing.assert_allclose(limits[2:], [60.0 * (1 - s), 40.0 * (1 - s)])
    assert np.isinf(limits[:2]).all()
    np.testing.assert_allclose(active, [1.0] * 2 + [WEIGHT_END ** s] * 2)
    # At psi 1 + 4 t, released at psi 1.2: at t = 0.075, s = 0.1 / 3.3.
    _, limits, _ = _seat_off(110.0, 1.0, 0.075, psi_rate=4.0)
    np.testing.assert_allclose(limits[2:], np.array([60.0, 40.0]) * (1 - 0.1 / 3.3))
    # Released by the plan at psi 4.4, the unload spans release_time (0.1) of
    # psi: at psi 4.4 + 40 * 0.035 it is over.
    active, _, release = _seat_off(0.0, 4.4, 0.035, psi_rate=40.0)
    assert RULES[int(release[1])] == "plan" and active[2] == 0.0
    # Both done: the thighs are out and the feet alone are rigid.
    active, limits, _ = _seat_off(110.0, 1.0, 0.2, psi_rate=40.0)
    np.testing.assert_array_equal(active, [1.0, 1.0, 0.0, 0.0])
    np.testing.assert_array_equal(limits[2:], [0.0, 0.0])
    # Before psi_on the load does not count; the plan releases it whatever
    # the load at psi_off less the ramp's time (4.4 s), so the unload ends by psi_off.
    assert _seat_off(110.0, 0.5, 0.2)[2][0] == -1.0
    assert _seat_off(0.0, 4.39, 0.035)[2][0] == -1.0
    _, _, release = _seat_off(0.0, 4.4, 0.035)
    assert release[0] == 0.0 and RULES[int(release[1])] == "plan"
    with pytest.raises(InputError, match="^ContactSwitch.psi_off must be >= psi_on"):
        ContactSwitch(kept=2, released=2, load=1.0, psi_off=1.0, measured=2, psi_on=2.0)


def test_the_method_adds_a_com_task_on_a_floating_base():
    builder = DiagramBuilder()
    plant = icub_seated.add_standup_plant(builder, 0.20)
    plant.Finalize()
    task = CoMTask(plant, [plant.GetFrameByName(n) for n in icub_standup.HANDS])
    path = MinimumJerk([0.05, 0, 0.36], np.eye(3), [[0.1, 0, 0.36]], [1.0])
    method = AddTrajectoryAdvancement(builder, plant=plant, path=path, task=task,
                                      config=Config(psi_dot_upper=1.0), controller=None)
    wrench = builder.AddSystem(ConstantVectorSource(np.zeros(12)))
    builder.Connect(wrench.get_output_port(), method.wrench_measured_input)
    sim = Simulator(builder.Build())
    sim.AdvanceTo(0.5)
    context = method.diagram.GetMyContextFromRoot(sim.get_context())
    assert method.psi_output.Eval(context)[0] == pytest.approx(0.5, abs=0.011)
    assert np.allclose(method.x_d_output.Eval(context)[4:],
                       path.evaluate(method.psi_output.Eval(context)[0]).position)
    # The floating-base refusal is the frame's only.
    with pytest.raises(InputError, match="floating base"):
        AddTrajectoryAdvancement(DiagramBuilder(), plant=plant, path=path,
                                 frame=plant.GetFrameByName("r_hand_dh_frame"),
                                 controller=None)


@pytest.fixture(scope="module")
def short_rise():
    """The short rise's closed loop and its run."""
    scenario = load_scenario(data=SHORT_RISE)
    loop = build_closed_loop(scenario)
    return loop, run_on(loop, scenario)


def test_the_icub_stands_up_on_a_short_rise(short_rise):
    """The whole loop (method -> CoM reference -> momentum QP at 10 ms -> SAP plant at
    1 ms), phases compressed to 5 s: it stands (the CoM within 1 cm of the standing CoM
    from some time to the end), the seat is released with most of the weight on the
    feet, every loaded foot's CoP stays inside its sole by more than 5 mm and no foot
    slips by 5 mm (the issue's criteria; 30 mm and 0.1 mm measured)."""
    loop, log = short_rise
    phases = icub_standup.Phases.of(0.3, 3.7)
    summary = log.summary()
    assert summary["error"] is None and summary["qp_failures"] == 0
    assert summary["stood_up"] and not summary["fell"], summary
    assert summary["time_to_stand_s"] < 4.5
    # The 1.5 s dwell outlasts this compressed lean (from 0.3 s): the plan's
    # rule released the seat, at its seat-off less the unload's 0.5 s (to the
    # next update), with more than half the weight on the feet; the seat then
    # carried nothing from some time on (measured).
    assert summary["seat_release_rule"] == "plan"
    assert phases.seat_off - 0.5 <= summary["seat_release_s"] <= phases.seat_off - 0.49
    assert summary["feet_load_at_seat_off"] > 0.5
    assert summary["seat_off_s"] is not None
    assert summary["seat_release_s"] < summary["seat_off_s"]
    assert summary["min_cop_margin_m"] > 0.005
    assert summary["max_foot_slip_m"] < 0.005
    # The joints the controller keeps off their stops (the hips' pitch, the
    # knees, the ankles' pitch) stay at least half the QP's margin inside
    # them on every sample (the bound is met over the horizon, not each step).
    q = log["q"]
    for name in icub_standup.LIMITED_JOINTS:
        joint = loop.plant.GetJointByName(name)
        angle = q[:, joint.position_start()]
        inside = np.minimum(angle - joint.position_lower_limits()[0],
                            joint.position_upper_limits()[0] - angle)
        assert inside.min() > 0.5 * loop.method.controller.limit_margin, (name, inside.min())


def test_the_standup_scenario_loads_and_its_errors_name_the_key():
    from pathlib import Path

    from trajadv_drake.runs.scenario import ScenarioError

    root = Path(__file__).resolve().parents[1]
    scenario = load_scenario(root / "scenarios" / "standup.yaml")
    assert scenario.model.robot == "icub" and scenario.standup.seat_height == 0.20
    assert icub_standup.Phases.of(scenario.standup.start, scenario.standup.rise_time) \
        == icub_standup.Phases()  # the file is the default plan
    base = "duration: 10\nmodel: {robot: icub}\n"
    with pytest.raises(ScenarioError, match=r"^standup\.seat_height") as error:
        load_scenario(data=base + "standup: {seat_height: 0.30}")
    assert "\n" not in str(error.value)
    with pytest.raises(ScenarioError, match=r"^standup\.rise_time"):
        load_scenario(data=base + "standup: {start: 4.0, rise_time: 6.5}")
    # The section is the whole-body iCub's own: another robot's scenario refuses it.
    with pytest.raises(ScenarioError, match=r"^standup is only for model\.robot: icub"):
        load_scenario(data="duration: 10\nstandup: {start: 1.0}\n")
    # A helper at the hands is allowed (tests/test_standup_help.py), up to the
    # robot's weight.
    load_scenario(data=base + "wrenches: [{start: 1.0}]")
    with pytest.raises(ScenarioError, match=r"^wrenches\[0\]\.wrench"):
        load_scenario(data=base + "wrenches: [{start: 1.0, wrench: [0, 0, 400, 0, 0, 0]}]")
    with pytest.raises(ScenarioError, match=r"^controller\.mode"):
        load_scenario(data=base + "controller: {mode: impedance}")


def test_trajadv_run_writes_the_standup_log_and_summary(tmp_path):
    """A 3 s stand-up from the command line: the log's columns and the summary's keys."""
    import json

    from trajadv_drake.apps.cli import main

    scenario = tmp_path / "standup.yaml"
    scenario.write_text("duration: 3.0\npsi_dot_upper: 1.0\nmodel: {robot: icub}\n"
                        "standup: {start: 0.3, rise_time: 2.2}\n")
    assert main(["run", str(scenario), "--out", str(tmp_path / "out"), "--quiet"]) == 0
    log = np.load(tmp_path / "out" / "log.npz")
    n = len(log["t"])
    assert n == 301 and log["com"].shape == log["com_d"].shape == (n, 3)
    assert log["foot_cop"].shape == (n, 2, 2) and log["contact_wrenches"].shape == (n, 24)
    # Every run's fields: the task is the CoM, so x and x_d are the CoM and its
    # reference; the hands' wrenches (6 per hand) are there with no helper, zero;
    # the momentum controller has no Lyapunov function.
    np.testing.assert_array_equal(log["x"], log["com"])
    np.testing.assert_array_equal(log["x_d"], log["com_d"])
    assert log["wrench_applied"].shape == log["wrench_measured"].shape == (n, 12)
    assert not log["wrench_applied"].any() and np.isnan(log["lyapunov"]).all()
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    for key in ("stood_up", "fell", "why_not", "time_to_stand_s", "seat_off_s",
                "seat_release_s", "seat_release_rule", "max_torque_step_nm",
                "peak_vertical_force_ratio", "feet_load_at_seat_off", "min_cop_margin_m",
                "max_foot_slip_m", "max_penetration_m", "posture_rms_rad", "longest_at_stop",
                "fastest_over_limit",
                "final_com_error_m", "leg_torque_rms_nm", "qp_failures", "human_work_j",
                "error"):
        assert key in summary
    assert summary["max_lyapunov"] is None
    assert summary["stood_up"] and summary["max_foot_slip_m"] < 0.005, summary
    # The CoM followed the method's reference all along: within 2 cm on this rise,
    # three times the default plan's pace (1.2 cm measured; 5 mm at the default).
    assert np.max(np.linalg.norm(log["com"] - log["com_d"], axis=1)) < 0.02
    # The fields every run has, of this run's log: psi = t (psi_dot_upper 1).
    tracking = np.linalg.norm(log["com"] - log["com_d"], axis=1).max()
    assert summary["max_tracking_error_m"] == pytest.approx(tracking, rel=1e-12)
    assert summary["max_abs_tau"] == pytest.approx(np.abs(log["tau"]).max(), rel=1e-12)
    assert abs(summary["advancement_s"]) < 1e-9
    assert summary["max_psi_dot"] == summary["min_psi_dot"] == 1.0
    assert summary["versions"]["drake"] and summary["warnings"] == []


def test_contact_load_carries_the_weight_of_the_seated_robot():
    """Seated and held by the plant's joint PD: the contact forces on the feet and the
    thighs add up to m g (SAP's contact settles within 0.2 s; 1% for the residual
    motion), and each foot's CoP lies inside its sole's sphere polygon."""
    from pydrake.multibody.tree import PdControllerGains

    from trajadv_drake.world.contact_load import ContactLoad

    builder = DiagramBuilder()
    plant = icub_seated.add_standup_plant(builder, 0.20)
    for index in plant.GetJointActuatorIndices():
        plant.get_joint_actuator(index).set_controller_gains(PdControllerGains(p=300, d=10))
    plant.Finalize()
    bodies = (*icub_standup.FOOT_BODIES, "l_upper_leg", "r_upper_leg")
    load = builder.AddSystem(ContactLoad(plant, bodies))
    builder.Connect(plant.get_contact_results_output_port(),
                    load.GetInputPort("contact_results"))
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    pctx = plant.GetMyMutableContextFromRoot(context)
    q = icub_standup.seated_start(plant, 0.20)
    plant.SetPositions(pctx, q)
    joints = icub_standup.actuated(plant, q)
    plant.get_desired_state_input_port(plant.GetModelInstanceByName("icub")).FixValue(
        pctx, np.concatenate([joints, np.zeros_like(joints)]))
    plant.get_actuation_input_port().FixValue(pctx, np.zeros(plant.num_actuators()))
    Simulator(diagram, context).AdvanceTo(0.3)
    lctx = load.GetMyContextFromRoot(context)
    force = load.GetOutputPort("force").Eval(lctx).reshape(4, 3)
    cop = load.GetOutputPort("cop").Eval(lctx).reshape(4, 3)
    weight = 9.81 * plant.CalcTotalMass(pctx)
    assert force[:, 2].sum() == pytest.approx(weight, rel=0.01)
    assert np.all(force[:, 2] > 5.0)  # every one of them touches
    for i, (side, frame) in enumerate(zip("lr", icub_standup.SOLES)):
        local = plant.GetFrameByName(frame).CalcPoseInWorld(pctx).inverse() @ cop[i]
        assert cop_margin(local[:2], side) > 0.0 and abs(local[2]) < 1e-3
    with pytest.raises(InputError, match="no body named 'nowhere'"):
        ContactLoad(plant, ["nowhere"])


def test_the_joint_limit_measures_find_the_joint_and_the_time():
    """``longest_at_stop`` and ``fastest_over_limit`` on a made-up log of the
    stand-up plant: the knee held on its stop for 0.3 s (and 0.1 s later), the
    hip pitch at 1.5 times its velocity limit once; the arms' 5e4 rad/s is none."""
    from trajadv_drake.world.joint_limits import fastest_over_limit, longest_at_stop

    plant = icub_seated.make_standup_plant(0.20)
    t = np.arange(0.0, 2.0, 0.01)
    q = np.tile(plant.GetDefaultPositions(), (len(t), 1))
    for index in plant.GetJointActuatorIndices():  # every joint mid-range
        joint = plant.get_joint_actuator(index).joint()
        q[:, joint.position_start()] = 0.5 * (joint.position_lower_limits()[0]
                                              + joint.position_upper_limits()[0])
    v = np.zeros((len(t), plant.num_velocities()))
    knee, hip = plant.GetJointByName("l_knee"), plant.GetJointByName("r_hip_pitch")
    q[50:80, knee.position_start()] = knee.position_lower_limits()[0] + 0.005
    q[120:130, knee.position_start()] = knee.position_lower_limits()[0]
    v[100, hip.velocity_start()] = -1.5 * hip.velocity_upper_limits()[0]
    v[101, plant.GetJointByName("l_elbow").velocity_start()] = 100.0
    stop = longest_at_stop(plant, t, q)
    assert stop["joint"] == "l_knee" and stop["s"] == pytest.approx(0.3)
    fast = fastest_over_limit(plant, v)
    assert fast["joint"] == "r_hip_pitch" and fast["ratio"] == pytest.approx(1.5)


def test_a_run_the_physics_could_not_finish_has_no_fall_verdict(short_rise):
    """``fell``: None where the run stopped early (why is the error); else when
    the CoM first went under the seated CoM by the fall's drop."""
    loop, log = short_rise
    summarize = loop.station.world.columns.summarize
    stopped = summarize(log.arrays, {"error": "The solver failed at t = 2 s"})
    assert stopped["fell"] is None and stopped["fell_s"] is None
    assert stopped["why_not"] == "the simulation stopped (The solver failed at t = 2 s)"
    summary = log.summary()
    assert summary["fell"] is False and summary["fell_s"] is None
