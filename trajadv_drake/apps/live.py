"""``trajadv live``: the closed loop in real time in Meshcat, pushed from the page.

``LiveSession`` builds the scenario's closed loop (any robot) with what its
entry says a viewer draws (``RobotEntry.scene``: the interaction at the task
frame, ``world.scene``; or the stand-up's CoM and contact forces,
``world.standup_scene``) on a Meshcat, adds the page's controls for that
scene (``live_controls``: force sliders and a Push button at the task
frame; Help and Oppose pulls at a stand-up's hands) and either ``run``s the
Simulator at its real-time rate (1 for ``trajadv live``) until it is
stopped (the scenario's ``duration`` is not used; its scripted pushes still
happen), or, at rate 0, ``advance``s by a given simulated time when asked
(the browser tests), ``read_page`` taking the page's clicks in between:

- ``psi - t (s)``: a slider used as a read-only display of the lead;
- a stand-up's seat-off and standing are reported (``StandupEvents``);
- a stand-up's "Sit down and stand up again" (``ReseatButton``) seats the
  robot again and restarts the stand-up from t = 0 (``reseat``);
- falling behind real time is reported on stderr; Meshcat's own
  real-time-rate panel (``rtr%``) shows the rate in the page.

Meshcat must be used from the thread that made it: build and run a session
in one thread.
"""

from __future__ import annotations

import math
import sys
import threading
import time

from pydrake.geometry import Meshcat
from pydrake.systems.analysis import Simulator

from ..common.errors import InputError
from ..runs.closed_loop import build_closed_loop
from ..runs.reachability import check_scenario_reference
from ..runs.scenario import Scenario
from ..world.human import Human
from .live_controls import PullControls, PushControls, ReseatButton, StandupEvents

LEAD_DISPLAY = "psi - t (s)"
DISPLAY_LIMIT, DISPLAY_STEP = 1e6, 1e-3  # s
LOOK_PERIOD = 1.0 / 30.0  # s of simulated time between looks at the page, about
PACE_WINDOW = 2.0  # s of wall time over which the rate is measured
SLOW_RATE = 0.9  # below this real-time rate, say so


def run_paced(step, now, *, until: float, stop, warn, realtime_rate: float) -> None:
    """Calls ``step()`` until ``now()`` reaches ``until`` or ``stop`` is set;
    falling behind real time is a line on ``warn`` (only at a rate above 0)."""
    since = (time.monotonic(), now())
    while not stop.is_set() and now() < until:
        step()
        wall, sim = time.monotonic(), now()
        if sim < since[1]:  # the clock restarted (a reseat): a new window
            since = (wall, sim)
        if realtime_rate > 0 and wall - since[0] >= PACE_WINDOW:
            message = pace_warning(wall, sim, since=since)
            if message:
                print(message, file=warn, flush=True)
            since = (wall, sim)


def pace_warning(wall: float, sim: float, *, since: tuple[float, float]
                 ) -> str | None:
    """The behind-real-time message for the window from ``since`` (wall, sim)."""
    rate = (sim - since[1]) / (wall - since[0])
    if rate >= SLOW_RATE:
        return None
    return (f"trajadv live: behind real time: rate {rate:.2f} over the last "
            f"{wall - since[0]:.1f} s (t = {sim:.1f} s)")


class LiveSession:
    """A closed loop on ``meshcat``, initialized at t = 0 and ready to ``run``.

    ``latest`` is ``(t, psi)`` after the last step; ``controls`` the page's
    (``live_controls``; None for a spring person at a stand-up's hands) and
    ``events`` what was reported in this rise, ``(t, what)``, t from the
    rise's start; ``rises`` every rise's events, the first rise first: plain
    values that another thread may read. ``realtime_rate`` is the
    Simulator's target (0: as fast as it can, for a caller that paces it
    with ``advance``).
    """

    def __init__(self, scenario: Scenario, meshcat: Meshcat, *,
                 realtime_rate: float = 1.0):
        self.meshcat = meshcat
        self.loop = build_closed_loop(scenario, meshcat=meshcat)
        standup = self.loop.station.entry.scene == "standup"
        if not standup and scenario.human.model != "scripted":
            raise InputError("human.model must be scripted for trajadv live "
                             f"(the page pushes), got {scenario.human.model!r}")
        if self.loop.station.frame is not None:
            check_scenario_reference(self.loop.plant, self.loop.station.frame,
                                     self.loop.path, [scenario])
        meshcat.AddSlider(LEAD_DISPLAY, -DISPLAY_LIMIT, DISPLAY_LIMIT,
                          DISPLAY_STEP, 0.0)
        # Looks on the control steps k * period (Drake's event times), so
        # that psi is read where the update rule leaves it, psi(t_k).
        self._period = scenario.control_period
        self._steps_per_look = max(1, round(LOOK_PERIOD / self._period))
        self.simulator = Simulator(self.loop.diagram)
        self.context = self.simulator.get_mutable_context()
        self.loop.set_initial_state(self.context, scenario.seed)
        # The seated start, before initialization: what a reseat goes back to.
        self._start = self.context.Clone()
        self.realtime_rate = realtime_rate
        self.simulator.set_target_realtime_rate(realtime_rate)
        self.simulator.Initialize()
        human = self.loop.station.world.parts["human"]
        self.controls = None
        if isinstance(human, Human):
            controls = PullControls if standup else PushControls
            self.controls = controls(meshcat, human,
                                     human.GetMyMutableContextFromRoot(self.context))
        self._events = StandupEvents(self.loop, self.context) if standup else None
        self.rises = [self._events.events] if standup else []
        self._reseat = ReseatButton(meshcat) if standup else None
        self._advancement_context = self.loop.method.advancement.GetMyContextFromRoot(
            self.context)
        self._shown_lead = None
        self.latest = (0.0, 0.0)
        self._show()

    @property
    def page_pushes(self) -> list[tuple[float, list[float]]]:
        """``(start, force)`` of each push or pull the page added."""
        if self.controls is None:
            return []
        return self.controls.added

    def push(self, force) -> None:
        """Adds the page's push (or pull) of ``force`` (N, world) from now, as a click does."""
        if self.controls is None:
            raise InputError("the page has no pushes: the person is a spring")
        self.controls.add(force, self.context.get_time())

    @property
    def events(self) -> list[tuple[float, str]]:
        return [] if self._events is None else self._events.events

    def reseat(self, *, report=sys.stdout) -> None:
        """Seats the robot again and restarts the stand-up at t = 0, as the
        page's "Sit down and stand up again" does.

        The Context's time, state and parameters become the seated start's
        (taken before ``Initialize``): the plant's q and v, psi and psi_dot,
        the controller's discrete state (its integral of the angular
        momentum), the seat's latched release, the noise's index and the
        person's pushes (the scenario's: the page's pulls are gone). The
        logger's samples are cleared (it keeps them apart from the state),
        and ``Initialize`` then runs as at the start: it latches the torque,
        draws the robot seated again and restarts the real-time pacing. The
        new rise's events are reported again.
        """
        if self._events is None:
            raise InputError("only a stand-up can be reseated")
        self.context.SetTimeStateAndParametersFrom(self._start)
        self.loop.run_logger.logger.FindMutableLog(self.context).Clear()
        self.simulator.Initialize()
        if self.controls is not None:
            self.controls.added.clear()
        self._events = StandupEvents(self.loop, self.context, rise=len(self.rises) + 1)
        self.rises.append(self._events.events)
        print(f"trajadv live: rise {self._events.rise}: seated again, the stand-up "
              "restarts at t = 0.00 s", file=report, flush=True)
        self._show()

    def psi(self) -> float:
        return float(self.loop.method.advancement.GetOutputPort("psi").Eval(
            self._advancement_context)[0])

    def run(self, *, until: float = math.inf, stop: threading.Event | None = None,
            report=sys.stdout, warn=sys.stderr) -> None:
        """Runs at the real-time rate until ``until`` (s, of the rise: a reseat
        restarts the clock) or until ``stop`` is set.

        Each page push is reported on ``report``; falling behind real time
        on ``warn`` (only at a rate above 0).
        """
        stop = stop or threading.Event()
        self.simulator.ResetStatistics()  # real time starts now
        run_paced(lambda: self._look_after_steps(until, report), self.context.get_time,
                  until=until, stop=stop, warn=warn, realtime_rate=self.realtime_rate)

    def advance(self, duration: float, *, report=sys.stdout) -> None:
        """Simulates ``duration`` s more, looking at the page as ``run`` does
        (a reseat on the way restarts the clock; what remains is simulated
        from t = 0)."""
        end = self.context.get_time() + duration
        while self.context.get_time() < end:
            end -= self._look_after_steps(end, report)

    def read_page(self, *, report=sys.stdout) -> int:
        """Takes the page's new clicks: a reseat first (``reseat``), then
        the pushes from now (in the new rise, after a reseat); how many."""
        new = 0
        if self._reseat is not None and self._reseat.clicked():
            self.reseat(report=report)
            new += 1
        if self.controls is not None:
            new += self.controls.read_page(self.context.get_time(), report=report)
        return new

    def _look_after_steps(self, end: float, report) -> float:
        """Simulates to the next look (or ``end``), then reads and updates
        the page; the time at which a reseat restarted the clock, or 0."""
        k = math.floor(self.context.get_time() / self._period + 1e-9)
        self.simulator.AdvanceTo(min((k + self._steps_per_look) * self._period, end))
        if self._events is not None:
            self._events.report(report)
        reached, rises = self.context.get_time(), len(self.rises)
        self.read_page(report=report)
        self._show()
        return reached if len(self.rises) > rises else 0.0

    def _show(self) -> None:
        t, psi = self.context.get_time(), self.psi()
        self.latest = (t, psi)
        lead = round((psi - t) / DISPLAY_STEP) * DISPLAY_STEP
        if lead != self._shown_lead:  # a message to the page only on a change
            self.meshcat.SetSliderValue(LEAD_DISPLAY, lead)
            self._shown_lead = lead
