"""``trajadv live`` without a browser: its messages and its bad input."""

import dataclasses
import io

import numpy as np

from trajadv_drake.apps.cli import main
from trajadv_drake.apps.live import LiveSession, pace_warning
from trajadv_drake.apps.live_controls import PUSH_DURATION
from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import ReferenceConfig, Scenario, WrenchPulse
from trajadv_drake.world.scene import new_meshcat


def test_pace_warning_names_the_rate():
    # 1 s simulated over 2 s of wall time: half real time.
    assert pace_warning(12.0, 5.0, since=(10.0, 4.0)) == (
        "trajadv live: behind real time: rate 0.50 over the last 2.0 s "
        "(t = 5.0 s)")
    assert pace_warning(12.0, 5.85, since=(10.0, 4.0)) is None  # 0.925


def test_bad_port_is_one_line_naming_it(capsys):
    assert main(["live", "--port", "80"]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert line.startswith("trajadv live: error: --port 80: ")


def test_port_in_use_is_one_line_naming_it(capsys):
    taken = new_meshcat(0)
    assert main(["live", "--port", str(taken.port())]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert line.startswith(f"trajadv live: error: --port {taken.port()}: "), line


def test_a_reference_out_of_reach_is_refused_before_going_live(tmp_path, capsys):
    (tmp_path / "s.yaml").write_text("reference: {amplitude: 0.5}\n")
    assert main(["live", str(tmp_path / "s.yaml"), "--port", "0"]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert line.startswith("trajadv live: error: reference.amplitude: ")


def test_a_stepped_session_is_the_scripted_run():
    """At real-time rate 0 ``advance`` goes exactly as far as asked, and a
    push from then on gives psi as the same push scripted, to the bit."""
    scenario = Scenario(reference=ReferenceConfig(frequency=0.025))
    session = LiveSession(scenario, new_meshcat(0), realtime_rate=0.0)
    report = io.StringIO()
    session.advance(1.0, report=report)
    assert session.latest[0] == 1.0
    assert session.read_page(report=report) == 0  # no page, no clicks
    session.push([10.0, 0.0, 0.0])
    session.advance(1.5, report=report)
    assert report.getvalue() == ""
    t, psi = session.latest
    log = simulate(dataclasses.replace(scenario, duration=2.5, wrenches=[
        WrenchPulse(start=1.0, duration=PUSH_DURATION, wrench=[10, 0, 0, 0, 0, 0])]))
    (k,) = np.flatnonzero(log["t"] == t)
    assert psi == log["psi"][k]
    assert psi - t > 0.1  # the push advanced it: the comparison is not of psi = t
