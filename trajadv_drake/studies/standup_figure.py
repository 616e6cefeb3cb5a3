"""The stand-up at a glance: one figure of a stand-up run's log (``diagrams/standup.png``).

Six panels, time on the x axis except the soles', and the keyframes:

- the CoM forward (world x) and up (world z) against the method's reference;
- the normal forces on the seat (both thighs) and on each foot, and their sum;
- each foot's centre of pressure in its sole frame (x forward, y left), the
  sole's outline (the contact spheres' polygon) and the controller's CoP
  rectangle drawn, only where the foot is loaded (``icub_standup_verdict.LOADED``);
- the leg joints' torques, left wide and pale under right thin, a colour per joint;
- below, keyframes of the posture drawn from the visual meshes
  (``standup_keyframes``: seated, leaning, seat-off, standing).

The seat-off (``summary["seat_off_s"]``) is a vertical line on every time
panel and the figure's title gives the verdict. ``standup_figure`` builds it
from a run's ``log.npz`` arrays and ``summary.json``; ``plot_standup``
writes it as PNG (and SVG) with fixed metadata, so the same log gives the
same bytes.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from ..robots import icub_standup
from ..robots import icub_whole_body as wb
from ..robots.icub_standup_verdict import LOADED
from .standup_keyframes import KeyframeDrawer, keyframes

STEM = "standup"
DPI = 110
SIDES = (("l", "left"), ("r", "right"))
SEAT_OFF = dict(color="k", ls="--", lw=1.0)
REFERENCE = dict(color="k", ls=(0, (1, 1.5)), lw=1.4)
FOOT_COLORS = {"l": "#1f4e9c", "r": "#d62828"}
SEAT_COLOR = "#2a9d8f"
# Fixed PNG/SVG metadata: no matplotlib version or date in the file.
PNG_METADATA = {"Software": None}
SVG_METADATA = {"Creator": None, "Date": None, "Format": None, "Type": None}


def load_run(run_dir: str | Path) -> tuple[dict[str, np.ndarray], dict]:
    """A stand-up run folder's ``log.npz`` arrays and ``summary.json``."""
    run_dir = Path(run_dir)
    with np.load(run_dir / "log.npz") as data:
        arrays = {name: data[name] for name in data.files}
    return arrays, json.loads((run_dir / "summary.json").read_text())


def _title(summary: Mapping) -> str:
    if summary["stood_up"]:
        verdict = f"stood up at {summary['time_to_stand_s']:.2f} s"
    else:
        verdict = "fell" if summary["fell"] else "did not stand up"
    seat = summary["seat_off_s"]
    seat = "no seat-off" if seat is None else f"seat-off at {seat:.2f} s"
    margin = summary["min_cop_margin_m"]
    margin = "" if margin is None else f", least CoP margin {1e3 * margin:.1f} mm"
    return (f"iCub stands up from the seat: {verdict}, {seat}{margin}, "
            f"max foot slip {1e3 * summary['max_foot_slip_m']:.2f} mm")


def _mark_seat_off(ax, summary: Mapping) -> None:
    if summary["seat_off_s"] is not None:
        ax.axvline(summary["seat_off_s"], **SEAT_OFF)


def _com_panel(ax, t, com, com_d, axis: int, name: str) -> None:
    ax.plot(t, com[:, axis], color="#1f4e9c", lw=1.6, label="CoM")
    ax.plot(t, com_d[:, axis], **REFERENCE, label="reference")
    ax.set_title(f"CoM {name} (world {'xyz'[axis]})")
    ax.set_ylabel(f"CoM {'xyz'[axis]} (m)")


def _force_panel(ax, t, arrays) -> None:
    seat = arrays["seat_force"][:, 2]
    feet = arrays["foot_force"][:, :, 2]
    ax.plot(t, seat, color=SEAT_COLOR, lw=1.6, label="seat (both thighs)")
    # The feet carry nearly the same load: the first is drawn wide and pale
    # under the second, so where they coincide both stay visible.
    for k, (side, word) in enumerate(SIDES):
        wide = k == 0
        ax.plot(t, feet[:, k], color=FOOT_COLORS[side], lw=3.0 if wide else 1.0,
                alpha=0.5 if wide else 1.0, label=f"{word} foot")
    ax.plot(t, seat + feet.sum(axis=1), color="0.55", lw=1.0, label="sum")
    ax.set_title("Normal contact forces (measured)")
    ax.set_ylabel("normal force (N)")


def _cop_panel(ax, arrays, k: int, side: str, word: str):
    """The sole from above: x forward to the right, y (the robot's left) up."""
    (x0, x1), (y0, y1) = wb.SOLE_X, wb.sole_y(side)
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, color="k",
                           lw=1.4, label="sole (contact spheres)"))
    (cx0, cx1), (cy0, cy1) = icub_standup.SOLE_RECT
    ax.add_patch(Rectangle((cx0, cy0), cx1 - cx0, cy1 - cy0, fill=False, color="0.5",
                           ls="--", lw=1.0, label="controller's CoP bound"))
    loaded = arrays["foot_force"][:, k, 2] > LOADED
    cop = arrays["foot_cop"][loaded, k]
    points = ax.scatter(cop[:, 0], cop[:, 1], c=arrays["t"][loaded], s=5,
                        cmap="viridis", label=f"CoP (foot > {LOADED:.0f} N)")
    ax.set_xlim(x0 - 0.015, x1 + 0.015)
    ax.set_ylim(y0 - 0.012, y1 + 0.045)  # room for the legend above the sole
    ax.set_aspect("equal")
    ax.set_title(f"{word.capitalize()} foot: centre of pressure in the sole")
    ax.set_xlabel("sole x, forward (m)")
    ax.set_ylabel("sole y, left (m)")
    ax.legend(loc="upper center", fontsize=7, frameon=False, ncol=3)
    ax.grid(alpha=0.3)
    return points


def _torque_panel(ax, t, tau) -> None:
    index = {name: i for i, name in enumerate(wb.ACTUATED)}
    for j, joint in enumerate(wb.LEG):
        # Left wide and pale under right: where they coincide both show.
        for side, lw, alpha in (("l", 3.0, 0.45), ("r", 1.0, 1.0)):
            ax.plot(t, tau[:, index[f"{side}_{joint}"]], color=f"C{j}", lw=lw,
                    alpha=alpha, label=joint.replace("_", " ") if side == "l" else None)
    ax.set_title("Leg torques (left wide and pale, right thin)")
    ax.set_ylabel("torque (N m)")


def standup_figure(arrays: Mapping[str, np.ndarray], summary: Mapping) -> Figure:
    """The figure of one stand-up (module docstring) from its log and summary."""
    t = arrays["t"]
    fig = plt.figure(figsize=(15, 11.5), layout="constrained")
    grid = fig.add_gridspec(3, 3, width_ratios=[1.0, 1.0, 1.15],
                            height_ratios=[1.0, 1.0, 1.05])
    ax_x, ax_z = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[0, 1])
    ax_f, ax_tau = fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[1, 1])
    _com_panel(ax_x, t, arrays["com"], arrays["com_d"], 0, "forward")
    _com_panel(ax_z, t, arrays["com"], arrays["com_d"], 2, "up")
    _force_panel(ax_f, t, arrays)
    _torque_panel(ax_tau, t, arrays["tau"])
    for ax in (ax_x, ax_z, ax_f, ax_tau):
        _mark_seat_off(ax, summary)
        ax.set_xlabel("time (s)")
        ax.grid(alpha=0.3)
        ax.plot([], [], **SEAT_OFF, label="seat-off")
        ax.legend(fontsize=8, frameon=False, ncol=2 if ax is ax_tau else 1)
    soles = [fig.add_subplot(grid[k, 2]) for k in range(2)]
    points = [_cop_panel(ax, arrays, k, side, word)
              for ax, (k, (side, word)) in zip(soles, enumerate(SIDES), strict=True)]
    fig.colorbar(points[-1], ax=soles, location="right", shrink=0.6,
                 label="time of the CoP sample (s)")
    frames = keyframes(arrays, summary)
    row = grid[2, :].subgridspec(1, len(frames))
    drawer = KeyframeDrawer(summary)
    for i, (label, k) in enumerate(frames):
        note = " (visual meshes, from the right)" if i == 0 else ""
        drawer.draw(fig.add_subplot(row[0, i]), arrays["q"][k], f"{label} at {t[k]:.2f} s{note}")
    fig.suptitle(_title(summary), fontsize=12)
    return fig


def plot_standup(arrays: Mapping[str, np.ndarray], summary: Mapping, out_dir: str | Path,
                 stem: str = STEM, svg: bool = False) -> list[Path]:
    """Writes ``stem.png`` (and ``stem.svg``) into ``out_dir``; the paths."""
    fig = standup_figure(arrays, summary)
    paths = [Path(out_dir) / f"{stem}.png"]
    fig.savefig(paths[0], dpi=DPI, metadata=PNG_METADATA)
    if svg:
        paths.append(Path(out_dir) / f"{stem}.svg")
        with plt.rc_context({"svg.hashsalt": STEM}):
            fig.savefig(paths[1], metadata=SVG_METADATA)
    plt.close(fig)
    return paths
