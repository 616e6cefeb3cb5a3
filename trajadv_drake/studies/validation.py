"""The authors' real iCub beside the simulation: ``trajadv validate LOG... --out D``.

Each of the authors' stand-up logs (``authors_logs``) is run again in
simulation from its own configuration (``scenario_yaml``): its timing
(``Sm.tBalancing`` and its state 2's start, the 1.5 s dwell, the smoothing
times), the feet's threshold for the seat-off, its gains, saturation,
damping of the pseudo-inverse, on the model its parameters name
(``model.variant``). Where the log had a person or a robot at the hands,
their measured wrenches are replayed there (``human.model: recorded``),
with the controller the real robot ran: the momentum correction on, psi =
t (``psi_dot_upper`` 1). ``DEPARTURES`` lists what the simulation cannot
take from the log, and why.

``signals`` puts a run on the log's footing: the CoM in the left sole's
frame at t = 0 (the authors' world), the joints and torques in their order,
the feet's vertical forces, and the state: 1 seated, 2 from the lean's
start, 3 from the seat's release (the authors': the feet become the
contacts), 4 from when the seat carries nothing (their lift). ``compare``
aligns the two at the start of state 2 and gives, each as real, simulated
and their ratio: the rise time to 90 % of the CoM's rise, the peak knee
torque, the mean joint-torque norm (over the authors' window, state 2 to
3 s into state 4); and the RMS differences of the CoM's displacement from
state 2's start, the joint angles and the torques. ``GOALS`` are the
issue's.

For a helped log, the same pull is also run with psi on (the paper's
Conclusion: ``psi_dot_upper`` 2.5, the authors' Gazebo bound) and the run
with nobody: how much sooner it stands, with what leg torque.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydrake.systems.framework import DiagramBuilder

from ..common.errors import InputError
from ..robots import icub_seated, icub_variants
from ..robots import icub_whole_body as wb
from ..runs.closed_loop import simulate
from ..runs.scenario import load_scenario
from ..world.recorded_pull import write_recording
from .authors_logs import JOINTS, AuthorsLog, read_extract, read_log

# What the simulated run cannot take from the log, and why.
DEPARTURES = {
    "kd_com": "their Gain.KD_COM is 0: the real robot's joint friction damps the "
              "CoM; the model has none, and with 0 the CoM rings and ends off the "
              "standing CoM with its CoP on the sole's edge: 2 sqrt(KP_COM) here",
    "seat_height": "not in the log: their chair's top, 0.2075 m",
    "friction": "their torsional friction, 1/150 m, is the project's contact model's "
                "1/75 m; their forceFrictionCoefficient and fZmin (10 N) are taken",
    "posture": "the project's plan (seated, lean and standing postures, CoM path); "
               "the log's timing, thresholds and gains",
}
SEAT_HEIGHT = 0.2075  # m, their chair's top
DWELL = 1.5  # s, the least time in their state 2 (stateMachineStandup.m)
# A minimum jerk's 90 % (10 s^3 - 15 s^4 + 6 s^5 = 0.9) is at this share of its
# duration; the authors' generator reaches 90 % of a step at its smoothing
# time (their logged CoM reference: 2.0 s after state 4's start for 2 s).
MINIMUM_JERK_90 = 0.7534
ADVANCING_BOUND = 2.5  # psi_dot_upper with psi on: their Gazebo mode's bound
KNEES = [JOINTS.index(n) for n in ("l_knee", "r_knee")]
LEGS = [i for i, n in enumerate(JOINTS) if n[2:] in wb.LEG]
GOALS = {"com_rms_m": 0.015, "rise_time_ratio": 0.10, "peak_knee_ratio": 0.25}
AFTER_LIFT = 3.0  # s: the authors' effort window ends this long into state 4
RUNS = ("replay", "advanced", "nobody")


def helped(log: AuthorsLog) -> bool:
    """Whether a person or a robot held the hands in ``log``'s run."""
    return bool(log.config.get("USING_HUMAN_ASSISTANT")
                or log.config.get("USING_ROBOT_ASSISTANT"))


def _variant(log: AuthorsLog) -> str:
    robot = log.config.get("robot", "")
    return "" if robot in ("", "iCubGenova04") else robot


def scenario_yaml(log: AuthorsLog, recording: Path | None, psi_dot_upper: float) -> str:
    """The simulated run of ``log`` (YAML): its timing, thresholds and gains,
    a recorded pull at the hands if ``recording``, psi bounded by ``psi_dot_upper``."""
    c = log.config
    start = log.state_start(2)
    if start is None:
        raise InputError(f"{log.name}: the log never enters state 2 (the lean)")
    smoothing = c["smoothingTimeCoM_Joints"]
    unload = smoothing[2] or c["smoothingTimeCoM"]  # their 0: the CoM's smoothing
    # The lean until the dwell's end (the feet's load is over the threshold
    # by then), the transfer as their state 3's least time, the rise a
    # minimum jerk at 90 % when their generator is (its smoothing time).
    phases = [DWELL, unload, round(smoothing[3] / MINIMUM_JERK_90, 4)]
    load = c["wrench_thresholdContactLFoot"][1] + c["wrench_thresholdContactRFoot"][1]
    kp = c["KP_COM"][1][0]
    human = ("" if recording is None else
             f"human: {{model: recorded, recording: {str(recording)!r}}}\n")
    return (f"duration: {round(float(log.t[-1]), 6)}\n"
            f"psi_dot_upper: {psi_dot_upper}\n"
            "control_period: 0.01\n"
            f"model: {{robot: icub, variant: {_variant(log)!r}}}\n"
            f"standup: {{seat_height: {SEAT_HEIGHT}, start: {round(start, 6)}, "
            f"rise_time: {round(sum(phases), 4)}, phases: {phases}, seat_off_load: {load}, "
            f"seat_off_dwell: {DWELL}, unload_time: {unload}, "
            f"friction: {c['forceFrictionCoefficient']}}}\n"
            "controller:\n  mode: advancement\n  momentum:\n"
            f"    kp_com: {kp}\n    kd_com: {round(2 * math.sqrt(kp), 3)}\n"
            f"    kd_angular: {c['KD_AngularMomentum']}\n"
            f"    ki_angular: {c['KP_AngularMomentum']}\n"
            f"    torque_limit: {c['Sat.torque']}\n"
            f"    pinv_damping: {c['Reg.pinvDamp']}\n" + human)


def recording_of(log: AuthorsLog) -> tuple[np.ndarray, np.ndarray]:
    """The hands' logged wrenches as a recording: t and N x 12 (left, right).

    The log's are at ``*_hand_dh_frame``, oriented as the left sole at t =
    0, which is the simulation's world orientation (the soles lie flat).
    """
    return log.t, log.hands.reshape(len(log.t), 12)


@dataclass
class Signals:
    """A run on the log's footing (see the module docstring): N samples."""

    t: np.ndarray
    state: np.ndarray
    com: np.ndarray
    com_d: np.ndarray
    q: np.ndarray
    tau: np.ndarray
    feet_fz: np.ndarray

    def state_start(self, state: int) -> float | None:
        at = np.nonzero(self.state >= state)[0]
        return float(self.t[at[0]]) if len(at) else None


def real_signals(log: AuthorsLog) -> Signals:
    """The log's signals (the feet's F_z: whole-body dynamics' estimate)."""
    return Signals(log.t, log.state, log.com, log.com_d, log.q, log.tau, log.feet[:, :, 5])


class _Footing:
    """The model's joint positions and left sole, to put a run on the log's footing."""

    def __init__(self, variant: str):
        plant = icub_seated.add_standup_plant(
            DiagramBuilder(), SEAT_HEIGHT, model_file=icub_variants.variant_model(variant))
        plant.Finalize()
        self.plant = plant
        self.columns = [plant.GetJointByName(n).position_start() for n in JOINTS]

    def sole(self, q0: np.ndarray):
        ctx = self.plant.CreateDefaultContext()
        self.plant.SetPositions(ctx, q0)
        return self.plant.GetFrameByName("l_sole").CalcPoseInWorld(ctx)

    def seated(self, joints: np.ndarray, q0: np.ndarray | None = None) -> dict:
        """Where the seated posture puts the pelvis, the right sole and the
        thighs' contact frames, in the left sole's frame: ``joints`` (23, the
        log's order) on ``q0``'s base (None: the left sole at the origin)."""
        plant = self.plant
        ctx = plant.CreateDefaultContext()
        q = np.zeros(plant.num_positions()) if q0 is None else q0.copy()
        if q0 is None:
            q[plant.GetBodyByName(wb.BASE).floating_positions_start()] = 1.0
        q[self.columns] = joints
        plant.SetPositions(ctx, q)
        X_SW = plant.GetFrameByName("l_sole").CalcPoseInWorld(ctx).inverse()

        def pose(name):
            return X_SW @ plant.GetFrameByName(name).CalcPoseInWorld(ctx)

        def yaw(X):
            return math.degrees(math.atan2(X.rotation().matrix()[1, 0],
                                           X.rotation().matrix()[0, 0]))

        pelvis, right = pose(wb.BASE), pose("r_sole")
        # The pelvis faces along its frame's -x (iCub's root_link).
        return {"pelvis_yaw_deg": (yaw(pelvis) + 360.0) % 360.0 - 180.0,
                "r_sole_yaw_deg": yaw(right), "r_sole_xy_m": right.translation()[:2].tolist(),
                "thigh_z_m": [float(pose(f"{s}_upper_leg_contact").translation()[2])
                              for s in "lr"]}


def sim_signals(arrays: dict, summary: dict, footing: _Footing, start: float) -> Signals:
    """A simulated run's log arrays on the log's footing (``start``: its lean's)."""
    t = arrays["t"]
    X_WS = footing.sole(arrays["q"][0])
    R_SW = X_WS.inverse().rotation().matrix()
    com, com_d = ((R_SW @ (arrays[k] - X_WS.translation()).T).T for k in ("com", "com_d"))
    state = np.ones(len(t), dtype=int)
    state[t >= start - 1e-9] = 2
    for s, key in ((3, "seat_release_s"), (4, "seat_off_s")):
        if summary.get(key) is not None:
            state[t >= summary[key] - 1e-9] = s
    return Signals(t, state, com, com_d, arrays["q"][:, footing.columns], arrays["tau"],
                   arrays["foot_force"][:, :, 2])


def rise_time(s: Signals, desired: bool = False) -> float | None:
    """From state 2's start to 90 % of the CoM's rise (the last 0.5 s's mean
    height); ``desired``: of the controller's CoM reference."""
    t2 = s.state_start(2)
    i2 = int(np.searchsorted(s.t, t2 - 1e-9))
    z = (s.com_d if desired else s.com)[:, 2]
    rise = z[s.t >= s.t[-1] - 0.5].mean() - z[i2]
    if rise <= 0.0:
        return None
    above = np.nonzero(z[i2:] >= z[i2] + 0.9 * rise)[0]
    return float(s.t[i2 + above[0]] - t2)


def _window(s: Signals) -> np.ndarray:
    t2, t4 = s.state_start(2), s.state_start(4)
    end = s.t[-1] if t4 is None else t4 + AFTER_LIFT
    return (s.t >= t2 - 1e-9) & (s.t <= end + 1e-9)


def figures(s: Signals) -> dict:
    """The CoM's way forward from state 2's start to state 3's (``lean_m``)
    and to the end (``forward_m``); the rise time, of the CoM and of its
    reference; the peak knee torque, the mean joint-torque norm, the legs'
    torque RMS; state 3's start from state 2's."""
    window = _window(s)
    t3 = s.state_start(3)
    i2, i3 = (int(np.searchsorted(s.t, t - 1e-9)) for t in (s.state_start(2), t3 or s.t[-1]))
    return {"lean_m": float(s.com[i3, 0] - s.com[i2, 0]),
            "forward_m": float(s.com[-1, 0] - s.com[i2, 0]),
            "rise_time_s": rise_time(s),
            "desired_rise_time_s": rise_time(s, desired=True),
            "peak_knee_nm": float(np.abs(s.tau[window][:, KNEES]).max()),
            "mean_torque_norm_nm": float(np.linalg.norm(s.tau[window], axis=1).mean()),
            "leg_torque_rms_nm": float(np.sqrt(np.mean(s.tau[window][:, LEGS] ** 2))),
            "state3_s": None if t3 is None else t3 - s.state_start(2)}


def _on(grid: np.ndarray, s: Signals, values: np.ndarray) -> np.ndarray:
    """``values`` of ``s`` at ``grid`` (s from state 2's start), linearly."""
    t = s.t - s.state_start(2)
    return np.stack([np.interp(grid, t, v) for v in values.T], axis=1)


def differences(real: Signals, sim: Signals) -> dict:
    """RMS differences from state 2's start to the end of the shorter run."""
    end = min(real.t[-1] - real.state_start(2), sim.t[-1] - sim.state_start(2))
    grid = real.t[(real.t >= real.state_start(2)) & (real.t - real.state_start(2) <= end)]
    grid = grid - real.state_start(2)

    def rms(a, b):
        return float(np.sqrt(np.mean(np.sum((a - b) ** 2, axis=1))))

    c_real, c_sim = _on(grid, real, real.com), _on(grid, sim, sim.com)
    c_real, c_sim = c_real - c_real[0], c_sim - c_sim[0]
    return {"com_rms_m": rms(c_real, c_sim),
            "com_rms_xyz_m": np.sqrt(np.mean((c_real - c_sim) ** 2, axis=0)).tolist(),
            "com_offset_m": (_on(np.zeros(1), sim, sim.com)
                             - _on(np.zeros(1), real, real.com))[0].tolist(),
            "joints_rms_rad": rms(_on(grid, real, real.q), _on(grid, sim, sim.q))
            / math.sqrt(len(JOINTS)),
            "torques_rms_nm": rms(_on(grid, real, real.tau), _on(grid, sim, sim.tau))
            / math.sqrt(len(JOINTS))}


def compare(real: Signals, sim: Signals) -> dict:
    """``figures`` real, simulated and their ratio, with ``differences``."""
    r, s = figures(real), figures(sim)
    out = {k: {"real": r[k], "sim": s[k],
               "ratio": None if r[k] in (None, 0) or s[k] is None else s[k] / r[k]}
           for k in r}
    return out | differences(real, sim)


def goals(result: dict) -> dict:
    """Each goal (``GOALS``), its value and whether it holds."""
    rise, knee = result["rise_time_s"]["ratio"], result["peak_knee_nm"]["ratio"]
    return {"com_rms_m": {"value": result["com_rms_m"], "at_most": GOALS["com_rms_m"],
                          "holds": result["com_rms_m"] <= GOALS["com_rms_m"]},
            "rise_time_ratio": {"value": rise, "within": GOALS["rise_time_ratio"],
                                "holds": rise is not None
                                and abs(rise - 1) <= GOALS["rise_time_ratio"]},
            "peak_knee_ratio": {"value": knee, "within": GOALS["peak_knee_ratio"],
                                "holds": abs(knee - 1) <= GOALS["peak_knee_ratio"]}}


def read_logs(paths) -> list[AuthorsLog]:
    """The authors' logs at ``paths``: .mat files, or extract folders (all their logs)."""
    logs = []
    for p in map(Path, paths):
        logs.extend(read_extract(p) if p.is_dir() else [read_log(p)])
    if not logs:
        raise InputError("validate needs at least one log")
    names = [log.name for log in logs]
    if len(set(names)) != len(names):
        raise InputError(f"two logs have the same name: {sorted(names)}")
    return logs


def condition_of(log: AuthorsLog) -> str:
    """The log's condition: its folder (normal, pHRI1-help, ...)."""
    return log.name.split("/")[0]


def run_log(log: AuthorsLog, folder: Path, footing: _Footing) -> dict:
    """``log`` simulated (and, helped, with psi on and with nobody): its entry
    of ``validation.json``, the runs' ``Signals`` in ``"signals"``."""
    real = real_signals(log)
    recording = None
    if helped(log):
        recording = folder / f"{log.name.replace('/', '_')}_pull.npz"
        write_recording(recording, *recording_of(log))
    plans = {"replay": (recording, 1.0)}
    if recording is not None:
        plans |= {"advanced": (recording, ADVANCING_BOUND), "nobody": (None, 1.0)}
    entry = {"name": log.name, "condition": condition_of(log),
             "robot": log.config.get("robot") or "iCubGenova04", "helped": recording is not None}
    signals = {"real": real}
    for run, (pull, bound) in plans.items():
        text = scenario_yaml(log, pull, bound)
        # The file beside its recording reads it from there.
        (folder / f"{log.name.replace('/', '_')}_{run}.yaml").write_text(
            text if pull is None else scenario_yaml(log, Path(pull.name), bound))
        sim = simulate(load_scenario(data=text))
        summary = sim.summary()
        signals[run] = sim_signals(sim.arrays, summary, footing, log.state_start(2))
        if run == "advanced":
            entry["psi_lead"] = (sim["t"], sim["psi"] - sim["t"])
        entry[run] = {"stood_up": summary["stood_up"], "fell": summary["fell"],
                      "fell_s": summary["fell_s"],
                      "advancement_s": summary["advancement_s"],
                      "max_psi_dot": summary["max_psi_dot"],
                      "time_to_stand_s": summary["time_to_stand_s"],
                      "peak_hand_force_n": float(np.abs(
                          sim["wrench_applied"].reshape(-1, 2, 6)[:, :, :3]).max())}
        entry[run] |= {"compare": compare(real, signals[run])}
    entry["goals"] = goals(entry["replay"]["compare"])
    q0 = sim.arrays["q"][0]
    entry["seated"] = {"real": footing.seated(log.q[0]),
                       "sim": footing.seated(q0[footing.columns], q0)}
    entry["real_peak_hand_force_n"] = float(np.abs(log.hands[:, :, 3:]).max())
    entry["signals"] = signals
    return entry


def _mean(values):
    values = [v for v in values if v is not None]
    return float(np.mean(values)) if values else None


# Changes no larger than these have no sign: a sample of the rise time
# (the logs' 10 ms), 1 % of the torque norm.
RESOLUTION = {"rise_time_s": 0.0101, "mean_torque_norm_nm": 0.01}
FIGURES = ("lean_m", "forward_m", "rise_time_s", "desired_rise_time_s", "peak_knee_nm",
           "mean_torque_norm_nm", "leg_torque_rms_nm")


def summarize(entries: list[dict]) -> dict:
    """Per condition: the mean of each figure, real and simulated, over the
    trials whose simulation stood (``fell`` counts the others); and the sign
    of each help's change against ``normal``, real against simulated."""
    conditions: dict = {}
    for e in entries:
        conditions.setdefault(e["condition"], []).append(e)
    table = {}
    for name, trials in conditions.items():
        group = [g for g in trials if g["replay"]["stood_up"]]  # a fall's figures aside
        table[name] = {k: {side: _mean([g["replay"]["compare"][k][side] for g in group])
                           for side in ("real", "sim")} for k in FIGURES}
        table[name]["com_rms_m"] = _mean([g["replay"]["compare"]["com_rms_m"] for g in group])
        table[name]["trials"] = len(trials)
        table[name]["fell"] = sum(bool(g["replay"]["fell"]) for g in trials)
    signs = {}
    normal = table.get("normal")
    for name in table if normal else ():
        if name == "normal":
            continue
        signs[name] = {k: {side: change_sign(table[name][k][side], normal[k][side], k)
                           for side in ("real", "sim")} for k in RESOLUTION}
        for k in signs[name]:
            signs[name][k]["same"] = signs[name][k]["real"] == signs[name][k]["sim"]
    return {"conditions": table, "signs": signs}


def change_sign(value: float | None, normal: float | None, figure: str) -> float | None:
    """The sign of ``value - normal``: 0 within ``RESOLUTION`` (None if either is)."""
    if value is None or normal is None:
        return None
    change = value - normal
    res = RESOLUTION[figure] * (abs(normal) if figure.endswith("_nm") else 1.0)
    return 0.0 if abs(change) <= res else float(np.sign(change))


def validate_logs(paths, out: str | Path) -> dict:
    """``trajadv validate``: runs each log, writes ``validation.json``,
    ``validation.md``, ``validation.png``, ``pull.png`` with a helped log
    (and each run's scenario and recorded pull, ``runs/``) to ``out``."""
    from ..common.output import staged_dir
    from .validation_figure import write_figures
    from .validation_report import write_report

    logs = read_logs(paths)
    footings: dict = {}
    with staged_dir(Path(out)) as tmp:
        runs = tmp / "runs"
        runs.mkdir()
        entries = []
        for log in logs:
            variant = _variant(log)
            footing = footings.setdefault(variant, None) or _Footing(variant)
            footings[variant] = footing
            entries.append(run_log(log, runs, footing))
        result = {"departures": DEPARTURES, "goals": GOALS,
                  "trials": [{k: v for k, v in e.items() if k not in ("signals", "psi_lead")}
                             for e in entries]}
        result |= summarize(entries)
        (tmp / "validation.json").write_text(json.dumps(result, indent=1) + "\n")
        write_figures(entries, tmp)
        write_report(result, tmp)
    return result
