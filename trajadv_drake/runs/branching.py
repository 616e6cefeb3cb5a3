"""Many scenarios at once, from shared prefixes: the engine of every multi-run command.

``reproduce``, ``compare`` and ``sweep`` hand ``run_cases`` their cases (named
scenarios) and get one result per case back, from local workers or a Dask
cluster (``common.processes``); the per-case work is the same either way.

**Shared prefixes.** Scenarios with the same ``prefix_key`` (every setting
alike but the pushes, the spring person's plan and the duration) run alike
until the person touches the robot: the human's force is zero before a
push's start or the spring person's taking hold. One *trunk* runs with
nobody touching it; each case *branches* from a copy of the trunk's Context
at its *branch time* (that first touch, or its duration, on a control step)
and runs on alone with its own person (``closed_loop.branch``): the same
logs as the case run alone, bit for bit.
The trunk moves forward through the branch times in order, so cases that
push later share more of it (a tree with one trunk).

**Chunks.** ``plan`` cuts the work into chunks: the cases of one trunk in
order of branch time, about ``CHUNKS_PER_JOB`` chunks per job of a trunk
with many cases, or a case alone. A worker keeps its last trunk, so the
next chunk of the same trunk goes on from it; a trunk runs at most about
once per worker.

**Memory.** A worker builds a closed loop once per structure
(``closed_loop.LOOPS``) and runs every case of it by setting its Context
(its pushes, seed and the method's numeric settings). Once it has built
``LOOPS.capacity`` diagrams, a chunk of a new structure runs in a child
process forked for it (``processes.in_child``, where the platform lets a
process fork), so the worker's memory stays flat however many cases and
structures it runs.

**Failures.** A case's exception (Drake's solver, a divergence, an
unreachable reference, a model found bad late) is that case's result; the
other cases go on. ``finish(name, scenario, log, error, seconds)``, a
module-level function (Dask pickles it), turns each case into what the
caller keeps, in the worker: a sweep keeps the summary, not the log.
"""

from __future__ import annotations

import dataclasses
import math
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np
from pydrake.systems.analysis import Simulator

from ..common import processes
from .closed_loop import LOOPS, ClosedLoop, advance, branch, closed_loop_for, simulate
from .logger import LogPrefix
from .reachability import scenario_psi_end
from .run_log import RunLog
from .scenario import HumanConfig, Scenario, dump_scenario

CHUNKS_PER_JOB = 2  # chunks of one trunk per job: the last ones even out the jobs


def prefix_key(scenario: Scenario) -> str:
    """Scenarios with the same key share a trunk: alike but for their pushes,
    the spring person's plan and the duration."""
    return dump_scenario(dataclasses.replace(
        scenario, wrenches=[], duration=0.0,
        human=HumanConfig(model=scenario.human.model)))


def branch_time(scenario: Scenario) -> float:
    """Until when ``scenario`` runs as the trunk: its first push's start, or
    the spring person's taking hold (or its duration), down to a control step;
    a recorded pull may act from the start."""
    starts = [p.start for p in scenario.wrenches]
    if scenario.human.model == "spring":
        starts.append(scenario.human.start)
    if scenario.human.model == "recorded":
        starts.append(0.0)
    end = min(starts + [scenario.duration])
    period = scenario.control_period
    return float(np.floor(end / period + 1e-9) * period)


def untouched(scenario: Scenario) -> Scenario:
    """``scenario`` with nobody touching the robot: the trunk's."""
    return dataclasses.replace(scenario, wrenches=[], human=dataclasses.replace(
        scenario.human, duration=0.0))


@dataclass(frozen=True)
class Chunk:
    """Cases run one after the other in one worker: of one trunk (``shared``,
    in order of branch time), or one case alone."""

    cases: tuple[tuple[str, Scenario], ...]
    shared: bool

    def cost(self) -> float:
        """Simulated seconds, with the trunk run from t = 0."""
        if not self.shared:
            return self.cases[0][1].duration
        return (max(branch_time(s) for _, s in self.cases)
                + sum(s.duration - branch_time(s) for _, s in self.cases))


def plan(cases: dict[str, Scenario], jobs: int) -> list[Chunk]:
    """The chunks of ``cases`` for ``jobs`` workers, the costliest first."""
    trunks: dict[str, list[tuple[str, Scenario]]] = {}
    chunks = []
    for name, scenario in cases.items():
        trunks.setdefault(prefix_key(scenario), []).append((name, scenario))
    for members in trunks.values():
        if len(members) == 1:
            chunks.append(Chunk(tuple(members), shared=False))
            continue
        members.sort(key=lambda case: branch_time(case[1]))
        size = math.ceil(len(members) / min(len(members), jobs * CHUNKS_PER_JOB))
        chunks += [Chunk(tuple(members[i:i + size]), shared=True)
                   for i in range(0, len(members), size)]
    # The costliest first; among equals, the one that reaches the furthest
    # psi first, so that a worker's reference check (kept per diagram,
    # ``ClosedLoop.check_reference``) covers the cases after it.
    return sorted(chunks, key=lambda chunk: (chunk.cost(), max(
        scenario_psi_end(s) for _, s in chunk.cases)), reverse=True)


def run_chunk(chunk: Chunk, finish: Callable) -> list:
    """The chunk's results, ``finish(...)`` of each case; the per-task
    function of every executor."""
    if not LOOPS.has_room_for(chunk.cases[0][1]):
        return processes.in_child(_run_chunk, chunk, finish)
    return _run_chunk(chunk, finish)


def run_cases(cases: dict[str, Scenario], finish: Callable, *,
              jobs: int | None = None, scheduler: str | None = None) -> Iterator:
    """``finish(...)`` of every case, as the chunks finish. The workers (or
    the cluster's client) start now; iterate for the results."""
    workers = processes.workers(jobs=jobs, scheduler=scheduler)
    tasks = [(chunk, finish) for chunk in plan(cases, workers)]
    chunks = processes.map_unordered(run_chunk, tasks, jobs=jobs, scheduler=scheduler)
    return (result for results in chunks for result in results)


# Each thread's last trunk (a Dask worker may run chunks in threads side by
# side): its prefix key and its Simulator, at some time.
_local = threading.local()


def _run_chunk(chunk: Chunk, finish: Callable) -> list:
    if not chunk.shared:
        name, scenario = chunk.cases[0]
        return [_case(name, scenario, finish, lambda: simulate(scenario))]
    first = chunk.cases[0][1]
    try:
        loop = closed_loop_for(first)
        trunk = _trunk_at(loop, first, branch_time(first))
    except Exception as error:  # every case of the chunk fails alike
        return [finish(name, s, None, error, 0.0) for name, s in chunk.cases]
    failed: Exception | None = None  # the trunk's: that of every later case
    logs: LogPrefix | None = None  # the trunk's logs, at ``logs_time``
    logs_time = None

    def run(scenario: Scenario) -> RunLog:
        nonlocal failed, logs, logs_time
        loop.check_reference([scenario])  # as simulate(scenario) does
        if failed is not None:
            raise failed
        try:
            # Only forward: AdvanceTo(now) would apply the updates due now.
            if branch_time(scenario) > trunk.get_context().get_time():
                advance(trunk, untouched(scenario), branch_time(scenario))
        except Exception as error:
            _local.trunk = None
            failed = error
            raise
        now = trunk.get_context().get_time()
        if logs_time != now:  # each trunk sample's logs computed once
            logs, logs_time = loop.log_prefix(trunk.get_context(), logs), now
        return branch(loop, trunk.get_context(), scenario, logs)

    return [_case(name, scenario, finish, lambda s=scenario: run(s))
            for name, scenario in chunk.cases]


def _trunk_at(loop: ClosedLoop, scenario: Scenario, t: float) -> Simulator:
    """This thread's trunk for ``scenario``, at a time no later than ``t``."""
    key = prefix_key(scenario)
    kept = getattr(_local, "trunk", None)
    if kept is not None and kept[0] == key and kept[1].get_context().get_time() <= t:
        return kept[1]
    simulator = Simulator(loop.diagram)
    loop.start(simulator.get_mutable_context(), untouched(scenario))
    simulator.Initialize()
    _local.trunk = (key, simulator)
    return simulator


def _case(name: str, scenario: Scenario, finish: Callable, run: Callable[[], RunLog]):
    start = time.perf_counter()
    try:
        log, error = run(), None
    except Exception as e:  # the case's row; Ctrl-C is not an Exception
        log, error = None, e
    return finish(name, scenario, log, error, time.perf_counter() - start)
