"""The run's log: what is recorded during a run, and ``log.npz`` rebuilt from it.

The logger records only state, which Drake's C++ systems output without a
Python call: the plant's ``[q; v]``, ``psi``, ``psi_dot``, ``psi_ddot``, the
held torques, the measured wrench and the human's held wrench. One
Multiplexer stacks them into one VectorLogSink, sampled every control period
at the values that period's updates see. What follows from those, or from
the scenario, is computed again after the run, sample by sample, with the
same functions the systems use: the task frame's pose and twist, the
reference, alpha, the correction, V and the saturation flags (a torque at its
limit). So the logs hold exactly what the systems saw, without a Python call
for the logger.

``log.npz`` (docs/design.md): arrays sampled every control period, first axis
time; 6-vectors in the paper's order ``[linear; angular]``.
"""

from __future__ import annotations

import copy
import json
from dataclasses import dataclass
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import DiagramBuilder, OutputPort
from pydrake.systems.primitives import LogVectorOutput, Multiplexer

from ..common.spatial import drake_to_paper
from ..method.classifier import classify
from ..method.controller import lyapunov
from ..method.path import ReferencePath
from ..method.reference import pose_vector, velocity
from ..method.trajectory_advancement import TrajectoryAdvancement
from .diagnostics import run_warnings, sensor_valid
from .scenario import Scenario, dump_scenario, goal_psi, load_scenario

# The logging systems, which the diagram's pictures leave out.
LOGGING = ("log_multiplexer", "logger")
SIX_VECTORS = ("xdot", "xdot_d", "wrench_applied", "wrench_measured",
               "correction")
PACKAGES = ("trajadv-drake", "drake", "numpy", "icub-models")


@dataclass
class RunLogger:
    """The logger and the rows of each recorded signal in its vector."""

    logger: object  # VectorLogSink
    rows: dict[str, slice]


def AddRunLogger(builder: DiagramBuilder, recorded: dict[str, OutputPort], *,
                 period: float) -> RunLogger:
    """Records ``recorded`` (state outputs) every ``period`` in one sink."""
    sizes = [port.size() for port in recorded.values()]
    stack = builder.AddNamedSystem(LOGGING[0], Multiplexer(sizes))
    for i, port in enumerate(recorded.values()):
        builder.Connect(port, stack.get_input_port(i))
    logger = LogVectorOutput(stack.get_output_port(), builder,
                             publish_period=period)
    logger.set_name(LOGGING[1])
    ends = np.cumsum(sizes)
    return RunLogger(logger, {name: slice(end - size, end) for name, size, end
                              in zip(recorded, sizes, ends)})


def recorded_ports(plant_state: OutputPort, method: TrajectoryAdvancement,
                   wrench_measured: OutputPort, wrench_applied: OutputPort
                   ) -> dict[str, OutputPort]:
    """The state outputs the logger records, by log name.

    ``plant_state`` is the plant's ``[q; v]``.
    ``wrench_applied`` is the human's held wrench (``human_hold``), the one
    acting on the plant.
    """
    return {
        "state": plant_state,
        "psi": method.psi_output,
        "psi_dot": method.psi_dot_output,
        "psi_ddot": method.psi_ddot_output,
        "tau": method.tau_output,
        "wrench_measured": wrench_measured,
        "wrench_applied": wrench_applied,
    }


def collect_logs(run_logger: RunLogger, root_context, *, plant: MultibodyPlant,
                 method: TrajectoryAdvancement, path: ReferencePath
                 ) -> dict[str, np.ndarray]:
    """The ``log.npz`` arrays: the recorded signals and those computed from them."""
    log = run_logger.logger.FindLog(root_context)
    data = log.data()
    arrays = {"t": log.sample_times().copy()}
    for name, rows in run_logger.rows.items():
        block = data[rows].T.copy()
        arrays[name] = block[:, 0] if block.shape[1] == 1 else block
    arrays.update(_computed(arrays, plant=plant, method=method, path=path))
    arrays["tau_saturated"] = (np.abs(arrays["tau"])
                               >= method.config.gains.torque_limit)
    # NaN readings are sensor dropouts (sensor_dropouts), which the method
    # took as no push.
    arrays["sensor_valid"] = np.isfinite(arrays["wrench_measured"]).all(axis=1)
    nq = plant.num_positions()
    state = arrays.pop("state")
    arrays["q"], arrays["v"] = state[:, :nq], state[:, nq:]
    for name in SIX_VECTORS:
        arrays[name] = drake_to_paper(arrays[name])
    return arrays


def _computed(arrays, *, plant, method, path) -> dict[str, np.ndarray]:
    """x, x_d, xdot, xdot_d, alpha, correction and V at each sample.

    The same calls as ``task_space``, ``reference``, ``classifier`` and
    ``controller`` make on the same recorded inputs.
    """
    n = len(arrays["t"])
    calculator = method.task_space.calculator
    config = method.config
    plant_context = plant.CreateDefaultContext()
    out = {"x": np.empty((n, 3)), "x_d": np.empty((n, 3)),
           "xdot": np.empty((n, 6)), "xdot_d": np.empty((n, 6)),
           "alpha": np.empty(n), "correction": np.empty((n, 6)),
           "lyapunov": np.empty(n)}
    for k in range(n):
        plant.SetPositionsAndVelocities(plant_context, arrays["state"][k])
        terms = calculator.calc(plant_context)
        point = path.evaluate(arrays["psi"][k])
        x_d, xdot_d = pose_vector(point), velocity(point, arrays["psi_dot"][k])
        alpha, correction = classify(terms.Omega @ arrays["wrench_measured"][k],
                                     xdot_d, config.alpha_min)
        out["x"][k], out["x_d"][k] = terms.position, x_d[4:]
        out["xdot"][k], out["xdot_d"][k] = terms.twist, xdot_d
        out["alpha"][k], out["correction"][k] = alpha, correction
        out["lyapunov"][k] = lyapunov(terms, config.gains, x_d, xdot_d)
    return out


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

        Computed once (the YAML dump of the scenario alone takes ~15 ms).
        """
        if "_summary" not in self.__dict__:
            self.__dict__["_summary"] = self._summary()
        return copy.deepcopy(self.__dict__["_summary"])

    def _summary(self) -> dict:
        t, psi = self["t"], self["psi"]
        return {
            "advancement_s": float(psi[-1] - t[-1]),
            "max_psi_dot": float(self["psi_dot"].max()),
            "min_psi_dot": float(self["psi_dot"].min()),
            "max_tracking_error_m": float(self.tracking_error().max()),
            "max_abs_tau": float(np.abs(self["tau"]).max()),
            "saturated_steps": int(self["tau_saturated"].any(axis=1).sum()),
            "dropout_steps": int((~sensor_valid(self)).sum()),
            "time_to_goal_s": self.time_to_goal(),
            "sensor_kind": self.scenario.sensor.kind,
            "warnings": run_warnings(self),
            "max_lyapunov": float(self["lyapunov"].max()),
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
        (folder / "scenario.yaml").write_text(self.summary()["scenario"])


def _versions() -> dict[str, str]:
    found = {}
    for name in PACKAGES:
        try:
            found[name] = version(name)
        except PackageNotFoundError:
            found[name] = "not installed"
    return found
