"""`trajadv live scenarios/standup.yaml`, pulled at the hands from the page, without a
browser: a Help click at the lean puts psi ahead and stands sooner, and is the scripted
run with the same pull in its ``wrenches``, to the bit; the page never pulls the hands
harder than ``MAX_HELP``."""

import dataclasses
import io
from pathlib import Path

import numpy as np
import pytest

from trajadv_drake.apps.standup_live import StandupLiveSession
from trajadv_drake.apps.standup_live_help import (
    HELP_BUTTON,
    HELP_FORCE,
    OPPOSE_BUTTON,
    PULL_DURATION,
    PULLS,
)
from trajadv_drake.robots.icub_standup import MAX_HELP
from trajadv_drake.runs.scenario import WrenchPulse, load_scenario
from trajadv_drake.runs.standup_run import run_standup
from trajadv_drake.world.human import wrench_at
from trajadv_drake.world.scene import new_meshcat

msgpack = pytest.importorskip("msgpack")

SCENARIO = Path(__file__).resolve().parents[1] / "scenarios" / "standup.yaml"
PULL_AT = 1.0  # s, the click at the lean; the pull starts at the next look (3 control periods on)
START = 1.03
END = 7.0  # s: unhelped, it stands at 6.95 s


def _click(meshcat, name: str, times: int = 1) -> None:
    """``times`` clicks on the page's button ``name``, as the browser sends them."""
    for _ in range(times):
        meshcat._InjectWebsocketMessage(msgpack.packb({"type": "button", "name": name}))


def _live(scenario=None) -> StandupLiveSession:
    return StandupLiveSession(scenario or load_scenario(SCENARIO), new_meshcat(0),
                              realtime_rate=0.0)


def _session(click: str | None) -> tuple[StandupLiveSession, io.StringIO]:
    session = _live()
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
    assert load_scenario(SCENARIO).psi_dot_upper == 2.5  # the authors' bound: psi can run ahead
    helped, report = _session(HELP_BUTTON)
    assert helped.page.pulls == [(START, list(HELP_FORCE))]
    assert (f"trajadv live: help pull [20, 0, 20] N on the hands from t = {START} s for "
            f"{PULL_DURATION:g} s") in report.getvalue()
    t, psi = helped.latest
    assert t == END and psi - t > 0.2  # the pull advanced psi
    alone, _ = _session(None)
    assert alone.page.pulls == [] and abs(alone.latest[1] - END) < 1e-9  # psi = t
    assert _stood(helped) < _stood(alone) - 0.1
    # The same pull scripted: the same psi and CoM at the end, to the bit.
    run = run_standup(dataclasses.replace(
        load_scenario(SCENARIO), duration=END,
        wrenches=[WrenchPulse(start=START, duration=PULL_DURATION,
                              wrench=[*HELP_FORCE, 0.0, 0.0, 0.0])]))
    a = run.arrays()
    assert a["time"][-1] == t and a["psi"][-1] == psi
    plant = helped.built.plant
    com = plant.CalcCenterOfMassPositionInWorld(plant.GetMyContextFromRoot(helped.context))
    np.testing.assert_array_equal(com, a["com"][-1])


def test_an_oppose_click_pulls_back_and_down_and_psi_stays_t():
    session = _live()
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


def _force_peak(session) -> float:
    """The most the helper's pushes pull the hands (N), on a 1 ms grid."""
    human = session.built.help.human
    pushes = human.pushes(human.GetMyContextFromRoot(session.context))
    return max(np.linalg.norm(wrench_at(pushes, t)[3:]) for t in np.arange(0.0, 10.0, 1e-3))


def test_clicks_in_a_row_never_pull_more_than_max_help():
    session = _live()
    report = io.StringIO()
    per_pull = float(np.linalg.norm(HELP_FORCE))
    fit = int(MAX_HELP // per_pull)  # 10 pulls of 28.3 N
    _click(session.meshcat, HELP_BUTTON, fit + 1)
    session.advance(0.03, report=report)
    page = session.page
    assert page.pulls == [(0.03, list(HELP_FORCE))] * fit
    lines = report.getvalue().splitlines()
    assert sum("on the hands from t = 0.03 s" in line for line in lines) == fit
    refused = [line for line in lines if "not added" in line]
    assert refused == [f"trajadv live: help pull [20, 0, 20] N at t = 0.03 s not added: with "
                       f"the pulls acting with it, {(fit + 1) * per_pull:.0f} N, more than the "
                       f"{MAX_HELP:g} N a helper may pull"]
    assert page.pull(PULLS[OPPOSE_BUTTON], 1.0) > MAX_HELP  # Oppose counts too
    assert page.pull(HELP_FORCE, 0.03 + PULL_DURATION) <= MAX_HELP  # after they end
    assert len(page.pulls) == fit + 1
    assert _force_peak(session) <= MAX_HELP


def test_the_scenarios_own_wrenches_count_towards_max_help():
    session = _live(load_scenario(data=SCENARIO.read_text() + (
        "wrenches: [{start: 0.0, duration: 2.0, wrench: [0, 0, 290, 0, 0, 0]}]\n")))
    report = io.StringIO()
    _click(session.meshcat, HELP_BUTTON)
    session.advance(0.03, report=report)
    assert session.page.pulls == [] and "318 N, more than the 300 N" in report.getvalue()
    assert session.page.pull(HELP_FORCE, 2.0) <= MAX_HELP  # once it has ended
    assert _force_peak(session) <= MAX_HELP


def test_a_spring_person_holds_the_hands_and_the_page_has_no_buttons():
    session = _live(load_scenario(data=SCENARIO.read_text() + (
        "human: {model: spring, speed: 1.5, start: 1.0, duration: 2.0}\n")))
    assert session.page is None
    session.advance(0.1)
    assert session.latest[0] == 0.1
