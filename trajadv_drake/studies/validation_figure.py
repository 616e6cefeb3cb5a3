"""``trajadv validate``'s figures: the real iCub against the simulation.

``validation_figure(entries)``: six panels, time from the start of state 2
on the x axis, a colour per condition, the real robot solid and the
simulation (the log's pull replayed, psi = t) dashed: the CoM's forward (x)
and upward (z) displacement from state 2's start; the feet's vertical
forces (both summed); the left leg's hip, knee and ankle pitch torques.
Each panel marks the state times: the real robot's solid, the
simulation's dashed (a colour per condition). A simulation that fell is
drawn until it fell, marked there with a cross.

``pull_figure(entries)``: for the helped logs, the paper's Conclusion on a
recorded pull (a person's or a robot's): the CoM's rise, psi - t and the
joint-torque norm, the same pull with psi on, with psi = t (as the real
robot ran) and nobody, a line style per condition; a run that fell is
drawn until it fell.
``write_figures`` writes ``validation.png`` and, with a helped log,
``pull.png`` (fixed metadata: the same runs, the same bytes).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .authors_logs import JOINTS
from .standup_study_figures import plt, save_figure

PALETTE = ("#1f4e9c", "#2a9d8f", "#d62828", "#e9a03b", "#6a4c93", "#555555")
CONDITION_STYLES = ("-", ":", "--")  # a line style per condition in pull_figure
RUN_STYLES = {"advanced": ("#1f4e9c", "psi on (psi_dot <= 2.5)"),
              "replay": ("#d62828", "psi = t, as the real robot"),
              "nobody": ("#555555", "nobody")}
PANELS = (("CoM x from state 2 (m)", "com", 0), ("CoM z from state 2 (m)", "com", 2),
          ("feet's vertical force (N)", "feet", None),
          ("l_hip_pitch torque (N m)", "tau", JOINTS.index("l_hip_pitch")),
          ("l_knee torque (N m)", "tau", JOINTS.index("l_knee")),
          ("l_ankle_pitch torque (N m)", "tau", JOINTS.index("l_ankle_pitch")))


def _panel_values(s, what: str, index):
    if what == "com":
        i2 = int(np.searchsorted(s.t, s.state_start(2) - 1e-9))
        return s.com[:, index] - s.com[i2, index]
    if what == "feet":
        return s.feet_fz.sum(axis=1)
    return s.tau[:, index]


def _state_ticks(ax, s, color, ls):
    t2 = s.state_start(2)
    for state in (3, 4):
        t = s.state_start(state)
        if t is not None:
            ax.axvline(t - t2, color=color, ls=ls, lw=0.8, alpha=0.6)


def validation_figure(entries):
    """The real robot against the replayed simulation, per condition."""
    fig, axes = plt.subplots(3, 2, figsize=(11, 9.5), sharex=True)
    conditions = list(dict.fromkeys(e["condition"] for e in entries))
    for e in entries:
        color = PALETTE[conditions.index(e["condition"]) % len(PALETTE)]
        first = e is next(x for x in entries if x["condition"] == e["condition"])
        for ax, (_, what, index) in zip(axes.flat, PANELS):
            for side, ls in (("real", "-"), ("replay", "--")):
                s = e["signals"][side]
                name = "real" if side == "real" else "simulated"
                t, values = s.t - s.state_start(2), _panel_values(s, what, index)
                fell = side != "real" and e[side]["fell"]
                if fell:  # drawn until it fell, and marked there
                    kept = s.t <= e[side]["fell_s"]
                    t, values = t[kept], values[kept]
                    ax.plot(t[-1], values[-1], "x", color=color, ms=8)
                ax.plot(t, values, color=color, ls=ls, lw=1.0, alpha=0.8,
                        label=f"{e['condition']}: {name}" if first else None)
                if first:
                    _state_ticks(ax, s, color, ls)
    for ax, (label, _, _) in zip(axes.flat, PANELS):
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("t from the start of state 2 (s); lines: states 3 and 4")
    fig.suptitle("The authors' iCub (solid) and the simulation from its log (dashed)")
    fig.tight_layout()
    return fig


def pull_figure(entries):
    """The helped logs' pulls with psi on, without, and nobody."""
    helped = [e for e in entries if e["helped"]]
    conditions = list(dict.fromkeys(e["condition"] for e in helped))
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for e in helped:
        first = e is helped[0]
        ls = CONDITION_STYLES[conditions.index(e["condition"]) % len(CONDITION_STYLES)]
        for run, (color, label) in RUN_STYLES.items():
            s = e["signals"][run]
            kept = s.t <= (e[run]["fell_s"] if e[run]["fell"] else np.inf)
            t = (s.t - s.state_start(2))[kept]
            i2 = int(np.searchsorted(s.t, s.state_start(2) - 1e-9))
            rise = (s.com[:, 2] - s.com[i2, 2])[kept]
            axes[0].plot(t, rise, color=color, ls=ls, lw=1.0, alpha=0.8,
                         label=label if first else None)
            if e[run]["fell"]:  # drawn until it fell, and marked there
                axes[0].plot(t[-1], rise[-1], "x", color=color, ms=8)
            axes[2].plot(t, np.linalg.norm(s.tau[kept], axis=1), color=color, ls=ls, lw=0.8,
                         alpha=0.7)
        a = e["psi_lead"]
        axes[1].plot(a[0] - e["signals"]["advanced"].state_start(2), a[1],
                     color=RUN_STYLES["advanced"][0], ls=ls, lw=1.0, alpha=0.8,
                     label=e["condition"] if e is next(
                         x for x in helped if x["condition"] == e["condition"]) else None)
    axes[0].set_ylabel("CoM z from state 2 (m)")
    axes[1].set_ylabel("psi - t, psi on (s)")
    axes[2].set_ylabel("joint-torque norm (N m)")
    for ax in axes:
        ax.set_xlabel("t from the start of state 2 (s)")
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=7, loc="upper left")
    fig.suptitle("The recorded pulls at the hands, replayed with psi on, with psi = t, and nobody")
    fig.tight_layout()
    return fig


def write_figures(entries, folder: Path) -> list[Path]:
    """``validation.png`` and, with a helped log, ``pull.png`` in ``folder``."""
    paths = [save_figure(validation_figure(entries), Path(folder) / "validation.png")]
    if any(e["helped"] for e in entries):
        paths.append(save_figure(pull_figure(entries), Path(folder) / "pull.png"))
    return paths
