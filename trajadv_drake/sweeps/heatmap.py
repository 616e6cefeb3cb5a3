"""Heat maps of a sweep: for each pair of grid axes, advancement, tracking error, stability.

Each figure has three panels over the pair's values: the largest
``advancement_s``, the largest ``max_tracking_error_m`` (mm, on a log colour
scale) and the fraction of ``stable`` cases. A cell holds every case with its
pair of values (all the other axes and random draws), so it shows the best
advancement and the worst tracking error that any of them reached; a diverged
case counts as unstable and has no numbers. Values are drawn evenly spaced,
in the sweep file's order. A stand-up sweep's panels (``STANDUP_PANELS``)
are the latest ``time_to_stand_s``, the least ``min_cop_margin_m`` (mm) and
the fraction that stood up.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import LogNorm

ANNOTATE_MAX = 16  # cells per axis up to which each cell shows its number


def _stem(a: str, b: str) -> str:
    return "__".join(re.sub(r"[^A-Za-z0-9_.-]+", "_", k).strip("_") for k in (a, b))


def _label(value) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def _cells(rows, a, b, axes, field, reduce) -> np.ndarray:
    grid = [[[] for _ in axes[a]] for _ in axes[b]]
    for row in rows:
        value = row.get(field)
        grid[axes[b].index(row[b])][axes[a].index(row[a])].append(
            np.nan if value is None else float(value))
    out = np.full((len(axes[b]), len(axes[a])), np.nan)
    for i, j in itertools.product(range(len(axes[b])), range(len(axes[a]))):
        finite = [v for v in grid[i][j] if np.isfinite(v)]
        if field == "stable":
            out[i, j] = np.mean(grid[i][j]) if grid[i][j] else np.nan
        elif finite:
            out[i, j] = reduce(finite)
    return out


def _ink(image, value) -> str:
    """Black on a light cell, white on a dark one."""
    if not np.isfinite(value):
        return "black"
    r, g, b, _ = image.cmap(image.norm(value))
    return "black" if 0.299 * r + 0.587 * g + 0.114 * b > 0.5 else "white"


PANELS = (
    ("advancement_s", np.max, 1.0, "largest advancement psi(T) - T (s)",
     "viridis"),
    ("max_tracking_error_m", np.max, 1e3, "largest max tracking error (mm)",
     "magma_r"),
    ("stable", np.mean, 1.0, "stable (fraction of cases)", "RdYlGn"),
)
# A stand-up sweep's (model.robot: icub): its ``stable`` is "stood up".
STANDUP_PANELS = (
    ("time_to_stand_s", np.max, 1.0, "latest time to stand (s)", "viridis_r"),
    ("min_cop_margin_m", np.min, 1e3, "least CoP margin (mm)", "viridis"),
    ("stable", np.mean, 1.0, "stood up (fraction of cases)", "RdYlGn"),
)


def heat_maps(rows: Sequence[Mapping], axes: Mapping[str, list], out_dir: Path,
              *, title: str = "", panels=PANELS) -> list[Path]:
    """Writes ``A__B.png`` and ``.svg`` for each pair of ``axes``; returns the paths."""
    out_dir.mkdir(parents=True, exist_ok=True)
    axes = {k: list(v) for k, v in axes.items()}
    paths = []
    for a, b in itertools.combinations(axes, 2):
        per_cell = len(rows) // (len(axes[a]) * len(axes[b]))
        fig, axs = plt.subplots(1, len(panels), figsize=(
            6 + 1.2 * len(axes[a]), 1.8 + 0.35 * len(axes[b])), squeeze=False)
        for ax, (field, reduce, scale, name, cmap) in zip(axs[0], panels):
            data = _cells(rows, a, b, axes, field, reduce) * scale
            limits = dict(vmin=0.0, vmax=1.0) if field == "stable" else {}
            finite = data[np.isfinite(data)]
            if field == "max_tracking_error_m" and finite.size and finite.min() > 0:
                limits = dict(norm=LogNorm(finite.min(), finite.max()))
            image = ax.imshow(np.ma.masked_invalid(data), origin="lower",
                              aspect="auto", **limits, cmap=plt.get_cmap(
                                  cmap).with_extremes(bad="#bbbbbb"))
            fig.colorbar(image, ax=ax, shrink=0.9)
            ax.set_xticks(range(len(axes[a])), [_label(v) for v in axes[a]],
                          rotation=45 if len(axes[a]) > 6 else 0)
            ax.set_yticks(range(len(axes[b])), [_label(v) for v in axes[b]])
            ax.set_xlabel(a)
            ax.set_ylabel(b)
            ax.set_title(name, fontsize=10)
            if max(data.shape) <= ANNOTATE_MAX:
                for (i, j), v in np.ndenumerate(data):
                    text = "n/a" if not np.isfinite(v) else (
                        f"{v:.2f}" if abs(v) < 100 else f"{v:.0f}")
                    text = text.lstrip("-") if text in ("-0.00", "-0") else text
                    ax.text(j, i, text, ha="center", va="center", fontsize=6,
                            color=_ink(image, v))
        fig.suptitle(f"{title}{' - ' if title else ''}{len(rows)} cases, "
                     f"{per_cell} per cell", fontsize=11)
        fig.tight_layout()
        paths.append(out_dir / f"{_stem(a, b)}.png")
        fig.savefig(paths[-1], dpi=110)
        paths.append(out_dir / f"{_stem(a, b)}.svg")
        with plt.rc_context({"svg.hashsalt": "trajadv"}):  # the same ids every time
            fig.savefig(paths[-1], metadata={"Date": None})
        plt.close(fig)
    return paths
