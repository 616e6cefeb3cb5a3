"""What the ``trajadv live`` page offers for each robot's scene (``RobotEntry.scene``).

``PushControls`` (``interaction``): sliders ``fx (N)``, ``fy (N)``, ``fz (N)``
and a ``Push`` button: each click adds a ``PUSH_DURATION`` s ``sin^2`` push
of that force at the task frame to the human's pushes (``Human.set_pushes``,
the block whose wrench ``human_hold`` holds and the plant feels), starting
at the next look at the page.

``PullControls`` (``standup``): ``HELP_BUTTON`` adds a pull of ``HELP_FORCE``
(both hands together, half each, world: forward and up, the study's
``help``) for ``PULL_DURATION`` s from the session's current time, ``sin^2``
as a scenario's ``wrenches``; ``OPPOSE_BUTTON`` the same pull reversed. The
hands are never pulled harder than ``icub_standup.MAX_HELP``, the most a
helper may pull (a scenario's wrench above it is refused): a click whose
pull, with the peaks of the helper's pushes acting at once with it
(``human.peak_during``: the scenario's and the page's, Help and Oppose
alike), would add to more than ``MAX_HELP`` is not added, and the line the
click prints says so. With ``human.model: spring`` the person is the spring
and the page has no pull buttons. ``ReseatButton`` (every stand-up, a spring
person's too): ``RESEAT_BUTTON`` seats the robot again and restarts the
stand-up from t = 0 (``LiveSession.reseat``). ``StandupEvents`` reports one
rise's seat-off and the moment the robot stands, the rise's number from the
second rise on.

Each pull or push is added to the human's pushes in the Context, so one
from the page at ``t`` is the scripted run with a ``wrenches`` entry
starting at ``t``.
"""

from __future__ import annotations

import sys

import numpy as np

from ..robots.icub_standup import MAX_HELP
from ..robots.icub_standup_verdict import STAND_TOL
from ..runs.scenario import WrenchPulse
from ..world.human import Human, peak_during, pushes

FORCE_SLIDERS = ("fx (N)", "fy (N)", "fz (N)")
FORCE_LIMIT, FORCE_STEP = 30.0, 0.5  # N
PUSH_BUTTON = "Push"
PUSH_DURATION = 0.75  # s, as Table I's pushes
HELP_BUTTON = "Help (pull the hands forward and up)"
OPPOSE_BUTTON = "Oppose (pull the hands back and down)"
HELP_FORCE = (20.0, 0.0, 20.0)  # N, world, both hands together
PULL_DURATION = 3.0  # s
PULLS = {HELP_BUTTON: HELP_FORCE, OPPOSE_BUTTON: tuple(-f for f in HELP_FORCE)}
RESEAT_BUTTON = "Sit down and stand up again"


def _add(human: Human, context, start: float, duration: float, force) -> None:
    pulse = WrenchPulse(start=start, duration=duration,
                        wrench=[float(f) for f in force] + [0.0, 0.0, 0.0])
    human.set_pushes(context, (*human.pushes(context), *pushes([pulse])))


class PushControls:
    """The force sliders and the Push button; ``added``: ``(start, force)`` so far."""

    def __init__(self, meshcat, human: Human, human_context):
        self.meshcat, self._human, self._context = meshcat, human, human_context
        for name in FORCE_SLIDERS:
            meshcat.AddSlider(name, -FORCE_LIMIT, FORCE_LIMIT, FORCE_STEP, 0.0)
        meshcat.AddButton(PUSH_BUTTON)
        self._clicks = 0
        self.added: list[tuple[float, list[float]]] = []

    def add(self, force, start: float) -> None:
        """Adds a ``PUSH_DURATION`` s push of ``force`` (N, world) from ``start``."""
        _add(self._human, self._context, start, PUSH_DURATION, force)
        self.added.append((start, [float(f) for f in force]))

    def read_page(self, t: float, *, report=sys.stdout) -> int:
        """Takes the page's new Push clicks as pushes from ``t``; how many."""
        clicks = self.meshcat.GetButtonClicks(PUSH_BUTTON)
        for _ in range(clicks - self._clicks):
            self.add([self.meshcat.GetSliderValue(n) for n in FORCE_SLIDERS], t)
            start, force = self.added[-1]
            print(f"trajadv live: push [{force[0]:g}, {force[1]:g}, {force[2]:g}]"
                  f" N from t = {start:.2f} s", file=report, flush=True)
        new, self._clicks = clicks - self._clicks, clicks
        return new


class PullControls:
    """The Help and Oppose buttons; ``added``: ``(start, force)`` of the
    pulls so far in this rise (force: both hands together, world, N; a
    reseat empties it, as it does the person's pulls)."""

    def __init__(self, meshcat, human: Human, human_context):
        self.meshcat, self._human, self._context = meshcat, human, human_context
        for name in PULLS:
            meshcat.AddButton(name)
        self._clicks = dict.fromkeys(PULLS, 0)
        self.added: list[tuple[float, list[float]]] = []

    def add(self, force, start: float) -> float:
        """Adds a ``PULL_DURATION`` s pull of ``force`` (N, world) from
        ``start`` unless, with the peaks of the pushes it overlaps, it would
        pull more than ``MAX_HELP``; that total (N)."""
        force = [float(f) for f in force]
        total = peak_during([(p.start, p.duration, p.wrench[3:])
                             for p in self._human.pushes(self._context)]
                            + [(start, PULL_DURATION, force)], start, PULL_DURATION)
        if total <= MAX_HELP:
            _add(self._human, self._context, start, PULL_DURATION, force)
            self.added.append((start, force))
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
                total = self.add(force, t)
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


class ReseatButton:
    """The stand-up's ``RESEAT_BUTTON``; ``clicked()``: whether it was clicked
    since the last look (clicks between two looks are one reseat)."""

    def __init__(self, meshcat):
        self.meshcat = meshcat
        meshcat.AddButton(RESEAT_BUTTON)
        self._clicks = 0

    def clicked(self) -> bool:
        clicks = self.meshcat.GetButtonClicks(RESEAT_BUTTON)
        new, self._clicks = clicks > self._clicks, clicks
        return new


class StandupEvents:
    """Reports the seat-off and the standing of one rise (``rise``: its number,
    from 1) of a stand-up's loop, each once; ``events``: ``(t, what)``."""

    def __init__(self, loop, root_context, rise: int = 1):
        self._loop, self._root, self.rise = loop, root_context, rise
        self._plan = loop.station.world.parts["plan"]
        self._plant_context = loop.plant.GetMyContextFromRoot(root_context)
        self._seat_off = loop.method.logged_outputs["seat_release"]
        self.events: list[tuple[float, str]] = []
        self._stood = False

    def report(self, report) -> None:
        t = self._root.get_time()
        off = float(self._seat_off.Eval(self._loop.method.diagram.GetMyContextFromRoot(
            self._root))[0])
        if off >= 0.0 and not any(what == "seat release" for _, what in self.events):
            self._event(off, "seat release", report)
        com = self._loop.plant.CalcCenterOfMassPositionInWorld(self._plant_context)
        if np.linalg.norm(com - self._plan.com_stand) <= STAND_TOL and not self._stood:
            self._event(t, f"standing (the CoM within {STAND_TOL * 1e3:g} mm of "
                        "the standing CoM)", report)
            self._stood = True

    def _event(self, t: float, what: str, report) -> None:
        self.events.append((t, what))
        # The first rise's lines as before any reseat; later ones say which rise.
        rise = f"rise {self.rise}: " if self.rise > 1 else ""
        print(f"trajadv live: {rise}{what} at t = {t:.2f} s", file=report, flush=True)
