"""``recording.html`` of a stand-up (``model.robot: icub``): the run, drawn as it runs.

The stand-up is simulated with its Meshcat scene (``world.standup_scene``:
the robot on its seat, the CoM and its reference, the contact forces) on a
Meshcat of its own (an ephemeral localhost port nothing connects to), which
records every frame; ``StaticHtml`` saves the scene, the meshes, the
animation and Meshcat's script in one file that opens from disk with no
network. The visualizers only publish, so the run is the one without them.
"""

from __future__ import annotations

from pathlib import Path

from ..runs import standup_log
from ..runs.scenario import Scenario
from ..runs.standup_run import StandupRun, build, finished
from ..world.scene import new_meshcat
from .recording import FILE


def standup_with_recording(scenario: Scenario) -> tuple[StandupRun, str]:
    """The scenario's stand-up and its recording as a self-contained HTML page."""
    meshcat = new_meshcat(0)
    built = build(scenario, meshcat=meshcat)
    meshcat.StartRecording(set_visualizations_while_recording=False)
    log = standup_log.simulate(built, scenario.duration)
    meshcat.StopRecording()
    meshcat.PublishRecording()
    return finished(scenario, built, log), meshcat.StaticHtml()


def write_standup_recording(html: str, folder: Path) -> Path:
    """Writes ``folder/recording.html``."""
    path = Path(folder) / FILE
    path.write_text(html)
    return path
