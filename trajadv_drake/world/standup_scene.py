"""The stand-up drawn in Meshcat: the robot, the seat, the CoM, its reference, the contact forces.

In the world frame (x forward, y left, z up; the pelvis above the origin):

- the robot, the seat and the ground (``scene.AddRobotVisualizer``:
  illustration geometry, see-through, ``illustration/``);
- the CoM as a blue sphere and the method's reference ``x_d(psi)`` as an
  orange one (``standup/com``, ``standup/com_reference``), and the CoM's
  ground projection as a flat blue disc (``standup/com_ground``): over the
  feet once the robot stands; drawn over the robot (they are inside it);
- every point contact's force as a green arrow (Drake's
  ``ContactVisualizer``, ``contact_forces/``), ``NEWTONS_PER_METER``.

The camera looks at the robot's right side. ``add_standup_visualization``
adds them to a stand-up's builder;
``CoMVisualizer`` is the LeafSystem that draws the CoM and its reference at
``PUBLISH_PERIOD``.
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import Cylinder, Meshcat, Rgba, Sphere
from pydrake.math import RigidTransform
from pydrake.multibody.meshcat import ContactVisualizer, ContactVisualizerParams
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import (
    DiagramBuilder,
    EventStatus,
    LeafSystem,
    OutputPort,
    ValueProducer,
)

from .scene import AddRobotVisualizer

PUBLISH_PERIOD = 1.0 / 30.0  # s, as Meshcat's own visualizer
PREFIX = "standup"
COM_RADIUS = 0.025  # m
COM_RGBA = Rgba(0.12, 0.31, 0.61, 0.9)
REFERENCE_RGBA = Rgba(0.97, 0.5, 0.0, 0.7)
NEWTONS_PER_METER = 600.0  # a contact force's arrow: the whole weight is about 0.5 m
CAMERA_TARGET = np.array([0.12, 0.0, 0.35])  # m, between the seated and the standing CoM
CAMERA_FROM_TARGET = np.array([0.35, -1.3, 0.25])  # m, in front of its right side


class CoMVisualizer(LeafSystem):
    """Draws the CoM (from ``plant_state``) and the method's ``x_d`` (its position).

    .. pydrake_system::

        name: com_visualizer
        input_ports:
        - plant_state
        - x_d
    """

    def __init__(self, plant: MultibodyPlant, meshcat: Meshcat):
        super().__init__()
        self._plant, self._meshcat = plant, meshcat
        self._state = self.DeclareVectorInputPort(
            "plant_state", plant.num_positions() + plant.num_velocities())
        # The plant context for the CoM, per Context, in a cache entry.
        self._plant_context = self.DeclareCacheEntry(
            "plant_context", ValueProducer(
                allocate=AbstractValue.Make(plant.CreateDefaultContext()).Clone,
                calc=lambda context, value: plant.SetPositionsAndVelocities(
                    value.get_mutable_value(), self._state.Eval(context))),
            prerequisites_of_calc={self._state.ticket()})
        self._reference = self.DeclareVectorInputPort("x_d", 7)
        self.DeclarePeriodicPublishEvent(PUBLISH_PERIOD, 0.0, self._publish)
        self.DeclareForcedPublishEvent(self._publish)
        add_com_markers(meshcat)

    def positions(self, context) -> dict[str, np.ndarray]:
        """Where each of the three is drawn (world, m)."""
        return com_positions(self._plant.CalcCenterOfMassPositionInWorld(
            self._plant_context.Eval(context)), self._reference.Eval(context)[4:])

    def _publish(self, context) -> EventStatus:
        draw_com(self._meshcat, self.positions(context), context.get_time())
        return EventStatus.Succeeded()


def add_com_markers(meshcat: Meshcat) -> None:
    """The CoM, its reference and its ground projection, drawn over the robot."""
    meshcat.SetObject(f"{PREFIX}/com", Sphere(COM_RADIUS), COM_RGBA)
    meshcat.SetObject(f"{PREFIX}/com_reference", Sphere(COM_RADIUS), REFERENCE_RGBA)
    meshcat.SetObject(f"{PREFIX}/com_ground", Cylinder(COM_RADIUS, 0.002), COM_RGBA)
    for name in ("com", "com_reference", "com_ground"):
        shape = f"{PREFIX}/{name}/<object>"
        meshcat.SetProperty(shape, "material.transparent", True)
        meshcat.SetProperty(shape, "material.depthTest", False)
        meshcat.SetProperty(shape, "renderOrder", 1.0)


def com_positions(com: np.ndarray, reference: np.ndarray) -> dict[str, np.ndarray]:
    """The CoM, its reference and its ground projection (world, m)."""
    return {"com": np.array(com, dtype=float), "com_reference": np.array(reference, dtype=float),
            "com_ground": np.array([com[0], com[1], 0.001])}


def draw_com(meshcat: Meshcat, positions: dict[str, np.ndarray], time: float) -> None:
    """Puts the CoM's markers (``com_positions``) at ``time`` (live, or in a recording)."""
    for name, p in positions.items():
        meshcat.SetTransform(f"{PREFIX}/{name}", RigidTransform(p), time)


def add_standup_visualization(builder: DiagramBuilder, plant: MultibodyPlant,
                              meshcat: Meshcat, *, plant_state: OutputPort,
                              x_d: OutputPort, query_object: OutputPort,
                              contact_results: OutputPort) -> CoMVisualizer:
    """Adds the robot's, the contact forces' and the CoM's drawing to ``builder``,
    from the ports of a station around ``plant`` and the method's ``x_d``."""
    AddRobotVisualizer(builder, meshcat, query_object=query_object)
    meshcat.SetCameraPose(CAMERA_TARGET + CAMERA_FROM_TARGET, CAMERA_TARGET)
    ContactVisualizer.AddToBuilder(builder, contact_results, query_object, meshcat,
                                   ContactVisualizerParams(
                                       newtons_per_meter=NEWTONS_PER_METER, radius=0.004))
    com = builder.AddNamedSystem("com_visualizer", CoMVisualizer(plant, meshcat))
    builder.Connect(plant_state, com.GetInputPort("plant_state"))
    builder.Connect(x_d, com.GetInputPort("x_d"))
    return com
