"""A task owns its rows: its mask (``masks``), the rows of ``[w; v]`` it constrains.

On the iCub leg (6 joints, the task frame its foot): an orientation-only and
a position-only ``FrameTask`` under the default controller command the
paper's ``xddot*`` (eq. control-objective-updated) on their rows, with the
postural task in the null space of ``Delta`` (eq.
normal-control-torques-compact), and in closed loop track their rows with
finite torques and leave the others free; a task that cannot be tracked is
refused in one line naming it and the controller; a push along a row the task
does not constrain is no push (psi stays t).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce, MultibodyPlant
from pydrake.multibody.tree import JacobianWrtVariable, SpatialInertia
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput

import trajadv_drake as ta
from trajadv_drake.common.errors import InputError
from trajadv_drake.method.controllers.controller import Controller
from trajadv_drake.method.core.advancement import Advancement
from trajadv_drake.method.core.classifier import Classifier
from trajadv_drake.method.core.config import TASKS
from trajadv_drake.method.tasks.masks import MASKS, ORIENTATION, POSE, POSITION, mask_name
from trajadv_drake.method.tasks.task import TaskTerms, task_label, task_rows
from trajadv_drake.robots.icub_leg import FOOT, HOME, add_leg_plant, make_leg_plant
from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import Scenario, WrenchPulse

KP, KD = 400.0, 40.0  # the default gains, every row
TURN = 0.3  # rad about world z: the path's rotation
SHIFT = np.array([0.03, 0.0, 0.0])  # m: the path's translation


@pytest.fixture(scope="module")
def leg():
    """The continuous leg: its EvalTimeDerivatives is the physics."""
    return make_leg_plant(time_step=0.0)


# --------------------------------------------------------------------------
# The masks
# --------------------------------------------------------------------------

class _Unmasked:
    """A user's task with no ``mask``: it constrains all six rows."""

    interaction_size = 6

    def __init__(self, plant, name="a user's task"):
        self.plant, self.name = plant, name


def test_a_task_names_its_rows(leg):
    foot = leg.GetFrameByName(FOOT)
    assert ta.FrameTask(leg, foot).mask == POSE  # the paper's task by default
    np.testing.assert_array_equal(task_rows(ta.FrameTask(leg, foot)), range(6))
    np.testing.assert_array_equal(
        task_rows(ta.FrameTask(leg, foot, mask=ORIENTATION)), [0, 1, 2])
    np.testing.assert_array_equal(
        task_rows(ta.FrameTask(leg, foot, mask=POSITION)), [3, 4, 5])
    np.testing.assert_array_equal(
        task_rows(ta.FrameTask(leg, foot, mask=np.array([1, 0, 0, 0, 1, 0], bool))),
        [0, 4])
    np.testing.assert_array_equal(task_rows(_Unmasked(leg)), range(6))
    assert task_label(_Unmasked(leg)) == "a user's task (pose)"
    assert task_label(ta.FrameTask(leg, foot, mask=ORIENTATION)) == \
        "frame 'r_foot' (orientation)"
    assert mask_name((True, False, False, False, False, True)) == "wx, vz"
    assert TASKS == tuple(MASKS) == ("pose", "position", "orientation")
    for bad, why in (((True,) * 5, "mask must be 6 booleans"),
                     ((1, 0, 0, 1, 1, 1), "mask must be 6 booleans"),
                     ("orientation", "mask must be 6 booleans"),
                     ((False,) * 6, "mask constrains no row")):
        with pytest.raises(InputError, match=f"^FrameTask frame 'r_foot': {why}") as e:
            ta.FrameTask(leg, foot, mask=bad)
        assert "\n" not in str(e.value)


def test_a_com_task_constrains_its_linear_rows():
    plant = MultibodyPlant(0.0)
    box = plant.AddRigidBody("box", SpatialInertia.SolidBoxWithMass(2.0, 0.1, 0.2, 0.3))
    plant.Finalize()  # a free body: a floating base
    task = ta.CoMTask(plant, [box.body_frame()])
    assert task.mask == POSITION
    np.testing.assert_array_equal(task_rows(task), [3, 4, 5])
    assert task_label(task) == "centre of mass (position)"


# --------------------------------------------------------------------------
# Eq. normal-control-torques-compact over the task's rows
# --------------------------------------------------------------------------

def _rotation_log(R: np.ndarray) -> np.ndarray:
    """The rotation vector of ``R`` (angle times axis), by Drake's AngleAxis."""
    angle_axis = RotationMatrix(R).ToAngleAxis()
    return angle_axis.angle() * angle_axis.axis()


def _task_acceleration(plant, context, frame, tau, wrench) -> np.ndarray:
    """``J vdot + Jdot v`` in the leg's own dynamics under ``tau`` and
    ``wrench`` (``[torque; force]`` at the frame's origin, world)."""
    plant.get_actuation_input_port().FixValue(context, tau)
    force = ExternallyAppliedSpatialForce()
    force.body_index = frame.body().index()
    force.p_BoBq_B = frame.GetFixedPoseInBodyFrame().translation()
    force.F_Bq_W = SpatialForce(tau=wrench[:3], f=wrench[3:])
    plant.get_applied_spatial_force_input_port().FixValue(context, [force])
    vdot = plant.EvalTimeDerivatives(context).CopyToVector()[plant.num_positions():]
    world = plant.world_frame()
    J = plant.CalcJacobianSpatialVelocity(context, JacobianWrtVariable.kV, frame,
                                          np.zeros(3), world, world)
    Jdot_v = plant.CalcBiasSpatialAcceleration(
        context, JacobianWrtVariable.kV, frame, np.zeros(3), world, world).get_coeffs()
    return J @ vdot + Jdot_v


@pytest.mark.parametrize("mask", [ORIENTATION, POSITION], ids=mask_name)
def test_the_controller_commands_xddot_star_on_the_task_rows_only(leg, mask):
    """At a seeded state off home, moving, pushed: the torques give the task
    acceleration ``xddot* = xddot_d - K_D xdot~ - K_P e`` on the task's rows
    in the leg's own dynamics, not on the others; the posture acts only in
    the null space (a new posture changes the torque, not those rows)."""
    frame = leg.GetFrameByName(FOOT)
    task = ta.FrameTask(leg, frame, mask=mask)
    rows = task_rows(task)
    free = np.setdiff1d(range(6), rows)
    rng = np.random.default_rng(36)
    q = np.asarray(HOME) + rng.uniform(-0.15, 0.15, 6)
    v = rng.uniform(-0.6, 0.6, 6)
    context = leg.CreateDefaultContext()
    leg.SetPositionsAndVelocities(context, np.concatenate([q, v]))
    X_WF = frame.CalcPoseInWorld(context)
    R_WD = X_WF.rotation().matrix() @ RotationMatrix.MakeXRotation(0.05).matrix()
    p_WD = X_WF.translation() + [0.01, -0.02, 0.005]
    x_d = np.concatenate([RotationMatrix(R_WD).ToQuaternion().wxyz(), p_WD])
    xdot_d = np.array([0.1, -0.2, 0.05, 0.03, 0.02, -0.04])
    xddot_d = np.array([0.5, 0.2, -0.3, -0.1, 0.2, 0.1])
    wrench = np.array([0.2, -0.1, 0.3, 4.0, -2.0, 3.0])

    def torques(posture):
        system = Controller(ta.Gains(torque_limit=1e6, pinv_damping=0.0),
                            actuation=leg.MakeActuationMatrix(), rows=rows,
                            posture=np.asarray(posture))
        own = system.CreateDefaultContext()
        system.GetInputPort("task_terms").FixValue(
            own, AbstractValue.Make(task.calc(context)))
        for name, value in (("x_d", x_d), ("xdot_d", xdot_d), ("xddot_d", xddot_d),
                            ("correction", np.zeros(6)), ("wrench_measured", wrench)):
            system.GetInputPort(name).FixValue(own, value)
        return system.GetOutputPort("tau_commanded").Eval(own).copy()

    world = leg.world_frame()
    J = leg.CalcJacobianSpatialVelocity(context, JacobianWrtVariable.kV, frame,
                                        np.zeros(3), world, world)
    error = np.concatenate([_rotation_log(X_WF.rotation().matrix() @ R_WD.T),
                            X_WF.translation() - p_WD])
    xddot_star = xddot_d - KD * (J @ v - xdot_d) - KP * error
    tau = torques(HOME)
    achieved = _task_acceleration(leg, context, frame, tau, wrench)
    # Solves with M and Delta Delta^T (no damping): round-off of O(10-100).
    np.testing.assert_allclose(achieved[rows], xddot_star[rows], atol=1e-8)
    assert np.abs(achieved[free] - xddot_star[free]).max() > 0.1  # not tracked
    tau_2 = torques(np.asarray(HOME) + [0.2, -0.1, 0.15, 0.3, -0.2, 0.1])
    assert np.abs(tau_2 - tau).max() > 1.0  # the null space acts...
    achieved_2 = _task_acceleration(leg, context, frame, tau_2, wrench)
    np.testing.assert_allclose(achieved_2[rows], xddot_star[rows], atol=1e-8)
    assert np.abs(achieved_2[free] - achieved[free]).max() > 0.1  # ...on the free rows


# --------------------------------------------------------------------------
# In closed loop
# --------------------------------------------------------------------------

def _leg_loop(task_of, config=None, duration=2.5):
    """The leg under the method, no push, tracking a via-point path that
    turns the foot ``TURN`` about world z and moves it ``SHIFT``, at rest at
    psi = 1.5. Returns (foot pose at the end, its start pose, the held
    torques, psi at the end)."""
    builder = DiagramBuilder()
    plant = add_leg_plant(builder)
    foot = plant.GetFrameByName(FOOT)
    X0 = foot.CalcPoseInWorld(plant.CreateDefaultContext())
    R1 = RotationMatrix.MakeZRotation(TURN) @ X0.rotation()
    path = ta.ViaPoints(X0.translation(), X0.rotation(), [X0.translation() + SHIFT],
                        [1.5], rotations=[R1])
    method = ta.AddTrajectoryAdvancement(builder, plant=plant, task=task_of(plant, foot),
                                         path=path, config=config)
    zero = builder.AddSystem(ConstantVectorSource(np.zeros(6)))
    builder.Connect(zero.get_output_port(), method.wrench_measured_input)
    tau = LogVectorOutput(method.tau_output, builder, publish_period=0.01)
    simulator = Simulator(builder.Build())
    simulator.AdvanceTo(duration)
    context = simulator.get_context()
    X = foot.CalcPoseInWorld(plant.GetMyContextFromRoot(context))
    psi = method.psi_output.Eval(method.diagram.GetMyContextFromRoot(context))[0]
    return X, RigidTransform(R1, X0.translation() + SHIFT), tau.FindLog(context).data(), psi


# The default posture_kd (5 N m s/rad) held over a 10 ms period is too much
# damping for the foot's inertia about the ankle (~0.013 kg m^2), a position
# task's null space: kd h / I ~ 4 > 2, so the null space rings to the torque
# limit; 0.5 holds it. An orientation task's null space (hip and knee, 0.09
# kg m^2 and up) runs on the defaults.
SETTINGS = {"pose": ta.Config(), "orientation": ta.Config(),
            "position": ta.Config(gains=ta.Gains(posture_kd=0.5))}


@pytest.mark.parametrize("name", ["orientation", "position", "pose"])
def test_a_masked_task_tracks_its_rows_and_leaves_the_others_free(name):
    mask = MASKS[name]
    X, goal, tau, psi = _leg_loop(lambda plant, foot: ta.FrameTask(plant, foot, mask=mask),
                                  SETTINGS[name])
    assert np.isfinite(tau).all() and np.abs(tau).max() < 20.0  # never saturated
    assert np.abs(tau).max() > 1.0  # the leg is held up
    angle = (X.rotation() @ goal.rotation().inverse()).ToAngleAxis().angle()
    distance = np.linalg.norm(X.translation() - goal.translation())
    assert psi == pytest.approx(2.5, abs=1e-9)  # no push: psi = t
    if mask[:3] == (True,) * 3:
        assert angle < 1e-4
    else:  # free: the foot does not turn with the path
        assert angle > 0.1
    if mask[3:] == (True,) * 3:
        assert distance < 1e-4
    else:  # free: the foot does not follow the path's position
        assert distance > 0.01


class _AngularRowsOnly:
    """The issue's orientation-only task, written in one file: the foot's
    terms with the linear rows zeroed. ``mask`` as given (None: none)."""

    interaction_size = 6

    def __init__(self, plant, frame, mask=None):
        self.plant = plant
        self.name = "angular rows of r_foot"
        self._frame = ta.FrameTask(plant, frame)
        if mask is not None:
            self.mask = mask

    def calc(self, plant_context) -> TaskTerms:
        terms = self._frame.calc(plant_context)
        for name in ("J", "Jdot_v", "twist", "Delta", "Omega", "Lambda"):
            getattr(terms, name)[3:] = 0.0
        return terms


@pytest.mark.parametrize("mode", ["advancement", "impedance"])
def test_a_task_that_cannot_move_its_rows_is_refused_naming_both(mode):
    """All six rows of a task with zero linear rows: Delta has rank 3 of 6
    (the default controller would invert it: NaN torques). Refused at the
    simulation's start, in one line; the same task declaring its mask runs."""
    config = ta.Config(gains=ta.Gains(mode=mode))
    with pytest.raises(InputError) as e:
        _leg_loop(lambda plant, foot: _AngularRowsOnly(plant, foot), config, 0.1)
    assert str(e.value) == (
        f"controller {mode} cannot track angular rows of r_foot (pose): its "
        "Jacobian rows (Delta = J M^-1 B) have rank 3 of 6 at the initial posture")
    X, goal, tau, _ = _leg_loop(
        lambda plant, foot: _AngularRowsOnly(plant, foot, ORIENTATION), config)
    assert np.isfinite(tau).all()
    if mode == "advancement":
        assert (X.rotation() @ goal.rotation().inverse()).ToAngleAxis().angle() < 1e-4


def _leg_sinusoid(shift=0.0, turn=0.0):
    """A builder with the leg, its foot, and the paper's sinusoid from the
    foot's pose moved ``shift`` along y and turned ``turn`` about z."""
    builder = DiagramBuilder()
    plant = add_leg_plant(builder)
    foot = plant.GetFrameByName(FOOT)
    X0 = foot.CalcPoseInWorld(plant.CreateDefaultContext())
    path = ta.Sinusoid(X0.translation() + [0.0, shift, 0.0],
                       RotationMatrix.MakeZRotation(turn) @ X0.rotation(),
                       axis="x", amplitude=0.05, frequency=0.1)
    return builder, plant, foot, path


def test_a_task_the_controller_cannot_use_is_refused_where_it_is_added():
    builder, plant, foot, path = _leg_sinusoid()
    deformation = ta.Config(gains=ta.Gains(mode="deformation"))
    with pytest.raises(InputError) as e:
        ta.AddTrajectoryAdvancement(builder, plant=plant, path=path, config=deformation,
                                    task=ta.FrameTask(plant, foot, mask=ORIENTATION))
    assert str(e.value) == (
        "controller deformation cannot track frame 'r_foot' (orientation): it "
        "deforms the position, and the task constrains no linear row")
    builder, plant, foot, path = _leg_sinusoid()
    ta.AddTrajectoryAdvancement(builder, plant=plant, path=path, config=deformation,
                                task=ta.FrameTask(plant, foot, mask=POSITION))
    # controller.task picks a frame's rows: a task given owns its own.
    builder, plant, foot, path = _leg_sinusoid()
    with pytest.raises(InputError, match=r"^controller.task is 'position': it picks a "
                       r"frame's rows; frame 'r_foot' declares its own \(mask\)$"):
        ta.AddTrajectoryAdvancement(
            builder, plant=plant, path=path, task=ta.FrameTask(plant, foot),
            config=ta.Config(gains=ta.Gains(task="position")))
    method = ta.AddTrajectoryAdvancement(
        builder, plant=plant, path=path, frame=foot,
        config=ta.Config(gains=ta.Gains(task="orientation")))
    assert method.task.mask == ORIENTATION


@pytest.mark.parametrize("mask, shift, turn, refused", [
    (ORIENTATION, 0.03, 0.0, None), (POSE, 0.03, 0.0, "0.03 m"),
    (ORIENTATION, 0.0, 0.3, "0.3 rad"), (POSITION, 0.0, 0.3, None)])
def test_the_start_is_checked_on_the_task_rows_only(mask, shift, turn, refused):
    """A path 3 cm off the foot starts an orientation task, not a pose
    task; one turned 0.3 rad starts a position task, not an orientation one."""
    builder, plant, foot, path = _leg_sinusoid(shift, turn)
    method = ta.AddTrajectoryAdvancement(builder, plant=plant, path=path,
                                         task=ta.FrameTask(plant, foot, mask=mask))
    zero = builder.AddSystem(ConstantVectorSource(np.zeros(6)))
    builder.Connect(zero.get_output_port(), method.wrench_measured_input)
    simulator = Simulator(builder.Build())
    if refused is None:
        simulator.Initialize()
    else:
        with pytest.raises(InputError, match=f"^the path starts {refused} "):
            simulator.Initialize()


# --------------------------------------------------------------------------
# A push along a row the task does not constrain is no push
# --------------------------------------------------------------------------

def test_the_classifier_counts_only_the_task_rows():
    terms = TaskTerms(Omega=np.eye(6))
    along_x = np.array([0, 0, 0, 0.1, 0, 0])  # the path's velocity, linear
    pushed_x = np.array([0, 0, 0, 5.0, 0, 0])

    def classified(rows, xdot_d, wrench):
        system = Classifier(alpha_min=0.1, rows=rows)
        context = system.CreateDefaultContext()
        system.GetInputPort("task_terms").FixValue(context, AbstractValue.Make(terms))
        system.GetInputPort("wrench_measured").FixValue(context, wrench)
        system.GetInputPort("xdot_d").FixValue(context, xdot_d)
        return (system.GetOutputPort("alpha").Eval(context)[0],
                system.GetOutputPort("correction").Eval(context).copy(),
                system.GetOutputPort("omega_f").Eval(context).copy())

    alpha, correction, _ = classified(range(6), along_x, pushed_x)
    assert alpha == pytest.approx(5.0) and correction[3] == pytest.approx(4.9)
    alpha, correction, omega_f = classified([0, 1, 2], along_x, pushed_x)
    assert alpha == 0.0 and not correction.any() and not omega_f.any()
    # On the task's rows the push counts, measured along those rows alone:
    # alpha = u^T Omega f with u the unit angular part of xdot_d.
    xdot_d = np.array([0.3, 0, 0.4, 0.1, 0, 0])
    wrench = np.array([1.0, 0, 2.0, 5.0, 0, 0])
    alpha, correction, omega_f = classified([0, 1, 2], xdot_d, wrench)
    assert alpha == pytest.approx((0.3 * 1.0 + 0.4 * 2.0) / 0.5)
    np.testing.assert_allclose(correction, (alpha - 0.1) * np.array([0.6, 0, 0.8, 0, 0, 0]))
    np.testing.assert_array_equal(omega_f, [1.0, 0, 2.0, 0, 0, 0])


def test_the_law_reads_only_the_task_rows():
    """Eq. update-rule over the task's rows: ``xdot^T d / (||d||^2 + reg)``
    with the other rows left out, and phase stopping's error on them only."""
    xdot = np.array([0.5, 0.2, -0.1, 0.1, 0.004, -0.003])
    d_psi = np.array([0.2, 0.0, 0.1, 0.025, 0.0, 0.0])

    def psi_dot(rows, law="paper", **inputs):
        system = Advancement(period=0.01, psi_dot_upper=10.0, regularization=1e-4,
                             law=law, rows=rows)
        context = system.CreateDefaultContext()
        fixed = {"xdot": xdot, "d_psi_x_d": d_psi, "correction": 0.1 * d_psi, **inputs}
        for name, value in fixed.items():
            system.GetInputPort(name).FixValue(context, value)
        return system.EvalUniquePeriodicDiscreteUpdate(context).get_vector(1).GetAtIndex(0)

    linear = slice(3, 6)
    expected = (xdot[linear] @ d_psi[linear]) / (d_psi[linear] @ d_psi[linear] + 1e-4)
    everything = (xdot @ d_psi) / (d_psi @ d_psi + 1e-4)
    assert 1.0 < expected < 10.0 and abs(everything - expected) > 0.5
    assert psi_dot([3, 4, 5]) == pytest.approx(expected, rel=1e-12)
    assert psi_dot(range(6)) == pytest.approx(everything, rel=1e-12)
    # Phase stopping: an orientation task's position error does not slow it.
    off = dict(task_terms=AbstractValue.Make(TaskTerms(position=np.array([0.01, 0, 0]))),
               x_d=np.array([1.0, 0, 0, 0, 0, 0, 0]))
    assert psi_dot([0, 1, 2], "phase_stopping", **off) == 1.0
    assert psi_dot([3, 4, 5], "phase_stopping", **off) == pytest.approx(1 / (1 + 1e5 * 1e-4))


@pytest.mark.parametrize("task", ["pose", "orientation"])
def test_a_push_along_a_free_row_does_not_advance_psi(task):
    """The scenario's key: a 10 N push along the path (x) for 0.75 s advances
    psi under the pose task and not under the orientation task, whose path
    holds the orientation (nothing to advance) and leaves the position free."""
    scenario = dataclasses.replace(
        Scenario(), duration=1.5,
        wrenches=[WrenchPulse(start=0.3, duration=0.75,
                              wrench=[10.0, 0.0, 0.0, 0.0, 0.0, 0.0])],
        controller=ta.Gains(task=task))
    log = simulate(scenario)
    advanced = log["psi"][-1] - log["t"][-1]
    assert np.isfinite(log["tau"]).all()
    if task == "pose":
        assert advanced > 0.05
    else:
        assert abs(advanced) < 1e-9
        assert not log["correction"].any()
