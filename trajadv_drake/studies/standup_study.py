"""The stand-up with and without help: ``trajadv standup --out D``.

Six conditions (``CONDITIONS``: no helper; a pull along the motion, against
it and across it at the hands; a spring person who wants it 1.25 times as
fast; a zero pull read through a noisy sensor), each under the advancement
controller (``psi_dot_upper`` 2.5, the authors') and the ``time`` baseline
(psi = t), on ``scenarios/standup.yaml``'s plan. Writes ``standup.csv`` (a
row per run), ``standup.md`` (the same as a table) and the figures
(``standup_study_figures``: one PNG per condition, ``standup_summary.png``).

Each row states its claim and whether the run bears it out (``claim``,
``holds``; ``check_claims``), as ``reproduce``'s table does: a helper whose
pull lies along the motion (``ALONG``) makes psi advance and the robot
stand sooner, with less leg torque, than the same helper under ``time``
and than nobody; every other run keeps psi = t and stands.
"""

from __future__ import annotations

import csv
import re
from pathlib import Path

import numpy as np

from ..robots import icub_whole_body as wb
from ..robots.icub_standup import DEFAULT_SCENARIO
from ..runs.closed_loop import simulate
from ..runs.scenario import load_scenario
from .standup_study_figures import write_study_figures

# Each condition's scenario keys (YAML, added to the default stand-up's):
# the helper acts from the lean (standup.start, 1 s) for 6 s.
CONDITIONS = {
    "normal": "",
    "help": "wrenches: [{start: 1.0, duration: 6.0, wrench: [20, 0, 20, 0, 0, 0]}]\n",
    "oppose": "wrenches: [{start: 1.0, duration: 6.0, wrench: [-20, 0, -20, 0, 0, 0]}]\n",
    "across": "wrenches: [{start: 1.0, duration: 6.0, wrench: [0, 30, 0, 0, 0, 0]}]\n",
    # A grip of 200 N/m, under which both controllers stand, so their effort
    # compares (the leg's 500 N/m at 1.5 times the pace pulls the `time`
    # baseline over: docs/standup.md).
    "spring_faster": ("human: {model: spring, stiffness: 200, speed: 1.25, "
                      "start: 1.0, duration: 6.0}\n"),
    "noise": ("wrenches: [{start: 1.0, duration: 6.0, wrench: [0, 0, 0, 0, 0, 0]}]\n"
              "sensor: {noise_std: [1, 1, 1, 0.2, 0.2, 0.2]}\n"),
}
CONTROLLERS = {"advancement": "psi_dot_upper: 2.5\n",
               "time": "psi_dot_upper: 2.5\ncontroller: {mode: time}\n"}
# The leg joints' columns of ``tau`` (the actuator order is ``wb.ACTUATED``).
LEGS = [i for i, name in enumerate(wb.ACTUATED) if name[2:] in wb.LEG]
COLUMNS = ("condition", "controller", "stood_up", "time_to_stand_s", "advancement_s",
           "seat_off_s", "leg_torque_rms_nm", "leg_torque_peak_nm", "human_work_j",
           "min_cop_margin_m", "max_foot_slip_m", "claim", "holds")
ALONG = ("help", "spring_faster")  # the helpers whose pull lies along the motion
AHEAD = 0.05  # s: psi this far ahead of t at the end has advanced
STILL = 1e-3  # s: psi within this of t has not advanced


def study_row(condition: str, controller: str, base: str = DEFAULT_SCENARIO,
              runs: dict | None = None) -> dict:
    """One run's row: ``condition`` under ``controller`` on the scenario ``base``
    (YAML without a controller or a helper; its ``psi_dot_upper`` line, if
    any, gives way to the controller's); its log arrays into
    ``runs[(condition, controller)]`` if given."""
    base = re.sub(r"(?m)^psi_dot_upper:.*\n", "", base)
    scenario = load_scenario(data=base + CONTROLLERS[controller] + CONDITIONS[condition])
    log = simulate(scenario)
    s = log.summary()
    row = {"condition": condition, "controller": controller} | {
        k: s[k] for k in COLUMNS[2:-2] if k in s}
    row["leg_torque_peak_nm"] = float(np.abs(log["tau"][:, LEGS]).max())
    if runs is not None:
        runs[(condition, controller)] = log.arrays
    return row


def check_claims(rows: list[dict]) -> list[dict]:
    """``rows`` with each one's ``claim`` and ``holds`` ("pass"/"fail") set.

    Along the motion under advancement: psi ahead by more than ``AHEAD`` and
    the robot standing sooner, with a lower leg-torque RMS, than the same
    condition under ``time`` and than ``normal`` under advancement (where
    those rows are there; a row that did not stand is beaten by standing).
    Every other row: psi within ``STILL`` of t, and it stands.
    """
    by = {(r["condition"], r["controller"]): r for r in rows}

    def sooner(row, other) -> bool:  # standing where the other fell counts too
        return other is None or not other["stood_up"] or (
            row["time_to_stand_s"] < other["time_to_stand_s"]
            and row["leg_torque_rms_nm"] < other["leg_torque_rms_nm"])

    for row in rows:
        if row["condition"] in ALONG and row["controller"] == "advancement":
            row["claim"] = "along: psi advances, stands sooner with less leg torque"
            holds = (row["stood_up"] and row["advancement_s"] > AHEAD
                     and sooner(row, by.get((row["condition"], "time")))
                     and sooner(row, by.get(("normal", "advancement"))))
        else:
            row["claim"] = "psi = t, stands"
            holds = row["stood_up"] and abs(row["advancement_s"]) < STILL
        row["holds"] = "pass" if holds else "fail"
    return rows


def _cell(value) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.3f}"
    return str(value)


def write_study(rows: list[dict], out: Path) -> None:
    """``standup.csv`` and ``standup.md`` of ``rows`` in ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "standup.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    lines += ["| " + " | ".join(_cell(r.get(c)) for c in COLUMNS) + " |" for r in rows]
    (out / "standup.md").write_text("\n".join(lines) + "\n")


def standup_study(out: Path, conditions=tuple(CONDITIONS),
                  base: str = DEFAULT_SCENARIO) -> list[dict]:
    """Runs every condition under both controllers; writes the tables and the
    figures and returns the rows."""
    runs: dict = {}
    rows = check_claims([study_row(c, k, base, runs) for c in conditions
                         for k in CONTROLLERS])
    write_study(rows, Path(out))
    write_study_figures(runs, rows, Path(out))
    return rows
