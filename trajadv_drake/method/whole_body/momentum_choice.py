"""The momentum-based whole-body controller as a controller choice.

``MomentumBased`` is a ``controllers.choices.ControllerChoice`` beside the
feedback linearization and the impedances: ``AddTrajectoryAdvancement``
lets it add its systems to the method's diagram and wires them:

    x_d, xdot_d, xddot_d, correction -> com_reference (the CoM's rows)
    task_terms, com_reference, wrench_measured, plant_state
        -> controller (``momentum_controller``, the QP every period) -> tau
    psi -> posture (the plan's postures at psi) -> momentum_controller
    psi, contact_forces, released_forces (the method's inputs)
        -> contact_switch -> contacts_active, force_limits -> momentum_controller

The CoM rows of the reference are the task's linear ones; with
``corrects`` the classifier's correction enters as ``Hdot*_lin += m
correction_lin`` (the paper's ``xddot* + alpha xdot_d^par``), and psi
advances; without it psi = t. The measured wrench at the task's
interaction frames is compensated in ``h`` and in the momentum rate.

What it reads of the robot besides the task is the world's
``WholeBody``: the contacts, the posture plan, the postural stiffness,
the contact switch and the joints kept off their limits. Its own settings
(``controller.momentum`` of a scenario) are ``MomentumSettings``.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from pydrake.systems.framework import LeafSystem

from ...common.errors import InputError
from ...common.settings import setting
from ..controllers.choices import AddedController, CorrectingChoice, Wiring
from ..core.minimum_jerk import MinimumJerkProfile
from .contact_switch import ContactSwitch, SeatOff
from .contacts import Contact
from .momentum_controller import MomentumController, MomentumGains

SOLVERS = ("clarabel", "osqp")


@dataclass
class MomentumSettings:
    """The momentum-based controller's own settings (``controller.momentum``)."""

    kp_com: float = setting(50.0, unit="1/s^2", doc="K_P of the CoM (the "
                            "authors: 50-280)", low=0.0, low_open=True)
    kd_com: float = setting(2.0 * np.sqrt(50.0), unit="1/s", doc="K_D of the "
                            "CoM (critically damped at the default K_P)", low=0.0)
    kd_angular: float = setting(2.0, unit="1/s", doc="damping of the angular "
                                "momentum (the authors' KD_AngularMomentum)", low=0.0)
    ki_angular: float = setting(1.0, unit="1/s^2", doc="gain on the angular "
                                "momentum's integral (the authors' "
                                "KP_AngularMomentum)", low=0.0)
    torque_limit: float = setting(34.0, unit="N m", doc="joint torque limit, "
                                  "where the URDF's is higher or absent (the "
                                  "authors' real-robot Sat.torque)", low=0.0,
                                  low_open=True)
    pinv_damping: float = setting(
        0.1, unit="-", doc="damping of Lambda's pseudo-inverse (thighs and feet "
        "together make more contact rows than joints; the authors' pinvDamp is 1)",
        low=0.0)
    damping_ratio: float = setting(
        0.1, unit="s", doc="postural damping over stiffness, where the control "
        "period allows (at most the joint's inertia over the period)", low=0.0)
    posture_weight: float = setting(
        3.0, unit="1/(N m)^2", doc="the posture as a cost of the QP, on the "
        "joints' accelerations as torques, while seated (0: the null space's "
        "alone, which the thighs and feet together blank out)", low=0.0)
    solver: str = setting("clarabel", doc="the QP's solver", choices=SOLVERS)


@dataclass(frozen=True, eq=False)
class WholeBody:
    """What the momentum-based controller reads of a robot besides its task.

    ``posture``: the actuated joints' postural reference as a function of
    psi; ``posture_stiffness``: N m/rad per actuator (actuator order);
    ``switch``: which contacts are active (``contact_switch``);
    ``joint_limits``: the joints the QP keeps off their limits;
    ``posture_start``: the positions the postural damping's inertias are
    taken at.
    """

    contacts: tuple[Contact, ...]
    posture: MinimumJerkProfile
    posture_stiffness: np.ndarray
    switch: ContactSwitch
    posture_start: np.ndarray
    joint_limits: tuple[str, ...] = ()


class PsiProfile(LeafSystem):
    """A ``MinimumJerkProfile`` at the input psi: ``value = x(psi)``.

    .. pydrake_system::

        name: posture
        input_ports:
        - psi
        output_ports:
        - value
    """

    def __init__(self, profile: MinimumJerkProfile):
        super().__init__()
        self._profile = profile
        self._psi = self.DeclareVectorInputPort("psi", 1)
        self.DeclareVectorOutputPort(
            "value", profile.size,
            lambda c, o: o.SetFromVector(self._profile.evaluate(
                self._psi.Eval(c)[0])[0]))


class CoMReference(LeafSystem):
    """The momentum controller's ``com_reference`` from the method's reference.

    ``[x_d; xdot_d; xddot_d]`` (9) of the CoM: the reference's linear rows
    (``x_d[4:7]``, ``xdot_d[3:6]``, ``xddot_d[3:6]``); with ``corrects``, the
    correction's linear rows added to the acceleration, the paper's
    ``xddot* + alpha xdot_d^par`` (eq. control-objective-updated).

    .. pydrake_system::

        name: com_reference
        input_ports:
        - x_d
        - xdot_d
        - xddot_d
        - correction
        output_ports:
        - com_reference
    """

    def __init__(self, corrects: bool):
        super().__init__()
        self._corrects = corrects
        self._x_d = self.DeclareVectorInputPort("x_d", 7)
        self._xdot_d = self.DeclareVectorInputPort("xdot_d", 6)
        self._xddot_d = self.DeclareVectorInputPort("xddot_d", 6)
        self._correction = self.DeclareVectorInputPort("correction", 6)
        self.DeclareVectorOutputPort("com_reference", 9, self._calc)

    def _calc(self, context, output):
        xddot = self._xddot_d.Eval(context)[3:]
        if self._corrects:
            xddot = xddot + self._correction.Eval(context)[3:]
        output.SetFromVector(np.concatenate([
            self._x_d.Eval(context)[4:], self._xdot_d.Eval(context)[3:], xddot]))


def torque_limits(plant, limit: float) -> np.ndarray:
    """The URDF's effort limits, at most ``limit`` (iCub's arms' are 5e4)."""
    return np.minimum([plant.get_joint_actuator(a).effort_limit()
                       for a in plant.GetJointActuatorIndices()], limit)


def posture_damping(plant, q: np.ndarray, stiffness: np.ndarray, ratio: float,
                    period: float) -> np.ndarray:
    """``ratio kp``, but at most ``I_i / T`` per joint.

    ``I_i = 1 / (M^-1)_ii`` is the joint's inertia at ``q`` with the others
    free (Drake's mass matrix) and ``T`` the control period: a damping
    torque held over a period reverses a joint's velocity once ``kd T / I >
    2``, so ``I / T`` keeps a factor 2. It binds on light joints (iCub's
    shoulder yaw, 0.002 kg m^2: 0.2 N m s/rad at 10 ms).
    """
    return np.minimum(ratio * np.asarray(stiffness, dtype=float),
                      joint_inertias(plant, q) / period)


def joint_inertias(plant, q: np.ndarray) -> np.ndarray:
    """``1 / (M^-1)_ii`` at ``q`` per actuated joint (actuator order, kg m^2):
    each joint's inertia with the others free (Drake's mass matrix)."""
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q)
    inverse = np.diag(np.linalg.inv(plant.CalcMassMatrix(context)))
    return np.array([1.0 / inverse[plant.get_joint_actuator(a).joint().velocity_start()]
                     for a in plant.GetJointActuatorIndices()])


@dataclass(frozen=True)
class MomentumBased(CorrectingChoice):
    """The momentum-based QP (``momentum_controller``); ``corrects``: with the
    classifier's correction, psi advancing."""

    settings_key: ClassVar[str] = "momentum"
    settings_type: ClassVar[type] = MomentumSettings

    def add(self, wiring: Wiring) -> AddedController:
        body = wiring.controller_data
        if not isinstance(body, WholeBody):
            raise InputError(f"controller {self.name} (momentum-based) needs a "
                             f"whole-body robot (its contacts and posture plan); "
                             f"task '{wiring.task.name}' has none")
        builder, config, plant = wiring.builder, wiring.config, wiring.task.plant
        s = config.gains.momentum
        period = config.control_period
        gains = MomentumGains(
            kp_com=s.kp_com, kd_com=s.kd_com, kd_angular=s.kd_angular,
            ki_angular=s.ki_angular, kp_posture=body.posture_stiffness,
            kd_posture=posture_damping(plant, body.posture_start,
                                       body.posture_stiffness, s.damping_ratio, period))
        frames = getattr(wiring.task, "interaction_frames", ())
        controller = builder.AddNamedSystem("controller", MomentumController(
            plant, body.contacts, gains=gains, period=period, solver=s.solver,
            pinv_damping=s.pinv_damping, torque_limits=torque_limits(plant, s.torque_limit),
            external_frames=[f.name() for f in frames], joint_limits=body.joint_limits,
            task_terms=True, force_limits=True, posture_weight=s.posture_weight,
            posture_inertia=joint_inertias(plant, body.posture_start)))
        wiring.connect_state(controller.GetInputPort("plant_state"))
        builder.Connect(wiring.terms, controller.GetInputPort("task_terms"))
        com = builder.AddNamedSystem("com_reference", CoMReference(self.corrects))
        for name in ("x_d", "xdot_d", "xddot_d"):
            builder.Connect(wiring.reference.GetOutputPort(name), com.GetInputPort(name))
        builder.Connect(wiring.correction, com.GetInputPort("correction"))
        builder.Connect(com.get_output_port(), controller.GetInputPort("com_reference"))
        if frames:
            wiring.connect_wrench(controller.GetInputPort("external_wrench"))
        posture = builder.AddNamedSystem("posture", PsiProfile(body.posture))
        builder.Connect(wiring.psi, posture.get_input_port())
        builder.Connect(posture.get_output_port(), controller.GetInputPort("posture_reference"))
        switch = builder.AddNamedSystem("contact_switch", SeatOff(body.switch, period))
        builder.Connect(wiring.psi, switch.GetInputPort("psi"))
        for name in ("contact_forces", "released_forces"):
            wiring.export_input(switch.GetInputPort(name), name)
        for out, into in (("contacts_active", "contacts_active"),
                          ("force_limits", "contact_force_limits")):
            builder.Connect(switch.GetOutputPort(out), controller.GetInputPort(into))
        logged = {name: controller.GetOutputPort(name)
                  for name in ("contact_wrenches", "qp_status")}
        logged["seat_release"] = switch.GetOutputPort("release")
        return AddedController(controller, wiring.reference,
                               others={"posture": posture, "contact_switch": switch},
                               logged=logged)

    def applies(self, gains_field: str) -> bool:
        return gains_field in ("mode", self.settings_key)

    def structure(self, gains):
        """Its settings are the diagram's: its gains are its systems' own."""
        return dataclasses.replace(super().structure(gains), momentum=gains.momentum)

    def torque_limit(self, added, root_context) -> np.ndarray:
        return added.controller.torque_limits
