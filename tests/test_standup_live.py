"""`trajadv live` of a stand-up, without a browser: the scene it draws, real time, the
seat-off report, and the CoM and its reference where the plant and the method put them."""

import io
import time
from pathlib import Path

import numpy as np

from trajadv_drake.apps.cli import _live_session
from trajadv_drake.apps.live import LiveSession
from trajadv_drake.apps.live_controls import PullControls
from trajadv_drake.runs.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]


def test_live_draws_the_standup_and_reports_the_seat_off():
    # A compressed plan (lean at 0.3 s, the seat-off by psi 1.48 s) so it comes soon.
    scenario = load_scenario(data="duration: 3.0\npsi_dot_upper: 1.0\nmodel: {robot: icub}\n"
                                  "standup: {start: 0.3, rise_time: 2.2}\n")
    session = _live_session(scenario, 0)
    # The one live session, with a stand-up's controls: the pulls at the hands.
    assert isinstance(session, LiveSession) and isinstance(session.controls, PullControls)
    meshcat = session.meshcat
    for path in ("standup/com", "standup/com_reference", "standup/com_ground",
                 "illustration/icub", "illustration/seat"):
        assert meshcat.HasPath(path), path
    report = io.StringIO()
    start = time.monotonic()
    session.run(until=1.6, report=report)
    wall = time.monotonic() - start
    t, psi = session.latest
    assert t == 1.6 and abs(psi - t) < 1e-9  # no human: psi = t
    assert wall >= 0.95 * t  # paced at real time, not as fast as it can
    # The feet and the thighs carry the robot: their contact forces are drawn.
    assert meshcat.HasPath("contact_forces")
    (line,) = report.getvalue().splitlines()
    assert line.startswith("trajadv live: seat release at t = ")
    assert session.events[0][1] == "seat release" and 0.3 < session.events[0][0] <= 1.6
    # The drawn CoM is the plant's, the drawn reference the method's x_d.
    loop = session.loop
    com_vis = loop.diagram.GetSubsystemByName("com_visualizer")
    drawn = com_vis.positions(com_vis.GetMyContextFromRoot(session.context))
    plant = loop.plant
    com = plant.CalcCenterOfMassPositionInWorld(
        plant.GetMyContextFromRoot(session.context))
    np.testing.assert_allclose(drawn["com"], com, atol=1e-12)
    x_d = loop.method.x_d_output.Eval(
        loop.method.diagram.GetMyContextFromRoot(session.context))[4:7]
    np.testing.assert_allclose(drawn["com_reference"], x_d, atol=1e-12)
    assert drawn["com_ground"][2] < 0.01 and np.allclose(drawn["com_ground"][:2], com[:2])
    assert np.linalg.norm(drawn["com"] - drawn["com_reference"]) < 0.02


def test_the_committed_standup_scenario_goes_live(capsys):
    session = _live_session(load_scenario(ROOT / "scenarios" / "standup.yaml"), 0)
    session.run(until=0.1)
    assert session.latest[0] == 0.1 and session.events == []
