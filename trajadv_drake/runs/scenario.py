"""The scenario: every setting of one closed-loop run, loaded from YAML.

The keys are the public contract of ``docs/design.md``. Every key has a
default, so ``{}`` is a valid scenario. Loading goes through Drake's
``yaml_load_typed``; before that, the YAML is walked once against the
dataclasses so that an unknown key, a wrong type or an out-of-range value is
reported in one line that names the field, e.g. ``controller.kp[2]``.

User-facing 6-vectors are in the paper's order, ``[linear(3); angular(3)]``.
"""


import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from pydrake.common.yaml import yaml_dump_typed
from pydrake.math import RollPitchYaw, RotationMatrix

from ..common.errors import InputError
from ..common.settings import setting, violation
from ..method.controllers.choices import CONTROLLERS
from ..method.core.config import Config, Gains, MethodSettings, control_period_violation
from ..method.core.path import ReferencePath, Sinusoid, ViaPoints
from ..robots import registry
from ..robots.standup_config import StandupConfig
from ..world.ft_sensor import reading_noise_std
from ..world.wrench_estimation import COMPENSATIONS
from .plugins import use_plugins
from .scenario_robot import check_sections, inapplicable, section_hooks
from .scenario_yaml import (
    ScenarioError,
    check_types,
    load_typed,
    parse_yaml,
    read_text,
    without,
)

REFERENCE_KINDS = ("sinusoid", "via_points")
SENSOR_KINDS = ("ft", "ideal")
HUMAN_MODELS = ("scripted", "spring", "recorded")


def _zeros6() -> list[float]:
    return [0.0] * 6


SIX = dict(size=6, items="components [fx, fy, fz, tx, ty, tz]")
ONLY_URDF = "only for model.robot: urdf"
PLUGINS = "importable (on the Python path); imported before the rest is read"


@dataclass
class ReferenceConfig:
    """The task frame's path, from its home pose (see ``path``).

    ``kind: sinusoid`` is the paper's 1D sinusoid about the home position
    (EXPERIMENTS): ``axis``, ``amplitude``, ``frequency``. ``kind: via_points``
    starts at the home pose at rest and passes through ``points`` (m, offsets
    from the home position along the world axes) at psi = ``times`` (s),
    coming to rest at the last, the goal. ``orientations``, if given, are the
    frame's orientation at each point: roll, pitch, yaw (rad) about the world
    axes, applied to the home orientation; else it is held.
    """

    kind: str = setting("sinusoid", doc="the path: the paper's sinusoid or "
                        "via points", choices=REFERENCE_KINDS)
    axis: str = setting("x", doc="world axis of the sinusoid",
                        choices=("x", "y", "z"))
    amplitude: float = setting(0.05, unit="m", doc="the sinusoid's amplitude",
                               low=0.0)
    frequency: float = setting(0.1, unit="Hz", doc="the sinusoid's frequency",
                               low=0.0, low_open=True)
    points: list[list[float]] = setting(
        unit="m", doc="via points, offsets from the home position",
        default_factory=list, item_size=3, items="offsets [dx, dy, dz]",
        rule="at least one for kind: via_points")
    times: list[float] = setting(
        unit="s", doc="the psi at each via point; the last is the goal",
        default_factory=list, low=0.0, low_open=True,
        rule="one per point, increasing")
    orientations: list[list[float]] = setting(
        unit="rad", doc="the frame's orientation at each via point, applied "
        "to the home orientation; none: held", default_factory=list,
        item_size=3, items="angles [roll, pitch, yaw]",
        rule="none, or one per point")


@dataclass
class WrenchPulse:
    """One scripted human push, applied at the task frame's origin in world orientation.

    The magnitude follows ``sin^2`` from ``start`` to ``start + duration``: smooth
    at both ends, as the paper's Gazebo plugin wrench (Wrench Classification).
    ``duration: .inf`` with ``ramp`` > 0 gives a continuous push that ramps in.
    """

    start: float = setting(1.0, unit="s", doc="when the push begins", low=0.0,
                           rule="< duration")
    duration: float = setting(
        0.75, unit="s", doc="how long it lasts; .inf: to the end of the run",
        low=0.0, low_open=True, finite=False)
    wrench: list[float] = setting(
        unit="N, N m", doc="the wrench at the push's peak",
        default_factory=lambda: [10.0, 0, 0, 0, 0, 0], **SIX)
    ramp: float = setting(
        0.0, unit="s", doc="ramp-in time of a continuous push", low=0.0,
        rule="> 0 when duration is .inf")


@dataclass
class HumanConfig:
    """Who pushes the task frame (``human``, ``spring_human``).

    ``model: scripted`` applies the scenario's ``wrenches``. ``model: spring``
    holds the frame through a spring-damper (``stiffness``, ``damping``) from
    ``start`` for ``duration`` s, pulling it towards where the person wants
    it: the reference path run ``speed`` times as fast from ``start`` (below
    1: slower), displaced by ``offset``, reached over ``offset_time`` along a
    minimum-jerk ramp (``spring_human``). ``model: recorded`` replays the
    measured wrenches at the interaction frames in ``recording``
    (``recorded_pull``; ``model.robot: icub``, its hands).
    """

    model: str = setting("scripted", doc="the scenario's wrenches, a "
                         "spring-damper towards the path run faster, "
                         "slower or displaced, or a recorded pull",
                         choices=HUMAN_MODELS,
                         rule="spring, recorded: no wrenches")
    recording: str = setting("", doc="the recorded pull: an .npz with t (N, s) "
                             "and wrench (N x 12: [torque; force] at each hand, "
                             "world axes)", rule="required for, and only for, "
                             "model: recorded; model.robot: icub")
    stiffness: float = setting(500.0, unit="N/m", doc="the spring's "
                               "stiffness", low=0.0)
    damping: float = setting(20.0, unit="N s/m", doc="the spring's damping",
                             low=0.0)
    speed: float = setting(1.5, unit="-", doc="how many times as fast as "
                           "the reference the person wants the path run "
                           "(below 1: slower)", low=0.0, low_open=True)
    offset: list[float] = setting(
        unit="m", doc="where the person wants the path: displaced by this, "
        "world axes", default_factory=lambda: [0.0, 0.0, 0.0], size=3,
        items="components [dx, dy, dz]")
    offset_time: float = setting(1.0, unit="s", doc="the minimum-jerk ramp "
                                 "to the offset, from start", low=0.0,
                                 low_open=True)
    start: float = setting(8.0, unit="s", doc="when the person takes hold",
                           low=0.0)
    duration: float = setting(2.0, unit="s", doc="how long they hold on",
                              low=0.0, low_open=True)


@dataclass
class SensorDropout:
    """An interval with no sensor reading (NaN), as a driver losing packets."""

    start: float = setting(1.0, unit="s", doc="when the reading is lost",
                           low=0.0, rule="< duration")
    duration: float = setting(
        0.1, unit="s", doc="for how long; .inf: to the end of the run",
        low=0.0, low_open=True, finite=False)


@dataclass
class SensorConfig:
    """The force/torque sensor: which, and its noise model (paper order, N and N m).

    ``kind: ft`` is the robot's F/T sensor (``model.ft_joint``'s weld), the
    distal links compensated (``compensation``, see ``wrench_estimation``).
    ``kind: ideal`` measures the human's wrench exactly as applied: no
    sensor model, noise, bias or filter.
    """

    kind: str = setting("ft", doc="the robot's F/T sensor, or the applied "
                        "wrench itself", choices=SENSOR_KINDS,
                        rule="ideal: noise_std, bias and cutoff zero")
    noise_std: list[float] = setting(
        unit="N, N m", doc="white noise standard deviation per axis",
        default_factory=_zeros6, low=0.0, **SIX)
    bias: list[float] = setting(unit="N, N m", doc="constant offset per axis",
                                default_factory=_zeros6, **SIX)
    cutoff: float = setting(0.0, unit="Hz",
                            doc="first-order low-pass in the sensor; 0: none",
                            low=0.0)
    compensation: str = setting(
        "full", doc="what the estimate subtracts from the weld's reaction: the "
        "distal links' inertial wrench (full), their weight only, or nothing; "
        "see wrench_estimation", choices=COMPENSATIONS)
    dropouts: list[SensorDropout] = field(default_factory=list)  # see sensor_dropouts


@dataclass
class ModelConfig:
    """The robot and its initial posture.

    ``robot: leg`` is the paper's iCub right leg on its pole, ``arm`` iCub's
    right arm with its chest welded (``icub_leg``, ``icub_arm``). ``urdf`` is
    any URDF: ``urdf`` (a path), ``base`` (the link welded to the world, at
    the world's origin), ``frame`` (the task frame's body or frame), and
    ``ft_joint`` (a weld for ``sensor.kind: ft``; empty: no F/T sensor).
    ``home`` (rad, the plant's position order) is the initial posture and the
    null-space posture; empty: the robot's own (zero for a URDF). ``variant``
    is the whole-body iCub's ``icub-models`` robot (``icub_variants``).
    """

    robot: str = setting("leg", doc="iCub's right leg (the paper's), its "
                         "right arm, the whole body standing up from a seat "
                         "(see standup), or any URDF", choices=lambda: tuple(registry.ROBOTS))
    urdf: str = setting("", doc="the URDF file",
                        rule=f"an existing file; {ONLY_URDF}")
    base: str = setting("", doc="the link welded to the world, at its origin",
                        rule=f"required and {ONLY_URDF}")
    frame: str = setting("", doc="the task frame's body or frame",
                         rule=f"required and {ONLY_URDF}")
    ft_joint: str = setting("", doc="the weld the F/T sensor reads; empty: "
                            "none", rule=f"{ONLY_URDF}; empty needs sensor.kind: ideal")
    variant: str = setting("", doc="the whole-body iCub's icub-models robot; "
                           "empty: iCubGenova04, the committed model",
                           rule="only for model.robot: icub")
    home: list[float] = setting(
        unit="rad", doc="initial and null-space posture, the plant's position "
        "order; empty: the robot's own", default_factory=list,
        rule="one angle per joint, within the joints' limits")


# s: the longest run of one simulate call; longer runs go through
# benchmarks/soak.py, which advances the simulator in chunks.
MAX_DURATION = 3600.0


@dataclass
class Scenario(MethodSettings):
    """One closed-loop run of the iCub experiment. See ``docs/design.md``.

    Its first keys are the method's (``MethodSettings``, shared with
    ``Config``); ``controller`` is the method's ``Gains`` and ``model.home``
    its null-space posture. Its ``plugins`` are imported on unpickling too.
    """

    duration: float = setting(20.0, unit="s", doc="simulated time",
                              low=0.0, low_open=True, high=MAX_DURATION,
                              rule=">= control_period")
    plant_time_step: float = setting(
        0.001, unit="s", doc="the physics step of the discrete plant",
        low=0.0, high=0.002, low_open=True)
    reference: ReferenceConfig = field(default_factory=ReferenceConfig)
    wrenches: list[WrenchPulse] = field(default_factory=list)
    human: HumanConfig = field(default_factory=HumanConfig)
    sensor: SensorConfig = field(default_factory=SensorConfig)
    controller: Gains = field(default_factory=Gains)
    model: ModelConfig = field(default_factory=ModelConfig)
    # The robots' own sections (``registry.RobotEntry.section``): None but
    # for the scenario's robot, whose is filled in (``robot_defaults``).
    standup: StandupConfig | None = None
    seed: int = setting(0, doc="seed of the sensor noise", low=0, high=2**53)
    tracking_error_warning: float = setting(
        0.05, unit="m", doc="a tracking error (the norm of x - x_d) above it is a "
        "warning in summary.json", low=0.0, low_open=True)
    plugins: list[str] = setting(
        doc="modules to import first, which may register laws and controllers "
        "(their keys then are this page's)", default_factory=list, rule=PLUGINS)

    def __setstate__(self, state: dict) -> None:
        use_plugins(state.get("plugins", []))
        self.__dict__.update(state)


registry.on_register(*section_hooks(Scenario))


def method_config(scenario: Scenario) -> Config:
    """The settings of ``AddTrajectoryAdvancement`` that ``scenario`` gives.

    The classifier's dead band follows the noise of the sensor's reading,
    its stated white noise through its low-pass at the control period.
    """
    s = scenario.sensor
    noise = reading_noise_std(s.noise_std, s.cutoff, scenario.control_period)
    return Config.of(scenario, gains=scenario.controller,
                     posture=list(scenario.model.home) or None,
                     wrench_noise_force=noise[:3].tolist(),
                     wrench_noise_torque=noise[3:].tolist())


def reference_path(reference: ReferenceConfig, X_WF) -> ReferencePath:
    """The scenario's path about the task frame's home pose ``X_WF``."""
    p_WF, R_WF = X_WF.translation(), X_WF.rotation()
    if reference.kind == "sinusoid":
        return Sinusoid(p_WF, R_WF, axis=reference.axis,
                        amplitude=reference.amplitude,
                        frequency=reference.frequency)
    rotations = [RotationMatrix(RollPitchYaw(rpy)) @ R_WF
                 for rpy in reference.orientations] or None
    return ViaPoints(p_WF, R_WF, p_WF + np.array(reference.points),
                     reference.times, rotations)


def goal_psi(reference: ReferenceConfig) -> float | None:
    """The psi at which a via-point path reaches its last point (else None)."""
    return reference.times[-1] if reference.kind == "via_points" else None


def path_span(reference: ReferenceConfig) -> float:
    """The psi range of a scenario's path worth drawing: to the goal, or a period."""
    return goal_psi(reference) or 1.0 / reference.frequency


def load_scenario(path: "str | Path | None" = None, *, data: "str | None" = None,
                  folder: "str | Path | None" = None) -> Scenario:
    """Loads and validates a scenario from a YAML file or string (neither:
    the defaults). The keys it does not give are the defaults, and its
    ``model.robot``'s reference (``robot_defaults``). ``plugins`` come first.

    Raises ScenarioError with a one-line message naming the offending field
    (or the file: unreadable, not UTF-8, not YAML, a key given twice, no
    keys at all). A relative ``model.urdf`` or ``human.recording`` in a file is relative to it;
    in ``data``, to ``folder`` (default: the current folder).
    """
    if path is not None:
        data = read_text(path, "scenario")
    if data is None:
        tree, data = {}, "{}"
    else:
        what = "scenario" if path is None else f"scenario {path}"
        tree = parse_yaml(data, what)
        if tree is None:  # empty, a comment, "~" or "---": most likely a slip
            raise ScenarioError(f"{what} has no keys (empty, a comment or "
                                "null); write {} for the defaults")
    if isinstance(tree, dict):
        use_plugins(tree.get("plugins", []))
    check_types(Scenario, tree, "")
    check_sections(tree, default_robot=ModelConfig().robot, default_mode=Gains().mode)
    scenario = load_typed(Scenario, data, robot_defaults(tree),
                          "scenario" if path is None else f"scenario {path}")
    if path is not None or folder is not None:
        resolve_paths(scenario, Path(path).parent if path is not None else Path(folder))
    validate(scenario)
    return scenario


def robot_defaults(tree: dict) -> Scenario:
    """The defaults of a scenario whose YAML is ``tree``: ``Scenario()``, with
    its ``model.robot``'s reference (``registry.RobotEntry.reference``) and
    its own section (``RobotEntry.section``) at their defaults."""
    robot = (tree.get("model") or {}).get("robot", ModelConfig().robot)
    entry = registry.ROBOTS.get(robot)
    defaults = Scenario()
    if entry is None:
        return defaults  # validate names the robot
    if entry.reference:
        defaults.reference = ReferenceConfig(**entry.reference)
    if entry.section:
        key, section = entry.section
        setattr(defaults, key, section())
    return defaults


def resolve_paths(scenario: Scenario, folder: Path) -> None:
    """Makes a relative ``model.urdf`` and ``human.recording`` relative to
    ``folder`` (the scenario file's), and absolute, so the scenario reads the
    same from anywhere."""
    for section, key in ((scenario.model, "urdf"), (scenario.human, "recording")):
        value = getattr(section, key)
        if value and not Path(value).is_absolute():
            setattr(section, key, str((folder / value).resolve()))


def dump_scenario(scenario: Scenario) -> str:
    """The scenario as YAML that ``load_scenario`` reads back unchanged: only
    what applies to its robot (``inapplicable``'s keys are left out, and
    read back as their defaults), and ``plugins`` if any."""
    drop = inapplicable(scenario)
    text = yaml_dump_typed(without(scenario, drop) if drop else scenario)
    return text if scenario.plugins else text.removesuffix("plugins: []\n")


def _require(ok: bool, where: str, message: str, value) -> None:
    if not ok:
        raise ScenarioError(f"{where} {message}, got {value!r}")


def validate(s: Scenario) -> None:
    """Each field within its ``Range`` (see ``settings``), then the rules across fields."""
    message = violation(s)
    if message:
        raise ScenarioError(message)
    message = (control_period_violation(s.control_period, s.plant_time_step)
               or CONTROLLERS[s.controller.mode].check(method_config(s)))
    if message:
        raise ScenarioError(message)
    _require(s.duration >= s.control_period, "duration",
             "must be at least one control_period", s.duration)
    if s.reference.kind == "via_points":
        _validate_via_points(s.reference)
    for i, w in enumerate(s.wrenches):
        _require(w.start < s.duration, f"wrenches[{i}].start",
                 f"must be before the end of the run (duration {s.duration:g} s)",
                 w.start)
        _require(math.isfinite(w.duration) or w.ramp > 0, f"wrenches[{i}].ramp",
                 "must be > 0 s for a continuous push (duration: .inf)", w.ramp)
    _require(s.human.model == "scripted" or not s.wrenches, "wrenches",
             f"must be empty for human.model: {s.human.model} (it is the push)",
             len(s.wrenches))
    _require((s.human.model == "recorded") == bool(s.human.recording), "human.recording",
             "is required for, and only for, human.model: recorded", s.human.recording)
    _require(s.human.model != "recorded" or s.model.robot == "icub", "human.model",
             "recorded replays at the hands: only for model.robot: icub", s.human.model)
    if s.sensor.kind == "ideal":
        for name in ("noise_std", "bias"):
            _require(not any(getattr(s.sensor, name)), f"sensor.{name}",
                     "must be zero for sensor.kind: ideal",
                     getattr(s.sensor, name))
        _require(s.sensor.cutoff == 0, "sensor.cutoff",
                 "must be 0 for sensor.kind: ideal", s.sensor.cutoff)
    for i, d in enumerate(s.sensor.dropouts):
        _require(d.start < s.duration, f"sensor.dropouts[{i}].start",
                 f"must be before the end of the run (duration {s.duration:g} s)",
                 d.start)
    entry = registry.robot_entry(s.model.robot)
    try:
        entry.controller(s.controller.mode)
    except InputError as e:
        raise ScenarioError(str(e)) from None
    message = entry.check(s) if entry.check else None
    if message:
        raise ScenarioError(message)


def _validate_via_points(r: ReferenceConfig) -> None:
    _require(len(r.points) >= 1, "reference.points",
             "must list at least one point for kind: via_points", r.points)
    _require(len(r.times) == len(r.points), "reference.times",
             f"must give one psi per point ({len(r.points)})", r.times)
    for i, t in enumerate(r.times[1:], start=1):
        _require(t > r.times[i - 1], f"reference.times[{i}]",
                 "must be increasing", t)
    if r.orientations:
        _require(len(r.orientations) == len(r.points), "reference.orientations",
                 f"must give one [roll, pitch, yaw] per point ({len(r.points)})"
                 " or none", r.orientations)


