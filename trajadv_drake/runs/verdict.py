"""A whole run's pushes, classified from its log: the one verdict of the table and the plots.

``trajadv reproduce`` writes it in the results table and ``trajadv run
--plot`` in the figure's legend, both from ``classify_run``, so the two
cannot disagree.
"""

from __future__ import annotations

import numpy as np

from ..robots.registry import robot_entry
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


def run_line(log: RunLog) -> str:
    """What ``trajadv run`` says of a run, after its folder's name: the pushes'
    verdict and psi's lead, or for a stand-up (``RobotEntry.scene``) whether
    and when it stood."""
    s = log.summary()
    if robot_entry(log.scenario.model.robot).scene == "standup":
        verdict = "stood up" if s["stood_up"] else f"did not stand up: {s['why_not']}"
        stand = "" if s["time_to_stand_s"] is None else f" at {s['time_to_stand_s']:.2f} s"
        seat = "never" if s["seat_off_s"] is None else f"{s['seat_off_s']:.2f} s"
        margin = s["min_cop_margin_m"]
        margin = "n/a" if margin is None else f"{margin * 1e3:.1f} mm"
        return (f"{verdict}{stand}, seat-off {seat}, least CoP margin {margin}, "
                f"max foot slip {s['max_foot_slip_m'] * 1e3:.2f} mm")
    advancement = round(s["advancement_s"], 4) + 0.0  # no "-0.0000"
    return (f"{classify_run(log)}, advancement {advancement:+.4f} s, psi_dot in "
            f"[{s['min_psi_dot']:.3f}, {s['max_psi_dot']:.3f}], max tracking error "
            f"{s['max_tracking_error_m'] * 1e3:.3f} mm, max |tau| {s['max_abs_tau']:.2f} N m")
