"""Extending the method from outside the package: docs/design.md's "Extending", run.

Its law and its controller are modules of one's own, written to a temporary
folder on the Python path and named from a scenario's ``plugins``; they run
through ``load_scenario`` and ``simulate``, a sweep file, a worker that
unpickles a scenario and ``trajadv run``, each checked against its own
equation computed here from the log. Its task runs through
``AddTrajectoryAdvancement``. Every registration a test makes is undone
after it, so the rest of the suite sees the package's registries alone.
"""

import dataclasses
import importlib
import json
import os
import pickle
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import MultibodyForces

import trajadv_drake as ta
from trajadv_drake.apps.cli import main
from trajadv_drake.common.errors import InputError
from trajadv_drake.method.controllers import choices
from trajadv_drake.method.core import laws
from trajadv_drake.method.core.config import check_settings
from trajadv_drake.robots import registry
from trajadv_drake.runs.closed_loop import closed_loop_for
from trajadv_drake.runs.plugins import use_plugins
from trajadv_drake.runs.scenario import Scenario, ScenarioError, dump_scenario, load_scenario
from trajadv_drake.runs.scenario_reference import PATH, markdown
from trajadv_drake.sweeps.sweep_file import build_sweep

ROOT = Path(__file__).resolve().parents[1]
DESIGN = (ROOT / "docs" / "design.md").read_text()
LAW = "plugins: [my_laws]\nlaw: gentle\n"
PD = "plugins: [my_pd]\ncontroller: {mode: joint_pd, my_pd: {kp: 120, kd: 6}}\n"
PUSH = "duration: 1.5\nwrenches: [{start: 0.5}]\n"  # push (a)'s 10 N, at 0.5 s


def example(name: str) -> str:
    """The Python block of design.md's "Extending" marked ``extending-<name>``."""
    begin, end = f"<!-- extending-{name}:begin -->", f"<!-- extending-{name}:end -->"
    assert DESIGN.count(begin) == 1 and DESIGN.count(end) == 1, name
    (code,) = re.findall(r"```python\n(.*?)```", DESIGN[DESIGN.index(begin):DESIGN.index(end)],
                         re.S)
    return code


MODULES = {"my_laws": example("law"), "my_pd": example("controller")}


def fields(schema) -> list[str]:
    return [f.name for f in dataclasses.fields(schema)]


@pytest.fixture
def plugin_path(tmp_path, monkeypatch):
    """A folder on the Python path with the docs' modules; afterwards, the
    registries and the settings as they were."""
    before = set(laws.LAWS), set(choices.CONTROLLERS), fields(Scenario), fields(ta.Gains)
    for name, code in MODULES.items():
        (tmp_path / f"{name}.py").write_text(code)
    monkeypatch.syspath_prepend(str(tmp_path))
    importlib.invalidate_caches()
    yield tmp_path
    for name in set(laws.LAWS) - before[0]:
        laws.unregister(name)
    for name in set(choices.CONTROLLERS) - before[1]:
        choices.unregister_controller(name)
    for name in (*MODULES, "clash_law"):
        sys.modules.pop(name, None)
    assert (set(laws.LAWS), set(choices.CONTROLLERS), fields(Scenario),
            fields(ta.Gains)) == before


def paper_rate(log, scenario) -> np.ndarray:
    """Eq. update-rule at each sample, from the log: the twist and
    ``d_psi x_d = xdot_d / psi_dot`` (the reference's velocity at psi)."""
    d = log["xdot_d"] / log["psi_dot"][:, None]
    ratio = np.sum(log["xdot"] * d, axis=1) / (np.sum(d * d, axis=1)
                                               + scenario.regularization)
    return np.clip(ratio, scenario.psi_dot_lower, scenario.psi_dot_upper)


def test_a_law_of_ones_own_runs_from_yaml_with_its_own_setting(plugin_path):
    scenario = load_scenario(data=LAW + "gentle_gain: 0.25\n" + PUSH)
    assert scenario.gentle_gain == 0.25 and "gentle" in ta.LAWS
    log = ta.simulate(scenario)
    # Each period's psi_dot is the law's at the samples the update read:
    # 1 + g (r - 1) while the gate is open, 1 when it is closed.
    gate = np.any(log["correction"] != 0.0, axis=1)
    expected = np.where(gate, 1.0 + 0.25 * (paper_rate(log, scenario) - 1.0), 1.0)
    np.testing.assert_allclose(log["psi_dot"][1:], expected[:-1], rtol=0, atol=1e-12)
    assert gate.sum() >= 20 and log["psi_dot"].max() > 1.1  # the push opened it
    assert log["psi"][-1] - log["t"][-1] > 0.05


def test_a_laws_setting_is_a_key_and_a_config_argument_with_its_range(plugin_path):
    use_plugins(["my_laws"])
    assert ta.Config(law="gentle", gentle_gain=0.3).gentle_gain == 0.3
    assert ta.Config().gentle_gain == 0.5  # its default
    with pytest.raises(ScenarioError) as from_yaml:
        load_scenario(data=LAW + "gentle_gain: 2\n")
    with pytest.raises(InputError) as from_python:
        check_settings(ta.Config(gentle_gain=2.0), num_positions=6, plant_time_step=0.001)
    assert str(from_yaml.value) == str(from_python.value) == (
        "gentle_gain must be in [0, 1], got 2.0")
    assert "| `gentle_gain` | number | - | `0.5` | finite, in [0, 1] |" in markdown()
    assert "gentle_gain: 0.5\n" in dump_scenario(Scenario())


def test_a_controller_of_ones_own_runs_from_yaml_with_its_own_section(plugin_path):
    scenario = load_scenario(data=PD + PUSH)
    assert scenario.controller.my_pd.kp == 120.0
    log = ta.simulate(scenario)
    # The held torque is the PD's of the previous sample's state, the
    # first the starting one's: tau = B^+ (h + kp (q_0 - q) - kd v).
    plant = closed_loop_for(scenario).plant
    context, forces = plant.CreateDefaultContext(), MultibodyForces(plant)
    B = plant.MakeActuationMatrix()
    q, v = log["q"], log["v"]

    def torque(k):
        plant.SetPositionsAndVelocities(context, np.concatenate([q[k], v[k]]))
        plant.CalcForceElementsContribution(context, forces)
        h = plant.CalcInverseDynamics(context, np.zeros(len(v[k])), forces)
        return np.linalg.lstsq(B, h + 120.0 * (q[0] - q[k]) - 6.0 * v[k], rcond=None)[0]

    expected = np.array([torque(k) for k in range(len(q))])
    np.testing.assert_allclose(log["tau"][1:], expected[:-1], rtol=0, atol=1e-9)
    np.testing.assert_allclose(log["tau"][0], expected[0], rtol=0, atol=1e-9)
    assert np.abs(log["psi"] - log["t"]).max() < 1e-9  # it does not advance
    assert np.isnan(log["lyapunov"]).all()  # it states no V
    assert not log["tau_saturated"].any()  # nor a torque limit
    # It ignores the reference: the foot stays near its start, off the path.
    assert log.tracking_error()[log["t"] < 0.5].max() > 0.02


def test_a_controller_s_settings_are_checked_and_named_like_the_built_in_ones(plugin_path):
    with pytest.raises(ScenarioError, match=r"^controller.my_pd.kp must be >= 0 N m/rad, "
                                            r"got -1.0$"):
        load_scenario(data=PD.replace("kp: 120", "kp: -1"))
    with pytest.raises(ScenarioError, match="^unknown key 'controller.my_pd.ki'$"):
        load_scenario(data=PD.replace("kp: 120", "ki: 1"))
    use_plugins(["my_pd"])
    assert "## `controller.my_pd`" in markdown()
    assert "| `controller.my_pd.kd` | number | N m s/rad | `8` |" in markdown()


def test_trajadv_run_imports_the_scenario_s_plugins(plugin_path, tmp_path, capsys):
    """A subprocess, as a user runs it, for the law; the controller in this process."""
    scenario = tmp_path / "gentle.yaml"
    scenario.write_text(LAW + "gentle_gain: 0.25\n" + PUSH)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(plugin_path), str(ROOT), os.environ.get("PYTHONPATH", "")]))
    done = subprocess.run([sys.executable, "-m", "trajadv_drake", "run", str(scenario),
                           "--out", str(tmp_path / "gentle")], env=env, cwd=tmp_path,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    written = (tmp_path / "gentle" / "scenario.yaml").read_text()
    assert "plugins: [my_laws]\n" in written and "gentle_gain: 0.25\n" in written
    summary = json.loads((tmp_path / "gentle" / "summary.json").read_text())
    assert summary["advancement_s"] == ta.simulate(
        load_scenario(scenario)).summary()["advancement_s"]
    pd = tmp_path / "pd.yaml"
    pd.write_text(PD + "duration: 0.5\n")
    assert main(["run", str(pd), "--out", str(tmp_path / "pd")]) == 0
    assert "advancement +0.0000 s" in capsys.readouterr().out


def test_a_sweep_varies_a_plugin_s_keys(plugin_path):
    # The PD's section applies to its own controller.mode only.
    sweep = build_sweep({"base": {"plugins": ["my_laws", "my_pd"], "law": "gentle",
                                  "controller": {"mode": "joint_pd"}, "duration": 1},
                         "grid": {"gentle_gain": [0.2, 0.4],
                                  "controller.my_pd.kp": [50, 100]}})
    assert [(c.scenario.gentle_gain, c.scenario.controller.my_pd.kp)
            for c in sweep.cases] == [(0.2, 50), (0.2, 100), (0.4, 50), (0.4, 100)]
    assert all(c.scenario.plugins == ["my_laws", "my_pd"] for c in sweep.cases)


def test_a_worker_that_unpickles_a_scenario_imports_its_plugins(plugin_path, tmp_path):
    scenario = load_scenario(data=LAW + "gentle_gain: 0.25\n")
    (tmp_path / "case.pickle").write_bytes(pickle.dumps(scenario))
    check = ("import pickle, sys\n"
             "from trajadv_drake.method.core.laws import LAWS\n"
             "from trajadv_drake.runs.scenario import dump_scenario\n"
             "s = pickle.loads(open(sys.argv[1], 'rb').read())\n"
             "assert 'gentle' in LAWS\n"
             "print(dump_scenario(s), end='')\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(plugin_path), str(ROOT), os.environ.get("PYTHONPATH", "")]))
    done = subprocess.run([sys.executable, "-c", check, str(tmp_path / "case.pickle")],
                          env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout == dump_scenario(scenario)


def test_the_task_example_tracks_its_tip_and_advances(monkeypatch, capsys):
    monkeypatch.chdir(ROOT)
    namespace = {}
    exec(compile(example("task"), "docs/design.md", "exec"), namespace)
    assert namespace["lead"] > 0.1  # a 5 N push along the motion, as for the hand
    assert "psi - t after" in capsys.readouterr().out
    tip, plant, path, method, simulator = (namespace[name] for name in (
        "tip", "plant", "path", "method", "simulator"))
    context = plant.GetMyContextFromRoot(simulator.get_context())
    terms = tip.calc(context)
    # The tip, not the hand's origin, is on the path at psi.
    psi = method.psi_output.Eval(method.diagram.GetMyContextFromRoot(
        simulator.get_context()))[0]
    on_path = path.evaluate(psi).position
    assert np.linalg.norm(terms.position - on_path) < 5e-3
    hand = plant.GetFrameByName("hand").CalcPoseInWorld(context).translation()
    assert np.linalg.norm(hand - on_path) > 0.04
    # Its J: the point's velocity, by central differences of its position.
    probe = plant.CreateDefaultContext()
    q, v = plant.GetPositions(context), np.array([0.3, -0.2, 0.5, 0.1, -0.4, 0.2])
    eps = 1e-6
    moved = []
    for sign in (1, -1):
        plant.SetPositions(probe, q + sign * eps * v)
        moved.append(tip.calc(probe).position)
    plant.SetPositions(probe, q)
    np.testing.assert_allclose(terms.J[3:] @ v, (moved[0] - moved[1]) / (2 * eps),
                               rtol=0, atol=1e-7)


def test_a_plugin_that_cannot_be_imported_is_one_line_naming_it(plugin_path):
    with pytest.raises(ScenarioError) as error:
        load_scenario(data="plugins: [no_such_plugin_here]\n")
    assert str(error.value) == ("plugins[0]: cannot import 'no_such_plugin_here': "
                                "No module named 'no_such_plugin_here'")
    with pytest.raises(ScenarioError, match="^plugins: expected a list$"):
        load_scenario(data="plugins: my_laws\n")


def test_a_law_whose_setting_is_taken_is_refused_and_nothing_changes(plugin_path):
    (plugin_path / "clash_law.py").write_text(
        "import trajadv_drake as ta\n\n\n@ta.register_law\nclass Clash(ta.Law):\n"
        "    name = 'clash'\n"
        "    settings = {'alpha_min': ta.setting(0.1, unit='m/s^2', doc='taken')}\n")
    with pytest.raises(ScenarioError) as error:
        load_scenario(data="plugins: [clash_law]\n")
    assert str(error.value) == (
        "plugins[0]: cannot import 'clash_law': InputError: law 'clash': its setting "
        "'alpha_min' is already a key of MethodSettings")
    assert "clash" not in ta.LAWS

    def law(name, setting):
        return type(name, (ta.Law,), {"name": name, "settings": {
            setting: ta.setting(1.0, unit="-", doc="mine")}})

    for cls, message in (
            (law("mine", "duration"), "its setting 'duration' is already a key of Scenario"),
            (law("mine", "authors_regularization"),
             "its setting 'authors_regularization' is already a setting of law 'authors'"),
            (law("paper", "paper_own"), "law 'paper' is already registered "
             "(trajadv_drake.method.core.laws.PaperLaw)")):
        with pytest.raises(InputError, match=re.escape(message)):
            ta.register_law(cls)
    assert list(ta.LAWS) == ["paper", "authors", "psi_ddot", "phase_stopping"]


def test_an_unregistered_controller_mode_names_the_registered_ones(plugin_path):
    with pytest.raises(ScenarioError, match=r"^controller.mode must be advancement, time, "
                                            r"impedance or deformation, got 'nope'$"):
        load_scenario(data="controller: {mode: nope}\n")
    with pytest.raises(ScenarioError, match=r"^controller.mode must be advancement, time, "
                                            r"impedance, deformation or joint_pd, got 'nope'$"):
        load_scenario(data="plugins: [my_pd]\ncontroller: {mode: nope}\n")


def test_a_controller_whose_name_or_section_is_taken_is_refused(plugin_path):
    use_plugins(["my_pd"])
    pd = choices.CONTROLLERS["joint_pd"]
    with pytest.raises(InputError, match=re.escape(
            "controller 'impedance' is already registered "
            "(trajadv_drake.method.controllers.choices.Impedance)")):
        ta.register_controller("impedance", pd)
    taken = type("Taken", (type(pd),), {"settings_key": "kp_linear"})()
    with pytest.raises(InputError, match=re.escape(
            "controller 'taken': controller.kp_linear is already a key of Gains")):
        ta.register_controller("taken", taken)
    assert "taken" not in ta.CONTROLLERS and "kp_linear" in fields(ta.Gains)


def test_what_a_plugin_registers_is_gone_once_it_is_unregistered(plugin_path):
    use_plugins(["my_laws", "my_pd"])
    assert "gentle_gain" in fields(Scenario) and "my_pd" in fields(ta.Gains)
    laws.unregister("gentle")
    choices.unregister_controller("joint_pd")
    assert (ROOT / PATH).read_text() == markdown()
    assert dump_scenario(Scenario()) == dump_scenario(load_scenario(data="{}"))
    assert "gentle_gain" not in dump_scenario(Scenario())


def test_the_package_root_exports_what_extending_needs():
    import trajadv_drake.method.core.laws as laws_module

    assert ta.register_law is laws_module.register is ta.register
    assert ta.register_controller is choices.register_controller
    assert ta.ControllerChoice is choices.ControllerChoice
    for name in ("Law", "Task", "TaskTerms", "setting", "AddedController", "Wiring",
                 "TaskSpaceChoice", "LAWS", "CONTROLLERS"):
        assert name in ta.__all__ and hasattr(ta, name), name


ROBOT = ("plugins: [my_robot]\nmodel: {robot: bench_arm}\nbench: {height: 1.2}\n"
         "sensor: {kind: ideal}\nduration: 1.5\n"
         "wrenches: [{start: 0.5, duration: 0.5, wrench: [5, 0, 0, 0, 0, 0]}]\n")


@pytest.fixture
def robot_path(tmp_path, monkeypatch):
    """The docs' robot module and its URDF on the Python path; afterwards,
    the registry and the scenario's keys as they were."""
    (tmp_path / "my_robot.py").write_text(example("robot"))
    shutil.copy(ROOT / "tests" / "six_joint_arm.urdf", tmp_path)
    monkeypatch.syspath_prepend(str(tmp_path))
    importlib.invalidate_caches()
    yield tmp_path
    if "bench_arm" in registry.ROBOTS:
        registry.unregister_robot("bench_arm")
    sys.modules.pop("my_robot", None)


def test_a_robot_of_ones_own_runs_from_yaml_with_its_own_section(robot_path, tmp_path):
    scenario = load_scenario(data=ROBOT)
    assert scenario.bench.height == 1.2 and scenario.standup is None
    log = ta.simulate(scenario)
    # The arm hangs from its bench: the task frame's home is the URDF's,
    # raised by the section's height (the weld's translation).
    plant = MultibodyPlant(0.0)
    Parser(plant).AddModels(str(robot_path / "six_joint_arm.urdf"))
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base"))
    plant.Finalize()
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, log["q"][0])
    tip = plant.GetFrameByName("hand").CalcPoseInWorld(context).translation()
    np.testing.assert_allclose(log["x"][0], tip + [0.0, 0.0, 1.2], atol=1e-9)
    # The push along the path helps, as on any robot.
    assert log.summary()["advancement_s"] > 0.05
    written = dump_scenario(scenario)
    assert "bench:\n  height: 1.2" in written and "standup" not in written
    assert "urdf:" not in written  # a key it does not use
    assert load_scenario(data=written) == scenario


def test_a_robot_s_section_is_refused_for_another_robot(robot_path):
    use_plugins(["my_robot"])
    with pytest.raises(ScenarioError, match="^bench is only for model.robot: bench_arm; "
                                            "this scenario's model.robot is leg$"):
        load_scenario(data="bench: {height: 1.0}\n")
    with pytest.raises(ScenarioError, match="^model.urdf does not apply to model.robot: "
                                            "bench_arm$"):
        load_scenario(data="plugins: [my_robot]\nmodel: {robot: bench_arm, urdf: x.urdf}\n")
    with pytest.raises(InputError, match="^robot 'other': the section 'bench' belongs "
                                         "to robot 'bench_arm'$"):
        ta.register_robot(ta.RobotEntry("other", "", None, section=("bench", object)))
