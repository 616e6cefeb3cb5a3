"""Trajectory advancement during physical human-robot collaboration, in Drake.

Tirupachuri, Nava, Rapetti, Latella, Pucci, "Trajectory Advancement during
Human-Robot Collaboration", IEEE RO-MAN 2019.

The method on any plant and task frame::

    import trajadv_drake as ta
    method = ta.AddTrajectoryAdvancement(builder, plant=plant, frame=frame,
                                         path=ta.Sinusoid(...))

and the paper's iCub experiment: ``ta.simulate(ta.load_scenario(...))``.
"""

__version__ = "0.2.0"

from .advancement import Advancement, advancement_rate
from .classifier import Classifier, classify
from .config import Config, Gains
from .controller import Controller
from .method import AddTrajectoryAdvancement, TrajectoryAdvancement
from .path import PathPoint, ReferencePath, Sinusoid, ViaPoints
from .reference import Reference
from .run_log import RunLog
from .scenario import Scenario, ScenarioError, load_scenario
from .simulation import build_closed_loop, simulate
from .task_space import TaskSpace, TaskTerms

__all__ = [
    "AddTrajectoryAdvancement", "Advancement", "Classifier", "Config",
    "Controller", "Gains", "PathPoint", "Reference", "ReferencePath", "RunLog",
    "Scenario", "ScenarioError", "Sinusoid", "TaskSpace", "TaskTerms",
    "TrajectoryAdvancement", "ViaPoints", "advancement_rate", "build_closed_loop",
    "classify", "load_scenario", "simulate",
]
