"""A helper at the stand-up's hands from the ``trajadv live`` page.

The live stand-up is ``standup_run.build(scenario, meshcat,
scripted_help=True)``: a scripted helper at the hands even when the scenario
has none (no pushes yet; the hands' sensor is the scenario's), so that the
page can add pulls. ``PageHelp`` puts the buttons on the page:

- ``HELP_BUTTON``: a pull of ``HELP_FORCE`` (both hands together, half each,
  world: forward and up, the study's ``help``) for ``PULL_DURATION`` s from
  the session's current time, ``sin^2`` as a scenario's ``wrenches``;
- ``OPPOSE_BUTTON``: the same pull reversed.

Each pull is added to the helper's pushes in the Context
(``Human.set_pushes``), the block the scenario's ``wrenches`` drive, so a
pull from the page at ``t`` is the scripted run with a ``wrenches`` entry
starting at ``t``. With ``human.model: spring`` the person is the spring
and the page has no buttons.

The hands are never pulled harder than ``icub_standup.MAX_HELP``, the most a
helper may pull (a scenario's wrench above it is refused): a click whose
pull, with the peaks of the helper's pushes acting at once with it
(``human.peak_during``: the scenario's and the page's, Help and Oppose
alike), would add to more than ``MAX_HELP`` is not added, and the line the
click prints says so. The sum of the peaks bounds the total force at every
instant, so clicks in a row are refused a little before the pulls'
overlapping ``sin^2`` profiles would reach ``MAX_HELP``.
"""

from __future__ import annotations

import sys

from ..robots.icub_standup import MAX_HELP
from ..runs import standup
from ..runs.scenario import WrenchPulse
from ..runs.station import pushes
from ..world.human import Human, peak_during

HELP_BUTTON = "Help (pull the hands forward and up)"
OPPOSE_BUTTON = "Oppose (pull the hands back and down)"
HELP_FORCE = (20.0, 0.0, 20.0)  # N, world, both hands together
PULL_DURATION = 3.0  # s
PULLS = {HELP_BUTTON: HELP_FORCE, OPPOSE_BUTTON: tuple(-f for f in HELP_FORCE)}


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

    def pull(self, force, start: float) -> float:
        """Adds a ``PULL_DURATION`` s pull of ``force`` (N, world) from
        ``start`` unless, with the peaks of the pushes it overlaps, it would
        pull more than ``MAX_HELP``; that total (N)."""
        force = [float(f) for f in force]
        total = peak_during([(p.start, p.duration, p.wrench[3:])
                             for p in self._human.pushes(self._context)]
                            + [(start, PULL_DURATION, force)], start, PULL_DURATION)
        if total <= MAX_HELP:
            pulse = WrenchPulse(start=start, duration=PULL_DURATION,
                                wrench=force + [0.0, 0.0, 0.0])
            self._human.set_pushes(self._context, (
                *self._human.pushes(self._context), *pushes([pulse])))
            self.pulls.append((start, force))
        return total

    def read_page(self, t: float, *, report=sys.stdout) -> int:
        """Takes the page's new clicks as pulls from ``t`` (each added or
        refused, and reported); how many clicks."""
        new = 0
        for name, force in PULLS.items():
            clicks = self.meshcat.GetButtonClicks(name)
            what = (f"{name.split(' ')[0].lower()} pull [{force[0]:g}, {force[1]:g}, "
                    f"{force[2]:g}] N")
            for _ in range(clicks - self._clicks[name]):
                total = self.pull(force, t)
                if total <= MAX_HELP:
                    line = f"{what} on the hands from t = {t:.2f} s for {PULL_DURATION:g} s"
                else:
                    line = (f"{what} at t = {t:.2f} s not added: with the pulls acting "
                            f"with it, {total:.0f} N, more than the {MAX_HELP:g} N "
                            "a helper may pull")
                print(f"trajadv live: {line}", file=report, flush=True)
            new += clicks - self._clicks[name]
            self._clicks[name] = clicks
        return new
