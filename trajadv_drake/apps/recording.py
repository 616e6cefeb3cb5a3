"""``recording.html``: a run's Meshcat recording, a page that plays it offline.

The recording is made from the run's log after the run, so the run itself
draws nothing and a pool of processes can record its runs: a Meshcat of its
own (on an ephemeral localhost port, which nothing connects to) records the
robot at the logged ``q`` and the interaction (``world.scene``) at the
logged force, correction and reference, every ``PUBLISH_PERIOD`` or so.
``StaticHtml`` saves the scene, the meshes, the animation and Meshcat's
script in one file that opens from disk with no network.
"""

from __future__ import annotations

from pathlib import Path

from pydrake.systems.framework import DiagramBuilder

from ..runs.run_log import RunLog
from ..runs.scenario import path_span, reference_path
from ..runs.station import scenario_robot
from ..world.robot import add_robot_plant, task_frame
from ..world.scene import (
    PUBLISH_PERIOD,
    AddRobotVisualizer,
    InteractionScene,
    new_meshcat,
)

FILE = "recording.html"


def recording_html(log: RunLog) -> str:
    """The run's recording as a self-contained HTML page."""
    scenario = log.scenario
    meshcat = new_meshcat(0)
    builder = DiagramBuilder()
    entry = scenario_robot(scenario.model)
    robot = entry.robot
    plant = add_robot_plant(builder, robot, time_step=scenario.plant_time_step,
                            home=tuple(scenario.model.home) or None)
    AddRobotVisualizer(builder, meshcat)
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    X_WF = task_frame(plant, robot).CalcPoseInWorld(plant_context)
    path = reference_path(scenario.reference, X_WF)
    scene = InteractionScene(meshcat, path, span=path_span(scenario.reference),
                             frame_home=X_WF.translation(),
                             pole=entry.pole)
    t = log["t"]
    stride = max(1, round(PUBLISH_PERIOD / scenario.control_period))
    meshcat.StartRecording(frames_per_second=1.0 / (stride * scenario.control_period),
                           set_visualizations_while_recording=False)
    for k in range(0, len(t), stride):
        context.SetTime(t[k])
        plant.SetPositions(plant_context, log["q"][k])
        diagram.ForcedPublish(context)
        scene.draw(origin=log["x"][k], force=log["wrench_applied"][k, :3],
                   correction=log["correction"][k, :3], x_d_psi=log["x_d"][k],
                   x_d_t=path.evaluate(t[k]).position, time_in_recording=t[k])
    meshcat.StopRecording()
    meshcat.PublishRecording()
    return meshcat.StaticHtml()


def write_recording(log: RunLog, folder: Path) -> Path:
    """Writes ``folder/recording.html``."""
    path = Path(folder) / FILE
    path.write_text(recording_html(log))
    return path
