"""Figures in the layout of the paper's Fig. 3 (tracking error, no wrench), Fig. 5 and Fig. 6.

Fig. 5 and Fig. 6 have the six panels of the paper's sub-figures: the
external interaction wrench, the correction wrench, psi_dot, psi, the
reference trajectory and the trajectory tracking error. Their titles carry no
sub-figure letters, which would read as Table I's runs a to f. Colour is the
run: runs with an assistive push in cool colours, agnostic ones in warm
colours and runs without a push in grey, each labelled ``run <name>: <kind>``.
Line style is the quantity (the force along x, y or z; the reference with
psi = t), keyed in a legend of its own. Every legend sits above the panels,
off the data. The builders return a Figure; ``save`` writes it as PNG and SVG.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..robots.registry import robot_entry
from ..runs.run_log import RunLog
from ..runs.verdict import NO_WRENCH, classify_run, is_assistive, motion_axis

ASSISTIVE_COLORS = ("#1f4e9c", "#2a9d8f", "#6a4c93", "#3a86ff")
AGNOSTIC_COLORS = ("#d62828", "#f77f00", "#b5651d", "#e76f51")
NO_WRENCH_COLOR = "#555555"
FORCE_STYLES = ("-", "--", ":")  # the force along x, y, z
FORCE_LABELS = tuple(f"force along {axis}" for axis in "xyz")
PSI_EQUALS_T = dict(color="k", ls=(0, (1, 1.5)), lw=1.2)  # psi = t and x_d(t)
PSI_EQUALS_T_LABEL = r"reference with $\psi = t$"
STYLE_COLOR = "0.35"  # the line-style key's lines: a style, not a run
# A row above the panels. The runs' legend carries the figure's title, which
# constrained layout would otherwise place in the legends' row, over them.
LEGEND = dict(fontsize=8, frameon=False)
TITLE_SIZE, KEY_TITLE_SIZE = 12, 10  # the figure's title; the style key's
# The panels' titles: the paper's sub-figures of Fig. 5 and Fig. 6, in order.
TITLES = (
    "External interaction wrench",
    r"Correction wrench $\alpha\,\dot{x}_d/\|\dot{x}_d\|$",
    r"$\dot{\psi}$",
    r"$\psi$",
    "Reference trajectory",
    "Trajectory tracking error",
)


def save(fig: Figure, out_dir: Path, stem: str) -> list[Path]:
    """Writes ``stem.png`` and ``stem.svg`` into ``out_dir`` and closes ``fig``."""
    paths = [Path(out_dir) / f"{stem}.png", Path(out_dir) / f"{stem}.svg"]
    fig.savefig(paths[0], dpi=130)
    fig.savefig(paths[1])
    plt.close(fig)
    return paths


def _colors(kinds: Mapping[str, str]) -> dict[str, str]:
    cool, warm = iter(ASSISTIVE_COLORS * 3), iter(AGNOSTIC_COLORS * 3)
    return {name: NO_WRENCH_COLOR if kind == NO_WRENCH
            else next(cool) if is_assistive(kind) else next(warm)
            for name, kind in kinds.items()}


def _time_reference(log: RunLog, axis: int) -> np.ndarray:
    """``x_d(t)``: the reference along the path if psi were t.

    ``x_d`` is a function of psi, and psi >= t increases, so the logged
    ``(psi, x_d)`` pairs give it at psi = t by interpolation.
    """
    return np.interp(log["t"], log["psi"], log["x_d"][:, axis])


def _forces_drawn(log: RunLog, axis: int) -> list[int]:
    """The force components a run pushed along; the path's axis if none."""
    pushed = [k for k in range(3) if np.any(log["wrench_applied"][:, k])]
    return pushed or [axis]


def advancement_figure(runs: Mapping[str, RunLog], kinds: Mapping[str, str],
                       title: str, zoom: tuple[float, float] | None = None
                       ) -> Figure:
    """The six panels of Fig. 5 / Fig. 6 for a set of runs along one world axis.

    ``kinds`` classifies each run (``verdict.classify_run``); each is
    labelled ``run <name>: <kind>``. ``zoom`` (s) narrows the wrench,
    correction and psi_dot panels to the pushes.
    """
    return _advancement({f"run {name}: {kinds[name]}": (log, kinds[name])
                         for name, log in runs.items()}, title, zoom)


def _advancement(runs: Mapping[str, tuple[RunLog, str]], title: str,
                 zoom: tuple[float, float] | None) -> Figure:
    """``advancement_figure`` of runs keyed by their legend label, with their kind."""
    colors = _colors({label: kind for label, (_, kind) in runs.items()})
    fig, axes = plt.subplots(3, 2, figsize=(13, 10.5), layout="constrained")
    (ax_f, ax_c), (ax_pd, ax_p), (ax_x, ax_e) = axes
    first = next(iter(runs.values()))[0]
    axis = motion_axis(first)
    run_handles, forces = [], set()
    for label, (log, _) in runs.items():
        t, color = log["t"], colors[label]
        for k in _forces_drawn(log, axis):
            forces.add(k)
            ax_f.plot(t, log["wrench_measured"][:, k], FORCE_STYLES[k],
                      color=color, lw=1)
        ax_c.plot(t, log["correction"][:, axis], color=color)
        ax_pd.plot(t, log["psi_dot"], color=color)
        ax_p.plot(t, log["psi"], color=color)
        ax_x.plot(t, log["x_d"][:, axis], color=color)
        ax_e.plot(t, 1e3 * log.tracking_error(), color=color)
        run_handles.append(Line2D([], [], color=color, label=label))
    ax_p.plot(first["t"], first["t"], **PSI_EQUALS_T)
    ax_x.plot(first["t"], _time_reference(first, axis), **PSI_EQUALS_T)
    style_handles = [Line2D([], [], color=STYLE_COLOR, ls=FORCE_STYLES[k], lw=1,
                            label=FORCE_LABELS[k]) for k in sorted(forces)]
    style_handles.append(Line2D([], [], **PSI_EQUALS_T, label=PSI_EQUALS_T_LABEL))
    axis_name = "xyz"[axis]
    y_labels = (
        "measured force (N)",
        f"correction along {axis_name} (m/s$^2$)",
        r"$\dot{\psi}$ (-)",
        r"$\psi$ (s)",
        f"$x_d$ along {axis_name} (m)",
        r"$\|x - x_d\|$ (mm)",
    )
    for ax, panel, y_label in zip(axes.flat, TITLES, y_labels, strict=True):
        ax.set_title(panel)
        ax.set_ylabel(y_label)
        ax.set_xlabel("time (s)")
        ax.grid(alpha=0.3)
    if zoom is not None:
        for ax in (ax_f, ax_c, ax_pd):
            ax.set_xlim(*zoom)
    fig.legend(handles=run_handles, ncol=min(len(run_handles), 3), title=title,
               title_fontsize=TITLE_SIZE, loc="outside upper left", **LEGEND)
    fig.legend(handles=style_handles, ncol=1 + (len(style_handles) > 2),
               title="line style", title_fontsize=KEY_TITLE_SIZE,
               loc="outside upper right", **LEGEND)
    return fig


def tracking_error_figure(panels: Mapping[str, RunLog]) -> Figure:
    """Fig. 3: the tracking error under no external wrench, one panel per run.

    Each panel has ``x - x_d`` per axis and its norm, in mm, on its own scale
    (the ideal sensor's floor is ten times below the noisy one's).
    """
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 2.6 + 2.4 * len(panels)),
                             layout="constrained", squeeze=False)
    for ax, (title, log) in zip(axes[:, 0], panels.items(), strict=True):
        error = 1e3 * (log["x"] - log["x_d"])
        for k in range(3):
            ax.plot(log["t"], error[:, k], lw=1, color=f"C{k}")
        ax.plot(log["t"], 1e3 * log.tracking_error(), "k", lw=1.5)
        ax.set_title(title)
        ax.set_xlabel("time (s)")
        ax.set_ylabel(r"$x - x_d$ (mm)")
        ax.grid(alpha=0.3)
    handles = [Line2D([], [], color=f"C{k}", lw=1, label=f"${'xyz'[k]}$ component")
               for k in range(3)]
    handles.append(Line2D([], [], color="k", lw=1.5, label=r"$\|x - x_d\|$"))
    fig.legend(handles=handles, ncol=4, loc="outside upper center", **LEGEND,
               title="Trajectory tracking error under no external wrenches",
               title_fontsize=TITLE_SIZE)
    return fig


def run_figure(log: RunLog) -> Figure:
    """Fig. 5's panels for one run (``trajadv run --plot``), labelled ``this run: <kind>``.

    The run is not one of Table I's, so it carries no run letter.
    """
    kind = classify_run(log)
    return _advancement({f"this run: {kind}": (log, kind)},
                        f"Trajectory advancement along {'xyz'[motion_axis(log)]}, "
                        "one run", None)


def plot_run(log: RunLog, out_dir: Path) -> list[Path]:
    """Writes ``run.png`` and ``run.svg``: the figure the robot's entry draws
    (``RobotEntry.scene``): Fig. 5's panels, or the stand-up's
    (``standup_figure``)."""
    if robot_entry(log.scenario.model.robot).scene == "standup":
        from .standup_figure import plot_standup
        return plot_standup(log.arrays, log.summary(), out_dir, stem="run", svg=True)
    return save(run_figure(log), out_dir, "run")
