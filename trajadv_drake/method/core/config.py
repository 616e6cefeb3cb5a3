"""The method's settings: the gains of the controller and the advancement law's.

``Gains`` is the one gains type: the library takes it in ``Config`` and a
scenario's ``controller:`` section is loaded into it. Its 6D gains are given
as linear and angular halves, so no 6-vector order is involved; ``kp()`` and
``kd()`` assemble the diagonals in the task vector's order, Drake's
``[angular; linear]``. ``Gains.mode`` picks the controller (the paper's
or a baseline), ``Config.law`` the advancement law (``laws``).
"""


import dataclasses
from dataclasses import dataclass, field

import numpy as np

from ...common.errors import InputError
from ...common.settings import setting, violation
from ..tasks.masks import MASKS
from .laws import LAWS, law_settings

# A frame's task by the rows it constrains (``masks.MASKS``).
TASKS = tuple(MASKS)
# The controllers' names (``controllers.CONTROLLERS`` maps each to its system).
MODES = ("advancement", "time", "impedance", "deformation")


def _three(value: float, unit: str, doc: str, low_open: bool = True):
    return setting(unit=unit, doc=doc, default_factory=lambda: [value] * 3,
                   size=3, items="diagonal gains [x, y, z]", low=0.0,
                   low_open=low_open)


@dataclass
class ImpedanceGains:
    """The task-space stiffness and damping of ``mode: impedance`` (``impedance``).

    Physical units, as the wrench ``K (x_d - x) + D (xdot_d - xdot)`` at the
    task frame needs them (no inertia shaping). The defaults put the foot's
    ~2.5 kg effective mass along x at ~20 rad/s, critically damped, close to
    the feedback linearization's ``K_P = 400 / s^2``.
    """

    stiffness_linear: list[float] = _three(1000.0, "N/m", "impedance "
                                           "stiffness of the position", False)
    stiffness_angular: list[float] = _three(20.0, "N m/rad", "impedance "
                                            "stiffness of the orientation",
                                            False)
    damping_linear: list[float] = _three(100.0, "N s/m", "impedance damping "
                                         "of the position", False)
    damping_angular: list[float] = _three(1.0, "N m s/rad", "impedance "
                                          "damping of the orientation", False)

    def stiffness(self) -> np.ndarray:
        """The diagonal of K, ``[angular; linear]``."""
        return np.array([*self.stiffness_angular, *self.stiffness_linear],
                        dtype=float)

    def damping(self) -> np.ndarray:
        """The diagonal of D, ``[angular; linear]``."""
        return np.array([*self.damping_angular, *self.damping_linear],
                        dtype=float)


@dataclass
class DeformationSettings:
    """Trajectory deformation's arbitration (``mode: deformation``, ``deformation``).

    The default admittance lets a 10 N push held for 0.75 s move the next
    second of the trajectory by about 2 cm, twice the impedance's own yield
    to it, so the deformation is what the person feels.
    """

    admittance: float = setting(
        0.004, unit="m/(N s)", doc="mu of Losey and O'Malley's update: how far "
        "a newton held for a second deforms the trajectory", low=0.0)
    window: float = setting(
        1.0, unit="s", doc="how much of the future trajectory a force "
        "deforms", low=0.0, low_open=True, high=10.0,
        rule="at least four control periods")


@dataclass
class Gains:
    """K_P, K_D of eq. cartesian-control-objective (diagonal) and the torque settings.

    ``task`` is the mask of the task made from a frame (``FrameTask``), the
    rows it constrains: ``pose`` (6D, the paper's), ``position`` or
    ``orientation`` (3D; the rest of the joint space is redundant and the
    postural task ``tau_0`` of eq. normal-control-torques-compact acts in the
    null space of Delta, as it also does for a 6D task on 7 joints). A task
    given to ``AddTrajectoryAdvancement`` declares its own (``task.mask``).

    ``mode`` is the controller: ``advancement`` (the paper's: the feedback
    linearization with the classifier's correction, psi advancing),
    ``time`` (the same feedback linearization with no correction and
    ``psi = t``: the classical controller that rejects every push) or
    ``impedance`` (``impedance``: a task-space impedance on the
    time-parametrized reference, which yields to a push and returns) or
    ``deformation`` (``deformation``: the same impedance on the reference
    deformed by the human's force, Losey and O'Malley's).
    """

    mode: str = setting("advancement", doc="the controller: the paper's, or "
                        "one with psi = t (feedback linearization "
                        "without the correction, an impedance, or an "
                        "impedance on the trajectory the human deforms)",
                        choices=MODES)
    kp_linear: list[float] = _three(400.0, "1/s^2", "K_P of the position")
    kp_angular: list[float] = _three(400.0, "1/s^2", "K_P of the orientation")
    kd_linear: list[float] = _three(40.0, "1/s", "K_D of the position")
    kd_angular: list[float] = _three(40.0, "1/s", "K_D of the orientation")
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
    impedance: ImpedanceGains = field(default_factory=ImpedanceGains)
    deformation: DeformationSettings = field(default_factory=DeformationSettings)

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
                       "psi_ddot law; see laws", choices=tuple(LAWS))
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
# in its Context (``TrajectoryAdvancement.set_config``).
STRUCTURAL_SETTINGS = ("control_period", "law", "advance_only_when_assistive",
                       "psi_ddot_cutoff")
STRUCTURAL_GAINS = ("mode", "task")


def structural_gains(gains: Gains) -> Gains:
    """``gains`` with its numbers at their defaults: what a diagram is built for."""
    return Gains(**{name: getattr(gains, name) for name in STRUCTURAL_GAINS},
                 deformation=DeformationSettings(window=gains.deformation.window))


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


def deformation_violation(gains: Gains, control_period: float) -> str | None:
    """Why the deformation's window cannot hold five waypoints (four of them
    fixed, ``deformation.endpoint_constraints``), or None."""
    window = gains.deformation.window
    if gains.mode == "deformation" and window < 4 * control_period - 1e-12:
        return (f"controller.deformation.window must be at least four "
                f"control periods ({4 * control_period:g} s), got {window!r}")
    return None


def check_settings(config: Config, *, num_positions: int,
                   plant_time_step: float) -> None:
    """Raises InputError naming the first setting of ``config`` that cannot work.

    The same ranges and messages as a scenario's (``settings.violation``),
    then what depends on the plant.
    """
    message = violation(config) or control_period_violation(
        config.control_period, plant_time_step) or deformation_violation(
        config.gains, config.control_period)
    if message is None and config.posture is not None \
            and len(config.posture) != num_positions:
        message = (f"posture must have {num_positions} angles, got "
                   f"{config.posture!r}")
    if message:
        raise InputError(message)
