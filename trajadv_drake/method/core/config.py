"""The method's settings: the gains of the controller and the advancement law's.

``Gains`` is the one gains type: the library takes it in ``Config`` and a
scenario's ``controller:`` section is loaded into it. Its 6D gains are given
as linear and angular halves, so no 6-vector order is involved; ``kp()`` and
``kd()`` assemble the diagonals in the task vector's order, Drake's
``[angular; linear]``. ``Gains.mode`` picks the controller (the paper's
or a baseline), ``Config.law`` the advancement law (``laws``).

Both name a registry's entries, read whenever a setting is checked: the
laws (``laws.LAWS``) and the controllers (``controllers.CONTROLLERS``, handed
over by ``use_controllers``). Registering a law adds its settings to
``MethodSettings`` (``_follow_laws``), and registering a controller its
section to ``Gains`` (``add_section``; the built-in ``impedance`` and
``deformation`` too, when ``controllers.choices`` is imported), re-creating
the dataclasses in place (``settings.redefine``).
"""


import dataclasses
import typing
from dataclasses import dataclass, field

import numpy as np

from ...common.errors import InputError
from ...common.settings import field_names, redefine, setting, violation
from ..tasks.masks import MASKS
from .laws import LAWS, Law, law_settings, on_change

# A frame's task by the rows it constrains (``masks.MASKS``).
TASKS = tuple(MASKS)
# ``controllers.choices.CONTROLLERS`` itself, which ``choices`` hands over
# when it is made (``use_controllers``): ``Gains.mode`` names a registered
# controller, and core is below the controllers.
_controllers: dict = {}


def use_controllers(registry: dict) -> None:
    """Makes ``registry`` (the controllers by name) what ``Gains.mode`` names."""
    global _controllers
    _controllers = registry


def diagonal_setting(value: float, unit: str, doc: str, low_open: bool = True):
    """Three diagonal gains ``[x, y, z]``, each > 0 (``low_open=False``: >= 0)."""
    return setting(unit=unit, doc=doc, default_factory=lambda: [value] * 3,
                   size=3, items="diagonal gains [x, y, z]", low=0.0,
                   low_open=low_open)


@dataclass
class Gains:
    """K_P, K_D of eq. cartesian-control-objective (diagonal) and the torque settings.

    ``task`` is the mask of the task made from a frame (``FrameTask``), the
    rows it constrains: ``pose`` (6D, the paper's), ``position`` or
    ``orientation`` (3D; the rest of the joint space is redundant and the
    postural task ``tau_0`` of eq. normal-control-torques-compact acts in the
    null space of Delta, as it also does for a 6D task on 7 joints). A task
    given to ``AddTrajectoryAdvancement`` declares its own (``task.mask``).

    ``mode`` is the controller, a name of ``controllers.CONTROLLERS``:
    ``advancement`` (the paper's: the feedback linearization with the
    classifier's correction, psi advancing), ``time`` (the same feedback
    linearization with no correction and ``psi = t``: the classical
    controller that rejects every push), ``impedance`` (a task-space
    impedance on the time-parametrized reference, which yields to a push and
    returns), ``deformation`` (the same impedance on the reference deformed
    by the human's force, Losey and O'Malley's) or one registered
    (``register_controller``). Each registered choice's own settings are a
    section of these, ``controller.<its settings_key>`` (``impedance``,
    ``deformation``), added when it is registered (``add_section``).
    """

    mode: str = setting("advancement", doc="the controller: the paper's, or "
                        "one with psi = t (feedback linearization "
                        "without the correction, an impedance, or an "
                        "impedance on the trajectory the human deforms), "
                        "or a registered one",
                        choices=lambda: tuple(_controllers))
    kp_linear: list[float] = diagonal_setting(400.0, "1/s^2", "K_P of the position")
    kp_angular: list[float] = diagonal_setting(400.0, "1/s^2",
                                               "K_P of the orientation")
    kd_linear: list[float] = diagonal_setting(40.0, "1/s", "K_D of the position")
    kd_angular: list[float] = diagonal_setting(40.0, "1/s", "K_D of the orientation")
    torque_limit: float = setting(
        20.0, unit="N m", doc="symmetric joint torque limit (the authors' code "
        "used 20)", low=0.0, low_open=True)
    task: str = setting("pose", doc="the controlled task: 6D pose (the "
                        "paper's), 3D position or 3D orientation",
                        choices=TASKS)
    pinv_damping: float = setting(
        1e-6, unit="-", doc="damped pseudo-inverse, used only if Delta is not "
        "square", low=0.0)
    posture_kp: float = setting(50.0, unit="N m/rad",
                                doc="stiffness of the null-space task tau_0",
                                low=0.0)
    posture_kd: float = setting(5.0, unit="N m s/rad",
                                doc="damping of the null-space task tau_0",
                                low=0.0)

    def kp(self) -> np.ndarray:
        """The diagonal of K_P, ``[angular; linear]``."""
        return np.array([*self.kp_angular, *self.kp_linear], dtype=float)

    def kd(self) -> np.ndarray:
        """The diagonal of K_D, ``[angular; linear]``."""
        return np.array([*self.kd_angular, *self.kd_linear], dtype=float)


# s: the longest control period; the psi_ddot delay and the held torque lag by
# one period, and at 50 Hz the 400/s^2 task gains are already near their limit.
MAX_CONTROL_PERIOD = 0.02


def _with_law_settings(cls):
    """Adds every registered law's own settings (``laws.Law.settings``) to
    ``cls``'s fields, after ``regularization``."""
    fields = list(cls.__annotations__.items())
    at = [name for name, _ in fields].index("regularization") + 1
    own = law_settings()
    cls.__annotations__ = dict(fields[:at] + [(name, float) for name in own]
                               + fields[at:])
    for name, declared in own.items():
        setattr(cls, name, declared)
    return dataclass(cls)


@_with_law_settings
class MethodSettings:
    """The method's own settings, declared once (each law's own in ``laws``).

    ``Config`` (the library's) and ``runs.scenario.Scenario`` (the YAML's
    top-level keys) both are these, so each setting has one default, unit,
    range and meaning, one check (``check_settings``) and one line in
    ``docs/scenario.md``.
    """

    control_period: float = setting(
        0.01, unit="s", doc="the period of every block of the method (the "
        "authors' Ts)", low=0.0, high=MAX_CONTROL_PERIOD, low_open=True,
        rule="a whole multiple of the plant's time step")
    psi_dot_upper: float = setting(10.0, unit="-",
                                   doc="the upper limit of psi_dot", low=1.0)
    psi_dot_lower: float = setting(
        1.0, unit="-", doc="the lower limit of psi_dot; below 1 a hindering "
        "push is let through and slows the task (two-sided advancement, see "
        "laws)", low=0.0, high=1.0, low_open=True)
    law: str = setting("paper", doc="the advancement law: eq. update-rule, "
                       "the authors' (Omega f projection) or the Remark's "
                       "psi_ddot law; see laws", choices=lambda: tuple(LAWS))
    regularization: float = setting(
        1e-4, unit="m^2", doc="the paper's law's regularization, see "
        "laws.advancement_rate", low=0.0)
    advance_only_when_assistive: bool = setting(
        True, doc="apply the law only while the correction is active (false: "
        "the paper's literal law); see advancement.Advancement")
    alpha_min: float = setting(0.1, unit="m/s^2",
                               doc="the floor of the classifier's dead band "
                               "on alpha, which widens with the sensor's "
                               "stated noise", low=0.0)
    psi_ddot_cutoff: float = setting(
        0.0, unit="Hz", doc="low-pass on psi_ddot; 0: none", low=0.0)


@dataclass
class Config(MethodSettings):
    """Everything ``AddTrajectoryAdvancement`` needs besides the plant, frame and path."""

    gains: Gains = field(default_factory=Gains)
    # The null-space posture (rad, position order); None: the plant's
    # positions in the Context at initialization. A scenario gives model.home.
    posture: list[float] | None = None
    # The measured wrench's noise as the classifier reads it, after any
    # filter; it widens the classifier's dead band above alpha_min
    # (classifier.noise_band). A scenario's comes from its sensor section.
    wrench_noise_force: list[float] = setting(
        unit="N", doc="standard deviation of the reading's noise per axis",
        default_factory=lambda: [0.0] * 3, size=3, items="components "
        "[fx, fy, fz]", low=0.0)
    wrench_noise_torque: list[float] = setting(
        unit="N m", doc="standard deviation of the reading's noise per axis",
        default_factory=lambda: [0.0] * 3, size=3, items="components "
        "[tx, ty, tz]", low=0.0)

    @classmethod
    def of(cls, settings: MethodSettings, *, gains: Gains,
           posture: list[float] | None = None, **extra) -> "Config":
        """The config with ``settings``' method settings (e.g. a scenario's),
        and ``extra`` of Config's own fields."""
        return cls(**{f.name: getattr(settings, f.name)
                      for f in dataclasses.fields(MethodSettings)},
                   gains=gains, posture=posture, **extra)

    def wrench_noise(self) -> np.ndarray:
        """The reading's noise per axis, ``[torque; force]`` (Drake's order)."""
        return np.array([*self.wrench_noise_torque, *self.wrench_noise_force],
                        dtype=float)


# What a diagram is built for; every other setting of the method is a number
# in its Context (``TrajectoryAdvancement.set_config``). What of the gains a
# diagram is built for, its controller says (``ControllerChoice.structure``).
STRUCTURAL_SETTINGS = ("control_period", "law", "advance_only_when_assistive",
                       "psi_ddot_cutoff")


def numeric_settings(settings: MethodSettings) -> dict:
    """The method settings of ``settings`` that are numbers of a Context, by name."""
    return {f.name: getattr(settings, f.name)
            for f in dataclasses.fields(MethodSettings)
            if f.name not in STRUCTURAL_SETTINGS}


def control_period_violation(control_period: float, plant_time_step: float,
                             key: str = "control_period") -> str | None:
    """Why ``control_period`` cannot run on a plant stepping every
    ``plant_time_step`` (0: a continuous plant, any period), or None."""
    if plant_time_step <= 0:
        return None
    steps = control_period / plant_time_step
    if steps >= 1 - 1e-9 and abs(steps - round(steps)) < 1e-9:
        return None
    return (f"{key} must be a whole multiple of the plant's time step "
            f"({plant_time_step:g} s), got {control_period!r}")


def check_settings(config: Config, *, num_positions: int,
                   plant_time_step: float) -> None:
    """Raises InputError naming the first setting of ``config`` that cannot work.

    The same ranges and messages as a scenario's (``settings.violation``),
    then what depends on the plant; what the controller needs, its choice
    checks (``ControllerChoice.check``).
    """
    message = violation(config) or control_period_violation(
        config.control_period, plant_time_step)
    if message is None and config.posture is not None \
            and len(config.posture) != num_positions:
        message = (f"posture must have {num_positions} angles, got "
                   f"{config.posture!r}")
    if message:
        raise InputError(message)


def _follow_laws(new: Law | None, old: Law | None) -> None:
    """The method's settings follow ``laws.LAWS``: ``new``'s settings added
    (after the other laws'), ``old``'s removed; InputError for a setting
    that is already a key of them, ``Config``'s or a scenario's."""
    removed = tuple(old.settings) if old else ()
    added = dict(new.settings) if new else {}
    taken = field_names(MethodSettings)
    for name in added:
        if name in taken and name not in removed:
            raise InputError(f"law {new.name!r}: its setting {name!r} is already "
                             f"a key of {taken[name].__name__}")
    own = [name for name in MethodSettings.__annotations__
           if name in law_settings() and name not in removed]
    redefine(MethodSettings, add={name: (float, declared) for name, declared
                                  in added.items()},
             after=own[-1] if own else "regularization", remove=removed)


on_change(_follow_laws)


def add_section(key: str, schema: type) -> None:
    """Adds ``controller.<key>``, the settings ``schema`` (a dataclass of
    ``setting`` fields; its default ``schema()``), to ``Gains``; nothing if
    it is there with this schema. InputError if ``key`` is another key."""
    hints = typing.get_type_hints(Gains)
    if hints.get(key) is schema:
        return
    if not key.isidentifier() or not dataclasses.is_dataclass(schema):
        raise InputError(f"controller.{key}: a section is a dataclass under "
                         f"an identifier, got {schema!r}")
    if key in hints:
        raise InputError(f"controller.{key} is already a key of Gains "
                         f"({hints[key]!r})")
    _resolve_types(schema)
    redefine(Gains, add={key: (schema, field(default_factory=schema))})


def _resolve_types(schema: type) -> None:
    """Each field's ``type`` the class it names, in ``schema`` and the
    dataclasses it nests: Drake's YAML reads ``Field.type``, which ``from
    __future__ import annotations`` leaves a string."""
    hints = typing.get_type_hints(schema)
    for f in dataclasses.fields(schema):
        f.type = hints[f.name]
        for inner in (f.type, *typing.get_args(f.type)):
            if dataclasses.is_dataclass(inner):
                _resolve_types(inner)


def remove_section(key: str) -> None:
    """Removes ``controller.<key>`` (its controller no longer registered)."""
    redefine(Gains, remove=(key,))
