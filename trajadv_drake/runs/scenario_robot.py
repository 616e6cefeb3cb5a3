"""What of a scenario applies to its robot (``model.robot``'s ``RobotEntry``).

``check_sections`` refuses, in one line naming both, a robot's own section
in another robot's scenario and a key the robot or its controller does not
use; ``inapplicable`` lists those keys of a loaded scenario, which
``scenario.dump_scenario`` leaves out; ``section_hooks`` keeps each
registered robot's own section a key of the scenario.
"""

from __future__ import annotations

import dataclasses
import typing
from dataclasses import field

from ..common.settings import redefine
from ..robots import registry
from .scenario_yaml import ScenarioError, given


def check_sections(tree: dict, *, default_robot: str, default_mode: str) -> None:
    """A robot's own section in another robot's scenario is refused, naming
    both; so is a key the robot does not use (``inapplicable``)."""
    robot = (tree.get("model") or {}).get("robot", default_robot)
    for key, owner in registry.sections().items():
        if key in tree and owner != robot:
            raise ScenarioError(f"{key} is only for model.robot: {owner}; this "
                                f"scenario's model.robot is {robot}")
    entry = registry.ROBOTS.get(robot)
    if entry is None:
        return  # validate names the robot
    controller = tree.get("controller") or {}
    mode = controller.get("mode", default_mode)
    choice = entry.controller(mode) if mode in entry.controller_names() else None
    for key in entry.unused:
        if given(tree, key):
            raise ScenarioError(f"{key} does not apply to model.robot: {robot}")
    for key in controller:
        if choice is not None and not choice.applies(key):
            raise ScenarioError(f"controller.{key} does not apply to controller.mode "
                                f"{mode} of model.robot: {robot}")


def inapplicable(scenario) -> set[str]:
    """The dotted keys of ``scenario`` that its robot does not use: those its
    entry names (``RobotEntry.unused``) and the controller's settings its
    choice does not read (``ControllerChoice.applies``)."""
    entry = registry.ROBOTS.get(scenario.model.robot)
    if entry is None:
        return set()
    choice = entry.controller(scenario.controller.mode)
    return set(entry.unused) | {
        f"controller.{f.name}" for f in dataclasses.fields(scenario.controller)
        if not choice.applies(f.name)}


def section_hooks(scenario_type):
    """``(added, removed)`` for ``registry.on_register``: a registered robot's
    own section becomes a key of ``scenario_type`` (None but in its robot's
    scenarios), and leaves it when the robot is unregistered."""

    def added(entry: registry.RobotEntry) -> None:
        if entry.section is None:
            return
        key, schema = entry.section
        hints = typing.get_type_hints(scenario_type)
        if key in hints and _optional_section(hints[key]) is None:
            raise ScenarioError(f"robot {entry.name!r}: the section {key!r} is "
                                "already a key of the scenario")
        if key not in hints or _optional_section(hints[key]) is not schema:
            # New, or the same robot's module imported again (a new schema class).
            redefine(scenario_type, remove=(key,) if key in hints else (),
                     add={key: (schema | None, field(default=None))})

    def removed(entry: registry.RobotEntry) -> None:
        if entry.section is not None and entry.section[0] in typing.get_type_hints(
                scenario_type):
            redefine(scenario_type, remove=(entry.section[0],))

    return added, removed


def _optional_section(hint):
    return next(iter(set(typing.get_args(hint)) - {type(None)}), None)
