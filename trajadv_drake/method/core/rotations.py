"""Rotations on SO(3): a quaternion's matrix and the log map.

The controller's orientation error (eq. normal-control-torques-compact's
position integral, taken on SO(3)) is ``log(R_WF R_WD^T)``; these are the
two operations it needs each control step, in plain Python floats, with
Drake's ``RotationMatrix`` for the log map's axis near pi.
"""

from __future__ import annotations

import functools
import math

import numpy as np
from pydrake.math import RotationMatrix


def rotation_from_wxyz(wxyz) -> np.ndarray:
    """The rotation matrix of a (normalized here) quaternion ``[w, x, y, z]``."""
    w, x, y, z = wxyz
    s = 2.0 / (w * w + x * x + y * y + z * z)
    return np.array([
        [1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y)],
        [s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x)],
        [s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y)]])


def rotation_log(R: np.ndarray) -> np.ndarray:
    """The rotation vector ``theta * axis`` of ``R`` (the log map of SO(3))."""
    # Python floats: indexing a numpy array element by element is slower.
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = R.tolist()
    cos = min(1.0, max(-1.0, 0.5 * (r00 + r11 + r22 - 1.0)))
    theta = math.acos(cos)
    vee = [0.5 * (r21 - r12), 0.5 * (r02 - r20), 0.5 * (r10 - r01)]
    if theta < 1e-6:
        return np.array(vee)  # sin(theta) / theta = 1 to within 2e-13
    if math.pi - theta < 1e-3:
        # Near pi the skew part vanishes: let Drake find the axis.
        angle_axis = RotationMatrix(R).ToAngleAxis()
        return angle_axis.angle() * angle_axis.axis()
    scale = theta / math.sin(theta)
    return np.array([scale * e for e in vee])


@functools.lru_cache(maxsize=4)
def rotation_of(wxyz: tuple) -> np.ndarray:
    """``rotation_from_wxyz``, kept for the last few quaternions: a path that
    holds its orientation (the paper's) asks for the same one every step."""
    R = rotation_from_wxyz(wxyz)
    R.setflags(write=False)
    return R
