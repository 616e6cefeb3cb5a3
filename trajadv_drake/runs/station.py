"""The experiment's world around the method: one station builder for every robot.

``AddStation`` builds the world of a scenario's robot (``model.robot``, a
``registry.RobotEntry``) as one Diagram, ``station``, as manipulation's
``MakeHardwareStation`` builds any model directive: the entry's
``add_world`` adds the plant, the task, the human and the reading the
method gets (``world.world.World``); the station exports the ports every
run connects to, and the world's own outputs by their names.

.. pydrake_system::

    name: station
    input_ports:
    - actuation
    output_ports:
    - plant_state
    - wrench_measured
    - wrench_applied
    - body_poses
    - query_object
"""

from __future__ import annotations

from dataclasses import dataclass

from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context, Diagram, DiagramBuilder, OutputPort

from ..method.core.path import ReferencePath
from ..robots import registry
from ..world.world import World
from .scenario import Scenario, reference_path


@dataclass
class Station:
    """The station's Diagram, its robot's entry and world, and its ports."""

    diagram: Diagram
    entry: registry.RobotEntry
    world: World
    # The world's recorded columns as the station's outputs, by log name.
    columns: dict[str, OutputPort]

    @property
    def plant(self) -> MultibodyPlant:
        return self.world.plant

    @property
    def path(self) -> ReferencePath:
        return self.world.path

    @property
    def frame(self):
        """The task frame whose reach the reference is checked against, or None."""
        return self.world.parts.get("frame")

    def port(self, name: str):
        """The station's input or output port called ``name``."""
        if self.diagram.HasInputPort(name):
            return self.diagram.GetInputPort(name)
        return self.diagram.GetOutputPort(name)

    @property
    def wrench_measured_output(self) -> OutputPort:
        """``[torque; force]`` per interaction frame at its origin, world orientation."""
        return self.diagram.GetOutputPort("wrench_measured")

    @property
    def wrench_applied_output(self) -> OutputPort:
        """The human's held wrench: what acts on the plant."""
        return self.diagram.GetOutputPort("wrench_applied")

    def set_seed(self, root_context: Context, seed: int) -> None:
        """Seeds the sensor's noise in ``root_context``."""
        self.world.seed(root_context, seed)


def AddStation(outer: DiagramBuilder, scenario: Scenario,
               path: ReferencePath | None = None) -> Station:
    """Adds the station for ``scenario``: its robot's world (see the module docstring).

    ``path`` (default: the scenario's, about the task frame's home pose) is
    the reference of a world whose task follows the scenario's path.
    """
    builder = DiagramBuilder()
    entry = registry.robot_entry(scenario.model.robot)
    world = entry.add_world(
        builder, scenario, lambda X_WF: path or reference_path(scenario.reference, X_WF))
    plant = world.plant
    builder.ExportInput(plant.get_actuation_input_port(), "actuation")
    builder.ExportOutput(plant.get_state_output_port(), "plant_state")
    builder.ExportOutput(world.wrench_measured, "wrench_measured")
    builder.ExportOutput(world.wrench_applied, "wrench_applied")
    builder.ExportOutput(plant.get_body_poses_output_port(), "body_poses")
    builder.ExportOutput(builder.GetSubsystemByName("scene_graph")
                         .get_query_output_port(), "query_object")
    for name, port in world.outputs.items():
        builder.ExportOutput(port, name)
    for name, port in world.columns.recorded.items():
        builder.ExportOutput(port, f"column_{name}")
    diagram = outer.AddNamedSystem("station", builder.Build())
    columns = {name: diagram.GetOutputPort(f"column_{name}")
               for name in world.columns.recorded}
    return Station(diagram=diagram, entry=entry, world=world, columns=columns)
