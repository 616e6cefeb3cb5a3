"""Minimum-jerk paths in psi: rest-to-rest quintic segments through waypoints.

On a segment from ``a`` (at ``psi_0``) to ``b`` (at ``psi_1``), with ``T =
psi_1 - psi_0`` and ``s = (psi - psi_0) / T``, the minimum-jerk curve (Flash
and Hogan 1985; the authors' ``MinimumJerkTrajectoryGenerator``) is

    x(psi) = a + (b - a) (10 s^3 - 15 s^4 + 6 s^5),

at rest (zero first and second psi-derivatives) at both ends, so a path of
such segments stops at each waypoint and a segment of zero length holds
still. ``MinimumJerkProfile`` is the vector-valued curve (any size: a CoM, a
posture); ``MinimumJerk`` is a ``path.ReferencePath`` of a position with the
orientation held, for a task whose rows are a point's (``com_task``).
"""

from __future__ import annotations

import bisect

import numpy as np

from ...common.errors import InputError
from .path import PathPoint, ReferencePath, _rotation


def _blend(s: float) -> tuple[float, float, float]:
    """The quintic ``10 s^3 - 15 s^4 + 6 s^5`` and its first two s-derivatives."""
    s2 = s * s
    return (s2 * s * (10.0 - 15.0 * s + 6.0 * s2), 30.0 * s2 * (1.0 - s) ** 2,
            60.0 * s * (1.0 - 3.0 * s + 2.0 * s2))


class MinimumJerkProfile:
    """Rest-to-rest minimum-jerk segments through ``values`` at ``breaks``.

    ``breaks`` (n, increasing from 0) and ``values`` (n x k): the curve holds
    ``values[0]`` before ``breaks[0]`` and ``values[-1]`` after the last.
    """

    def __init__(self, breaks, values, *, name: str = "minimum-jerk profile"):
        self._breaks = [float(b) for b in breaks]
        values = np.asarray(values, dtype=float)
        if values.ndim == 1:
            values = values[:, None]
        if len(self._breaks) < 1 or values.shape[0] != len(self._breaks):
            raise InputError(f"{name}: one break per value, at least one")
        if self._breaks[0] < 0.0 or any(
                b >= a for b, a in zip(self._breaks, self._breaks[1:])):
            raise InputError(f"{name}: breaks must increase from >= 0, got "
                             f"{self._breaks}")
        if not np.all(np.isfinite(values)):
            raise InputError(f"{name}: values must be finite")
        self._values = values
        self.size = values.shape[1]

    @property
    def end(self) -> float:
        return self._breaks[-1]

    def evaluate(self, psi: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(x, d_psi x, d_psi^2 x)`` at ``psi``."""
        zero = np.zeros(self.size)
        if psi <= self._breaks[0]:
            return self._values[0].copy(), zero, zero.copy()
        if psi >= self._breaks[-1]:
            return self._values[-1].copy(), zero, zero.copy()
        i = bisect.bisect_right(self._breaks, psi) - 1
        T = self._breaks[i + 1] - self._breaks[i]
        a, delta = self._values[i], self._values[i + 1] - self._values[i]
        p, dp, ddp = _blend((psi - self._breaks[i]) / T)
        return a + delta * p, delta * (dp / T), delta * (ddp / T**2)


class MinimumJerk(ReferencePath):
    """A position through waypoints along minimum-jerk segments; orientation held.

    At psi = 0 the path is at ``start`` at rest; it reaches ``positions[i]``
    at psi = ``times[i]`` (increasing, > 0), at rest, and holds the last.
    """

    def __init__(self, start, rotation, positions, times):
        positions = np.atleast_2d(np.asarray(positions, dtype=float))
        times = [float(t) for t in times]
        if positions.shape[1] != 3 or len(times) != len(positions):
            raise InputError("minimum jerk: one time per 3D point, at least one")
        if times[0] <= 0.0:
            raise InputError(f"minimum jerk: times must increase from > 0, got {times}")
        self._profile = MinimumJerkProfile(
            [0.0, *times], np.vstack([np.asarray(start, dtype=float), positions]),
            name="minimum jerk")
        self._quaternion = _rotation(rotation).ToQuaternion().wxyz()

    @property
    def end(self) -> float:
        return self._profile.end

    def evaluate(self, psi: float) -> PathPoint:
        x, dx, ddx = self._profile.evaluate(psi)
        d_psi, d_psi2 = np.zeros(6), np.zeros(6)
        d_psi[3:], d_psi2[3:] = dx, ddx
        return PathPoint(x, self._quaternion, d_psi, d_psi2)
