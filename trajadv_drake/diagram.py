"""The closed loop of DESIGN.md, wired in one DiagramBuilder.

Every block is discrete with one control period; the plant is a discrete
MultibodyPlant with the same step. ``advancement``, ``psi_ddot_delay`` and
``controller`` output only state, so building reports no algebraic loop.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.common import RandomDistribution
from pydrake.systems.primitives import (LogVectorOutput, Multiplexer,
                                        RandomSource, VectorLogSink)

from .advancement import Advancement
from .classifier import Classifier
from .controller import Controller, Gains
from .conventions import paper_to_drake
from .ft_sensor import ForceTorqueSensor
from .human import Human
from .path import ReferencePath, Sinusoid
from .plant import FOOT, add_leg_plant
from .psi_ddot import PsiDdotDelay
from .reference import Reference
from .scenario import Scenario
from .task_dynamics import TaskDynamics, TaskTerms

# The logging systems, which the diagram's pictures leave out.
LOGGING = ("log_multiplexer", "logger")


@dataclass
class ClosedLoop:
    """The built diagram, its named systems, logger and initial plant state.

    ``log_rows`` gives each logged signal's rows in the logger's vector.
    """

    diagram: Diagram
    plant: MultibodyPlant
    dynamics: TaskDynamics
    logger: VectorLogSink
    log_rows: dict[str, slice]
    initial_state: np.ndarray

    def system(self, name: str):
        return self.diagram.GetSubsystemByName(name)


def gains_from(scenario: Scenario) -> Gains:
    c = scenario.controller
    return Gains(kp=paper_to_drake(c.kp), kd=paper_to_drake(c.kd),
                 torque_limit=c.torque_limit, task=c.task,
                 pinv_damping=c.pinv_damping, posture_kp=c.posture_kp,
                 posture_kd=c.posture_kd)


def paper_path(terms: TaskTerms, scenario: Scenario) -> Sinusoid:
    """The scenario's sinusoid about the foot's pose ``terms``."""
    r = scenario.reference
    return Sinusoid(terms.position, terms.rotation, axis=r.axis,
                    amplitude=r.amplitude, frequency=r.frequency)


def build_closed_loop(scenario: Scenario, *, path: ReferencePath | None = None,
                      meshcat=None) -> ClosedLoop:
    """Builds the closed loop for ``scenario``; ``path`` overrides its sinusoid.

    The foot starts on the reference: at home, with the joint velocities that
    give it ``xdot_d(0)``; the controller computes its first torque there at
    initialization, so nothing steps at t = 0. The logged signals are stacked
    by one Multiplexer into one VectorLogSink (``LOGGING``), which samples
    them once per control period: one logger, not one per signal, costs less
    per step.
    """
    h = scenario.control_period
    builder = DiagramBuilder()
    plant = add_leg_plant(builder, time_step=h, home=tuple(scenario.model.home))
    plant.set_name("plant")
    dynamics = TaskDynamics(plant)
    q0 = np.asarray(scenario.model.home, dtype=float)
    home = dynamics.at(np.concatenate([q0, np.zeros(plant.num_velocities())]))
    path = path or paper_path(home, scenario)
    start = path.evaluate(0.0)
    v0 = np.linalg.lstsq(home.J, start.d_psi, rcond=None)[0]
    initial_state = np.concatenate([q0, v0])
    gains = gains_from(scenario)

    foot = plant.GetBodyByName(FOOT)
    human = builder.AddNamedSystem("human", Human(foot.index(), scenario.wrenches))
    advancement = builder.AddNamedSystem("advancement", Advancement(
        dynamics, path, period=h, psi_dot_upper=scenario.psi_dot_upper,
        regularization=scenario.regularization,
        gate=scenario.advance_only_when_assistive))
    psi_ddot = builder.AddNamedSystem("psi_ddot_delay", PsiDdotDelay(
        period=h, cutoff=scenario.psi_ddot_cutoff))
    reference = builder.AddNamedSystem("reference", Reference(path))
    classifier = builder.AddNamedSystem("classifier", Classifier(
        dynamics, alpha_min=scenario.alpha_min))
    controller = builder.AddNamedSystem("controller", Controller(
        dynamics, gains, period=h, q_home=q0))
    sensor = builder.AddNamedSystem("ft_sensor", ForceTorqueSensor(
        dynamics, period=h, noise_std=paper_to_drake(scenario.sensor.noise_std),
        bias=paper_to_drake(scenario.sensor.bias), cutoff=scenario.sensor.cutoff,
        compensation=scenario.sensor.compensation))
    noise = builder.AddNamedSystem("ft_noise", RandomSource(
        RandomDistribution.kGaussian, 6, h))

    connect = builder.Connect
    state = plant.get_state_output_port()
    connect(human.GetOutputPort("applied_spatial_force"),
            plant.get_applied_spatial_force_input_port())
    connect(state, advancement.GetInputPort("plant_state"))
    connect(advancement.GetOutputPort("psi_dot"), psi_ddot.GetInputPort("psi_dot"))
    for name in ("psi", "psi_dot"):
        connect(advancement.GetOutputPort(name), reference.GetInputPort(name))
    connect(psi_ddot.GetOutputPort("psi_ddot"), reference.GetInputPort("psi_ddot"))
    connect(state, sensor.GetInputPort("plant_state"))
    connect(plant.get_reaction_forces_output_port(),
            sensor.GetInputPort("reaction_forces"))
    connect(plant.get_body_spatial_accelerations_output_port(),
            sensor.GetInputPort("body_spatial_accelerations"))
    connect(noise.get_output_port(), sensor.GetInputPort("noise"))
    wrench_measured = sensor.GetOutputPort("wrench_measured")
    connect(state, classifier.GetInputPort("plant_state"))
    connect(wrench_measured, classifier.GetInputPort("wrench_measured"))
    connect(reference.GetOutputPort("xdot_d"), classifier.GetInputPort("xdot_d"))
    connect(state, controller.GetInputPort("plant_state"))
    for name in ("x_d", "xdot_d", "xddot_d"):
        connect(reference.GetOutputPort(name), controller.GetInputPort(name))
    for consumer in (controller, advancement):
        connect(classifier.GetOutputPort("correction"),
                consumer.GetInputPort("correction"))
    connect(wrench_measured, controller.GetInputPort("wrench_measured"))
    connect(controller.GetOutputPort("tau"), plant.get_actuation_input_port())

    logged = {
        "psi": advancement.GetOutputPort("psi"),
        "psi_dot": advancement.GetOutputPort("psi_dot"),
        "psi_ddot": psi_ddot.GetOutputPort("psi_ddot"),
        "x": controller.GetOutputPort("task_position"),
        "x_d": reference.GetOutputPort("x_d"),
        "xdot": controller.GetOutputPort("task_velocity"),
        "xdot_d": reference.GetOutputPort("xdot_d"),
        "wrench_applied": human.GetOutputPort("wrench"),
        "wrench_measured": wrench_measured,
        "alpha": classifier.GetOutputPort("alpha"),
        "correction": classifier.GetOutputPort("correction"),
        "tau": controller.GetOutputPort("tau"),
        "tau_saturated": controller.GetOutputPort("saturated"),
        "lyapunov": controller.GetOutputPort("lyapunov"),
        "state": state,
    }
    sizes = [port.size() for port in logged.values()]
    stack = builder.AddNamedSystem(LOGGING[0], Multiplexer(sizes))
    for i, port in enumerate(logged.values()):
        connect(port, stack.get_input_port(i))
    logger = LogVectorOutput(stack.get_output_port(), builder, publish_period=h)
    logger.set_name(LOGGING[1])
    ends = np.cumsum(sizes)
    log_rows = {name: slice(end - size, end)
                for name, size, end in zip(logged, sizes, ends)}
    if meshcat is not None:
        from pydrake.visualization import AddDefaultVisualization
        AddDefaultVisualization(builder, meshcat=meshcat)
    diagram = builder.Build()
    diagram.set_name("trajectory_advancement")
    return ClosedLoop(diagram, plant, dynamics, logger, log_rows,
                      initial_state)
