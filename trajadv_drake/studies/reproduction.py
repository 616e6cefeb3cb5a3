"""``trajadv reproduce``: the paper's RESULTS section from this code.

Table I's six test wrenches each run on their own while the reference moves
in +x, with ``psi_dot_upper = 10``; a seventh run has no wrench, and an
eighth has no wrench and an ideal sensor (the paper's Fig. 3 floor). The
real-robot scenario pushes in +x continuously from t = 30 s to the end. The
runs with the same sensor are alike until the first push at t = 8 s: that
prefix runs once, and the runs branch from a copy of it, in parallel over the
cores (the logs are those of each run alone). Each run's scenario is written beside its log,
so any row re-runs alone with ``trajadv run``.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import math
import multiprocessing
import os
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..common.errors import InputError
from ..common.interrupts import deferred_interrupts, signals_blocked, worker_handlers
from ..common.output import staged_dir
from ..runs.closed_loop import simulate, simulate_branches
from ..runs.diagnostics import run_warnings
from ..runs.run_log import RunLog
from ..runs.scenario import Scenario, SensorConfig, WrenchPulse, dump_scenario
from ..runs.verdict import AGNOSTIC, ASSISTIVE, NO_WRENCH, both, classify_run, push_windows

if TYPE_CHECKING:
    from matplotlib.figure import Figure

# Table I (forces in N); "assistive" is the paper's classification.
TABLE_I = {
    "a": ([10, 0, 0, 0, 0, 0], True),
    "b": ([5, 10, 0, 0, 0, 0], True),
    "c": ([5, 0, 10, 0, 0, 0], True),
    "d": ([-10, 0, 0, 0, 0, 0], False),
    "e": ([0, -10, 0, 0, 0, 0], False),
    "f": ([0, 0, 10, 0, 0, 0], False),
}
PUSH_START = 8.0  # s: psi = t = 8 is in the reference's +x phase (7.5 to 12.5 s)
TABLE_DURATION = 20.0  # s
CONTINUOUS_START = 30.0  # s, as in the paper's real-robot run
CONTINUOUS_DURATION = 60.0  # s
CONTINUOUS_FORCE = 10.0  # N along +x
CONTINUOUS_RAMP = 0.5  # s
# An assumed F/T noise profile (no figures for iCub's foot sensor are given in
# the paper): white noise of 0.2 N / 0.005 N m std, and residual offsets after
# the usual zeroing at start-up of 0.1 N / 0.002 N m.
REALISTIC_SENSOR = SensorConfig(
    noise_std=[0.2, 0.2, 0.2, 0.005, 0.005, 0.005],
    bias=[0.1, -0.1, 0.1, 0.002, -0.002, 0.002], cutoff=20.0)

ADVANCES_S = 0.1  # psi(T) - T of an assistive run (the closed-loop test's bound)
STILL_S = 1e-3  # |psi(T) - T| of an agnostic run
PSI_EQUALS_T = 1e-9  # |psi - t| with no helpful wrench: a float sum of h's
PUSH_ERROR_M = 0.02  # tracking error bound during a push
SETTLED_ERROR_M = 1e-3  # tracking error bound 2 s after a push
SETTLE_S = 2.0


NO_PUSH = ("none", "none_ideal")  # no wrench; realistic and ideal sensor


def paper_scenarios(base: Scenario | None = None) -> dict[str, Scenario]:
    """The reproduction's runs: Table I's a..f, ``none``, ``none_ideal``, ``continuous``.

    ``base`` gives every setting but the pushes and the duration (and the
    sensor of ``none_ideal``, which has none of its noise); by default the
    paper's, with the assumed realistic sensor noise.
    """
    base = base or Scenario(sensor=REALISTIC_SENSOR)

    def with_pushes(duration, pushes):
        return dataclasses.replace(base, duration=duration, wrenches=pushes)

    runs = {name: with_pushes(TABLE_DURATION, [WrenchPulse(
        start=PUSH_START, duration=0.75, wrench=[float(f) for f in wrench])])
        for name, (wrench, _) in TABLE_I.items()}
    runs["none"] = with_pushes(TABLE_DURATION, [])
    runs["none_ideal"] = dataclasses.replace(runs["none"], sensor=SensorConfig())
    runs["continuous"] = with_pushes(CONTINUOUS_DURATION, [WrenchPulse(
        start=CONTINUOUS_START, duration=math.inf,
        wrench=[CONTINUOUS_FORCE, 0, 0, 0, 0, 0], ramp=CONTINUOUS_RAMP)])
    return runs


@dataclass
class Row:
    """One row of the results table, computed from a run's log."""

    run: str
    classification: str
    advancement_s: float
    max_psi_dot: float
    max_tracking_error_m: float
    max_abs_tau: float
    saturated: bool
    tracking_ok: bool
    paper_claim: str
    claim: str  # "pass" or "fail"


def tracking_ok(log: RunLog) -> bool:
    """Under 2 cm while a push is on, under 1 mm from 2 s after it ends."""
    t, error = log["t"], log.tracking_error()
    on = push_windows(log)
    settling = np.zeros_like(on)
    for w in log.scenario.wrenches:
        settling |= (t >= w.start) & (t < w.start + w.duration + SETTLE_S)
    quiet = ~settling
    return bool((not on.any() or error[on].max() < PUSH_ERROR_M)
                and (not quiet.any() or error[quiet].max() < SETTLED_ERROR_M))


def advances_only_in_plus_x(log: RunLog) -> bool:
    """psi_dot > 1 only where the reference moved in +x.

    The psi_dot logged at sample k was computed at sample k-1, from the
    direction of motion there, so the two are compared one sample apart.
    """
    axis = "xyz".index(log.scenario.reference.axis)
    advancing = log["psi_dot"][1:] > 1.0
    return bool(np.all(log["xdot_d"][:-1, axis][advancing] > 0.0))


def table_rows(logs: dict[str, RunLog]) -> list[Row]:
    """The results table, with each paper claim checked on the logs."""
    advancement = {name: log.summary()["advancement_s"] for name, log in logs.items()}
    rows = []
    for name, log in logs.items():
        s = log.summary()
        kind = classify_run(log)
        if name in TABLE_I and TABLE_I[name][1]:
            claim = "assistive: psi advances"
            holds = kind == ASSISTIVE and advancement[name] > ADVANCES_S
            if name == "a":
                claim += ", more than (b) and (c)"
                holds &= all(advancement["a"] > advancement[o]
                             for o in ("b", "c") if o in advancement)
        elif name in TABLE_I:
            claim = "agnostic: psi = t"
            holds = kind == AGNOSTIC and abs(advancement[name]) < STILL_S
        elif name in NO_PUSH:
            claim = "no wrench: psi = t"
            if name == "none_ideal":
                claim = "no wrench, ideal sensor: psi = t"
            holds = kind == NO_WRENCH and bool(
                np.abs(log["psi"] - log["t"]).max() < PSI_EQUALS_T)
        else:
            claim = "advances only while the reference moves in +x"
            holds = (advances_only_in_plus_x(log)
                     and kind == both(log.scenario.reference.axis)
                     and advancement[name] > ADVANCES_S)
        rows.append(Row(
            run=name, classification=kind, advancement_s=s["advancement_s"],
            max_psi_dot=s["max_psi_dot"],
            max_tracking_error_m=s["max_tracking_error_m"],
            max_abs_tau=s["max_abs_tau"], saturated=s["saturated_steps"] > 0,
            tracking_ok=tracking_ok(log), paper_claim=claim,
            claim="pass" if holds else "fail"))
    return rows


COLUMNS = ("run", "classification", "advancement_s", "max_psi_dot",
           "max_tracking_error_m", "max_abs_tau", "saturated", "tracking_ok",
           "paper_claim", "claim")


def _cells(row: Row) -> list[str]:
    values = [getattr(row, c) for c in COLUMNS]
    return [f"{v:.6g}" if isinstance(v, float) else str(v) for v in values]


def table_csv(rows: list[Row]) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(COLUMNS)
    writer.writerows(_cells(r) for r in rows)
    return buffer.getvalue()


def table_markdown(rows: list[Row]) -> str:
    header = ("| run | classification | advancement (s) | max psi_dot | "
              "max tracking error (mm) | max abs tau (N m) | saturated | "
              "tracking bound | paper's claim | holds |")
    lines = [header, "|" + "---|" * 10]
    for r in rows:
        lines.append(
            f"| {r.run} | {r.classification} | {r.advancement_s:+.4f} | "
            f"{r.max_psi_dot:.3f} | {r.max_tracking_error_m * 1e3:.3f} | "
            f"{r.max_abs_tau:.2f} | {'yes' if r.saturated else 'no'} | "
            f"{'ok' if r.tracking_ok else 'exceeded'} | {r.paper_claim} | "
            f"{r.claim} |")
    return "\n".join(lines) + "\n"


def _process_pool(jobs: int):
    """``map_branches`` for ``simulate_branches``: a pool forked after the prefix."""
    def run(function, names):
        pool = None
        try:
            with signals_blocked():
                pool = multiprocessing.get_context("fork").Pool(
                    jobs, initializer=worker_handlers)
            yield from pool.imap_unordered(function, names)
        finally:
            if pool is not None:
                with deferred_interrupts():
                    pool.terminate()
    return run


def run_all(scenarios: dict[str, Scenario], folder: Path, *,
            jobs: int | None = None, progress=sys.stderr) -> dict[str, RunLog]:
    """Runs the scenarios into ``folder/NAME`` (shared prefix, parallel branches).

    Scenarios that differ only in their pushes and duration share a prefix;
    each such group runs in turn. With ``jobs`` > 1, a scenario that shares
    its prefix with no other runs alone in a side process meanwhile, on the
    core that a prefix leaves idle; if none shares a prefix, a pool of
    ``jobs`` processes runs them all.
    """
    if jobs is not None and jobs < 1:
        raise InputError(f"jobs must be >= 1, got {jobs}")
    jobs = min(jobs or os.cpu_count() or 1, len(scenarios))
    # The longest run first, so the last worker does not start it alone.
    ordered = dict(sorted(scenarios.items(), key=lambda item: -item[1].duration))
    groups: dict[str, dict[str, Scenario]] = {}
    for name, scenario in ordered.items():
        key = dump_scenario(dataclasses.replace(scenario, wrenches=[], duration=0.0))
        groups.setdefault(key, {})[name] = scenario
    start = time.perf_counter()
    print(f"running {len(ordered)} scenarios on {jobs} processes", file=progress)
    logs = {}

    def report(results):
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

    shared = [group for group in groups.values() if len(group) > 1]
    alone = [next(iter(group.items())) for group in groups.values()
             if len(group) == 1]
    if not shared and jobs > 1:
        # No prefix to share (``trajadv compare``): a pool of jobs runs them.
        for _ in report(_process_pool(jobs)(_simulate_named, alone)):
            pass
        return {name: logs[name] for name in scenarios}
    side = []
    try:
        if jobs > 1:
            for item in alone:
                with signals_blocked():  # no process unaccounted for
                    side.append(_start_alone(*item))
        for group in shared:
            simulate_branches(group, map_branches=lambda function, names:
                              report(_process_pool(jobs)(function, names)))
        for _ in report(_finish_alone(*process) for process in side):
            pass
    finally:  # after an interrupt or an error, the side runs end too
        with deferred_interrupts():
            for _, process, _ in side:
                if process.is_alive():
                    process.terminate()
                process.join()
    if jobs == 1:
        for _ in report(_simulate_named(item) for item in alone):
            pass
    return {name: logs[name] for name in scenarios}


def _simulate_named(item: tuple[str, Scenario]) -> tuple[str, RunLog]:
    name, scenario = item
    return name, simulate(scenario)


def _start_alone(name: str, scenario: Scenario):
    """A forked process running ``simulate(scenario)``; see ``_finish_alone``.

    Start it inside ``signals_blocked`` (see ``interrupts``)."""
    context = multiprocessing.get_context("fork")
    receiver, sender = context.Pipe(duplex=False)
    process = context.Process(target=_run_alone, args=(sender, scenario))
    process.start()
    sender.close()
    return name, process, receiver


def _run_alone(sender, scenario: Scenario) -> None:
    worker_handlers()
    try:
        result = simulate(scenario)
    except Exception as error:  # re-raised in the parent by _finish_alone
        result = error
    sender.send(result)
    sender.close()


def _finish_alone(name: str, process, receiver) -> tuple[str, RunLog]:
    result = receiver.recv()
    process.join()
    if isinstance(result, Exception):
        raise result
    return name, result


def paper_figure_makers(logs: dict[str, RunLog], rows: list[Row]
                        ) -> dict[str, Callable[[], Figure]]:
    """How to draw the paper's Fig. 3, 5 and 6 from the runs, by file stem.

    Each run is labelled as its table row.
    """
    from .figures import advancement_figure, tracking_error_figure

    kinds = {r.run: r.classification for r in rows}
    return {
        "fig3_tracking_error": lambda: tracking_error_figure({
            "(a) Ideal F/T sensor": logs["none_ideal"],
            "(b) F/T sensor with the assumed realistic noise": logs["none"]}),
        "fig5_simulation": lambda: advancement_figure(
            {name: logs[name] for name in TABLE_I}, kinds,
            "Simulation: 1D trajectory advancement along x, Table I's test "
            "wrenches (one run each)", zoom=(PUSH_START - 1.0, PUSH_START + 3.0)),
        "fig6_real_robot": lambda: advancement_figure(
            {"continuous": logs["continuous"]}, kinds,
            "The real-robot scenario: 1D trajectory advancement along x, a "
            f"continuous +x wrench from t = {CONTINUOUS_START:g} s"),
    }


def paper_figures(logs: dict[str, RunLog], rows: list[Row]
                  ) -> dict[str, Figure]:
    """The paper's Fig. 3, 5 and 6 from the runs, by file stem."""
    return {stem: make() for stem, make
            in paper_figure_makers(logs, rows).items()}


_DRAWING = None  # (figure makers, folder) while a pool draws them


def _draw(stem: str) -> str:
    from .figures import save

    makers, folder = _DRAWING
    save(makers[stem](), folder, stem)
    return stem


def save_figures(makers: dict[str, Callable[[], Figure]], folder: Path, *,
                 jobs: int) -> None:
    """Draws and writes each figure (PNG and SVG), ``jobs`` at a time.

    Drawing is most of ``reproduce``'s time after the runs; a process pool
    forked with the runs in memory draws the figures side by side.
    """
    global _DRAWING
    _DRAWING = (makers, folder)
    try:
        if jobs > 1:
            for _ in _process_pool(min(jobs, len(makers)))(_draw, list(makers)):
                pass
        else:
            for stem in makers:
                _draw(stem)
    finally:
        _DRAWING = None


def write_per_run(write: Callable[[RunLog, Path], object],
                  logs: dict[str, RunLog], folder: Path, *,
                  jobs: int | None = None) -> None:
    """Calls ``write(log, folder / NAME)`` for each run, over a process pool."""
    jobs = min(jobs or os.cpu_count() or 1, len(logs))
    with multiprocessing.get_context("fork").Pool(jobs) as pool:
        pool.starmap(write, [(log, folder / name) for name, log in logs.items()])


def reproduce(out_dir: Path, *, jobs: int | None = None,
              base: Scenario | None = None,
              per_run: Callable[[RunLog, Path], object] | None = None,
              progress=sys.stderr) -> list[Row]:
    """Runs the paper's experiments and writes runs, figures and the table.

    ``per_run(log, folder)``, if given, writes more into each run's folder
    (``trajadv reproduce --html``: its Meshcat recording).
    """
    scenarios = paper_scenarios(base)
    jobs = jobs or os.cpu_count() or 1
    with staged_dir(out_dir) as tmp:
        logs = run_all(scenarios, tmp / "runs", jobs=jobs, progress=progress)
        if per_run is not None:
            write_per_run(per_run, logs, tmp / "runs", jobs=jobs)
        rows = table_rows(logs)
        (tmp / "results.csv").write_text(table_csv(rows))
        (tmp / "results.md").write_text(table_markdown(rows))
        save_figures(paper_figure_makers(logs, rows), tmp, jobs=jobs)
    print(table_markdown(rows), file=progress)
    return rows


def write_scenarios(folder: Path) -> None:
    """Writes the reproduction's scenarios as YAML (the ``scenarios/`` folder)."""
    folder.mkdir(parents=True, exist_ok=True)
    for name, scenario in paper_scenarios().items():
        (folder / f"{name}.yaml").write_text(dump_scenario(scenario))
