"""Figures in the layout of the paper's Fig. 4 (tracking error, no wrench) and Fig. 5.

Fig. 5 has six panels: (a) the external interaction wrench, (b) the correction
wrench, (c) psi_dot, (d) psi, (e) the reference trajectory beside the psi = t
one, (f) the tracking error. Assistive runs are drawn in cool colours and
agnostic runs in warm ones, so the pushes that helped stand out.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .run_log import RunLog  # noqa: E402

ASSISTIVE = ("#1f4e9c", "#2a9d8f", "#6a4c93", "#3a86ff")
AGNOSTIC = ("#d62828", "#f77f00", "#b5651d", "#e76f51")
FORCE_STYLES = ("-", "--", ":")


def _save(fig, out_dir: Path, stem: str) -> list[Path]:
    paths = [out_dir / f"{stem}.png", out_dir / f"{stem}.svg"]
    fig.savefig(paths[0], dpi=130)
    fig.savefig(paths[1])
    plt.close(fig)
    return paths


def _colors(runs: Mapping[str, RunLog], assistive: Mapping[str, bool]):
    cool, warm = iter(ASSISTIVE * 3), iter(AGNOSTIC * 3)
    return {name: next(cool) if assistive.get(name) else next(warm)
            for name in runs}


def _axis(log: RunLog) -> int:
    """The world axis shown: the sinusoid's, or the one the path moves most along."""
    r = log.scenario.reference
    if r.kind == "sinusoid":
        return "xyz".index(r.axis)
    return int(np.ptp(log["x_d"], axis=0).argmax())


def _time_reference(log: RunLog, axis: int) -> np.ndarray:
    """``x_d(t)``: the reference along the path if psi were t.

    ``x_d`` is a function of psi, and psi >= t increases, so the logged
    ``(psi, x_d)`` pairs give it at psi = t by interpolation.
    """
    return np.interp(log["t"], log["psi"], log["x_d"][:, axis])


def fig5(runs: Mapping[str, RunLog], assistive: Mapping[str, bool],
         out_dir: Path, stem: str, title: str,
         zoom: tuple[float, float] | None = None) -> list[Path]:
    """The six panels of Fig. 5 for a set of runs; returns the PNG and SVG paths.

    ``zoom`` (s) narrows panels (a) to (c) to the pushes.
    """
    colors = _colors(runs, assistive)
    fig, axes = plt.subplots(3, 2, figsize=(13, 10))
    (ax_f, ax_c), (ax_pd, ax_p), (ax_x, ax_e) = axes
    for name, log in runs.items():
        t, color = log["t"], colors[name]
        label = f"({name}) {'assistive' if assistive.get(name) else 'agnostic'}"
        applied = log["wrench_applied"][:, :3]
        for k, style in enumerate(FORCE_STYLES):
            if np.any(applied[:, k]):
                ax_f.plot(t, log["wrench_measured"][:, k], style, color=color,
                          lw=1, label=f"{label}: f{'xyz'[k]}")
        axis = _axis(log)
        ax_c.plot(t, log["correction"][:, axis], color=color, label=label)
        ax_pd.plot(t, log["psi_dot"], color=color, label=label)
        ax_p.plot(t, log["psi"], color=color, label=label)
        ax_x.plot(t, log["x_d"][:, axis], color=color, label=label)
        ax_e.plot(t, 1e3 * log.tracking_error(), color=color, label=label)
    first = next(iter(runs.values()))
    ax_p.plot(first["t"], first["t"], "k:", lw=1, label="psi = t")
    ax_x.plot(first["t"], _time_reference(first, _axis(first)), "k:", lw=1,
              label="reference with psi = t")
    axis_name = "xyz"[_axis(first)]
    ax_f.set_ylabel("measured force (N)")
    ax_f.set_title("(a) external interaction wrench, as the F/T sensor reads it")
    ax_c.set_ylabel(f"correction, {axis_name} (m/s$^2$)")
    ax_c.set_title("(b) correction wrench alpha xdot_d / |xdot_d|")
    ax_pd.set_ylabel("psi_dot (-)")
    ax_pd.set_title("(c) psi_dot")
    ax_p.set_ylabel("psi (s)")
    ax_p.set_title("(d) psi")
    ax_x.set_ylabel(f"x_d, {axis_name} (m)")
    ax_x.set_title("(e) reference trajectory")
    ax_e.set_ylabel("|x - x_d| (mm)")
    ax_e.set_title("(f) tracking error")
    for ax in axes.flat:
        ax.grid(alpha=0.3)
        ax.set_xlabel("time (s)")
    if zoom is not None:
        for ax in (ax_f, ax_c, ax_pd):
            ax.set_xlim(*zoom)
    ax_f.legend(fontsize=7, ncol=2, loc="upper left")
    ax_p.legend(fontsize=7, loc="upper left")
    ax_x.legend(fontsize=7, ncol=2, loc="lower left")
    fig.suptitle(title)
    fig.tight_layout()
    return _save(fig, out_dir, stem)


def fig4(log: RunLog, out_dir: Path, stem: str = "fig4_tracking_error") -> list[Path]:
    """Tracking error under no external wrench, per axis and in norm (Fig. 4)."""
    fig, ax = plt.subplots(figsize=(8, 3.5))
    error = 1e3 * (log["x"] - log["x_d"])
    for k in range(3):
        ax.plot(log["t"], error[:, k], lw=1, label=f"{'xyz'[k]}")
    ax.plot(log["t"], 1e3 * log.tracking_error(), "k", lw=1.5, label="norm")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("x - x_d (mm)")
    ax.set_title("Trajectory tracking error under no external wrench")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=4)
    fig.tight_layout()
    return _save(fig, out_dir, stem)


def plot_run(log: RunLog, out_dir: Path) -> list[Path]:
    """Fig. 5's panels for one run (``trajadv run --plot``)."""
    assistive = bool(np.any(log["correction"] != 0))
    return fig5({"run": log}, {"run": assistive}, Path(out_dir), "run",
                "trajectory advancement")
