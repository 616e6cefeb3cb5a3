"""``simulate(scenario) -> RunLog``: the iCub experiment's closed loop, run.

``build_closed_loop`` wires the station (``AddStation``), the method
(``AddTrajectoryAdvancement``) and the run's logger in one diagram; the
initial state is part of the result and ``ClosedLoop.start`` applies it.

One diagram serves every scenario of the same *structure*: what a run
varies without changing the diagram (the pushes, the seed, the duration,
and the method's numeric settings: gains, bounds, dead bands, the law's
constants) is set in its Context (``ClosedLoop.start``). ``LOOPS`` (a
``LoopCache``) keeps the diagrams of this process by structure, so running
many scenarios builds each structure once: pydrake keeps every Python system
alive for good, so a diagram per run would grow the process by about 2 MB a
run.
``runs.branching`` runs many scenarios from shared prefixes.
"""

from __future__ import annotations

import dataclasses
import os
import threading
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.analysis import InitializeParams, Simulator
from pydrake.systems.framework import Context, Diagram, DiagramBuilder

from ..common.errors import InputError, first_sentence
from ..method.controllers.choices import CONTROLLERS
from ..method.core.config import numeric_settings
from ..method.core.path import ReferencePath
from ..method.tasks.task import task_rows
from ..method.trajectory_advancement import AddTrajectoryAdvancement, TrajectoryAdvancement
from ..robots import registry
from .logger import (
    AddRunLogger,
    LogPrefix,
    RunLogger,
    collect_logs,
    log_prefix,
    recorded_ports,
)
from .reachability import check_scenario_reference, scenario_psi_end
from .run_log import RunLog
from .scenario import HumanConfig, Scenario, dump_scenario, method_config, path_span
from .station import AddStation, Station


@dataclass
class ClosedLoop:
    """The built diagram, its parts and the initial plant state ``[q; v]``."""

    diagram: Diagram
    station: Station
    method: TrajectoryAdvancement
    run_logger: RunLogger
    path: ReferencePath
    initial_state: np.ndarray
    # The largest psi_end whose reference check passed (reachability).
    checked_psi_end: float = field(default=-np.inf, compare=False)

    @property
    def plant(self):
        return self.station.plant

    def system(self, name: str):
        """The system called ``name``: at the top, in the station or in the method."""
        for diagram in (self.diagram, self.station.diagram, self.method.diagram):
            if diagram.HasSubsystemNamed(name):
                return diagram.GetSubsystemByName(name)
        raise KeyError(f"no system named {name!r}")

    def set_initial_state(self, root_context: Context, seed: int) -> None:
        """The task frame on the reference at t = 0, and the noise seeded
        (the controller latches its torque at initialization)."""
        self.station.set_seed(root_context, seed)
        self.plant.SetPositionsAndVelocities(
            self.plant.GetMyMutableContextFromRoot(root_context),
            self.initial_state)

    def set_person(self, root_context: Context, scenario: Scenario) -> None:
        """The human of ``scenario`` in the Context: the scripted human's
        pushes (``wrenches``), or the spring person's plan (``human``)."""
        self.station.world.set_person(root_context, scenario)

    def start(self, root_context: Context, scenario: Scenario) -> None:
        """``root_context`` at t = 0 for ``scenario``: the method's settings,
        the human, the seed, the state."""
        self.method.set_config(root_context, method_config(scenario))
        self.set_person(root_context, scenario)
        self.set_initial_state(root_context, scenario.seed)

    def check_reference(self, scenarios) -> None:
        """The reachability check of ``scenarios`` (this structure's), once per psi."""
        psi_end = max(scenario_psi_end(s) for s in scenarios)
        if self.station.frame is None:  # the world's task is no frame's: not checked
            return
        if psi_end > self.checked_psi_end:
            check_scenario_reference(self.plant, self.station.frame, self.path,
                                     scenarios)
            self.checked_psi_end = psi_end

    def logs(self, root_context: Context, prefix: LogPrefix | None = None
             ) -> dict[str, np.ndarray]:
        """The ``log.npz`` arrays of the run in ``root_context`` (which
        continues ``prefix``, if given: ``logger.collect_logs``)."""
        return collect_logs(self.run_logger, root_context, method=self.method,
                            prefix=prefix)

    def log_prefix(self, root_context: Context, prefix: LogPrefix | None = None
                   ) -> LogPrefix:
        """The logs so far of the run in ``root_context``, for its branches."""
        return log_prefix(self.run_logger, root_context, method=self.method,
                          prefix=prefix)


def build_closed_loop(scenario: Scenario, *, path: ReferencePath | None = None,
                      meshcat=None) -> ClosedLoop:
    """Builds the closed loop for ``scenario``; ``path`` overrides its reference.

    The station (``AddStation``: the robot's world), the method for the
    world's task with the controller the robot's entry names for
    ``controller.mode``, each input a choice adds connected to the station's
    output of its name, and the logger, which records the world's columns
    and the controller's. The task starts on the reference: at the world's
    initial positions, with the joint velocities that give it ``xdot_d(0)``
    (zero for a path that starts at rest); ``set_initial_state`` latches the
    controller's torque there, so the plant's first step already runs on it.
    """
    builder = DiagramBuilder()
    station = AddStation(builder, scenario, path)
    plant, world = station.plant, station.world
    path = station.path
    method = AddTrajectoryAdvancement(
        builder, plant=plant, task=world.task, path=path, config=method_config(scenario),
        controller=station.entry.controller(scenario.controller.mode),
        plant_state=station.port("plant_state"), actuation=station.port("actuation"),
        controller_data=world.controller_data)
    builder.Connect(station.wrench_measured_output, method.wrench_measured_input)
    for i in range(method.diagram.num_input_ports()):
        port = method.diagram.get_input_port(i)
        if port.get_name() not in ("plant_state", "wrench_measured"):
            builder.Connect(station.port(port.get_name()), port)
    recorded = recorded_ports(station.port("plant_state"), method,
                              station.wrench_measured_output,
                              station.wrench_applied_output, station.columns)
    run_logger = AddRunLogger(builder, recorded, period=scenario.control_period)
    if meshcat is not None:
        _add_scene(builder, meshcat, scenario, station, method)
    diagram = builder.Build()
    diagram.set_name("closed_loop")
    home = plant.CreateDefaultContext()
    plant.SetPositions(home, world.initial_positions)
    J = method.task.calc(home).J
    rows = J[task_rows(method.task)]
    if np.linalg.matrix_rank(rows) < rows.shape[0]:
        raise InputError(f"model.home: the task frame's Jacobian is singular "
                         f"there (rank {np.linalg.matrix_rank(rows)} of "
                         f"{rows.shape[0]}); choose a posture away from it")
    v0 = np.linalg.lstsq(J, path.evaluate(0.0).d_psi, rcond=None)[0]
    initial_state = np.concatenate([world.initial_positions, v0])
    return ClosedLoop(diagram, station, method, run_logger, path, initial_state)


def _add_scene(builder, meshcat, scenario, station, method) -> None:
    """What the robot's entry says a viewer draws (``RobotEntry.scene``)."""
    if station.entry.scene == "standup":
        from ..world.standup_scene import add_standup_visualization
        add_standup_visualization(
            builder, station.plant, meshcat, plant_state=station.port("plant_state"),
            x_d=method.x_d_output, query_object=station.port("query_object"),
            contact_results=station.port("contact_results"))
        return
    from ..world.scene import AddInteractionVisualization
    AddInteractionVisualization(
        builder, meshcat, plant=station.plant, frame=station.frame, path=station.path,
        span=path_span(scenario.reference),
        pole=station.entry.pole, query_object=station.port("query_object"),
        body_poses=station.port("body_poses"), psi=method.psi_output,
        wrench=station.wrench_applied_output,
        correction=method.correction_output)


class DivergedError(InputError):
    """The closed loop blew up (e.g. gains too high for the control period)."""


def structure_key(scenario: Scenario) -> str:
    """What the diagram depends on: the scenario but its pushes, the spring
    person's plan, seed, duration and the method's numeric settings (and a
    URDF's file, by size and time)."""
    defaults = Scenario()
    key = dump_scenario(dataclasses.replace(
        scenario, wrenches=[], seed=0, duration=0.0,
        human=HumanConfig(model=scenario.human.model),
        controller=CONTROLLERS[scenario.controller.mode].structure(scenario.controller),
        **{name: getattr(defaults, name) for name in numeric_settings(scenario)}))
    entry = registry.robot_entry(scenario.model.robot)
    return key + (entry.structure(scenario) if entry.structure else "")


class LoopCache:
    """This process's closed loops by structure, each built once.

    The last ``capacity`` structures are kept; a structure beyond them is
    built again when it comes back (its old diagram stays in memory: pydrake
    frees no Python system). ``built`` counts the builds, so a worker can
    tell when a new structure would grow it past ``capacity`` diagrams
    (``runs.branching`` then runs it in a child process where it can). A
    child forked while another thread held the lock gets a lock of its own.
    """

    def __init__(self, capacity: int = 16):
        self.capacity = capacity  # diagrams kept, about 2 MB each
        self.built = 0
        self._loops: OrderedDict[str, ClosedLoop] = OrderedDict()
        self._lock = threading.Lock()
        self._pid = os.getpid()

    def _locked(self) -> threading.Lock:
        if os.getpid() != self._pid:  # a forked child
            self._lock, self._pid = threading.Lock(), os.getpid()
        return self._lock

    def get(self, scenario: Scenario) -> ClosedLoop:
        """The closed loop for ``scenario``'s structure."""
        key = structure_key(scenario)
        with self._locked():
            loop = self._loops.get(key)
            if loop is None:
                loop = build_closed_loop(scenario)
                self.built += 1
                self._loops[key] = loop
                if len(self._loops) > self.capacity:
                    self._loops.popitem(last=False)
            self._loops.move_to_end(key)
            return loop

    def has_room_for(self, scenario: Scenario) -> bool:
        """Whether ``get(scenario)`` stays within ``capacity`` diagrams built
        in this process (its structure is kept, or fewer were built)."""
        return structure_key(scenario) in self._loops or self.built < self.capacity


LOOPS = LoopCache()


def closed_loop_for(scenario: Scenario) -> ClosedLoop:
    """This process's closed loop for ``scenario``'s structure (``LOOPS``)."""
    return LOOPS.get(scenario)


def _require_finite(arrays: dict[str, np.ndarray], measured=()) -> None:
    # A NaN reading is a sensor dropout (sensor_valid), not a divergence; V
    # is NaN under a controller that states none, and finite wherever the
    # state and the reference it is computed from are; a world's own
    # measurements (``measured``) may be NaN where they have nothing to
    # measure (a centre of pressure with no contact).
    skip = {"wrench_measured", "lyapunov", *measured}
    bad = {name: np.flatnonzero(~np.isfinite(a).reshape(len(a), -1).all(axis=1))
           for name, a in arrays.items() if name not in skip}
    bad = {name: rows[0] for name, rows in bad.items() if rows.size}
    if bad:
        name = min(bad, key=bad.get)
        raise DivergedError(
            f"the closed loop diverged: {name} is not finite from t = "
            f"{arrays['t'][bad[name]]:.3f} s; check the gains and control_period")


def advance(simulator: Simulator, scenario: Scenario, t: float) -> None:
    """``simulator.AdvanceTo(t)``; Drake's failure on a blown-up state (a NaN
    in a solver, the actuation) is a DivergedError naming the time and push,
    its ``stopped`` the time and Drake's first sentence."""
    try:
        simulator.AdvanceTo(t)
    except RuntimeError as error:
        now = simulator.get_context().get_time()
        acting = [f"wrenches[{i}]" for i, w in enumerate(scenario.wrenches)
                  if w.start <= now <= w.start + w.duration]
        under = f" under {', '.join(acting)}" if acting else ""
        reason = first_sentence(error)
        diverged = DivergedError(f"the closed loop diverged at t = {now:.3f} s{under}: "
                                 f"{reason}")
        diverged.stopped = f"t = {now:.3f} s: {reason}"
        raise diverged from None


def run_to_end(loop: ClosedLoop, simulator: Simulator, scenario: Scenario) -> str | None:
    """Advances to the scenario's end. Where the robot's world records a run
    the physics cannot finish (``World.failure``), why it stopped; else None
    (and a DivergedError for the other worlds)."""
    try:
        advance(simulator, scenario, scenario.duration)
    except DivergedError as error:
        if loop.station.world.failure != "record":
            raise
        return error.stopped
    return None


def finish(loop: ClosedLoop, scenario: Scenario, context: Context,
           require_finite: bool = True, prefix: LogPrefix | None = None,
           error: str | None = None) -> RunLog:
    """The run's RunLog from its Context: the logs, the world's columns and
    summary fields (``World.columns``); non-finite logs raise DivergedError
    unless the run stopped early (``error``) in a world that records it."""
    arrays = loop.logs(context, prefix)
    if require_finite and error is None:
        _require_finite(arrays, loop.station.columns)
    columns = loop.station.world.columns
    if columns.derive is not None:
        arrays.update(columns.derive(arrays))
    fields = {} if columns.summarize is None else columns.summarize(arrays, {"error": error})
    return RunLog(scenario, arrays, fields)


def simulate(scenario: Scenario, *, path: ReferencePath | None = None,
             meshcat=None, monitor: Callable | None = None,
             require_finite: bool = True) -> RunLog:
    """Runs ``scenario`` for its duration and returns its logs.

    A log with a non-finite value (the sensor's dropouts aside), or a step
    that Drake cannot take, raises DivergedError, unless ``require_finite``
    is false (then only the latter).

    ``monitor(context)``, if given, is the Simulator's monitor: called after
    every step (``trajadv run`` shows its progress with one).

    The reference is checked first (``reachability``): UnreachableError.
    The diagram is this process's for the scenario's structure
    (``closed_loop_for``) unless ``path`` or ``meshcat`` make it a new one.
    """
    if path is None and meshcat is None:
        loop = closed_loop_for(scenario)
        loop.check_reference([scenario])
    else:
        loop = build_closed_loop(scenario, path=path, meshcat=meshcat)
        if loop.station.frame is not None:
            check_scenario_reference(loop.plant, loop.station.frame, loop.path,
                                     [scenario], key="path" if path else None)
    return run_on(loop, scenario, monitor=monitor, require_finite=require_finite)


def run_on(loop: ClosedLoop, scenario: Scenario, *, monitor: Callable | None = None,
           require_finite: bool = True) -> RunLog:
    """``scenario`` run on ``loop`` (one of its structure) from a new Context."""
    simulator = Simulator(loop.diagram)
    if monitor is not None:
        simulator.set_monitor(monitor)
    context = simulator.get_mutable_context()
    loop.start(context, scenario)
    simulator.Initialize()
    error = run_to_end(loop, simulator, scenario)
    return finish(loop, scenario, context, require_finite, error=error)


def branch(loop: ClosedLoop, trunk: Context, scenario: Scenario,
           prefix: LogPrefix | None = None) -> RunLog:
    """``scenario`` run on from a copy of ``trunk``, a Context of ``loop`` run
    with no push up to a time no later than ``scenario``'s first push: the
    logs are those of ``simulate(scenario)``, bit for bit (the noise is a
    function of the seed, a parameter of the Context, and of time).
    ``prefix`` (``loop.log_prefix(trunk)``) saves recomputing the trunk's
    part of the logs."""
    context = trunk.Clone()
    loop.set_person(context, scenario)
    simulator = Simulator(loop.diagram, context)
    simulator.Initialize(InitializeParams(suppress_initialization_events=True))
    _drop_repeated_sample(loop.run_logger.logger.FindMutableLog(context))
    error = run_to_end(loop, simulator, scenario)
    return finish(loop, scenario, context, prefix=prefix, error=error)


def _drop_repeated_sample(log) -> None:
    """Initialize publishes the trunk's last sample again: drops the copy."""
    times, data = log.sample_times().copy(), log.data().copy()
    if not (times[-1] == times[-2] and np.array_equal(data[:, -1], data[:, -2])):
        raise RuntimeError("the branch's log does not repeat the trunk's last sample")
    log.Clear()
    for time, sample in zip(times[:-1], data.T[:-1]):
        log.AddData(time, sample)
