"""Many runs at once: scenarios into folders, figures and per-run files over
the process pool (``common.processes``).

``run_all`` runs scenarios that differ only in their pushes and duration
from one shared prefix (``runs.closed_loop.simulate_branches``), and the
others alone, side by side; ``save_figures`` and ``write_per_run`` draw and
write on workers forked with the logs in memory.
"""

from __future__ import annotations

import dataclasses
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING

from ..common.processes import check_jobs, launch, map_unordered
from ..runs.closed_loop import simulate, simulate_branches
from ..runs.diagnostics import run_warnings
from ..runs.run_log import RunLog
from ..runs.scenario import Scenario, dump_scenario

if TYPE_CHECKING:
    from matplotlib.figure import Figure


def run_all(scenarios: dict[str, Scenario], folder: Path, *,
            jobs: int | None = None, progress=sys.stderr) -> dict[str, RunLog]:
    """Runs the scenarios into ``folder/NAME`` (shared prefix, parallel branches).

    Scenarios that differ only in their pushes and duration share a prefix;
    each such group runs in turn, its prefix here and its branches on
    ``jobs`` workers forked after it. A scenario that shares its prefix with
    no other runs alone on a worker started first, so it goes on while a
    prefix runs here (on the core that a prefix leaves idle).
    """
    jobs = min(check_jobs(jobs), len(scenarios))
    # The longest run first, so the last worker does not start it alone.
    ordered = dict(sorted(scenarios.items(), key=lambda item: -item[1].duration))
    groups: dict[str, dict[str, Scenario]] = {}
    for name, scenario in ordered.items():
        key = dump_scenario(dataclasses.replace(scenario, wrenches=[], duration=0.0))
        groups.setdefault(key, {})[name] = scenario
    shared = [group for group in groups.values() if len(group) > 1]
    alone = [next(iter(group.items())) for group in groups.values() if len(group) == 1]
    start = time.perf_counter()
    print(f"running {len(ordered)} scenarios on {jobs} processes", file=progress)
    logs: dict[str, RunLog] = {}

    def report(results) -> Iterator[tuple[str, RunLog]]:
        for name, log in results:
            (folder / name).mkdir(parents=True)
            log.write(folder / name)
            logs[name] = log
            print(f"  [{len(logs)}/{len(ordered)}] {name:<10} (elapsed "
                  f"{time.perf_counter() - start:5.1f} s)", file=progress,
                  flush=True)
            for warning in run_warnings(log):
                print(f"  {name}: warning: {warning}", file=progress)
            yield name, log

    def lone_runs(workers: int):
        return launch(_simulate_named, alone, jobs=workers)

    # With no prefix to share (``trajadv compare``) every worker takes lone
    # runs; with one job, they wait for the prefixes.
    side = lone_runs(jobs if not shared else jobs - 1) if jobs > 1 or not shared else None
    try:
        for group in shared:
            simulate_branches(group, map_branches=lambda function, tasks:
                              report(map_unordered(function, tasks, jobs=jobs)))
        side = side or lone_runs(1)
        for _ in report(side):
            pass
    finally:
        if side is not None:
            side.close()
    return {name: logs[name] for name in scenarios}


def _simulate_named(name: str, scenario: Scenario) -> tuple[str, RunLog]:
    return name, simulate(scenario)


def save_figures(makers: dict[str, Callable[[], Figure]], folder: Path, *,
                 jobs: int | None = None) -> None:
    """Draws and writes each figure (PNG and SVG), ``jobs`` at a time.

    Drawing is most of ``reproduce``'s time after the runs; workers forked
    with the runs in memory draw the figures side by side.
    """
    from .figures import save

    def draw(stem: str) -> str:
        save(makers[stem](), folder, stem)
        return stem

    for _ in map_unordered(draw, [(stem,) for stem in makers], jobs=jobs):
        pass


def write_per_run(write: Callable[[RunLog, Path], object],
                  logs: dict[str, RunLog], folder: Path, *,
                  jobs: int | None = None) -> None:
    """Calls ``write(log, folder / NAME)`` for each run, ``jobs`` at a time."""
    tasks = [(log, folder / name) for name, log in logs.items()]
    for _ in map_unordered(write, tasks, jobs=jobs):
        pass
