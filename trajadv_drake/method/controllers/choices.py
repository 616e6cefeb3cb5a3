"""The controller choice: which system turns the reference into torques.

As manipulation's ``model_drivers`` choose a driver by its config's type,
``AddTrajectoryAdvancement`` takes a ``ControllerChoice`` and lets it add
its systems. ``CONTROLLERS`` maps a scenario's ``controller.mode`` to one:

- ``advancement``: ``FeedbackLinearization(corrects=True)``, the paper's
  controller (``controller.Controller``) with the classifier's correction,
  psi advancing;
- ``time``: ``FeedbackLinearization(corrects=False)``, the same without the
  correction, psi = t: the classical controller that rejects every push;
- ``impedance``: ``Impedance()`` (``impedance.ImpedanceController``) on the
  time-parametrized reference;
- ``deformation``: ``DeformationImpedance()``, Losey and O'Malley's
  trajectory deformation (``deformation.Deformation``) between the reference
  and the same impedance.

A choice says whether psi advances under it (``advances``: else the
advancement block holds psi = t) and adds its systems (``add``); a user's
own controller is a new subclass, or ``controller=None`` and the method's
reference outputs wired by hand.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
from pydrake.systems.framework import DiagramBuilder, LeafSystem, OutputPort

from ...common.errors import InputError
from ..core.config import Config, deformation_violation
from ..tasks.task import Task, task_rows
from .controller import Controller
from .deformation import Deformation
from .impedance import ImpedanceController
from .task_controller import task_violation

REFERENCE_OUTPUTS = ("x_d", "xdot_d", "xddot_d")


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
    """A controller for the method; see the module docstring."""

    name: ClassVar[str] = ""
    advances: ClassVar[bool] = False

    def add(self, wiring: Wiring) -> AddedController:
        raise NotImplementedError

    def check(self, config: Config) -> str | None:
        """Why ``config`` cannot run this controller, or None."""
        return None

    def applies(self, gains_field: str) -> bool:
        """Whether this controller reads the ``Gains`` field ``gains_field``
        (a scenario's ``controller.<field>``; the others are left out of the
        scenario it writes)."""
        return True

    def torque_limit(self, added: AddedController, root_context):
        """The torque limit (N m, a scalar or one per actuator) of the added
        controller in ``root_context``: where its torques saturate."""
        controller = added.controller
        return controller.torque_limit(controller.GetMyContextFromRoot(root_context))

    def set_parameters(self, added: AddedController, root_context,
                       config: Config) -> None:
        """Sets ``config``'s numbers (gains, posture) in the added systems' Contexts."""
        controller = added.controller
        context = controller.GetMyMutableContextFromRoot(root_context)
        controller.set_parameters(context, config.gains)
        controller.set_posture(context, config.posture)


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
class FeedbackLinearization(ControllerChoice):
    """Eq. normal-control-torques-compact; ``corrects``: with the correction, psi advancing."""

    corrects: bool = True

    @property
    def advances(self) -> bool:  # type: ignore[override]
        return self.corrects

    @property
    def name(self) -> str:  # type: ignore[override]
        return "advancement" if self.corrects else "time"

    def add(self, wiring: Wiring) -> AddedController:
        return _add_task_controller(wiring, Controller(
            wiring.config.gains, corrects=self.corrects, **_common(wiring, self.name)),
            wiring.reference)


@dataclass(frozen=True)
class Impedance(ControllerChoice):
    """The task-space impedance on the time-parametrized reference."""

    name: ClassVar[str] = "impedance"

    def add(self, wiring: Wiring) -> AddedController:
        return _add_task_controller(wiring, ImpedanceController(
            wiring.config.gains, **_common(wiring, self.name)), wiring.reference)


@dataclass(frozen=True)
class DeformationImpedance(ControllerChoice):
    """The impedance on the reference the measured force deforms (Losey and O'Malley)."""

    name: ClassVar[str] = "deformation"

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
        return added

    def check(self, config: Config) -> str | None:
        return deformation_violation(config.gains, config.control_period)

    def set_parameters(self, added, root_context, config) -> None:
        super().set_parameters(added, root_context, config)
        deformation = added.others["deformation"]
        deformation.set_parameters(
            deformation.GetMyMutableContextFromRoot(root_context),
            admittance=config.gains.deformation.admittance)


CONTROLLERS: dict[str, ControllerChoice] = {
    "advancement": FeedbackLinearization(corrects=True),
    "time": FeedbackLinearization(corrects=False),
    "impedance": Impedance(),
    "deformation": DeformationImpedance(),
}
