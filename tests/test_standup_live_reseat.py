"""`trajadv live` of a stand-up, seated again from the page, without a browser: "Sit down
and stand up again" puts the Context back at the seated start (the robot's q and v, psi,
the controller's integral, the seat's latched release, the person's pulls; the log
cleared) at t = 0, and the second rise, helped as the first, is the first to the bit, its
events reported again with its number. A compressed plan: the lean at 0.3 s, standing
by 2.6 s. The leg's page has no such button."""

import io
import itertools
import threading

import numpy as np
import pytest

from trajadv_drake.apps import live
from trajadv_drake.apps.live import LiveSession, run_paced
from trajadv_drake.apps.live_controls import HELP_BUTTON, HELP_FORCE, RESEAT_BUTTON
from trajadv_drake.common.errors import InputError
from trajadv_drake.runs.scenario import Scenario, load_scenario
from trajadv_drake.world.scene import new_meshcat

msgpack = pytest.importorskip("msgpack")

SCENARIO = ("duration: 3.0\npsi_dot_upper: 2.5\nmodel: {robot: icub}\n"
            "standup: {start: 0.3, rise_time: 2.2}\n")
PULL_AT = 0.3  # s: the Help click, at the lean; its pull starts at the next look, 0.33 s
RISE = 2.6  # s of each rise: helped, it stands at about 1.7 s


def _click(meshcat, name: str) -> None:
    """A click on the page's button ``name``, as the browser sends it."""
    meshcat._InjectWebsocketMessage(msgpack.packb({"type": "button", "name": name}))


def _state(session: LiveSession) -> np.ndarray:
    """The whole diagram's state (continuous, then every discrete group) but
    the wall-clock time of the controller's last QP solve (``qp_info``'s)."""
    context = session.context.Clone()
    controller = session.loop.system("controller")
    own = controller.GetMyMutableContextFromRoot(context)
    info = controller.GetOutputPort("qp_info").Eval(own).copy()
    (group,) = [own.get_mutable_discrete_state(i)
                for i in range(own.num_discrete_state_groups())
                if np.array_equal(own.get_discrete_state(i).CopyToVector(), info)]
    group.SetAtIndex(1, 0.0)  # ms, a measured time: never the same twice
    discrete = context.get_discrete_state()
    return np.concatenate([context.get_continuous_state_vector().CopyToVector(),
                           *(discrete.get_vector(i).CopyToVector()
                             for i in range(discrete.num_groups()))])


def _helped_rise(session: LiveSession, report) -> None:
    session.advance(PULL_AT, report=report)
    _click(session.meshcat, HELP_BUTTON)
    session.advance(RISE - PULL_AT, report=report)


@pytest.fixture(scope="module")
def rises():
    """A helped rise, the reseat's click taken, and the same helped rise again:
    the session, the seated start's state, the state after each."""
    session = LiveSession(load_scenario(data=SCENARIO), new_meshcat(0), realtime_rate=0.0)
    start = _state(session)
    report = io.StringIO()
    _helped_rise(session, report)
    first = _state(session), session.latest
    _click(session.meshcat, RESEAT_BUTTON)
    assert session.read_page(report=report) == 1
    reseated = _state(session)
    seat = session.loop.system("contact_switch").GetOutputPort("release")
    release = float(seat.Eval(seat.get_system().GetMyContextFromRoot(session.context))[0])
    human = session.loop.station.world.parts["human"]
    pulls = human.pushes(human.GetMyContextFromRoot(session.context))
    samples = session.loop.run_logger.logger.FindLog(session.context).num_samples()
    after_reseat = dict(latest=session.latest, release=release, pulls=pulls,
                        added=list(session.controls.added), events=list(session.events),
                        samples=samples, lines=len(report.getvalue().splitlines()))
    _helped_rise(session, report)
    return dict(session=session, start=start, first=first, reseated=reseated,
                after_reseat=after_reseat, second=(_state(session), session.latest),
                report=report.getvalue().splitlines())


def test_the_reseat_puts_the_robot_back_on_its_seat_at_t_0(rises):
    session, after = rises["session"], rises["after_reseat"]
    assert after["latest"] == (0.0, 0.0)  # t = 0, psi = 0
    # Every state of the diagram as at the seated start, to the bit: the plant's q and
    # v, psi and psi_dot, the controller's integral of the angular momentum, the seat.
    np.testing.assert_array_equal(rises["reseated"], rises["start"])
    plant = session.loop.plant
    n_q = plant.num_positions()
    np.testing.assert_array_equal(rises["reseated"][:n_q], session.loop.initial_state[:n_q])
    assert after["release"] < 0.0  # the seat's release unlatched: not released
    assert after["pulls"] == () and after["added"] == []  # the rise 1 Help pull is gone
    assert after["samples"] == 1 and after["events"] == []  # the log from t = 0 only
    assert rises["report"][after["lines"] - 1] == (
        "trajadv live: rise 2: seated again, the stand-up restarts at t = 0.00 s")


def test_the_second_rise_is_the_first_again_and_reports_its_events(rises):
    session = rises["session"]
    first, second = session.rises
    assert [what.split(" ")[0] for _, what in first] == ["seat", "standing"]
    assert second == first and second is session.events  # the same times, from t = 0
    np.testing.assert_array_equal(rises["second"][0], rises["first"][0])
    assert rises["second"][1] == rises["first"][1]
    assert session.controls.added == [(0.33, list(HELP_FORCE))]  # the second rise's pull
    lines = rises["report"]
    released = [line for line in lines if "seat release" in line]
    assert released == [f"trajadv live: seat release at t = {first[0][0]:.2f} s",
                        f"trajadv live: rise 2: seat release at t = {first[0][0]:.2f} s"]
    stood = [line for line in lines if "standing" in line]
    assert len(stood) == 2 and stood[1].startswith("trajadv live: rise 2: standing")
    assert first[1][0] < RISE


def test_a_reseat_during_advance_restarts_the_clock(rises):
    session = rises["session"]
    _click(session.meshcat, RESEAT_BUTTON)
    session.advance(0.1, report=io.StringIO())
    # Taken at the first look, 0.03 s on; the other 0.07 s from t = 0.
    assert len(session.rises) == 3 and session.latest[0] == pytest.approx(0.07, abs=1e-9)


def test_a_spring_persons_page_reseats_too():
    session = LiveSession(load_scenario(data=SCENARIO + (
        "human: {model: spring, speed: 1.5, start: 0.2, duration: 2.0}\n")),
        new_meshcat(0), realtime_rate=0.0)
    assert session.controls is None  # no pulls from the page, but the reseat
    session.advance(0.1, report=io.StringIO())
    _click(session.meshcat, RESEAT_BUTTON)
    assert session.read_page(report=io.StringIO()) == 1
    assert session.latest == (0.0, 0.0) and len(session.rises) == 2


def test_the_legs_page_has_no_reseat():
    session = LiveSession(Scenario(), new_meshcat(0), realtime_rate=0.0)
    with pytest.raises(RuntimeError):
        session.meshcat.GetButtonClicks(RESEAT_BUTTON)
    with pytest.raises(InputError, match="only a stand-up"):
        session.reseat()


def test_a_restarted_clock_is_no_fall_behind_real_time(monkeypatch):
    # Each step takes 1 s of wall time and simulates 1 s; the third restarts
    # the clock at 0 (a reseat), which measured across would be a rate of -0.5.
    wall = itertools.count()
    monkeypatch.setattr(live.time, "monotonic", lambda: float(next(wall)))
    sim = iter([0.0, 1.0, 2.0, 0.0, 1.0, 2.0, 3.0])
    clock = [next(sim)]
    warned = io.StringIO()
    run_paced(lambda: clock.append(next(sim)), lambda: clock[-1], until=3.0,
              stop=threading.Event(), warn=warned, realtime_rate=1.0)
    assert clock[-1] == 3.0 and warned.getvalue() == ""
