"""The two orders of 6D spatial vectors.

Users read and write the paper's ``[linear(3); angular(3)]`` (``[fx, fy, fz,
tx, ty, tz]``, ``[vx, vy, vz, wx, wy, wz]``); Drake and the code inside use
``[angular; linear]``. Swapping the halves converts either way.
"""

from __future__ import annotations

import numpy as np


def swap_halves(vector) -> np.ndarray:
    """Swaps the two 3-halves of the last axis of a 6-vector (or array of them)."""
    vector = np.asarray(vector, dtype=float)
    return np.concatenate([vector[..., 3:], vector[..., :3]], axis=-1)


paper_to_drake = swap_halves
drake_to_paper = swap_halves
