"""A helper at the stand-up's hands from the ``trajadv live`` page.

``build_live(scenario, meshcat)`` is the scenario's stand-up (as
``standup_run.build``) with a scripted helper at the hands even when the
scenario has none (no pushes yet; the hands' sensor is the scenario's), so
that the page can add pulls. ``PageHelp`` puts the buttons on the page:

- ``HELP_BUTTON``: a pull of ``HELP_FORCE`` (both hands together, half each,
  world: forward and up, the study's ``help``) for ``PULL_DURATION`` s from
  the session's current time, ``sin^2`` as a scenario's ``wrenches``;
- ``OPPOSE_BUTTON``: the same pull reversed.

Each pull is added to the helper's pushes in the Context
(``Human.set_pushes``), the block the scenario's ``wrenches`` drive, so a
pull from the page at ``t`` is the scripted run with a ``wrenches`` entry
starting at ``t``. With ``human.model: spring`` the person is the spring
and the page has no buttons.
"""

from __future__ import annotations

import sys

from ..common.spatial import paper_to_drake
from ..robots.icub_standup import Phases
from ..runs import standup
from ..runs.scenario import Scenario, WrenchPulse, method_config
from ..runs.standup_help import Help
from ..runs.standup_run import help_of
from ..runs.station import pushes
from ..world.human import Human

HELP_BUTTON = "Help (pull the hands forward and up)"
OPPOSE_BUTTON = "Oppose (pull the hands back and down)"
HELP_FORCE = (20.0, 0.0, 20.0)  # N, world, both hands together
PULL_DURATION = 3.0  # s
PULLS = {HELP_BUTTON: HELP_FORCE, OPPOSE_BUTTON: tuple(-f for f in HELP_FORCE)}


def page_help(scenario: Scenario) -> Help:
    """The scenario's helper, or a scripted one with no pushes yet."""
    help = help_of(scenario)
    if help is not None:
        return help
    sensor = scenario.sensor
    return Help(pushes=[], ideal=sensor.kind == "ideal",
                noise_std=paper_to_drake(sensor.noise_std), bias=paper_to_drake(sensor.bias),
                cutoff=sensor.cutoff, dropouts=list(sensor.dropouts))


def build_live(scenario: Scenario, meshcat=None) -> standup.Standup:
    """The scenario's stand-up with ``page_help``'s helper (drawn on ``meshcat``)."""
    s = scenario.standup
    return standup.build_standup(
        s.seat_height, phases=Phases.of(s.start, s.rise_time),
        control_period=scenario.control_period,
        reflected_inertia=s.reflected_inertia, time_step=scenario.plant_time_step,
        config=method_config(scenario), help=page_help(scenario),
        advances=scenario.controller.mode != "time", meshcat=meshcat)


class PageHelp:
    """The page's pull buttons on ``meshcat`` for the scripted ``human`` of a stand-up.

    ``pulls`` is the ``(start, force)`` of each pull so far (force: both
    hands together, world, N).
    """

    def __init__(self, meshcat, human: Human, human_context):
        self.meshcat, self._human, self._context = meshcat, human, human_context
        for name in PULLS:
            meshcat.AddButton(name)
        self._clicks = dict.fromkeys(PULLS, 0)
        self.pulls: list[tuple[float, list[float]]] = []

    @classmethod
    def of(cls, built: standup.Standup, root_context, meshcat) -> PageHelp | None:
        """The buttons for ``built``'s helper, None if it is not scripted."""
        human = built.help.human if built.help is not None else None
        if not isinstance(human, Human):
            return None
        return cls(meshcat, human, human.GetMyMutableContextFromRoot(root_context))

    def pull(self, force, start: float) -> None:
        """Adds a ``PULL_DURATION`` s pull of ``force`` (N, world) from ``start``."""
        pulse = WrenchPulse(start=start, duration=PULL_DURATION,
                            wrench=[float(f) for f in force] + [0.0, 0.0, 0.0])
        self._human.set_pushes(self._context, (
            *self._human.pushes(self._context), *pushes([pulse])))
        self.pulls.append((start, pulse.wrench[:3]))

    def read_page(self, t: float, *, report=sys.stdout) -> int:
        """Takes the page's new clicks as pulls from ``t``; how many."""
        new = 0
        for name, force in PULLS.items():
            clicks = self.meshcat.GetButtonClicks(name)
            for _ in range(clicks - self._clicks[name]):
                self.pull(force, t)
                print(f"trajadv live: {name.split(' ')[0].lower()} pull [{force[0]:g}, "
                      f"{force[1]:g}, {force[2]:g}] N on the hands from t = {t:.2f} s "
                      f"for {PULL_DURATION:g} s", file=report, flush=True)
            new += clicks - self._clicks[name]
            self._clicks[name] = clicks
        return new
