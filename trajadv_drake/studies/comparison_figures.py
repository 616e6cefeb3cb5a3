"""The figures of ``trajadv compare``: the controllers side by side, V, the Remark's drift.

- ``compare_figure``: psi - t, the human's force and the tracking error of
  every law and mode against one human; a force that is the same under every
  controller (a scripted push) is drawn once, as such, and controllers whose
  runs coincide (``coinciding``) are drawn once, labelled ``X = Y``.
- ``lyapunov_figure``: V of eq. (11) and its finite difference for one run,
  the samples where the Proposition's premises hold shaded.
- ``psi_ddot_drift_figure``: psi_dot and psi - t of the paper's law and the
  Remark's psi_ddot law, and how much psi - t moves once the push is over.
- ``comparison_figures``: all of them for ``compare``'s runs, by file stem.

Panel titles carry no letters: they would read as Table I's runs a to f
(push (a) is in the titles).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from matplotlib.figure import Figure

from ..runs.run_log import RunLog
from .comparison_bench import TWO_SIDED_LOWER, VARIANTS, WANTS, run_name
from .figures import plt  # figures selects matplotlib's Agg backend

# One colour per controller; the baselines are dashed, their dashes offset by
# one dash so that where both keep psi = t the line alternates their colours
# rather than one hiding the other.
STYLES = {
    "paper": ("#1f4e9c", "-"),
    "paper_two_sided": ("#4ea8de", (0, (6, 2))),
    "authors": ("#6a4c93", "-"),
    "psi_ddot": ("#2a9d8f", "-"),
    "phase_stopping": ("#e76f51", "-"),
    "deformation": ("#8d6e63", (0, (1, 1.5))),
    "time": ("#d62828", (0, (3, 3))),
    "impedance": ("#f77f00", (3, (3, 3))),
}
SAME_FORCE = dict(color="k", ls="-", lw=1.3)  # one force for every controller
# Curves closer than this fraction of their peak are one line to the eye
# (a panel is some 200 px tall).
COINCIDE = 1e-3
# The paper's equation numbers. IEEEtran numbers the equation environments
# (1), (2), ... in order through the paper, skipping those marked \notag or
# \nonumber; counted so in its LaTeX source, \label{eq:update-rule} is the
# 9th, eq:lyapunov-function the 11th and eq:sdot-condition the 12th.
EQ_UPDATE_RULE, EQ_LYAPUNOV = 9, 11
LABELS = {
    "paper": f"paper's law (eq. ({EQ_UPDATE_RULE}))",
    "authors": "authors' law ($\\Omega f$ projection)",
    "paper_two_sided": "paper's law, two-sided ($\\dot\\psi \\geq "
                       f"{TWO_SIDED_LOWER:g}$)",
    "psi_ddot": "Remark's $\\ddot\\psi$ law",
    "phase_stopping": "phase stopping (DMP)",
    "deformation": "trajectory deformation (Losey, O'Malley), $\\psi = t$",
    "time": "baseline: feedback linearization, $\\psi = t$",
    "impedance": "baseline: impedance, $\\psi = t$",
}
# In a legend entry of runs that coincide ("X = Y"): each controller in short.
SHORT = {
    "paper": f"paper's law (eq. ({EQ_UPDATE_RULE}))",
    "authors": "authors' law",
    "paper_two_sided": "two-sided",
    "psi_ddot": "Remark's $\\ddot\\psi$ law",
    "phase_stopping": "phase stopping",
    "deformation": "trajectory deformation",
    "time": "feedback linearization",
    "impedance": "impedance",
}


def group_label(group: list[str]) -> str:
    """A controller's label, or ``X = Y = ...`` of the short names of coinciding ones."""
    if len(group) == 1:
        return LABELS[group[0]]
    return " = ".join(SHORT[name] for name in group)


def _outside_legend(fig, axes, rows: int = 2) -> None:
    """One legend under the panels, off the data: the labelled lines of ``axes``.

    In ``rows`` rows, or more where the entries would be wider than the figure.
    """
    entries = {}
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            entries.setdefault(label, handle)
    renderer = fig.canvas.get_renderer()
    for ncol in range(-(-len(entries) // rows), 0, -1):
        legend = fig.legend(list(entries.values()), list(entries), loc="lower center",
                            ncol=ncol, fontsize=9, frameon=False)
        if ncol == 1 or legend.get_window_extent(renderer).width <= fig.bbox.width:
            break
        legend.remove()
    rows = -(-len(entries) // ncol)
    fig.tight_layout(rect=(0, 0.035 * (rows + 1), 1, 0.97))


def _interaction_start(log: RunLog) -> float:
    acting = np.any(log["wrench_applied"] != 0.0, axis=1)
    return float(log["t"][np.argmax(acting)]) if acting.any() else 0.0


def _human_force(log: RunLog) -> np.ndarray:
    """||f||: the norm of the force the human applies, per sample."""
    return np.linalg.norm(log["wrench_applied"][:, :3], axis=1)


def same_force(runs: Mapping[str, RunLog]) -> bool:
    """Whether the human's force is one curve under every run (a scripted push).

    The same sample times and forces within ``COINCIDE`` of the peak.
    """
    logs = list(runs.values())
    t, force = logs[0]["t"], _human_force(logs[0])
    tolerance = COINCIDE * max(float(np.abs(force).max()), 1e-12)
    return all(np.array_equal(log["t"], t)
               and np.abs(_human_force(log) - force).max() <= tolerance
               for log in logs[1:])


def _close(a: np.ndarray, b: np.ndarray) -> bool:
    """Within ``COINCIDE`` of the larger peak of the two (equal if both are 0)."""
    scale = max(float(np.abs(a).max()), float(np.abs(b).max()))
    return bool(np.abs(a - b).max() <= COINCIDE * scale)


def _curves(log: RunLog) -> tuple[np.ndarray, ...]:
    """What ``compare_figure`` draws of a run: psi - t, ||f||, ||x - x_d||."""
    return log["psi"] - log["t"], _human_force(log), log.tracking_error()


def coinciding(runs: Mapping[str, RunLog]) -> list[list[str]]:
    """The runs in groups whose curves would hide each other, in ``runs``' order.

    Two runs coincide when they have the same sample times and each of
    their drawn curves is within ``COINCIDE`` of its peak of the other's (the
    paper's law and the two-sided one under an assistive push, which never
    asks for psi_dot below 1).
    """
    groups: list[list[str]] = []
    for name, log in runs.items():
        for group in groups:
            first = runs[group[0]]
            if np.array_equal(first["t"], log["t"]) and all(
                    _close(a, b) for a, b in zip(_curves(first), _curves(log),
                                                 strict=True)):
                group.append(name)
                break
        else:
            groups.append([name])
    return groups


def compare_figure(runs: Mapping[str, RunLog], title: str) -> Figure:
    """psi - t, ||f|| and ||x - x_d|| of each run (keys of ``STYLES``).

    A force that is the same under every run is drawn once, labelled so;
    otherwise one curve per run. Runs that coincide (``coinciding``) are
    one curve in the first's style, labelled ``X = Y``.
    """
    fig, axes = plt.subplots(3, 1, figsize=(11, 8), sharex=True)
    one_force = len(runs) > 1 and same_force(runs)
    groups = coinciding(runs)
    for group in groups:
        name, log = group[0], runs[group[0]]
        color, style = STYLES[name]
        t = log["t"]
        kw = dict(color=color, ls=style, lw=1.3, label=group_label(group))
        axes[0].plot(t, log["psi"] - t, **kw)
        if not one_force:
            axes[1].plot(t, _human_force(log), **kw)
        axes[2].plot(t, 1e3 * log.tracking_error(), **kw)
    first = next(iter(runs.values()))
    force_title = "the human's force on the foot"
    if one_force:
        axes[1].plot(first["t"], _human_force(first), **SAME_FORCE,
                     label=f"the human's force, the same under all {len(runs)} "
                           "controllers")
        force_title += ": the same under every controller"
    start = _interaction_start(first)
    axes[0].set_ylabel("$\\psi - t$ (s)")
    axes[0].set_title("advancement along the path")
    axes[1].set_ylabel("$\\|f\\|$ (N)")
    axes[1].set_title(force_title)
    axes[2].set_ylabel("$\\|x - x_d\\|$ (mm)")
    axes[2].set_title("tracking error")
    axes[2].set_xlabel("time (s)")
    axes[2].set_xlim(start - 1.0, min(first["t"][-1], start + 6.0))
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(f"Every controller: {title}")
    # Three entries a row at most: the labels are long.
    _outside_legend(fig, axes[:2], rows=-(-len(groups) // 3) + one_force)
    return fig


def premises(log: RunLog) -> np.ndarray:
    """Samples where the Proposition's premises hold.

    ``alpha > 0`` (the correction is active: alpha above the classifier's
    dead-band) and eq. (12) (eq:sdot-condition), which is
    ``(xdot - xdot_d)^T xdot_d <= 0`` (the proof's step before it).
    """
    error = log["xdot"] - log["xdot_d"]
    condition = np.einsum("ij,ij->i", error, log["xdot_d"]) <= 0.0
    return np.any(log["correction"] != 0.0, axis=1) & condition


def _shade(ax, t: np.ndarray, mask: np.ndarray, label: str) -> None:
    """Shades the sample intervals [t_k, t_k+1) where ``mask`` holds."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(int), [0]])))
    for i, (begin, end) in enumerate(zip(edges[::2], edges[1::2], strict=True)):
        ax.axvspan(t[begin], t[min(end, len(t) - 1)], color="#2a9d8f",
                   alpha=0.18, lw=0, label=label if i == 0 else None)


def lyapunov_figure(log: RunLog) -> Figure:
    """V and ``(V_{k+1} - V_k) / h`` around the push, premises shaded."""
    t, V = log["t"], log["lyapunov"]
    dV = np.diff(V) / np.diff(t)
    held = premises(log)[:-1]
    start = _interaction_start(log)
    window = (t >= start - 0.2) & (t <= start + 1.5)
    fig, axes = plt.subplots(2, 1, figsize=(11, 6.5), sharex=True)
    axes[0].semilogy(t[window], V[window], color="#1f4e9c", label="$V$")
    axes[0].set_ylabel("$V$ (m$^2$/s$^2$)")
    axes[0].set_title("$V = \\frac{1}{2}\\|\\dot{\\tilde x}\\|^2 + "
                      "\\frac{1}{2}\\int\\dot{\\tilde x}^T K_P "
                      f"\\int\\dot{{\\tilde x}}$ (eq. ({EQ_LYAPUNOV})))")
    steps = window[:-1]
    axes[1].step(t[:-1][steps], dV[steps], where="post", color="#1f4e9c",
                 label="$(V_{k+1} - V_k)/h$, $h$ = 10 ms")
    axes[1].axhline(0.0, color="k", lw=0.8)
    axes[1].set_ylabel("$dV/dt$ (m$^2$/s$^3$)")
    axes[1].set_title("its finite difference over each control period")
    axes[1].set_xlabel("time (s)")
    for ax in axes:
        _shade(ax, t[:-1][steps], held[steps],
               "premises hold: $\\alpha > 0$, $\\dot\\psi \\geq "
               "\\dot x^T \\partial_\\psi x_d / \\|\\partial_\\psi x_d\\|^2$")
        ax.grid(alpha=0.3)
    fig.suptitle("Lyapunov function under Table I's push (a), the paper's law")
    _outside_legend(fig, axes[1:], rows=1)
    return fig


def psi_ddot_drift_figure(runs: Mapping[str, RunLog]) -> Figure:
    """psi_dot, psi - t, and psi - t's change after the push, per law."""
    fig, axes = plt.subplots(3, 1, figsize=(11, 8))
    for name, log in runs.items():
        color, style = STYLES[name]
        t, lead = log["t"], log["psi"] - log["t"]
        kw = dict(color=color, ls=style, lw=1.3, label=LABELS[name])
        start = _interaction_start(log)
        near = (t >= start - 0.2) & (t <= start + 1.5)
        axes[0].plot(t[near], log["psi_dot"][near], **kw)
        axes[1].plot(t, lead, **kw)
        after = t >= start + 2.0
        axes[2].plot(t[after], 1e3 * (lead[after] - lead[after][0]), **kw)
    axes[0].set_ylabel("$\\dot\\psi$ (-)")
    axes[0].set_title("$\\dot\\psi$ during the push")
    axes[1].set_ylabel("$\\psi - t$ (s)")
    axes[1].set_title("the lead over the whole run")
    axes[2].set_ylabel("change of $\\psi - t$ (ms)")
    axes[2].set_title("drift once the push is over: $\\psi - t$ from "
                      "2 s after the push starts")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.set_xlabel("time (s)")
    fig.suptitle("The Remark's $\\ddot\\psi$ law, $\\psi$ by double "
                 "integration, with sensor noise")
    _outside_legend(fig, axes[1:2], rows=1)
    return fig


def comparison_figures(logs: dict[str, RunLog]) -> dict:
    """The figures of ``compare``, by file stem."""
    titles = {"a": "Table I's push (a)"} | {
        human: f"the spring human who wants {wants}"
        for human, wants in WANTS.items()}
    figures = {f"compare_{human}": compare_figure(
        {v: logs[run_name(v, human)] for v in VARIANTS}, title)
        for human, title in titles.items()}
    figures["lyapunov_a"] = lyapunov_figure(logs[run_name("paper", "a")])
    figures["psi_ddot_drift"] = psi_ddot_drift_figure(
        {v: logs[run_name(v, "a")] for v in ("paper", "psi_ddot")})
    return figures
