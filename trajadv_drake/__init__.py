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

from .method.advancement import Advancement
from .method.classifier import Classifier, classify
from .method.com_task import CoMTask
from .method.config import Config, Gains
from .method.controller import Controller
from .method.controllers import (
    CONTROLLERS,
    ControllerChoice,
    DeformationImpedance,
    FeedbackLinearization,
    Impedance,
)
from .method.frame_task import FrameTask
from .method.laws import LAWS, Law, advancement_rate, register
from .method.minimum_jerk import MinimumJerk
from .method.path import PathPoint, ReferencePath, Sinusoid, ViaPoints
from .method.reference import Reference
from .method.task import Task, TaskTerms
from .method.task_space import TaskSpace
from .method.trajectory_advancement import AddTrajectoryAdvancement, TrajectoryAdvancement
from .runs.closed_loop import build_closed_loop, simulate
from .runs.run_log import RunLog
from .runs.scenario import Scenario, ScenarioError, load_scenario
from .world.human import AddHuman, Push

__all__ = [
    "CONTROLLERS", "LAWS", "AddHuman", "AddTrajectoryAdvancement", "Advancement",
    "Classifier", "CoMTask", "Config", "Controller", "ControllerChoice", "DeformationImpedance",
    "FeedbackLinearization", "FrameTask", "Gains", "Impedance", "Law", "MinimumJerk", "PathPoint",
    "Push", "Reference", "ReferencePath", "RunLog", "Scenario", "ScenarioError",
    "Sinusoid", "Task", "TaskSpace", "TaskTerms", "TrajectoryAdvancement", "ViaPoints",
    "advancement_rate", "build_closed_loop", "classify", "load_scenario", "register",
    "simulate",
]
