"""Reference paths ``x_d(psi)`` parametrized by the free parameter psi.

A path gives, at each psi, the desired pose of the task frame and its first
two derivatives with respect to psi, as 6D spatial vectors in Drake's
``[angular; linear]`` order, world-expressed. The reference system turns these
into time derivatives with eqs. trajectory-first/second-derivative; no system
knows the path's shape, so a new path (a 3D curve, an orientation profile) is
a new subclass of ``ReferencePath`` and nothing else: ``Sinusoid`` (the
paper's) and ``ViaPoints`` (a spline through poses) are two.
"""

from __future__ import annotations

import abc
import math
from dataclasses import dataclass

import numpy as np
from pydrake.math import RotationMatrix
from pydrake.trajectories import PiecewisePolynomial, PiecewiseQuaternionSlerp

from ...common.errors import InputError

AXES = {"x": 0, "y": 1, "z": 2}


# Not frozen: a frozen dataclass's __init__ is slower, and this is made every control step.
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

    @property
    def period(self) -> float | None:
        """The psi after which the path repeats itself, or None."""
        return None

    @property
    def end(self) -> float | None:
        """The psi after which the path holds still, or None."""
        return None


class Sinusoid(ReferencePath):
    """The paper's reference: a 1D sinusoid along a world axis, orientation held.

    ``x_d(psi) = center + amplitude * sin(2 pi frequency psi) * e_axis``.
    It starts at ``center`` with its largest speed, ``2 pi f A``, so the
    closed loop starts the foot on the reference velocity (no step at t = 0).
    """

    def __init__(self, center, rotation, *, axis: str, amplitude: float,
                 frequency: float):
        """``center`` (3, m) and ``rotation`` (R_WD: a 3x3 array or a
        RotationMatrix) give the pose at psi = 0."""
        if axis not in AXES:
            raise InputError(f"axis must be x, y or z, got {axis!r}")
        self._center = np.array(center, dtype=float)
        self._quaternion = _rotation(rotation).ToQuaternion().wxyz()
        self._omega = 2.0 * np.pi * frequency
        self._period = 1.0 / frequency
        # The constant factors of x_d, d_psi x_d and d_psi^2 x_d (the last
        # two [angular; linear], with no angular part).
        self._a = np.zeros(3)
        self._a[AXES[axis]] = amplitude
        self._a_omega = np.concatenate([np.zeros(3), self._a * self._omega])
        self._minus_a_omega2 = -self._a_omega * self._omega

    @property
    def period(self) -> float:
        return self._period

    def evaluate(self, psi: float) -> PathPoint:
        phase = self._omega * psi
        sin, cos = math.sin(phase), math.cos(phase)
        return PathPoint(self._center + self._a * sin, self._quaternion,
                         self._a_omega * cos, self._minus_a_omega2 * sin)


class ViaPoints(ReferencePath):
    """A path from the start pose at rest through via points to the last, at rest.

    The position is Drake's cubic spline with continuous second derivatives
    through the start and the points, at psi = 0 and ``times``, with zero
    velocity at both ends
    (``PiecewisePolynomial.CubicWithContinuousSecondDerivatives``): the path
    starts where the frame is, at rest, so the loop starts with no step in
    the reference. The orientation goes from pose to pose along Drake's
    ``PiecewiseQuaternionSlerp``, with psi warped on each segment by a cubic
    that is at rest at both of its ends (``PiecewisePolynomial.CubicHermite``),
    so its angular velocity is zero at every point, the start included, and
    continuous. After the last point the path holds it, at rest.
    """

    def __init__(self, start, rotation, positions, times, rotations=None):
        """``start`` (3, m) and ``rotation`` (R_WD) give the pose at psi = 0;
        ``positions`` (n x 3, m, world) the points reached at psi = ``times``
        (n, increasing, > 0); ``rotations`` (n rotation matrices or
        RotationMatrix), if given, their orientations (else ``rotation`` holds)."""
        positions = np.atleast_2d(np.asarray(positions, dtype=float))
        times = [float(t) for t in times]
        if len(times) != len(positions) or not times:
            raise InputError("via points: one time per point, at least one point")
        breaks = [0.0, *times]
        if any(b >= a for b, a in zip(breaks, breaks[1:])):
            raise InputError(f"via points: times must increase from 0, got {times}")
        self._end = breaks[-1]
        samples = np.column_stack([np.asarray(start, dtype=float), positions.T])
        self._position = PiecewisePolynomial.CubicWithContinuousSecondDerivatives(
            breaks, samples, np.zeros(3), np.zeros(3))
        rotation = _rotation(rotation)
        self._quaternion = rotation.ToQuaternion().wxyz()
        self._slerp = None
        if rotations is not None:
            quaternions = [rotation.ToQuaternion()] + [
                _rotation(r).ToQuaternion() for r in rotations]
            self._slerp = PiecewiseQuaternionSlerp(breaks, quaternions)
            self._warp = PiecewisePolynomial.CubicHermite(
                breaks, np.array([breaks]), np.zeros((1, len(breaks))))

    @property
    def end(self) -> float:
        """The psi at which the path reaches its last point."""
        return self._end

    def evaluate(self, psi: float) -> PathPoint:
        d_psi = np.zeros(6)
        d_psi2 = np.zeros(6)
        if psi >= self._end:
            position = self._position.value(self._end)[:, 0]
            quaternion = (self._quaternion if self._slerp is None else
                          self._slerp.orientation(self._end).wxyz())
            return PathPoint(position, quaternion, d_psi, d_psi2)
        psi = max(psi, 0.0)
        position = self._position.value(psi)[:, 0]
        d_psi[3:] = self._position.EvalDerivative(psi, 1)[:, 0]
        d_psi2[3:] = self._position.EvalDerivative(psi, 2)[:, 0]
        quaternion = self._quaternion
        if self._slerp is not None:
            # R(s(psi)): w = w_slerp s', and d/dpsi w = w_slerp s'' (a slerp
            # turns at a constant rate within a segment).
            s = self._warp.value(psi)[0, 0]
            rate = self._slerp.angular_velocity(s)
            quaternion = self._slerp.orientation(s).wxyz()
            d_psi[:3] = rate * self._warp.EvalDerivative(psi, 1)[0, 0]
            d_psi2[:3] = rate * self._warp.EvalDerivative(psi, 2)[0, 0]
        return PathPoint(position, quaternion, d_psi, d_psi2)


def _rotation(rotation) -> RotationMatrix:
    if isinstance(rotation, RotationMatrix):
        return rotation
    return RotationMatrix(np.asarray(rotation, dtype=float))
