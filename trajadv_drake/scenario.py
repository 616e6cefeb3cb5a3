"""The scenario: every setting of one closed-loop run, loaded from YAML.

The keys are the public contract of ``docs/design.md``. Every key has a
default, so ``{}`` is a valid scenario. Loading goes through Drake's
``yaml_load_typed``; before that, the YAML is walked once against the
dataclasses so that an unknown key, a wrong type or an out-of-range value is
reported in one line that names the field, e.g. ``controller.kp[2]``.

User-facing 6-vectors are in the paper's order, ``[linear(3); angular(3)]``.
"""


import dataclasses
import math
import typing
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml
from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed
from pydrake.math import RollPitchYaw, RotationMatrix

from .config import TASKS, Config, Gains
from .errors import InputError
from .path import ReferencePath, Sinusoid, ViaPoints
from .wrench_estimation import COMPENSATIONS

REFERENCE_KINDS = ("sinusoid", "via_points")
ROBOTS = ("leg", "arm", "urdf")
SENSOR_KINDS = ("ft", "ideal")


class ScenarioError(InputError):
    """A scenario that cannot be run; the message is one line naming the field."""


def _zeros6() -> list[float]:
    return [0.0] * 6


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

    kind: str = "sinusoid"  # sinusoid or via_points
    axis: str = "x"  # world axis: x, y or z
    amplitude: float = 0.05  # m
    frequency: float = 0.1  # Hz
    points: list[list[float]] = field(default_factory=list)  # m, [dx, dy, dz] each
    times: list[float] = field(default_factory=list)  # s of psi, one per point
    orientations: list[list[float]] = field(default_factory=list)  # rad, [r, p, y]


@dataclass
class WrenchPulse:
    """One scripted human push, applied at the foot origin in world orientation.

    The magnitude follows ``sin^2`` from ``start`` to ``start + duration``: smooth
    at both ends, as the paper's Gazebo plugin wrench (Wrench Classification).
    ``duration: .inf`` with ``ramp`` > 0 gives a continuous push that ramps in.
    """

    start: float = 1.0  # s
    duration: float = 0.75  # s
    wrench: list[float] = field(default_factory=lambda: [10.0, 0, 0, 0, 0, 0])
    ramp: float = 0.0  # s; > 0 only for a continuous push (duration: .inf)


@dataclass
class SensorConfig:
    """The force/torque sensor: which, and its noise model (paper order, N and N m).

    ``kind: ft`` is the robot's F/T sensor (``model.ft_joint``'s weld), the
    distal links compensated (``compensation``, see ``wrench_estimation``).
    ``kind: ideal`` measures the human's wrench exactly as applied: no
    sensor model, noise, bias or filter.
    """

    kind: str = "ft"  # ft or ideal
    noise_std: list[float] = field(default_factory=_zeros6)
    bias: list[float] = field(default_factory=_zeros6)
    cutoff: float = 0.0  # Hz, first-order low-pass in the sensor; 0 = none
    compensation: str = "full"  # full, weight or none: see ft_sensor


@dataclass
class ModelConfig:
    """The robot and its initial posture.

    ``robot: leg`` is the paper's iCub right leg on its pole, ``arm`` iCub's
    right arm with its chest welded (``icub_leg``, ``icub_arm``). ``urdf`` is
    any URDF: ``urdf`` (a path), ``base`` (the link welded to the world, at
    the world's origin), ``frame`` (the task frame's body or frame), and
    ``ft_joint`` (a weld for ``sensor.kind: ft``; empty: no F/T sensor).
    ``home`` (rad, the plant's position order) is the initial posture and the
    null-space posture; empty: the robot's own (zero for a URDF).
    """

    robot: str = "leg"
    urdf: str = ""
    base: str = ""
    frame: str = ""
    ft_joint: str = ""
    home: list[float] = field(default_factory=list)


@dataclass
class Scenario:
    """One closed-loop run of the iCub experiment. See ``docs/design.md``."""

    duration: float = 20.0  # s of simulated time
    plant_time_step: float = 0.001  # s, the physics step of the discrete plant
    control_period: float = 0.01  # s, every block of the method; a whole multiple of plant_time_step
    psi_dot_upper: float = 10.0
    regularization: float = 1e-4  # m^2, see advancement.advancement_rate
    advance_only_when_assistive: bool = True  # see advancement.Advancement
    alpha_min: float = 0.1  # m/s^2, the classifier's dead-band
    psi_ddot_cutoff: float = 0.0  # Hz; 0 disables the psi_ddot low-pass
    reference: ReferenceConfig = field(default_factory=ReferenceConfig)
    wrenches: list[WrenchPulse] = field(default_factory=list)
    sensor: SensorConfig = field(default_factory=SensorConfig)
    controller: Gains = field(default_factory=Gains)
    model: ModelConfig = field(default_factory=ModelConfig)
    seed: int = 0


def method_config(scenario: Scenario) -> Config:
    """The settings of ``AddTrajectoryAdvancement`` that ``scenario`` gives."""
    return Config(
        control_period=scenario.control_period,
        psi_dot_upper=scenario.psi_dot_upper,
        regularization=scenario.regularization, alpha_min=scenario.alpha_min,
        advance_only_when_assistive=scenario.advance_only_when_assistive,
        psi_ddot_cutoff=scenario.psi_ddot_cutoff, gains=scenario.controller,
        posture=list(scenario.model.home) or None)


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


def control_steps(scenario: Scenario) -> int:
    """Plant steps per control period (``validate`` checks it is whole)."""
    return round(scenario.control_period / scenario.plant_time_step)


def load_scenario(path: "str | Path | None" = None, *, data: "str | None" = None
                  ) -> Scenario:
    """Loads and validates a scenario from a YAML file or string.

    Raises ScenarioError with a one-line message naming the offending field.
    """
    if path is not None:
        try:
            data = Path(path).read_text()
        except OSError as e:
            raise ScenarioError(f"cannot read scenario {path}: {e.strerror}")
    data = data if data is not None else "{}"
    try:
        tree = yaml.safe_load(data)
    except yaml.YAMLError as e:
        raise ScenarioError(f"scenario is not valid YAML: {str(e).splitlines()[0]}")
    tree = {} if tree is None else tree
    _check_types(Scenario, tree, "")
    scenario = yaml_load_typed(schema=Scenario, data=data or "{}")
    validate(scenario)
    return scenario


def dump_scenario(scenario: Scenario) -> str:
    """The scenario as YAML that ``load_scenario`` reads back unchanged."""
    return yaml_dump_typed(scenario)


def _check_types(schema, value, where: str) -> None:
    """Walks YAML data against a dataclass schema; names the first bad field."""
    if dataclasses.is_dataclass(schema):
        if not isinstance(value, dict):
            raise ScenarioError(f"{where or 'scenario'}: expected a mapping")
        hints = typing.get_type_hints(schema)
        for key, item in value.items():
            name = f"{where}.{key}" if where else str(key)
            if key not in hints:
                raise ScenarioError(f"unknown key '{name}'")
            _check_types(hints[key], item, name)
    elif typing.get_origin(schema) is list:
        if not isinstance(value, list):
            raise ScenarioError(f"{where}: expected a list")
        (item_type,) = typing.get_args(schema)
        for i, item in enumerate(value):
            _check_types(item_type, item, f"{where}[{i}]")
    elif schema is float:
        if isinstance(value, bool) or not (isinstance(value, (int, float))
                                           or _is_float_text(value)):
            raise ScenarioError(f"{where}: expected a number, got {value!r}")
    elif schema is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ScenarioError(f"{where}: expected an integer, got {value!r}")
    elif schema is bool:
        if not isinstance(value, bool):
            raise ScenarioError(f"{where}: expected true or false, got {value!r}")
    elif schema is str:
        if not isinstance(value, str):
            raise ScenarioError(f"{where}: expected a string, got {value!r}")


def _is_float_text(value) -> bool:
    """A YAML 1.2 float that PyYAML's 1.1 resolver leaves as text (``1e-4``)."""
    if not isinstance(value, str):
        return False
    try:
        float(value)
    except ValueError:
        return False
    return True


def _require(ok: bool, where: str, message: str, value) -> None:
    if not ok:
        raise ScenarioError(f"{where} {message}, got {value!r}")


def _finite(values, where: str) -> None:
    for i, v in enumerate(values):
        _require(math.isfinite(v), f"{where}[{i}]", "must be finite", v)


def _six(values, where: str) -> None:
    _require(len(values) == 6, where,
             "must have 6 components [fx, fy, fz, tx, ty, tz]", list(values))
    _finite(values, where)


def validate(s: Scenario) -> None:
    """Range checks that the types alone do not express."""
    for name in ("duration", "plant_time_step", "control_period",
                 "psi_dot_upper"):
        v = getattr(s, name)
        _require(math.isfinite(v), name, "must be finite", v)
    _require(s.duration > 0, "duration", "must be > 0 s", s.duration)
    _require(0 < s.plant_time_step <= 0.002, "plant_time_step",
             "must be in (0, 0.002] s", s.plant_time_step)
    _require(0 < s.control_period <= 0.02, "control_period",
             "must be in (0, 0.02] s", s.control_period)
    steps = s.control_period / s.plant_time_step
    _require(steps >= 1 - 1e-9 and abs(steps - round(steps)) < 1e-9,
             "control_period", "must be a whole multiple of plant_time_step "
             f"({s.plant_time_step} s)", s.control_period)
    _require(s.duration >= s.control_period, "duration",
             "must be at least one control_period", s.duration)
    _require(s.psi_dot_upper >= 1, "psi_dot_upper", "must be >= 1",
             s.psi_dot_upper)
    _require(math.isfinite(s.regularization) and s.regularization >= 0,
             "regularization", "must be finite and >= 0", s.regularization)
    _require(math.isfinite(s.alpha_min) and s.alpha_min >= 0, "alpha_min",
             "must be finite and >= 0 m/s^2", s.alpha_min)
    _require(math.isfinite(s.psi_ddot_cutoff) and s.psi_ddot_cutoff >= 0,
             "psi_ddot_cutoff", "must be finite and >= 0 Hz", s.psi_ddot_cutoff)
    r = s.reference
    _require(r.kind in REFERENCE_KINDS, "reference.kind",
             "must be sinusoid or via_points", r.kind)
    if r.kind == "via_points":
        _validate_via_points(r)
    _require(r.axis in ("x", "y", "z"), "reference.axis", "must be x, y or z",
             r.axis)
    _require(math.isfinite(r.amplitude) and r.amplitude >= 0,
             "reference.amplitude", "must be finite and >= 0 m", r.amplitude)
    _require(math.isfinite(r.frequency) and r.frequency > 0,
             "reference.frequency", "must be finite and > 0 Hz", r.frequency)
    for i, w in enumerate(s.wrenches):
        where = f"wrenches[{i}]"
        _six(w.wrench, f"{where}.wrench")
        _require(math.isfinite(w.start) and w.start >= 0, f"{where}.start",
                 "must be finite and >= 0 s", w.start)
        _require(w.duration > 0, f"{where}.duration", "must be > 0 s",
                 w.duration)
        _require(math.isfinite(w.ramp) and w.ramp >= 0, f"{where}.ramp",
                 "must be finite and >= 0 s", w.ramp)
        _require(math.isfinite(w.duration) or w.ramp > 0, f"{where}.ramp",
                 "must be > 0 s for a continuous push (duration: .inf)", w.ramp)
    _require(s.sensor.kind in SENSOR_KINDS, "sensor.kind",
             "must be ft or ideal", s.sensor.kind)
    if s.sensor.kind == "ideal":
        for name in ("noise_std", "bias"):
            _require(not any(getattr(s.sensor, name)), f"sensor.{name}",
                     "must be zero for sensor.kind: ideal",
                     getattr(s.sensor, name))
        _require(s.sensor.cutoff == 0, "sensor.cutoff",
                 "must be 0 for sensor.kind: ideal", s.sensor.cutoff)
    _six(s.sensor.noise_std, "sensor.noise_std")
    _require(min(s.sensor.noise_std) >= 0, "sensor.noise_std",
             "must be >= 0", s.sensor.noise_std)
    _six(s.sensor.bias, "sensor.bias")
    _require(s.sensor.compensation in COMPENSATIONS,
             "sensor.compensation", "must be full, weight or none",
             s.sensor.compensation)
    _require(math.isfinite(s.sensor.cutoff) and s.sensor.cutoff >= 0,
             "sensor.cutoff", "must be finite and >= 0 Hz", s.sensor.cutoff)
    c = s.controller
    for name in ("kp_linear", "kp_angular", "kd_linear", "kd_angular"):
        gains = getattr(c, name)
        _require(len(gains) == 3, f"controller.{name}",
                 "must have 3 diagonal gains [x, y, z]", gains)
        _finite(gains, f"controller.{name}")
        for i, g in enumerate(gains):
            _require(g > 0, f"controller.{name}[{i}]", "must be > 0", g)
    _require(c.task in TASKS, "controller.task", "must be pose or position",
             c.task)
    for name in ("torque_limit", "pinv_damping", "posture_kp", "posture_kd"):
        v = getattr(c, name)
        _require(math.isfinite(v) and v >= 0, f"controller.{name}",
                 "must be finite and >= 0", v)
    _require(c.torque_limit > 0, "controller.torque_limit", "must be > 0 N m",
             c.torque_limit)
    _validate_model(s.model, s.sensor)
    _finite(s.model.home, "model.home")
    _require(s.seed >= 0, "seed", "must be >= 0", s.seed)


def _validate_via_points(r: ReferenceConfig) -> None:
    _require(len(r.points) >= 1, "reference.points",
             "must list at least one point for kind: via_points", r.points)
    for i, point in enumerate(r.points):
        _require(len(point) == 3, f"reference.points[{i}]",
                 "must be [dx, dy, dz] (m)", point)
        _finite(point, f"reference.points[{i}]")
    _require(len(r.times) == len(r.points), "reference.times",
             f"must give one psi per point ({len(r.points)})", r.times)
    _finite(r.times, "reference.times")
    for i, t in enumerate(r.times):
        _require(t > (r.times[i - 1] if i else 0.0), f"reference.times[{i}]",
                 "must be > 0 and increasing", t)
    if r.orientations:
        _require(len(r.orientations) == len(r.points), "reference.orientations",
                 f"must give one [roll, pitch, yaw] per point ({len(r.points)})"
                 " or none", r.orientations)
        for i, rpy in enumerate(r.orientations):
            _require(len(rpy) == 3, f"reference.orientations[{i}]",
                     "must be [roll, pitch, yaw] (rad)", rpy)
            _finite(rpy, f"reference.orientations[{i}]")


def _validate_model(m: ModelConfig, sensor: SensorConfig) -> None:
    _require(m.robot in ROBOTS, "model.robot", "must be leg, arm or urdf",
             m.robot)
    if m.robot != "urdf":
        for name in ("urdf", "base", "frame", "ft_joint"):
            _require(not getattr(m, name), f"model.{name}",
                     "is only for model.robot: urdf", getattr(m, name))
        return
    _require(bool(m.urdf) and Path(m.urdf).is_file(), "model.urdf",
             "must be an existing URDF file", m.urdf)
    for name in ("base", "frame"):
        _require(bool(getattr(m, name)), f"model.{name}",
                 "must name a frame of the URDF for model.robot: urdf",
                 getattr(m, name))
    _require(bool(m.ft_joint) or sensor.kind == "ideal", "sensor.kind",
             "must be ideal when the URDF has no model.ft_joint", sensor.kind)
