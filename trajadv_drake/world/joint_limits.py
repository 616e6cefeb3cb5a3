"""What a run did at its joints' limits, from its logged ``q`` and ``v``.

Measured on the plant's own (URDF) limits of each one-dof joint:

- ``longest_at_stop``: the longest contiguous time a joint stayed within
  ``STOP_TOL`` of a position limit (the plant's limits are hard stops), and
  which joint;
- ``fastest_over_limit``: the largest ``|v| / v_max`` over the joints with a
  velocity limit (below ``NO_LIMIT``; iCub's torso and arms have none), and
  which joint.
"""

from __future__ import annotations

import numpy as np
from pydrake.multibody.plant import MultibodyPlant

STOP_TOL = 0.01  # rad, a joint this near a position limit rests on its stop
NO_LIMIT = 1e3  # rad/s, a velocity limit above this is none (iCub's 5e4)


def _joints(plant: MultibodyPlant):
    for index in plant.GetJointIndices():
        joint = plant.get_joint(index)
        if joint.num_positions() == 1 and joint.num_velocities() == 1:
            yield joint


def longest_at_stop(plant: MultibodyPlant, t: np.ndarray, q: np.ndarray) -> dict:
    """``{"joint": name or None, "s": time}``: the longest rest on a stop."""
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    best = {"joint": None, "s": 0.0}
    for joint in _joints(plant):
        x = q[:, joint.position_start()]
        low, high = joint.position_lower_limits()[0], joint.position_upper_limits()[0]
        at = (x - low < STOP_TOL) | (high - x < STOP_TOL)
        # The longest run of consecutive samples at the stop.
        edges = np.diff(np.concatenate([[0], at.astype(int), [0]]))
        runs = np.nonzero(edges == -1)[0] - np.nonzero(edges == 1)[0]
        longest = float(runs.max() * dt) if len(runs) else 0.0
        if longest > best["s"]:
            best = {"joint": joint.name(), "s": longest}
    return best


def fastest_over_limit(plant: MultibodyPlant, v: np.ndarray) -> dict:
    """``{"joint": name or None, "ratio": |v| / v_max}`` at its largest."""
    best = {"joint": None, "ratio": 0.0}
    for joint in _joints(plant):
        limit = joint.velocity_upper_limits()[0]
        if not limit < NO_LIMIT:
            continue
        ratio = float(np.abs(v[:, joint.velocity_start()]).max() / limit)
        if ratio > best["ratio"]:
            best = {"joint": joint.name(), "ratio": ratio}
    return best
