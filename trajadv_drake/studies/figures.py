"""Figures in the layout of the paper's Fig. 3 (tracking error, no wrench), Fig. 5 and Fig. 6.

Fig. 5 and Fig. 6 have six panels, titled as the paper's sub-figures: (a) the
external interaction wrench, (b) the correction wrench, (c) psi_dot, (d) psi,
(e) the reference trajectory, (f) the trajectory tracking error. Runs with an
assistive push are drawn in cool colours, agnostic ones in warm colours and
runs without a push in grey. Every legend sits in a row above the panels, off
the data. The builders return a Figure; ``save`` writes it as PNG and SVG.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from ..runs.run_log import RunLog  # noqa: E402
from ..runs.verdict import NO_WRENCH, classify_run, is_assistive, motion_axis  # noqa: E402

ASSISTIVE_COLORS = ("#1f4e9c", "#2a9d8f", "#6a4c93", "#3a86ff")
AGNOSTIC_COLORS = ("#d62828", "#f77f00", "#b5651d", "#e76f51")
NO_WRENCH_COLOR = "#555555"
FORCE_STYLES = ("-", "--", ":")  # f_x, f_y, f_z in panel (a)
PSI_EQUALS_T = dict(color="k", ls=(0, (1, 1.5)), lw=1.2)  # psi = t in (d), (e)
# A row above the panels; it carries the figure's title, which constrained
# layout would otherwise place over it.
LEGEND = dict(loc="outside upper center", fontsize=8, frameon=False,
              title_fontsize=12)

# The paper's sub-figures of Fig. 5 and Fig. 6, and the y label of each.
TITLES = {
    "wrench": "(a) External interaction wrench",
    "correction": r"(b) Correction wrench $\alpha\,\dot{x}_d/\|\dot{x}_d\|$",
    "psi_dot": r"(c) $\dot{\psi}$",
    "psi": r"(d) $\psi$",
    "reference": "(e) Reference trajectory",
    "error": "(f) Trajectory tracking error",
}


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

    ``kinds`` labels each run (``run_classification.classify_run``);
    ``zoom`` (s) narrows panels (a) to (c) to the pushes.
    """
    colors = _colors(kinds)
    fig, axes = plt.subplots(3, 2, figsize=(13, 10.5), layout="constrained")
    (ax_f, ax_c), (ax_pd, ax_p), (ax_x, ax_e) = axes
    first = next(iter(runs.values()))
    axis = motion_axis(first)
    axis_name = "xyz"[axis]
    handles, styles = [], set()
    for name, log in runs.items():
        t, color = log["t"], colors[name]
        for k in _forces_drawn(log, axis):
            styles.add(k)
            ax_f.plot(t, log["wrench_measured"][:, k], FORCE_STYLES[k],
                      color=color, lw=1)
        ax_c.plot(t, log["correction"][:, axis], color=color)
        ax_pd.plot(t, log["psi_dot"], color=color)
        ax_p.plot(t, log["psi"], color=color)
        ax_x.plot(t, log["x_d"][:, axis], color=color)
        ax_e.plot(t, 1e3 * log.tracking_error(), color=color)
        handles.append(Line2D([], [], color=color, label=f"({name}) {kinds[name]}"))
    ax_p.plot(first["t"], first["t"], **PSI_EQUALS_T)
    ax_x.plot(first["t"], _time_reference(first, axis), **PSI_EQUALS_T)
    handles += [Line2D([], [], color="0.35", ls=FORCE_STYLES[k], lw=1,
                       label=f"(a) $f_{'xyz'[k]}$") for k in sorted(styles)]
    handles.append(Line2D([], [], **PSI_EQUALS_T,
                          label=r"(d), (e) with $\psi = t$"))
    labels = {
        ax_f: "measured force (N)",
        ax_c: f"correction along {axis_name} (m/s$^2$)",
        ax_pd: r"$\dot{\psi}$ (-)",
        ax_p: r"$\psi$ (s)",
        ax_x: f"$x_d$ along {axis_name} (m)",
        ax_e: r"$\|x - x_d\|$ (mm)",
    }
    for ax, key in zip(axes.flat, TITLES):
        ax.set_title(TITLES[key])
        ax.set_ylabel(labels[ax])
        ax.set_xlabel("time (s)")
        ax.grid(alpha=0.3)
    if zoom is not None:
        for ax in (ax_f, ax_c, ax_pd):
            ax.set_xlim(*zoom)
    fig.legend(handles=handles, ncol=min(len(handles), 5), title=title, **LEGEND)
    return fig


def tracking_error_figure(panels: Mapping[str, RunLog]) -> Figure:
    """Fig. 3: the tracking error under no external wrench, one panel per run.

    Each panel has ``x - x_d`` per axis and its norm, in mm, on its own scale
    (the ideal sensor's floor is ten times below the noisy one's).
    """
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 2.6 + 2.4 * len(panels)),
                             layout="constrained", squeeze=False)
    for ax, (title, log) in zip(axes[:, 0], panels.items()):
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
    fig.legend(handles=handles, ncol=4, **LEGEND,
               title="Trajectory tracking error under no external wrenches")
    return fig


def run_figure(log: RunLog) -> Figure:
    """Fig. 5's panels for one run (``trajadv run --plot``), labelled as the table would."""
    return advancement_figure({"this run": log}, {"this run": classify_run(log)},
                              "Trajectory advancement along "
                              f"{'xyz'[motion_axis(log)]}, one run")


def plot_run(log: RunLog, out_dir: Path) -> list[Path]:
    """Writes ``run.png`` and ``run.svg``."""
    return save(run_figure(log), out_dir, "run")
