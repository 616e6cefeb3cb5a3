"""``simulate(scenario) -> RunLog``: the iCub experiment's closed loop, run.

``build_closed_loop`` wires the station (``AddStation``), the method
(``AddTrajectoryAdvancement``) and the run's logger in one diagram; the
initial state is part of the result and ``simulate`` applies it. Tests, the
CLI and the reproduction all call ``simulate`` (or ``simulate_branches``,
which runs a shared prefix once).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np
from pydrake.systems.analysis import InitializeParams, Simulator
from pydrake.systems.framework import Context, Diagram, DiagramBuilder

from ..common.errors import InputError
from ..method.path import ReferencePath
from ..method.trajectory_advancement import AddTrajectoryAdvancement, TrajectoryAdvancement
from .logger import AddRunLogger, RunLogger, collect_logs, recorded_ports
from .reachability import check_scenario_reference
from .run_log import RunLog
from .scenario import Scenario, method_config, path_span
from .station import AddStation, Station, pushes


@dataclass
class ClosedLoop:
    """The built diagram, its parts and the initial plant state ``[q; v]``."""

    diagram: Diagram
    station: Station
    method: TrajectoryAdvancement
    run_logger: RunLogger
    path: ReferencePath
    initial_state: np.ndarray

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
        """The task frame on the reference at t = 0, and the noise seeded."""
        self.station.set_seed(root_context, seed)
        self.plant.SetPositionsAndVelocities(
            self.plant.GetMyMutableContextFromRoot(root_context),
            self.initial_state)
        self.method.latch_initial_torque(root_context)

    def logs(self, root_context: Context) -> dict[str, np.ndarray]:
        return collect_logs(self.run_logger, root_context, plant=self.plant,
                            method=self.method, path=self.path)


def build_closed_loop(scenario: Scenario, *, path: ReferencePath | None = None,
                      meshcat=None) -> ClosedLoop:
    """Builds the closed loop for ``scenario``; ``path`` overrides its reference.

    The task frame starts on the reference: at home, with the joint
    velocities that give it ``xdot_d(0)`` (zero for via points);
    ``set_initial_state`` latches the controller's torque there, so the
    plant's first step already runs on it.
    """
    builder = DiagramBuilder()
    station = AddStation(builder, scenario, path)
    plant = station.plant
    frame = station.frame
    home = plant.CreateDefaultContext()
    path = station.path
    method = AddTrajectoryAdvancement(
        builder, plant=plant, frame=frame, path=path, config=method_config(scenario),
        plant_state=station.port("plant_state"), actuation=station.port("actuation"))
    builder.Connect(station.wrench_measured_output, method.wrench_measured_input)
    run_logger = AddRunLogger(builder, recorded_ports(
        station.port("plant_state"), method, station.wrench_measured_output,
        station.wrench_applied_output),
        period=scenario.control_period)
    if meshcat is not None:
        from ..world.scene import AddInteractionVisualization
        AddInteractionVisualization(
            builder, meshcat, plant=plant, frame=frame, path=path,
            span=path_span(scenario.reference),
            pole=station.entry.pole, query_object=station.port("query_object"),
            body_poses=station.port("body_poses"), psi=method.psi_output,
            wrench=station.wrench_applied_output,
            correction=method.correction_output)
    diagram = builder.Build()
    diagram.set_name("closed_loop")
    J = method.task_space.calculator.calc(home).J
    rows = J[scenario.controller.rows()]
    if np.linalg.matrix_rank(rows) < rows.shape[0]:
        raise InputError(f"model.home: the task frame's Jacobian is singular "
                         f"there (rank {np.linalg.matrix_rank(rows)} of "
                         f"{rows.shape[0]}); choose a posture away from it")
    v0 = np.linalg.lstsq(J, path.evaluate(0.0).d_psi, rcond=None)[0]
    initial_state = np.concatenate([plant.GetPositions(home), v0])
    return ClosedLoop(diagram, station, method, run_logger, path, initial_state)


class DivergedError(InputError):
    """The closed loop blew up (e.g. gains too high for the control period)."""


def _require_finite(arrays: dict[str, np.ndarray]) -> None:
    # A NaN reading is a sensor dropout (sensor_valid), not a divergence.
    bad = {name: np.flatnonzero(~np.isfinite(a).reshape(len(a), -1).all(axis=1))
           for name, a in arrays.items() if name != "wrench_measured"}
    bad = {name: rows[0] for name, rows in bad.items() if rows.size}
    if bad:
        name = min(bad, key=bad.get)
        raise DivergedError(
            f"the closed loop diverged: {name} is not finite from t = "
            f"{arrays['t'][bad[name]]:.3f} s; check the gains and control_period")


def _finish(loop: ClosedLoop, scenario: Scenario, context: Context,
            require_finite: bool = True) -> RunLog:
    arrays = loop.logs(context)
    if require_finite:
        _require_finite(arrays)
    return RunLog(scenario, arrays)


def simulate(scenario: Scenario, *, path: ReferencePath | None = None,
             meshcat=None, monitor: Callable | None = None,
             require_finite: bool = True) -> RunLog:
    """Runs ``scenario`` for its duration and returns its logs.

    A log with a non-finite value (the sensor's dropouts aside) raises
    DivergedError, unless ``require_finite`` is false.

    ``monitor(context)``, if given, is the Simulator's monitor: called after
    every step (``trajadv run`` shows its progress with one).

    The reference is checked first (``reachability``): UnreachableError.
    """
    loop = build_closed_loop(scenario, path=path, meshcat=meshcat)
    check_scenario_reference(loop.plant, loop.station.frame, loop.path,
                             [scenario], key="path" if path else None)
    simulator = Simulator(loop.diagram)
    if monitor is not None:
        simulator.set_monitor(monitor)
    context = simulator.get_mutable_context()
    loop.set_initial_state(context, scenario.seed)
    simulator.Initialize()
    simulator.AdvanceTo(scenario.duration)
    return _finish(loop, scenario, context, require_finite)


def shared_prefix(scenarios: Mapping[str, Scenario]) -> float:
    """The time up to which ``scenarios`` run alike: the earliest push start.

    They must differ only in ``wrenches`` and ``duration``, with scripted
    humans; a push starting at ``t`` is zero at ``t``, so the runs agree
    through the updates before ``t``. The prefix ends on a control step.
    """
    first, *others = scenarios.values()
    if first.human.model != "scripted":
        raise ValueError("branches need human.model: scripted")

    def strip(scenario: Scenario) -> Scenario:
        return dataclasses.replace(scenario, wrenches=[], duration=0.0)

    for other in others:
        if strip(other) != strip(first):
            raise ValueError("branches must differ only in wrenches and duration")
    starts = [p.start for s in scenarios.values() for p in s.wrenches]
    end = min(starts + [s.duration for s in scenarios.values()])
    period = first.control_period
    return float(np.floor(end / period + 1e-9) * period)


def simulate_branches(scenarios: Mapping[str, Scenario], *,
                      map_branches: Callable = map) -> dict[str, RunLog]:
    """Runs ``scenarios`` as one shared prefix and a branch each.

    The prefix (every setting alike, no push yet) runs once; each branch
    continues from a copy of its Context (the noise is a function of the
    seed, a parameter of the Context, and of time), with its own pushes.
    The logs are those of running each scenario alone.
    ``map_branches(function, tasks)`` calls ``function(*task)`` for each
    ``(name,)`` task and yields its ``(name, RunLog)`` results: ``map`` (the
    default) in this process, or ``processes.map_unordered``, whose workers
    are forked after the prefix has run and so start from it.
    """
    first = next(iter(scenarios.values()))
    prefix = shared_prefix(scenarios)
    loop = build_closed_loop(first)
    check_scenario_reference(loop.plant, loop.station.frame, loop.path,
                             scenarios.values())
    simulator = Simulator(loop.diagram)
    prefix_context = simulator.get_mutable_context()
    human = loop.station.human
    human.set_pushes(human.GetMyMutableContextFromRoot(prefix_context), [])
    loop.set_initial_state(prefix_context, first.seed)
    simulator.Initialize()
    simulator.AdvanceTo(prefix)

    def run_branch(name: str) -> tuple[str, RunLog]:
        scenario = scenarios[name]
        context = prefix_context.Clone()
        human.set_pushes(human.GetMyMutableContextFromRoot(context),
                         pushes(scenario.wrenches))
        branch = Simulator(loop.diagram, context)
        branch.Initialize(InitializeParams(suppress_initialization_events=True))
        _drop_repeated_sample(loop.run_logger.logger.FindMutableLog(context))
        branch.AdvanceTo(scenario.duration)
        return name, _finish(loop, scenario, context)

    return dict(map_branches(run_branch, [(name,) for name in scenarios]))


def _drop_repeated_sample(log) -> None:
    """Initialize publishes the prefix's last sample again: drops the copy."""
    times, data = log.sample_times().copy(), log.data().copy()
    if not (times[-1] == times[-2] and np.array_equal(data[:, -1], data[:, -2])):
        raise RuntimeError("the branch's log does not repeat the prefix's last sample")
    log.Clear()
    for time, sample in zip(times[:-1], data.T[:-1]):
        log.AddData(time, sample)
