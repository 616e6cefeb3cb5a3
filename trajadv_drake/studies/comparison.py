"""``trajadv compare``: its runs (``comparison_bench``), table and figures.

``compare.csv`` and ``compare.md`` have one row per (controller, person):

- ``advancement_s``: psi(T) - T;
- ``human_work_j``: the work of the human's wrench on the task frame,
  ``sum_k f_k . (p_{k+1} - p_k) + tau_k . omega_k h`` over the logged
  samples (``wrench_applied[k]`` is held over ``[t_k, t_{k+1})``, so the
  force's part is exact for the frame origin's path; ``metrics.work_steps``);
- ``mean_abs_force_n``, ``peak_force_n``: the mean and the peak of ``||f||``
  over the samples where the human acts;
- ``max_tracking_error_m``, ``max_abs_tau``, ``saturated_steps``: the run's
  summary;
- the protocol's metrics of the run's summary (``world.metrics``):
  ``rms_force_n``, ``human_work_positive_j``, ``human_work_negative_j``,
  ``path_deviation_m`` and ``log_dimensionless_jerk``.

``serves.md`` (``serves_markdown``) is the short answer: for each spring
person, the RMS force they need under each controller, the least in bold.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..common.output import staged_dir
from ..runs.run_log import RunLog
from ..runs.scenario import Scenario
from ..runs.verdict import push_windows
from ..world.metrics import work_steps
from .batch import run_all
from .comparison_bench import (
    HUMANS,
    OFFSET,
    SLOWER,
    SPRING,
    SPRING_HUMANS,
    TWO_SIDED_LOWER,
    VARIANTS,
    WANTS,
    compare_scenarios,
    run_name,
)
from .paper import TABLE_DURATION
from .tables import Column, csv_text, markdown

# The bench's names, for ``from .comparison import ...``.
__all__ = ["HUMANS", "OFFSET", "SLOWER", "SPRING", "SPRING_HUMANS",
           "TWO_SIDED_LOWER", "VARIANTS", "WANTS", "Row", "compare",
           "compare_scenarios", "comparison_row", "human_work", "run_name",
           "serves_markdown", "table_csv", "table_markdown"]


@dataclass
class Row:
    """One row of the comparison, from a run's log."""

    run: str
    law: str
    mode: str
    human: str
    advancement_s: float
    human_work_j: float
    mean_abs_force_n: float
    peak_force_n: float
    max_tracking_error_m: float
    max_abs_tau: float
    saturated_steps: int
    rms_force_n: float
    human_work_positive_j: float
    human_work_negative_j: float
    path_deviation_m: float
    log_dimensionless_jerk: float | None


def human_work(log: RunLog) -> float:
    """The work of the human's wrench on the task frame, J (see the module)."""
    return float(work_steps(log["t"], log["x"], log["xdot"],
                            log["wrench_applied"]).sum())


def comparison_row(name: str, log: RunLog) -> Row:
    variant, human = name.rsplit("_", 1)
    law, mode = VARIANTS[variant]
    force = np.linalg.norm(log["wrench_applied"][:, :3], axis=1)
    acting = push_windows(log)
    s = log.summary()
    return Row(
        run=name, law=law if mode == "advancement" else "-", mode=mode,
        human=human, advancement_s=s["advancement_s"],
        human_work_j=human_work(log),
        mean_abs_force_n=float(force[acting].mean()) if acting.any() else 0.0,
        peak_force_n=float(force.max()),
        max_tracking_error_m=s["max_tracking_error_m"],
        max_abs_tau=s["max_abs_tau"], saturated_steps=s["saturated_steps"],
        **{name: s[name] for name in METRICS})


# The protocol's metrics, from the run's summary.
METRICS = ("rms_force_n", "human_work_positive_j", "human_work_negative_j",
           "path_deviation_m", "log_dimensionless_jerk")


def _ldlj(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


MARKDOWN = (
    Column("run", lambda r: r.run),
    Column("law", lambda r: r.law),
    Column("mode", lambda r: r.mode),
    Column("human", lambda r: r.human),
    Column("advancement (s)", lambda r: f"{r.advancement_s:+.3f}"),
    Column("human work (J)", lambda r: f"{r.human_work_j:.3f}"),
    Column("mean force (N)", lambda r: f"{r.mean_abs_force_n:.2f}"),
    Column("peak force (N)", lambda r: f"{r.peak_force_n:.2f}"),
    Column("max tracking error (mm)", lambda r: f"{r.max_tracking_error_m * 1e3:.2f}"),
    Column("max abs tau (N m)", lambda r: f"{r.max_abs_tau:.2f}"),
    Column("saturated steps", lambda r: str(r.saturated_steps)),
    Column("RMS force (N)", lambda r: f"{r.rms_force_n:.2f}"),
    Column("positive work (J)", lambda r: f"{r.human_work_positive_j:.3f}"),
    Column("negative work (J)", lambda r: f"{r.human_work_negative_j:.3f}"),
    Column("path deviation (mm)", lambda r: f"{r.path_deviation_m * 1e3:.2f}"),
    Column("LDLJ", lambda r: _ldlj(r.log_dimensionless_jerk)),
)


def table_csv(rows: list[Row]) -> str:
    return csv_text(rows, Row)


def table_markdown(rows: list[Row]) -> str:
    return markdown(rows, MARKDOWN)


def serves_markdown(rows: list[Row]) -> str:
    """Which controller serves whom: each spring person's RMS force, N, under each.

    The least effort (the robot that gives the person most of what they
    pull for) is in bold and named in the last column.
    """
    by_run = {row.run: row for row in rows}
    header = ["person", "wants", *VARIANTS, "serves best"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for human, wants in WANTS.items():
        force = {v: by_run[run_name(v, human)].rms_force_n for v in VARIANTS}
        best = min(force, key=force.get)
        cells = [f"**{f:.2f}**" if v == best else f"{f:.2f}"
                 for v, f in force.items()]
        lines.append("| " + " | ".join([human, wants, *cells, best]) + " |")
    return "\n".join(lines) + "\n"


def compare(out_dir: Path, *, jobs: int | None = None,
            base: Scenario | None = None, duration: float = TABLE_DURATION,
            progress=sys.stderr) -> list[Row]:
    """Runs the comparison and writes its runs, table and figures into ``out_dir``."""
    from .comparison_figures import comparison_figures
    from .figures import save

    scenarios = compare_scenarios(base, duration)
    with staged_dir(out_dir) as tmp:
        logs = run_all(scenarios, tmp / "runs", jobs=jobs, progress=progress)
        rows = [comparison_row(name, log) for name, log in logs.items()]
        (tmp / "compare.csv").write_text(table_csv(rows))
        (tmp / "compare.md").write_text(table_markdown(rows))
        (tmp / "serves.md").write_text(serves_markdown(rows))
        for stem, fig in comparison_figures(logs).items():
            save(fig, tmp, stem)
    print(table_markdown(rows), file=progress)
    return rows
