"""`trajadv live` of a stand-up, pulled at the hands from the page, without a browser:
a Help click at a given time puts psi ahead and stands sooner, and is the scripted
run with the same pull in its ``wrenches``, to the bit."""

import io

import numpy as np
import pytest

from trajadv_drake.apps.standup_live import StandupLiveSession
from trajadv_drake.apps.standup_live_help import (
    HELP_BUTTON,
    HELP_FORCE,
    OPPOSE_BUTTON,
    PULL_DURATION,
)
from trajadv_drake.runs.scenario import load_scenario
from trajadv_drake.runs.standup_run import run_standup
from trajadv_drake.world.scene import new_meshcat

msgpack = pytest.importorskip("msgpack")

# A compressed plan (lean at 0.3 s, the rise 3.7 s) with the authors' bound for help.
BASE = ("duration: 4.8\npsi_dot_upper: 2.5\ncontrol_period: 0.01\nmodel: {robot: icub}\n"
        "standup: {seat_height: 0.20, start: 0.3, rise_time: 3.7}\n")
PULL_AT = 0.3  # s, the click; the pull starts at the next look (3 control periods on)
START = 0.33
END = 4.8  # s


def _click(meshcat, name: str) -> None:
    """A click on the page's button ``name``, as the browser sends it."""
    meshcat._InjectWebsocketMessage(msgpack.packb({"type": "button", "name": name}))


def _session(click: str | None) -> tuple[StandupLiveSession, io.StringIO]:
    session = StandupLiveSession(load_scenario(data=BASE), new_meshcat(0), realtime_rate=0.0)
    report = io.StringIO()
    session.advance(PULL_AT, report=report)
    if click:
        _click(session.meshcat, click)
    session.advance(END - PULL_AT, report=report)
    return session, report


def _stood(session) -> float:
    (t,) = [t for t, what in session.events if what.startswith("standing")]
    return t


def test_a_help_click_stands_sooner_and_is_the_scripted_pull():
    helped, report = _session(HELP_BUTTON)
    assert helped.page.pulls == [(START, list(HELP_FORCE))]
    assert (f"trajadv live: help pull [20, 0, 20] N on the hands from t = 0.33 s for "
            f"{PULL_DURATION:g} s") in report.getvalue()
    t, psi = helped.latest
    assert t == END and psi - t > 0.2  # the pull advanced psi
    alone, _ = _session(None)
    assert alone.page.pulls == [] and abs(alone.latest[1] - END) < 1e-9  # psi = t
    assert _stood(helped) < _stood(alone) - 0.1
    # The same pull scripted: the same psi and CoM at the end, to the bit.
    run = run_standup(load_scenario(data=BASE + (
        f"wrenches: [{{start: {START!r}, duration: {PULL_DURATION!r}, "
        f"wrench: [{HELP_FORCE[0]!r}, 0, {HELP_FORCE[2]!r}, 0, 0, 0]}}]\n")))
    a = run.arrays()
    assert a["time"][-1] == t and a["psi"][-1] == psi
    plant = helped.built.plant
    com = plant.CalcCenterOfMassPositionInWorld(plant.GetMyContextFromRoot(helped.context))
    np.testing.assert_array_equal(com, a["com"][-1])


def test_an_oppose_click_pulls_back_and_down_and_psi_stays_t():
    session = StandupLiveSession(load_scenario(data=BASE), new_meshcat(0), realtime_rate=0.0)
    report = io.StringIO()
    session.advance(PULL_AT, report=report)
    _click(session.meshcat, OPPOSE_BUTTON)
    session.advance(1.2, report=report)
    assert session.page.pulls == [(START, [-f for f in HELP_FORCE])]
    port = session.built.help.applied
    applied = port.Eval(port.get_system().GetMyContextFromRoot(session.context))
    assert applied[3] < -1.0 and applied[5] < -1.0 and applied[9] < -1.0  # both hands
    t, psi = session.latest
    assert abs(psi - t) < 1e-9  # against the motion: cancelled, no advancement


def test_a_spring_person_holds_the_hands_and_the_page_has_no_buttons():
    session = StandupLiveSession(load_scenario(data=BASE + (
        "human: {model: spring, speed: 1.5, start: 1.0, duration: 2.0}\n")),
        new_meshcat(0), realtime_rate=0.0)
    assert session.page is None
    session.advance(0.1)
    assert session.latest[0] == 0.1
