"""One case of a sweep: its result, its folder, whether it is ``stable``.

``case_result`` is what a worker keeps of a case it ran (``runs.branching``,
in a local process or on a Dask worker): the case's summary, and its logs
when kept; it writes nothing, so workers need no shared file system. The
sweep's own process writes ``cases/<id>/`` with ``write_case``: the folder is
filled under a temporary name and renamed into place, so a case is finished
exactly when ``cases/<id>/summary.json`` exists. A case that failed is
finished too: its summary holds ``diverged`` (a DivergedError's message:
the closed loop blew up, or Drake could not take a step) or ``error`` (any
other failure, as one line naming its type) instead of the numbers.

A case whose robot's runs share no prefixes (``RobotEntry.branches``
false: the stand-up) runs on its own (``single_result``); a stand-up's
summary has its verdict (``stood_up``, ``why_not``, ``error``, ...), and it
is ``stable`` when it stood up.
"""

from __future__ import annotations

import json
import math
import shutil
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from ..common.errors import InputError
from ..runs.closed_loop import DivergedError, simulate
from ..runs.run_log import RunLog
from ..runs.scenario import Scenario, dump_scenario
from .sweep_file import Stability

SUMMARY = "summary.json"
PARTIAL = ".partial-"  # in the temporary name of a case folder being written


@dataclass
class CaseResult:
    """What a worker sends back: the summary, the logs if kept, the run's time."""

    case_id: str
    summary: dict
    log: RunLog | None
    simulate_s: float  # the seconds that running the case took


def case_result(case_id: str, scenario: Scenario, log: RunLog | None,
                error: Exception | None, seconds: float, *,
                keep_logs: bool = False) -> CaseResult:
    """What the sweep keeps of a case run (``runs.branching``'s ``finish``)."""
    if error is not None:
        key = "diverged" if isinstance(error, DivergedError) else "error"
        return CaseResult(case_id, {key: one_line(error),
                                    "scenario": dump_scenario(scenario)},
                          None, seconds)
    return CaseResult(case_id, log.summary(), log if keep_logs else None, seconds)


def single_result(case_id: str, scenario: Scenario, keep_logs: bool = False) -> CaseResult:
    """A case run on its own (in a worker): its summary, and the log if kept."""
    start = time.perf_counter()
    try:
        log = simulate(scenario)
    except Exception as error:  # the case's row; Ctrl-C is not an Exception
        return case_result(case_id, scenario, None, error, time.perf_counter() - start)
    return case_result(case_id, scenario, log, None, time.perf_counter() - start,
                       keep_logs=keep_logs)


def one_line(error: Exception) -> str:
    """An error's first line; prefixed by its type unless it is an InputError."""
    lines = str(error).strip().splitlines()
    text = lines[0] if lines else ""
    if isinstance(error, InputError):
        return text
    return f"{type(error).__name__}: {text}" if text else type(error).__name__


def failed(summary: dict) -> bool:
    """A case that gave no result (a stand-up's summary always has an ``error``, null)."""
    return bool(summary.get("diverged") or summary.get("error"))


def write_case(cases_dir: Path, result: CaseResult) -> None:
    """Writes ``cases_dir/<id>/`` whole: summary.json, scenario.yaml, log.npz if kept."""
    final = cases_dir / result.case_id
    tmp = Path(tempfile.mkdtemp(prefix=f".{result.case_id}{PARTIAL}",
                                dir=cases_dir))
    try:
        if result.log is not None:
            result.log.write(tmp)
        else:
            (tmp / SUMMARY).write_text(json.dumps(result.summary, indent=2) + "\n")
            (tmp / "scenario.yaml").write_text(result.summary["scenario"])
        if final.exists():  # an earlier folder without its summary: redone
            shutil.rmtree(final)
        tmp.rename(final)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def read_summary(cases_dir: Path, case_id: str) -> dict | None:
    """The summary of a finished case, or None."""
    try:
        return json.loads((cases_dir / case_id / SUMMARY).read_text())
    except FileNotFoundError:
        return None


def remove_partial(cases_dir: Path) -> int:
    """Removes the half-written case folders of an interrupted sweep."""
    partial = [p for p in cases_dir.glob(f".*{PARTIAL}*") if p.is_dir()]
    for p in partial:
        shutil.rmtree(p, ignore_errors=True)
    return len(partial)


def scalars(summary: dict) -> dict:
    """The summary's table cells: its one-value fields (nulls too) and its lists
    of text (``warnings``) joined by "; "; not the scenario's YAML, not versions."""
    cells = {}
    for key, value in summary.items():
        if key == "scenario":
            continue
        if value is None or isinstance(value, (bool, int, float, str)):
            cells[key] = value
        elif isinstance(value, list) and all(isinstance(v, str) for v in value):
            cells[key] = "; ".join(value)
    return cells


def stable(summary: dict, thresholds: Stability) -> bool:
    """Finite, V bounded, never saturated, tracking error under its threshold;
    a stand-up: it stood up."""
    if failed(summary):
        return False
    if "stood_up" in summary:
        return bool(summary["stood_up"])
    numbers = [v for v in scalars(summary).values()
               if isinstance(v, (int, float))]
    return bool(all(math.isfinite(v) for v in numbers)
                and summary["max_lyapunov"] <= thresholds.max_lyapunov
                and summary["saturated_steps"] == 0
                and summary["max_tracking_error_m"] <= thresholds.max_tracking_error_m)
