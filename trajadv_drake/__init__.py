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

# Each name's module (``module:name`` where the name there differs), imported
# on first use (``ta.simulate`` or ``from trajadv_drake import simulate``):
# ``import trajadv_drake.apps.cli`` loads no Drake, so that the command line
# sets its signal handlers at once.
_EXPORTS = {
    "AddHuman": "world.human", "Push": "world.human",
    "AddTrajectoryAdvancement": "method.trajectory_advancement",
    "TrajectoryAdvancement": "method.trajectory_advancement",
    "Advancement": "method.core.advancement",
    "LAWS": "method.core.laws", "Law": "method.core.laws", "register": "method.core.laws",
    "register_law": "method.core.laws:register",
    "advancement_rate": "method.core.laws",
    "Classifier": "method.core.classifier", "classify": "method.core.classifier",
    # Through choices, whose import adds the built-in controllers' sections
    # (controller.impedance, controller.deformation) to Gains.
    "Config": "method.controllers.choices", "Gains": "method.controllers.choices",
    "Controller": "method.controllers.controller",
    "CONTROLLERS": "method.controllers.choices", "ControllerChoice": "method.controllers.choices",
    "register_controller": "method.controllers.choices",
    "TaskSpaceChoice": "method.controllers.choices",
    "AddedController": "method.controllers.choices", "Wiring": "method.controllers.choices",
    "DeformationImpedance": "method.controllers.choices",
    "FeedbackLinearization": "method.controllers.choices",
    "Impedance": "method.controllers.choices",
    "PathPoint": "method.core.path", "ReferencePath": "method.core.path",
    "Sinusoid": "method.core.path", "ViaPoints": "method.core.path",
    "Reference": "method.core.reference",
    "Task": "method.tasks.task", "TaskTerms": "method.tasks.task",
    "setting": "common.settings",
    "FrameTask": "method.tasks.frame_task", "TaskSpace": "method.tasks.task_space",
    "CoMTask": "method.tasks.com_task", "MinimumJerk": "method.core.minimum_jerk",
    "RobotEntry": "robots.registry", "register_robot": "robots.registry",
    "ROBOTS": "robots.registry", "World": "world.world", "Columns": "world.world",
    "MomentumBased": "method.whole_body.momentum_choice",
    "WholeBody": "method.whole_body.momentum_choice",
    "build_closed_loop": "runs.closed_loop", "simulate": "runs.closed_loop",
    "RunLog": "runs.run_log",
    "Scenario": "runs.scenario", "ScenarioError": "runs.scenario",
    "load_scenario": "runs.scenario",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    if name not in _EXPORTS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    import importlib

    module, _, own = _EXPORTS[name].partition(":")
    value = getattr(importlib.import_module(f".{module}", __name__), own or name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))
