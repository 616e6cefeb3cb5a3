"""A run's log, the saved artifact: its arrays, its scenario, ``summary.json``.

The arrays come from the run's logger (``logger.collect_logs``).

``log.npz`` (docs/design.md): arrays sampled every control period, first axis
time; 6-vectors in the paper's order ``[linear; angular]``.
"""

from __future__ import annotations

import copy
import json
from dataclasses import dataclass, field
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import numpy as np

from .diagnostics import run_warnings, sensor_valid
from .scenario import Scenario, dump_scenario, goal_psi, load_scenario

PACKAGES = ("trajadv-drake", "drake", "numpy", "icub-models")


@dataclass
class RunLog:
    """The arrays of one run (first axis time), the scenario that made them,
    and the summary fields its robot's world adds (``World.columns``)."""

    scenario: Scenario
    arrays: dict[str, np.ndarray]
    fields: dict = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.arrays[name]

    def tracking_error(self) -> np.ndarray:
        """``||x - x_d||`` per sample, m."""
        return np.linalg.norm(self["x"] - self["x_d"], axis=1)

    def time_to_goal(self) -> float | None:
        """The first time the reference is at its last via point, s.

        None for a path with no goal (the sinusoid) or one not reached.
        """
        goal = goal_psi(self.scenario.reference)
        if goal is None:
            return None
        # psi is a sum of control periods: allow for its round-off.
        reached = np.flatnonzero(self["psi"] >= goal - 1e-9)
        return float(self["t"][reached[0]]) if reached.size else None

    def summary(self) -> dict:
        """The ``summary.json`` contents of docs/design.md (a new dict each call).

        Computed once and kept: it dumps the scenario to YAML.
        """
        if "_summary" not in self.__dict__:
            self.__dict__["_summary"] = self._summary()
        return copy.deepcopy(self.__dict__["_summary"])

    def _summary(self) -> dict:
        t, psi = self["t"], self["psi"]
        lyapunov = self["lyapunov"]
        return {
            "advancement_s": float(psi[-1] - t[-1]),
            "max_psi_dot": float(self["psi_dot"].max()),
            "min_psi_dot": float(self["psi_dot"].min()),
            "max_tracking_error_m": float(self.tracking_error().max()),
            "max_abs_tau": float(np.abs(self["tau"]).max()),
            "saturated_steps": int(self["tau_saturated"].any(axis=1).sum()),
            "dropout_steps": int((~sensor_valid(self)).sum()),
            "time_to_goal_s": self.time_to_goal(),
            **self.fields,
            "sensor_kind": self.scenario.sensor.kind,
            "warnings": run_warnings(self),
            # None where the controller has no Lyapunov function of its own.
            "max_lyapunov": (float(lyapunov.max()) if np.isfinite(lyapunov).all()
                             else None),
            "scenario": dump_scenario(self.scenario),
            "versions": package_versions(),
        }

    @classmethod
    def load(cls, folder: str | Path) -> RunLog:
        """Reads a run written by ``write``."""
        folder = Path(folder)
        with np.load(folder / "log.npz") as data:
            arrays = {name: data[name] for name in data.files}
        log = cls(load_scenario(folder / "scenario.yaml"), arrays)
        # The world's fields are the run's: read back as written.
        written = json.loads((folder / "summary.json").read_text())
        log.fields = {k: v for k, v in written.items() if k not in log._summary()}
        return log

    def write(self, folder: Path) -> None:
        """Writes ``log.npz``, ``summary.json`` and ``scenario.yaml`` into ``folder``."""
        np.savez_compressed(folder / "log.npz", **self.arrays)
        (folder / "summary.json").write_text(
            json.dumps(self.summary(), indent=2) + "\n")
        (folder / "scenario.yaml").write_text(self.summary()["scenario"])


def package_versions() -> dict[str, str]:
    """The versions of the packages a run depends on (``PACKAGES``), by name."""
    found = {}
    for name in PACKAGES:
        try:
            found[name] = version(name)
        except PackageNotFoundError:
            found[name] = "not installed"
    return found
