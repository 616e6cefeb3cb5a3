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

import yaml
from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed

from .config import TASKS, Config, Gains
from .errors import InputError
from .icub_leg import HOME


class ScenarioError(InputError):
    """A scenario that cannot be run; the message is one line naming the field."""


def _zeros6() -> list[float]:
    return [0.0] * 6


@dataclass
class ReferenceConfig:
    """The paper's 1D sinusoid about the foot's home position (EXPERIMENTS)."""

    axis: str = "x"  # world axis: x, y or z
    amplitude: float = 0.05  # m
    frequency: float = 0.1  # Hz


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
    """The foot force/torque sensor's noise model (paper order, N and N m)."""

    noise_std: list[float] = field(default_factory=_zeros6)
    bias: list[float] = field(default_factory=_zeros6)
    cutoff: float = 0.0  # Hz, first-order low-pass in the sensor; 0 = none
    compensation: str = "full"  # full, weight or none: see ft_sensor


@dataclass
class ModelConfig:
    """The robot model and its initial posture (joint order of plant.JOINTS)."""

    home: list[float] = field(default_factory=lambda: list(HOME))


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
        posture=list(scenario.model.home))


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
    _six(s.sensor.noise_std, "sensor.noise_std")
    _require(min(s.sensor.noise_std) >= 0, "sensor.noise_std",
             "must be >= 0", s.sensor.noise_std)
    _six(s.sensor.bias, "sensor.bias")
    _require(s.sensor.compensation in ("full", "weight", "none"),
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
    _require(len(s.model.home) == 6, "model.home",
             "must have 6 joint angles (rad)", s.model.home)
    _finite(s.model.home, "model.home")
    _require(s.seed >= 0, "seed", "must be >= 0", s.seed)
