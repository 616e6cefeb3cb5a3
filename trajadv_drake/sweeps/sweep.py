"""``trajadv sweep``: every case of a sweep file, run once, resumably.

``run_sweep(sweep, out_dir)`` writes

- ``cases/<id>/summary.json`` and ``scenario.yaml`` for each case (and its
  ``log.npz`` with ``keep_logs``), each folder whole or not at all
  (``sweep_case.write_case``);
- ``sweep.csv``: one row per case, in case order: ``case``, the varied values,
  every one-value field of ``summary.json`` (empty where it is null; its
  ``warnings`` joined by "; "),
  ``diverged`` and ``error`` (a failed case's one line, or empty) and
  ``stable`` (``sweep_case.stable``);
  floats are written with ``repr``, so equal results give equal files;
- ``heatmaps/A__B.png`` and ``.svg`` for each pair of grid axes
  (``heatmap.heat_maps``).

A case whose robot's runs share no prefixes (the stand-up,
``RobotEntry.branches``) runs alone (``sweep_case.single_result``) in the
same workers, and its heat maps show the time to stand, the least CoP
margin and the fraction that stood up.

The other cases run through ``runs.branching``: cases that differ only in their
pushes share the simulation up to their first push, and each worker builds
a diagram once per structure. A case that fails (its loop diverged, Drake
could not take a step, any other error) is a row that says so; the sweep
goes on. ``run_sweep`` returns the rows; ``trajadv sweep`` exits 0 unless
every case failed (then 1: nothing came out of the sweep).

A case whose ``summary.json`` is in place is finished: running the same sweep
into the same folder again runs only the others, so an interrupted sweep
loses at most the cases that were running. A finished case whose scenario is
not the sweep's is an error, not a silent mix of two sweeps.
"""

from __future__ import annotations

import csv
import functools
import itertools
import os
import sys
from pathlib import Path

from ..common.output import staged_dir
from ..common.processes import check_jobs, map_unordered
from ..robots.registry import robot_entry
from ..runs.branching import run_cases
from ..runs.scenario import dump_scenario
from .heatmap import PANELS, STANDUP_PANELS, heat_maps
from .sweep_case import (
    case_result,
    failed,
    read_summary,
    remove_partial,
    scalars,
    single_result,
    stable,
    write_case,
)
from .sweep_file import Sweep, SweepError
from .sweep_progress import SweepProgress

CSV = "sweep.csv"


def run_sweep(sweep: Sweep, out_dir: str | Path, *, jobs: int | None = None,
              scheduler: str | None = None, keep_logs: bool = False,
              progress=None) -> list[dict]:
    """Runs the unfinished cases of ``sweep`` into ``out_dir``; returns the CSV rows."""
    progress = sys.stderr if progress is None else progress
    if scheduler is None:
        jobs = check_jobs(jobs)
    out_dir = Path(out_dir)
    cases_dir = out_dir / "cases"
    summaries = _finished(sweep, cases_dir)
    total = len(sweep.cases)
    if summaries:
        print(f"skipping {len(summaries)} of {total} cases, already finished "
              f"in {out_dir}", file=progress)
    todo = [case for case in sweep.cases if case.id not in summaries]
    if todo:
        processes = min(jobs or 1, len(todo))
        where = (f"the Dask cluster at {scheduler}" if scheduler else
                 f"{processes} process{'es' if processes > 1 else ''}")
        standups = [case for case in todo if _runs_alone(case)]
        others = {case.id: case.scenario for case in todo if not _runs_alone(case)}
        results = itertools.chain(
            run_cases(others, functools.partial(case_result, keep_logs=keep_logs),
                      jobs=jobs, scheduler=scheduler) if others else (),
            map_unordered(single_result, [(c.id, c.scenario, keep_logs) for c in standups],
                          jobs=jobs, scheduler=scheduler) if standups else ())
        cases_dir.mkdir(parents=True, exist_ok=True)
        remove_partial(cases_dir)
        print(f"running {len(todo)} cases on {where}", file=progress)
        display = SweepProgress(total, skipped=len(summaries), stream=progress)
        for result in results:
            write_case(cases_dir, result)
            summaries[result.case_id] = result.summary
            display.update(failed=failed(result.summary))
    rows = [_row(sweep, case, summaries[case.id]) for case in sweep.cases]
    _write_csv(out_dir / CSV, rows)
    if len(sweep.axes) >= 2:
        with staged_dir(out_dir / "heatmaps") as tmp:
            heat_maps(rows, sweep.axes, tmp, title=sweep.name, panels=(
                STANDUP_PANELS if all(map(_is_standup, sweep.cases)) else PANELS))
    n_stable = sum(row["stable"] for row in rows)
    n_diverged = sum(bool(row["diverged"]) for row in rows)
    n_error = sum(bool(row["error"]) for row in rows)
    print(f"{out_dir / CSV}: {total} cases, {n_stable} stable, {n_diverged} "
          f"diverged, {n_error} failed with an error", file=progress)
    return rows


def _runs_alone(case) -> bool:
    """A case whose robot's runs share no prefixes (``RobotEntry.branches``)."""
    return not robot_entry(case.scenario.model.robot).branches


def _is_standup(case) -> bool:
    return robot_entry(case.scenario.model.robot).scene == "standup"


def _finished(sweep: Sweep, cases_dir: Path) -> dict[str, dict]:
    """The summaries of the cases already finished in ``cases_dir``."""
    summaries = {}
    for case in sweep.cases:
        summary = read_summary(cases_dir, case.id)
        if summary is None:
            continue
        if summary.get("scenario") != dump_scenario(case.scenario):
            raise SweepError(f"{cases_dir / case.id} holds another scenario "
                             f"than case {case.id} of this sweep; use another --out")
        summaries[case.id] = summary
    return summaries


def _row(sweep: Sweep, case, summary: dict) -> dict:
    fields = scalars(summary)
    return {"case": case.id, **case.values,
            **{k: v for k, v in fields.items() if k not in ("diverged", "error")},
            "diverged": fields.get("diverged", ""),
            "error": fields.get("error", ""),
            "stable": stable(summary, sweep.stability)}


def _cell(value) -> str:
    if value is None:
        return ""
    return repr(value) if isinstance(value, float) else str(value)


def _write_csv(path: Path, rows: list[dict]) -> None:
    columns = list(dict.fromkeys(k for row in rows for k in row))
    for last in ("diverged", "error", "stable"):  # after any row's summary fields
        columns.remove(last)
        columns.append(last)
    tmp = path.with_name(f".{path.name}.partial")
    with open(tmp, "w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(columns)
        writer.writerows([_cell(row.get(c, "")) for c in columns] for row in rows)
    os.replace(tmp, path)
