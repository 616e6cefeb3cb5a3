"""Recordings written over a process pool, as ``trajadv reproduce --html`` does.

``test_browser.py`` opens one in Chromium; here the pool writes one per run.
"""

import re

from trajadv_drake.apps.recording import write_recording
from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import Scenario, WrenchPulse
from trajadv_drake.studies.batch import write_per_run


def test_recordings_over_the_pool_write_one_self_contained_page_per_run(tmp_path):
    logs = {name: simulate(Scenario(duration=0.3, wrenches=[WrenchPulse(
        start=0.1, duration=0.15, wrench=[fx, 0, 0, 0, 0, 0])]))
        for name, fx in (("plus", 10.0), ("minus", -10.0))}
    for name in logs:
        (tmp_path / name).mkdir()
    write_per_run(write_recording, logs, tmp_path, jobs=2)
    pages = {name: (tmp_path / name / "recording.html").read_text()
             for name in logs}
    for name, page in pages.items():
        assert page.startswith("<!DOCTYPE html>"), name
        assert not re.search(r"<(script|link)[^>]+(src|href)=", page), name
        # The leg's meshes are in it (models/meshes holds 2.7 MB of OBJ).
        assert len(page) > 2_000_000, name
    assert pages["plus"] != pages["minus"]
