"""The interaction drawn in Meshcat: the human's push, the correction, the lead.

Beside the leg (Drake's ``MeshcatVisualizer``, illustration geometry), the
scene shows, in the world frame ``A`` (x forward, y left, z up; Meshcat's
own axes at the pelvis):

- the human's force at the foot as a magenta arrow whose tip touches the foot
  origin (it pushes there), ``FORCE_SCALE`` m per N;
- the classifier's correction (``alpha xdot_d / ||xdot_d||``, the
  acceleration of eq. control-objective-updated) as a green arrow from the
  foot origin, ``CORRECTION_SCALE`` m per m/s^2;
- the reference ``x_d(psi)`` as a blue sphere and ``x_d(t)``, where it
  would be with ``psi = t``, as an orange sphere: their distance along the
  path is the lead that the human gave;
- the path as a dark line and the pole that holds the pelvis.

``InteractionScene`` draws one frame (live, or into a recording at a given
time); ``InteractionVisualizer`` is the LeafSystem that draws from the
closed loop's ports at ``PUBLISH_PERIOD``; ``AddInteractionVisualization``
adds it and the leg's ``MeshcatVisualizer`` to a diagram; ``new_meshcat``
starts a Meshcat server on localhost.
"""

from __future__ import annotations

import logging

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import (Cylinder, Meshcat, MeshcatCone, MeshcatParams,
                              MeshcatVisualizer, MeshcatVisualizerParams,
                              Rgba, Role, Sphere)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import DiagramBuilder, LeafSystem, OutputPort

from .path import ReferencePath

PUBLISH_PERIOD = 1.0 / 30.0  # s: the arrows, markers and leg in the page
FORCE_SCALE = 0.02  # m per N: a 10 N push is 20 cm long
CORRECTION_SCALE = 0.03  # m per m/s^2
FORCE_RGBA = Rgba(0.85, 0.0, 0.85, 1.0)  # magenta (the leg is red and white)
CORRECTION_RGBA = Rgba(0.1, 0.75, 0.2, 1.0)  # green
X_D_PSI_RGBA = Rgba(0.15, 0.35, 1.0, 1.0)  # blue
X_D_T_RGBA = Rgba(1.0, 0.55, 0.0, 0.8)  # orange
PATH_RGBA = Rgba(0.1, 0.1, 0.1, 1.0)
POLE_RGBA = Rgba(0.55, 0.55, 0.6, 1.0)
PREFIX = "/trajadv"
LEG_ALPHA = 0.5  # the leg's opacity, so that what is at the foot origin shows
MARKER_RADIUS = 0.015  # m
SHAFT_RADIUS = 0.006  # m
HEAD_LENGTH, HEAD_RADIUS = 0.03, 0.015  # m
SHORTEST_ARROW = 1e-3  # m: shorter arrows are hidden
# The pole (drawn only): a post behind the leg, from the floor to above the
# pelvis, and an arm at the pelvis' height that holds it.
POLE_X, POLE_RADIUS, POLE_TOP, ARM_END = -0.3, 0.02, 0.15, -0.05  # m
FLOOR_BELOW_FOOT = 0.1  # m: the floor (Meshcat's grid) under the foot's home
# The camera looks at the leg from its right (-y), a little ahead and above.
CAMERA = (np.array([0.25, -0.62, -0.2]), np.array([0.0, -0.1, -0.33]))


def new_meshcat(port: int | None = None) -> Meshcat:
    """A Meshcat server on localhost (``port`` None: the first free from 7000;
    0: any free port), without Drake's line announcing it."""
    params = MeshcatParams(host="localhost")
    if port is not None:
        params.port = port
    logger = logging.getLogger("drake")
    level = logger.level
    logger.setLevel(logging.WARNING)
    try:
        return Meshcat(params)
    finally:
        logger.setLevel(level)


class InteractionScene:
    """The interaction's objects on ``meshcat``, drawn one frame at a time."""

    def __init__(self, meshcat: Meshcat, path: ReferencePath, *, span: float,
                 foot_home: np.ndarray):
        """``span``: the psi range of the path to draw (s, from 0);
        ``foot_home``: the foot origin at home (the floor goes below it)."""
        self.meshcat = meshcat
        for name, rgba in (("force", FORCE_RGBA),
                           ("correction", CORRECTION_RGBA)):
            arrow = f"{PREFIX}/{name}"
            meshcat.SetObject(f"{arrow}/length/shaft", Cylinder(SHAFT_RADIUS, 1.0),
                              rgba)
            meshcat.SetTransform(f"{arrow}/length/shaft",
                                 RigidTransform([0.0, 0.0, 0.5]))
            meshcat.SetObject(f"{arrow}/head", MeshcatCone(
                HEAD_LENGTH, HEAD_RADIUS, HEAD_RADIUS), rgba)
            meshcat.SetProperty(arrow, "visible", False)
        for name, rgba in (("x_d_psi", X_D_PSI_RGBA), ("x_d_t", X_D_T_RGBA)):
            meshcat.SetObject(f"{PREFIX}/{name}", Sphere(MARKER_RADIUS), rgba)
        line = np.array([path.evaluate(s).position
                         for s in np.linspace(0.0, span, 101)]).T
        meshcat.SetLine(f"{PREFIX}/path", line, 2.0, PATH_RGBA)
        # Drawn over the leg (they are at the foot origin, inside its mesh):
        # after the leg's see-through pass, without the depth test.
        for part in ("force/length/shaft", "force/head", "correction/length/shaft",
                     "correction/head", "x_d_psi", "x_d_t", "path"):
            shape = f"{PREFIX}/{part}/<object>"
            meshcat.SetProperty(shape, "material.transparent", True)
            meshcat.SetProperty(shape, "material.depthTest", False)
            meshcat.SetProperty(shape, "renderOrder", 1.0)
        floor = foot_home[2] - FLOOR_BELOW_FOOT
        meshcat.SetObject(f"{PREFIX}/pole/post", Cylinder(
            POLE_RADIUS, POLE_TOP - floor), POLE_RGBA)
        meshcat.SetTransform(f"{PREFIX}/pole/post", RigidTransform(
            [POLE_X, 0.0, 0.5 * (POLE_TOP + floor)]))
        meshcat.SetObject(f"{PREFIX}/pole/arm", Cylinder(
            POLE_RADIUS, ARM_END - POLE_X), POLE_RGBA)
        meshcat.SetTransform(f"{PREFIX}/pole/arm", RigidTransform(
            RotationMatrix.MakeYRotation(np.pi / 2), [0.5 * (POLE_X + ARM_END),
                                                      0.0, 0.0]))
        meshcat.SetTransform("/Grid", RigidTransform([0.0, 0.0, floor]))
        meshcat.SetCameraPose(*CAMERA)

    def draw(self, *, foot: np.ndarray, force: np.ndarray,
             correction: np.ndarray, x_d_psi: np.ndarray, x_d_t: np.ndarray,
             time_in_recording: float | None = None) -> None:
        """One frame: 3-vectors in world, ``force`` in N, ``correction`` in m/s^2."""
        self._arrow("force", foot, force * FORCE_SCALE, tip_at_point=True,
                    time=time_in_recording)
        self._arrow("correction", foot, correction * CORRECTION_SCALE,
                    tip_at_point=False, time=time_in_recording)
        for name, position in (("x_d_psi", x_d_psi), ("x_d_t", x_d_t)):
            self.meshcat.SetTransform(f"{PREFIX}/{name}",
                                      RigidTransform(position), time_in_recording)

    def _arrow(self, name, point, vector, *, tip_at_point: bool, time) -> None:
        arrow = f"{PREFIX}/{name}"
        length = float(np.linalg.norm(vector))
        visible = length >= SHORTEST_ARROW
        self.meshcat.SetProperty(arrow, "visible", visible, time)
        if not visible:
            return
        direction = vector / length
        tail = point - vector if tip_at_point else point
        self.meshcat.SetTransform(arrow, RigidTransform(
            RotationMatrix.MakeFromOneVector(direction, 2), tail), time)
        shaft = max(length - HEAD_LENGTH, SHORTEST_ARROW)
        self.meshcat.SetProperty(f"{arrow}/length", "scale", [1.0, 1.0, shaft],
                                 time)
        # The cone's apex is at its origin: turned to point along +z, at the tip.
        self.meshcat.SetTransform(f"{arrow}/head", RigidTransform(
            RotationMatrix.MakeXRotation(np.pi), [0.0, 0.0, length]), time)


class InteractionVisualizer(LeafSystem):
    """Draws the interaction (``InteractionScene``) every ``PUBLISH_PERIOD``.

    ``body_poses`` is the plant's output; ``psi`` (1) the advancement's
    output; ``wrench`` (6, the human's ground truth) and ``correction``
    (6, the classifier's) are Drake order ``[angular; linear]``, of which the
    arrows show the linear parts. ``x_d(psi)`` and ``x_d(t)`` are the path at
    ``psi`` and at the context's time (eq. trajectory-first-derivative's
    ``x_d``). It publishes only: nothing in the closed loop reads it.

    .. pydrake_system::

        name: interaction_visualizer
        input_ports:
        - body_poses
        - psi
        - wrench
        - correction
    """

    def __init__(self, scene: InteractionScene, path: ReferencePath, *,
                 foot_index: int, period: float = PUBLISH_PERIOD):
        super().__init__()
        self._scene, self._path, self._foot = scene, path, int(foot_index)
        self._poses = self.DeclareAbstractInputPort(
            "body_poses", AbstractValue.Make([RigidTransform()]))
        self._psi = self.DeclareVectorInputPort("psi", 1)
        self._wrench = self.DeclareVectorInputPort("wrench", 6)
        self._correction = self.DeclareVectorInputPort("correction", 6)
        self.DeclareInitializationPublishEvent(self._publish)
        self.DeclarePeriodicPublishEvent(period, 0.0, self._publish)

    def _publish(self, context):
        t = context.get_time()
        foot = self._poses.Eval(context)[self._foot].translation()
        self._scene.draw(
            foot=foot, force=self._wrench.Eval(context)[3:],
            correction=self._correction.Eval(context)[3:],
            x_d_psi=self._path.evaluate(self._psi.Eval(context)[0]).position,
            x_d_t=self._path.evaluate(t).position)


def AddLegVisualizer(builder: DiagramBuilder, meshcat: Meshcat, *,
                     publish_period: float = PUBLISH_PERIOD) -> MeshcatVisualizer:
    """The leg's meshes (illustration geometry of the builder's scene graph)."""
    scene_graph = builder.GetSubsystemByName("scene_graph")
    return MeshcatVisualizer.AddToBuilder(
        builder, scene_graph, meshcat, MeshcatVisualizerParams(
            role=Role.kIllustration, prefix="illustration",
            publish_period=publish_period, enable_alpha_slider=True,
            initial_alpha_slider_value=LEG_ALPHA))


def AddInteractionVisualization(builder: DiagramBuilder, meshcat: Meshcat, *,
                                plant: MultibodyPlant, foot_index: int,
                                path: ReferencePath, span: float,
                                psi: OutputPort,
                                wrench: OutputPort, correction: OutputPort
                                ) -> InteractionVisualizer:
    """Adds the leg's visualizer and the interaction's, connected."""
    AddLegVisualizer(builder, meshcat)
    home = plant.CreateDefaultContext()
    foot_home = plant.get_body(foot_index).EvalPoseInWorld(home).translation()
    scene = InteractionScene(meshcat, path, span=span, foot_home=foot_home)
    system = builder.AddNamedSystem("interaction_visualizer", InteractionVisualizer(
        scene, path, foot_index=foot_index))
    builder.Connect(plant.get_body_poses_output_port(),
                    system.GetInputPort("body_poses"))
    for name, port in (("psi", psi), ("wrench", wrench),
                       ("correction", correction)):
        builder.Connect(port, system.GetInputPort(name))
    return system
