"""The controller choice: which system turns the reference into torques.

As manipulation's ``model_drivers`` choose a driver by its config's type,
``AddTrajectoryAdvancement`` takes a ``ControllerChoice`` and lets it add
its systems. ``CONTROLLERS`` maps a scenario's ``controller.mode`` to one
(``register_controller`` adds one):

- ``advancement``: ``FeedbackLinearization(corrects=True)``, the paper's
  controller (``controller.Controller``) with the classifier's correction,
  psi advancing;
- ``time``: ``FeedbackLinearization(corrects=False)``, the same without the
  correction, psi = t: the classical controller that rejects every push;
- ``impedance``: ``Impedance()`` (``impedance.ImpedanceController``) on the
  time-parametrized reference, its settings ``controller.impedance``;
- ``deformation``: ``DeformationImpedance()``, Losey and O'Malley's
  trajectory deformation (``deformation.Deformation``) between the reference
  and the same impedance, its settings ``controller.deformation`` (and the
  impedance's).

The protocol: all that the method, the scenario and the run's log ask of a
choice, so a user's own is a subclass of ``ControllerChoice`` with:

- ``add(wiring) -> AddedController`` (required): adds its systems to
  ``wiring.builder`` and connects them to what ``Wiring`` holds (the task's
  terms, the correction, the reference, the measured wrench). The
  ``AddedController``'s ``controller`` has an output ``tau`` (one per
  actuator; it drives the plant) and, optionally, ``lyapunov`` (1, from its
  inputs ``task_terms``, ``x_d`` and ``xdot_d``: the log's ``lyapunov``
  column, else NaN); ``tracked`` is the system whose ``x_d``, ``xdot_d``,
  ``xddot_d`` it tracks (the method's outputs of them).
- ``advances`` (default False): psi advances under it; else the advancement
  holds psi = t.
- ``settings_key`` and ``settings_type`` (default none): its own settings, a
  dataclass of ``setting`` fields, as the section ``controller.<key>`` of a
  scenario and ``config.gains.<key>`` of the library (checked and documented
  as the built-in keys are).
- ``applies(gains_field) -> bool`` (default: every field but the other
  choices' sections; ``reads`` names those it reads too): whether it reads
  ``controller.<gains_field>``; the others are refused in a scenario that
  names it and left out of the scenario a run writes.
- ``check(config) -> str | None`` (default None): why ``config`` cannot run
  it, a one-line message naming the key.
- ``set_parameters(added, root_context, config)`` (default: nothing): writes
  ``config``'s numbers into its systems' Contexts, for each run.
- ``structure(gains) -> Gains`` (default: ``mode`` and ``task``): the gains
  its diagram is built for, the rest at their defaults (they are numbers
  that ``set_parameters`` sets).
- ``torque_limit(added, root_context) -> float`` (default inf): where the
  log flags a torque as saturated.

``TaskSpaceChoice`` is the base of the built-in ones, whose controller is a
``task_controller.TaskController``: its ``set_parameters`` writes the gains
and the null-space posture, its ``torque_limit`` is the controller's.
``controller=None`` adds no controller: the method's reference outputs are
then wired by hand.
"""

from __future__ import annotations

import dataclasses
import math
import typing
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
from pydrake.systems.framework import DiagramBuilder, LeafSystem, OutputPort

from ...common.errors import InputError
from ...common.settings import setting
from ..core.config import (
    Config,
    Gains,
    add_section,
    diagonal_setting,
    remove_section,
    use_controllers,
)
from ..tasks.task import Task, task_rows
from .controller import Controller
from .deformation import Deformation
from .impedance import ImpedanceController
from .task_controller import task_violation

REFERENCE_OUTPUTS = ("x_d", "xdot_d", "xddot_d")


@dataclass
class ImpedanceGains:
    """The task-space stiffness and damping of ``mode: impedance`` (``impedance``).

    Physical units, as the wrench ``K (x_d - x) + D (xdot_d - xdot)`` at the
    task frame needs them (no inertia shaping). The defaults put the foot's
    ~2.5 kg effective mass along x at ~20 rad/s, critically damped, close to
    the feedback linearization's ``K_P = 400 / s^2``.
    """

    stiffness_linear: list[float] = diagonal_setting(
        1000.0, "N/m", "impedance stiffness of the position", False)
    stiffness_angular: list[float] = diagonal_setting(
        20.0, "N m/rad", "impedance stiffness of the orientation", False)
    damping_linear: list[float] = diagonal_setting(
        100.0, "N s/m", "impedance damping of the position", False)
    damping_angular: list[float] = diagonal_setting(
        1.0, "N m s/rad", "impedance damping of the orientation", False)

    def stiffness(self) -> np.ndarray:
        """The diagonal of K, ``[angular; linear]``."""
        return np.array([*self.stiffness_angular, *self.stiffness_linear],
                        dtype=float)

    def damping(self) -> np.ndarray:
        """The diagonal of D, ``[angular; linear]``."""
        return np.array([*self.damping_angular, *self.damping_linear],
                        dtype=float)


@dataclass
class DeformationSettings:
    """Trajectory deformation's arbitration (``mode: deformation``, ``deformation``).

    The default admittance lets a 10 N push held for 0.75 s move the next
    second of the trajectory by about 2 cm, twice the impedance's own yield
    to it, so the deformation is what the person feels.
    """

    admittance: float = setting(
        0.004, unit="m/(N s)", doc="mu of Losey and O'Malley's update: how far "
        "a newton held for a second deforms the trajectory", low=0.0)
    window: float = setting(
        1.0, unit="s", doc="how much of the future trajectory a force "
        "deforms", low=0.0, low_open=True, high=10.0,
        rule="at least four control periods")


@dataclass
class Wiring:
    """What a controller choice connects to, inside the method's builder.

    ``reference``: the system whose ``x_d``, ``xdot_d``, ``xddot_d`` it
    tracks; ``terms``, ``correction`` and ``psi``: ``task_space``'s, the
    classifier's and the advancement's outputs; ``connect_wrench(port)`` and
    ``connect_state(port)`` connect the method's measured-wrench and
    plant-state inputs to ``port``; ``export_input(port, name)`` makes
    ``port`` an input of the method called ``name`` (what the robot's world
    gives by that name: ``world.world.World.outputs``);
    ``controller_data``: what the robot gives its controller besides the
    task (``World.controller_data``), or None.
    """

    builder: DiagramBuilder
    task: Task
    config: Config
    posture: np.ndarray | None
    terms: OutputPort
    correction: OutputPort
    reference: LeafSystem
    connect_wrench: object
    psi: OutputPort | None = None
    connect_state: object = None
    export_input: object = None
    controller_data: object = None


@dataclass
class AddedController:
    """What a choice added: the controller (``tau``, ``lyapunov``), the
    system whose reference it tracks, its other systems by name, and the
    outputs the run's log records of them (``logged``, by log name)."""

    controller: LeafSystem
    tracked: LeafSystem
    others: dict = field(default_factory=dict)
    logged: dict = field(default_factory=dict)


class ControllerChoice:
    """A controller for the method; the protocol is the module docstring's."""

    name: ClassVar[str] = ""
    advances: ClassVar[bool] = False
    settings_key: ClassVar[str] = ""  # its section, controller.<settings_key>
    settings_type: ClassVar[type | None] = None  # a dataclass of settings
    reads: ClassVar[tuple[str, ...]] = ()  # other choices' sections it reads too

    def add(self, wiring: Wiring) -> AddedController:
        raise NotImplementedError

    def check(self, config: Config) -> str | None:
        """Why ``config`` cannot run this controller, or None."""
        return None

    def applies(self, gains_field: str) -> bool:
        """Whether this controller reads the ``Gains`` field ``gains_field``
        (a scenario's ``controller.<field>``; the others are refused in its
        scenario and left out of the scenario a run writes). By default every
        field but the other choices' sections (``reads``: those it reads too)."""
        if dataclasses.is_dataclass(typing.get_type_hints(Gains).get(gains_field)):
            return gains_field == self.settings_key or gains_field in self.reads
        return True

    def set_parameters(self, added: AddedController, root_context,
                       config: Config) -> None:
        """Sets ``config``'s numbers in the added systems' Contexts."""

    def structure(self, gains: Gains) -> Gains:
        """What of ``gains`` a diagram is built for, the numbers at their defaults."""
        return Gains(mode=gains.mode, task=gains.task)

    def torque_limit(self, added: AddedController, root_context) -> float:
        """The torque at which the log flags a joint as saturated."""
        return math.inf


class TaskSpaceChoice(ControllerChoice):
    """A choice whose controller is a ``task_controller.GainsController``."""

    def set_parameters(self, added: AddedController, root_context,
                       config: Config) -> None:
        """Sets the controller's gains and its null-space posture."""
        controller = added.controller
        context = controller.GetMyMutableContextFromRoot(root_context)
        controller.set_parameters(context, config.gains)
        controller.set_posture(context, config.posture)

    def torque_limit(self, added: AddedController, root_context) -> float:
        controller = added.controller
        return controller.torque_limit(controller.GetMyContextFromRoot(root_context))


def _add_task_controller(wiring: Wiring, system, tracked) -> AddedController:
    builder = wiring.builder
    controller = builder.AddNamedSystem("controller", system)
    builder.Connect(wiring.terms, controller.GetInputPort("task_terms"))
    for name in REFERENCE_OUTPUTS:
        builder.Connect(tracked.GetOutputPort(name), controller.GetInputPort(name))
    builder.Connect(wiring.correction, controller.GetInputPort("correction"))
    wiring.connect_wrench(controller.GetInputPort("wrench_measured"))
    return AddedController(controller, tracked)


def _common(wiring: Wiring, name: str) -> dict:
    task, plant = wiring.task, wiring.task.plant
    message = task_violation(task, name)
    if message:
        raise InputError(message)
    return dict(actuation=plant.MakeActuationMatrix(), posture=wiring.posture,
                num_positions=plant.num_positions(), rows=task_rows(task),
                period=wiring.config.control_period, task_name=task.name,
                controller_name=name, wrench_size=task.interaction_size)


@dataclass(frozen=True)
class CorrectingChoice(ControllerChoice):
    """A choice that takes the classifier's correction, psi advancing
    (``advancement``), or does not, psi = t (``time``)."""

    corrects: bool = True

    @property
    def advances(self) -> bool:  # type: ignore[override]
        return self.corrects

    @property
    def name(self) -> str:  # type: ignore[override]
        return "advancement" if self.corrects else "time"


@dataclass(frozen=True)
class FeedbackLinearization(CorrectingChoice, TaskSpaceChoice):
    """Eq. normal-control-torques-compact; ``corrects``: with the correction, psi advancing."""

    def add(self, wiring: Wiring) -> AddedController:
        return _add_task_controller(wiring, Controller(
            wiring.config.gains, corrects=self.corrects, **_common(wiring, self.name)),
            wiring.reference)


@dataclass(frozen=True)
class Impedance(TaskSpaceChoice):
    """The task-space impedance on the time-parametrized reference."""

    name: ClassVar[str] = "impedance"
    settings_key: ClassVar[str] = "impedance"
    settings_type: ClassVar[type] = ImpedanceGains

    def add(self, wiring: Wiring) -> AddedController:
        return _add_task_controller(wiring, ImpedanceController(
            wiring.config.gains, **_common(wiring, self.name)), wiring.reference)


@dataclass(frozen=True)
class DeformationImpedance(TaskSpaceChoice):
    """The impedance on the reference the measured force deforms (Losey and O'Malley).

    It reads ``controller.impedance`` too; its window is part of the diagram.
    """

    name: ClassVar[str] = "deformation"
    settings_key: ClassVar[str] = "deformation"
    settings_type: ClassVar[type] = DeformationSettings
    reads: ClassVar[tuple[str, ...]] = ("impedance",)

    def add(self, wiring: Wiring) -> AddedController:
        config = wiring.config
        settings = config.gains.deformation
        deformation = wiring.builder.AddNamedSystem("deformation", Deformation(
            period=config.control_period, window=settings.window,
            admittance=settings.admittance))
        for name in REFERENCE_OUTPUTS:
            wiring.builder.Connect(wiring.reference.GetOutputPort(name),
                                   deformation.GetInputPort(name))
        wiring.connect_wrench(deformation.GetInputPort("wrench_measured"))
        added = _add_task_controller(wiring, ImpedanceController(
            config.gains, **_common(wiring, self.name)), deformation)
        added.others["deformation"] = deformation
        # Its offset (state): the log recomputes the deformed reference from it.
        added.logged["deformation"] = deformation.GetOutputPort("offset")
        return added

    def check(self, config: Config) -> str | None:
        """Why the window cannot hold five waypoints (four of them fixed,
        ``deformation.endpoint_constraints``), or None."""
        window, period = config.gains.deformation.window, config.control_period
        if window < 4 * period - 1e-12:
            return (f"controller.deformation.window must be at least four "
                    f"control periods ({4 * period:g} s), got {window!r}")
        return None

    def structure(self, gains: Gains) -> Gains:
        return dataclasses.replace(super().structure(gains), deformation=(
            DeformationSettings(window=gains.deformation.window)))

    def set_parameters(self, added, root_context, config) -> None:
        super().set_parameters(added, root_context, config)
        deformation = added.others["deformation"]
        deformation.set_parameters(
            deformation.GetMyMutableContextFromRoot(root_context),
            admittance=config.gains.deformation.admittance)


CONTROLLERS: dict[str, ControllerChoice] = {}
use_controllers(CONTROLLERS)


def _origin(choice: ControllerChoice) -> str:
    return f"{type(choice).__module__}.{type(choice).__qualname__}"


def register_controller(name: str, choice: ControllerChoice) -> ControllerChoice:
    """Adds ``choice`` to ``CONTROLLERS`` as ``name`` (a ``controller.mode``),
    and its settings, if any, as the section ``controller.<settings_key>``.

    InputError, one line, for a name a choice of another class has, or a
    section key that is another key of the gains (or another type's).
    """
    if not isinstance(choice, ControllerChoice):
        raise InputError(f"controller {name!r}: a ControllerChoice, got {choice!r}")
    old = CONTROLLERS.get(name)
    if old is not None and _origin(old) != _origin(choice):
        raise InputError(f"controller {name!r} is already registered ({_origin(old)})")
    if choice.settings_type is not None:
        try:
            add_section(choice.settings_key, choice.settings_type)
        except InputError as e:
            raise InputError(f"controller {name!r}: {e}") from None
    CONTROLLERS[name] = choice
    return choice


def unregister_controller(name: str) -> None:
    """Removes ``name`` from ``CONTROLLERS``, and its section if no other reads it."""
    if name not in CONTROLLERS:
        raise InputError(f"controller {name!r} is not registered")
    choice = CONTROLLERS.pop(name)
    key = choice.settings_key
    if choice.settings_type is not None and all(
            other.settings_key != key for other in CONTROLLERS.values()):
        remove_section(key)


register_controller("advancement", FeedbackLinearization(corrects=True))
register_controller("time", FeedbackLinearization(corrects=False))
register_controller("impedance", Impedance())
register_controller("deformation", DeformationImpedance())
