"""``trajadv validate``: the authors' logs run again in simulation and compared.

On the committed extract (``tests/data/authors_standup``): the simulated run
takes the log's configuration; the replayed pull is the logged one, at the
hands' frames, in the log's orientation; the comparison's figures are
computed as they are defined (checked against an independent computation
on signals with a known answer); the committed comparison
(``docs/validation/validation.json``) is what its rows give, and its real
side what the extract gives.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from trajadv_drake.common.errors import InputError
from trajadv_drake.robots import icub_standup
from trajadv_drake.runs.closed_loop import build_closed_loop, simulate
from trajadv_drake.runs.scenario import ScenarioError, load_scenario
from trajadv_drake.studies import validation as v
from trajadv_drake.studies.authors_logs import JOINTS, read_extract
from trajadv_drake.world.recorded_pull import read_recording, write_recording

ROOT = Path(__file__).resolve().parents[1]
EXTRACT = ROOT / "tests" / "data" / "authors_standup"
COMMITTED = ROOT / "docs" / "validation" / "validation.json"


@pytest.fixture(scope="module")
def logs():
    return {log.name: log for log in read_extract(EXTRACT)}


def _first(logs, condition):
    return next(log for name, log in logs.items() if name.startswith(condition + "/"))


def test_the_simulated_run_takes_the_logs_configuration(logs):
    log = _first(logs, "normal")
    c = log.config
    s = load_scenario(data=v.scenario_yaml(log, None, 1.0))
    m = s.controller.momentum
    assert s.standup.start == pytest.approx(log.state_start(2))  # the real lean's start
    assert s.standup.seat_off_load == (c["wrench_thresholdContactLFoot"][1]
                                       + c["wrench_thresholdContactRFoot"][1]) == 150.0
    assert s.standup.seat_off_dwell == 1.5  # their state 2's least time
    # Their state 3's smoothing is 0, which their generator reads as smoothingTimeCoM.
    assert s.standup.unload_time == c["smoothingTimeCoM"] == 0.5
    # The rise: a minimum jerk at 90 % (solved here) at their smoothing time.
    at_90 = brentq(lambda x: 10 * x**3 - 15 * x**4 + 6 * x**5 - 0.9, 0.5, 1.0)
    assert s.standup.phases == pytest.approx(
        [1.5, 0.5, c["smoothingTimeCoM_Joints"][3] / at_90], abs=2e-4)
    assert s.standup.rise_time == pytest.approx(sum(s.standup.phases))
    assert (m.kp_com, m.ki_angular, m.kd_angular) == (
        c["KP_COM"][1][0], c["KP_AngularMomentum"], c["KD_AngularMomentum"])
    assert (m.torque_limit, m.pinv_damping) == (c["Sat.torque"], c["Reg.pinvDamp"])
    assert s.standup.friction == c["forceFrictionCoefficient"] == 0.2
    assert m.kd_com == pytest.approx(2 * math.sqrt(m.kp_com), abs=1e-3)  # DEPARTURES
    assert s.psi_dot_upper == 1.0 and s.controller.mode == "advancement"
    assert s.duration == pytest.approx(log.t[-1]) and s.model.variant == ""
    assert not v.helped(log) and v.helped(_first(logs, "pHRI1-help"))


def test_the_replayed_pull_is_the_logged_one_at_the_hands(logs, tmp_path):
    log = _first(logs, "pHRI1-help")
    path = write_recording(tmp_path / "pull.npz", *v.recording_of(log))
    recording = read_recording(path, 12)
    # A short run: the plan's start and rise brought in (the pull is as logged).
    text = re.sub(r"start: [0-9.]+, rise_time: [0-9.]+, phases: \[[^]]*\]",
                  "start: 1.0, rise_time: 1.0",
                  v.scenario_yaml(log, path, 1.0).replace(
                      f"duration: {round(float(log.t[-1]), 6)}", "duration: 2.1"))
    run = simulate(load_scenario(data=text))
    t, applied = run["t"], run["wrench_applied"]  # paper order, [f; tau] per hand
    # The hold samples the pull half a plant step before each control step.
    k = (t > 0.05) & (t < 2.05)
    for i, hand in enumerate(range(2)):
        force = np.array([np.interp(t[k] - 0.0005, log.t, log.hands[:, hand, 3 + j])
                          for j in range(3)]).T
        torque = np.array([np.interp(t[k] - 0.0005, log.t, log.hands[:, hand, j])
                           for j in range(3)]).T
        # Within one plant step's change of the 10 Hz samples' line.
        slope = np.abs(np.diff(log.hands[:, hand], axis=0)).max() / 0.1
        tol = slope * 0.011
        assert np.abs(applied[k, 6 * i:6 * i + 3] - force).max() <= tol
        assert np.abs(applied[k, 6 * i + 3:6 * i + 6] - torque).max() <= tol
    assert np.abs(applied[k]).max() > 1.0  # a pull, not zeros

    # At the hands' dh frames' origins, in world axes: the log's orientation,
    # the left sole's at t = 0, which lies flat in the world.
    loop = build_closed_loop(load_scenario(data=text))
    plant = loop.plant
    ctx = plant.CreateDefaultContext()
    plant.SetPositionsAndVelocities(ctx, loop.initial_state)
    R = plant.GetFrameByName("l_sole").CalcPoseInWorld(ctx).rotation().matrix()
    assert np.allclose(R, np.eye(3), atol=1e-5)
    force = loop.diagram.GetSubsystemByName("station").GetSubsystemByName("human_force")
    fctx = force.CreateDefaultContext()
    w = recording.at(4.0)
    force.get_input_port().FixValue(fctx, w)
    applied = force.get_output_port().Eval(fctx)
    for i, name in enumerate(icub_standup.HANDS):
        frame = plant.GetFrameByName(name)
        assert applied[i].body_index == frame.body().index()
        assert np.allclose(applied[i].p_BoBq_B, frame.GetFixedPoseInBodyFrame().translation())
        assert np.allclose(applied[i].F_Bq_W.get_coeffs(), w[6 * i:6 * i + 6])


def test_a_bad_recording_is_refused_in_one_line(tmp_path):
    bad = tmp_path / "bad.npz"
    np.savez(bad, t=np.array([0.0, 1.0]), wrench=np.zeros((2, 6)))
    with pytest.raises(ScenarioError, match=r"human.recording .*N x 12") as e:
        load_scenario(data=f"model: {{robot: icub}}\nduration: 10.0\n"
                           f"human: {{model: recorded, recording: {str(bad)!r}}}\n")
    assert "\n" not in str(e.value)
    with pytest.raises(ScenarioError, match="human.recording is required"):
        load_scenario(data="model: {robot: icub}\nduration: 10.0\nhuman: {model: recorded}\n")
    with pytest.raises(ScenarioError, match="only for model.robot: icub"):
        load_scenario(data=f"human: {{model: recorded, recording: {str(bad)!r}}}\n")
    with pytest.raises(InputError, match="no such|not a MATLAB log|No such"):
        v.read_logs([tmp_path / "missing.mat"])


def _signals(t, z, tau, state_times=(1.0, 2.0, 3.0)):
    state = 1 + sum((t >= s).astype(int) for s in state_times)
    com = np.stack([0.1 * z, np.zeros_like(z), z], axis=1)
    return v.Signals(t, state, com, com, np.zeros((len(t), 23)), tau, np.zeros((len(t), 2)))


def test_the_figures_are_as_defined():
    t = np.arange(0.0, 10.0, 0.01)
    z = np.clip((t - 1.0) / 4.0, 0.0, 1.0)  # a ramp from state 2's start, 4 s long
    tau = np.zeros((len(t), 23))
    tau[:, JOINTS.index("l_knee")] = 3.0 * np.sin(t)
    real = _signals(t, z, tau)
    f = v.figures(real)
    assert f["rise_time_s"] == pytest.approx(3.6, abs=0.011)  # 90 % of 4 s
    window = (t >= 1.0) & (t <= 6.0)  # state 2 to 3 s into state 4
    assert f["peak_knee_nm"] == pytest.approx(np.abs(3.0 * np.sin(t[window])).max())
    assert f["mean_torque_norm_nm"] == pytest.approx(np.abs(3.0 * np.sin(t[window])).mean())
    # A simulation 2 cm higher all along, its rise 2 s sooner.
    z_sim = np.clip((t - 1.0) / 2.0, 0.0, 1.0)
    sim = _signals(t, z_sim + 0.02, 2.0 * tau)
    c = v.compare(real, sim)
    assert c["rise_time_s"]["ratio"] == pytest.approx(1.8 / 3.6, abs=0.01)
    assert c["peak_knee_nm"]["ratio"] == pytest.approx(2.0)
    # The offset is not in the displacement's RMS: the ramps' difference is.
    grid = t[t >= 1.0] - 1.0
    gap = np.clip(grid / 4.0, 0, 1) - np.clip(grid / 2.0, 0, 1)
    assert c["com_rms_m"] == pytest.approx(np.sqrt(np.mean(1.01 * gap**2)), rel=1e-6)
    assert c["com_offset_m"][2] == pytest.approx(0.02)
    g = v.goals(c)
    assert not g["rise_time_ratio"]["holds"] and not g["peak_knee_ratio"]["holds"]


def test_the_seat_off_dwell_matches_the_real_state_machine(logs):
    """The normal trial to the plan's end: the simulation's seat-off rule
    (feet over 150 N, at least 1.5 s into the lean) starts its release when
    the real robot enters state 3, and it stands."""
    log = _first(logs, "normal")
    text = v.scenario_yaml(log, None, 1.0).replace(
        f"duration: {round(float(log.t[-1]), 6)}", "duration: 7.8")  # the plan's end
    run = simulate(load_scenario(data=text))
    s = run.summary()
    assert s["seat_release_rule"] == "load"
    # It stands on the authors' pace: the rise at 90 % in their 2 s smoothing.
    assert s["stood_up"] and not s["fell"], s["why_not"]
    # The real state 3 at 10 Hz: within a sample (0.1 s) of the dwell's end.
    real = log.state_start(3) - log.state_start(2)
    assert s["seat_release_s"] - log.state_start(2) == pytest.approx(real, abs=0.11)


@pytest.fixture(scope="module")
def committed():
    return json.loads(COMMITTED.read_text())


def test_the_committed_comparison_is_what_its_rows_give(committed, logs):
    entries = [{"condition": t["condition"], "replay": t["replay"]} for t in committed["trials"]]
    again = v.summarize(entries)
    assert again["conditions"] == committed["conditions"]
    assert again["signs"] == committed["signs"]
    # Its real side is the extract's: at 10 Hz the rise time within a sample,
    # the peaks within what a tenth of the samples can miss.
    for t in committed["trials"]:
        f = v.figures(v.real_signals(logs[t["name"]]))
        c = t["replay"]["compare"]
        assert f["rise_time_s"] == pytest.approx(c["rise_time_s"]["real"], abs=0.11)
        assert f["mean_torque_norm_nm"] == pytest.approx(c["mean_torque_norm_nm"]["real"],
                                                         rel=0.03)
        assert f["peak_knee_nm"] == pytest.approx(c["peak_knee_nm"]["real"], rel=0.15)


def test_the_docs_table_is_the_committed_comparison(committed):
    from test_docs import block, text_of

    from trajadv_drake.studies.validation_report import comparison_table, pull_table

    page = text_of("docs/standup.md")
    assert block(page, "validation").strip() == comparison_table(committed)
    assert block(page, "validation-pulls").strip() == pull_table(committed)


@pytest.fixture(scope="module")
def prri():
    return json.loads(COMMITTED.with_name("prri.json").read_text())


def _normal(committed):
    return [t for t in committed["trials"] if t["condition"] == "normal"]


def test_the_docs_text_is_the_committed_comparison(committed, prri, logs):
    from test_docs import assert_stated, block, text_of

    page = text_of("docs/standup.md")
    row = committed["conditions"]["normal"]
    normal = _normal(committed)
    xyz = np.mean([t["replay"]["compare"]["com_rms_xyz_m"] for t in normal], axis=0) * 1000
    real = [logs[t["name"]] for t in normal]
    # The real CoM's end: under its reference (z), behind the left sole (x).
    gap = np.mean([r.com_d[-1, 2] - r.com[-1, 2] for r in real])
    behind = -np.mean([r.com[-1, 0] for r in real])
    # At the last sample before state 3: how far the CoM lags its reference.
    lag = np.mean([r.com_d[i - 1, 0] - r.com[i - 1, 0] for r in real
                   for i in [int(np.searchsorted(r.t, r.state_start(3) - 1e-9))]])
    seated = [t["seated"] for t in normal]
    pelvis = np.mean([s["real"]["pelvis_yaw_deg"] for s in seated])
    r_yaw = np.mean([s["real"]["r_sole_yaw_deg"] for s in seated])
    r_y = np.mean([s["real"]["r_sole_xy_m"][1] for s in seated])
    higher = np.mean([np.mean(s["real"]["thigh_z_m"]) - np.mean(s["sim"]["thigh_z_m"])
                      for s in seated])
    assert all(s["sim"]["pelvis_yaw_deg"] == pytest.approx(0.0, abs=1e-9) for s in seated)

    def mm(value):
        return f"{1000 * value:.0f} mm"

    ratio = {k: row[k]["sim"] / row[k]["real"] for k in ("peak_knee_nm", "rise_time_s")}
    assert abs(ratio["peak_knee_nm"] - 1) <= v.GOALS["peak_knee_ratio"]
    assert row["com_rms_m"] > v.GOALS["com_rms_m"]
    assert abs(ratio["rise_time_s"] - 1) > v.GOALS["rise_time_ratio"]
    signs = committed["signs"]
    assert signs["pHRI1-help"]["mean_torque_norm_nm"]["real"] == -1 \
        and signs["pHRI1-help"]["mean_torque_norm_nm"]["same"]
    assert signs["pHRI1-oppose"]["mean_torque_norm_nm"]["real"] == 1 \
        and signs["pHRI1-oppose"]["mean_torque_norm_nm"]["same"]
    assert signs["pHRI1-help"]["rise_time_s"] == {"real": -1, "sim": -1, "same": True}
    assert signs["pHRI1-oppose"]["rise_time_s"] == {"real": 1, "sim": 0, "same": False}
    load = load_scenario(data=v.scenario_yaml(real[0], None, 1.0)).standup.seat_off_load
    assert icub_standup.FORWARD_COM[0] == 0.075
    assert_stated(block(page, "validation-text"), [
        f"within 25 % (a ratio of {ratio['peak_knee_nm']:.2f})",
        "displacement from the start of state 2", "released (state 3)",
        f"is {1000 * row['com_rms_m']:.1f} mm RMS", "not within 15 mm",
        f"is {ratio['rise_time_s']:.2f} of the real robot's, not within 10 %",
        f"reaches 90 % of its rise {row['desired_rise_time_s']['sim']:.2f} s",
        f"({row['desired_rise_time_s']['real']:.2f} s:",
        f"at {row['rise_time_s']['sim']:.2f} s.", f"at {row['rise_time_s']['real']:.2f} s,",
        f"ends {mm(gap)} under it",
        f"({xyz[0]:.1f} mm of the RMS in x, {xyz[1]:.1f} mm in y, {xyz[2]:.1f} mm in z)",
        f"has come {mm(row['lean_m']['real'])} forward, the simulation's "
        f"{mm(row['lean_m']['sim'])}",
        f"at the end {1000 * row['forward_m']['real']:.0f} mm and "
        f"{mm(row['forward_m']['sim'])}",
        f"the feet's {load:g} N", f"{mm(behind)} behind the left sole's frame",
        f"then {mm(lag)} behind its own reference (which its state 3",
        f"the plan leans {mm(icub_standup.FORWARD_COM[0])}",
        f"faces {-pelvis:.1f} deg to the right", f"turned out {-r_yaw:.1f} deg, "
        f"{mm(-r_y)} to the side", f"sit {mm(higher)} higher", f"on the {v.SEAT_HEIGHT} m"])
    assert_stated(block(page, "validation-intro"), ["state 2", "2 May 2019"])
    assert v.ADVANCING_BOUND == 2.5 and "`psi_dot_upper: 2.5`" in block(
        page, "validation-pulls-intro")
    assert_stated(block(page, "validation-pulls-intro"), [])

    first, second = prri["trials"]
    assert first["robot"] == second["robot"] == "iCubGenova02"
    runs = ("replay", "advanced", "nobody")
    assert all(t[k]["stood_up"] for t in (first, second) for k in runs)
    rise = [t["replay"]["compare"]["rise_time_s"] for t in (first, second)]
    alone = {t["nobody"]["compare"]["rise_time_s"]["sim"] for t in (first, second)}
    assert len(alone) == 1 and all(r["sim"] <= alone.copy().pop() for r in rise)
    assert_stated(block(page, "validation-prri"), [
        "19 April 2019", f"rose to 90 % in {rise[0]['real']:.2f} s and {rise[1]['real']:.2f} s",
        f"force {first['real_peak_hand_force_n']:.1f} N and "
        f"{second['real_peak_hand_force_n']:.1f} N",
        f"(its peak {first['replay']['peak_hand_force_n']:.1f} N and "
        f"{second['replay']['peak_hand_force_n']:.1f} N",
        f"rises in {rise[0]['sim']:.2f} s and {rise[1]['sim']:.2f} s (ratios of "
        f"{rise[0]['ratio']:.2f} and {rise[1]['ratio']:.2f})",
        f"with nobody ({alone.pop():.2f} s)",
        f"stand at {first['advanced']['time_to_stand_s']:.2f} s and "
        f"{second['advanced']['time_to_stand_s']:.2f} s, against "
        f"{first['replay']['time_to_stand_s']:.2f} s and "
        f"{second['replay']['time_to_stand_s']:.2f} s with psi = t"])


def test_the_pull_text_is_the_committed_pulls(committed):
    from test_docs import assert_stated, block, text_of

    helped = [t for t in committed["trials"] if t["condition"] == "pHRI1-help"]
    stand = {k: np.mean([t[k]["time_to_stand_s"] for t in helped])
             for k in ("advanced", "replay", "nobody")}
    legs = {k: np.mean([t[k]["compare"]["leg_torque_rms_nm"]["sim"] for t in helped])
            for k in stand}
    lead = np.mean([t["advanced"]["advancement_s"] for t in helped])
    assert max(t["advanced"]["max_psi_dot"] for t in helped) <= v.ADVANCING_BOUND + 1e-9
    # The Conclusion: with psi on, sooner and with less leg torque than without.
    assert stand["advanced"] < stand["replay"] <= stand["nobody"]
    assert legs["advanced"] < legs["replay"] and legs["advanced"] < legs["nobody"]
    fell = [t for t in committed["trials"] if t["replay"]["fell"]]
    assert [t["condition"] for t in fell] == ["pHRI1-oppose"] and fell[0]["advanced"]["fell"]
    assert committed["conditions"]["pHRI1-oppose"]["fell"] == 1
    assert_stated(block(text_of("docs/standup.md"), "validation-pulls-text"), [
        f"one opposing pull (at most {fell[0]['real_peak_hand_force_n']:.1f} N at a hand)",
        f"{len(helped)} helped trials", f"at {stand['advanced']:.2f} s on average",
        f"{stand['replay']:.2f} s with psi = t and {stand['nobody']:.2f} s with nobody",
        f"psi {lead:.2f} s ahead", f"{legs['advanced']:.2f} N m",
        f"{legs['replay']:.2f} N m and {legs['nobody']:.2f} N m"])


def test_the_command_writes_its_files_or_nothing(logs, tmp_path, capsys):
    """``trajadv validate`` on an extract of one normal trial, cut to the
    plan's end: its JSON, tables, figure and runs; a bad input writes no
    folder and says why in one line."""
    from trajadv_drake.apps.cli import main
    from trajadv_drake.studies.authors_logs import EXTRACT, FIELDS

    log = _first(logs, "normal")
    keep = log.t <= 8.0  # past the plan's end (state 2 at 3.1 s, 4.65 s of rise)
    folder = tmp_path / "extract"
    folder.mkdir()
    np.savez_compressed(folder / EXTRACT[0], **{
        f"{log.name}:{k}": getattr(log, k)[keep] for k in FIELDS})
    (folder / EXTRACT[1]).write_text(json.dumps({"logs": {log.name: log.config}}))
    out = tmp_path / "out"
    assert main(["validate", str(folder), "--out", str(out)]) == 0
    result = json.loads((out / "validation.json").read_text())
    assert [t["name"] for t in result["trials"]] == [log.name]
    assert result["trials"][0]["replay"]["stood_up"]
    assert set(result["departures"]) == set(v.DEPARTURES)
    for name in ("validation.md", "validation.png", "runs/normal_exp_10-51_replay.yaml"):
        assert (out / name).is_file(), name
    assert not (out / "pull.png").exists()  # nobody helped
    # The run's scenario file runs as written.
    assert load_scenario(out / "runs" / "normal_exp_10-51_replay.yaml").standup.friction == 0.2
    capsys.readouterr()
    bad = tmp_path / "bad"
    assert main(["validate", str(tmp_path / "none.mat"), "--out", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    assert "none.mat" in err and len(err.splitlines()) == 1 and not bad.exists()


def test_a_recording_is_linear_between_its_samples_and_zero_outside():
    from trajadv_drake.world.recorded_pull import Recording

    rng = np.random.default_rng(0)
    t = np.cumsum(rng.uniform(0.005, 0.02, 50))
    wrench = rng.normal(size=(50, 12))
    recording = Recording(t, wrench)
    for time in np.concatenate([t, rng.uniform(t[0], t[-1], 200)]):
        expected = [np.interp(time, t, column) for column in wrench.T]
        assert np.allclose(recording.at(time), expected, atol=1e-12)
    assert not recording.at(t[0] - 1e-6).any() and not recording.at(t[-1] + 1e-6).any()
