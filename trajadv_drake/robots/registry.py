"""The robots a scenario names (``model.robot``): one ``RobotEntry`` each.

An entry declares everything the pipeline needs of its robot, so that no
code outside it tests a robot's name: its world (``add_world``: the plant,
the task, the human and the reading, ``world.world.World``; the station
builder ``runs.station.AddStation`` builds any entry's), its own scenario
section (``section``: a key and its dataclass, refused in any other
robot's scenario), the controllers it supports (``controllers``: a
scenario's ``controller.mode`` to a ``ControllerChoice`` of its world;
None: every registered one), its rules across the scenario's fields
(``check``), its default scenario (``default_scenario``, what ``trajadv``
runs of it where no file is given), what a viewer draws (``scene``) and
how ``trajadv model`` generates its model (``generate``).

``ROBOTS`` is the registry; ``register_robot`` adds a user's entry (from a
scenario's ``plugins:`` module), read when a scenario is validated.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from ..common.errors import InputError
from ..method.controllers.choices import CONTROLLERS, ControllerChoice
from ..method.core.config import add_section
from ..method.whole_body.momentum_choice import MomentumBased
from ..world.robot import Robot
from . import icub_arm, icub_leg, icub_standup, icub_standup_world, icub_whole_body
from .icub_model import SOURCE_ROBOT, Limb, generate
from .limb_world import add_limb_world
from .standup_config import StandupConfig


@dataclass(frozen=True)
class RobotEntry:
    """One robot of ``model.robot``; see the module docstring.

    ``add_world(builder, scenario, path_for)`` adds the robot's world for a
    scenario; ``path_for(X_WF)`` is the scenario's reference about a task
    frame's home pose, for a world whose task follows the scenario's path.
    ``check(scenario)``: why the scenario cannot run on this robot (one
    line naming the field), or None. ``scene``: what the live page, the
    recording and the figure draw of it: ``"interaction"`` (the task
    frame, its path and the human's push) or ``"standup"`` (the CoM, its
    reference, the contact forces).
    """

    name: str
    doc: str
    add_world: Callable
    section: tuple[str, type] | None = None
    controllers: dict[str, ControllerChoice] | None = None
    check: Callable | None = None
    default_scenario: str = "{}"
    scene: str = "interaction"
    # ``trajadv model``: writes the robot's model into a folder from an
    # icub-models robot (None: its default) and says what it wrote; None:
    # the robot has no model of the project's own.
    generate: Callable | None = None
    robot: Robot | None = None  # a fixed-base robot's description (``trajadv info``)
    pole: bool = False  # the viewer draws the pole its base is welded to
    # The scenario's keys (dotted) it does not use: refused in its
    # scenario and left out of the scenario a run writes.
    unused: tuple[str, ...] = ()
    # What else a run's diagram depends on than the scenario (a file's
    # size and time), as text; None: nothing.
    structure: Callable | None = None
    # Its runs share their push-free prefixes in sweeps (``runs.branching``);
    # False: each runs on its own.
    branches: bool = True
    # The defaults of a scenario's reference section for this robot, a path
    # within its reach from home; empty: the scenario's own (the paper's).
    reference: dict = field(default_factory=dict)

    def controller_names(self) -> tuple[str, ...]:
        """The ``controller.mode`` values this robot runs."""
        return tuple(self.controllers if self.controllers is not None else CONTROLLERS)

    def controller(self, mode: str) -> ControllerChoice:
        """The choice ``mode`` names for this robot; InputError naming both if none."""
        choices = self.controllers if self.controllers is not None else CONTROLLERS
        if mode not in choices:
            raise InputError(f"controller.mode must be {' or '.join(self.controller_names())} "
                             f"for model.robot: {self.name}, got {mode!r}")
        return choices[mode]


def _limb(robot: Robot):
    return lambda builder, scenario, path_for: add_limb_world(builder, scenario, robot,
                                                              path_for)


def _generate(limb: Limb):
    return lambda out, source: generate(out, limb, source or SOURCE_ROBOT)


URDF_KEYS = ("model.urdf", "model.base", "model.frame", "model.ft_joint")
VARIANT = "model.variant"  # the whole-body iCub's alone


def urdf_violation(scenario) -> str | None:
    """Why a ``model.robot: urdf`` scenario cannot run (one line naming the key), or None."""
    m = scenario.model
    if not (m.urdf and Path(m.urdf).is_file()):
        return f"model.urdf must be an existing URDF file, got {m.urdf!r}"
    for name in ("base", "frame"):
        if not getattr(m, name):
            return (f"model.{name} must name a frame of the URDF for model.robot: urdf, "
                    f"got {getattr(m, name)!r}")
    if not m.ft_joint and scenario.sensor.kind != "ideal":
        return (f"sensor.kind must be ideal when the URDF has no model.ft_joint, "
                f"got {scenario.sensor.kind!r}")
    return None


def urdf_structure(scenario) -> str:
    """The URDF file's size and time: a new file is a new diagram."""
    try:
        stat = Path(scenario.model.urdf).stat()
    except OSError:
        return ""  # the build names the missing file
    return f"# {stat.st_size} {stat.st_mtime_ns}"


def urdf_robot(model) -> Robot:
    """The robot of a scenario's ``model`` section for ``robot: urdf``."""
    return Robot(name=f"URDF {Path(model.urdf).name}", model_file=Path(model.urdf),
                 base=model.base, frame=model.frame, home=tuple(model.home),
                 ft_joint=model.ft_joint or None)


ROBOTS: dict[str, RobotEntry] = {}
# Called with each entry registered and removed: the scenario adds and
# removes its section (``runs.scenario``, a layer above, installs them).
_LISTENERS: list[Callable] = []
_REMOVERS: list[Callable] = []


def on_register(listener: Callable, removed: Callable | None = None) -> None:
    """Calls ``listener(entry)`` for each entry registered, those before
    included, and ``removed(entry)`` for each entry unregistered."""
    _LISTENERS.append(listener)
    if removed is not None:
        _REMOVERS.append(removed)
    for entry in ROBOTS.values():
        listener(entry)


def register_robot(entry: RobotEntry) -> RobotEntry:
    """Adds ``entry`` to ``ROBOTS`` under its name (a user's own robot): its
    controllers' sections to the gains, its own section to the scenario.

    InputError, one line, for a name that is no identifier or is another
    robot's, or a section key another robot has.
    """
    if not entry.name or not entry.name.isidentifier():
        raise InputError(f"a robot's name must be an identifier, got {entry.name!r}")
    if entry.name in ROBOTS and ROBOTS[entry.name] is not entry:
        raise InputError(f"robot {entry.name!r} is already registered")
    owner = sections().get(entry.section[0]) if entry.section else None
    if owner is not None and owner != entry.name:
        raise InputError(f"robot {entry.name!r}: the section {entry.section[0]!r} "
                         f"belongs to robot {owner!r}")
    for choice in (entry.controllers or {}).values():  # their sections, as registered ones'
        if choice.settings_type is not None:
            add_section(choice.settings_key, choice.settings_type)
    ROBOTS[entry.name] = entry
    for listener in _LISTENERS:
        listener(entry)
    return entry


def unregister_robot(name: str) -> None:
    """Removes the robot ``name`` and its section from the scenario."""
    if name not in ROBOTS:
        raise InputError(f"robot {name!r} is not registered")
    entry = ROBOTS.pop(name)
    for removed in _REMOVERS:
        removed(entry)


def robot_entry(name: str, key: str = "model.robot") -> RobotEntry:
    """The entry called ``name``; ``key`` names the input in the error."""
    if name not in ROBOTS:
        raise InputError(f"{key} must be one of {', '.join(ROBOTS)}, got {name!r}")
    return ROBOTS[name]


def sections() -> dict[str, str]:
    """Every entry's own scenario section: its key to the robot's name."""
    return {entry.section[0]: entry.name for entry in ROBOTS.values() if entry.section}


register_robot(RobotEntry(
    "leg", "iCub's right leg on its pole (the paper's)", _limb(icub_leg.ROBOT),
    generate=_generate(icub_leg.LIMB), robot=icub_leg.ROBOT, pole=True,
    unused=(*URDF_KEYS, VARIANT)))
# Along x the arm's hand reaches 2 cm from home at most (the sinusoid's 5 cm
# is out of reach at psi = 1 s); along y (left) it tracks 5 cm.
register_robot(RobotEntry(
    "arm", "iCub's right arm, its chest welded", _limb(icub_arm.ROBOT),
    generate=_generate(icub_arm.LIMB), robot=icub_arm.ROBOT, reference={"axis": "y"},
    unused=(*URDF_KEYS, VARIANT)))
register_robot(RobotEntry(
    "icub", "the whole-body iCub standing up from a seat (see standup)",
    icub_standup_world.add_standup_world,
    section=("standup", StandupConfig),
    controllers={"advancement": MomentumBased(corrects=True),
                 "time": MomentumBased(corrects=False)},
    check=icub_standup.scenario_violation,
    # Its task's path is the plan (the CoM's), its model the whole body's.
    unused=("reference", *URDF_KEYS, "model.home"),
    default_scenario=icub_standup.DEFAULT_SCENARIO, scene="standup", branches=False,
    generate=lambda out, source: icub_whole_body.generate(
        out, source or icub_whole_body.SOURCE_ROBOT)))
register_robot(RobotEntry(
    "urdf", "any URDF: model.urdf, model.base welded at the world's origin, "
    "model.frame the task frame",
    lambda builder, scenario, path_for: add_limb_world(
        builder, scenario, urdf_robot(scenario.model), path_for),
    check=urdf_violation, structure=urdf_structure, unused=(VARIANT,)))
