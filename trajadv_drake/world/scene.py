"""The interaction drawn in Meshcat: the human's push, the correction, the lead.

Beside the robot (Drake's ``MeshcatVisualizer``, illustration geometry,
see-through), the scene shows, in the world frame ``A`` (x forward, y left,
z up; Meshcat's own axes at its origin, iCub's pelvis):

- the human's force at the task frame (iCub's foot) as a magenta arrow whose
  tip touches the frame's origin (it pushes there), ``FORCE_SCALE`` m per N;
- the classifier's correction (``alpha xdot_d / ||xdot_d||``, the
  acceleration of eq. control-objective-updated) as a green arrow from the
  frame's origin, ``CORRECTION_SCALE`` m per m/s^2;
- the reference ``x_d(psi)`` as a blue sphere and ``x_d(t)``, where it
  would be with ``psi = t``, as an orange sphere: their distance along the
  path is the lead that the human gave;
- the path as a dark line, and for the leg the pole that holds its pelvis.

``InteractionScene`` draws one frame (live, or into a recording at a given
time); ``InteractionVisualizer`` is the LeafSystem that draws from the
closed loop's ports at ``PUBLISH_PERIOD``; ``AddInteractionVisualization``
adds it and the robot's ``MeshcatVisualizer`` to a diagram; ``new_meshcat``
starts a Meshcat server on localhost.
"""

from __future__ import annotations

import logging

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import (
    Cylinder,
    Meshcat,
    MeshcatCone,
    MeshcatParams,
    MeshcatVisualizer,
    MeshcatVisualizerParams,
    Rgba,
    Role,
    Sphere,
)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import Frame
from pydrake.systems.framework import DiagramBuilder, LeafSystem, OutputPort

from ..method.core.path import ReferencePath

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
ROBOT_ALPHA = 0.5  # the robot's opacity, so that what is at the frame shows
MARKER_RADIUS = 0.015  # m
SHAFT_RADIUS = 0.006  # m
HEAD_LENGTH, HEAD_RADIUS = 0.03, 0.015  # m
SHORTEST_ARROW = 1e-3  # m: shorter arrows are hidden
# The leg's pole (drawn only): a post behind the leg, from the floor to above
# the pelvis (the world origin), and an arm at the pelvis' height.
POLE_X, POLE_RADIUS, POLE_TOP, ARM_END = -0.3, 0.02, 0.15, -0.05  # m
FLOOR_BELOW_FRAME = 0.1  # m: the leg's floor (Meshcat's grid) under the foot
# The camera looks at the task frame's home from the robot's right (-y), a
# little ahead and above, at a point above it (for the leg: the knee).
CAMERA_TARGET_ABOVE = 0.25  # m
CAMERA_FROM_TARGET = np.array([0.25, -0.52, 0.13])  # m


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
                 frame_home: np.ndarray, pole: bool = False):
        """``span``: the psi range of the path to draw (s, from 0);
        ``frame_home``: the task frame's origin at home; ``pole``: draw the
        leg's pole, its floor below ``frame_home``."""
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
        # Drawn over the robot (they are at the task frame, inside its mesh):
        # after the robot's see-through pass, without the depth test.
        for part in ("force/length/shaft", "force/head", "correction/length/shaft",
                     "correction/head", "x_d_psi", "x_d_t", "path"):
            shape = f"{PREFIX}/{part}/<object>"
            meshcat.SetProperty(shape, "material.transparent", True)
            meshcat.SetProperty(shape, "material.depthTest", False)
            meshcat.SetProperty(shape, "renderOrder", 1.0)
        if pole:
            self._draw_pole(floor=frame_home[2] - FLOOR_BELOW_FRAME)
        target = frame_home + [0.0, 0.0, CAMERA_TARGET_ABOVE]
        meshcat.SetCameraPose(target + CAMERA_FROM_TARGET, target)

    def _draw_pole(self, *, floor: float) -> None:
        meshcat = self.meshcat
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

    def draw(self, *, origin: np.ndarray, force: np.ndarray,
             correction: np.ndarray, x_d_psi: np.ndarray, x_d_t: np.ndarray,
             time_in_recording: float | None = None) -> None:
        """One frame: 3-vectors in world (``origin``: the task frame's),
        ``force`` in N, ``correction`` in m/s^2."""
        self._arrow("force", origin, force * FORCE_SCALE, tip_at_point=True,
                    time=time_in_recording)
        self._arrow("correction", origin, correction * CORRECTION_SCALE,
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

    ``body_poses`` is the plant's output, from which the task frame's origin
    is taken; ``psi`` (1) the advancement's output; ``wrench`` (6, the
    human's ground truth) and ``correction`` (6, the classifier's) are Drake
    order ``[angular; linear]``, of which the arrows show the linear parts.
    ``x_d(psi)`` and ``x_d(t)`` are the path at ``psi`` and at the context's
    time (eq. trajectory-first-derivative's ``x_d``). It publishes only:
    nothing in the closed loop reads it.

    .. pydrake_system::

        name: interaction_visualizer
        input_ports:
        - body_poses
        - psi
        - wrench
        - correction
    """

    def __init__(self, scene: InteractionScene, path: ReferencePath, *,
                 frame: Frame, period: float = PUBLISH_PERIOD):
        super().__init__()
        self._scene, self._path = scene, path
        self._body = int(frame.body().index())
        self._p_BF = frame.GetFixedPoseInBodyFrame().translation()
        self._poses = self.DeclareAbstractInputPort(
            "body_poses", AbstractValue.Make([RigidTransform()]))
        self._psi = self.DeclareVectorInputPort("psi", 1)
        self._wrench = self.DeclareVectorInputPort("wrench", 6)
        self._correction = self.DeclareVectorInputPort("correction", 6)
        self.DeclareInitializationPublishEvent(self._publish)
        self.DeclarePeriodicPublishEvent(period, 0.0, self._publish)

    def _publish(self, context):
        t = context.get_time()
        origin = self._poses.Eval(context)[self._body] @ self._p_BF
        self._scene.draw(
            origin=origin, force=self._wrench.Eval(context)[3:],
            correction=self._correction.Eval(context)[3:],
            x_d_psi=self._path.evaluate(self._psi.Eval(context)[0]).position,
            x_d_t=self._path.evaluate(t).position)


def AddRobotVisualizer(builder: DiagramBuilder, meshcat: Meshcat, *,
                       query_object: OutputPort | None = None,
                       publish_period: float = PUBLISH_PERIOD) -> MeshcatVisualizer:
    """The robot's meshes (illustration geometry of a scene graph).

    ``query_object`` is a scene graph's query port; by default that of the
    builder's ``scene_graph``.
    """
    if query_object is None:
        query_object = builder.GetSubsystemByName("scene_graph").get_query_output_port()
    return MeshcatVisualizer.AddToBuilder(
        builder, query_object, meshcat, MeshcatVisualizerParams(
            role=Role.kIllustration, prefix="illustration",
            publish_period=publish_period, enable_alpha_slider=True,
            initial_alpha_slider_value=ROBOT_ALPHA))


def AddInteractionVisualization(builder: DiagramBuilder, meshcat: Meshcat, *,
                                plant: MultibodyPlant, frame: Frame,
                                path: ReferencePath, span: float, pole: bool,
                                query_object: OutputPort, body_poses: OutputPort,
                                psi: OutputPort, wrench: OutputPort,
                                correction: OutputPort) -> InteractionVisualizer:
    """Adds the robot's visualizer and the interaction's, connected.

    ``frame`` is the task frame of ``plant``, whose ``body_poses`` and scene
    graph's ``query_object`` are given as ports of ``builder``; ``wrench``
    is the human's (at the frame's origin); ``span`` and ``pole`` as
    ``InteractionScene``'s.
    """
    AddRobotVisualizer(builder, meshcat, query_object=query_object)
    home = frame.CalcPoseInWorld(plant.CreateDefaultContext()).translation()
    scene = InteractionScene(meshcat, path, span=span, frame_home=home, pole=pole)
    system = builder.AddNamedSystem("interaction_visualizer", InteractionVisualizer(
        scene, path, frame=frame))
    builder.Connect(body_poses, system.GetInputPort("body_poses"))
    for name, port in (("psi", psi), ("wrench", wrench),
                       ("correction", correction)):
        builder.Connect(port, system.GetInputPort(name))
    return system
