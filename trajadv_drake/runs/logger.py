"""The run's logger, and ``log.npz``'s arrays: what the method computed, read back.

The logger records only state, which Drake's C++ systems output without a
Python call: the plant's ``[q; v]``, ``psi``, ``psi_dot``, ``psi_ddot``, the
held torques, the deformation's offset (``mode: deformation``), the measured
wrench and the human's held wrench. One Multiplexer stacks them into one
VectorLogSink, sampled every control period at the values that period's
updates see.

Every other column is computed after the run by the method's own systems,
each on a Context of its own with the run's parameters (copied from the
run's Context) and the inputs it saw, rebuilt from the record: the task's
position and twist (``task_space``), the reference and the undeformed path
at psi (``reference``'s ``reference_signals``), the trajectory the controller tracked
(``deformation``'s outputs at the recorded offset), ``alpha`` and the
correction (``classifier``, on the reference it reads), V (the controller's
``lyapunov``, if it has one) and the saturation flags (the controller
choice's ``torque_limit``). So
the log is what the method computed, in every mode, and the loop runs no
Python for it. ``run_log.RunLog`` is the saved artifact.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import DiagramBuilder, OutputPort
from pydrake.systems.primitives import LogVectorOutput, Multiplexer

from ..common.spatial import drake_to_paper
from ..method.core.reference import OUTPUTS as REFERENCE_SIGNALS
from ..method.trajectory_advancement import TrajectoryAdvancement

# The logging systems, which the diagram's pictures leave out.
LOGGING = ("log_multiplexer", "logger")
SIX_VECTORS = ("xdot", "xdot_d", "wrench_applied", "wrench_measured",
               "correction")


@dataclass
class RunLogger:
    """The logger and the rows of each recorded signal in its vector."""

    logger: object  # VectorLogSink
    rows: dict[str, slice]


def AddRunLogger(builder: DiagramBuilder, recorded: dict[str, OutputPort], *,
                 period: float) -> RunLogger:
    """Records ``recorded`` every ``period`` in one sink."""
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
                   wrench_measured: OutputPort, wrench_applied: OutputPort,
                   columns: dict[str, OutputPort] | None = None) -> dict[str, OutputPort]:
    """The state outputs the logger records, by log name.

    ``plant_state`` is the plant's ``[q; v]``. ``wrench_applied`` is the
    human's held wrench (``human_hold``), the one acting on the plant.
    """
    recorded = {
        "state": plant_state,
        "psi": method.psi_output,
        "psi_dot": method.psi_dot_output,
        "psi_ddot": method.psi_ddot_output,
        "tau": method.tau_output,
        "wrench_measured": wrench_measured,
        "wrench_applied": wrench_applied,
    }
    # The world's columns (``World.columns``), then what the controller's
    # choice logs (``AddedController.logged``: the deformation's offset, a
    # whole-body controller's contact wrenches).
    return recorded | (columns or {}) | method.logged_outputs


@dataclass
class LogPrefix:
    """The logs of a run that others continue (a shared trunk): its recorded
    signals (with ``t``, Drake order) and the arrays computed from them."""

    recorded: dict[str, np.ndarray]
    computed: dict[str, np.ndarray]


def _recorded(run_logger: RunLogger, root_context) -> dict[str, np.ndarray]:
    log = run_logger.logger.FindLog(root_context)
    data = log.data()
    arrays = {"t": log.sample_times().copy()}
    for name, rows in run_logger.rows.items():
        block = data[rows].T.copy()
        arrays[name] = block[:, 0] if block.shape[1] == 1 else block
    return arrays


def log_prefix(run_logger: RunLogger, root_context, *,
               method: TrajectoryAdvancement,
               prefix: LogPrefix | None = None) -> LogPrefix:
    """The LogPrefix of the run in ``root_context`` (itself continuing ``prefix``)."""
    recorded = _recorded(run_logger, root_context)
    return LogPrefix(recorded, _computed(recorded, root_context, method=method,
                                         prefix=prefix))


def collect_logs(run_logger: RunLogger, root_context, *,
                 method: TrajectoryAdvancement,
                 prefix: LogPrefix | None = None) -> dict[str, np.ndarray]:
    """The ``log.npz`` arrays: the recorded signals and those computed from them.

    The computed rows of the samples that ``prefix`` recorded alike are its own
    (the same systems on the same inputs give the same values).
    """
    arrays = _recorded(run_logger, root_context)
    arrays.update(_computed(arrays, root_context, method=method, prefix=prefix))
    limit = method.choice.torque_limit(method.added, root_context)
    arrays["tau_saturated"] = np.abs(arrays["tau"]) >= limit
    # NaN readings are sensor dropouts (sensor_dropouts), which the method
    # took as no push.
    arrays["sensor_valid"] = np.isfinite(arrays["wrench_measured"]).all(axis=1)
    nq = method.task.plant.num_positions()
    state = arrays.pop("state")
    arrays["q"], arrays["v"] = state[:, :nq], state[:, nq:]
    for name in SIX_VECTORS:  # 6 per frame for a task with several interaction frames
        a = arrays[name]
        arrays[name] = drake_to_paper(a.reshape(len(a), -1, 6)).reshape(a.shape)
    return arrays


def _shared_rows(arrays, prefix: LogPrefix | None) -> int:
    """How many first samples ``arrays`` recorded exactly as ``prefix`` did."""
    if prefix is None:
        return 0
    m = min(len(arrays["t"]), len(prefix.recorded["t"]))
    for name, known in prefix.recorded.items():
        a, b = arrays[name][:m], known[:m]
        same = ((a == b) | (np.isnan(a) & np.isnan(b))).reshape(m, -1).all(axis=1)
        m = int(np.argmin(same)) if not same.all() else m
    return m


class _Evaluator:
    """One of the method's systems on a Context of its own, with the run's
    parameters: set its inputs, evaluate an output. Each input is fixed once
    and then only its value is set."""

    def __init__(self, system, root_context):
        self.system = system
        self.context = system.CreateDefaultContext()
        self.context.get_mutable_parameters().SetFrom(
            system.GetMyContextFromRoot(root_context).get_parameters())
        self._fixed = {}

    def __call__(self, output: str, **inputs):
        for name, value in inputs.items():
            fixed = self._fixed.get(name)
            if fixed is not None and isinstance(value, np.ndarray):
                # A vector port's value is a BasicVector: set in place.
                fixed.GetMutableData().get_mutable_value().SetFromVector(value)
            elif fixed is not None:  # an abstract port's: the object itself
                fixed.GetMutableData().set_value(value)
            else:
                self._fixed[name] = self.system.GetInputPort(name).FixValue(
                    self.context, AbstractValue.Make(value)
                    if not isinstance(value, np.ndarray) else value)
        return self.system.GetOutputPort(output).Eval(self.context)


def _computed(arrays, root_context, *, method: TrajectoryAdvancement,
              prefix: LogPrefix | None = None) -> dict[str, np.ndarray]:
    """The columns the method's systems compute from the record, per sample.

    ``x_d`` and ``xdot_d`` are the trajectory the controller tracked (the
    deformed one under ``mode: deformation``), ``x_path`` the path at psi,
    undeformed; for the samples ``prefix`` shares, its values.
    """
    n = len(arrays["t"])
    task_space = _Evaluator(method.task_space, root_context)
    # The reference's leaf, whose one output stacks the reference's four.
    reference = _Evaluator(method.reference.GetSubsystemByName("reference_signals"),
                           root_context)
    stacked = np.cumsum([0] + [size for _, size in REFERENCE_SIGNALS])
    classifier = _Evaluator(method.classifier, root_context)
    # V, where the controller states one (the choice's protocol); else NaN.
    controller = (_Evaluator(method.controller, root_context)
                  if method.controller.HasOutputPort("lyapunov") else None)
    deformation = (None if method.deformation is None
                   else _Evaluator(method.deformation, root_context))
    out = {"x": np.empty((n, 3)), "x_d": np.empty((n, 3)),
           "x_path": np.empty((n, 3)), "xdot": np.empty((n, 6)),
           "xdot_d": np.empty((n, 6)), "alpha": np.empty(n),
           "correction": np.empty((n, 6)), "lyapunov": np.empty(n)}
    shared = _shared_rows(arrays, prefix)
    if shared:
        for name, values in out.items():
            values[:shared] = prefix.computed[name][:shared]
    for k in range(shared, n):
        terms = task_space("task_terms", plant_state=arrays["state"][k])
        psi = {name: arrays[name][k:k + 1] for name in ("psi", "psi_dot", "psi_ddot")}
        signals = reference("signals", **psi)
        path = {name: signals[stacked[i]:stacked[i + 1]].copy()
                for i, (name, _) in enumerate(REFERENCE_SIGNALS[:3])}
        wrench = arrays["wrench_measured"][k]
        out["alpha"][k] = classifier("alpha", task_terms=terms,
                                     wrench_measured=wrench,
                                     xdot_d=path["xdot_d"])[0]
        out["correction"][k] = classifier("correction")
        tracked = path
        if deformation is not None:
            deformation.context.get_mutable_discrete_state(
                method.deformation.offset_state).SetFromVector(arrays["deformation"][k])
            deformation("x_d", **path)
            tracked = {name: deformation(name).copy() for name in ("x_d", "xdot_d")}
        out["x"][k], out["xdot"][k] = terms.position, terms.twist
        out["x_path"][k] = path["x_d"][4:]
        out["x_d"][k], out["xdot_d"][k] = tracked["x_d"][4:], tracked["xdot_d"]
        out["lyapunov"][k] = math.nan if controller is None else controller(
            "lyapunov", task_terms=terms, x_d=tracked["x_d"],
            xdot_d=tracked["xdot_d"])[0]
    return out
