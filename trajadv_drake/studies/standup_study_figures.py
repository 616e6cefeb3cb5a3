"""The stand-up study's figures: one per condition and a summary.

``condition_figure(condition, runs)``: four panels, time on the x axis, the
advancement controller and the ``time`` baseline overlaid (a colour each):

- the CoM forward (world x) and up (world z), solid, against the method's
  reference ``x_d(psi)``, dotted;
- ``psi - t``, the lead;
- the helper's force on the hands (both hands summed, world): forward
  solid, lateral dotted, up dashed; zero without a helper.

``summary_figure(rows)``: the time to stand and the leg torques' RMS per
condition, a bar per controller; a run that did not stand has no bar and
is marked "no stand". ``write_study_figures`` writes ``standup_<condition>.png``
per condition and ``standup_summary.png`` with fixed metadata (the same runs
give the same bytes). ``runs`` maps ``(condition, controller)`` to a run's
``StandupRun.arrays()``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

DPI = 100
COLORS = {"advancement": "#1f4e9c", "time": "#d62828"}
FORCE_STYLES = (("forward", "-"), ("lateral", ":"), ("up", "--"))
PNG_METADATA = {"Software": None}  # no matplotlib version in the file
SUMMARY_STEM = "standup_summary"


def hands_force(arrays: Mapping[str, np.ndarray]) -> np.ndarray:
    """The applied force summed over both hands (N x 3, world): ``wrench_applied``
    is ``[force; torque]`` per hand, left then right."""
    applied = arrays["wrench_applied"]
    return applied[:, 0:3] + applied[:, 6:9]


def condition_figure(condition: str, runs: Mapping[tuple[str, str], Mapping]) -> Figure:
    """``condition``'s four panels, each controller of ``runs`` overlaid."""
    fig, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    (ax_x, ax_z), (ax_lead, ax_force) = axes
    for (cond, controller), a in runs.items():
        if cond != condition:
            continue
        color, t = COLORS.get(controller, "k"), a["t"]
        for ax, i in ((ax_x, 0), (ax_z, 2)):
            ax.plot(t, a["com"][:, i], color=color, label=f"{controller}: CoM")
            ax.plot(t, a["com_d"][:, i], color=color, ls=":", lw=1.4,
                    label=f"{controller}: reference")
        ax_lead.plot(t, a["psi"] - t, color=color, label=controller)
        force = hands_force(a)
        for i, (name, ls) in enumerate(FORCE_STYLES):
            ax_force.plot(t, force[:, i], color=color, ls=ls, label=f"{controller}: {name}")
    ax_x.set_ylabel("CoM x, forward (m)")
    ax_z.set_ylabel("CoM z, up (m)")
    ax_lead.set_ylabel("psi - t (s)")
    ax_force.set_ylabel("force on the hands (N)")
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    for ax in axes[1]:
        ax.set_xlabel("t (s)")
    fig.suptitle(f"Stand-up study: {condition}")
    fig.tight_layout()
    return fig


def summary_figure(rows: Sequence[Mapping]) -> Figure:
    """Time to stand and leg torque RMS per condition and controller."""
    conditions = list(dict.fromkeys(r["condition"] for r in rows))
    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    by = {(r["condition"], r["controller"]): r for r in rows}
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    width = 0.8 / len(controllers)
    x = np.arange(len(conditions))
    for ax, key, label in ((axes[0], "time_to_stand_s", "time to stand (s)"),
                           (axes[1], "leg_torque_rms_nm", "leg torque RMS (N m)")):
        for j, controller in enumerate(controllers):
            values = [by.get((c, controller), {}).get(key) for c in conditions]
            heights = [np.nan if v is None else float(v) for v in values]
            pos = x + (j - (len(controllers) - 1) / 2) * width
            ax.bar(pos, heights, width, color=COLORS.get(controller, "k"), label=controller)
            for p, v in zip(pos, values):
                if v is None:
                    ax.text(p, 0.0, "no stand", rotation=90, ha="center", va="bottom",
                            fontsize=7)
        ax.set_xticks(x, conditions, rotation=20)
        ax.set_ylabel(label)
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Stand-up study: advancement and the time baseline")
    fig.tight_layout()
    return fig


def save_figure(fig: Figure, path: Path) -> Path:
    """Writes ``fig`` to ``path`` with the fixed metadata (the same figure, the same bytes)."""
    fig.savefig(path, dpi=DPI, metadata=PNG_METADATA)
    plt.close(fig)
    return path


def write_study_figures(runs: Mapping[tuple[str, str], Mapping], rows: Sequence[Mapping],
                        out: Path) -> list[Path]:
    """``standup_<condition>.png`` per condition of ``runs`` and the summary, in ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    conditions = list(dict.fromkeys(c for c, _ in runs))
    paths = [save_figure(condition_figure(c, runs), out / f"standup_{c}.png") for c in conditions]
    paths.append(save_figure(summary_figure(rows), out / f"{SUMMARY_STEM}.png"))
    return paths
