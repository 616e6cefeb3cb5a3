"""What the method needs of a task: the ``Task`` protocol and its ``TaskTerms``.

The advancement law, the classifier, the reference and the controllers read
a task only through the terms of the paper's eq. equations-of-motion at one
plant state (``TaskTerms``), so a new task is one class that computes them
(``Task.calc``); nothing else in the method changes. What each reader takes:

- the laws and the classifier: ``position``, ``rotation``, ``twist`` (the
  task's pose and velocity) and ``Omega``, the map from the human's
  wrenches, measured at the task's *interaction frames*, to the task's
  acceleration: ``Omega = J M^-1 J_c^T`` (6 x 6k for k frames), so that
  ``Omega f`` is the acceleration the push causes (Wrench Classification);
- the feedback-linearization controller (eq. normal-control-torques-compact)
  also ``J``, ``Jdot_v``, ``M``, ``h``, ``B``, ``Delta = J M^-1 B`` and
  ``Lambda = J M^-1 h - Jdot nu``; the impedance ``J``, ``h``, ``q``, ``v``.

Spatial vectors are Drake's ``[angular; linear]``, world-expressed. A task
owns its rows: its ``mask`` (6 booleans, ``[wx, wy, wz, vx, vy, vz]``, as
TSID's ``setMask`` on a 6D task; ``masks``) says which rows it constrains,
and the controllers, the classifier and the laws read only those
(``task_rows``); a task without one constrains all six. A task whose rows are not a frame's (a
centre of mass) fills the rows it has and masks the others.
``frame_task.FrameTask`` is the paper's task: a frame of a plant, the wrench
at that frame or another.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from pydrake.multibody.plant import MultibodyPlant

from .masks import POSE, check_mask, mask_name


def _empty(*shape: int):
    return field(default_factory=lambda: np.zeros(shape))


# Not frozen: a frozen dataclass's __init__ sets each field through
# object.__setattr__, which is slower, and this is made every control step.
@dataclass(slots=True)
class TaskTerms:
    """Eq. equations-of-motion terms at one plant state. Shared: do not modify.

    The default value (all zeros) is the model value of the ports that
    carry it.
    """

    q: np.ndarray = _empty(0)  # nq
    v: np.ndarray = _empty(0)  # nv
    position: np.ndarray = _empty(3)  # p_WF (3)
    rotation: np.ndarray = _empty(3, 3)  # R_WF (3x3)
    twist: np.ndarray = _empty(6)  # xdot = J v (6)
    J: np.ndarray = _empty(6, 0)  # 6 x nv, at the task frame's origin
    Jdot_v: np.ndarray = _empty(6)  # 6
    M: np.ndarray = _empty(0, 0)  # nv x nv
    h: np.ndarray = _empty(0)  # C(q, v) v - tau_g(q) + joint damping v (nv)
    B: np.ndarray = _empty(0, 0)  # nv x nu, the actuation matrix
    Delta: np.ndarray = _empty(6, 0)  # J M^-1 B (6 x nu)
    Omega: np.ndarray = _empty(6, 6)  # J M^-1 J_c^T (6 x 6k)
    Lambda: np.ndarray = _empty(6)  # J M^-1 h - Jdot nu (6)


class Task(Protocol):
    """A task the method tracks: its terms at a plant state.

    ``plant`` is the finalized MultibodyPlant whose state the terms are of;
    ``name`` names the task in messages; ``interaction_size`` is the size of
    the measured wrench the classifier reads (6 per interaction frame,
    ``[torque; force]`` at the frame's origin, world orientation).
    ``calc(plant_context)`` returns the ``TaskTerms`` at the plant state in
    ``plant_context``; it must not modify the context. ``mask`` (optional:
    all six rows without it) is the rows the task constrains, 6 booleans
    in Drake order; read it with ``task_mask`` / ``task_rows``.
    """

    plant: MultibodyPlant
    name: str
    interaction_size: int

    def calc(self, plant_context) -> TaskTerms: ...


def task_mask(task: Task) -> tuple[bool, ...]:
    """The rows ``task`` constrains (its ``mask``; all six without one)."""
    return check_mask(getattr(task, "mask", POSE), task.name)


def task_rows(task: Task) -> np.ndarray:
    """The indices of the rows ``task`` constrains, increasing."""
    return np.flatnonzero(task_mask(task))


def task_label(task: Task) -> str:
    """The task's name and its rows, for messages: ``frame 'r_foot' (pose)``."""
    return f"{task.name} ({mask_name(task_mask(task))})"
