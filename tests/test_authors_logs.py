"""The authors' real-robot stand-up logs: the committed extract and its reader.

The extract (``tests/data/authors_standup``, ``trajadv authors-extract``) is
checked against what the logs state: their configuration, the joint order,
the state machine's times and what the trials measured.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from trajadv_drake.common.errors import InputError
from trajadv_drake.robots import icub_whole_body as wb
from trajadv_drake.runs.scenario import load_scenario
from trajadv_drake.studies.authors_logs import JOINTS, read_extract, read_log

ROOT = Path(__file__).resolve().parents[1]
EXTRACT = ROOT / "tests" / "data" / "authors_standup"


@pytest.fixture(scope="module")
def logs():
    return {log.name: log for log in read_extract(EXTRACT)}


def _condition(logs, folder):
    return [log for name, log in logs.items() if name.startswith(folder + "/")]


def test_the_extract_is_small_and_holds_the_three_conditions(logs):
    assert sum(p.stat().st_size for p in EXTRACT.iterdir()) < 1_000_000
    assert [len(_condition(logs, c)) for c in ("normal", "pHRI1-help", "pHRI1-oppose")] == [5] * 3
    for log in logs.values():
        n = len(log.t)
        assert log.q.shape == log.tau.shape == (n, 23) and log.feet.shape == (n, 2, 6)
        assert np.allclose(np.diff(log.t), 0.1)  # every 10th sample of 100 Hz


def test_reading_a_log_recovers_its_stated_configuration(logs):
    """Every trial ran the configuration of initStateMachineStandup.m
    (iCubGenova04): and scenarios/standup_authors.yaml takes it over."""
    assert JOINTS == wb.ACTUATED  # their ControlledJoints, our actuators' order
    for log in logs.values():
        c = log.config
        assert c["tBalancing"] == 3.0 and c["Sat.torque"] == 34.0
        assert c["wrench_thresholdContactLFoot"] == c["wrench_thresholdContactRFoot"] \
            == [0.0, 75.0, 120.0, 0.0]
        assert np.all(np.asarray(c["KP_COM"]) == 50.0) and not np.any(c["KD_COM"])
        assert c["KP_AngularMomentum"] == 2.0
        assert c["KD_AngularMomentum"] == pytest.approx(2.0 * np.sqrt(2.0))
        assert c["Reg.pinvDamp"] == 0.07 and c["fZmin"] == 10.0
        assert c["forceFrictionCoefficient"] == pytest.approx(0.2)
        assert c["CoM_delta"][1] == [0.1167, 0.0, 0.0]
    c = next(iter(logs.values())).config
    authors = load_scenario(ROOT / "scenarios" / "standup_authors.yaml")
    g = authors.controller.momentum
    assert (g.kp_com, g.ki_angular, g.torque_limit, g.pinv_damping) == (
        c["KP_COM"][1][0], c["KP_AngularMomentum"], c["Sat.torque"], c["Reg.pinvDamp"])
    assert g.kd_angular == pytest.approx(c["KD_AngularMomentum"], abs=5e-4)
    s = authors.standup
    assert s.start == c["tBalancing"] and s.unload_time == c["smoothingTimeCoM"]
    assert s.seat_off_load == c["wrench_thresholdContactLFoot"][1] \
        + c["wrench_thresholdContactRFoot"][1]


def _rise(log):
    """(state-2 start, CoM z rise after it, time from it to 90 % of the rise)."""
    t2 = log.state_start(2)
    k = np.searchsorted(log.t, t2 - 1e-9)
    z0, z1 = log.com[k, 2], log.com[log.t > log.t[-1] - 0.5, 2].mean()
    reach = np.nonzero(log.com[:, 2] >= z0 + 0.9 * (z1 - z0))[0]
    return t2, z1 - z0, log.t[reach[reach > k][0]] - t2


def _torque_norm(log):
    """The mean joint-torque norm from state 2 to 3 s into state 4 (the
    authors' window, plot_scripts/analyzeAnDyStandupDataSet.m)."""
    window = (log.t >= log.state_start(2)) & (log.t <= log.state_start(4) + 3.0)
    return float(np.linalg.norm(log.tau[window], axis=1).mean())


def test_the_trials_measure_what_the_logs_state(logs):
    """State 2 at 3.0 s; the CoM rises 0.167-0.169 m; 90 % of it 5.2-5.3 s after
    state 2 (the 100 Hz logs: 5.22-5.26 s; here to the extract's 0.1 s); the
    measured torques lower under help and higher under oppose."""
    for log in _condition(logs, "normal"):
        t2, rise, t90 = _rise(log)
        assert t2 == pytest.approx(3.0, abs=0.1)
        assert 0.166 < rise < 0.170 and 5.1 < t90 < 5.4
    norm = {c: np.mean([_torque_norm(log) for log in _condition(logs, c)])
            for c in ("normal", "pHRI1-help", "pHRI1-oppose")}
    assert norm["pHRI1-help"] < norm["normal"] < norm["pHRI1-oppose"]


def test_a_file_that_is_no_authors_log_is_refused_in_one_line(tmp_path):
    from scipy.io import savemat

    text = tmp_path / "notes.mat"
    text.write_text("not a log")
    with pytest.raises(InputError, match=r"notes.mat: not a MATLAB log \(") as e:
        read_log(text)
    assert "\n" not in str(e.value)
    other = tmp_path / "other.mat"
    savemat(other, {"comData": np.zeros(3), "Sm": 1.0})
    with pytest.raises(InputError, match="other.mat: not the authors' stand-up log: it has "
                                         "no jointData, tauMeasuredData"):
        read_log(other)
