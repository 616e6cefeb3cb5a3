"""A stand-up's own log columns and its verdict.

``Verdict.columns`` derives, after the run, the stand-up's columns from
every run's and the recorded force plates: ``com`` and ``com_d`` (the
task's ``x`` and ``x_d``: the CoM and its reference, world), ``foot_force``
(N x 2 x 3: the measured contact force on the left and right foot, world),
``seat_force`` (N x 3: on both thighs, the seat's load), ``foot_cop``
(N x 2 x 2: each foot's centre of pressure in its sole frame, NaN without
contact), ``sole_xy`` (N x 2 x 2: the soles' positions) and
``human_power`` (N, W: the helper's at the hands).

``Verdict.summarize`` gives the verdict: stood up (the CoM within
``STAND_TOL`` of the standing CoM from some time on to the end), and if not
why not (``why_not``, one line), the seat-off (measured: from when the
seat carries nothing on) and the release that led to it (when, which rule),
its smoothness (the largest torque step, the peak vertical force over the
weight), the least CoP margin of a loaded foot, the largest foot slip, the
leg torques' RMS, the deepest contact penetration, the posture's error
RMS in each phase of the plan, the longest rest on a joint stop and the
fastest joint against its velocity limit.
"""

from __future__ import annotations

import numpy as np

from ..common.spatial import paper_to_drake
from ..method.whole_body.contact_switch import RULES
from ..world.hands_help import hands_power
from ..world.joint_limits import fastest_over_limit, longest_at_stop
from . import icub_standup
from . import icub_whole_body as wb

STAND_TOL = 0.01  # m, the CoM from the standing CoM to count as standing
LOADED = 20.0  # N, a foot carrying more is loaded (its CoP and slip count)
FELL_DROP = 0.08  # m, a CoM this far below the seated one has fallen


def cop_margin(cop_local: np.ndarray, side: str) -> float:
    """Distance of a CoP (sole frame) inside the sole's sphere polygon (< 0 outside)."""
    (x0, x1), (y0, y1) = wb.SOLE_X, wb.sole_y(side)
    x, y = cop_local
    return float(min(x - x0, x1 - x, y - y0, y1 - y))


def _off_from(t: np.ndarray, load: np.ndarray) -> float | None:
    """The first time from which ``load`` (N) is zero to the end (None: never)."""
    loaded = np.nonzero(load > 0.0)[0]
    if not len(loaded):
        return float(t[0])
    return None if loaded[-1] == len(t) - 1 else float(t[loaded[-1] + 1])


class Verdict:
    """The stand-up's columns and verdict for a plant, its plan
    (``icub_standup_world.Plan``) and its hands."""

    def __init__(self, plant, plan, hands):
        self._plant, self._plan = plant, plan
        self._com_start, self._com_stand = plan.com_start, plan.com_stand
        self._hands = hands
        self._soles = [plant.GetFrameByName(f) for f in icub_standup.SOLES]
        self._legs = [i for i, a in enumerate(plant.GetJointActuatorIndices())
                      if plant.get_joint_actuator(a).joint().name()[2:] in wb.LEG]
        self._weight = 9.81 * plant.CalcTotalMass(plant.CreateDefaultContext())

    def columns(self, arrays: dict) -> dict:
        """The stand-up's columns (see the module docstring)."""
        plant, context = self._plant, self._plant.CreateDefaultContext()
        n = len(arrays["t"])
        force = arrays["foot_force"].reshape(n, 2, 3)
        cop = arrays["foot_cop_world"].reshape(n, 2, 3)
        local, xy, power = np.empty((n, 2, 2)), np.empty((n, 2, 2)), np.empty(n)
        applied = paper_to_drake(arrays["wrench_applied"].reshape(n, -1, 6)).reshape(n, -1)
        for k in range(n):
            plant.SetPositionsAndVelocities(context, np.concatenate(
                [arrays["q"][k], arrays["v"][k]]))
            for i, sole in enumerate(self._soles):
                X = sole.CalcPoseInWorld(context)
                local[k, i] = (X.inverse() @ cop[k, i])[:2] if force[k, i, 2] > 0 else np.nan
                xy[k, i] = X.translation()[:2]
            power[k] = hands_power(plant, context, self._hands, applied[k])
        return {"com": arrays["x"], "com_d": arrays["x_d"], "foot_force": force,
                "seat_force": arrays["seat_force"].reshape(n, 2, 3).sum(axis=1),
                "foot_cop": local, "sole_xy": xy, "human_power": power}

    def summarize(self, arrays: dict, context: dict) -> dict:
        """The verdict; ``context["error"]``: why the run stopped early, or None."""
        t, com, error = arrays["t"], arrays["com"], context["error"]
        err = np.linalg.norm(com - self._com_stand, axis=1)
        outside = np.nonzero(err > STAND_TOL)[0]
        stood_from = (None if len(outside) and outside[-1] == len(t) - 1
                      else (t[outside[-1] + 1] if len(outside) else t[0]))
        if error:
            stood_from = None
        force = arrays["foot_force"]
        loaded = force[:, :, 2] > LOADED
        margins = [cop_margin(arrays["foot_cop"][k, i], side)
                   for k in range(len(t)) for i, side in enumerate("lr") if loaded[k, i]]
        slip = np.linalg.norm(arrays["sole_xy"] - arrays["sole_xy"][0], axis=2)
        slip = np.where(loaded, slip, 0.0)
        low = np.nonzero(com[:, 2] < self._com_start[2] - FELL_DROP)[0]
        # A run the physics could not finish has no verdict on a fall.
        fell = None if error else bool(len(low))
        release, rule = (float(v) for v in arrays["seat_release"][-1])
        at = np.nonzero(t >= release)[0] if release >= 0 else []
        feet_share = (float(force[at[0], :, 2].sum() / self._weight) if len(at) else None)
        seat_off = _off_from(t, arrays["seat_force"][:, 2])
        vertical = force[:, :, 2].sum(axis=1) + arrays["seat_force"][:, 2]
        power = arrays["human_power"]
        return {
            "stood_up": stood_from is not None,
            "fell": fell,
            # When the CoM first went FELL_DROP below the seated CoM.
            "fell_s": float(t[low[0]]) if fell else None,
            "why_not": (None if stood_from is not None
                        else self._why_not(com, err, fell, release, error)),
            "time_to_stand_s": None if stood_from is None else float(stood_from),
            # Measured: from when the seat carries nothing to the end.
            "seat_off_s": seat_off,
            # When the controller began to release the seat, and by which rule.
            "seat_release_s": None if release < 0 else release,
            "seat_release_rule": RULES[int(rule)],
            # The weight's share on the feet at the release's start.
            "feet_load_at_seat_off": feet_share,
            # The seat-off's smoothness: the largest change of a joint torque
            # from one logged sample (control period) to the next, and the
            # feet's and seat's vertical force over the weight at its peak.
            "max_torque_step_nm": float(np.abs(np.diff(arrays["tau"], axis=0)).max()),
            "peak_vertical_force_ratio": float(vertical.max() / self._weight),
            "min_cop_margin_m": float(min(margins)) if margins else None,
            "max_foot_slip_m": float(slip.max()),
            "final_com_error_m": float(err[-1]),
            "leg_torque_rms_nm": float(np.sqrt(np.mean(arrays["tau"][:, self._legs] ** 2))),
            "qp_failures": int(np.sum(arrays["qp_status"][:, 0] < 0.5)),
            # The deepest contact penetration over the logged samples (m).
            "max_penetration_m": float(arrays["contact_depth"].max()),
            "posture_rms_rad": self._posture_rms(arrays),
            "longest_at_stop": longest_at_stop(self._plant, t, arrays["q"]),
            "fastest_over_limit": fastest_over_limit(self._plant, arrays["v"]),
            # The human's work at the hands (trapezoids over the samples).
            "human_work_j": float(np.sum(0.5 * (power[1:] + power[:-1]) * np.diff(t))),
            "error": error,
        }

    def _posture_rms(self, arrays: dict) -> dict:
        """Per phase of the plan (by psi), the RMS over the samples and the
        actuated joints of ``q - q_ref(psi)`` (rad); None for a phase not reached."""
        p = self._plan.phases
        edges = {"balance": (0.0, p.balance), "lean": (p.balance, p.forward),
                 "transfer": (p.forward, p.seat_off), "rise": (p.seat_off, p.rise),
                 "stand": (p.rise, np.inf)}
        psi = arrays["psi"]
        joints = [self._plant.get_joint_actuator(a).joint().position_start()
                  for a in self._plant.GetJointActuatorIndices()]
        error = np.array([arrays["q"][k, joints] - self._plan.posture.evaluate(psi[k])[0]
                          for k in range(len(psi))])
        out = {}
        for name, (low, high) in edges.items():
            rows = (psi >= low) & (psi < high)
            out[name] = float(np.sqrt(np.mean(error[rows] ** 2))) if rows.any() else None
        return out

    def _why_not(self, com, err, fell: bool | None, release: float, error) -> str:
        """Why a run did not stand up, as one line."""
        if error:
            return f"the simulation stopped ({error})"
        drop = self._com_start[2] - com[:, 2].min()
        if fell:
            return f"fell: the CoM went {drop * 1e3:.0f} mm below the seated CoM"
        if release < 0:
            return "the seat was never released"
        return (f"the CoM ended {err[-1] * 1e3:.0f} mm from the standing CoM "
                f"(at most {STAND_TOL * 1e3:g} mm counts as standing)")
