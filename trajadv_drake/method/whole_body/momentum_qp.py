"""The momentum-based controller's QP over the contact wrenches (built once).

Decision variables: the stacked contact wrenches ``f = [w_1; ...; w_n]``,
each ``w_i = [tau_i; f_i]`` expressed in the world at its contact frame's
origin (6 per contact, fixed at construction). The joint torques are affine
in them, ``tau = tau_model + Sigma f`` (eqs. 6-7 of
``momentumBasedController.m``, after Nava et al. 2016; the ``Sigma`` and
``tauModel`` of it and of ``balancingControllerStandup.m``), so ``vdot`` is
eliminated analytically and the QP stays small, as in the authors'
controller. With joint limits kept, one slack per kept joint follows the
wrenches (below).

Cost (one quadratic, the authors' two QPs of ``momentumBasedController.m``
merged into one weighted problem)::

    w_H |A f - (Hdot* - W_g)|^2 + w_tau |tau_model + Sigma f|^2 + w_f |f|^2
        (+ w_lim |s|^2 with joint limits)

``A f + W_g`` is the rate of centroidal momentum about the CoM (Drake order
``[angular; linear]``) for the wrenches ``f`` and the gravity wrench ``W_g``;
the authors' two-feet QP imposes it exactly (``f = pinv(A) (Hdot* - W_g) +
N_A f_0``) and minimizes the torques' norm, their one-foot QP minimizes the
momentum error. A heavy ``w_H`` over a light ``w_tau`` gives the first when
the demand is feasible and the second's graceful least-squares answer when it
is not (a CoM acceleration that would need a pull on the ground), with every
constraint still holding. ``w_f`` is the authors' ``Reg.HessianQP``.

With ``posture_weight`` > 0 the cost also holds ``w_post |I (a_0 + G f) -
u_0|^2``: the actuated joints' accelerations (affine in the wrenches, as
below), as torques on their inertias ``I``, against the postural torques
``u_0``. The postural task in the null space of the contacts
(``momentum_controller``) has no direction left where the contacts' rows
span the joints (thighs and feet rigid at once); this term reaches it
there, through the wrenches' distribution.

Constraints: each active contact's wrench inside its friction cone and CoP
rectangle with ``f_z >= f_min`` (:mod:`.contacts`) and, where a step
bounds it (``update``'s ``force_limits``), ``f_z <= f_max``; the torques
within their limits, ``tau_min - tau_model <= Sigma f <= tau_max - tau_model``.
An inactive contact's wrench is zero: its inequality rows are relaxed to
+-inf, its columns of every row and its cross terms of the cost are zeroed
and its own cost is ``|w_i|^2``, so the solver's optimum of it is zero (and
the result sets it exactly so); the others' optimum is that with it bounded
to zero.
If the torque limits make the problem infeasible, they are relaxed for that
step (the caller clips the torques) and the result says so.

Joint limits (``joint_limits > 0`` rows, optional): the joints' accelerations
are affine in the wrenches too, ``vdot_s = a_0 + G f`` (``update``'s
``accelerations``), and each kept joint's row holds ``vdot_min - a_0 <= G f
<= vdot_max - a_0`` up to a slack ``s >= 0`` (``G f + s >= ...``, ``G f - s
<= ...``, each row scaled to a unit ``G`` row) that costs ``w_lim |s|^2``
(``s`` in rad/s^2; ``QPSolution.limit_slack`` is the largest). A limit the
wrenches cannot keep (a joint they hardly move) costs its slack, and the
momentum error the solve trades for it at ``w_lim`` per (rad/s^2)^2 against
``w_H`` per N^2, instead of making the problem infeasible; one they can keep
is kept.

Every step only updates coefficients of the bindings made at construction
(``UpdateCoefficients``, ``set_bounds``); the program is never rebuilt.

The torque rows and the kept joints' rows enter a solve only where needed
(``solve``): the first solve has the contacts' rows alone (the others'
bounds +-inf, which the solvers drop); each group of rows its optimum
misses (by more than ``ROW_TOLERANCE``) is bounded and the program solved
again. An optimum that keeps every row is the full problem's (its feasible
set holds the full one's, which holds the optimum), so the result is the
full problem's up to the solver's tolerance; the solves are smaller (the
torque rows are dense in the wrenches).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from pydrake.solvers import (
    ClarabelSolver,
    MathematicalProgram,
    OsqpSolver,
    SolverOptions,
)

from ...common.errors import InputError
from .contacts import Contact

SOLVERS = ("clarabel", "osqp")
# How far (N m on a torque row, N on a kept joint's unit-scaled row) an
# optimum may miss a row left out of its solve and still be taken.
ROW_TOLERANCE = 1e-6


@dataclass
class QPSolution:
    """One solve: the wrenches, whether they are the solver's optimum, and its cost."""

    wrenches: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (6 n,)
    success: bool = False
    torque_limits_relaxed: bool = False
    limit_slack: float = 0.0  # rad/s^2, the most a kept joint's bound is missed by
    solve_time_s: float = 0.0  # the solver calls of this step, wall clock
    status: str = "not solved"


def _check_arguments(contacts, num_torques, solver, joint_limits, **weights) -> None:
    """InputError naming the first of ``MomentumQP``'s arguments that cannot work."""
    if not contacts or not all(isinstance(c, Contact) for c in contacts):
        raise InputError("contacts must be a non-empty sequence of Contact")
    if not (isinstance(num_torques, int) and num_torques > 0):
        raise InputError(f"num_torques must be a positive integer, got {num_torques!r}")
    if solver not in SOLVERS:
        raise InputError(f"solver must be one of {SOLVERS}, got {solver!r}")
    if not (isinstance(joint_limits, int) and 0 <= joint_limits <= num_torques):
        raise InputError(f"joint_limits must be an integer in [0, {num_torques}], "
                         f"got {joint_limits!r}")
    for name, value in weights.items():
        if not (np.isfinite(value) and value >= 0.0):
            raise InputError(f"{name} must be a finite number >= 0, got {value!r}")
    if joint_limits and not weights["limit_weight"] > 0.0:
        raise InputError(f"limit_weight must be > 0 with joint limits, "
                         f"got {weights['limit_weight']!r}")
    if not any(weights[k] for k in ("momentum_weight", "torque_weight",
                                    "wrench_regularization")):
        raise InputError("momentum_weight, torque_weight, wrench_regularization are all 0")


def _solver(name: str):
    """The solver called ``name`` and its options."""
    options = SolverOptions()
    if name == "clarabel":
        # The rows are already of unit scale (cone, CoP, torque rows), and
        # Clarabel's equilibration costs more than it saves at this size.
        # The wrenches' cost is badly conditioned (w_f = 1e-6 against the
        # momentum's 1 on forces of hundreds of N): the torques are weakly
        # determined by the cost, and the default duality-gap tolerance
        # (1e-8 relative to a cost of order |Hdot*|^2) leaves them up to a
        # few hundredths of a N m from the optimum. At 1e-10, and without the
        # KKT solves' iterative refinement (which costs time here without
        # making the optimum more accurate), they are nearer it and cheaper
        # to reach (tests/test_momentum_qp.py checks them against a solve at
        # 1e-11, to 1e-4 N m).
        for key, value in (("equilibrate_enable", False),
                           ("iterative_refinement_enable", False),
                           ("tol_gap_abs", 1e-10), ("tol_gap_rel", 1e-10)):
            options.SetOption(ClarabelSolver.id(), key, value)
        return ClarabelSolver(), options
    # Tight tolerances and solution polishing: the wrenches feed the
    # torques directly, so the default 1e-3-level accuracy is too coarse.
    for key, value in (("eps_abs", 1e-6), ("eps_rel", 1e-6),
                       ("polishing", 1), ("max_iter", 20000)):
        options.SetOption(OsqpSolver.id(), key, value)
    return OsqpSolver(), options


class MomentumQP:
    """The wrench QP: fixed-size variables, coefficients updated every step."""

    def __init__(self, contacts: Sequence[Contact], num_torques: int, *,
                 solver: str = "clarabel", momentum_weight: float = 1.0,
                 torque_weight: float = 1e-3, wrench_regularization: float = 1e-6,
                 joint_limits: int = 0, limit_weight: float = 1e2,
                 posture_weight: float = 0.0):
        _check_arguments(contacts, num_torques, solver, joint_limits,
                         momentum_weight=momentum_weight, torque_weight=torque_weight,
                         wrench_regularization=wrench_regularization,
                         limit_weight=limit_weight, posture_weight=posture_weight)
        self.contacts = tuple(contacts)
        self.posture_weight = float(posture_weight)
        self.num_torques = num_torques
        self.weights = (float(momentum_weight), float(torque_weight),
                        float(wrench_regularization))
        n, k = 6 * len(self.contacts), joint_limits
        self.joint_limits, self._limit_weight = k, float(limit_weight)
        self._prog = prog = MathematicalProgram()
        self._f = f = prog.NewContinuousVariables(n, "f")
        # The variables: the wrenches, then a slack per kept joint (none
        # without joint limits). One binding of each kind over all of them, so
        # each step updates one cost, one coefficient matrix and one box.
        x = np.concatenate([f, prog.NewContinuousVariables(k, "s")]) if k else f
        self._cost = prog.AddQuadraticCost(np.eye(n + k), np.zeros(n + k), x, is_convex=True)
        self._Q, self._b = np.zeros((n + k, n + k)), np.zeros(n + k)
        # The inequality rows: the contacts' (stacked), the torques', and the
        # kept joints' [G I; G -I].
        m = self._contact_layout()
        rows = m + num_torques + 2 * k
        self._A_rows = np.zeros((rows, n + k))
        self._A_rows[m + num_torques:m + num_torques + k, n:] = np.eye(k)
        self._A_rows[m + num_torques + k:, n:] = -np.eye(k)
        # The rows left out of a solve until its optimum misses them (solve).
        self._groups = {"torques": slice(m, m + num_torques),
                        "limits": slice(m + num_torques, rows)}
        self._inequalities = prog.AddLinearConstraint(
            self._A_rows, np.full(rows, -np.inf), np.full(rows, np.inf), x)
        # The slacks' s >= 0 (the wrenches are free).
        self._bounds = prog.AddBoundingBoxConstraint(
            np.concatenate([np.full(n, -np.inf), np.zeros(k)]), np.full(n + k, np.inf), x)
        self._diagonal = np.arange(n) * (n + k + 1)  # the wrenches' diagonal in Q.flat
        self._solver, self._options = _solver(solver)
        self._guess = np.zeros(prog.num_vars())  # the last optimum, all variables
        self._scale = np.ones(k)  # the kept joints' row scales (update)
        self._inactive = np.zeros(n, dtype=bool)
        self._lb = np.full(rows, -np.inf)
        self._ub = np.full(rows, np.inf)
        self._bounded = False

    def _contact_layout(self) -> int:
        """The contacts' rows (local ``G w_C <= g`` and one more bounding the
        normal force from above, ``update``'s ``force_limits``; none by
        default), stacked, with the indices ``update`` writes them through;
        returns their number."""
        local = [(np.vstack([G, np.eye(6)[5]]), np.append(g, np.inf))
                 for G, g in (c.local_constraints() for c in self.contacts)]
        sizes = [len(g) for _, g in local]
        starts = np.cumsum([0] + sizes[:-1])
        m = sum(sizes)
        self._ub_contacts = np.concatenate([g for _, g in local])
        # Each row's [G_tau; G_f] (2 x 3), turned into the world by R_CW.
        self._G_local = np.vstack([G for G, _ in local]).reshape(m, 2, 3)
        self._row_contact = np.repeat(np.arange(len(local)), sizes)
        self._block = (np.repeat(np.arange(m), 6),
                       (6 * self._row_contact[:, None] + np.arange(6)).ravel())
        self._f_max_rows = starts + np.array(sizes) - 1
        self._f_min_rows = starts + np.array([c.facets for c in self.contacts])
        self._f_min = np.array([c.f_min for c in self.contacts])
        return m

    @property
    def num_wrenches(self) -> int:
        return 6 * len(self.contacts)

    @property
    def program(self) -> MathematicalProgram:
        """The program made at construction (the same object every step)."""
        return self._prog

    def update(self, A: np.ndarray, momentum_target: np.ndarray, Sigma: np.ndarray,
               tau_model: np.ndarray, rotations: Sequence[np.ndarray],
               active: Sequence[bool], tau_min: np.ndarray, tau_max: np.ndarray,
               accelerations=None, force_limits=None, posture=None) -> None:
        """Set this step's coefficients.

        ``A`` (6 x 6n) maps the wrenches to the rate of centroidal momentum,
        ``momentum_target = Hdot* - W_g``; ``Sigma`` (nu x 6n) and
        ``tau_model`` (nu) give ``tau``; ``rotations[i]`` is ``R_WC`` of
        contact i; ``active[i]`` whether it carries a wrench.
        ``accelerations`` (with ``joint_limits`` rows): ``(G, a_0, vdot_min,
        vdot_max)`` of the kept joints (``G`` k x 6n, the rest k), the
        acceleration bounds ``+-inf`` where a joint has none.
        ``force_limits[i]`` (N, optional): the most normal force active
        contact i may carry (``inf``: no bound); below the contact's
        ``f_min`` it is also its least. ``posture`` (with ``posture_weight``):
        ``(G, a_0, u_0, I, share)``, all the actuated joints' accelerations
        ``a_0 + G f``, their postural torques and inertias, and the cost's
        share of ``posture_weight`` this step (the posture cost).
        """
        n, nu, k = self.num_wrenches, self.num_torques, self.joint_limits
        if (accelerations is None) != (k == 0):
            raise InputError(f"accelerations must be given exactly when the QP keeps joint "
                             f"limits (joint_limits = {k})")
        w_H, w_tau, w_f = self.weights
        A_rows, m = self._A_rows, len(self._ub_contacts)
        lb, ub = np.full(len(A_rows), -np.inf), np.full(len(A_rows), np.inf)
        off = self._contact_rows(rotations, active, force_limits, ub)
        # 0.5 x^T Q x + b^T x is the cost above less its constant.
        Q, b = self._Q, self._b
        Q[:n, :n] = (2.0 * w_H) * (A.T @ A) + (2.0 * w_tau) * (Sigma.T @ Sigma)
        b[:n] = (-2.0 * w_H) * (A.T @ momentum_target) + (2.0 * w_tau) * (Sigma.T @ tau_model)
        Q.flat[self._diagonal] += 2.0 * w_f
        if posture is not None and self.posture_weight > 0.0:
            self._add_posture_cost(Q, b, *posture)
        A_rows[m:m + nu, :n] = Sigma
        lb[m:m + nu] = np.asarray(tau_min) - tau_model
        ub[m:m + nu] = np.asarray(tau_max) - tau_model
        if k:
            # Each kept joint's rows scaled to a unit row of G (the solver's
            # iterations grow with badly scaled rows); its slack is then
            # s / |G_j|, so its cost is w_lim |G_j|^2 (s / |G_j|)^2.
            G_joints, a0, vdot_min, vdot_max = accelerations
            # A row the wrenches do not move is left unscaled (it costs its slack).
            norms = np.linalg.norm(G_joints, axis=1)
            scale = np.where(norms > 1e-9, 1.0 / np.maximum(norms, 1e-9), 1.0)
            self._scale = scale
            Q[n:, n:] = np.diag(2.0 * self._limit_weight / scale**2)
            A_rows[m + nu:m + nu + k, :n] = A_rows[m + nu + k:, :n] = scale[:, None] * G_joints
            lb[m + nu:m + nu + k] = scale * (np.asarray(vdot_min) - a0)
            ub[m + nu + k:] = scale * (np.asarray(vdot_max) - a0)
        if off.any():  # the inactive wrenches, out of the rows and the cross terms
            Qw = Q[:n, :n]
            Qw[off] = Qw[:, off] = b[:n][off] = A_rows[:, :n][:, off] = 0.0
            Q.flat[self._diagonal[off]] = 2.0  # |w_i|^2
        self._cost.evaluator().UpdateCoefficients(Q, b, 0.0, True)
        self._lb, self._ub = lb, ub
        self._inequalities.evaluator().UpdateCoefficients(A_rows, *self._stage_bounds(()))
        self._bounded = False  # whether a group's rows are bounded in the program
        self._inactive = off

    def _add_posture_cost(self, Q, b, G, a0, u0, inertia, share) -> None:
        """Adds ``share w_post |I (a_0 + G f) - u_0|^2`` to the cost (in place):
        the joints' accelerations, as torques on their inertias, against the
        postural torques."""
        n = self.num_wrenches
        Gs, r = inertia[:, None] * G, inertia * a0 - u0
        w_post = share * self.posture_weight
        Q[:n, :n] += 2.0 * w_post * Gs.T @ Gs
        b[:n] += 2.0 * w_post * Gs.T @ r

    def _contact_rows(self, rotations, active, force_limits, ub):
        """The contacts' rows of ``A_rows`` and their upper bounds (in
        place): an active contact's cone, CoP and normal rows, an inactive
        one's relaxed; returns which wrench variables are inactive."""
        R = np.asarray(rotations)[self._row_contact]  # R_WC of each row's contact
        # G blkdiag(R_CW, R_CW), row by row: [G_tau R_WC^T, G_f R_WC^T].
        self._A_rows[self._block] = np.matmul(self._G_local, R.transpose(0, 2, 1)).ravel()
        on = np.asarray(active, dtype=float) > 0.0
        m = len(self._ub_contacts)
        ub[:m] = np.where(on[self._row_contact], self._ub_contacts, np.inf)
        if force_limits is not None:
            f_max = np.asarray(force_limits, dtype=float)
            bounded = on & np.isfinite(f_max)
            f_max = np.maximum(f_max[bounded], 0.0)
            ub[self._f_max_rows[bounded]] = f_max
            # The row f_z >= f_min, lowered to f_max where that is less.
            ub[self._f_min_rows[bounded]] = -np.minimum(self._f_min[bounded], f_max)
        return np.repeat(~on, 6)

    def _stage_bounds(self, groups):
        """The rows' bounds with only ``groups`` (of ``self._groups``) besides
        the contacts' bounded, the others +-inf."""
        lb, ub = self._lb.copy(), self._ub.copy()
        for name, rows in self._groups.items():
            if name not in groups:
                lb[rows], ub[rows] = -np.inf, np.inf
        return lb, ub

    def _missed(self, x, names) -> list:
        """The groups of ``names`` whose rows ``x`` misses by more than the tolerance."""
        first = self._groups["torques"].start
        y = self._A_rows[first:] @ x
        out = (y < self._lb[first:] - ROW_TOLERANCE) | (y > self._ub[first:] + ROW_TOLERANCE)
        return [name for name in names if out[self._groups[name].start - first:
                                               self._groups[name].stop - first].any()]

    def _solve_staged(self):
        """``(result, groups bounded, torque limits relaxed)``: solves from
        the contacts' rows alone, adding each group of rows the optimum
        misses; a solve that fails with the torque rows is redone without
        them (the torque limits relaxed for the step)."""
        groups, relaxed = [], False
        allowed = [name for name in self._groups
                   if self._groups[name].stop > self._groups[name].start]
        if self._bounded:  # a solve again since the update: from the contacts' rows again
            self._inequalities.evaluator().set_bounds(*self._stage_bounds(()))
        while True:
            result = self._solver.Solve(self._prog, self._guess, self._options)
            if not result.is_success():
                relaxed = True
                if "torques" not in groups:
                    return result, groups, relaxed
                groups.remove("torques")
                allowed.remove("torques")
            else:
                missed = self._missed(result.GetSolution(),
                                      [g for g in allowed if g not in groups])
                if not missed:
                    return result, groups, relaxed
                groups += missed
            self._inequalities.evaluator().set_bounds(*self._stage_bounds(groups))
            self._bounded = bool(groups)

    def solve(self) -> QPSolution:
        """Solve with this step's coefficients (torque limits relaxed if infeasible)."""
        start = time.perf_counter()
        result, groups, relaxed = self._solve_staged()
        elapsed = time.perf_counter() - start
        success = result.is_success()
        # A failed solve keeps the last optimum (reported as not a success).
        if success:
            self._guess = np.array(result.GetSolution(), dtype=float)
            if "limits" not in groups:
                self._guess[self.num_wrenches:] = 0.0  # no kept row missed: no slack
        wrenches = self._guess[:self.num_wrenches].copy()
        wrenches[self._inactive] = 0.0  # exactly, not to the solver's tolerance
        if success:
            self._guess[:self.num_wrenches] = wrenches
        slack = self._guess[self.num_wrenches:] / self._scale if success else np.zeros(0)
        return QPSolution(wrenches=wrenches.copy(), success=success,
                          torque_limits_relaxed=relaxed, solve_time_s=elapsed,
                          status=str(result.get_solution_result()),
                          limit_slack=float(slack.max()) if slack.size else 0.0)
