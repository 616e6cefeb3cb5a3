"""Trajectory deformation (``controller.mode: deformation``), Losey and O'Malley.

D. P. Losey and M. K. O'Malley, "Trajectory Deformations from Physical
Human-Robot Interaction", IEEE Transactions on Robotics 34(1), 2018
(arXiv 1710.09871). With ``psi = t``, the human's measured force deforms the
next ``window`` seconds of the desired trajectory at every control step, and
the impedance controller (``impedance``) tracks the deformed one.

The equations, with the paper's symbols. The desired trajectory over the
window is ``N`` waypoints ``gamma_d`` a time step ``delta`` apart (``delta``
the control period, ``N = window / delta + 1``). The deformation shape ``H``
(N) is the variation ``Gamma`` of least jerk energy ``1/2 Gamma^T R Gamma``
(``R = A^T A``) for a unit of the human's input spread over the window,
``U^T Gamma`` with ``U = [1, ..., 1]^T``, that leaves the window's first two
and last two waypoints where they were, ``B Gamma = 0`` (``B``, 4 x N,
picks waypoints 1, 2, N - 1, N): the paper's constrained optimization
(Sec. IV), whose solution is

``G = (I - R^-1 B^T (B R^-1 B^T)^-1 B) R^-1 U``,  ``H = sqrt(N) G / ||G||``,

so ``||H|| = sqrt(N)``, and ``H`` starts and ends at rest. ``A``
((N + 3) x N) is the finite-differencing matrix of the jerk: column ``j``
is ``[1, -3, 3, -1]`` from row ``j``, so ``A Gamma`` is the third
difference of ``Gamma`` padded with zeros on both sides. The update of the
paper's Algorithm 1,

``gamma_d <- gamma_d + mu delta H U_h``,

adds the force ``U_h`` (3, N, world) times the admittance ``mu``
(``admittance``, m/(N s)) along ``H`` to the window's waypoints, one
position axis at a time.

Here the window slides with time: the deformation ``Gamma`` of the next
``N`` waypoints is the state; at each control step it moves on one
waypoint (the one now reached leaves, a zero enters at the far end) and the
measured force adds ``mu delta H f^T`` to it. The output trajectory is the
reference plus ``Gamma``'s first waypoint, with its rate and acceleration by
central differences over the waypoints on either side.
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

# The third difference: jerk over a waypoint and the three after it.
JERK_STENCIL = np.array([1.0, -3.0, 3.0, -1.0])


def jerk_matrix(n: int) -> np.ndarray:
    """``A`` ((n + 3) x n): ``A Gamma`` is the third difference of zero-padded ``Gamma``."""
    A = np.zeros((n + 3, n))
    for j in range(n):
        A[j:j + 4, j] = JERK_STENCIL
    return A


def endpoint_constraints(n: int) -> np.ndarray:
    """``B`` (4 x n): the window's first two and last two waypoints."""
    B = np.zeros((4, n))
    for row, waypoint in enumerate((0, 1, n - 2, n - 1)):
        B[row, waypoint] = 1.0
    return B


def deformation_shape(n: int) -> np.ndarray:
    """``H = sqrt(n) G / ||G||``, ``G = (I - R^-1 B^T (B R^-1 B^T)^-1 B) R^-1 U``
    (``R = A^T A``, ``U`` ones; n >= 5)."""
    A, B = jerk_matrix(n), endpoint_constraints(n)
    R_inv = np.linalg.inv(A.T @ A)
    projection = np.eye(n) - R_inv @ B.T @ np.linalg.solve(B @ R_inv @ B.T, B)
    G = projection @ R_inv @ np.ones(n)
    return math.sqrt(n) * G / np.linalg.norm(G)


def waypoints(window: float, period: float) -> int:
    """``N = window / delta + 1``: the window's waypoints, one per control
    period, both ends included."""
    return int(round(window / period)) + 1


class Deformation(LeafSystem):
    """Deforms the reference with the measured force, per control period.

    ``x_d`` (7, ``[qw, qx, qy, qz, x, y, z]``), ``xdot_d`` and ``xddot_d``
    (6, ``[angular; linear]``) are the time-parametrized reference's; the
    outputs of the same names are the deformed trajectory, the position
    rows displaced by the deformation's current waypoint ``d`` and the
    linear rows by its rate and acceleration. ``wrench_measured`` (6,
    ``[torque; force]`` at the task frame's origin, world orientation; NaN, a
    sensor dropout: no push) drives the update only, so no input reaches the
    state-built outputs' deformation part in the same step. ``offset`` (9)
    is ``[d; ddot; dddot]`` (m, m/s, m/s^2), for the log.

    State: ``Gamma`` (3 N: the next N waypoints' displacements, after this
    step's) and ``offset``. The admittance is a numeric parameter of the
    Context (``set_parameters``).

    .. pydrake_system::

        name: deformation
        input_ports:
        - x_d
        - xdot_d
        - xddot_d
        - wrench_measured
        output_ports:
        - x_d
        - xdot_d
        - xddot_d
        - offset
    """

    def __init__(self, *, period: float, window: float, admittance: float):
        super().__init__()
        self._period = period
        self._n = waypoints(window, period)
        self._shape = deformation_shape(self._n)
        # mu, a numeric parameter of the Context (the window sets the state's size).
        self._admittance = self.DeclareNumericParameter(BasicVector([admittance]))
        self._x_d = self.DeclareVectorInputPort("x_d", 7)
        self._xdot_d = self.DeclareVectorInputPort("xdot_d", 6)
        self._xddot_d = self.DeclareVectorInputPort("xddot_d", 6)
        self._wrench = self.DeclareVectorInputPort("wrench_measured", 6)
        self._gamma = self.DeclareDiscreteState(3 * self._n)
        self._offset = self.DeclareDiscreteState(9)
        for name, size, rows, part in (("x_d", 7, slice(4, 7), 0),
                                       ("xdot_d", 6, slice(3, 6), 1),
                                       ("xddot_d", 6, slice(3, 6), 2)):
            self.DeclareVectorOutputPort(
                name, BasicVector(size), self._deformed(name, rows, part),
                prerequisites_of_calc={self.input_port_ticket(
                    self.GetInputPort(name).get_index()),
                    self.discrete_state_ticket(self._offset)})
        self.DeclareStateOutputPort("offset", self._offset)
        self.DeclarePeriodicDiscreteUpdateEvent(
            period_sec=period, offset_sec=0.0, update=self._update)

    @property
    def offset_state(self):
        """The index of the ``offset`` state group, ``[d; ddot; dddot]``."""
        return self._offset

    @property
    def num_waypoints(self) -> int:
        return self._n

    def set_parameters(self, context, *, admittance: float) -> None:
        """Sets the admittance ``mu`` (m/(N s)) in ``context``."""
        context.get_mutable_numeric_parameter(
            self._admittance).SetAtIndex(0, admittance)

    def _deformed(self, name: str, rows: slice, part: int):
        port = self.GetInputPort(name)

        def calc(context, output):
            value = port.Eval(context).copy()
            offset = context.get_discrete_state(self._offset).value()
            value[rows] += offset[3 * part:3 * part + 3]
            output.SetFromVector(value)
        return calc

    def _update(self, context, discrete_state):
        gamma = context.get_discrete_state(self._gamma).value().reshape(
            self._n, 3)
        previous = context.get_discrete_state(self._offset).value()[:3]
        force = self._wrench.Eval(context)[3:]
        if not np.isfinite(force).all():  # a sensor dropout: no push
            force = np.zeros(3)
        moved = np.zeros_like(gamma)
        moved[:-1] = gamma[1:]
        admittance = context.get_numeric_parameter(
            self._admittance).GetAtIndex(0)
        moved += np.outer(admittance * self._period * self._shape, force)  # mu delta H
        d = moved[0]
        after = moved[1] if self._n > 1 else np.zeros(3)
        h = self._period
        discrete_state.set_value(self._gamma, moved.reshape(-1))
        discrete_state.set_value(self._offset, np.concatenate([
            d, (after - previous) / (2 * h), (after - 2 * d + previous) / h**2]))
