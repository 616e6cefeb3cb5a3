"""``simulate(scenario) -> RunLog``: the single entry point that runs a closed loop.

Tests, the CLI and the reproduction all call it. A ``RunLog`` holds the
``log.npz`` arrays of DESIGN.md, sampled once per control period, 6-vectors in
the paper's ``[linear; angular]`` order, and computes ``summary.json``.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import numpy as np
from pydrake.common import RandomGenerator
from pydrake.systems.analysis import Simulator

from .conventions import drake_to_paper
from .diagram import ClosedLoop, build_closed_loop
from .path import ReferencePath
from .scenario import Scenario, dump_scenario, load_scenario

SIX_VECTORS = ("xdot", "xdot_d", "wrench_applied", "wrench_measured",
               "correction")
PACKAGES = ("trajadv-drake", "drake", "numpy", "icub-models")


@dataclass
class RunLog:
    """The arrays of one run (first axis time) and the scenario that made them."""

    scenario: Scenario
    arrays: dict[str, np.ndarray]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.arrays[name]

    def tracking_error(self) -> np.ndarray:
        """``||x - x_d||`` per sample, m."""
        return np.linalg.norm(self["x"] - self["x_d"], axis=1)

    def summary(self) -> dict:
        """The ``summary.json`` contents of DESIGN.md, plus saturation counts."""
        t, psi = self["t"], self["psi"]
        return {
            "advancement_s": float(psi[-1] - t[-1]),
            "max_psi_dot": float(self["psi_dot"].max()),
            "min_psi_dot": float(self["psi_dot"].min()),
            "max_tracking_error_m": float(self.tracking_error().max()),
            "max_abs_tau": float(np.abs(self["tau"]).max()),
            "saturated_steps": int(self["tau_saturated"].any(axis=1).sum()),
            "scenario": dump_scenario(self.scenario),
            "versions": _versions(),
        }

    @classmethod
    def load(cls, folder: str | Path) -> "RunLog":
        """Reads a run written by ``write``."""
        folder = Path(folder)
        with np.load(folder / "log.npz") as data:
            arrays = {name: data[name] for name in data.files}
        return cls(load_scenario(folder / "scenario.yaml"), arrays)

    def write(self, folder: Path) -> None:
        """Writes ``log.npz``, ``summary.json`` and ``scenario.yaml`` into ``folder``."""
        np.savez_compressed(folder / "log.npz", **self.arrays)
        (folder / "summary.json").write_text(
            json.dumps(self.summary(), indent=2) + "\n")
        (folder / "scenario.yaml").write_text(dump_scenario(self.scenario))


def _versions() -> dict[str, str]:
    found = {}
    for name in PACKAGES:
        try:
            found[name] = version(name)
        except PackageNotFoundError:
            found[name] = "not installed"
    return found


def simulate(scenario: Scenario, *, path: ReferencePath | None = None,
             meshcat=None) -> RunLog:
    """Runs ``scenario`` for its duration and returns its logs."""
    loop = build_closed_loop(scenario, path=path, meshcat=meshcat)
    simulator = Simulator(loop.diagram)
    context = simulator.get_mutable_context()
    loop.diagram.SetRandomContext(context, RandomGenerator(scenario.seed))
    loop.plant.SetPositionsAndVelocities(
        loop.plant.GetMyMutableContextFromRoot(context), loop.initial_state)
    simulator.Initialize()
    simulator.AdvanceTo(scenario.duration)
    arrays = collect_logs(loop, context)
    _require_finite(arrays)
    return RunLog(scenario, arrays)


class DivergedError(ValueError):
    """The closed loop blew up (e.g. gains too high for the control period)."""


def _require_finite(arrays: dict[str, np.ndarray]) -> None:
    bad = {name: np.flatnonzero(~np.isfinite(a).reshape(len(a), -1).all(axis=1))
           for name, a in arrays.items()}
    bad = {name: rows[0] for name, rows in bad.items() if rows.size}
    if bad:
        name = min(bad, key=bad.get)
        raise DivergedError(
            f"the closed loop diverged: {name} is not finite from t = "
            f"{arrays['t'][bad[name]]:.3f} s; check the gains and control_period")


def collect_logs(loop: ClosedLoop, root_context) -> dict[str, np.ndarray]:
    """The logger's data as named arrays, time first, in the paper's order."""
    log = loop.logger.FindLog(root_context)
    data = log.data()
    arrays = {"t": log.sample_times().copy()}
    for name, rows in loop.log_rows.items():
        block = data[rows].T.copy()
        arrays[name] = block[:, 0] if block.shape[1] == 1 else block
    nq = loop.plant.num_positions()
    state = arrays.pop("state")
    arrays["q"], arrays["v"] = state[:, :nq], state[:, nq:]
    arrays["x_d"] = arrays["x_d"][:, 4:]
    for name in SIX_VECTORS:
        arrays[name] = drake_to_paper(arrays[name])
    return arrays
