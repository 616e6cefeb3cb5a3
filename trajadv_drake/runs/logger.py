"""The run's logger, and ``log.npz``'s arrays: what the method computed, read back.

The logger records, every control period, the values the method's systems
computed at that period's step: the plant's ``[q; v]``, ``psi``,
``psi_dot``, ``psi_ddot``, the held torques, the classifier's ``alpha``
and ``correction``, the reference the controller tracked (``x_d``,
``xdot_d``, the deformed one under ``mode: deformation``), the measured
wrench and the human's held wrench. One Multiplexer stacks them into one
VectorLogSink. Those are the outputs the method's own updates read at the
same step, so recording them costs no computation of its own (Drake caches
them) and the log is what the method computed, in every mode.

What no update reads is computed after the run by the method's own systems
on a Context of their own, with the recorded inputs and the run's
parameters: the task's position and twist (``task_space``), the undeformed
path at psi (``reference``), V (the controller's ``lyapunov`` port) and the
saturation flags (the controller's torque limit in the run's Context).
``run_log.RunLog`` is the saved artifact.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import DiagramBuilder, OutputPort
from pydrake.systems.primitives import LogVectorOutput, Multiplexer

from ..common.spatial import drake_to_paper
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
                   wrench_measured: OutputPort, wrench_applied: OutputPort
                   ) -> dict[str, OutputPort]:
    """The ports the logger records, by log name.

    ``plant_state`` is the plant's ``[q; v]``. ``wrench_applied`` is the
    human's held wrench (``human_hold``), the one acting on the plant.
    """
    recorded = {
        "state": plant_state,
        "psi": method.psi_output,
        "psi_dot": method.psi_dot_output,
        "psi_ddot": method.psi_ddot_output,
        "tau": method.tau_output,
        "alpha": method.diagram.GetOutputPort("alpha"),
        "correction": method.correction_output,
        "x_d": method.x_d_output,
        "xdot_d": method.xdot_d_output,
        "wrench_measured": wrench_measured,
        "wrench_applied": wrench_applied,
    }
    if method.deformation is not None:  # [d; ddot; dddot], its state
        recorded["deformation"] = method.diagram.GetOutputPort("deformation")
    return recorded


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
    controller = method.controller
    limit = controller.torque_limit(controller.GetMyContextFromRoot(root_context))
    arrays["tau_saturated"] = np.abs(arrays["tau"]) >= limit
    # NaN readings are sensor dropouts (sensor_dropouts), which the method
    # took as no push.
    arrays["sensor_valid"] = np.isfinite(arrays["wrench_measured"]).all(axis=1)
    nq = method.task.plant.num_positions()
    state = arrays.pop("state")
    arrays["q"], arrays["v"] = state[:, :nq], state[:, nq:]
    arrays["x_d"] = arrays["x_d"][:, 4:]
    for name in SIX_VECTORS:
        arrays[name] = drake_to_paper(arrays[name])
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
    parameters: set its inputs, evaluate an output."""

    def __init__(self, system, root_context):
        self.system = system
        self.context = system.CreateDefaultContext()
        self.context.get_mutable_parameters().SetFrom(
            system.GetMyContextFromRoot(root_context).get_parameters())

    def __call__(self, output: str, **inputs):
        for name, value in inputs.items():
            self.system.GetInputPort(name).FixValue(self.context, value)
        return self.system.GetOutputPort(output).Eval(self.context)


def _computed(arrays, root_context, *, method: TrajectoryAdvancement,
              prefix: LogPrefix | None = None) -> dict[str, np.ndarray]:
    """x, xdot, x_path and V at each sample, by the method's own systems.

    ``x_path`` is the path at psi, undeformed (the ``reference`` block's);
    for the samples ``prefix`` shares, its values.
    """
    n = len(arrays["t"])
    task_space = _Evaluator(method.task_space, root_context)
    reference = _Evaluator(method.reference, root_context)
    controller = _Evaluator(method.controller, root_context)
    out = {"x": np.empty((n, 3)), "x_path": np.empty((n, 3)),
           "xdot": np.empty((n, 6)), "lyapunov": np.empty(n)}
    shared = _shared_rows(arrays, prefix)
    if shared:
        for name, values in out.items():
            values[:shared] = prefix.computed[name][:shared]
    for k in range(shared, n):
        terms = task_space("task_terms", plant_state=arrays["state"][k])
        out["x"][k], out["xdot"][k] = terms.position, terms.twist
        out["x_path"][k] = reference(
            "x_d", psi=[arrays["psi"][k]], psi_dot=[arrays["psi_dot"][k]],
            psi_ddot=[arrays["psi_ddot"][k]])[4:]
        out["lyapunov"][k] = controller(
            "lyapunov", task_terms=AbstractValue.Make(terms),
            x_d=arrays["x_d"][k], xdot_d=arrays["xdot_d"][k])[0]
    return out
