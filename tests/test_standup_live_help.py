"""`trajadv live scenarios/standup.yaml`, pulled at the hands from the page, without a
browser: a Help click at the lean puts psi ahead and stands sooner, and is the scripted
run with the same pull in its ``wrenches``, to the bit; the page never pulls the hands
harder than ``MAX_HELP``. The runs to standing take the committed scenario on a short
rise (the lean at 0.3 s, standing at 4 s)."""

import dataclasses
import io
from pathlib import Path

import numpy as np
import pytest

from trajadv_drake.apps.live import LiveSession
from trajadv_drake.apps.live_controls import (
    HELP_BUTTON,
    HELP_FORCE,
    OPPOSE_BUTTON,
    PULL_DURATION,
    PULLS,
)
from trajadv_drake.robots.icub_standup import MAX_HELP
from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import WrenchPulse, load_scenario
from trajadv_drake.world.human import wrench_at
from trajadv_drake.world.scene import new_meshcat

msgpack = pytest.importorskip("msgpack")

SCENARIO = Path(__file__).resolve().parents[1] / "scenarios" / "standup.yaml"
PULL_AT = 0.3  # s, the click at the lean; the pull starts at the next look (3 control periods on)
START = 0.33
END = 4.2  # s: unhelped, it stands at 3.69 s


def _short_rise(**changes):
    """The committed stand-up leaning at 0.3 s and standing at 4 s."""
    scenario = load_scenario(SCENARIO)
    return dataclasses.replace(scenario, standup=dataclasses.replace(
        scenario.standup, start=0.3, rise_time=3.7), **changes)


def _click(meshcat, name: str, times: int = 1) -> None:
    """``times`` clicks on the page's button ``name``, as the browser sends them."""
    for _ in range(times):
        meshcat._InjectWebsocketMessage(msgpack.packb({"type": "button", "name": name}))


def _live(scenario=None) -> LiveSession:
    return LiveSession(scenario or load_scenario(SCENARIO), new_meshcat(0),
                       realtime_rate=0.0)


def _session(click: str | None) -> tuple[LiveSession, io.StringIO]:
    """The short rise live to ``END``, with ``click`` on the page at the lean."""
    session = _live(_short_rise())
    report = io.StringIO()
    session.advance(PULL_AT, report=report)
    if click:
        _click(session.meshcat, click)
    session.advance(END - PULL_AT, report=report)
    return session, report


@pytest.fixture(scope="module")
def helped():
    return _session(HELP_BUTTON)


@pytest.fixture(scope="module")
def alone():
    return _session(None)


def _stood(session) -> float:
    (t,) = [t for t, what in session.events if what.startswith("standing")]
    return t


def test_a_help_click_puts_psi_ahead_and_stands_sooner(helped, alone):
    assert load_scenario(SCENARIO).psi_dot_upper == 2.5  # the authors' bound: psi can run ahead
    session, report = helped
    assert session.controls.added == [(START, list(HELP_FORCE))]
    assert (f"trajadv live: help pull [20, 0, 20] N on the hands from t = {START} s for "
            f"{PULL_DURATION:g} s") in report.getvalue()
    t, psi = session.latest
    assert t == END and psi - t > 0.2  # the pull advanced psi
    unhelped, _ = alone
    assert unhelped.controls.added == [] and abs(unhelped.latest[1] - END) < 1e-9  # psi = t
    assert _stood(session) < _stood(unhelped) - 0.1


def test_a_help_click_is_the_scripted_pull_to_the_bit(helped):
    session, _ = helped
    t, psi = session.latest
    log = simulate(_short_rise(duration=END, wrenches=[WrenchPulse(
        start=START, duration=PULL_DURATION, wrench=[*HELP_FORCE, 0.0, 0.0, 0.0])]))
    assert log["t"][-1] == t and log["psi"][-1] == psi
    plant = session.loop.plant
    com = plant.CalcCenterOfMassPositionInWorld(plant.GetMyContextFromRoot(session.context))
    np.testing.assert_array_equal(com, log["com"][-1])


def test_an_oppose_click_pulls_back_and_down_and_psi_stays_t():
    session = _live(_short_rise())
    report = io.StringIO()
    session.advance(PULL_AT, report=report)
    _click(session.meshcat, OPPOSE_BUTTON)
    session.advance(1.2, report=report)
    assert session.controls.added == [(START, [-f for f in HELP_FORCE])]
    # The wrench on the plant: [torque; force] per hand (Drake's order).
    port = session.loop.station.world.parts["help"].applied
    applied = port.Eval(port.get_system().GetMyContextFromRoot(session.context))
    assert applied[3] < -1.0 and applied[5] < -1.0 and applied[9] < -1.0  # both hands
    t, psi = session.latest
    assert abs(psi - t) < 1e-9  # against the motion: cancelled, no advancement


def _force_peak(session) -> float:
    """The most the helper's pushes pull the hands (N), on a 1 ms grid."""
    human = session.loop.station.world.parts["human"]
    pushes = human.pushes(human.GetMyContextFromRoot(session.context))
    return max(np.linalg.norm(wrench_at(pushes, t)[3:]) for t in np.arange(0.0, 10.0, 1e-3))


def test_clicks_in_a_row_never_pull_more_than_max_help():
    session = _live()
    report = io.StringIO()
    per_pull = float(np.linalg.norm(HELP_FORCE))
    fit = int(MAX_HELP // per_pull)  # 10 pulls of 28.3 N
    _click(session.meshcat, HELP_BUTTON, fit + 1)
    session.advance(0.03, report=report)
    page = session.controls
    assert page.added == [(0.03, list(HELP_FORCE))] * fit
    lines = report.getvalue().splitlines()
    assert sum("on the hands from t = 0.03 s" in line for line in lines) == fit
    refused = [line for line in lines if "not added" in line]
    assert refused == [f"trajadv live: help pull [20, 0, 20] N at t = 0.03 s not added: with "
                       f"the pulls acting with it, {(fit + 1) * per_pull:.0f} N, more than the "
                       f"{MAX_HELP:g} N a helper may pull"]
    assert page.add(PULLS[OPPOSE_BUTTON], 1.0) > MAX_HELP  # Oppose counts too
    assert page.add(HELP_FORCE, 0.03 + PULL_DURATION) <= MAX_HELP  # after they end
    assert len(page.added) == fit + 1
    assert _force_peak(session) <= MAX_HELP


def test_the_scenarios_own_wrenches_count_towards_max_help():
    session = _live(load_scenario(data=SCENARIO.read_text() + (
        "wrenches: [{start: 0.0, duration: 2.0, wrench: [0, 0, 290, 0, 0, 0]}]\n")))
    report = io.StringIO()
    _click(session.meshcat, HELP_BUTTON)
    session.advance(0.03, report=report)
    assert session.controls.added == [] and "318 N, more than the 300 N" in report.getvalue()
    assert session.controls.add(HELP_FORCE, 2.0) <= MAX_HELP  # once it has ended
    assert _force_peak(session) <= MAX_HELP


def test_a_spring_person_holds_the_hands_and_the_page_has_no_buttons():
    session = _live(load_scenario(data=SCENARIO.read_text() + (
        "human: {model: spring, speed: 1.5, start: 1.0, duration: 2.0}\n")))
    assert session.controls is None
    session.advance(0.1)
    assert session.latest[0] == 0.1
