"""Speed of the closed loop, side by side with its plant and a C++ peer.

    python benchmarks/bench.py --out bench.json [--skip-reproduce] [--quick]

Everything is measured in one process, in one run. The machine is shared and
noisy, so the speed measures are taken in ``REPEATS`` interleaved rounds (3;
``--quick``: 1 round and shorter runs). Each round measures, back to back,
the bare plant, the default closed loop, the 1 kHz closed loop and the
framework floor, then the rest below; a value is the median over the rounds,
and a ratio is computed within each round, then the median taken.

A real-time factor (RTF) is simulated seconds over the wall seconds of
``Simulator.AdvanceTo`` alone: the diagram is built, its context set
(``loop.set_initial_state`` for a closed loop) and the simulator initialized
before the clock starts, and no log is collected after it stops.

The default scenario (``Scenario()``) steps the plant every 1 ms and runs
every block of the method, the human and the F/T sensor once per 10 ms
control period. Measures:

``bare_plant_rtf``
    The leg plant alone (``add_leg_plant``, discrete at 1 ms, gravity on),
    zero actuation from a ConstantVectorSource, from HOME at rest;
    ``BARE_DURATION`` simulated seconds.
``cpp_controller_rtf``
    The same plant under Drake's C++ ``InverseDynamicsController`` (its model
    a second copy of the plant), behind a 1 ms ZeroOrderHold, tracking a joint
    sinusoid from a C++ TrajectorySource: a 1 kHz controller with no Python in
    the loop. ``closed_loop_over_cpp`` is ``closed_loop_rtf`` over it (10 ms
    control against 1 ms), ``khz_over_cpp`` the 1 kHz loop's over it.
``closed_loop_rtf``, ``closed_loop_rtf_wrench_a``
    ``build_closed_loop(Scenario(duration=LOOP_DURATION))``, without a push
    and with Table I's wrench (a) (10 N along +x for 0.75 s at t = 8 s).
    ``closed_loop_over_bare`` = ``closed_loop_rtf / bare_plant_rtf``.
``simulate_rtf``
    For information: ``duration / wall`` of the whole ``simulate(scenario)``
    on the default scenario, building, running and rebuilding the log.
``khz_closed_loop_rtf``, ``khz_over_bare``
    As ``closed_loop_rtf`` with ``Scenario(control_period=0.001)``: every
    block at 1 kHz, one control step per physics step.
``python_us_per_control_step_median``, ``_p99``
    At 1 kHz, each step of the 1 kHz closed loop is timed (one
    ``AdvanceTo`` over ``STEPS`` steps after a 0.1 s warm-up, no push; a
    Simulator monitor timestamps each step with ``perf_counter_ns``), and
    each step of the bare plant the same way, in the same round. The Python cost
    of a control step is ``closed_step_us[k] - median(bare_step_us)``: the
    callbacks, the Drake framework work they cause (port evaluations,
    caching, the pybind11 crossings) and the plant outputs only the method
    asks for (reaction forces, accelerations, ...). Median and p99 of those,
    per round, then the median over rounds.
``python_callbacks_per_control_step``
    The Python callbacks of the method's, the human's and the sensor's
    LeafSystems (the ``CALLBACKS`` below) called per control step, at the
    default rates, counted with ``sys.setprofile`` ('call' events whose code
    object is one of those functions), from t = 1.1 to 1.6 s during wrench
    pulse ``COUNT_PUSH`` (10 N, +x, from 1.0 s for 0.75 s);
    ``python_callbacks_per_control_step_no_push`` the same from 0.4 to 0.9 s,
    before the push. The notes give the count of each callback, and every
    function of the package entered straight from C++ (a check that the
    list is complete).
``framework_floor_rtf``, ``framework_floor_over_bare``
    The default closed loop with every Python callback's math replaced by a
    constant write that still Evals the same input ports and cache entries
    (the class methods are patched before the build and restored after it;
    ``TaskSpace._calc_terms`` writes a ``TaskTerms`` computed once at the
    initial state; the controller writes zero torque, so the leg falls as the
    bare plant does). Same diagram, ports, events, logger: what Drake's
    framework and the Python crossings cost for this diagram's shape, the
    ceiling of any Python body.
``ideal_sensor_rtf``, ``ideal_sensor_khz_rtf`` and their ``*_over_bare``
    The default and the 1 kHz closed loop with ``sensor.kind: ideal`` (the
    held wrench, no F/T sensor, no noise): what the F/T sensor costs.
``drake_calls_floor_rtf``, ``drake_calls_floor_khz_rtf`` and their ``*_over_bare``
    The 1 ms plant under one Python callback per control step (10 ms; 1 ms)
    that makes only the Drake calls a control step needs
    (``DrakeCallsOnly``: the plant outputs the F/T sensor reads and the
    task-space dynamics calls) and writes zero torque, held by a
    ZeroOrderHold: the floor of any Python design that uses these calls,
    whatever its structure.
``*_us_per_step``
    Wall microseconds per 1 ms physics step, ``1 ms / RTF * 1e6``, of the
    bare plant, the framework floor, the default and the 1 kHz closed loop
    and the Drake-calls floor.
``controller_step_us_median``, ``_p99``
    One evaluation of the ``controller``'s ``tau`` output in the default
    loop, its inputs
    (task terms, reference, classifier) included, at a plant state perturbed
    by ~1e-6 each call so that nothing is cached. ``controller_own_us_median``:
    its ``_calc_tau`` alone with the inputs already cached.
    ``task_dynamics_us_median``: ``TaskTermsCalculator.calc`` alone on the
    same states.
``breakdown_us_per_control_step``
    At 1 kHz, each callback above wrapped by a timer (the class methods are
    patched before the build, restored after), exclusive time (a callback's
    nested callbacks, reached through port Evals, are subtracted from it,
    with a stack), in microseconds per control step, during the push
    (1.1 to 1.6 s) and before it (0.4 to 0.9 s), each figure the median of
    ``REPEATS`` runs on a fresh loop. A callback's exclusive
    time includes the Drake work of the ports it evaluates that are not
    Python (e.g. the plant's reaction forces for the sensor). Each wrapper
    adds ~1 us per call, so the breakdown runs slower than the loop it
    describes; ``rest`` is the step's wall time less all callbacks: the
    plant and the framework between them.
``peak_rss_mb``, ``reproduce_wall_s``
    This process's peak resident memory; the wall seconds of
    ``trajadv reproduce --out TMP`` in a subprocess (the console script next
    to ``sys.executable``, else ``python -m trajadv_drake.apps.cli``).

Writes the numbers, their per-round values, notes, the machine and the goals
(met or not) as JSON, and prints a table, the goals and the breakdown. Exits
1 when a goal is not met (the JSON is written all the same), 0 when all are.
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import json
import os
import platform
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections import Counter, defaultdict
from importlib.metadata import version
from pathlib import Path

import numpy as np
from pydrake.math import inv
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.tree import JacobianWrtVariable, MultibodyForces
from pydrake.systems.analysis import ResetIntegratorFromFlags, Simulator
from pydrake.systems.controllers import InverseDynamicsController
from pydrake.systems.framework import BasicVector, DiagramBuilder, EventStatus, LeafSystem
from pydrake.systems.primitives import ConstantVectorSource, TrajectorySource, ZeroOrderHold
from pydrake.trajectories import PiecewisePolynomial

import trajadv_drake
from trajadv_drake.method.advancement import Advancement
from trajadv_drake.method.classifier import Classifier
from trajadv_drake.method.controller import Controller
from trajadv_drake.method.reference import ReferenceSignals
from trajadv_drake.method.task_space import TaskSpace
from trajadv_drake.robots.icub_leg import FOOT, HOME, add_leg_plant
from trajadv_drake.runs.closed_loop import build_closed_loop, simulate
from trajadv_drake.runs.scenario import Scenario, SensorConfig, WrenchPulse
from trajadv_drake.world.applied_force import AppliedForce
from trajadv_drake.world.ft_sensor import SENSED, ForceTorqueSensor
from trajadv_drake.world.human import Human
from trajadv_drake.world.sensor_noise import GaussianNoise

PHYSICS_STEP = 0.001  # s, the plant's step in every measure
KHZ = 0.001  # s, the 1 kHz control period
IDEAL = SensorConfig(kind="ideal")
# Full-mode settings; --quick shortens them (see main).
SETTINGS = {"repeats": 3, "bare_duration_s": 20.0, "loop_duration_s": 10.0,
            "steps": 2000}
QUICK = {"repeats": 1, "bare_duration_s": 5.0, "loop_duration_s": 3.0,
         "steps": 500}
WARM_UP = 0.1  # s simulated before the per-step timing
PUSH_START = 8.0  # s, Table I's push start (in the reference's +x phase)
WRENCH_A = [10.0, 0, 0, 0, 0, 0]  # Table I (a), paper order, N
COUNT_PUSH = WrenchPulse(start=1.0, duration=0.75, wrench=WRENCH_A)
PUSH_WINDOW = (1.1, 1.6)  # s, the push is active throughout
NO_PUSH_WINDOW = (0.4, 0.9)  # s, before the push
# The Python callbacks of the LeafSystems in the loop, by class.
CALLBACKS = {
    TaskSpace: ("_set_plant_state", "_calc_terms", "_calc_twist"),
    ReferenceSignals: ("_calc_signals",),
    Classifier: ("_calc_alpha", "_calc_correction"),
    Controller: ("_calc_tau", "_calc_lyapunov"),
    Advancement: ("_update",),
    ForceTorqueSensor: ("_calc_wrench",),
    Human: ("_calc_wrench",),
    AppliedForce: ("_calc",),
    GaussianNoise: ("_calc",),
}
GOALS = {  # key: (comparison, threshold, what)
    "closed_loop_over_bare": (">=", 0.5,
                              "default closed-loop RTF >= 0.5 x bare plant"),
    "khz_over_bare": (">=", 0.15, "1 kHz closed-loop RTF >= 0.15 x bare plant"),
    "python_us_per_control_step_median": (
        "<=", 100.0, "Python per 1 kHz control step, median <= 100 us"),
    "reproduce_wall_s": ("<=", 10.0, "trajadv reproduce <= 10 s"),
}


def callback_names() -> dict[tuple[type, str], str]:
    return {(cls, name): f"{cls.__name__}.{name}"
            for cls, names in CALLBACKS.items() for name in names}


def callback_codes() -> dict:
    """The code object of each (unpatched) callback, to its name."""
    return {getattr(cls, name).__code__: label
            for (cls, name), label in callback_names().items()}


# ---------------------------------------------------------------- diagrams

def bare_plant():
    """The leg alone: zero actuation from a ConstantVectorSource, gravity on."""
    builder = DiagramBuilder()
    plant = add_leg_plant(builder, time_step=PHYSICS_STEP)
    zero = builder.AddSystem(ConstantVectorSource(np.zeros(plant.num_actuators())))
    builder.Connect(zero.get_output_port(), plant.get_actuation_input_port())
    return builder.Build()


def bare_simulator() -> Simulator:
    simulator = Simulator(bare_plant())
    simulator.Initialize()
    return simulator


def loop_simulator(loop, seed: int = 0) -> Simulator:
    """A simulator of ``loop`` at its initial state, initialized."""
    simulator = Simulator(loop.diagram)
    loop.set_initial_state(simulator.get_mutable_context(), seed)
    simulator.Initialize()
    return simulator


def advance_rtf(simulator: Simulator, duration: float) -> float:
    """Simulated over wall seconds of ``AdvanceTo`` for ``duration`` more."""
    start_time = simulator.get_context().get_time()
    gc.collect()
    start = time.perf_counter()
    simulator.AdvanceTo(start_time + duration)
    return duration / (time.perf_counter() - start)


def joint_sinusoid(duration: float, amplitude=0.1, frequency=0.5
                   ) -> PiecewisePolynomial:
    """``q_d(t) = HOME + a sin(2 pi f t + phase_j)``, cubic, sampled every 10 ms."""
    t = np.arange(0.0, duration + 0.5, 0.01)
    phase = np.linspace(0.0, np.pi, len(HOME))
    w = 2 * np.pi * frequency
    q = np.asarray(HOME)[:, None] + amplitude * np.sin(w * t + phase[:, None])
    qdot = amplitude * w * np.cos(w * t + phase[:, None])
    return PiecewisePolynomial.CubicHermite(t, q, qdot)


def cpp_controller_rtf(duration: float) -> float:
    """The leg under Drake's InverseDynamicsController, all C++.

    The controller's model is a second copy of the same plant. Its PID
    integral is continuous state (ki = 0), integrated by explicit Euler at
    1 ms; its torque is held by a 1 ms ZeroOrderHold (1 kHz control).
    """
    builder = DiagramBuilder()
    plant = add_leg_plant(builder, time_step=PHYSICS_STEP)
    model_builder = DiagramBuilder()  # owns the controller's model plant
    model = add_leg_plant(model_builder, time_step=PHYSICS_STEP)
    n = plant.num_positions()
    controller = builder.AddSystem(InverseDynamicsController(
        model, kp=np.full(n, 100.0), ki=np.zeros(n), kd=np.full(n, 20.0),
        has_reference_acceleration=False))
    hold = builder.AddSystem(ZeroOrderHold(PHYSICS_STEP, plant.num_actuators()))
    trajectory = joint_sinusoid(duration)
    desired = builder.AddSystem(TrajectorySource(trajectory, 1))
    builder.Connect(plant.get_state_output_port(),
                    controller.get_input_port_estimated_state())
    builder.Connect(desired.get_output_port(),
                    controller.get_input_port_desired_state())
    builder.Connect(controller.get_output_port_control(), hold.get_input_port())
    builder.Connect(hold.get_output_port(), plant.get_actuation_input_port())
    diagram = builder.Build()
    simulator = Simulator(diagram)
    ResetIntegratorFromFlags(simulator, "explicit_euler", PHYSICS_STEP)
    x0 = np.concatenate([trajectory.value(0.0).ravel(),
                         trajectory.derivative(1).value(0.0).ravel()])
    plant.SetPositionsAndVelocities(
        plant.GetMyMutableContextFromRoot(simulator.get_mutable_context()), x0)
    simulator.Initialize()
    return advance_rtf(simulator, duration)


CPP_NOTE = {"kp": 100.0, "kd": 20.0, "integrator": "explicit_euler 1 ms",
            "hold": "1 ms ZeroOrderHold",
            "trajectory": "HOME + 0.1 sin(2 pi 0.5 t + phase_j) rad"}


def closed_loop_rtf(scenario: Scenario) -> float:
    """RTF of ``AdvanceTo(duration)`` of the closed loop, from its initial state."""
    loop = build_closed_loop(scenario)
    simulator = loop_simulator(loop, scenario.seed)
    return advance_rtf(simulator, scenario.duration)


def simulate_rtf(scenario: Scenario) -> float:
    """``duration / wall`` of ``simulate(scenario)``: build, run, rebuild logs."""
    gc.collect()
    start = time.perf_counter()
    simulate(scenario)
    return scenario.duration / (time.perf_counter() - start)


# ---------------------------------------------------------- per-step timing

def step_us(simulator: Simulator, steps: int) -> np.ndarray:
    """Wall microseconds of each of the simulator's next ``steps`` plant steps.

    One ``AdvanceTo`` runs them all; a monitor (called by the Simulator
    after each of its steps) takes a timestamp at each plant step's time, and
    a plant step's time is the difference of consecutive ones, so the
    Simulator step that ``human_hold``'s sample between two plant steps
    takes is counted in the plant step it falls in. (One ``AdvanceTo`` per
    step would add the per-call work, such as collecting every system's
    witness functions, to each.)
    """
    clock = time.perf_counter_ns
    stamps = np.empty(steps + 1, dtype=np.int64)
    taken = [0]

    def monitor(context):
        j = context.get_time() / PHYSICS_STEP
        if abs(j - round(j)) < 1e-6:
            if taken[0] <= steps:
                stamps[taken[0]] = clock()
            taken[0] += 1
        return EventStatus.Succeeded()

    simulator.set_monitor(monitor)
    start = simulator.get_context().get_time()
    gc.collect()
    simulator.AdvanceTo(start + (steps + 0.5) * PHYSICS_STEP)
    simulator.clear_monitor()
    return np.diff(stamps) / 1e3


def python_step_us(steps: int) -> tuple[dict, dict]:
    """The 1 kHz loop's per-control-step wall time less the bare plant's."""
    loop = build_closed_loop(Scenario(control_period=KHZ))
    closed = loop_simulator(loop)
    closed.AdvanceTo(WARM_UP)
    taken = closed.get_num_steps_taken()
    closed_us = step_us(closed, steps)
    closed_steps = closed.get_num_steps_taken() - taken
    bare = bare_simulator()
    bare.AdvanceTo(WARM_UP)
    taken = bare.get_num_steps_taken()
    bare_us = step_us(bare, steps)
    bare_steps = bare.get_num_steps_taken() - taken
    python = closed_us - np.median(bare_us)
    values = {"python_us_per_control_step_median": float(np.median(python)),
              "python_us_per_control_step_p99": float(np.percentile(python, 99)),
              "khz_closed_step_us_median": float(np.median(closed_us)),
              "bare_step_us_median": float(np.median(bare_us))}
    check = {"closed_steps_taken": closed_steps, "bare_steps_taken": bare_steps,
             "calls": steps}
    return values, check


# ------------------------------------------------------------ the floor

@contextlib.contextmanager
def patched(patches: dict):
    """Sets ``patches`` ({(class, name): function}) on the classes, then restores."""
    saved = {key: getattr(*key) for key in patches}
    try:
        for (cls, name), function in patches.items():
            setattr(cls, name, function)
        yield
    finally:
        for (cls, name), function in saved.items():
            setattr(cls, name, function)


def constant_bodies(held: dict) -> dict:
    """Each callback's math replaced by a constant write, the same Evals kept.

    ``held`` is filled after the build (the values need the built loop):
    ``terms`` (TaskTerms at the initial state) and ``forces`` (the human's
    force list, zero wrench).
    """
    z1, z6 = np.zeros(1), np.zeros(6)
    pose = np.array([1.0, 0, 0, 0, 0, 0, 0])  # the identity quaternion, origin

    def set_plant_state(self, context, value):
        self._state.Eval(context)

    def calc_terms(self, context, value):
        self._plant_context.Eval(context)
        value.set_value(held["terms"])

    def calc_twist(self, context, output):
        self._terms.Eval(context)
        output.SetFromVector(z6)

    signals = np.concatenate([pose, z6, z6, z6])

    def calc_signals(self, context, output):
        for port in (self._psi, self._psi_dot, self._psi_ddot):
            port.Eval(context)
        output.SetFromVector(signals)

    def classifier_inputs(self, context):
        self._terms.Eval(context)
        self._wrench.Eval(context)
        self._xdot_d.Eval(context)

    def calc_alpha(self, context, output):
        classifier_inputs(self, context)
        output.SetAtIndex(0, 0.0)

    def calc_correction(self, context, output):
        classifier_inputs(self, context)
        output.SetFromVector(z6)

    def controller_tau(self, context, output):
        for port in (self._terms, self._x_d, self._xdot_d, self._xddot_d,
                     self._correction, self._wrench):
            port.Eval(context)
        output.SetFromVector(z6)

    def calc_lyapunov(self, context, output):
        for port in (self._terms, self._x_d, self._xdot_d):
            port.Eval(context)
        output.SetAtIndex(0, 0.0)

    def advancement_update(self, context, discrete_state):
        context.get_discrete_state(self._psi).GetAtIndex(0)
        correction = self._correction.Eval(context)
        if not (self._gate and not np.count_nonzero(correction)):
            self._xdot.Eval(context)
            self._tangent.Eval(context)
        discrete_state.set_value(self._psi, z1)
        discrete_state.set_value(self._psi_dot, z1 + 1.0)

    def sensor_wrench(self, context, output):
        for port in (self._reactions, self._poses, self._velocities,
                     self._accelerations):
            port.Eval(context)
        output.SetFromVector(z6)

    def human_wrench(self, context, output):
        self.pushes(context)
        output.SetFromVector(z6)

    def applied_force(self, context, output):
        self._wrench.Eval(context)
        output.set_value(held["forces"])

    def noise(self, context, output):
        context.get_time()
        context.get_numeric_parameter(0).GetAtIndex(0)
        output.SetFromVector(z6)

    patches = {
        (TaskSpace, "_set_plant_state"): set_plant_state,
        (TaskSpace, "_calc_terms"): calc_terms,
        (TaskSpace, "_calc_twist"): calc_twist,
        (ReferenceSignals, "_calc_signals"): calc_signals,
        (Classifier, "_calc_alpha"): calc_alpha,
        (Classifier, "_calc_correction"): calc_correction,
        (Controller, "_calc_tau"): controller_tau,
        (Controller, "_calc_lyapunov"): calc_lyapunov,
        (Advancement, "_update"): advancement_update,
        (ForceTorqueSensor, "_calc_wrench"): sensor_wrench,
        (Human, "_calc_wrench"): human_wrench,
        (AppliedForce, "_calc"): applied_force,
        (GaussianNoise, "_calc"): noise,
    }
    assert set(patches) == set(callback_names()), "the floor misses a callback"
    return patches


def framework_floor_rtf(duration: float) -> float:
    """The RTF of the default closed loop whose Python callbacks do no math."""
    held = {}
    with patched(constant_bodies(held)):
        loop = build_closed_loop(Scenario(duration=duration))
    plant = loop.plant
    plant_context = plant.CreateDefaultContext()
    plant.SetPositionsAndVelocities(plant_context, loop.initial_state)
    held["terms"] = loop.method.task_space.task.calc(plant_context)
    applied = loop.system("human_force")
    applied._force.F_Bq_W = SpatialForce(tau=np.zeros(3), f=np.zeros(3))
    held["forces"] = [applied._force]
    simulator = loop_simulator(loop)
    return advance_rtf(simulator, duration)


class DrakeCallsOnly(LeafSystem):
    """The Drake calls of a control step and nothing else, in one callback.

    Its ``tau`` (zero) reads the plant's state and the four outputs the F/T
    sensor reads (``ft_sensor.SENSED``), sets its own
    plant context and makes ``TaskTermsCalculator.calc``'s plant calls (pose,
    J, Jdot v, force elements, inverse dynamics, mass matrix) and its inverse.
    """

    def __init__(self, plant, frame):
        super().__init__()
        self._plant, self._frame = plant, frame
        self._context = plant.CreateDefaultContext()
        self._forces = MultibodyForces(plant)
        self._zero = np.zeros(plant.num_velocities())
        self._state = self.DeclareVectorInputPort(
            "plant_state", plant.num_multibody_states())
        self._sensed = [self.DeclareAbstractInputPort(
            name, plant.GetOutputPort(name).Allocate()) for name in SENSED]
        self.DeclareVectorOutputPort(
            "tau", plant.num_actuators(), self._calc,
            prerequisites_of_calc={self.all_input_ports_ticket()})

    def _calc(self, context, output):
        plant, frame, ctx = self._plant, self._frame, self._context
        world, origin = plant.world_frame(), self._zero[:3]
        plant.SetPositionsAndVelocities(ctx, self._state.Eval(context))
        for port in self._sensed:
            port.Eval(context)
        frame.CalcPoseInWorld(ctx).GetAsMatrix34()
        plant.CalcJacobianSpatialVelocity(ctx, JacobianWrtVariable.kV, frame,
                                          origin, world, world)
        plant.CalcBiasSpatialAcceleration(ctx, JacobianWrtVariable.kV, frame,
                                          origin, world, world).get_coeffs()
        plant.CalcForceElementsContribution(ctx, self._forces)
        plant.CalcInverseDynamics(ctx, self._zero, self._forces)
        inv(plant.CalcMassMatrix(ctx))
        output.SetFromVector(self._zero)


def drake_calls_floor_rtf(duration: float, period: float) -> float:
    """RTF of the 1 ms plant under ``DrakeCallsOnly``, held every ``period``."""
    builder = DiagramBuilder()
    plant = add_leg_plant(builder, time_step=PHYSICS_STEP)
    floor = builder.AddSystem(DrakeCallsOnly(plant, plant.GetFrameByName(FOOT)))
    builder.Connect(plant.get_state_output_port(), floor.get_input_port(0))
    for name in SENSED:
        builder.Connect(plant.GetOutputPort(name), floor.GetInputPort(name))
    hold = builder.AddSystem(ZeroOrderHold(period, plant.num_actuators()))
    builder.Connect(floor.get_output_port(), hold.get_input_port())
    builder.Connect(hold.get_output_port(), plant.get_actuation_input_port())
    simulator = Simulator(builder.Build())
    simulator.Initialize()
    return advance_rtf(simulator, duration)


# ------------------------------------------------------ callback counting

class CallCounter:
    """A ``sys.setprofile`` hook counting calls of the listed callbacks.

    It also counts, by qualified name, every function of the package entered
    straight from C++ (a Python 'call' while a C function is the innermost
    call on the profile's stack): a callback missing from the list shows
    there.
    """

    def __init__(self, codes: dict):
        self.codes = codes
        self.counts = Counter()
        self.entries = Counter()
        self._package = str(Path(trajadv_drake.__file__).parent)
        self._stack = []  # True for a C call, False for a Python call

    def __call__(self, frame, event, arg):
        stack = self._stack
        if event == "call":
            code = frame.f_code
            label = self.codes.get(code)
            if label is not None:
                self.counts[label] += 1
            if (stack and stack[-1]
                    and code.co_filename.startswith(self._package)):
                self.entries[code.co_qualname] += 1
            stack.append(False)
        elif event == "c_call":
            stack.append(True)
        elif stack:  # return, c_return, c_exception
            stack.pop()


def count_callbacks(scenario: Scenario, window: tuple[float, float], codes
                    ) -> CallCounter:
    loop = build_closed_loop(scenario)
    simulator = loop_simulator(loop, scenario.seed)
    simulator.AdvanceTo(window[0])
    counter = CallCounter(codes)
    sys.setprofile(counter)
    try:
        simulator.AdvanceTo(window[1])
    finally:
        sys.setprofile(None)
    return counter


def callbacks_per_control_step() -> tuple[dict, dict]:
    """Callbacks per control step at the default rates, with and without a push."""
    codes = callback_codes()
    results, notes = {}, {}
    for key, window, push in (
            ("python_callbacks_per_control_step", PUSH_WINDOW, [COUNT_PUSH]),
            ("python_callbacks_per_control_step_no_push", NO_PUSH_WINDOW, [])):
        scenario = Scenario(duration=window[1], wrenches=push)
        steps = round((window[1] - window[0]) / scenario.control_period)
        counter = count_callbacks(scenario, window, codes)
        results[key] = sum(counter.counts.values()) / steps
        notes[key] = {
            "window_s": list(window), "control_steps": steps,
            "per_callback": {label: counter.counts[label] / steps
                             for label in sorted(set(codes.values()))},
            "package_entries_from_cpp": {
                name: n / steps for name, n in sorted(counter.entries.items())}}
    return results, notes


# -------------------------------------------------------------- breakdown

class ExclusiveTimer:
    """Timing wrappers: the exclusive wall time of each callback, by a stack."""

    def __init__(self):
        self.totals = defaultdict(int)  # ns
        self.counts = Counter()
        self.stack = []  # the nested callbacks' time inside each open one

    def reset(self):
        self.totals.clear()
        self.counts.clear()

    def wrap(self, label, function):
        stack, totals, counts = self.stack, self.totals, self.counts
        clock = time.perf_counter_ns

        def timed(self, *args):
            stack.append(0)
            start = clock()
            try:
                return function(self, *args)
            finally:
                elapsed = clock() - start
                inner = stack.pop()
                totals[label] += elapsed - inner
                counts[label] += 1
                if stack:
                    stack[-1] += elapsed
        return timed


def breakdown_once() -> dict:
    """Exclusive microseconds per 1 kHz control step of each callback, once."""
    timer = ExclusiveTimer()
    wrappers = {key: timer.wrap(label, getattr(*key))
                for key, label in callback_names().items()}
    scenario = Scenario(control_period=KHZ, duration=PUSH_WINDOW[1],
                        wrenches=[COUNT_PUSH])
    with patched(wrappers):
        loop = build_closed_loop(scenario)
    simulator = loop_simulator(loop, scenario.seed)
    out = {}
    # The windows in time order: before the push, then during it.
    for name, window in (("no_push", NO_PUSH_WINDOW), ("push", PUSH_WINDOW)):
        simulator.AdvanceTo(window[0])
        steps = round((window[1] - window[0]) / KHZ)
        timer.reset()
        gc.collect()
        start = time.perf_counter_ns()
        simulator.AdvanceTo(window[1])
        wall = (time.perf_counter_ns() - start) / 1e3 / steps
        per = {label: timer.totals[label] / 1e3 / steps
               for label in callback_names().values()}
        callbacks = sum(per.values())
        out[name] = {"per_callback": per, "callbacks_total": callbacks,
                     "rest": wall - callbacks, "wall": wall,
                     "calls_per_step": sum(timer.counts.values()) / steps}
    return out


def breakdown(repeats: int) -> dict:
    """``breakdown_once`` ``repeats`` times, each figure the median over them.

    The callbacks are listed by their time during the push, largest first;
    ``callbacks_total``, ``rest`` and ``wall`` are medians of their own.
    """
    runs = [breakdown_once() for _ in range(repeats)]
    out = {}
    for name in ("push", "no_push"):
        parts = [run[name] for run in runs]
        per = {label: statistics.median(p["per_callback"][label] for p in parts)
               for label in callback_names().values()}
        out[name] = {"per_callback": per} | {
            key: statistics.median(p[key] for p in parts)
            for key in ("callbacks_total", "rest", "wall", "calls_per_step")}
        out[name]["window_s"] = list(PUSH_WINDOW if name == "push"
                                     else NO_PUSH_WINDOW)
    order = sorted(out["push"]["per_callback"],
                   key=out["push"]["per_callback"].get, reverse=True)
    for name in out:
        out[name]["per_callback"] = {label: out[name]["per_callback"][label]
                                     for label in order}
    return out


# ------------------------------------------------------- controller step

def controller_step_us(steps: int, seed: int = 0) -> dict[str, float]:
    """Wall time of the controller's torque, in microseconds."""
    loop = build_closed_loop(Scenario())
    context = loop.diagram.CreateDefaultContext()
    loop.set_initial_state(context, seed)
    plant = loop.plant
    plant_context = plant.GetMyMutableContextFromRoot(context)
    controller = loop.method.controller
    controller_context = controller.GetMyContextFromRoot(context)
    tau = controller.GetOutputPort("tau")
    rng = np.random.default_rng(seed)
    states = loop.initial_state + 1e-6 * rng.standard_normal(
        (steps, loop.initial_state.size))
    clock = time.perf_counter_ns
    step, own, dynamics = [], [], []
    gc.collect()
    for x in states:
        plant.SetPositionsAndVelocities(plant_context, x)
        start = clock()
        tau.Eval(controller_context)
        step.append((clock() - start) / 1e3)
    # The calc alone, its inputs cached for the last state.
    output = BasicVector(tau.size())
    for _ in range(steps):
        start = clock()
        controller._calc_tau(controller_context, output)
        own.append((clock() - start) / 1e3)
    calculator = loop.method.task_space.task
    scratch = plant.CreateDefaultContext()
    for x in states[::-1]:
        plant.SetPositionsAndVelocities(scratch, x)
        start = clock()
        calculator.calc(scratch)
        dynamics.append((clock() - start) / 1e3)
    return {"controller_step_us_median": statistics.median(step),
            "controller_step_us_p99": float(np.percentile(step, 99)),
            "controller_own_us_median": statistics.median(own),
            "task_dynamics_us_median": statistics.median(dynamics)}


# ------------------------------------------------------------- reproduce

def reproduce_wall_s(timeout: float = 1800.0) -> tuple[float | None, str]:
    """Wall seconds of ``trajadv reproduce --out TMP``, or None and why."""
    trajadv = shutil.which("trajadv", path=os.path.dirname(sys.executable))
    command = ([trajadv] if trajadv else
               [sys.executable, "-m", "trajadv_drake.apps.cli"]) + ["reproduce", "--out"]
    with tempfile.TemporaryDirectory(prefix="trajadv-bench-") as tmp:
        start = time.perf_counter()
        try:
            done = subprocess.run(command + [str(Path(tmp) / "out")],
                                  capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return None, f"timed out after {timeout:.0f} s"
        wall = time.perf_counter() - start
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["no output"])[-1]
        return None, f"exit {done.returncode}: {last[:200]}"
    return wall, "ok"


# ----------------------------------------------------------------- rounds

RATIOS = {  # ratio key: (numerator, denominator), computed within each round
    "closed_loop_over_bare": ("closed_loop_rtf", "bare_plant_rtf"),
    "closed_loop_over_cpp": ("closed_loop_rtf", "cpp_controller_rtf"),
    "khz_over_bare": ("khz_closed_loop_rtf", "bare_plant_rtf"),
    "khz_over_cpp": ("khz_closed_loop_rtf", "cpp_controller_rtf"),
    "framework_floor_over_bare": ("framework_floor_rtf", "bare_plant_rtf"),
    "ideal_sensor_over_bare": ("ideal_sensor_rtf", "bare_plant_rtf"),
    "ideal_sensor_khz_over_bare": ("ideal_sensor_khz_rtf", "bare_plant_rtf"),
    "drake_calls_floor_over_bare": ("drake_calls_floor_rtf", "bare_plant_rtf"),
    "drake_calls_floor_khz_over_bare": ("drake_calls_floor_khz_rtf",
                                        "bare_plant_rtf"),
}


def one_round(settings: dict) -> tuple[dict, dict]:
    bare_s, loop_s = settings["bare_duration_s"], settings["loop_duration_s"]
    push_start = PUSH_START if loop_s >= PUSH_START + 1.5 else loop_s / 3
    wrench_a = WrenchPulse(start=push_start, duration=0.75, wrench=WRENCH_A)
    r = {}
    # The four compared measures, back to back.
    r["bare_plant_rtf"] = advance_rtf(bare_simulator(), bare_s)
    r["closed_loop_rtf"] = closed_loop_rtf(Scenario(duration=loop_s))
    r["khz_closed_loop_rtf"] = closed_loop_rtf(
        Scenario(duration=loop_s, control_period=KHZ))
    r["framework_floor_rtf"] = framework_floor_rtf(loop_s)
    r["ideal_sensor_rtf"] = closed_loop_rtf(Scenario(duration=loop_s,
                                                     sensor=IDEAL))
    r["ideal_sensor_khz_rtf"] = closed_loop_rtf(
        Scenario(duration=loop_s, control_period=KHZ, sensor=IDEAL))
    r["drake_calls_floor_rtf"] = drake_calls_floor_rtf(
        loop_s, Scenario().control_period)
    r["drake_calls_floor_khz_rtf"] = drake_calls_floor_rtf(loop_s, KHZ)
    r["cpp_controller_rtf"] = cpp_controller_rtf(loop_s)
    r["closed_loop_rtf_wrench_a"] = closed_loop_rtf(
        Scenario(duration=loop_s, wrenches=[wrench_a]))
    r["simulate_rtf"] = simulate_rtf(Scenario(duration=loop_s))
    steps, check = python_step_us(settings["steps"])
    r.update(steps)
    for key, (num, den) in RATIOS.items():
        r[key] = r[num] / r[den]
    return r, check | {"wrench_a_start_s": push_start}


def check(results: dict) -> dict:
    goals = {}
    for key, (op, threshold, what) in GOALS.items():
        value = results.get(key)
        ok = None if value is None else (
            value <= threshold if op == "<=" else value >= threshold)
        goals[key] = {"goal": what, "value": value, "threshold": threshold,
                      "pass": ok}
    return goals


def unmet(results: dict) -> list[str]:
    """The goals a run did not meet (a goal it could not measure is not one)."""
    return [key for key, goal in results["goals"].items() if goal["pass"] is False]


def machine() -> dict:
    return {"cores": os.cpu_count(), "python": platform.python_version(),
            "drake": version("drake"), "numpy": np.__version__,
            "platform": platform.platform(), "processor": platform.machine(),
            "load_average_after": os.getloadavg()}


TABLE = (
    "bare_plant_rtf", "cpp_controller_rtf", "closed_loop_rtf",
    "closed_loop_rtf_wrench_a", "simulate_rtf", "khz_closed_loop_rtf",
    "closed_loop_over_bare", "closed_loop_over_cpp", "khz_over_bare",
    "khz_over_cpp", "framework_floor_rtf", "framework_floor_over_bare",
    "ideal_sensor_rtf", "ideal_sensor_over_bare", "ideal_sensor_khz_rtf",
    "ideal_sensor_khz_over_bare", "drake_calls_floor_rtf",
    "drake_calls_floor_over_bare", "drake_calls_floor_khz_rtf",
    "drake_calls_floor_khz_over_bare", "drake_calls_floor_khz_us_per_step",
    "bare_plant_us_per_step", "framework_floor_us_per_step",
    "closed_loop_us_per_step", "khz_closed_loop_us_per_step",
    "python_us_per_control_step_median", "python_us_per_control_step_p99",
    "python_callbacks_per_control_step",
    "python_callbacks_per_control_step_no_push",
    "controller_step_us_median", "controller_step_us_p99",
    "controller_own_us_median", "task_dynamics_us_median", "peak_rss_mb",
    "reproduce_wall_s")


def table(results: dict) -> str:
    lines = [f"{'measure':<42} {'value':>10}"]
    for key in TABLE:
        value = results.get(key)
        text = "null" if value is None else f"{value:10.3f}"
        lines.append(f"{key:<42} {text:>10}")
    lines.append("")
    for goal in results["goals"].values():
        verdict = {True: "met", False: "NOT MET", None: "n/a"}[goal["pass"]]
        value = "null" if goal["value"] is None else f"{goal['value']:.3f}"
        lines.append(f"{verdict:<7} {goal['goal']} (got {value})")
    missed = unmet(results)
    if missed:
        lines.append(f"{len(missed)} of {len(results['goals'])} goals not met "
                     "(docs/performance.md, The speed goals, says why)")
    lines.append("")
    lines.append("breakdown at 1 kHz, exclusive us per control step "
                 "(timing wrappers add ~1 us a call):")
    parts = results["breakdown_us_per_control_step"]
    labels = list(parts["push"]["per_callback"])
    lines.append(f"  {'callback':<34} {'push':>8} {'no push':>8}")
    for label in labels + ["callbacks_total", "rest", "wall"]:
        row = []
        for name in ("push", "no_push"):
            part = parts[name]
            value = part["per_callback"].get(label, part.get(label, 0.0))
            row.append(f"{value:8.2f}")
        lines.append(f"  {label:<34} {row[0]} {row[1]}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="JSON file to write")
    parser.add_argument("--skip-reproduce", action="store_true",
                        help="do not time `trajadv reproduce`")
    parser.add_argument("--quick", action="store_true",
                        help="1 round, shorter runs (a smoke test)")
    args = parser.parse_args(argv)
    settings = dict(QUICK if args.quick else SETTINGS)

    started = time.perf_counter()
    load_before = os.getloadavg()
    rounds, checks = [], []
    for i in range(settings["repeats"]):
        values, step_check = one_round(settings)
        rounds.append(values)
        checks.append(step_check)
        print(f"round {i + 1}/{settings['repeats']}: " + ", ".join(
            f"{key} {values[key]:.3g}" for key in (
                "bare_plant_rtf", "closed_loop_rtf", "khz_closed_loop_rtf",
                "framework_floor_rtf", "python_us_per_control_step_median")),
            file=sys.stderr)
    results = {key: statistics.median(r[key] for r in rounds)
               for key in rounds[0]}
    runs = {key: [r[key] for r in rounds] for key in rounds[0]}
    notes = {"cpp_controller": CPP_NOTE, "per_step_timing": checks}
    for key, rtf in (("bare_plant", "bare_plant_rtf"),
                     ("framework_floor", "framework_floor_rtf"),
                     ("closed_loop", "closed_loop_rtf"),
                     ("khz_closed_loop", "khz_closed_loop_rtf"),
                     ("drake_calls_floor_khz", "drake_calls_floor_khz_rtf")):
        results[f"{key}_us_per_step"] = PHYSICS_STEP / results[rtf] * 1e6
    counts, count_notes = callbacks_per_control_step()
    results.update(counts)
    notes["callbacks"] = count_notes
    results["breakdown_us_per_control_step"] = breakdown(
        settings["repeats"])
    results.update(controller_step_us(settings["steps"]))
    results["peak_rss_mb"] = resource.getrusage(
        resource.RUSAGE_SELF).ru_maxrss / 1024  # KiB on Linux
    if args.skip_reproduce:
        results["reproduce_wall_s"], notes["reproduce"] = None, "skipped"
    else:
        results["reproduce_wall_s"], notes["reproduce"] = reproduce_wall_s()
    results["goals"] = check(results)
    results["runs"] = runs
    results["notes"] = notes
    results["machine"] = machine() | {"load_average_before": load_before}
    results["settings"] = settings | {
        "physics_step_s": PHYSICS_STEP, "default_control_period_s":
        Scenario().control_period, "khz_control_period_s": KHZ,
        "warm_up_s": WARM_UP, "quick": args.quick,
        "bench_wall_s": time.perf_counter() - started}

    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(results, indent=2) + "\n")
    print(table(results))
    print(f"\nwrote {out} ({results['settings']['bench_wall_s']:.0f} s)")
    return 1 if unmet(results) else 0


if __name__ == "__main__":
    sys.exit(main())
