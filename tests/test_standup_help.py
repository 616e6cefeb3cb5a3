"""Help at the stand-up's hands: the classifier on the CoM task decides.

Short rises (``standup: {start: 0.3, rise_time: 3.7}``, 5 s runs, as
``tests/test_standup.py``'s): a pull along the CoM reference's motion
(forward and up, 28 N in all, on both hands) advances psi (``psi_dot`` up to
the authors' 2.5), so the robot stands sooner, with less leg torque; a pull
against or across the motion, and sensor noise alone, leave psi = t and it
still stands; the ``time`` baseline never advances. Bad input: a 1e4 N pull
is refused naming its key; a helper who lets go mid-rise and a dropout of
the hand sensors run and report.

The hands' wrenches are log.npz's ``wrench_applied`` and ``wrench_measured``:
``[force; torque]`` per hand, left then right (the paper's order).
"""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from trajadv_drake.robots import icub_standup
from trajadv_drake.robots.icub_standup import DEFAULT_SCENARIO
from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import load_scenario, method_config

SHORT_RISE = ("duration: 5.0\npsi_dot_upper: 2.5\nmodel: {robot: icub}\n"
              "standup: {start: 0.3, rise_time: 3.7}\n")
ALONG = [20.0, 0.0, 20.0]  # N, world, the total on both hands: forward and up
IDEAL = "{kind: ideal}"  # the hands read the applied wrench itself


def _run(keys: str = "", mode: str = "advancement"):
    """The short rise with the scenario ``keys`` (YAML) under ``mode``: its
    summary and log arrays."""
    log = simulate(load_scenario(data=f"controller: {{mode: {mode}}}\n" + SHORT_RISE + keys))
    return log.summary(), log.arrays


def _pull(force, start=0.3, duration=3.7, sensor=IDEAL) -> str:
    """A scenario's pull of ``force`` (N, world, both hands) and the hands' ``sensor``."""
    wrench = ", ".join(f"{f:g}" for f in [*force, 0.0, 0.0, 0.0])
    return (f"wrenches: [{{start: {start}, duration: {duration}, wrench: [{wrench}]}}]\n"
            f"sensor: {sensor}\n")


def _spring(stiffness: float) -> str:
    """A spring person at the hands who wants the plan 1.5 times as fast."""
    return (f"human: {{model: spring, stiffness: {stiffness:g}, damping: 20, speed: 1.5, "
            "start: 0.3, duration: 3.0, offset: [0, 0, 0], offset_time: 1.0}\n"
            f"sensor: {IDEAL}\n")


@pytest.fixture(scope="module")
def unhelped():
    return _run()


@pytest.fixture(scope="module")
def helped():
    """The short rise with the pull along the motion for the whole rise."""
    return _run(_pull(ALONG))


def test_help_along_the_motion_stands_sooner_with_less_leg_torque(unhelped, helped):
    none, _ = unhelped
    help, a = helped
    assert none["stood_up"] and help["stood_up"], (none, help)
    assert abs(none["advancement_s"]) < 1e-9
    # Measured: 2.63 s against 3.69 s, 4.21 N m against 5.02 N m.
    assert help["time_to_stand_s"] < none["time_to_stand_s"] - 0.5
    assert help["leg_torque_rms_nm"] < 0.9 * none["leg_torque_rms_nm"]
    assert help["advancement_s"] > 0.5
    assert a["psi_dot"].max() <= 2.5 + 1e-9 and a["psi_dot"].min() >= 1.0 - 1e-9
    assert help["human_work_j"] > 0.0  # the hands moved with the pull
    # The log holds the applied wrench (half on each hand) and its reading (ideal).
    applied = a["wrench_applied"]
    k = int(np.argmax(np.abs(applied[:, 2])))
    assert np.allclose(applied[k, 0:3], applied[k, 6:9])
    assert applied[k, 0:3] @ [1, 0, 1] > 15.0
    assert np.allclose(a["wrench_measured"], applied)


@pytest.mark.parametrize("force", [[-20.0, 0.0, -20.0], [0.0, 30.0, 0.0]],
                         ids=["oppose", "across"])
def test_a_pull_against_or_across_the_motion_leaves_psi_t(force):
    summary, a = _run(_pull(force))
    assert abs(summary["advancement_s"]) < 1e-9 and a["psi_dot"].max() == 1.0
    assert summary["stood_up"], summary


def test_sensor_noise_alone_leaves_psi_t():
    # N per hand, then N m (paper order); the classifier's dead band follows it.
    noise = "{kind: ft, noise_std: [1, 1, 1, 0.2, 0.2, 0.2]}"
    summary, a = _run(_pull([0.0, 0.0, 0.0], sensor=noise))
    assert np.std(a["wrench_measured"][:, 0]) > 0.5  # the reading is noisy
    assert abs(summary["advancement_s"]) < 1e-9, summary["advancement_s"]
    assert summary["stood_up"], summary


def test_the_time_baseline_never_advances():
    summary, a = _run(_pull(ALONG), mode="time")
    assert abs(summary["advancement_s"]) < 1e-9 and np.all(a["psi_dot"] == 1.0)
    assert summary["stood_up"], summary


def test_a_helper_who_lets_go_mid_rise_and_a_sensor_dropout_run_and_report():
    summary, a = _run(_pull(ALONG, duration=2.5, sensor=(
        "{kind: ideal, dropouts: [{start: 1.0, duration: 0.5}]}")))
    assert summary["error"] is None and summary["stood_up"], summary
    t = a["t"]
    lost = (t >= 1.0 - 1e-9) & (t < 1.5 - 1e-9)
    assert np.isnan(a["wrench_measured"][lost]).all()
    assert np.isfinite(a["wrench_measured"][~lost]).all()
    assert not a["wrench_applied"][t > 2.85].any()  # let go at 2.8 s
    # Ahead by what the help gave (0.070 s measured), then psi runs at 1.
    assert summary["advancement_s"] > 0.02
    assert np.all(a["psi_dot"][t > 2.9] == 1.0)
    # No reading, no advancement: psi_dot is 1 from the first update that
    # reads the loss on (the sample at the loss still logs the step before it,
    # through the discrete psi_ddot delay).
    assert np.all(a["psi_dot"][lost][1:] == 1.0)


def test_a_spring_person_who_wants_it_faster_advances_psi():
    summary, _ = _run(_spring(500.0))
    assert summary["stood_up"] and summary["advancement_s"] > 0.1, summary


def test_a_spring_person_of_any_grip_pulls_at_most_max_help():
    """A grip of 1e5 N/m (a robot 1 cm behind: 1e3 N) pulls at most ``MAX_HELP``,
    a person's strength; the run ends with a verdict either way."""
    summary, a = _run(_spring(1e5))
    applied = a["wrench_applied"]
    pull = np.linalg.norm(applied[:, 0:3] + applied[:, 6:9], axis=1)
    assert pull.max() <= icub_standup.MAX_HELP * (1 + 1e-12)
    assert pull.max() > 0.9 * icub_standup.MAX_HELP  # the cap binds at this grip
    assert isinstance(summary["stood_up"], bool)
    assert summary["stood_up"] or "\n" not in summary["why_not"]


def test_a_pull_of_1e4_n_is_refused_naming_the_key():
    from trajadv_drake.runs.scenario import ScenarioError, load_scenario

    base = "duration: 10\nmodel: {robot: icub}\n"
    with pytest.raises(ScenarioError, match=r"^wrenches\[0\]\.wrench") as error:
        load_scenario(data=base + "wrenches: [{start: 1.0, wrench: [1e4, 0, 0, 0, 0, 0]}]")
    assert "\n" not in str(error.value)
    load_scenario(data=base + "wrenches: [{start: 1.0, wrench: [20, 0, 20, 0, 0, 0]}]")
    # Two pulls of 200 N each are allowed apart and refused where they overlap;
    # three that never act all at once are allowed (at most 250 N together).
    two = "wrenches: [{start: 1.0, duration: 1.0, wrench: [200, 0, 0, 0, 0, 0]}, " \
          "{start: %s, duration: 1.0, wrench: [0, 0, 200, 0, 0, 0]}]"
    load_scenario(data=base + two % 2.0)
    with pytest.raises(ScenarioError, match=r"^wrenches\[0\] and the pulls acting with it "
                       r"must pull at most 300 N in all .*, got 400\.0$") as error:
        load_scenario(data=base + two % 1.5)
    assert "\n" not in str(error.value)
    load_scenario(data=base + "wrenches: ["
                  "{start: 1.0, duration: 1.0, wrench: [150, 0, 0, 0, 0, 0]}, "
                  "{start: 1.5, duration: 1.5, wrench: [100, 0, 0, 0, 0, 0]}, "
                  "{start: 2.5, duration: 1.0, wrench: [150, 0, 0, 0, 0, 0]}]")


def test_trajadv_run_of_a_helped_standup_logs_the_hands_and_the_work(tmp_path):
    from trajadv_drake.apps.cli import main

    scenario = tmp_path / "help.yaml"
    scenario.write_text("duration: 3.0\npsi_dot_upper: 2.5\nmodel: {robot: icub}\n"
                        "sensor: {kind: ideal}\n"
                        "standup: {start: 0.3, rise_time: 2.2}\n"
                        "wrenches: [{start: 0.3, duration: 2.0, wrench: [20, 0, 20, 0, 0, 0]}]\n")
    assert main(["run", str(scenario), "--out", str(tmp_path / "out"), "--quiet"]) == 0
    log = np.load(tmp_path / "out" / "log.npz")
    assert log["wrench_applied"].shape == log["wrench_measured"].shape == (301, 12)
    # [force; torque] per hand, left then right: the pull is a force, half on each hand.
    applied = log["wrench_applied"]
    assert not applied[:, 3:6].any() and not applied[:, 9:12].any()
    np.testing.assert_array_equal(applied[:, 0:3], applied[:, 6:9])
    assert applied[:, 0].max() > 9.0  # forward, 10 N per hand at the pull's peak
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["human_work_j"] > 0.0 and summary["advancement_s"] > 0.0


def test_the_help_term_of_the_lyapunov_derivative_is_dominated_by_its_damping(helped):
    """The Proposition over the CoM task's controlled (linear) rows, ``V = 1/2
    ||xdot~||^2 + K_P/2 ||int xdot~||^2``: with the paper's desired dynamics,
    ``dV/dt = -xdot~^T K_D xdot~ + alpha xdot~^T u``, and the help term is <=
    0 when ``psi_dot >= xdot^T d / ||d||^2`` (eq. sdot-condition). The law
    sets ``psi_dot`` from a state one control period old, with a
    regularization, so in the sampled loop the help term is not <= 0 at every
    step; what carries over is that, over the help, it stays a fraction of
    the damping's ``xdot~^T K_D xdot~`` (the sums over the samples; measured
    below)."""
    _, a = helped
    # The samples 0.01 s to 4 s (the pull's), as the method computed them: psi_dot,
    # the CoM's velocity error and the correction, linear rows (paper order).
    rows = slice(1, 401)
    psi_dot = a["psi_dot"][rows]
    error = a["xdot"][rows, :3] - a["xdot_d"][rows, :3]
    correction = a["correction"][rows, :3]
    kd = method_config(load_scenario(data=SHORT_RISE)).gains.momentum.kd_com  # its K_D
    damping = np.einsum("ij,ij->i", error * kd, error)
    help_term = np.einsum("ij,ij->i", correction, error)
    advancing = psi_dot > 1.0 + 1e-9
    assert advancing.sum() > 20 and np.abs(correction).max() > 0.3  # the help acted
    free = advancing & (psi_dot < 2.5 - 1e-9)
    # Where the law is not clamped, the help term's sum stays below the
    # damping's, so dV/dt < 0 over those samples (0.82 of it measured: below 1
    # is the claim, 0.9 the bound kept). Where psi_dot = 1 the condition holds
    # and the continuous-time term is non-positive; sampled, with the law's
    # one-period-old state, 25 samples of the lean are slightly positive, in
    # all 2.4 % of the damping there (measured): at most 5 % is the bound kept.
    # Clamped at 2.5 the CoM runs ahead of the fastest reference: the
    # Proposition does not cover those samples.
    assert help_term[free].sum() <= 0.9 * damping[free].sum()
    assert help_term[~advancing].sum() <= 0.05 * damping[~advancing].sum()


def test_the_momentum_controller_takes_the_measured_wrench_as_known():
    """``external_wrench`` is in the dynamics (``h - J^T w``: tau_model moves)
    and in the momentum rate the contacts need not make (``[tau + r x f; f]``
    about the CoM)."""
    from trajadv_drake.method.whole_body.momentum_controller import MomentumDynamics
    from trajadv_drake.robots import icub_seated

    plant = icub_seated.make_standup_plant()
    dyn = MomentumDynamics(plant, icub_standup.contacts(), 0.1)
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, icub_standup.seated_start(plant, 0.20))
    hand = plant.GetFrameByName(icub_standup.HANDS[1])
    w = np.array([0.5, -0.2, 0.1, 10.0, 0.0, 15.0])
    active, u0 = [True] * 4, np.zeros(plant.num_actuated_dofs())
    bare, known = dyn.calc(ctx, active, u0), dyn.calc(ctx, active, u0, [(hand, w)])
    r = hand.CalcPoseInWorld(ctx).translation() - plant.CalcCenterOfMassPositionInWorld(ctx)
    assert np.allclose(known.gravity_wrench - bare.gravity_wrench,
                       np.r_[w[:3] + np.cross(r, w[3:]), w[3:]], atol=1e-12)
    assert np.abs(known.tau_model - bare.tau_model).max() > 0.1


def test_the_standup_study_writes_its_table(tmp_path):
    """``trajadv standup``'s study on a short rise, the help condition under
    both controllers: the advancement controller stands sooner, psi ahead;
    the baseline never advances."""
    from trajadv_drake.studies.standup_study import COLUMNS, standup_study

    base = ("duration: 5.0\ncontrol_period: 0.01\nmodel: {robot: icub}\n"
            "standup: {seat_height: 0.20, start: 0.3, rise_time: 3.7}\n")
    rows = standup_study(tmp_path, conditions=("help",), base=base)
    advancement, time = rows
    assert advancement["advancement_s"] > 0.5 and abs(time["advancement_s"]) < 1e-9
    assert advancement["stood_up"] and time["stood_up"]
    assert advancement["time_to_stand_s"] < time["time_to_stand_s"]
    assert advancement["leg_torque_peak_nm"] >= advancement["leg_torque_rms_nm"]
    assert [r["holds"] for r in rows] == ["pass", "pass"], rows
    header = (tmp_path / "standup.csv").read_text().splitlines()[0]
    assert header.split(",") == list(COLUMNS)
    assert (tmp_path / "standup.md").read_text().count("\n") == 4


def test_the_study_claims_fail_when_the_runs_do_not_bear_them_out():
    from trajadv_drake.studies.standup_study import check_claims

    def row(condition, controller, stood=True, t=6.0, ahead=0.0, rms=4.0):
        return {"condition": condition, "controller": controller, "stood_up": stood,
                "time_to_stand_s": t, "advancement_s": ahead, "leg_torque_rms_nm": rms}

    good = [row("normal", "advancement", t=7.0, rms=4.7), row("help", "time", t=7.0),
            row("help", "advancement", t=6.0, ahead=0.8, rms=3.9)]
    assert [r["holds"] for r in check_claims(good)] == ["pass"] * 3
    for change in ({"ahead": 0.01}, {"t": 7.5}, {"rms": 4.5}, {"stood": False}):
        rows = good[:2] + [row("help", "advancement", **({"t": 6.0, "ahead": 0.8, "rms": 3.9}
                                                         | change))]
        assert check_claims(rows)[2]["holds"] == "fail", change
    # Against nobody alone: more torque than the unhelped run fails.
    alone = [row("normal", "advancement", t=7.0, rms=4.0),
             row("help", "advancement", t=6.0, ahead=0.8, rms=4.2)]
    assert check_claims(alone)[1]["holds"] == "fail"
    # Standing where the baseline fell is standing sooner.
    fell = [row("help", "time", stood=False, t=None, rms=9.0),
            row("help", "advancement", t=6.0, ahead=0.8, rms=3.9)]
    assert [r["holds"] for r in check_claims(fell)] == ["fail", "pass"]
    assert check_claims([row("oppose", "advancement", ahead=0.1)])[0]["holds"] == "fail"
    assert check_claims([row("noise", "time", stood=False)])[0]["holds"] == "fail"


def _legs_spring_person(mode: str) -> dict:
    """docs/standup.md's stiffer, more impatient person: ``human``'s defaults
    (the leg's spring, wanting 1.5 times the pace) on the default plan, under
    ``mode``: the run's summary."""
    base = re.sub(r"(?m)^psi_dot_upper:.*\n", "", DEFAULT_SCENARIO)
    person = "human: {model: spring, speed: 1.5, start: 1.0, duration: 6.0}\n"
    return simulate(load_scenario(
        data=base + f"psi_dot_upper: 2.5\ncontroller: {{mode: {mode}}}\n" + person)).summary()


def test_the_legs_spring_person_pulls_the_time_baseline_over():
    """Under ``time`` the rejected pull unloads the feet, the plan's rule
    releases the seat, and the feet slip until the robot falls."""
    summary = _legs_spring_person("time")
    assert summary["fell"] and summary["why_not"].startswith("fell:")
    assert summary["seat_release_rule"] == "plan"
    assert summary["max_foot_slip_m"] > 0.1  # the feet slipped from under it


def test_under_advancement_the_legs_spring_person_pulls_it_over_too():
    """Under advancement psi goes along, but the feet never take the load
    before psi, running ahead, has the plan's rule release the seat (the
    QP's posture cost holds the lean while seated), and the transfer and
    the rise come on fast: the feet slip and it falls (measured: released
    at 3.64 s, psi 1.37 s ahead, fallen at 6.29 s). With no posture cost it
    stands, a foot slipping by 45 mm."""
    summary = _legs_spring_person("advancement")
    assert summary["fell"] and summary["advancement_s"] > 0.5
    assert summary["seat_release_rule"] == "plan"
    assert summary["max_foot_slip_m"] > 0.1  # the feet slipped from under it


def test_a_stopped_run_reports_the_errors_first_sentence():
    from trajadv_drake.common.errors import first_sentence

    assert first_sentence(RuntimeError("")) == "RuntimeError"
    assert first_sentence(RuntimeError(
        "The solver failed at t = 2.5 s. The typical root cause is elsewhere.\nMore.")) \
        == "The solver failed at t = 2.5 s"
    assert first_sentence(ValueError("a NaN, e.g. in the torques")) == \
        "a NaN, e.g. in the torques"
