"""``trajadv live`` of a stand-up (``model.robot: icub``): the robot stands up in real time.

``StandupLiveSession`` builds the scenario's stand-up drawn on a Meshcat
(``world.standup_scene``: the robot, the seat, the CoM and its reference,
the contact forces), puts the robot on the seat and runs the Simulator at
real-time rate 1 until it is stopped (or, at rate 0, ``advance``s by a
given simulated time, for the tests); the scenario's ``duration`` is not
used, and after the rise the robot keeps standing. The page's buttons pull
the hands (``standup_live_help.PageHelp``: help or oppose, through the
scripted helper the scenario's ``wrenches`` drive), read at each look at
the page. The seat-off and the
moment the robot stands are reported; falling behind real time is reported
as by ``live.LiveSession``.
"""

from __future__ import annotations

import math
import sys
import threading

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.systems.analysis import Simulator

from ..runs import standup_log
from ..runs.scenario import Scenario
from ..runs.standup_run import build
from .live import LOOK_PERIOD, run_paced
from .standup_live_help import PageHelp


class StandupLiveSession:
    """A stand-up on ``meshcat``, seated at t = 0 and ready to ``run``.

    ``latest`` is ``(t, psi)`` after the last step and ``events`` the
    ``(t, what)`` reported so far: plain values another thread may read.
    """

    def __init__(self, scenario: Scenario, meshcat: Meshcat, *,
                 realtime_rate: float = 1.0):
        self.meshcat = meshcat
        self.built = build(scenario, meshcat, scripted_help=True)
        self._period = scenario.control_period
        self._steps_per_look = max(1, round(LOOK_PERIOD / self._period))
        self.simulator = Simulator(self.built.diagram)
        self.context = self.simulator.get_mutable_context()
        plant = self.built.plant
        self._plant_context = plant.GetMyMutableContextFromRoot(self.context)
        plant.SetPositions(self._plant_context, self.built.plan.q_start)
        self._realtime_rate = realtime_rate
        self.simulator.set_target_realtime_rate(realtime_rate)
        self.simulator.Initialize()
        self.page = PageHelp.of(self.built, self.context, meshcat)  # None: a spring person
        self._method_context = self.built.method.diagram.GetMyContextFromRoot(self.context)
        self._seat_context = self.built.seat_off.GetMyContextFromRoot(self.context)
        self.events: list[tuple[float, str]] = []
        self._stood = False
        self.latest = (0.0, 0.0)

    def psi(self) -> float:
        return float(self.built.method.psi_output.Eval(self._method_context)[0])

    def run(self, *, until: float = math.inf, stop: threading.Event | None = None,
            report=sys.stdout, warn=sys.stderr) -> None:
        """Runs in real time until ``until`` (s) or until ``stop`` is set."""
        stop = stop or threading.Event()
        self.simulator.ResetStatistics()  # real time starts now
        k = round(self.context.get_time() / self._period)

        def step():
            nonlocal k
            k += self._steps_per_look
            self._look(min(k * self._period, until), report)
        run_paced(step, self.context.get_time, until=until, stop=stop, warn=warn,
                  realtime_rate=self._realtime_rate)

    def advance(self, duration: float, *, report=sys.stdout) -> None:
        """Simulates ``duration`` s more, looking at the page as ``run`` does."""
        end = self.context.get_time() + duration
        k = round(self.context.get_time() / self._period)
        while self.context.get_time() < end:
            k += self._steps_per_look
            self._look(min(k * self._period, end), report)

    def _look(self, to: float, report) -> None:
        """Simulates to ``to``, reports, then takes the page's pulls from there."""
        self.simulator.AdvanceTo(to)
        self.latest = (self.context.get_time(), self.psi())
        self._report(report)
        if self.page is not None:
            self.page.read_page(self.context.get_time(), report=report)

    def _report(self, report) -> None:
        """The seat-off and the standing, each once."""
        t = self.context.get_time()
        off = float(self.built.seat_off.GetOutputPort("seat_off_time").Eval(
            self._seat_context)[0])
        if off >= 0.0 and not any(what == "seat-off" for _, what in self.events):
            self._event(off, "seat-off", report)
        com = self.built.plant.CalcCenterOfMassPositionInWorld(self._plant_context)
        standing = np.linalg.norm(com - self.built.plan.com_stand) <= standup_log.STAND_TOL
        if standing and not self._stood:
            self._event(t, f"standing (the CoM within {standup_log.STAND_TOL * 1e3:g} mm of "
                        "the standing CoM)", report)
            self._stood = True

    def _event(self, t: float, what: str, report) -> None:
        self.events.append((t, what))
        print(f"trajadv live: {what} at t = {t:.2f} s", file=report, flush=True)
