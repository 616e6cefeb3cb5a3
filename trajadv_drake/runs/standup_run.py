"""A scenario's stand-up (``model.robot: icub``): run, and its artifacts.

``run_standup(scenario)`` builds ``runs.standup`` from the scenario's
``standup`` section, ``control_period`` and ``plant_time_step``, simulates it
for ``duration`` and returns a ``StandupRun``, whose ``write(folder)`` gives:

``log.npz``
    ``time`` (N), ``psi`` (N), ``com`` and ``com_d`` (N x 3, world, m: the
    CoM and the method's reference), ``foot_force`` (N x 2 x 3, N: the
    measured contact force on the left and right foot, world),
    ``seat_force`` (N x 3, N: the measured contact force on both thighs, the
    seat's load, world),
    ``foot_cop`` (N x 2 x 2, m: each foot's centre of pressure in its sole
    frame, NaN without contact), ``contact_wrenches`` (N x 24: the
    controller's wrenches ``[tau; f]`` at ``l_sole``, ``r_sole``, ``l_thigh``,
    ``r_thigh`` contact frames, world), ``tau`` (N x 23, N m, actuator order),
    ``q`` (N x nq, the plant's positions: the base's quaternion and
    translation, then the joints in the plant's order);
    with a helper, ``hands_applied`` and ``hands_measured`` (N x 12: ``[torque;
    force]`` at each hand, left then right, world, Drake order; NaN: no
    reading) and ``human_power`` (N, W);
``summary.json``
    ``runs.standup_log.summarize``'s verdict (``stood_up``, ``fell``,
    ``time_to_stand_s``, ``seat_off_s``, ``min_cop_margin_m``,
    ``max_foot_slip_m``, ``leg_torque_rms_nm``, ...), and the scenario;
``scenario.yaml``
    the scenario as run.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..common.spatial import paper_to_drake
from ..robots.icub_standup import Phases
from . import standup, standup_log
from .run_log import package_versions
from .scenario import Scenario, dump_scenario, method_config
from .standup_help import Help
from .station import pushes, spring_plan

# scenarios/standup.yaml's settings: the default stand-up (a test keeps them equal).
DEFAULT_SCENARIO = """\
duration: 10.0
psi_dot_upper: 2.5
control_period: 0.01
model: {robot: icub}
standup: {seat_height: 0.20, start: 1.0, rise_time: 6.5, reflected_inertia: 0.0}
"""


@dataclass
class StandupRun:
    """One stand-up's scenario, samples and verdict."""

    scenario: Scenario
    log: standup_log.StandupLog
    summary: dict

    def arrays(self) -> dict[str, np.ndarray]:
        a = self.log.arrays()
        return {"time": a["time"], "psi": a["psi"], "com": a["com"],
                "com_d": a["com_d"], "foot_force": a["foot_force"],
                "seat_force": a["seat_force"],
                "foot_cop": a["cop_local"], "contact_wrenches": a["contact_wrenches"],
                "tau": a["tau"], "q": a["q"], "psi_dot": a["psi_dot"]} | {
                    k: a[k] for k in ("hands_applied", "hands_measured", "human_power")
                    if len(a[k])}

    def write(self, folder: Path) -> None:
        folder = Path(folder)
        np.savez_compressed(folder / "log.npz", **self.arrays())
        text = dump_scenario(self.scenario)
        (folder / "summary.json").write_text(
            json.dumps(self.summary | {"scenario": text}, indent=2) + "\n")
        (folder / "scenario.yaml").write_text(text)


def help_of(scenario: Scenario, *, scripted: bool = False) -> Help | None:
    """The scenario's helper at the hands (``wrenches`` or ``human.model:
    spring``) and the hands' reading (``sensor``), or None without one;
    with ``scripted``, a scenario without one has a scripted helper with no
    pushes yet (the live page's pulls are added to its pushes)."""
    sensor = scenario.sensor
    spring = scenario.human.model == "spring"
    if not (scenario.wrenches or spring or scripted):
        return None
    return Help(pushes=[] if spring else pushes(scenario.wrenches),
                spring=spring_plan(scenario.human) if spring else None,
                ideal=sensor.kind == "ideal", noise_std=paper_to_drake(sensor.noise_std),
                bias=paper_to_drake(sensor.bias), cutoff=sensor.cutoff,
                dropouts=list(sensor.dropouts))


def build(scenario: Scenario, meshcat=None, *, scripted_help: bool = False
          ) -> standup.Standup:
    """The scenario's stand-up (drawn on ``meshcat`` if given), its helper
    ``help_of(scenario, scripted=scripted_help)``."""
    s = scenario.standup
    return standup.build_standup(
        s.seat_height, phases=Phases.of(s.start, s.rise_time),
        control_period=scenario.control_period,
        reflected_inertia=s.reflected_inertia, time_step=scenario.plant_time_step,
        config=method_config(scenario),
        help=help_of(scenario, scripted=scripted_help),
        advances=scenario.controller.mode != "time", meshcat=meshcat)


def every_run_fields(log: standup_log.StandupLog) -> dict:
    """The ``summary.json`` fields every run has (``run_log.RunLog``'s), of a
    stand-up: psi's lead, the CoM's tracking error, the torques, the versions."""
    a = log.arrays()
    t, psi = a["time"], a["psi"]
    error = np.linalg.norm(a["com"] - a["com_d"], axis=1)
    return {
        "advancement_s": float(psi[-1] - t[-1]),
        "max_psi_dot": float(a["psi_dot"].max()),
        "min_psi_dot": float(a["psi_dot"].min()),
        "max_tracking_error_m": float(error.max()),
        "max_abs_tau": float(np.abs(a["tau"]).max()),
        "warnings": [],
        "versions": package_versions(),
    }


def run_standup(scenario: Scenario) -> StandupRun:
    """Simulates ``scenario`` (``model.robot: icub``); the run."""
    built = build(scenario)
    log = standup_log.simulate(built, scenario.duration, seed=scenario.seed)
    return finished(scenario, built, log)


def finished(scenario: Scenario, built: standup.Standup,
             log: standup_log.StandupLog) -> StandupRun:
    """The run of ``scenario`` on ``built`` that ``log`` recorded, with its summary."""
    return StandupRun(scenario, log, every_run_fields(log) | standup_log.summarize(built, log))
