"""The method's settings: the gains of the controller and the advancement law's.

``Gains`` is the one gains type: the library takes it in ``Config`` and a
scenario's ``controller:`` section is loaded into it. Its 6D gains are given
as linear and angular halves, so no 6-vector order is involved; ``kp()`` and
``kd()`` assemble the diagonals in the task vector's order, Drake's
``[angular; linear]``. ``Gains.mode`` picks the controller (the paper's
or a baseline), ``Config.law`` the advancement law (``laws``).
"""


from dataclasses import dataclass, field

import numpy as np

from ..common.settings import setting

TASKS = ("pose", "position")
MODES = ("advancement", "time", "impedance")
LAWS = ("paper", "authors", "psi_ddot")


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
class Gains:
    """K_P, K_D of eq. cartesian-control-objective (diagonal) and the torque settings.

    ``task`` selects the controlled rows of the task vector: ``pose`` (6D, the
    paper's) or ``position`` (3D; the rest of the joint space is redundant and
    the postural task ``tau_0`` of eq. normal-control-torques-compact acts in
    the null space of Delta, as it also does for a 6D task on 7 joints).

    ``mode`` is the controller: ``advancement`` (the paper's: the feedback
    linearization with the classifier's correction, psi advancing),
    ``time`` (the same feedback linearization with no correction and
    ``psi = t``: the classical controller that rejects every push) or
    ``impedance`` (``impedance``: a task-space impedance on the
    time-parametrized reference, which yields to a push and returns).
    """

    mode: str = setting("advancement", doc="the controller: the paper's, or "
                        "a baseline with psi = t (feedback linearization "
                        "without the correction, or an impedance)",
                        choices=MODES)
    kp_linear: list[float] = _three(400.0, "1/s^2", "K_P of the position")
    kp_angular: list[float] = _three(400.0, "1/s^2", "K_P of the orientation")
    kd_linear: list[float] = _three(40.0, "1/s", "K_D of the position")
    kd_angular: list[float] = _three(40.0, "1/s", "K_D of the orientation")
    torque_limit: float = setting(
        20.0, unit="N m", doc="symmetric joint torque limit (the authors' code "
        "used 20)", low=0.0, low_open=True)
    task: str = setting("pose", doc="the controlled task: 6D pose (the "
                        "paper's) or 3D position", choices=TASKS)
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

    def kp(self) -> np.ndarray:
        """The diagonal of K_P, ``[angular; linear]``."""
        return np.array([*self.kp_angular, *self.kp_linear], dtype=float)

    def kd(self) -> np.ndarray:
        """The diagonal of K_D, ``[angular; linear]``."""
        return np.array([*self.kd_angular, *self.kd_linear], dtype=float)

    def rows(self) -> slice:
        """The controlled rows of a ``[angular; linear]`` task vector."""
        return slice(0, 6) if self.task == "pose" else slice(3, 6)


@dataclass
class Config:
    """Everything ``AddTrajectoryAdvancement`` needs besides the plant, frame and path."""

    control_period: float = 0.01  # s, every block of the method (the authors' Ts)
    psi_dot_upper: float = 10.0
    law: str = "paper"  # paper, authors or psi_ddot: see laws
    regularization: float = 1e-4  # m^2, see laws.advancement_rate
    authors_regularization: float = 1e-4  # (m^2/s^3)^2, see laws.authors_rate
    psi_ddot_time_constant: float = 0.05  # s, see laws.psi_ddot_rate
    alpha_min: float = 0.1  # m/s^2, the classifier's dead-band
    advance_only_when_assistive: bool = True  # see advancement.Advancement
    psi_ddot_cutoff: float = 0.0  # Hz; 0: the plain one-step-delayed difference
    gains: Gains = field(default_factory=Gains)
    # The null-space posture (rad, position order); None: the plant's default positions.
    posture: list[float] | None = None
