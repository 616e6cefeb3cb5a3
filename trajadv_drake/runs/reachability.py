"""Is the reference within the robot's reach? Checked before a run, with Drake's IK.

``first_unreachable`` samples ``x_d(psi)`` every ``step`` (<= 0.1) of psi
over ``[0, psi_end]`` and solves Drake's ``InverseKinematics`` for each
pose: the task frame's position within ``POSITION_TOLERANCE`` and, for the
``pose`` task, its orientation within ``ORIENTATION_TOLERANCE``, inside the
joint limits; the ``position`` task (the position only) and the
``orientation`` task (the orientation only) also minimize the distance to
the posture (their null-space task). Each solve starts from the previous solution,
so the check follows one branch of the robot's kinematics, as the controller
does. A pose is also refused near a singularity: the smallest singular value
of the task Jacobian (the controlled rows) at the solution must be at least
``MIN_SINGULAR_RATIO`` of its value at the posture (home), where the run
starts (``build_closed_loop`` refuses a singular home). A periodic path
(``ReferencePath.period``) is checked over one period at most, one that
comes to rest (``ReferencePath.end``) up to its end.

``psi_end`` for a scenario (``scenario_psi_end``) is the run's duration
plus the bound on psi_dot in effect (``psi_dot_upper``; 1 for the baselines,
whose controller does not advance: ``ControllerChoice.advances``) times the
time the human acts within the run (the pushes, the spring human's hold, or
the whole run for a recorded pull):
psi_dot is 1 without a push (the law's gate). With the literal law
(``advance_only_when_assistive: false``) psi_dot may exceed 1 at any time:
the bound times the duration.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import Frame, JacobianWrtVariable
from pydrake.solvers import Solve

from ..common.errors import InputError
from ..method.controllers.choices import CONTROLLERS
from ..method.core.path import ReferencePath
from ..method.tasks.masks import MASKS
from .scenario import reference_path

MAX_STEP = 0.1  # psi between samples
POSITION_TOLERANCE = 1e-5  # m
ORIENTATION_TOLERANCE = 1e-4  # rad
# Of the smallest singular value at the posture (units differ by robot: m
# per rad for the linear rows). iCub's leg: 0.060 at home; 0.0122 (0.20 of
# it) at the bottom of a 2.5 cm z sinusoid, which runs without saturating;
# 0.0078 (0.13) at psi = 1.2 of a 0.2 m x sinusoid, where the closed loop
# saturates from t = 1.24 s; 0 with the knee straight.
MIN_SINGULAR_RATIO = 0.15


class UnreachableError(InputError):
    """A reference pose the robot cannot take; one line naming the key at fault."""


def scenario_psi_end(scenario) -> float:
    """The largest psi a scenario's run can reach (see the module docstring)."""
    bound = (scenario.psi_dot_upper if CONTROLLERS[scenario.controller.mode].advances
             else 1.0)
    if not scenario.advance_only_when_assistive:
        return bound * scenario.duration
    acting = [(w.start, w.duration) for w in scenario.wrenches]
    if scenario.human.model == "spring":
        acting = [(scenario.human.start, scenario.human.duration)]
    if scenario.human.model == "recorded":  # it may pull all along
        acting = [(0.0, scenario.duration)]
    pushing = sum(max(0.0, min(start + duration, scenario.duration) - start)
                  for start, duration in acting)
    return scenario.duration + bound * pushing


class _Problem:
    """One IK program for a fixed orientation target (None: the task's
    orientation is free); the position bounds move (none: it is free)."""

    def __init__(self, plant: MultibodyPlant, frame: Frame, task: str,
                 posture: np.ndarray, quaternion: np.ndarray | None):
        self.ik = InverseKinematics(plant, with_joint_limits=True)
        self.quaternion = quaternion
        world = plant.world_frame()
        mask = MASKS[task]
        self.position = self.ik.AddPositionConstraint(
            frame, np.zeros(3), world, np.zeros(3), np.zeros(3)).evaluator() \
            if any(mask[3:]) else None
        if quaternion is not None:
            R_WD = RotationMatrix(Quaternion(quaternion))
            self.ik.AddOrientationConstraint(world, R_WD, frame, RotationMatrix(),
                                             ORIENTATION_TOLERANCE)
        if not all(mask):  # a free row: the null space holds the posture
            self.ik.get_mutable_prog().AddQuadraticErrorCost(
                np.eye(len(posture)), posture, self.ik.q())

    def solve(self, position: np.ndarray, guess: np.ndarray) -> np.ndarray | None:
        if self.position is not None:
            self.position.set_bounds(position - POSITION_TOLERANCE,
                                     position + POSITION_TOLERANCE)
        result = Solve(self.ik.prog(), guess)
        return result.GetSolution(self.ik.q()) if result.is_success() else None


def first_unreachable(plant: MultibodyPlant, frame: Frame, path: ReferencePath,
                      psi_end: float, *, task: str = "pose",
                      posture: np.ndarray | None = None, step: float = MAX_STEP,
                      min_singular_ratio: float = MIN_SINGULAR_RATIO
                      ) -> tuple[float, str] | None:
    """The first sampled psi whose pose fails, and why; None if all pass."""
    posture = plant.GetDefaultPositions() if posture is None else np.asarray(
        posture, dtype=float)
    rows = np.flatnonzero(MASKS[task])
    context = plant.CreateDefaultContext()
    world = plant.world_frame()

    def smallest_singular_value(q):
        plant.SetPositions(context, q)
        J = plant.CalcJacobianSpatialVelocity(
            context, JacobianWrtVariable.kV, frame, np.zeros(3), world,
            world)[rows]
        return np.linalg.svd(J, compute_uv=False)[-1]

    threshold = min_singular_ratio * smallest_singular_value(posture)
    for last in (path.period, path.end):  # nothing new after these
        if last is not None:
            psi_end = min(psi_end, last)
    problem, guess = None, posture
    for psi in np.append(np.arange(0.0, psi_end, step), psi_end):
        point = path.evaluate(float(psi))
        quaternion = point.quaternion if any(MASKS[task][:3]) else None
        if problem is None or (quaternion is not None and not np.allclose(
                quaternion, problem.quaternion, rtol=0, atol=1e-12)):
            problem = _Problem(plant, frame, task, posture, quaternion)
        q = problem.solve(np.asarray(point.position), guess)
        if q is None:
            return float(psi), (
                f"x_d = {np.round(point.position, 4).tolist()} m is out of "
                "reach within the joint limits")
        sigma = smallest_singular_value(q)
        if sigma < threshold:
            return float(psi), (
                f"the robot is near a singularity there (smallest singular "
                f"value of J {sigma:.3g}, under {min_singular_ratio:g} of "
                f"its {threshold / min_singular_ratio:.3g} at home)")
        guess = q
    return None


def check_reference(plant: MultibodyPlant, frame: Frame, path: ReferencePath,
                    psi_end: float, *, task: str = "pose",
                    posture: np.ndarray | None = None,
                    key: str = "reference.amplitude") -> None:
    """Raises UnreachableError naming ``key`` and the psi of the first failure."""
    failure = first_unreachable(plant, frame, path, psi_end, task=task,
                                posture=posture)
    if failure is not None:
        psi, reason = failure
        raise UnreachableError(f"{key}: the reference at psi = {psi:.2f} s "
                               f"cannot be tracked: {reason}")


def check_scenario_reference(plant: MultibodyPlant, frame: Frame,
                             path: ReferencePath, scenarios, *,
                             key: str | None = None) -> None:
    """A scenario's check: its task frame over the psi its runs can reach.

    ``scenarios`` share every setting but pushes and duration (one closed
    loop). ``key`` names the path in the error; by default the scenario's
    ``reference.amplitude`` (a sinusoid) or ``reference.points``.
    """
    scenarios = list(scenarios)
    first = scenarios[0]
    sinusoid = key is None and first.reference.kind == "sinusoid"
    if key is None:
        key = "reference.amplitude" if sinusoid else "reference.points"
    psi_end = max(scenario_psi_end(s) for s in scenarios)
    posture = plant.GetDefaultPositions()
    try:
        check_reference(plant, frame, path, psi_end, task=first.controller.task,
                        posture=posture, key=key)
    except UnreachableError as e:
        if not sinusoid:
            raise
        largest = largest_amplitude(plant, frame, first.reference, path,
                                    psi_end, task=first.controller.task,
                                    posture=posture)
        raise UnreachableError(f"{e}; the largest amplitude along "
                               f"{first.reference.axis} that passes is "
                               f"{largest:.3f} m") from None


def largest_amplitude(plant: MultibodyPlant, frame: Frame, reference,
                      path: ReferencePath, psi_end: float, *, task: str,
                      posture: np.ndarray, resolution: float = 1e-3) -> float:
    """The largest amplitude of the scenario's sinusoid ``reference`` (whose
    own fails) that passes the check, to ``resolution`` (m) below.

    A bisection between 0 (the home pose, which passes) and the failing
    amplitude, the sinusoid about ``path``'s start.
    """
    start = path.evaluate(0.0)
    X_WF = RigidTransform(RotationMatrix(Quaternion(start.quaternion)),
                          start.position)
    passes, fails = 0.0, reference.amplitude
    while fails - passes > resolution:
        amplitude = 0.5 * (passes + fails)
        trial = reference_path(dataclasses.replace(reference, amplitude=amplitude),
                               X_WF)
        if first_unreachable(plant, frame, trial, psi_end, task=task,
                             posture=posture) is None:
            passes = amplitude
        else:
            fails = amplitude
    return math.floor(passes / resolution) * resolution
