"""``AddTrajectoryAdvancement``: the paper's method, added to any diagram.

For a finalized MultibodyPlant and a task (a ``task.Task``; a frame gives
the paper's ``frame_task.FrameTask``), it builds the method's named systems
as one Diagram of their own, ``trajectory_advancement`` (manipulation's
station is built the same way), adds it to the caller's ``DiagramBuilder``
and connects it to the plant:

    plant.state -> task_space -> (task_terms, twist)
    advancement (psi, psi_dot) -> psi_ddot_delay -> reference (x_d, xdot_d, xddot_d)
    task_terms, wrench_measured, xdot_d -> classifier -> correction
    task_terms, reference, correction, wrench_measured -> controller -> tau
        -> plant.actuation

Every block updates at ``config.control_period``; the plant may step faster.
``advancement`` integrates psi once per period; the controller samples its
torque once per period and holds it over the plant's steps in between
(``task_controller``); the other blocks are functions of their inputs,
computed (and cached by Drake) when those samples ask for them. The caller
connects a measured wrench to ``wrench_measured_input``.

``config.law`` picks the advancement law (``laws.LAWS``); ``controller``
the controller (``controllers``): by default ``config.gains.mode``'s, the
paper's (``advancement``) or a baseline on the time-parametrized reference,
where ``advancement`` holds ``psi = t``; ``None`` adds no controller, and
the caller drives the plant from the exported reference.

The method's numeric settings (bounds, gains, dead bands, the law's
constants, the stated noise) are parameters of the Context:
``TrajectoryAdvancement.set_config`` writes a Config's into a Context, so
runs that differ only in them share one diagram.

.. pydrake_system::

    name: trajectory_advancement
    input_ports:
    - plant_state
    - wrench_measured
    output_ports:
    - tau
    - psi
    - psi_dot
    - psi_ddot
    - correction
    - alpha
    - x_d
    - xdot_d
    - xddot_d
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import Frame
from pydrake.systems.framework import Context, Diagram, DiagramBuilder, InputPort, OutputPort
from pydrake.systems.primitives import DiscreteDerivative, LinearSystem

from ..common.errors import InputError
from .controllers.choices import (
    CONTROLLERS,
    REFERENCE_OUTPUTS,
    AddedController,
    ControllerChoice,
    Wiring,
)
from .controllers.deformation import Deformation
from .controllers.task_controller import TaskController
from .core.advancement import Advancement
from .core.classifier import NOT_CONNECTED, Classifier
from .core.config import STRUCTURAL_SETTINGS, Config, check_settings
from .core.laws import LAWS, Law
from .core.path import ReferencePath
from .core.reference import Reference
from .tasks.frame_task import FrameTask
from .tasks.masks import MASKS
from .tasks.task import Task, task_mask, task_rows
from .tasks.task_space import TaskSpace

DEFAULT = object()  # ``controller=``: the one ``config.gains.mode`` names


@dataclass
class TrajectoryAdvancement:
    """What ``AddTrajectoryAdvancement`` added: its ports and systems by name.

    ``diagram``: the method's Diagram (``trajectory_advancement``); its
    systems are the fields named after them.
    ``wrench_measured_input``: the measured wrench at the task's interaction
    frames' origins, world orientation, Drake order ``[torque; force]`` (6
    per frame).
    ``psi_output``, ``psi_dot_output``: the path parameter and its rate (1).
    ``psi_ddot_output``: the delayed (and optionally filtered) psi_ddot (1).
    ``x_d_output`` (7, ``[qw, qx, qy, qz, x, y, z]``), ``xdot_d_output`` and
    ``xddot_d_output`` (6, ``[angular; linear]``, world): the reference the
    controller tracks (the deformed one under ``deformation``).
    ``correction_output``: the classifier's correction (6, Drake order).
    ``tau_output``: the held torque that drives the plant (nu), or None
    without a controller. ``controller`` and ``deformation`` are None where
    not added.
    """

    diagram: Diagram
    task: Task
    choice: ControllerChoice | None
    task_space: TaskSpace
    advancement: Advancement
    psi_ddot_delay: DiscreteDerivative
    reference: Reference
    classifier: Classifier
    controller: TaskController | None
    wrench_measured_input: InputPort
    psi_output: OutputPort
    psi_dot_output: OutputPort
    psi_ddot_output: OutputPort
    correction_output: OutputPort
    x_d_output: OutputPort
    xdot_d_output: OutputPort
    xddot_d_output: OutputPort
    tau_output: OutputPort | None
    config: Config
    added: AddedController | None = None
    deformation: Deformation | None = None
    # The controller's outputs the run's log records (``AddedController.logged``).
    logged_outputs: dict = field(default_factory=dict)

    @property
    def advances(self) -> bool:
        """Whether psi advances (the paper's controller, or none): else psi = t."""
        return self.choice is None or self.choice.advances

    def set_config(self, root_context: Context, config: Config) -> None:
        """Writes ``config``'s numeric settings into ``root_context``.

        What changes the diagram (the law, the controller, the task rows,
        the rates, the deformation's window, the psi_ddot filter) must be
        the built config's: an InputError otherwise.
        """
        structural = structure_violation(self.config, config, self.choice)
        if structural:
            raise InputError(structural)
        check_settings(config, num_positions=self.task.plant.num_positions(),
                       plant_time_step=self.task.plant.time_step())
        message = self.choice.check(config) if self.choice is not None else None
        if message:
            raise InputError(message)
        law = self.advancement.law
        lower, upper = ((config.psi_dot_lower, config.psi_dot_upper)
                        if self.advances else (1.0, 1.0))
        self.advancement.set_parameters(
            self.advancement.GetMyMutableContextFromRoot(root_context),
            psi_dot_upper=upper, psi_dot_lower=lower,
            regularization=config.regularization,
            **{name: getattr(config, name) for name in law.settings})
        self.classifier.set_parameters(
            self.classifier.GetMyMutableContextFromRoot(root_context),
            **_classifier_settings(config, self.advances, law, self.task))
        if self.choice is not None:
            self.choice.set_parameters(self.added, root_context, config)

    def latch_initial_torque(self, root_context: Context) -> None:
        """Fills the controller's held torque from ``root_context``.

        The controller's initialization event does this at the Simulator's
        start; call it to hold the torque without one (e.g. before
        evaluating ``tau_output`` on a Context of your own).
        """
        if not self.wrench_measured_input.HasValue(
                self.diagram.GetMyContextFromRoot(root_context)):
            raise InputError(NOT_CONNECTED)
        if self.controller is not None:
            self.controller.latch(self.controller.GetMyMutableContextFromRoot(
                root_context))


def structure_violation(built: Config, config: Config,
                        choice: ControllerChoice | None = None) -> str | None:
    """Why ``config`` needs another diagram than ``built``'s (under the
    controller ``choice``; None: none), or None."""
    for name in STRUCTURAL_SETTINGS:
        if getattr(config, name) != getattr(built, name):
            return (f"{name} is {getattr(config, name)!r}, the diagram was "
                    f"built for {getattr(built, name)!r}: build another")
    structure = (choice or ControllerChoice()).structure
    mine, theirs = structure(config.gains), structure(built.gains)
    differ = [f.name for f in dataclasses.fields(mine)
              if getattr(mine, f.name) != getattr(theirs, f.name)]
    if differ:
        return (f"controller: its mode, task or what else the diagram is built "
                f"for differ from the diagram's ({', '.join(differ)}): build "
                "another")
    return None


def _classifier_settings(config: Config, advances: bool, law: Law,
                         task: Task) -> dict:
    noise = config.wrench_noise()
    frames = task.interaction_size // 6
    return dict(alpha_min=config.alpha_min,
                # Two-sided advancement slows the task for a hindering push;
                # phase stopping needs the frame displaced either way to slow.
                two_sided=advances and (config.psi_dot_lower < 1.0
                                        or law.hindering_too),
                noise_std=np.tile(noise, frames))


def AddTrajectoryAdvancement(builder: DiagramBuilder, *, plant: MultibodyPlant,
                             path: ReferencePath, frame: Frame | None = None,
                             task: Task | None = None, config: Config | None = None,
                             controller=DEFAULT, plant_state: OutputPort | None = None,
                             actuation: InputPort | None = None,
                             controller_data=None) -> TrajectoryAdvancement:
    """Adds the method for ``plant``'s ``frame`` (or ``task``) tracking ``path``.

    ``plant`` must be finalized. ``frame`` makes the paper's task
    (``FrameTask``: a welded base, the wrench at the frame, the rows
    ``config.gains.task`` names); ``task`` is any other ``task.Task``, its
    rows its own. The plant's state output feeds ``task_space``; the
    controller's held torque drives its actuation input. ``controller`` is a
    ``controllers.ControllerChoice``; by default ``config.gains.mode``'s;
    ``None`` adds none and connects nothing to the actuation. Where the plant
    is inside a diagram of its own (a station), ``plant_state`` and
    ``actuation`` are that diagram's ports for them in ``builder``.
    The path must start at the task's pose at the plant's positions in the
    Context when the simulation starts (checked then, by the controller's
    initialization event). A plant that is not finalized or, for a frame,
    has a floating base, a frame of another plant, or a setting out of range
    is an InputError here; an unconnected ``wrench_measured_input`` is one at
    the simulation's start. ``controller_data`` is what the robot gives the
    controller besides the task (a whole-body controller's contacts and
    posture plan, ``whole_body.momentum_choice.WholeBody``); an input a
    choice adds besides these (``Wiring.export_input``) is an input of the
    method's diagram, for the caller to connect.
    """
    config = config or Config()
    task, choice = _checked(plant, frame, task, config, controller)
    advances = choice is None or choice.advances
    law = LAWS[config.law]
    # A baseline holds psi = t: a gated law clamped to [1, 1] (an ungated
    # one, phase stopping, has no clamp: the paper's law stands in for it).
    run_law = law if advances or law.gated else LAWS["paper"]
    inner = DiagramBuilder()
    parts = _add_method_systems(inner, task, path, config, advances, law, run_law)
    state = inner.ExportInput(parts["task_space"].GetInputPort("plant_state"), "plant_state")
    # One input for the measured wrench, read by the classifier and the controller.
    wrench = inner.ExportInput(parts["classifier"].GetInputPort("wrench_measured"),
                               "wrench_measured")
    added = None if choice is None else choice.add(Wiring(
        builder=inner, task=task, config=config,
        posture=None if config.posture is None else np.asarray(config.posture, dtype=float),
        terms=parts["task_space"].GetOutputPort("task_terms"),
        correction=parts["classifier"].GetOutputPort("correction"),
        reference=parts["reference"],
        connect_wrench=lambda port: inner.ConnectInput(wrench, port),
        psi=parts["advancement"].GetOutputPort("psi"),
        connect_state=lambda port: inner.ConnectInput(state, port),
        export_input=lambda port, name: inner.ExportInput(port, name),
        controller_data=controller_data))
    _export_outputs(inner, parts, added)
    method = builder.AddNamedSystem("trajectory_advancement", inner.Build())
    builder.Connect(plant_state or plant.get_state_output_port(),
                    method.GetInputPort("plant_state"))
    if choice is not None:
        builder.Connect(method.GetOutputPort("tau"),
                        actuation or plant.get_actuation_input_port())
    return _added(method, task, choice, parts, added, config)


def _added(method: Diagram, task: Task, choice, parts: dict, added, config: Config
           ) -> TrajectoryAdvancement:
    """What ``AddTrajectoryAdvancement`` added, its ports those of ``method``."""
    outputs = ("psi", "psi_dot", "psi_ddot", "correction", *REFERENCE_OUTPUTS)
    return TrajectoryAdvancement(
        diagram=method, task=task, choice=choice, task_space=parts["task_space"],
        advancement=parts["advancement"], psi_ddot_delay=parts["psi_ddot_delay"],
        reference=parts["reference"], classifier=parts["classifier"],
        controller=added.controller if added else None,
        wrench_measured_input=method.GetInputPort("wrench_measured"),
        **{f"{name}_output": method.GetOutputPort(name) for name in outputs},
        tau_output=method.GetOutputPort("tau") if added else None,
        config=config, added=added,
        deformation=added.others.get("deformation") if added else None,
        logged_outputs={name: method.GetOutputPort(name)
                        for name in (added.logged if added else ())})


def _checked(plant: MultibodyPlant, frame: Frame | None, task: Task | None,
             config: Config, controller) -> tuple[Task, ControllerChoice | None]:
    """The task and the controller choice, checked (InputError, one line)."""
    if not plant.is_finalized():
        raise InputError("AddTrajectoryAdvancement: the plant must be finalized")
    if (frame is None) == (task is None):
        raise InputError("AddTrajectoryAdvancement: give a frame or a task, not both")
    check_settings(config, num_positions=plant.num_positions(),
                   plant_time_step=plant.time_step())
    task = _task_of(plant, frame, task, config.gains.task)
    choice = CONTROLLERS[config.gains.mode] if controller is DEFAULT else controller
    message = choice.check(config) if choice is not None else None
    if message:
        raise InputError(message)
    return task, choice


def _add_method_systems(inner: DiagramBuilder, task: Task, path: ReferencePath,
                        config: Config, advances: bool, law: Law, run_law: Law) -> dict:
    """The method's systems but the controller, connected; by name, with the
    (optionally filtered) psi_ddot as ``"psi_ddot"``."""
    period, rows = config.control_period, task_rows(task)
    add = inner.AddNamedSystem
    task_space = add("task_space", TaskSpace(task))
    bounds = ((config.psi_dot_lower, config.psi_dot_upper) if advances
              else (1.0, 1.0))
    advancement = add("advancement", Advancement(
        period=period, psi_dot_lower=bounds[0], psi_dot_upper=bounds[1],
        regularization=config.regularization,
        gate=config.advance_only_when_assistive, law=run_law.name, rows=rows,
        **{name: getattr(config, name) for name in run_law.settings}))
    # The Remark's one-step-delayed difference of psi_dot. The default
    # suppress_initial_transient holds it at 0 for the first two steps, as a
    # history of psi_dot = 1 (the initial state) would.
    delay = add("psi_ddot_delay", DiscreteDerivative(1, period))
    reference = add("reference", Reference(
        path, psi_ddot_feedforward=law.feeds_forward))
    classifier = add("classifier", Classifier(
        wrench_size=task.interaction_size, rows=rows,
        **_classifier_settings(config, advances, run_law, task)))
    connect = inner.Connect
    terms = task_space.GetOutputPort("task_terms")
    connect(task_space.GetOutputPort("twist"), advancement.GetInputPort("xdot"))
    connect(advancement.GetOutputPort("psi_dot"), delay.get_input_port())
    psi_ddot = delay.get_output_port()
    if config.psi_ddot_cutoff > 0:
        psi_ddot = _add_low_pass(inner, psi_ddot, config.psi_ddot_cutoff, period)
    for name in ("psi", "psi_dot"):
        connect(advancement.GetOutputPort(name), reference.GetInputPort(name))
    connect(psi_ddot, reference.GetInputPort("psi_ddot"))
    connect(reference.GetOutputPort("d_psi_x_d"), advancement.GetInputPort("d_psi_x_d"))
    connect(terms, classifier.GetInputPort("task_terms"))
    connect(reference.GetOutputPort("xdot_d"), classifier.GetInputPort("xdot_d"))
    connect(classifier.GetOutputPort("correction"), advancement.GetInputPort("correction"))
    read = {"omega_f": classifier.GetOutputPort("omega_f"), "task_terms": terms,
            "x_d": reference.GetOutputPort("x_d")}
    for name in run_law.reads:  # what the law reads besides the update rule's inputs
        connect(read[name], advancement.GetInputPort(name))
    return {"task_space": task_space, "advancement": advancement,
            "psi_ddot_delay": delay, "reference": reference, "classifier": classifier,
            "psi_ddot": psi_ddot}


def _export_outputs(inner: DiagramBuilder, parts: dict, added: AddedController | None) -> None:
    """The method's outputs: psi and its rates, the classifier's, the
    reference the controller tracks, and the controller's ``tau`` and logged ones."""
    tracked = parts["reference"]
    if added is not None:
        tracked = added.tracked
        inner.ExportOutput(added.controller.GetOutputPort("tau"), "tau")
        for name, port in added.logged.items():
            inner.ExportOutput(port, name)
    inner.ExportOutput(parts["advancement"].GetOutputPort("psi"), "psi")
    inner.ExportOutput(parts["advancement"].GetOutputPort("psi_dot"), "psi_dot")
    inner.ExportOutput(parts["psi_ddot"], "psi_ddot")
    inner.ExportOutput(parts["classifier"].GetOutputPort("correction"), "correction")
    inner.ExportOutput(parts["classifier"].GetOutputPort("alpha"), "alpha")
    for name in REFERENCE_OUTPUTS:
        inner.ExportOutput(tracked.GetOutputPort(name), name)


def _task_of(plant: MultibodyPlant, frame: Frame | None, task: Task | None,
             rows: str) -> Task:
    """``task``, or the ``FrameTask`` of ``frame`` on the rows named ``rows``
    (``controller.task``, which only a frame's task takes)."""
    if task is None:
        _check_frame(plant, frame)
        return FrameTask(plant, frame, mask=MASKS[rows])
    if rows != "pose" and tuple(task_mask(task)) != MASKS[rows]:
        raise InputError(f"controller.task is {rows!r}: it picks a frame's "
                         f"rows; {task.name} declares its own (mask)")
    return task


def _check_frame(plant: MultibodyPlant, frame: Frame) -> None:
    """InputError naming the argument: a floating base, a frame of another plant."""
    floating = plant.GetFloatingBaseBodies()
    if floating:
        names = ", ".join(plant.get_body(b).name() for b in sorted(floating))
        raise InputError(f"AddTrajectoryAdvancement: plant has a floating base "
                         f"({names}); weld it to the world before Finalize()")
    if frame.GetParentPlant() is not plant:
        raise InputError(f"AddTrajectoryAdvancement: frame '{frame.name()}' is "
                         "not a frame of plant")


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
