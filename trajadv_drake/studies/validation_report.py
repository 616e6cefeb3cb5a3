"""``trajadv validate``'s tables (Markdown), from ``validation.json``'s rows.

``comparison_table``: per condition, real against simulated (the log's pull
replayed, psi = t), the means over the trials whose simulation stood.
``pull_table``: per helped trial, the recorded pull with psi on, without
psi (as the real robot ran) and nobody: when it stands, psi's lead, the leg
torques' RMS. ``write_report`` writes both to ``validation.md``.
"""

from __future__ import annotations

from pathlib import Path


def _f(value, digits: int = 2, scale: float = 1.0) -> str:
    return "-" if value is None else f"{scale * value:.{digits}f}"


def _ratio(real, sim) -> str:
    return "-" if real in (None, 0) or sim is None else f"{sim / real:.2f}"


def comparison_table(result: dict) -> str:
    """The conditions' means, real, simulated and their ratio."""
    lines = ["| condition | trials | fell | rise time (s) | peak knee (N m) "
             "| mean torque norm (N m) | CoM RMS (mm) |",
             "|---|---|---|---|---|---|---|"]
    for name, row in result["conditions"].items():
        cells = [f"{_f(row[k]['real'])} / {_f(row[k]['sim'])} "
                 f"({_ratio(row[k]['real'], row[k]['sim'])})"
                 for k in ("rise_time_s", "peak_knee_nm", "mean_torque_norm_nm")]
        lines.append(f"| {name} | {row['trials']} | {row['fell']} | " + " | ".join(cells)
                     + f" | {_f(row['com_rms_m'], 1, 1000.0)} |")
    return "\n".join(lines)


def pull_table(result: dict) -> str:
    """Each helped trial's pull with psi on, psi = t and nobody."""
    lines = ["| trial | stands at (s): psi on / psi = t / nobody | psi's lead (s) "
             "| leg torque RMS (N m): psi on / psi = t / nobody |",
             "|---|---|---|---|"]
    for t in result["trials"]:
        if not t["helped"]:
            continue
        runs = [t[r] for r in ("advanced", "replay", "nobody")]
        legs = [r["compare"]["leg_torque_rms_nm"]["sim"] for r in runs]
        lines.append(f"| {t['name']} | " + " / ".join(_f(r["time_to_stand_s"]) for r in runs)
                     + f" | {_f(runs[0]['advancement_s'])} | "
                     + " / ".join(_f(v) for v in legs) + " |")
    return "\n".join(lines)


def write_report(result: dict, folder: Path) -> Path:
    """``validation.md``: both tables."""
    path = Path(folder) / "validation.md"
    text = ("# The authors' iCub and the simulation from its logs\n\n"
            "Real / simulated (ratio), means over the trials whose simulation stood.\n\n"
            + comparison_table(result) + "\n")
    if any(t["helped"] for t in result["trials"]):
        text += "\n## The recorded pulls, with psi on\n\n" + pull_table(result) + "\n"
    path.write_text(text)
    return path
