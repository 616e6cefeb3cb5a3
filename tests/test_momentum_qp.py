"""The momentum-based QP controller checked against the equations, recomputed with Drake.

The fixture is the raw whole-body iCub of icub-models with a floating base
(``benchmarks/momentum_qp.py``: ``floating_icub``), soles at z = 0. After a
solve, the test recomputes independently of the controller's algebra:
``vdot = M^-1 (B tau + sum J_c^T w_c - h)`` from Drake's mass matrix and bias
terms, the rate of centroidal momentum by central differences of Drake's
``CalcSpatialMomentumInWorldAboutPoint`` along ``(v, vdot)``, the contact
accelerations ``J_c vdot + Jdot_c v``, and each wrench in its contact frame
against the circular friction cone, the CoP rectangle and ``f_z >= f_min``.
The closed-loop tests run the controller (10 ms) on the discrete SAP plant
(1 ms, point contacts of spheres under the soles and the pelvis): standing,
a CoM move, a move onto one foot that drops the other contact, and seated on
a stool with three contacts.
"""

from __future__ import annotations

import importlib.util
import pathlib

import numpy as np
import pytest
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.solvers import ClarabelSolver, MathematicalProgram, SolverOptions
from pydrake.systems.analysis import Simulator
from pydrake.systems.primitives import ConstantVectorSource, TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from trajadv_drake.common.errors import InputError
from trajadv_drake.method.whole_body.contacts import (
    Contact,
    centre_of_pressure,
    world_constraints,
    wrench_in_frame,
)
from trajadv_drake.method.whole_body.momentum_controller import MomentumController, MomentumGains
from trajadv_drake.method.whole_body.momentum_qp import MomentumQP

_spec = importlib.util.spec_from_file_location(
    "momentum_qp_bench", pathlib.Path(__file__).parents[1] / "benchmarks" / "momentum_qp.py")
bench = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bench)

TOL_N = 1e-3 * 9.81 * 33.0  # 1e-3 of the robot's weight, N (and Nm)


@pytest.fixture(scope="module")
def icub():
    _, plant, q0 = bench.floating_icub()
    return plant, q0


def _state(plant, q0, seed=1, speed=0.02):
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, q0)
    plant.SetVelocities(ctx, speed * np.random.default_rng(seed).standard_normal(
        plant.num_velocities()))
    return ctx


def _momentum(plant, q, v):
    ctx = plant.CreateDefaultContext()
    q = q.copy()
    q[:4] /= np.linalg.norm(q[:4])  # the base quaternion (the first 4 positions)
    plant.SetPositions(ctx, q)
    plant.SetVelocities(ctx, v)
    L = plant.CalcSpatialMomentumInWorldAboutPoint(
        ctx, plant.CalcCenterOfMassPositionInWorld(ctx))
    return np.concatenate([L.rotational(), L.translational()])


def _recompute(plant, ctx, contacts, tau, wrenches):
    """vdot, Hdot (finite differences) and contact accelerations, by Drake alone."""
    kV, W = JacobianWrtVariable.kV, plant.world_frame()
    M = plant.CalcMassMatrix(ctx)
    h = plant.CalcBiasTerm(ctx) - plant.CalcGravityGeneralizedForces(ctx)
    # The plant's joint damping, a generalized force -D v of its dynamics.
    for index in plant.GetJointIndices():
        joint = plant.get_joint(index)
        if joint.num_velocities() == 1:
            h[joint.velocity_start()] += (joint.GetDampingVector(ctx)[0]
                                          * plant.GetVelocities(ctx)[joint.velocity_start()])
    gen = plant.MakeActuationMatrix() @ tau
    jac, bias = [], []
    for i, c in enumerate(contacts):
        frame = plant.GetFrameByName(c.frame)
        J = plant.CalcJacobianSpatialVelocity(ctx, kV, frame, np.zeros(3), W, W)
        gen = gen + J.T @ wrenches[6 * i:6 * i + 6]
        jac.append(J)
        bias.append(plant.CalcBiasSpatialAcceleration(ctx, kV, frame, np.zeros(3), W, W)
                    .get_coeffs())
    vdot = np.linalg.solve(M, gen - h)
    q, v = plant.GetPositions(ctx), plant.GetVelocities(ctx)
    qdot, eps = plant.MapVelocityToQDot(ctx, v), 1e-6
    Hdot = (_momentum(plant, q + eps * qdot, v + eps * vdot)
            - _momentum(plant, q - eps * qdot, v - eps * vdot)) / (2 * eps)
    contact_acc = [J @ vdot + a for J, a in zip(jac, bias)]
    return vdot, Hdot, contact_acc


def _check_wrenches(plant, ctx, contacts, wrenches, active):
    for i, c in enumerate(contacts):
        w_W = wrenches[6 * i:6 * i + 6]
        if not active[i]:
            assert np.all(w_W == 0.0), f"inactive contact {c.frame} carries {w_W}"
            continue
        R_WC = plant.GetFrameByName(c.frame).CalcPoseInWorld(ctx).rotation().matrix()
        w_C = wrench_in_frame(w_W, R_WC)
        fz = w_C[5]
        assert fz >= c.f_min - 1e-4
        assert np.hypot(w_C[3], w_C[4]) <= c.mu * fz + 1e-4  # inside the true cone
        x, y = centre_of_pressure(w_C)
        assert c.x_range[0] - 1e-6 <= x <= c.x_range[1] + 1e-6
        assert c.y_range[0] - 1e-6 <= y <= c.y_range[1] + 1e-6
        assert abs(w_C[2]) <= c.mu_torsion * fz + 1e-4


def test_contact_rows_are_the_inscribed_cone_and_the_cop_rectangle():
    c = Contact("sole", x_range=(-0.05, 0.10), y_range=(-0.025, 0.025), mu=0.5, f_min=10.0)
    G, g = c.local_constraints()
    assert G.shape == (19, 6)  # the authors' 19 rows for one foot (12 facets)
    fz = 100.0

    def inside(f_t=(0.0, 0.0), cop=(0.0, 0.0), tau_z=0.0, fz=fz):
        w = np.array([cop[1] * fz, -cop[0] * fz, tau_z, *f_t, fz])  # pressure at the CoP
        return bool(np.all(G @ w <= g + 1e-9))

    for k in range(12):  # the polygon's vertices are on the circle |f_t| = mu f_z
        a, b = 2 * np.pi * k / 12, 2 * np.pi * (k + 0.5) / 12
        assert inside(0.5 * fz * np.array([np.cos(a), np.sin(a)]))
        assert not inside(0.5 * fz * np.array([np.cos(b), np.sin(b)]))
        assert inside(0.48 * fz * np.array([np.cos(b), np.sin(b)]))
    assert inside(cop=(0.10, 0.025)) and inside(cop=(-0.05, -0.025))
    assert not inside(cop=(0.101, 0.0)) and not inside(cop=(0.0, -0.026))
    assert inside(tau_z=0.99 * c.mu_torsion * fz) and not inside(tau_z=1.01 * c.mu_torsion * fz)
    assert inside(fz=10.0) and not inside(fz=9.9)


def _solve(plant, q0, com_acc, active, seed=1, **kwargs):
    contacts = bench.contacts()
    ctrl = MomentumController(plant, contacts, **kwargs)
    ctx = _state(plant, q0, seed)
    ref = np.concatenate([plant.CalcCenterOfMassPositionInWorld(ctx), np.zeros(3), com_acc])
    tau, sol, terms, target = ctrl.compute(ctx, ref, np.asarray(active, bool),
                                           q0[ctrl.dynamics.act_q], np.zeros(3))
    return ctrl, ctx, contacts, tau, sol, target


def test_feasible_demand_is_met_and_constraints_hold(icub):
    plant, q0 = icub
    active = [True, True, False]
    ctrl, ctx, contacts, tau, sol, target = _solve(plant, q0, np.array([0.3, -0.2, 0.5]),
                                                   active)
    assert sol.success and not sol.torque_limits_relaxed
    vdot, Hdot, contact_acc = _recompute(plant, ctx, contacts, tau, sol.wrenches)
    assert np.max(np.abs(Hdot - target)) < TOL_N, (Hdot, target)
    for i in (0, 1):  # the rigid contacts do not accelerate (eq. 6 of momentumBasedController.m)
        assert np.max(np.abs(contact_acc[i])) < 1e-3, contact_acc[i]
    _check_wrenches(plant, ctx, contacts, sol.wrenches, active)
    assert np.all(np.abs(tau) <= bench.TORQUE_LIMIT + 1e-9)
    # The QP's own constraint on the torques: tau is not clipped.
    terms = ctrl.dynamics.calc(ctx, np.asarray(active), np.zeros(23))
    assert terms.A.shape == (6, 18)


def test_infeasible_pull_degrades_gracefully(icub):
    plant, q0 = icub
    active = [True, True, False]
    # Falling faster than gravity would need the ground to pull the feet.
    ctrl, ctx, contacts, tau, sol, target = _solve(plant, q0, np.array([0.0, 0.0, -15.0]),
                                                   active)
    assert sol.success
    _check_wrenches(plant, ctx, contacts, sol.wrenches, active)
    w = sol.wrenches.reshape(3, 6)
    assert np.allclose(w[:2, 5], contacts[0].f_min, atol=1e-3)  # the least push
    vdot, Hdot, _ = _recompute(plant, ctx, contacts, tau, sol.wrenches)
    # The achieved rate is what the wrenches and gravity make, not the demand.
    achieved = np.concatenate([np.zeros(3), w[:2, 3:].sum(0)]) + np.array(
        [0, 0, 0, 0, 0, -9.81 * plant.CalcTotalMass(ctx)])
    assert np.max(np.abs(Hdot[3:] - achieved[3:])) < TOL_N
    assert abs(Hdot[5] - target[5]) > 100.0
    assert np.all(np.abs(tau) <= bench.TORQUE_LIMIT + 1e-9)


def test_friction_limited_push_and_three_contacts(icub):
    plant, q0 = icub
    # A sideways acceleration beyond mu g, with the (rotated) seat contact active too.
    active = [True, True, True]
    ctrl, ctx, contacts, tau, sol, target = _solve(plant, q0, np.array([6.0, 0.0, 0.0]),
                                                   active, seed=3)
    assert sol.success
    _check_wrenches(plant, ctx, contacts, sol.wrenches, active)
    _, _, contact_acc = _recompute(plant, ctx, contacts, tau, sol.wrenches)
    assert max(np.max(np.abs(a)) for a in contact_acc) < 1e-3


def test_unreachable_torque_limits_are_relaxed_and_the_torques_clipped(icub):
    plant, q0 = icub
    active = [True, True, False]
    ctrl, ctx, contacts, tau, sol, target = _solve(plant, q0, np.zeros(3), active,
                                                   torque_limits=0.5)
    assert sol.success and sol.torque_limits_relaxed
    assert np.all(np.abs(tau) <= 0.5)
    _check_wrenches(plant, ctx, contacts, sol.wrenches, active)


def test_the_joint_accelerations_are_the_dynamics_affine_in_the_wrenches(icub):
    plant, q0 = icub
    active = np.array([True, True, False])
    ctrl = MomentumController(plant, bench.contacts())
    ctx, dyn = _state(plant, q0), ctrl.dynamics
    u0 = np.random.default_rng(4).standard_normal(23)
    terms = dyn.calc(ctx, active, u0, accelerations=True)
    for seed in (5, 6):
        f = 50.0 * np.random.default_rng(seed).standard_normal(18)
        f[12:] = 0.0  # the inactive contact carries nothing
        tau = terms.tau_model + terms.Sigma @ f
        vdot, _, _ = _recompute(plant, ctx, bench.contacts(), tau, f)
        assert np.allclose(terms.vdot_offset + terms.vdot_map @ f, vdot[dyn.act_v],
                           rtol=1e-9, atol=1e-8)
    assert dyn.calc(ctx, active, u0).vdot_map is None  # only where asked for


def test_the_qp_keeps_a_joint_acceleration_bound_it_can_and_survives_one_it_cannot(icub):
    plant, q0 = icub
    active = np.array([True, True, False])
    contacts = bench.contacts()
    ctx = _state(plant, q0)
    dyn = MomentumController(plant, contacts).dynamics
    terms = dyn.calc(ctx, active, np.zeros(23), accelerations=True)
    demand = np.array([0.0, 0.0, 0.0, 10.0, -5.0, 9.81 * terms.mass + 30.0])
    limits = np.full(23, bench.TORQUE_LIMIT)

    def solve(low, high):  # the bounds of joint j
        qp = MomentumQP(contacts, 23, joint_limits=1)
        qp.update(terms.A, demand, terms.Sigma, terms.tau_model, terms.rotations, active,
                  -limits, limits, (terms.vdot_map[[j]], terms.vdot_offset[[j]],
                                    np.array([low]), np.array([high])))
        return qp.solve()

    free = MomentumQP(contacts, 23)
    free.update(terms.A, demand, terms.Sigma, terms.tau_model, terms.rotations, active,
                -limits, limits)
    f0 = free.solve().wrenches
    vdot0 = terms.vdot_offset + terms.vdot_map @ f0
    # The joint the wrenches move most, its acceleration bounded to half the free one's.
    j = int(np.argmax(np.abs(terms.vdot_map).sum(axis=1)))
    half = 0.5 * vdot0[j]
    sol = solve(-np.inf, half) if half > 0 else solve(half, np.inf)
    assert sol.success
    got = terms.vdot_offset[j] + terms.vdot_map[j] @ sol.wrenches
    assert abs(got) <= abs(half) + 1e-3 * abs(vdot0[j]), (got, half, vdot0[j])
    _check_wrenches(plant, ctx, contacts, sol.wrenches, active)
    # A bound the wrenches cannot keep (the joint they move least, 100 rad/s^2
    # above its free acceleration) costs its slack, not the solve: the
    # acceleration moves towards the bound, and what is missed is the slack.
    j = int(np.argmin(np.abs(terms.vdot_map).sum(axis=1)))
    sol = solve(vdot0[j] + 100.0, np.inf)
    assert sol.success and not sol.torque_limits_relaxed
    _check_wrenches(plant, ctx, contacts, sol.wrenches, active)
    got = terms.vdot_offset[j] + terms.vdot_map[j] @ sol.wrenches
    assert got > vdot0[j] + 1.0
    assert sol.limit_slack == pytest.approx(vdot0[j] + 100.0 - got, rel=1e-3)
    assert free.solve().limit_slack == 0.0
    with pytest.raises(InputError, match="joint_limits"):
        MomentumQP(contacts, 23, joint_limits=24)
    with pytest.raises(InputError, match="accelerations must be given"):
        MomentumQP(contacts, 23, joint_limits=1).update(
            terms.A, demand, terms.Sigma, terms.tau_model, terms.rotations, active,
            -limits, limits)
    with pytest.raises(InputError, match="limit_weight"):
        MomentumQP(contacts, 23, joint_limits=1, limit_weight=0.0)
    with pytest.raises(InputError, match="limit_margin 2.0 rad leaves nothing"):
        MomentumController(plant, contacts, joint_limits=("l_knee",), limit_margin=2.0)
    with pytest.raises(InputError, match="no actuated joint named 'nope'"):
        MomentumController(plant, contacts, joint_limits=("nope",))


def _tight_optimum(qp, terms, demand, active, limits):
    """The torques of the QP's problem (no kept joints), stated afresh from the
    module docstring's cost and rows, solved to tight tolerances."""
    n, (w_H, w_tau, w_f) = 6 * len(qp.contacts), qp.weights
    A, Sigma, tau_model = terms.A, terms.Sigma, terms.tau_model
    prog = MathematicalProgram()
    f = prog.NewContinuousVariables(n)
    prog.AddQuadraticCost(2.0 * (w_H * A.T @ A + w_tau * Sigma.T @ Sigma + w_f * np.eye(n)),
                          2.0 * (-w_H * A.T @ demand + w_tau * Sigma.T @ tau_model), f,
                          is_convex=True)
    for i, c in enumerate(qp.contacts):
        if active[i]:
            G, g = c.local_constraints()
            prog.AddLinearConstraint(world_constraints(G, terms.rotations[i]),
                                     np.full(len(g), -np.inf), g, f[6 * i:6 * i + 6])
        else:
            prog.AddBoundingBoxConstraint(0.0, 0.0, f[6 * i:6 * i + 6])
    prog.AddLinearConstraint(Sigma, -limits - tau_model, limits - tau_model, f)
    options = SolverOptions()
    for key in ("tol_gap_abs", "tol_gap_rel", "tol_feas", "tol_ktratio"):
        options.SetOption(ClarabelSolver.id(), key, 1e-11)
    result = ClarabelSolver().Solve(prog, None, options)
    assert result.is_success()
    return tau_model + Sigma @ result.GetSolution(f)


def _cost_of(qp, f):
    """The program's cost at the wrenches ``f`` (no joint limits: f is every variable)."""
    binding = qp.program.quadratic_costs()[0]
    return float(binding.evaluator().Eval(f)[0])


def test_the_posture_cost_is_the_joints_accelerations_against_the_postural_torques(icub):
    """``w_post share |I (a_0 + G f) - u_0|^2`` added to the cost, recomputed from
    the accelerations' map and compared as a difference of costs (the constant
    term cancels)."""
    plant, q0 = icub
    active = np.array([True, True, False])
    contacts = bench.contacts()
    ctx = _state(plant, q0)
    terms = MomentumController(plant, contacts).dynamics.calc(
        ctx, active, np.zeros(23), accelerations=True)
    rng = np.random.default_rng(7)
    u0, inertia = rng.standard_normal(23), 0.01 + rng.random(23)
    demand = np.array([0.0, 0.0, 0.0, 10.0, -5.0, 9.81 * terms.mass])
    limits = np.full(23, bench.TORQUE_LIMIT)
    costs = {}
    for weight, share in ((0.0, 1.0), (2.0, 0.25)):
        qp = MomentumQP(contacts, 23, posture_weight=weight)
        qp.update(terms.A, demand, terms.Sigma, terms.tau_model, terms.rotations, active,
                  -limits, limits,
                  posture=(terms.vdot_map, terms.vdot_offset, u0, inertia, share))
        costs[weight] = qp
    f1, f2 = (50.0 * rng.standard_normal(18) for _ in range(2))

    def posture(f):
        return 0.5 * np.sum((inertia * (terms.vdot_offset + terms.vdot_map @ f) - u0) ** 2)

    extra = [_cost_of(costs[2.0], f) - _cost_of(costs[0.0], f) for f in (f1, f2)]
    # MathematicalProgram's 0.5 x^T Q x + b^T x: twice the term, less its constant.
    assert extra[0] - extra[1] == pytest.approx(posture(f1) - posture(f2), rel=1e-9)


def test_a_force_limit_bounds_an_active_contacts_normal_force(icub):
    """``force_limits``: the contact's f_z at most the limit, and below f_min the
    limit is its least too; inf leaves the contact as it was."""
    plant, q0 = icub
    active = np.array([True, True, True])
    contacts = bench.contacts()
    ctx = _state(plant, q0)
    terms = MomentumController(plant, contacts).dynamics.calc(ctx, active, np.zeros(23))
    demand = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 9.81 * terms.mass])
    limits = np.full(23, bench.TORQUE_LIMIT)

    def normal_forces(force_limits):
        qp = MomentumQP(contacts, 23)
        qp.update(terms.A, demand, terms.Sigma, terms.tau_model, terms.rotations, active,
                  -limits, limits, force_limits=force_limits)
        sol = qp.solve()
        assert sol.success
        return [wrench_in_frame(sol.wrenches[6 * i:6 * i + 6], R)[5]
                for i, R in enumerate(terms.rotations)]

    free = normal_forces(None)
    assert normal_forces(np.full(3, np.inf)) == pytest.approx(free, abs=1e-6)
    i = int(np.argmax(free))
    for bound in (0.5 * free[i], 4.0):  # above and below f_min (10 N)
        limited = np.full(3, np.inf)
        limited[i] = bound
        assert normal_forces(limited)[i] <= bound + 1e-4
    assert normal_forces(limited)[i] >= 0.0 - 1e-4


def test_a_contacts_weight_in_the_projection_goes_to_zero_continuously(icub):
    """The torque map with a contact's rows weighted by a -> 0 tends to the map
    without the contact (the damped pseudo-inverse): no step when it leaves."""
    plant, q0 = icub
    contacts = bench.contacts()
    ctx = _state(plant, q0)
    dyn = MomentumController(plant, contacts, pinv_damping=0.1).dynamics
    u0 = np.random.default_rng(8).standard_normal(23)
    gone = dyn.calc(ctx, [1.0, 1.0, 0.0], u0)
    gaps = [np.abs(dyn.calc(ctx, [1.0, 1.0, a], u0).tau_model - gone.tau_model).max()
            for a in (1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5)]
    assert all(x > y for x, y in zip(gaps, gaps[1:]))
    # Below the damping's scale the gap is quadratic in the weight (a^2 over
    # the damping's square), so the contact's last rows leave without a step.
    assert gaps[4] < 1e-3 * gaps[0]
    assert gaps[5] / gaps[4] == pytest.approx(1e-2, rel=0.05)


def test_the_torque_rows_enter_the_solve_as_needed_and_the_optimum_is_the_full_problems(icub):
    """The first solve leaves the torque rows out; with limits its optimum
    misses they are bounded and it solves again. Either way the torques are
    those of the whole problem solved tightly, to 1e-4 N m (the solver's
    settings, ``momentum_qp._solver``)."""
    plant, q0 = icub
    active = np.array([True, True, False])
    contacts = bench.contacts()
    ctx = _state(plant, q0)
    terms = MomentumController(plant, contacts).dynamics.calc(ctx, active, np.zeros(23))
    demand = np.array([0.0, 0.0, 0.0, 10.0, -5.0, 9.81 * terms.mass + 30.0])
    loose = np.full(23, bench.TORQUE_LIMIT)
    qp = MomentumQP(contacts, 23)
    qp.update(terms.A, demand, terms.Sigma, terms.tau_model, terms.rotations, active,
              -loose, loose)
    sol = qp.solve()
    tau = terms.tau_model + terms.Sigma @ sol.wrenches
    assert sol.success and np.abs(tau).max() < 0.9 * bench.TORQUE_LIMIT
    assert np.abs(tau - _tight_optimum(qp, terms, demand, active, loose)).max() < 1e-4
    # Limits that bind the largest torques: met, and the optimum moves.
    tight = np.full(23, 0.8 * np.abs(tau).max())
    qp.update(terms.A, demand, terms.Sigma, terms.tau_model, terms.rotations, active,
              -tight, tight)
    bound = qp.solve()
    assert bound.success and not bound.torque_limits_relaxed
    tau_bound = terms.tau_model + terms.Sigma @ bound.wrenches
    assert np.abs(tau_bound).max() <= tight[0] + 1e-5
    assert np.abs(tau_bound).max() > tight[0] - 1e-3  # a limit binds
    assert np.abs(tau_bound - _tight_optimum(qp, terms, demand, active, tight)).max() < 1e-4
    _check_wrenches(plant, ctx, contacts, bound.wrenches, active)
    assert qp.solve().wrenches == pytest.approx(bound.wrenches, abs=1e-9)  # solved again


def test_the_program_is_built_once(icub):
    plant, q0 = icub
    ctrl = MomentumController(plant, bench.contacts(), solver="osqp")
    prog = ctrl.qp.program
    counts = (len(prog.GetAllCosts()), len(prog.GetAllConstraints()), prog.num_vars())
    ctx = _state(plant, q0)
    ref = np.concatenate([plant.CalcCenterOfMassPositionInWorld(ctx), np.zeros(6)])
    for active in ([1, 1, 0], [1, 0, 1], [1, 1, 1]):
        _, sol, _, _ = ctrl.compute(ctx, ref, np.asarray(active, bool),
                                    q0[ctrl.dynamics.act_q], np.zeros(3))
        assert sol.success
        _check_wrenches(plant, ctx, bench.contacts(), sol.wrenches, active)
    assert ctrl.qp.program is prog
    assert (len(prog.GetAllCosts()), len(prog.GetAllConstraints()), prog.num_vars()) == counts


def test_bad_arguments_are_one_line_input_errors(icub):
    plant, _ = icub
    with pytest.raises(InputError, match="x_range"):
        Contact("l_contact", x_range=(0.1, -0.1), y_range=(-0.02, 0.02))
    with pytest.raises(InputError, match="mu"):
        Contact("l_contact", x_range=(-0.1, 0.1), y_range=(-0.02, 0.02), mu=0.0)
    with pytest.raises(InputError, match="no frame named 'nowhere'"):
        MomentumController(plant, [Contact("nowhere", (-0.1, 0.1), (-0.1, 0.1))])
    with pytest.raises(InputError, match="gains.kp_posture"):
        MomentumController(plant, bench.contacts(), gains=MomentumGains(kp_posture=[1.0, 2.0]))
    with pytest.raises(InputError, match="solver"):
        MomentumQP(bench.contacts(), 23, solver="qpoases")
    with pytest.raises(InputError, match="period"):
        MomentumController(plant, bench.contacts(), period=0.0)


def _min_jerk(x0, delta, T, pieces=30):
    """``[x; xdot; xddot]`` of a minimum-jerk move by ``delta`` in ``T`` (first-order hold)."""
    times = np.linspace(0.0, T, pieces + 1)
    s = times / T
    pos, vel = 10 * s**3 - 15 * s**4 + 6 * s**5, (30 * s**2 - 60 * s**3 + 30 * s**4) / T
    acc = (60 * s - 180 * s**2 + 120 * s**3) / T**2
    return PiecewisePolynomial.FirstOrderHold(times, np.array(
        [np.concatenate([x0 + a * delta, b * delta, c * delta])
         for a, b, c in zip(pos, vel, acc)]).T)


def _standing_loop(com_reference=None, flags=None, seated=False, solver="clarabel"):
    """The SAP plant at 1 ms on flat ground under the 10 ms controller."""
    builder, plant, q0 = bench.floating_icub(time_step=1e-3, ground=True, seated=seated)
    ctrl = builder.AddSystem(MomentumController(plant, bench.contacts(), solver=solver))
    ctx0 = plant.CreateDefaultContext()
    plant.SetPositions(ctx0, q0)
    com0 = plant.CalcCenterOfMassPositionInWorld(ctx0)
    reference = com_reference(com0) if com_reference else PiecewisePolynomial(
        np.concatenate([com0, np.zeros(6)]))
    builder.Connect(builder.AddSystem(TrajectorySource(reference)).get_output_port(),
                    ctrl.GetInputPort("com_reference"))
    flags = flags or PiecewisePolynomial(np.array([1.0, 1.0, 0.0]))
    builder.Connect(builder.AddSystem(TrajectorySource(flags)).get_output_port(),
                    ctrl.GetInputPort("contacts_active"))
    src = builder.AddSystem(ConstantVectorSource(q0[ctrl.dynamics.act_q]))
    builder.Connect(src.get_output_port(), ctrl.GetInputPort("posture_reference"))
    builder.Connect(plant.get_state_output_port(), ctrl.GetInputPort("plant_state"))
    builder.Connect(ctrl.GetOutputPort("tau"), plant.get_actuation_input_port())
    sim = Simulator(builder.Build())
    plant.SetPositions(plant.GetMyMutableContextFromRoot(sim.get_mutable_context()), q0)
    return sim, plant, ctrl, reference


def _com_errors(sim, plant, ctrl, reference, seconds):
    """Largest CoM error from the reference (sampled at 50 ms) and QP failures."""
    context = sim.get_mutable_context()
    plant_ctx = plant.GetMyContextFromRoot(context)
    worst, failures = 0.0, 0
    for k in range(1, round(seconds / 0.05) + 1):
        sim.AdvanceTo(0.05 * k)
        com = plant.CalcCenterOfMassPositionInWorld(plant_ctx)
        x_d = reference.value(min(0.05 * k, reference.end_time())).ravel()[:3]
        worst = max(worst, float(np.linalg.norm(com - x_d)))
        info = ctrl.GetOutputPort("qp_info").Eval(ctrl.GetMyContextFromRoot(context))
        failures += info[0] < 0.5
    return worst, failures


def test_standing_closed_loop_holds_the_com():
    sim, plant, ctrl, reference = _standing_loop()
    worst, failures = _com_errors(sim, plant, ctrl, reference, 1.5)
    assert worst < 0.01, worst
    assert failures == 0
    context = sim.get_context()
    wrenches = ctrl.GetOutputPort("contact_wrenches").Eval(ctrl.GetMyContextFromRoot(context))
    weight = 9.81 * plant.CalcTotalMass(plant.GetMyContextFromRoot(context))
    assert abs(wrenches[5] + wrenches[11] - weight) < 0.05 * weight
    assert np.all(wrenches[12:] == 0.0)
    ctrl_ctx = ctrl.GetMyContextFromRoot(context)
    achieved = ctrl.GetOutputPort("momentum_rate").Eval(ctrl_ctx)
    desired = ctrl.GetOutputPort("momentum_rate_desired").Eval(ctrl_ctx)
    assert np.max(np.abs(achieved - desired)) < TOL_N


@pytest.mark.parametrize("solver", ["clarabel", "osqp"])
def test_standing_closed_loop_tracks_a_com_move(solver):
    """A minimum-jerk move of the CoM 3 cm forward and 3 cm down in 1.5 s."""
    sim, plant, ctrl, reference = _standing_loop(
        lambda com0: _min_jerk(com0, np.array([0.03, 0.0, -0.03]), 1.5), solver=solver)
    worst, failures = _com_errors(sim, plant, ctrl, reference, 2.0)
    assert worst < 0.005, worst
    assert failures == 0


def test_standing_closed_loop_moves_onto_one_foot_and_drops_the_other():
    """The CoM over the left sole in 1.5 s, then the right contact set inactive."""
    def over_left_foot(com0):
        _, plant, q0 = bench.floating_icub()
        ctx = plant.CreateDefaultContext()
        plant.SetPositions(ctx, q0)
        foot = plant.GetFrameByName("l_contact").CalcPoseInWorld(ctx).translation()
        return _min_jerk(com0, np.array([foot[0] + 0.02 - com0[0], foot[1] - com0[1], 0.0]),
                         1.5)

    flags = PiecewisePolynomial.ZeroOrderHold(
        [0.0, 1.8, 9.0], np.array([[1.0, 1.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]).T)
    sim, plant, ctrl, reference = _standing_loop(over_left_foot, flags)
    worst, failures = _com_errors(sim, plant, ctrl, reference, 2.6)
    assert worst < 0.005, worst
    assert failures == 0
    context = ctrl.GetMyContextFromRoot(sim.get_context())
    wrenches = ctrl.GetOutputPort("contact_wrenches").Eval(context)
    weight = 9.81 * plant.CalcTotalMass(plant.GetMyContextFromRoot(sim.get_context()))
    assert np.all(wrenches[6:] == 0.0)
    assert abs(wrenches[5] - weight) < 0.05 * weight


def test_seated_closed_loop_on_three_contacts_moves_the_com():
    """Seated on a stool (pelvis) with both feet down: the CoM 2 cm forward in 1.5 s."""
    sim, plant, ctrl, reference = _standing_loop(
        lambda com0: _min_jerk(com0, np.array([0.02, 0.0, 0.0]), 1.5),
        PiecewisePolynomial(np.ones(3)), seated=True)
    worst, failures = _com_errors(sim, plant, ctrl, reference, 2.0)
    assert worst < 0.01, worst
    assert failures == 0
    context = ctrl.GetMyContextFromRoot(sim.get_context())
    w = ctrl.GetOutputPort("contact_wrenches").Eval(context).reshape(3, 6)
    weight = 9.81 * plant.CalcTotalMass(plant.GetMyContextFromRoot(sim.get_context()))
    assert abs(w[:, 5].sum() - weight) < 0.05 * weight
    assert w[2, 5] > 0.5 * weight  # the seat carries most of it
