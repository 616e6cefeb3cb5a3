"""The authors' real-robot stand-up logs, read (Yeshasvitvs/whole-body-controllers).

The logs are the saved Simulink workspaces of the authors' iCub stand-up
(branch ``andy_standup``, ``torque-controllers/momentum-based-phri-standup/
andy_standup_experiments_data_*``): MATLAB 5 files of 15 s at 100 Hz, read
with ``scipy.io.loadmat``. ``read_log`` gives an ``AuthorsLog``: the run's
own configuration (``Sm``, ``Gain``, ``Sat``, ``Reg``, the friction and
``fZmin``) and its signals, with the authors' names:

- ``t`` (s) and ``state`` (1-4, their state machine's), from ``comData``;
- ``com``, ``com_d`` (m, N x 3): the CoM measured and desired, in their world
  frame (``l_sole`` at t = 0, x forward, z up);
- ``q`` (rad) and ``tau`` (N m, measured), N x 23 in ``JOINTS`` order
  (logged in degrees and N m, ``jointData``, ``tauMeasuredData``);
- ``feet`` (N x 2 x 6: left, right): the feet's wrenches the state machine
  reads (``LLegExtWrench``, ``RLegExtWrench``, whole-body dynamics' estimate);
- ``hands`` (N x 2 x 6: left, right): the hands' estimated wrenches
  (``WBD_arms_wrench``), on ``l_hand``/``r_hand`` at ``*_hand_dh_frame``,
  oriented as ``l_sole`` (their ``wholebodydynamics_standup.xml``).

Every wrench here is Drake's order ``[torque; force]``; the logs' is force
first. A file that is no MATLAB log is refused in one line; a log of another
controller says which of the variables above it lacks.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..common.errors import InputError

# Their ControlledJoints (configRobot.m): torso, left arm, right arm, left leg, right leg.
JOINTS = (("torso_pitch", "torso_roll", "torso_yaw")
          + tuple(f"{s}_{j}" for s in "lr"
                  for j in ("shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow"))
          + tuple(f"{s}_{j}" for s in "lr" for j in ("hip_pitch", "hip_roll", "hip_yaw",
                                                    "knee", "ankle_pitch", "ankle_roll")))
SIGNALS = ("comData", "jointData", "tauMeasuredData", "LLegExtWrench", "RLegExtWrench")
CONFIG = ("Sm", "Gain", "Sat", "Reg", "forceFrictionCoefficient", "fZmin")
# Their Config's flags: who helps (nobody, a robot, a person) and whether psi was on.
FLAGS = ("USING_SOLO_ROBOT", "USING_ROBOT_ASSISTANT", "USING_HUMAN_ASSISTANT",
         "TRAJECTORY_PARAMETRIZATION")


@dataclass
class AuthorsLog:
    """One of the authors' stand-up runs (see the module docstring)."""

    name: str
    config: dict
    t: np.ndarray
    state: np.ndarray
    com: np.ndarray
    com_d: np.ndarray
    q: np.ndarray
    tau: np.ndarray
    feet: np.ndarray
    hands: np.ndarray = field(default_factory=lambda: np.zeros((0, 2, 6)))

    def state_start(self, state: int) -> float | None:
        """When the state machine first entered ``state`` (s), or None."""
        at = np.nonzero(self.state == state)[0]
        return float(self.t[at[0]]) if len(at) else None


def _signal(struct, i: int) -> np.ndarray:
    return np.asarray(np.atleast_1d(struct.signals)[i].values, dtype=float)


def _time_major(a: np.ndarray, n: int) -> np.ndarray:
    """A Simulink vector signal as n x k (logged k x n or n x k)."""
    return a.T if a.ndim == 2 and a.shape[0] != n else a


def _joints(struct) -> np.ndarray:
    """torso, left arm, right arm, left leg, right leg: N x 23."""
    return np.hstack([_signal(struct, i) for i in range(5)])


def _wrench(force_first: np.ndarray) -> np.ndarray:
    """``[f; tau]`` rows as Drake's ``[tau; f]``."""
    return np.concatenate([force_first[..., 3:], force_first[..., :3]], axis=-1)


def _robot(data: dict) -> str:
    """The robot the run's parameters are for (``app/robots/<robot>/...``)."""
    parts = Path(str(data.get("demoSpecificParameters", ""))).parts
    return parts[parts.index("robots") + 1] if "robots" in parts[:-1] else ""


def _config(data: dict) -> dict:
    """The run's stand-up configuration, by the authors' names (``robot``:
    the folder of its ``demoSpecificParameters``)."""
    sm, gain = data["Sm"], data["Gain"]
    flags = data.get("Config")
    return {
        "model_name": str(data.get("model_name", "")),
        "robot": _robot(data),
        **{k: bool(getattr(flags, k, False)) for k in FLAGS},
        "tBalancing": float(sm.tBalancing),
        "CoM_delta": np.asarray(sm.CoM_delta, dtype=float).tolist(),
        "smoothingTimeCoM_Joints": np.atleast_1d(sm.smoothingTimeCoM_Joints).astype(float).tolist(),
        "smoothingTimeCoM": float(sm.smoothingTimeCoM),
        "wrench_thresholdContactLFoot": np.atleast_1d(
            sm.wrench_thresholdContactLFoot).astype(float).tolist(),
        "wrench_thresholdContactRFoot": np.atleast_1d(
            sm.wrench_thresholdContactRFoot).astype(float).tolist(),
        "KP_COM": np.asarray(gain.KP_COM, dtype=float).tolist(),
        "KD_COM": np.asarray(gain.KD_COM, dtype=float).tolist(),
        "KP_AngularMomentum": float(gain.KP_AngularMomentum),
        "KD_AngularMomentum": float(gain.KD_AngularMomentum),
        "Sat.torque": float(data["Sat"].torque),
        "Reg.pinvDamp": float(data["Reg"].pinvDamp),
        "forceFrictionCoefficient": float(data["forceFrictionCoefficient"]),
        "fZmin": float(data["fZmin"]),
    }


def read_log(path: str | Path) -> AuthorsLog:
    """The authors' log at ``path``; InputError, one line, for any other file."""
    try:  # scipy reads MATLAB files: the export and test extras have it
        from scipy.io import loadmat
        from scipy.io.matlab import MatReadError
    except ImportError:
        raise InputError("reading the authors' logs needs scipy: pip install "
                         "'trajadv-drake[export]'") from None

    path = Path(path)
    try:
        with warnings.catch_warnings():  # their workspace's duplicate MCOS name
            warnings.simplefilter("ignore")
            data = loadmat(path, squeeze_me=True, struct_as_record=False)
    except (MatReadError, OSError, ValueError, TypeError, NotImplementedError) as e:
        raise InputError(f"{path}: not a MATLAB log ({str(e).splitlines()[0]})") from None
    missing = [k for k in (*SIGNALS, *CONFIG) if k not in data]
    if missing:
        raise InputError(f"{path}: not the authors' stand-up log: it has no "
                         f"{', '.join(missing)}")
    com = data["comData"]
    t = np.asarray(com.time, dtype=float)
    n = len(t)
    hands = np.zeros((n, 2, 6))
    if "WBD_arms_wrench" in data:
        arms = data["WBD_arms_wrench"]
        for side in range(2):  # force, then torque, per hand
            hands[:, side, :3] = _time_major(_signal(arms, 2 * side + 1), n)
            hands[:, side, 3:] = _time_major(_signal(arms, 2 * side), n)
    feet = np.stack([_wrench(_time_major(_signal(data[k], 0), n))
                     for k in ("LLegExtWrench", "RLegExtWrench")], axis=1)
    return AuthorsLog(
        name=f"{path.parent.name}/{path.stem}", config=_config(data), t=t,
        state=np.rint(_signal(com, 3)).astype(int),
        com=_time_major(_signal(com, 0), n), com_d=_time_major(_signal(com, 1), n),
        q=np.radians(_joints(data["jointData"])), tau=_joints(data["tauMeasuredData"]),
        feet=feet, hands=hands)


# Where the logs are: the repository, its branch, and the commit that added them.
SOURCE = {"repository": "Yeshasvitvs/whole-body-controllers", "branch": "andy_standup",
          "commit": "053f44029bc0b63fd79b80ee3f32bfa1d2463058",
          "folder": "torque-controllers/momentum-based-phri-standup"}
EXTRACT = ("authors_extract.npz", "authors_extract.json")
FIELDS = ("t", "state", "com", "com_d", "q", "tau", "feet", "hands")


def write_extract(paths, out: str | Path, every: int = 5) -> Path:
    """The logs at ``paths`` downsampled to every ``every``-th sample (float32),
    with their configurations: ``out``'s ``EXTRACT`` files (staged: all or none)."""
    import json

    from ..common.output import staged_dir

    if not (isinstance(every, int) and every >= 1):
        raise InputError(f"--every must be a positive integer, got {every!r}")
    logs = [read_log(p) for p in paths]
    names = [log.name for log in logs]
    if len(set(names)) != len(names):
        raise InputError(f"two logs have the same name: {sorted(names)}")
    arrays = {f"{log.name}:{k}": np.asarray(getattr(log, k)[::every],
                                            dtype=np.int8 if k == "state" else np.float32)
              for log in logs for k in FIELDS}
    meta = {"source": SOURCE, "every": every, "logs": {log.name: log.config for log in logs}}
    with staged_dir(Path(out)) as tmp:
        np.savez_compressed(tmp / EXTRACT[0], **arrays)
        (tmp / EXTRACT[1]).write_text(json.dumps(meta, indent=1) + "\n")
    return Path(out)


def read_extract(folder: str | Path) -> list[AuthorsLog]:
    """The logs of an extract written by ``write_extract``, in its order."""
    import json

    folder = Path(folder)
    meta = json.loads((folder / EXTRACT[1]).read_text())
    with np.load(folder / EXTRACT[0]) as data:
        return [AuthorsLog(name=name, config=config,
                           **{k: data[f"{name}:{k}"].astype(int if k == "state" else float)
                              for k in FIELDS})
                for name, config in meta["logs"].items()]
