"""What every task controller of the method shares: its ports, its hold, its start.

A task controller (``controller.Controller``, the feedback linearization;
``impedance.ImpedanceController``) reads the task's terms, the reference it
tracks, the classifier's correction and the measured wrench, and gives the
joint torques. ``TaskController`` declares those ports, in this order, with
these sizes, so each takes another's place in the same diagram, and:

- holds its torque once per control period in its state (``tau``, a state
  output: the plant runs on the held torque until the next sample, as a
  ZeroOrderHold of ``tau_commanded`` would), the hold filled at
  initialization (an initialization event), so the plant's first step
  already runs on the controller's torque;
- holds the null-space posture in its state, set at initialization from the
  given posture, or from the plant's positions in the Context;
- tracks only the rows the task constrains (``task.task_rows``: its
  ``mask``); ``task_violation`` refuses a task the controller cannot track
  whatever the posture;
- checks at initialization that the reference starts at the task's pose in
  the Context on those rows (the controllers' position integral is the pose
  error, so an offset is a step they would jump at), and that the actuation
  reaches every one of them there (``rank_violation``): an InputError
  otherwise;
- keeps its gains as a numeric parameter of the Context (``set_parameters``),
  so runs that differ only in gains share one diagram.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector, LeafSystem

from ...common.errors import InputError
from ..core.classifier import NOT_CONNECTED
from ..core.config import Gains
from ..core.rotations import rotation_log, rotation_of
from ..tasks.masks import check_mask, mask_name, row_index
from ..tasks.task import Task, TaskTerms, task_label, task_rows

CONTROLLER_INPUTS = ("task_terms", "x_d", "xdot_d", "xddot_d", "correction",
                     "wrench_measured")

# How far the reference's start may be from the task's pose at initialization.
START_TOLERANCE_M = 0.01
START_TOLERANCE_RAD = 0.1


def pose_error(terms: TaskTerms, x_d: np.ndarray) -> np.ndarray:
    """``[log(R_WF R_WD^T); p_WF - p_WD]``, the integral of the velocity error."""
    R_WD = rotation_of(tuple(x_d[:4].tolist()))
    return np.concatenate([rotation_log(terms.rotation @ R_WD.T),
                           terms.position - x_d[4:]])


def start_violation(terms: TaskTerms, x_d: np.ndarray, *, task_name: str,
                    mask: Sequence[bool]) -> str | None:
    """Why a reference starting at ``x_d`` cannot be tracked from ``terms``'
    pose on the rows of ``mask`` (6 booleans, ``[angular; linear]``)."""
    error = pose_error(terms, x_d)
    mask = np.asarray(mask, dtype=bool)
    offset = float(np.linalg.norm(error[3:][mask[3:]]))
    if offset > START_TOLERANCE_M:
        return (f"the path starts {offset:.3g} m from {task_name} at the "
                f"initial positions (at most {START_TOLERANCE_M:g} m); start "
                "it at the task's pose")
    angle = float(np.linalg.norm(error[:3][mask[:3]]))
    if angle > START_TOLERANCE_RAD:
        return (f"the path starts {angle:.3g} rad from {task_name}'s "
                f"orientation at the initial positions (at most "
                f"{START_TOLERANCE_RAD:g} rad); start it at the task's pose")
    return None


def task_violation(task: Task, controller_name: str) -> str | None:
    """Why controller ``controller_name`` cannot track ``task`` at any
    posture, or None: the deformation deforms the linear rows only."""
    rows = task_rows(task)
    if controller_name == "deformation" and not (rows >= 3).any():
        return (f"controller {controller_name} cannot track {task_label(task)}: "
                "it deforms the position, and the task constrains no linear row")
    return None


def rank_violation(terms: TaskTerms, rows, *, label: str,
                   controller_name: str) -> str | None:
    """Why the actuation cannot move every row ``rows`` of the task at
    ``terms``' posture (``Delta = J M^-1 B`` rank-deficient there), or None."""
    Delta = terms.Delta[rows]
    rank = int(np.linalg.matrix_rank(Delta))
    if rank < Delta.shape[0]:
        return (f"controller {controller_name} cannot track {label}: its "
                f"Jacobian rows (Delta = J M^-1 B) have rank {rank} of "
                f"{Delta.shape[0]} at the initial posture")
    return None


class TaskController(LeafSystem):
    """The shared base; a subclass gives ``LIMIT``, ``torques`` and ``lyapunov_value``.

    ``tau`` (nu) is the held torque (state), ``tau_commanded`` (nu) the
    torque at the current inputs, ``lyapunov`` (1) V of eq.
    lyapunov-function at the current inputs (``lyapunov_value``).
    """

    LIMIT: int  # the torque limit's index in the gains vector

    def __init__(self, *, actuation: np.ndarray, num_positions: int,
                 period: float, gains: np.ndarray, rows: Sequence[int],
                 posture=None, task_name: str = "the task",
                 controller_name: str = "the controller",
                 reads: tuple[str, ...] = CONTROLLER_INPUTS,
                 wrench_size: int = 6):
        """``actuation`` is the plant's actuation matrix ``B`` (nv x nu);
        ``rows`` the task's (``task.task_rows``), the rows tracked;
        ``posture`` (nq) the null space's, or None: the positions at
        initialization; ``reads`` the inputs ``tau`` depends on;
        ``task_name`` and ``controller_name`` name them in messages."""
        super().__init__()
        self._B_pinv = np.linalg.pinv(actuation)
        self._nq = num_positions
        self._mask = np.array(check_mask(
            tuple(np.isin(np.arange(6), rows)), controller_name))
        self._rows = row_index(np.flatnonzero(self._mask))
        self._num_rows = int(self._mask.sum())
        self._task_name = task_name
        self._task_label = f"{task_name} ({mask_name(self._mask)})"
        self._controller_name = controller_name
        num_actuators = actuation.shape[1]
        self._terms = self.DeclareAbstractInputPort(
            "task_terms", AbstractValue.Make(TaskTerms()))
        self._x_d = self.DeclareVectorInputPort("x_d", 7)
        self._xdot_d = self.DeclareVectorInputPort("xdot_d", 6)
        self._xddot_d = self.DeclareVectorInputPort("xddot_d", 6)
        self._correction = self.DeclareVectorInputPort("correction", 6)
        self._wrench = self.DeclareVectorInputPort("wrench_measured", wrench_size)
        self._gains = self.DeclareNumericParameter(BasicVector(gains))
        given = posture is not None
        self._posture_given = self.DeclareNumericParameter(BasicVector(
            [float(given), *(np.asarray(posture, dtype=float) if given
                             else np.zeros(num_positions))]))
        self._posture = self.DeclareDiscreteState(
            np.asarray(posture, dtype=float) if given else np.zeros(num_positions))
        self._held = self.DeclareDiscreteState(num_actuators)
        read = {self.input_port_ticket(self.GetInputPort(name).get_index())
                for name in reads}
        read |= {self.all_parameters_ticket(),
                 self.discrete_state_ticket(self._posture)}
        self.DeclareVectorOutputPort("tau_commanded", num_actuators,
                                     self._calc_tau, prerequisites_of_calc=read)
        self.DeclareStateOutputPort("tau", self._held)
        self.DeclareVectorOutputPort(
            "lyapunov", 1, self._calc_lyapunov,
            prerequisites_of_calc={self._terms.ticket(), self._x_d.ticket(),
                                   self._xdot_d.ticket(),
                                   self.all_parameters_ticket()})
        self.DeclarePeriodicDiscreteUpdateEvent(
            period_sec=period, offset_sec=0.0, update=self._hold)
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)

    def gains(self, context) -> np.ndarray:
        """The gains vector in ``context`` (the subclass's layout)."""
        return context.get_numeric_parameter(self._gains).get_value()

    def set_gains(self, context, gains: np.ndarray) -> None:
        context.get_mutable_numeric_parameter(
            self._gains).SetFromVector(gains)

    def set_posture(self, context, posture=None) -> None:
        """The null space's posture in ``context``: ``posture`` (nq), or None:
        the positions at initialization."""
        given = posture is not None
        context.get_mutable_numeric_parameter(
            self._posture_given).SetFromVector(
            [float(given), *(np.asarray(posture, dtype=float) if given
                             else np.zeros(self._nq))])

    def torque_limit(self, context) -> float:
        """The symmetric joint torque limit in ``context`` (N m)."""
        return float(self.gains(context)[self.LIMIT])

    def posture(self, context) -> np.ndarray:
        """The posture the null space holds, in ``context``'s state."""
        return context.get_discrete_state(self._posture).value()

    def latch(self, context) -> None:
        """Fills the hold with the commanded torque at ``context`` (what the
        initialization event does)."""
        context.get_mutable_discrete_state(self._held).SetFromVector(
            self.GetOutputPort("tau_commanded").Eval(context))

    def torques(self, context, terms: TaskTerms, gains: np.ndarray,
                posture: np.ndarray | None) -> np.ndarray:
        """The saturated joint torques at the current inputs; ``posture``
        None: the state's (``posture(context)``), read only if needed."""
        raise NotImplementedError

    def lyapunov_value(self, context, terms: TaskTerms,
                       gains: np.ndarray) -> float:
        raise NotImplementedError

    def _commanded(self, context, posture) -> np.ndarray:
        return self.torques(context, self._terms.Eval(context),
                            self.gains(context), posture)

    def _calc_tau(self, context, output):
        output.SetFromVector(self._commanded(context, None))

    def _calc_lyapunov(self, context, output):
        output.SetAtIndex(0, self.lyapunov_value(
            context, self._terms.Eval(context), self.gains(context)))

    def _hold(self, context, discrete_state):
        # _commanded inlined: this runs every control period.
        discrete_state.set_value(self._held, self.torques(
            context, self._terms.Eval(context),
            context.get_numeric_parameter(self._gains).get_value(), None))

    def _initialize(self, context, discrete_state):
        if not self._wrench.HasValue(context):
            raise InputError(NOT_CONNECTED)
        terms: TaskTerms = self._terms.Eval(context)
        message = start_violation(
            terms, self._x_d.Eval(context), task_name=self._task_name,
            mask=self._mask) or rank_violation(
            terms, self._rows, label=self._task_label,
            controller_name=self._controller_name)
        if message:
            raise InputError(message)
        given = context.get_numeric_parameter(
            self._posture_given).get_value()
        posture = given[1:].copy() if given[0] else terms.q.copy()
        discrete_state.set_value(self._posture, posture)
        discrete_state.set_value(self._held, self._commanded(context, posture))


class GainsController(TaskController):
    """A task controller configured by a ``config.Gains``: its gains vector
    (the subclass's ``gains_vector(gains)``) and the posture's size
    (``num_positions``; default: the posture's, else ``actuation``'s rows);
    its ``rows`` are the task's (``task.task_rows``)."""

    @staticmethod
    def gains_vector(gains: Gains) -> np.ndarray:
        raise NotImplementedError

    def __init__(self, gains: Gains, *, actuation: np.ndarray,
                 rows: Sequence[int], posture=None,
                 num_positions: int | None = None, period: float = 0.01,
                 task_name: str = "the task",
                 controller_name: str = "the controller", wrench_size: int = 6,
                 reads: tuple[str, ...] = CONTROLLER_INPUTS):
        super().__init__(
            actuation=actuation, period=period, gains=self.gains_vector(gains),
            rows=rows,
            num_positions=num_positions or (len(posture) if posture is not None
                                            else actuation.shape[0]),
            posture=posture, task_name=task_name,
            controller_name=controller_name, wrench_size=wrench_size,
            reads=reads)

    def set_parameters(self, context, gains: Gains) -> None:
        """Sets ``gains``' numbers in ``context`` (its mode and task are the system's)."""
        self.set_gains(context, self.gains_vector(gains))
