"""A whole run's pushes, classified from its log: the one verdict of the table and the plots.

``trajadv reproduce`` writes it in the results table and ``trajadv run
--plot`` in the figure's legend, both from ``classify_run``, so the two
cannot disagree.
"""

from __future__ import annotations

import numpy as np

from .run_log import RunLog

ASSISTIVE = "assistive"
AGNOSTIC = "agnostic"
NO_WRENCH = "no wrench"


def both(axis: str) -> str:
    """The verdict on a push that helps in one direction of motion only."""
    return f"assistive while the reference moves +{axis}, agnostic while -{axis}"


def push_windows(log: RunLog) -> np.ndarray:
    """Samples where any human push is on."""
    return np.any(log["wrench_applied"] != 0.0, axis=1)


def motion_axis(log: RunLog) -> int:
    """The world axis shown and classified along: the sinusoid's, or the one
    a path moves most along."""
    r = log.scenario.reference
    if r.kind == "sinusoid":
        return "xyz".index(r.axis)
    return int(np.ptp(log["x_d"], axis=0).argmax())


def classify_run(log: RunLog) -> str:
    """``ASSISTIVE``, ``AGNOSTIC``, ``both(axis)`` or ``NO_WRENCH``, from the mean alpha.

    The push's samples are split by the reference's direction of motion
    along ``motion_axis``; in each part the mean alpha (which averages out
    sensor noise, so a noisy correction alone never makes a push assistive)
    is compared with the classifier's dead-band ``alpha_min``.
    """
    on = push_windows(log)
    if not on.any():
        return NO_WRENCH
    axis = motion_axis(log)
    forward = log["xdot_d"][:, axis] > 0
    kinds = {bool(log["alpha"][part].mean() > log.scenario.alpha_min)
             for part in (on & forward, on & ~forward) if part.any()}
    if kinds == {True, False}:
        return both("xyz"[axis])
    return ASSISTIVE if kinds == {True} else AGNOSTIC


def is_assistive(kind: str) -> bool:
    """Whether a verdict of ``classify_run`` has an assistive part."""
    return kind.startswith(ASSISTIVE)
