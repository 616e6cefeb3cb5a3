"""Reference paths ``x_d(psi)`` parametrized by the free parameter psi.

A path gives, at each psi, the desired pose of the task frame and its first
two derivatives with respect to psi, as 6D spatial vectors in Drake's
``[angular; linear]`` order, world-expressed. The reference system turns these
into time derivatives with eqs. trajectory-first/second-derivative; no system
knows the path's shape, so a new path (a 3D curve, an orientation profile) is
a new subclass of ``ReferencePath`` and nothing else.
"""

from __future__ import annotations

import abc
import math
from dataclasses import dataclass

import numpy as np
from pydrake.math import RotationMatrix

from .errors import InputError

AXES = {"x": 0, "y": 1, "z": 2}


# Not frozen: a frozen dataclass's __init__ costs ~1.5 us more per control step.
@dataclass(slots=True)
class PathPoint:
    """``x_d(psi)``, ``d_psi x_d`` and ``d_psi^2 x_d`` at one psi.

    ``position`` (3, p_WD) and ``quaternion`` (``[w, x, y, z]`` of R_WD) give
    the pose; the derivatives are 6-vectors ``[angular; linear]`` in world
    coordinates. Shared by the systems that read it: do not modify.
    """

    position: np.ndarray
    quaternion: np.ndarray
    d_psi: np.ndarray
    d_psi2: np.ndarray


class ReferencePath(abc.ABC):
    """A path ``psi -> x_d(psi)`` for the task frame."""

    @abc.abstractmethod
    def evaluate(self, psi: float) -> PathPoint:
        """The pose and its first two psi-derivatives at ``psi``."""


class Sinusoid(ReferencePath):
    """The paper's reference: a 1D sinusoid along a world axis, orientation held.

    ``x_d(psi) = center + amplitude * sin(2 pi frequency psi) * e_axis``.
    It starts at ``center`` with its largest speed, ``2 pi f A``, so the
    closed loop starts the foot on the reference velocity (no step at t = 0).
    """

    def __init__(self, center, rotation, *, axis: str = "x",
                 amplitude: float = 0.05, frequency: float = 0.1):
        """``center`` (3, m) and ``rotation`` (R_WD: a 3x3 array or a
        RotationMatrix) give the pose at psi = 0."""
        if axis not in AXES:
            raise InputError(f"axis must be x, y or z, got {axis!r}")
        self._center = np.array(center, dtype=float)
        if not isinstance(rotation, RotationMatrix):
            rotation = RotationMatrix(np.asarray(rotation, dtype=float))
        self._quaternion = rotation.ToQuaternion().wxyz()
        self._omega = 2.0 * np.pi * frequency
        # The constant factors of x_d, d_psi x_d and d_psi^2 x_d (the last
        # two [angular; linear], with no angular part).
        self._a = np.zeros(3)
        self._a[AXES[axis]] = amplitude
        self._a_omega = np.concatenate([np.zeros(3), self._a * self._omega])
        self._minus_a_omega2 = -self._a_omega * self._omega

    def evaluate(self, psi: float) -> PathPoint:
        phase = self._omega * psi
        sin, cos = math.sin(phase), math.cos(phase)
        return PathPoint(self._center + self._a * sin, self._quaternion,
                         self._a_omega * cos, self._minus_a_omega2 * sin)
