"""``model.robot: urdf``: any URDF from a scenario, and the model section's errors.

The robot is ``six_joint_arm.urdf`` (see test_library.py), or a variant
written here with no transmissions (every joint gets an actuator) and a tool
on an F/T weld at the hand.
"""

import re
from pathlib import Path

import numpy as np
import pytest

from trajadv_drake.apps.cli import main
from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import load_scenario

ARM = Path(__file__).with_name("six_joint_arm.urdf")
HOME = [0.0, 0.5, -1.0, 0.3, 0.6, 0.2]
TOOL = """  <link name="tool">
    <inertial><origin xyz="0.01 0 0.03"/><mass value="0.3"/><inertia ixx="0.0003" iyy="0.0003" izz="0.0002" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="tool_ft_sensor" type="fixed">
    <parent link="hand"/><child link="tool"/><origin xyz="0 0 0.05" rpy="0.3 0 0"/>
  </joint>
</robot>"""


def scenario_text(urdf, *, frame="hand", extra="sensor: {kind: ideal}",
                  home=HOME):
    return (f"duration: 2.0\nmodel: {{robot: urdf, urdf: '{urdf}', base: base, "
            f"frame: {frame}, home: {home}}}\n{extra}\n"
            "wrenches: [{start: 0.2, duration: 0.75, wrench: [5, 0, 0, 0, 0, 0]}]\n")


@pytest.fixture(scope="module")
def tool_arm(tmp_path_factory):
    """The arm without transmissions, with a 0.3 kg tool on an F/T weld."""
    text = re.sub(r"\s*<transmission.*?</transmission>", "", ARM.read_text())
    path = tmp_path_factory.mktemp("urdf") / "tool_arm.urdf"
    path.write_text(text.replace("</robot>", TOOL))
    return path


def test_any_urdf_runs_with_an_ideal_sensor_and_advances():
    log = simulate(load_scenario(data=scenario_text(ARM)))
    summary = log.summary()
    assert summary["sensor_kind"] == "ideal"
    assert log["q"].shape[1] == 6
    # The same 5 N push along the path as the library example: it helps.
    assert summary["advancement_s"] > 0.1
    assert summary["max_tracking_error_m"] < 0.05


def test_a_urdf_f_t_weld_reads_the_push_at_the_task_frame(tool_arm):
    text = scenario_text(tool_arm, frame="tool", extra="").replace(
        "home: ", "ft_joint: tool_ft_sensor, home: ")
    log = simulate(load_scenario(data=text))
    assert log.summary()["sensor_kind"] == "ft"
    assert log.summary()["advancement_s"] > 0.1
    applied = log["wrench_applied"]
    read = np.vstack([np.zeros((1, 6)), applied[:-1]])  # one sample late
    # The tool's weight (2.9 N) and inertial force are compensated: the
    # measured wrench is the push to round-off (weight only: 0.94 N off;
    # see test_arm.py for the bound).
    assert np.abs(log["wrench_measured"] - read).max() < 1e-9


BAD_MODELS = {
    "home outside limits": ("model: {robot: arm, home: [-0.6, 0.6, 0.3, 2.5, 0,"
                            " -0.4, -0.15]}", r"model\.home\[3\]: r_elbow"),
    "home of the wrong size": ("model: {robot: arm, home: [0, 0, 0]}",
                               r"model\.home has 3 angles.*7"),
    "unknown robot": ("model: {robot: hand}", r"model\.robot"),
    "urdf key for the leg": ("model: {urdf: x.urdf}",
                             r"model\.urdf does not apply to model\.robot: leg"),
    "missing urdf": ("model: {robot: urdf, urdf: nope.urdf, base: a, frame: b}",
                     r"model\.urdf must be an existing"),
}


@pytest.mark.parametrize("case", BAD_MODELS, ids=list(BAD_MODELS))
def test_bad_model_section_exits_2_naming_the_key(case, tmp_path, capsys):
    text, pattern = BAD_MODELS[case]
    scenario = tmp_path / "bad.yaml"
    scenario.write_text(text + "\nduration: 0.1\n")
    assert main(["run", str(scenario), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1, err
    assert re.search(pattern, err), err
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("change, pattern", [
    (("frame: hand", "frame: paw"), r"model\.frame: frame 'paw'"),
    (("base: base", "base: plinth"), r"model\.base: frame 'plinth'"),
    (("sensor: {kind: ideal}", ""), r"sensor\.kind must be ideal"),
    (("home: [0.0, 0.5, -1.0", "home: [3.5, 0.5, -1.0"),
     r"model\.home\[0\]: joint_1 = 3\.5"),
    (("sensor: {kind: ideal}", "sensor: {kind: ideal, noise_std: [1, 0, 0, 0, 0, 0]}"),
     r"sensor\.noise_std must be zero"),
    # No home: zero angles, where this arm is straight up (singular).
    (("home: [0.0, 0.5, -1.0, 0.3, 0.6, 0.2]", "home: []"),
     r"model\.home: the task frame's Jacobian is singular"),
], ids=["frame", "base", "no ft joint", "home", "ideal with noise", "singular"])
def test_bad_urdf_scenario_names_the_key(change, pattern, tmp_path, capsys):
    scenario = tmp_path / "bad.yaml"
    scenario.write_text(scenario_text(ARM).replace(*change))
    assert main(["run", str(scenario), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1, err
    assert re.search(pattern, err), err


def test_an_f_t_joint_must_be_a_weld_of_the_model(tmp_path, capsys):
    for joint, pattern in (("joint_9", r"model\.ft_joint: joint 'joint_9' is "
                                       r"not in"),
                           ("joint_6", r"joint 'joint_6' is a revolute")):
        scenario = tmp_path / "bad.yaml"
        scenario.write_text(scenario_text(ARM, extra="").replace(
            "home: ", f"ft_joint: {joint}, home: "))
        assert main(["run", str(scenario), "--out", str(tmp_path / "out")]) == 2
        err = capsys.readouterr().err
        assert len(err.strip().splitlines()) == 1 and re.search(pattern, err), err


def test_a_relative_urdf_is_relative_to_the_scenario_file(tmp_path,
                                                           monkeypatch):
    """Run from another folder, and its written scenario.yaml from a third."""
    (tmp_path / "robots").mkdir()
    (tmp_path / "robots" / "arm.urdf").write_text(ARM.read_text())
    (tmp_path / "scenarios").mkdir()
    scenario = tmp_path / "scenarios" / "s.yaml"
    scenario.write_text(scenario_text("../robots/arm.urdf").replace(
        "duration: 2.0", "duration: 0.3"))
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    loaded = load_scenario(scenario)
    assert Path(loaded.model.urdf) == (tmp_path / "robots" / "arm.urdf").resolve()
    assert main(["run", str(scenario), "--out", "out"]) == 0
    monkeypatch.chdir(tmp_path)
    again = load_scenario(elsewhere / "out" / "scenario.yaml")
    assert again.model.urdf == loaded.model.urdf
    # A string has no file to be relative to: the current folder.
    assert load_scenario(data=scenario_text("robots/arm.urdf")).model.urdf \
        == "robots/arm.urdf"
