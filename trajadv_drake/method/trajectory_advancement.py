"""``AddTrajectoryAdvancement``: the paper's method, added to any diagram.

For a finalized MultibodyPlant with a welded base and a task frame, it adds
the method's named systems to a ``DiagramBuilder`` and wires them as the
paper's closed loop (``docs/design.md``):

    plant.state -> task_space -> (task_terms, twist)
    advancement (psi, psi_dot) -> psi_ddot_delay -> reference (x_d, xdot_d, xddot_d)
    task_terms, wrench_measured, xdot_d -> classifier -> correction
    task_terms, reference, correction, wrench_measured -> controller -> tau_hold
        -> plant.actuation

Every block updates at ``config.control_period``; the plant may step faster.
``advancement`` integrates psi once per period; ``tau_hold`` (Drake's
ZeroOrderHold) samples the controller once per period and holds its torque
over the plant's steps in between; the other blocks are functions of their
inputs, computed (and cached by Drake) when those samples ask for them.
The caller connects a measured wrench to ``wrench_measured_input``.

``config.law`` picks the advancement law (``laws``); ``config.gains.mode``
the controller: the paper's (``advancement``), or a baseline on the
time-parametrized reference, where ``advancement`` runs with
``psi_dot_upper = 1`` (so ``psi = t``): ``time``, the same feedback
linearization without the correction, and ``impedance``
(``impedance.ImpedanceController`` in the ``controller`` block's place, same
ports). The diagram is the same in every case.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import Frame
from pydrake.systems.framework import Context, DiagramBuilder, InputPort, OutputPort
from pydrake.systems.primitives import DiscreteDerivative, LinearSystem, PassThrough, ZeroOrderHold

from ..common.errors import InputError
from .advancement import Advancement
from .classifier import Classifier
from .config import Config, check_settings
from .controller import Controller
from .impedance import ImpedanceController
from .path import ReferencePath
from .reference import Reference
from .task_space import TaskSpace


@dataclass
class TrajectoryAdvancement:
    """What ``AddTrajectoryAdvancement`` added: its ports and systems by name.

    ``wrench_measured_input``: the measured wrench at the task frame's origin,
    world orientation, Drake order ``[torque; force]`` (6).
    ``psi_output``, ``psi_dot_output``: the path parameter and its rate (1).
    ``psi_ddot_output``: the delayed (and optionally filtered) psi_ddot (1).
    ``tau_output``: the held torque that drives the plant (nu).
    """

    task_space: TaskSpace
    advancement: Advancement
    psi_ddot_delay: DiscreteDerivative
    reference: Reference
    classifier: Classifier
    controller: Controller | ImpedanceController
    tau_hold: ZeroOrderHold
    wrench_measured_input: InputPort
    psi_output: OutputPort
    psi_dot_output: OutputPort
    psi_ddot_output: OutputPort
    tau_output: OutputPort
    config: Config

    def latch_initial_torque(self, root_context: Context) -> None:
        """Sets the held torque to the controller's at ``root_context``.

        Call it once the plant's initial state is set, so that the plant's
        first step already runs on the controller's torque (a ZeroOrderHold
        holds zero until its first sample, which takes effect after the
        first step).
        """
        tau = self.controller.GetOutputPort("tau").Eval(
            self.controller.GetMyContextFromRoot(root_context))
        self.tau_hold.GetMyMutableContextFromRoot(
            root_context).SetDiscreteState(tau)


def AddTrajectoryAdvancement(builder: DiagramBuilder, *, plant: MultibodyPlant,
                             frame: Frame, path: ReferencePath,
                             config: Config | None = None
                             ) -> TrajectoryAdvancement:
    """Adds the method for ``plant``'s ``frame`` tracking ``path`` to ``builder``.

    ``plant`` must be finalized and in ``builder``, with a welded base and
    one actuator per joint velocity or more joints than the task's rows.
    Its state output feeds ``task_space``; ``controller.tau``, held by
    ``tau_hold``, drives its actuation input (see ``latch_initial_torque``).
    The path should start at the frame's initial pose (the controller's
    position integral is the pose error, see ``controller``).
    """
    config = config or Config()
    if not plant.is_finalized():
        raise InputError("AddTrajectoryAdvancement: the plant must be finalized")
    check_settings(config, num_positions=plant.num_positions(),
                   plant_time_step=plant.time_step())
    period = config.control_period
    posture = (plant.GetDefaultPositions() if config.posture is None
               else np.asarray(config.posture, dtype=float))

    add = builder.AddNamedSystem
    task_space = add("task_space", TaskSpace(plant, frame))
    advancement = add("advancement", Advancement(
        period=period,
        psi_dot_upper=config.psi_dot_bound(config.gains.mode),
        regularization=config.regularization,
        gate=config.advance_only_when_assistive, law=config.law,
        authors_regularization=config.authors_regularization,
        time_constant=config.psi_ddot_time_constant))
    # The Remark's one-step-delayed difference of psi_dot. The default
    # suppress_initial_transient holds it at 0 for the first two steps, as a
    # history of psi_dot = 1 (the initial state) would.
    delay = add("psi_ddot_delay", DiscreteDerivative(1, period))
    reference = add("reference", Reference(
        path, psi_ddot_feedforward=config.law != "psi_ddot"))
    classifier = add("classifier", Classifier(alpha_min=config.alpha_min))
    kind = ImpedanceController if config.gains.mode == "impedance" else Controller
    controller = add("controller", kind(
        config.gains, actuation=plant.MakeActuationMatrix(), posture=posture))
    tau_hold = add("tau_hold", ZeroOrderHold(period,
                                             plant.num_actuated_dofs()))

    connect = builder.Connect
    connect(plant.get_state_output_port(), task_space.GetInputPort("plant_state"))
    terms = task_space.GetOutputPort("task_terms")
    connect(task_space.GetOutputPort("twist"), advancement.GetInputPort("xdot"))
    connect(advancement.GetOutputPort("psi_dot"), delay.get_input_port())
    psi_ddot = delay.get_output_port()
    if config.psi_ddot_cutoff > 0:
        psi_ddot = _add_low_pass(builder, psi_ddot, config.psi_ddot_cutoff,
                                 period)
    for name in ("psi", "psi_dot"):
        connect(advancement.GetOutputPort(name), reference.GetInputPort(name))
    connect(psi_ddot, reference.GetInputPort("psi_ddot"))
    connect(reference.GetOutputPort("d_psi_x_d"),
            advancement.GetInputPort("d_psi_x_d"))
    connect(terms, classifier.GetInputPort("task_terms"))
    connect(reference.GetOutputPort("xdot_d"), classifier.GetInputPort("xdot_d"))
    connect(terms, controller.GetInputPort("task_terms"))
    for name in ("x_d", "xdot_d", "xddot_d"):
        connect(reference.GetOutputPort(name), controller.GetInputPort(name))
    for consumer in (controller, advancement):
        connect(classifier.GetOutputPort("correction"),
                consumer.GetInputPort("correction"))
    connect(classifier.GetOutputPort("omega_f"),
            advancement.GetInputPort("omega_f"))
    connect(controller.GetOutputPort("tau"), tau_hold.get_input_port())
    connect(tau_hold.get_output_port(), plant.get_actuation_input_port())
    # One input for the measured wrench, fanned out to its two readers
    # (a C++ PassThrough: no Python in the loop).
    wrench = add("wrench_measured", PassThrough(6))
    for consumer in (classifier, controller):
        connect(wrench.get_output_port(),
                consumer.GetInputPort("wrench_measured"))
    return TrajectoryAdvancement(
        task_space=task_space, advancement=advancement, psi_ddot_delay=delay,
        reference=reference, classifier=classifier, controller=controller,
        tau_hold=tau_hold, wrench_measured_input=wrench.get_input_port(),
        psi_output=advancement.GetOutputPort("psi"),
        psi_dot_output=advancement.GetOutputPort("psi_dot"),
        psi_ddot_output=psi_ddot, tau_output=tau_hold.get_output_port(),
        config=config)


def _add_low_pass(builder: DiagramBuilder, signal: OutputPort, cutoff: float,
                  period: float) -> OutputPort:
    """The Remark's optional low-pass on psi_ddot, as a discrete LinearSystem.

    ``y_n = (1 - a) y_{n-1} + a u_n`` with ``a = 1 - exp(-2 pi f_c h)`` (the
    exact discretization of ``1 / (s / (2 pi f_c) + 1)``): state
    ``x_n = y_{n-1}``, so ``A = 1 - a``, ``B = a``, ``C = 1 - a``, ``D = a``.
    Its input is a state output, so the feedthrough makes no loop.
    """
    a = 1.0 - math.exp(-2.0 * math.pi * cutoff * period)
    low_pass = builder.AddNamedSystem("psi_ddot_filter", LinearSystem(
        A=[[1.0 - a]], B=[[a]], C=[[1.0 - a]], D=[[a]], time_period=period))
    builder.Connect(signal, low_pass.get_input_port())
    return low_pass.get_output_port()
