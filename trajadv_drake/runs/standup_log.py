"""A stand-up run's samples and its verdict.

``simulate`` runs a built stand-up (``runs.standup``) from the seated start
and samples every control period what the verdict reads (``StandupLog``);
``summarize`` gives the verdict: stood up (the CoM within ``STAND_TOL`` of
the standing CoM from some time on to the end), and if not why not
(``why_not``, one line), the seat-off time, the least CoP margin of a loaded
foot, the largest foot slip.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.analysis import Simulator

from ..common.errors import InputError
from ..robots import icub_standup
from ..robots import icub_whole_body as wb
from .standup import Standup
from .standup_help import hands_power

STAND_TOL = 0.01  # m, the CoM from the standing CoM to count as standing
LOADED = 20.0  # N, a foot carrying more is loaded (its CoP and slip count)
FELL_DROP = 0.08  # m, a CoM this far below the seated one has fallen


@dataclass
class StandupLog:
    """Samples every control period (rows), world frame."""

    time: list = field(default_factory=list)
    com: list = field(default_factory=list)
    com_d: list = field(default_factory=list)
    psi: list = field(default_factory=list)
    psi_dot: list = field(default_factory=list)
    foot_force: list = field(default_factory=list)  # 2 x 3 per row
    seat_force: list = field(default_factory=list)  # 3 per row: on both thighs
    cop_local: list = field(default_factory=list)  # 2 x 2 per row, sole frames
    sole_xy: list = field(default_factory=list)  # 2 x 2 per row
    tau: list = field(default_factory=list)
    q: list = field(default_factory=list)  # the plant's positions
    contact_wrenches: list = field(default_factory=list)
    qp_ms: list = field(default_factory=list)
    qp_ok: list = field(default_factory=list)
    hands_applied: list = field(default_factory=list)  # 12 per row, [tau; f] per hand
    hands_measured: list = field(default_factory=list)  # 12 per row, NaN: no reading
    human_power: list = field(default_factory=list)  # W, the human's at the hands
    seat_off_time: float = -1.0
    error: str | None = None

    def arrays(self) -> dict:
        out = {k: np.asarray(v) for k, v in vars(self).items() if isinstance(v, list)}
        out["seat_off_time"] = self.seat_off_time
        out["error"] = self.error
        return out


def simulate(standup: Standup, duration: float, *, sample: float = 0.01,
             simulator: Simulator | None = None, seed: int = 0) -> StandupLog:
    """Runs ``standup`` from the seated start for ``duration`` s; the samples."""
    if not duration > 0.0:
        raise InputError(f"standup.duration must be > 0 s, got {duration!r}")
    sim = simulator or Simulator(standup.diagram)
    context = sim.get_mutable_context()
    plant, ctrl = standup.plant, standup.controller
    pctx = plant.GetMyMutableContextFromRoot(context)
    plant.SetPositions(pctx, standup.plan.q_start)
    if (help := standup.help) is not None and help.noise is not None:
        help.noise.set_seed(help.noise.GetMyMutableContextFromRoot(context), seed)
    sim.Initialize()
    log = StandupLog()
    soles = [plant.GetFrameByName(f) for f in icub_standup.SOLES]
    hands = [plant.GetFrameByName(f) for f in icub_standup.HANDS]
    cctx = ctrl.GetMyContextFromRoot(context)
    lctx = standup.foot_load.GetMyContextFromRoot(context)
    tctx = standup.seat_load.GetMyContextFromRoot(context)
    mctx = standup.method.diagram.GetMyContextFromRoot(context)
    steps = int(round(duration / sample))
    for k in range(steps + 1):
        if k:
            try:
                sim.AdvanceTo(k * sample)
            except RuntimeError as error:  # the plant's solver on a non-finite torque
                log.error = f"t = {context.get_time():.3f} s: {first_sentence(error)}"
                break
        log.time.append(context.get_time())
        log.com.append(plant.CalcCenterOfMassPositionInWorld(pctx))
        log.com_d.append(standup.method.x_d_output.Eval(mctx)[4:7])
        log.psi.append(standup.method.psi_output.Eval(mctx)[0])
        log.psi_dot.append(standup.method.psi_dot_output.Eval(mctx)[0])
        force = standup.foot_load.GetOutputPort("force").Eval(lctx).reshape(2, 3)
        cop = standup.foot_load.GetOutputPort("cop").Eval(lctx).reshape(2, 3)
        local, xy = [], []
        for i, sole in enumerate(soles):
            X = sole.CalcPoseInWorld(pctx)
            local.append((X.inverse() @ cop[i])[:2] if force[i, 2] > 0 else [np.nan] * 2)
            xy.append(X.translation()[:2])
        log.foot_force.append(force)
        log.seat_force.append(standup.seat_load.GetOutputPort("force").Eval(tctx)
                              .reshape(2, 3).sum(axis=0))
        log.cop_local.append(np.array(local))
        log.sole_xy.append(np.array(xy))
        log.tau.append(ctrl.GetOutputPort("tau").Eval(cctx))
        log.q.append(plant.GetPositions(pctx))
        log.contact_wrenches.append(ctrl.GetOutputPort("contact_wrenches").Eval(cctx))
        info = ctrl.GetOutputPort("qp_info").Eval(cctx)
        log.qp_ok.append(info[0])
        log.qp_ms.append(info[1])
        if help is not None:
            applied = _eval(help.applied, context)
            log.hands_applied.append(applied)
            log.hands_measured.append(_eval(help.measured, context))
            log.human_power.append(hands_power(plant, pctx, hands, applied))
    sctx = standup.seat_off.GetMyContextFromRoot(context)
    log.seat_off_time = float(standup.seat_off.GetOutputPort("seat_off_time").Eval(sctx)[0])
    return log


def first_sentence(error: BaseException) -> str:
    """The error's first sentence (Drake's messages go on to general advice),
    or its type's name when it says nothing."""
    lines = str(error).strip().splitlines()
    if not lines:
        return type(error).__name__
    return re.split(r"(?<=[a-z0-9)])\.\s+(?=[A-Z])", lines[0])[0].rstrip(".")


def _eval(port, root_context) -> np.ndarray:  # a port of a subsystem
    return port.Eval(port.get_system().GetMyContextFromRoot(root_context))


def cop_margin(cop_local: np.ndarray, side: str) -> float:
    """Distance of a CoP (sole frame) inside the sole's sphere polygon (< 0 outside)."""
    (x0, x1), (y0, y1) = wb.SOLE_X, wb.sole_y(side)
    x, y = cop_local
    return float(min(x - x0, x1 - x, y - y0, y1 - y))


def _why_not(standup: Standup, log: StandupLog, err: np.ndarray, fell: bool) -> str:
    """Why a run did not stand up, as one line."""
    if log.error:
        return f"the simulation stopped ({log.error})"
    drop = standup.plan.com_start[2] - np.asarray(log.com)[:, 2].min()
    if fell:
        return f"fell: the CoM went {drop * 1e3:.0f} mm below the seated CoM"
    if log.seat_off_time < 0:
        return "the seat was never released"
    return (f"the CoM ended {err[-1] * 1e3:.0f} mm from the standing CoM "
            f"(at most {STAND_TOL * 1e3:g} mm counts as standing)")


def summarize(standup: Standup, log: StandupLog) -> dict:
    """The verdict of a run (see the module docstring)."""
    a = log.arrays()
    t, com = a["time"], a["com"]
    err = np.linalg.norm(com - standup.plan.com_stand, axis=1)
    outside = np.nonzero(err > STAND_TOL)[0]
    stood_from = (None if len(outside) and outside[-1] == len(t) - 1
                  else (t[outside[-1] + 1] if len(outside) else t[0]))
    loaded = a["foot_force"][:, :, 2] > LOADED
    margins = [cop_margin(a["cop_local"][k, i], side)
               for k in range(len(t)) for i, side in enumerate("lr") if loaded[k, i]]
    slip = np.linalg.norm(a["sole_xy"] - a["sole_xy"][0], axis=2)
    slip = np.where(loaded, slip, 0.0)
    legs = [i for i, a_ in enumerate(standup.plant.GetJointActuatorIndices())
            if standup.plant.get_joint_actuator(a_).joint().name()[2:] in wb.LEG]
    if log.error:
        stood_from = None
    weight = 9.81 * standup.plant.CalcTotalMass(standup.plant.CreateDefaultContext())
    fell = bool(com[:, 2].min() < standup.plan.com_start[2] - FELL_DROP)
    off = np.nonzero(t >= log.seat_off_time)[0] if log.seat_off_time >= 0 else []
    feet_share = (float(a["foot_force"][off[0] - 1, :, 2].sum() / weight)
                  if len(off) and off[0] > 0 else None)
    return {
        "stood_up": stood_from is not None,
        "fell": fell,
        "why_not": None if stood_from is not None else _why_not(standup, log, err, fell),
        "time_to_stand_s": None if stood_from is None else float(stood_from),
        "seat_off_s": None if log.seat_off_time < 0 else log.seat_off_time,
        # The weight's share on the feet at the last sample before the seat-off.
        "feet_load_at_seat_off": feet_share,
        "min_cop_margin_m": float(min(margins)) if margins else None,
        "max_foot_slip_m": float(slip.max()),
        "final_com_error_m": float(err[-1]),
        "leg_torque_rms_nm": float(np.sqrt(np.mean(a["tau"][:, legs] ** 2))),
        "qp_failures": int(np.sum(a["qp_ok"] < 0.5)),
        # The human's work at the hands (trapezoids over the samples).
        "human_work_j": (float(np.sum(0.5 * (a["human_power"][1:] + a["human_power"][:-1])
                                      * np.diff(t))) if len(a["human_power"]) else 0.0),
        "error": log.error,
    }
