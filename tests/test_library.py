"""The method as a library: on a robot that is not the iCub leg, and as the README shows it.

``six_joint_arm.urdf`` (in this folder) is a 6-joint serial arm of about
3.7 kg with its base welded to the world; the task frame is its ``hand``.
Nothing in the method knows it.
"""

import re
from pathlib import Path

import numpy as np
import pytest
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import LogVectorOutput

import trajadv_drake as ta
from trajadv_drake.common.errors import InputError
from trajadv_drake.world.human import AddHuman, Push

ROOT = Path(__file__).resolve().parents[1]
ARM = Path(__file__).with_name("six_joint_arm.urdf")
HOME = [0.0, 0.5, -1.0, 0.3, 0.6, 0.2]


def run_arm(force_x: float, duration: float = 4.0):
    """The arm tracking a 5 cm, 0.1 Hz sinusoid in x; a push along x at t = 1 s.

    The arm is lighter than the leg, so its pushes are 5 N (10 N moves the
    hand 2.8 cm off the path, where the leg's foot moves 1.7 cm).

    Returns (t, psi, tracking error) sampled every control period.
    """
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlantSceneGraph(builder, time_step=0.001)
    Parser(plant).AddModels(str(ARM))
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base"))
    plant.Finalize()
    plant.SetDefaultPositions(HOME)
    hand = plant.GetFrameByName("hand")
    X_WH = hand.CalcPoseInWorld(plant.CreateDefaultContext())
    path = ta.Sinusoid(X_WH.translation(), X_WH.rotation().matrix(), axis="x",
                       amplitude=0.05, frequency=0.1)
    method = ta.AddTrajectoryAdvancement(builder, plant=plant, frame=hand,
                                         path=path)
    push = Push(start=1.0, duration=0.75,
                wrench=np.array([0, 0, 0, force_x, 0, 0]))
    human = AddHuman(builder, plant=plant, body=hand.body(), pushes=[push],
                     period=method.config.control_period)
    builder.Connect(human.GetOutputPort("wrench"), method.wrench_measured_input)
    period = method.config.control_period
    psi_log = LogVectorOutput(method.psi_output, builder, publish_period=period)
    correction_log = LogVectorOutput(method.correction_output, builder,
                                     publish_period=period)
    state_log = LogVectorOutput(plant.get_state_output_port(), builder,
                                publish_period=period)
    diagram = builder.Build()
    simulator = Simulator(diagram)
    method.latch_initial_torque(simulator.get_mutable_context())
    simulator.AdvanceTo(duration)
    context = simulator.get_context()
    t = psi_log.FindLog(context).sample_times()
    psi = psi_log.FindLog(context).data()[0]
    assert correction_log.FindLog(context).data().shape == (6, len(t))
    # The hand's position from the logged states, against x_d(psi).
    plant_context = plant.CreateDefaultContext()
    error = []
    for x, p in zip(state_log.FindLog(context).data().T, psi):
        plant.SetPositionsAndVelocities(plant_context, x)
        position = hand.CalcPoseInWorld(plant_context).translation()
        error.append(np.linalg.norm(position - path.evaluate(p).position))
    return t, psi, np.array(error)


@pytest.fixture(scope="module")
def along():
    return run_arm(+5.0)


def test_a_push_along_the_motion_advances_psi_on_another_robot(along):
    t, psi, error = along
    lead = psi - t
    assert np.abs(lead[t <= 1.0]).max() < 1e-9  # psi = t before the push
    # 0.1 s is 10 control periods, far above rounding (the leg's bound).
    assert lead[-1] > 0.1
    # Tracked throughout: within 2 cm during the push (as for the leg), and
    # within 1 mm from 2 s after it.
    assert error.max() < 0.02
    assert error[t >= 3.75].max() < 1e-3


def test_a_push_against_the_motion_is_rejected_on_another_robot():
    t, psi, error = run_arm(-5.0)
    assert np.abs(psi - t).max() < 1e-9  # psi = t: the 10 ms steps' sum
    assert error.max() < 3e-3  # as for the leg at 10 ms (test_closed_loop)


def readme_example() -> str:
    """The Python block of the README's "Use it in your own diagram" section."""
    text = (ROOT / "README.md").read_text()
    section = text.split("## Use it in your own diagram", 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_example_runs_and_advances(monkeypatch, capsys):
    monkeypatch.chdir(ROOT)
    namespace = {}
    exec(compile(readme_example(), "README.md", "exec"), namespace)
    assert namespace["lead"] > 0.1
    assert "psi - t" in capsys.readouterr().out


def test_the_package_root_exports_the_public_api():
    for name in ("AddTrajectoryAdvancement", "Config", "Gains", "ReferencePath",
                 "Sinusoid", "simulate", "TaskSpace"):
        assert hasattr(ta, name), name
    assert ta.TrajectoryAdvancement.__dataclass_fields__.keys() >= {
        "wrench_measured_input", "psi_output", "psi_dot_output"}


def test_an_unfinalized_plant_or_bad_config_is_an_input_error():
    from trajadv_drake.common.errors import InputError

    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlantSceneGraph(builder, time_step=0.001)
    Parser(plant).AddModels(str(ARM))
    frame = plant.GetFrameByName("hand")
    path = ta.Sinusoid(np.zeros(3), np.eye(3), axis="x", amplitude=0.05,
                       frequency=0.1)
    with pytest.raises(InputError, match="finalized"):
        ta.AddTrajectoryAdvancement(builder, plant=plant, frame=frame, path=path)
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base"))
    plant.Finalize()
    with pytest.raises(InputError, match="psi_dot_upper"):
        ta.AddTrajectoryAdvancement(builder, plant=plant, frame=frame, path=path,
                                    config=ta.Config(psi_dot_upper=0.5))


def test_a_method_setting_is_declared_once_and_checked_alike_from_yaml_and_python():
    """Config and Scenario share MethodSettings' fields: one default, range and
    message, whether the setting comes from a scenario's YAML or from Python."""
    import dataclasses

    from trajadv_drake.method.core.config import MethodSettings
    from trajadv_drake.runs.scenario import load_scenario

    shared = {f.name: f for f in dataclasses.fields(MethodSettings)}
    for schema in (ta.Config, ta.Scenario):
        mine = {f.name: f for f in dataclasses.fields(schema)}
        for name, f in shared.items():
            assert mine[name].metadata == f.metadata, (schema, name)
            assert mine[name].default == f.default, (schema, name)
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlantSceneGraph(builder, time_step=0.001)
    Parser(plant).AddModels(str(ARM))
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base"))
    plant.Finalize()
    frame = plant.GetFrameByName("hand")
    path = ta.Sinusoid(np.zeros(3), np.eye(3), axis="x", amplitude=0.05, frequency=0.1)
    for key, value in (("psi_dot_upper", 0.5), ("control_period", 0.0015),
                       ("control_period", 0.05), ("law", "other")):
        with pytest.raises(InputError) as from_yaml:
            load_scenario(data=f"{key}: {value}")
        with pytest.raises(InputError) as from_python:
            ta.AddTrajectoryAdvancement(builder, plant=plant, frame=frame, path=path,
                                        config=ta.Config(**{key: value}))
        assert str(from_yaml.value) == str(from_python.value), key
        assert str(from_yaml.value).startswith(f"{key} must be"), key


def _arm_plant(builder, *, weld: bool = True):
    plant, _ = AddMultibodyPlantSceneGraph(builder, time_step=0.001)
    Parser(plant).AddModels(str(ARM))
    if weld:
        plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base"))
    plant.Finalize()
    if weld:
        plant.SetDefaultPositions(HOME)
    return plant


def _hand_path(plant, offset=(0.0, 0.0, 0.0), rotation=np.eye(3)):
    X_WH = plant.GetFrameByName("hand").CalcPoseInWorld(plant.CreateDefaultContext())
    return ta.Sinusoid(X_WH.translation() + offset,
                       rotation @ X_WH.rotation().matrix(), axis="x",
                       amplitude=0.05, frequency=0.1)


def test_misuse_is_an_input_error_where_it_is_made():
    """A floating base, a frame of another plant, a path that starts away
    from the frame: InputError at AddTrajectoryAdvancement, naming the argument."""

    builder = DiagramBuilder()
    floating = _arm_plant(builder, weld=False)
    with pytest.raises(InputError, match=r"plant has a floating base \(base\)"):
        ta.AddTrajectoryAdvancement(
            builder, plant=floating, frame=floating.GetFrameByName("hand"),
            path=_hand_path(floating))
    builder = DiagramBuilder()
    plant, other = _arm_plant(builder), _arm_plant(DiagramBuilder())
    with pytest.raises(InputError, match="frame 'hand' is not a frame of plant"):
        ta.AddTrajectoryAdvancement(builder, plant=plant,
                                    frame=other.GetFrameByName("hand"),
                                    path=_hand_path(plant))
    hand = plant.GetFrameByName("hand")
    ta.AddTrajectoryAdvancement(builder, plant=plant, frame=hand,
                                path=_hand_path(plant),
                                config=ta.Config(gains=ta.Gains(task="position")))


def _initialized(path_of, *, config=None, posture=None):
    """Initializes the arm's loop with the path ``path_of(plant)``, its plant
    at ``posture`` in the Context (default: its default positions), no push."""
    from pydrake.systems.primitives import ConstantVectorSource

    builder = DiagramBuilder()
    plant = _arm_plant(builder)
    method = ta.AddTrajectoryAdvancement(
        builder, plant=plant, frame=plant.GetFrameByName("hand"),
        path=path_of(plant), config=config)
    zero = builder.AddSystem(ConstantVectorSource(np.zeros(6)))
    builder.Connect(zero.get_output_port(), method.wrench_measured_input)
    simulator = Simulator(builder.Build())
    context = simulator.get_mutable_context()
    if posture is not None:
        plant.SetPositions(plant.GetMyMutableContextFromRoot(context), posture)
    simulator.Initialize()
    return simulator, plant, method


def test_the_path_must_start_at_the_frame_in_the_context():
    """The start is checked at initialization, from the Context's posture: a
    path away from the frame there is one InputError naming the distance."""
    from pydrake.math import RotationMatrix

    with pytest.raises(InputError, match=r"^the path starts 0.03 m from frame 'hand'"):
        _initialized(lambda plant: _hand_path(plant, offset=(0, 0.03, 0)))
    turned = RotationMatrix.MakeZRotation(0.3).matrix()
    with pytest.raises(InputError, match=r"^the path starts 0.3 rad from frame 'hand'"):
        _initialized(lambda plant: _hand_path(plant, rotation=turned))
    # A position task does not track the orientation: the turned path is fine.
    _initialized(lambda plant: _hand_path(plant, rotation=turned),
                 config=ta.Config(gains=ta.Gains(task="position")))


def test_a_posture_set_in_the_context_is_the_truth():
    """The Drake idiom, ``plant.SetPositions(plant_context, q0)``: a path that
    starts at the frame's pose at q0, not at the default positions, runs,
    and the posture the null space would hold is q0."""
    q0 = np.array(HOME) + np.array([0.1, -0.2, 0.15, 0.1, -0.1, 0.2])

    def path_at_q0(plant):
        context = plant.CreateDefaultContext()
        plant.SetPositions(context, q0)
        X_WH = plant.GetFrameByName("hand").CalcPoseInWorld(context)
        return ta.Sinusoid(X_WH.translation(), X_WH.rotation().matrix(),
                           axis="x", amplitude=0.05, frequency=0.1)

    simulator, plant, method = _initialized(path_at_q0, posture=q0)
    held = method.controller.posture(
        method.controller.GetMyContextFromRoot(simulator.get_context()))
    np.testing.assert_array_equal(held, q0)
    simulator.AdvanceTo(1.0)
    context = plant.GetMyContextFromRoot(simulator.get_context())
    position = plant.GetFrameByName("hand").CalcPoseInWorld(context).translation()
    psi = method.psi_output.Eval(method.diagram.GetMyContextFromRoot(
        simulator.get_context()))[0]
    # The 400/s^2 gains track the 5 cm sinusoid within millimetres.
    assert np.linalg.norm(position - path_at_q0(plant).evaluate(psi).position) < 5e-3


def test_an_unconnected_measured_wrench_is_an_input_error_at_the_start():
    builder = DiagramBuilder()
    plant = _arm_plant(builder)
    method = ta.AddTrajectoryAdvancement(
        builder, plant=plant, frame=plant.GetFrameByName("hand"),
        path=_hand_path(plant))
    simulator = Simulator(builder.Build())
    with pytest.raises(InputError, match="^wrench_measured_input is not connected"):
        method.latch_initial_torque(simulator.get_mutable_context())
    with pytest.raises(InputError, match="^wrench_measured_input is not connected"):
        simulator.AdvanceTo(0.05)
