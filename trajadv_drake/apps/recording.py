"""``recording.html``: a run's Meshcat recording, a page that plays it offline.

The recording is made from the run's log after the run, so the run itself
draws nothing and a pool of processes can record its runs. A station for
the run's scenario (``runs.station``, any robot) is set to each logged
sample, the robot's joints at the logged ``q`` and ``v`` and its actuation at
the logged ``tau``, on a Meshcat of its own (on an ephemeral localhost port,
which nothing connects to), every ``PUBLISH_PERIOD`` or so; with it what
the robot's entry says a viewer draws (``RobotEntry.scene``): for
``interaction``, the push, the correction and the reference at the task
frame (``world.scene``); for ``standup``, the CoM, its reference and the
contact forces (``world.standup_scene``). ``StaticHtml`` saves the scene,
the meshes, the animation and Meshcat's script in one file that opens from
disk with no network.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from pydrake.multibody.meshcat import ContactVisualizer, ContactVisualizerParams
from pydrake.systems.framework import DiagramBuilder

from ..runs.run_log import RunLog
from ..runs.scenario import path_span
from ..runs.station import AddStation
from ..world import standup_scene
from ..world.scene import PUBLISH_PERIOD, AddRobotVisualizer, InteractionScene, new_meshcat

FILE = "recording.html"


def _interaction(meshcat, station, log: RunLog):
    """The push, the correction and the reference at the task frame, per sample."""
    scenario, path = log.scenario, station.path
    X_WF = station.frame.CalcPoseInWorld(station.plant.CreateDefaultContext())
    scene = InteractionScene(meshcat, path, span=path_span(scenario.reference),
                             frame_home=X_WF.translation(), pole=station.entry.pole)

    def draw(k: int, t: float) -> None:
        scene.draw(origin=log["x"][k], force=log["wrench_applied"][k, :3],
                   correction=log["correction"][k, :3], x_d_psi=log["x_d"][k],
                   x_d_t=path.evaluate(t).position, time_in_recording=t)
    return draw


def _standup(meshcat, station, log: RunLog, builder: DiagramBuilder):
    """The CoM, its reference and the contact forces, per sample."""
    meshcat.SetCameraPose(standup_scene.CAMERA_TARGET + standup_scene.CAMERA_FROM_TARGET,
                          standup_scene.CAMERA_TARGET)
    ContactVisualizer.AddToBuilder(
        builder, station.port("contact_results"), station.port("query_object"), meshcat,
        ContactVisualizerParams(newtons_per_meter=standup_scene.NEWTONS_PER_METER,
                                radius=0.004, publish_period=PUBLISH_PERIOD))
    standup_scene.add_com_markers(meshcat)

    def draw(k: int, t: float) -> None:
        standup_scene.draw_com(meshcat, standup_scene.com_positions(
            log["com"][k], log["com_d"][k]), t)
    return draw


def recording_html(log: RunLog) -> str:
    """The run's recording as a self-contained HTML page."""
    scenario = log.scenario
    meshcat = new_meshcat(0)
    builder = DiagramBuilder()
    station = AddStation(builder, scenario)
    AddRobotVisualizer(builder, meshcat, query_object=station.port("query_object"))
    draw = (_standup(meshcat, station, log, builder) if station.entry.scene == "standup"
            else _interaction(meshcat, station, log))
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant = station.plant
    plant_context = plant.GetMyMutableContextFromRoot(context)
    actuation = station.port("actuation").FixValue(
        station.diagram.GetMyMutableContextFromRoot(context), np.zeros(plant.num_actuators()))
    t = log["t"]
    stride = max(1, round(PUBLISH_PERIOD / scenario.control_period))
    meshcat.StartRecording(frames_per_second=1.0 / (stride * scenario.control_period),
                           set_visualizations_while_recording=False)
    for k in range(0, len(t), stride):
        context.SetTime(t[k])
        plant.SetPositionsAndVelocities(plant_context, np.concatenate(
            [log["q"][k], log["v"][k]]))
        actuation.GetMutableData().set_value(log["tau"][k])
        diagram.ForcedPublish(context)
        draw(k, t[k])
    meshcat.StopRecording()
    meshcat.PublishRecording()
    return meshcat.StaticHtml()


def write_recording(log: RunLog, folder: Path) -> Path:
    """Writes ``folder/recording.html``."""
    path = Path(folder) / FILE
    path.write_text(recording_html(log))
    return path
