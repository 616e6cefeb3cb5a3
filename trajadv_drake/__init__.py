"""Trajectory advancement during physical human-robot collaboration, in Drake.

Tirupachuri, Nava, Rapetti, Latella, Pucci, "Trajectory Advancement during
Human-Robot Collaboration", IEEE RO-MAN 2019.

The method on any plant and task frame::

    import trajadv_drake as ta
    method = ta.AddTrajectoryAdvancement(builder, plant=plant, frame=frame,
                                         path=ta.Sinusoid(...))

and the paper's iCub experiment: ``ta.simulate(ta.load_scenario(...))``.

The package's folders are its layers, each importing only those below it:
``common``, ``method`` (the paper's method, generic), ``world`` (the
experiment's blocks), ``robots`` (iCub), ``runs`` (a scenario to its log),
``studies`` and ``sweeps`` (many runs), ``apps`` (the programs).
"""

__version__ = "0.2.0"

from .method.advancement import Advancement, advancement_rate
from .method.classifier import Classifier, classify
from .method.config import Config, Gains
from .method.controller import Controller
from .method.path import PathPoint, ReferencePath, Sinusoid, ViaPoints
from .method.reference import Reference
from .method.task_space import TaskSpace, TaskTerms
from .method.trajectory_advancement import AddTrajectoryAdvancement, TrajectoryAdvancement
from .runs.closed_loop import build_closed_loop, simulate
from .runs.run_log import RunLog
from .runs.scenario import Scenario, ScenarioError, load_scenario
from .world.human import AddHuman, Push

__all__ = [
    "AddHuman", "AddTrajectoryAdvancement", "Advancement", "Classifier", "Config",
    "Controller", "Gains", "PathPoint", "Push", "Reference", "ReferencePath", "RunLog",
    "Scenario", "ScenarioError", "Sinusoid", "TaskSpace", "TaskTerms",
    "TrajectoryAdvancement", "ViaPoints", "advancement_rate", "build_closed_loop",
    "classify", "load_scenario", "simulate",
]
