"""Many runs: one diagram per structure, shared prefixes, a failing case is a row."""

import dataclasses
import io
import json
import os

import numpy as np
import pytest

from trajadv_drake.apps.cli import main
from trajadv_drake.common import processes
from trajadv_drake.method.core.config import Gains
from trajadv_drake.runs import branching, closed_loop
from trajadv_drake.runs.closed_loop import build_closed_loop, run_on, simulate
from trajadv_drake.runs.scenario import HumanConfig, Scenario, WrenchPulse, load_scenario
from trajadv_drake.studies.paper import REALISTIC_SENSOR
from trajadv_drake.sweeps.sweep import run_sweep
from trajadv_drake.sweeps.sweep_file import load_sweep

BASE = Scenario(sensor=REALISTIC_SENSOR, duration=1.2)


def pushed(start: float, fx: float, **changes) -> Scenario:
    return dataclasses.replace(BASE, wrenches=[WrenchPulse(
        start=start, duration=0.4, wrench=[fx, 0, 0, 0, 0, 0])], **changes)


# Cases of one trunk pushing at two times, another seed, another psi_dot_upper.
CASES = {
    "early_help": pushed(0.3, 10.0),
    "early_against": pushed(0.3, -10.0),
    "late_help": pushed(0.6, 10.0),
    "late_side": pushed(0.6, 0.0),
    "none": BASE,
    "seed": pushed(0.6, 10.0, seed=7),
    "upper": pushed(0.6, 10.0, psi_dot_upper=2.5),
    "spring": dataclasses.replace(BASE, human=HumanConfig(
        model="spring", start=0.3, duration=0.6)),
    "spring_slow_aside": dataclasses.replace(BASE, human=HumanConfig(
        model="spring", start=0.5, duration=0.6, speed=0.5, offset=[0, 0.01, 0])),
}


@pytest.fixture(scope="module")
def alone():
    """Each case run alone on a diagram built for it."""
    return {name: run_on(build_closed_loop(s), s) for name, s in CASES.items()}


def assert_same_logs(log, expected, name):
    assert log.arrays.keys() == expected.arrays.keys()
    for key, array in expected.arrays.items():
        np.testing.assert_array_equal(log[key], array, err_msg=f"{name}: {key}")


def keep(name, scenario, log, error, seconds):
    return name, log, error


def test_the_plan_groups_cases_that_differ_only_in_pushes():
    chunks = branching.plan(CASES, jobs=1)
    trunks = {}
    for chunk in chunks:
        key = branching.prefix_key(chunk.cases[0][1]) if chunk.shared else id(chunk)
        trunks.setdefault(key, []).extend(name for name, _ in chunk.cases)
    assert sorted(sorted(names) for names in trunks.values()) == [
        ["early_against", "early_help", "late_help", "late_side", "none"],
        ["seed"], ["spring", "spring_slow_aside"], ["upper"]]
    # Each chunk of the trunk in order of branch time (the pushes' starts,
    # the duration for no push), the chunks one after the other.
    times = [branching.branch_time(s) for c in chunks if c.shared
             for _, s in c.cases if s.human.model == "scripted"]
    assert sorted(times) == [0.3, 0.3, 0.6, 0.6, 1.2]
    # The spring people's: when they take hold.
    assert [branching.branch_time(CASES[n]) for n in ("spring", "spring_slow_aside")] \
        == [0.3, 0.5]
    for chunk in chunks:
        own = [branching.branch_time(s) for _, s in chunk.cases]
        assert own == sorted(own)
    # More jobs, more chunks of the trunk (each job has work).
    assert sum(c.shared for c in branching.plan(CASES, jobs=2)) > sum(
        c.shared for c in chunks)


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_branched_case_is_the_case_run_alone(alone, jobs):
    results = {name: (log, error) for name, log, error in
               branching.run_cases(CASES, keep, jobs=jobs)}
    assert results.keys() == CASES.keys()
    for name, (log, error) in results.items():
        assert error is None, (name, error)
        assert_same_logs(log, alone[name], name)
    # The cases are not all alike: the helpful pushes advance psi.
    assert alone["early_help"]["psi"][-1] > alone["none"]["psi"][-1] + 0.05


def test_a_diagram_serves_every_scenario_of_its_structure(alone):
    loops = closed_loop.LOOPS
    first = loops.get(CASES["none"])
    built = loops.built
    for name in ("late_help", "none", "seed", "early_help", "late_help", "upper"):
        assert_same_logs(simulate(CASES[name]), alone[name], name)
    # Pushes, seeds and the method's numbers (psi_dot_upper) are the Context's.
    assert loops.built == built
    assert loops.get(CASES["seed"]) is first
    assert loops.get(CASES["upper"]) is first
    # Gains too: a run with other gains on the shared diagram is the run on
    # a diagram built for it, bit for bit.
    gains = dataclasses.replace(CASES["early_help"], controller=Gains(
        kp_linear=[300.0] * 3, kd_linear=[35.0] * 3, posture_kp=30.0,
        torque_limit=15.0))
    assert_same_logs(simulate(gains), run_on(build_closed_loop(gains), gains), "gains")
    assert loops.get(gains) is first and loops.built == built
    # What changes the diagram does not share it.
    assert loops.get(dataclasses.replace(CASES["none"], law="authors")) is not first
    # The spring person's plan is the Context's too.
    spring = loops.get(CASES["spring"])
    built = loops.built
    for name in ("spring_slow_aside", "spring", "spring_slow_aside"):
        assert_same_logs(simulate(CASES[name]), alone[name], name)
    assert loops.built == built
    assert loops.get(CASES["spring_slow_aside"]) is spring


def test_past_its_diagrams_a_worker_runs_a_chunk_in_a_child(alone, monkeypatch):
    monkeypatch.setattr(closed_loop.LOOPS, "capacity", 0)
    built = closed_loop.LOOPS.built
    chunk = next(c for c in branching.plan(CASES, jobs=1) if c.shared)
    results = branching.run_chunk(chunk, keep)
    assert closed_loop.LOOPS.built == built  # the child built it, and is gone
    for name, log, error in results:
        assert error is None
        assert_same_logs(log, alone[name], name)


def test_where_no_process_may_fork_the_work_runs_here(monkeypatch):
    """macOS: ``in_child`` and the local workers run in this process."""
    monkeypatch.setattr(processes, "CAN_FORK", False)
    pid = os.getpid()
    assert processes.in_child(os.getpid) == pid
    assert sorted(processes.map_unordered(pow, [(2, 3), (3, 2)], jobs=2)) == [8, 9]
    assert list(processes.map_unordered(os.getpid, [()], jobs=2)) == [pid]


def test_a_child_raises_its_error_here():
    assert processes.in_child(pow, 2, 10) == 1024
    with pytest.raises(ZeroDivisionError):
        processes.in_child(divmod, 1, 0)


def test_a_failing_case_is_its_row_and_the_others_run(alone):
    cases = {"blowup": pushed(0.3, 1e20), **{n: CASES[n] for n in ("late_help", "none")}}
    results = {name: (log, error) for name, log, error in
               branching.run_cases(cases, keep, jobs=1)}
    log, error = results["blowup"]
    assert log is None and isinstance(error, closed_loop.DivergedError)
    message = str(error)
    assert message.startswith("the closed loop diverged at t = 0.3")
    assert "under wrenches[0]" in message and "\n" not in message
    for name in ("late_help", "none"):  # after it in the same trunk
        assert results[name][1] is None
        assert_same_logs(results[name][0], alone[name], name)


SWEEP = """\
base:
  duration: 1.2
  sensor: {noise_std: [0.2, 0.2, 0.2, 0.005, 0.005, 0.005], cutoff: 20.0}
  wrenches: [{start: 0.6, duration: 0.4, wrench: [10, 0, 0, 0, 0, 0]}]
grid:
  wrenches[0].wrench[0]: [10, 1.0e20, -10]
  wrenches[0].start: [0.3, 0.6]
"""


@pytest.fixture(scope="module")
def failing_sweep(tmp_path_factory):
    root = tmp_path_factory.mktemp("failing")
    (root / "s.yaml").write_text(SWEEP)
    return root


def test_a_sweep_with_a_failing_case_finishes(failing_sweep, capsys):
    out = failing_sweep / "local"
    assert main(["sweep", str(failing_sweep / "s.yaml"), "--out", str(out),
                 "--jobs", "2", "--keep-logs"]) == 0
    err = capsys.readouterr().err
    assert "6 cases, 4 stable, 2 diverged, 0 failed with an error" in err
    rows = {row["case"]: row for row in run_sweep(
        load_sweep(failing_sweep / "s.yaml"), out, progress=io.StringIO())}
    failed = [case for case, row in rows.items() if row["diverged"]]
    assert failed == ["0002", "0003"]  # the 1e20 N push at either start
    assert all("under wrenches[0]" in rows[c]["diverged"] for c in failed)
    for case in ("0000", "0001", "0004", "0005"):
        assert not rows[case]["diverged"] and not rows[case]["error"]
    assert_cases_run_alone(failing_sweep / "s.yaml", out)


def assert_cases_run_alone(path, out):
    """Every case's kept log (those that did not diverge) is the case's alone."""
    from trajadv_drake.runs.run_log import RunLog

    for case in load_sweep(path).cases:
        summary = json.loads((out / "cases" / case.id / "summary.json").read_text())
        if "diverged" not in summary:
            expected = run_on(build_closed_loop(case.scenario), case.scenario)
            assert_same_logs(RunLog.load(out / "cases" / case.id), expected, case.id)


def test_a_sweep_on_a_dask_cluster_branches_alike(failing_sweep):
    distributed = pytest.importorskip(
        "distributed", reason="dask.distributed not installed (pip install -e '.[cluster]')")
    local = failing_sweep / "local"
    if not (local / "sweep.csv").exists():
        pytest.skip("needs test_a_sweep_with_a_failing_case_finishes")
    out = failing_sweep / "dask"
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2,
                                  processes=True, dashboard_address=None) as cluster:
        assert main(["sweep", str(failing_sweep / "s.yaml"), "--out", str(out),
                     "--keep-logs", "--scheduler", cluster.scheduler_address]) == 0
    assert (out / "sweep.csv").read_bytes() == (local / "sweep.csv").read_bytes()
    assert_cases_run_alone(failing_sweep / "s.yaml", out)


def test_a_sweep_whose_every_case_fails_exits_1(tmp_path, capsys):
    (tmp_path / "s.yaml").write_text(
        "base:\n  duration: 0.5\n  wrenches: [{start: 0.1, duration: 0.3, "
        "wrench: [1.0e20, 0, 0, 0, 0, 0]}]\n")
    assert main(["sweep", str(tmp_path / "s.yaml"), "--out", str(tmp_path / "o"),
                 "--jobs", "1"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("trajadv sweep: every case failed; see ")
    assert (tmp_path / "o" / "sweep.csv").exists()


def test_a_bad_push_in_run_is_one_line(tmp_path, capsys):
    (tmp_path / "s.yaml").write_text(
        "duration: 0.5\nwrenches: [{start: 0.1, duration: 0.3, "
        "wrench: [1.0e20, 0, 0, 0, 0, 0]}]\n")
    assert main(["run", str(tmp_path / "s.yaml"), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "the closed loop diverged at t = " in err[0], err
    assert "under wrenches[0]" in err[0]
    assert not (tmp_path / "o").exists()


def test_a_scenario_loaded_from_yaml_shares_the_structure_of_its_twin():
    yaml_twin = load_scenario(data="duration: 3.0\nseed: 4\n")
    assert closed_loop.structure_key(yaml_twin) == closed_loop.structure_key(
        dataclasses.replace(Scenario(), duration=1.0))
    assert branching.prefix_key(yaml_twin) != branching.prefix_key(Scenario())


def test_a_trunks_logs_are_reused_only_for_the_samples_recorded_alike():
    from trajadv_drake.runs.logger import LogPrefix, _shared_rows

    t = np.arange(5) * 0.01
    reading = np.ones((5, 6))
    reading[1] = np.nan  # a dropout is the same dropout
    arrays = {"t": t, "state": np.zeros((5, 4)), "wrench_measured": reading}
    prefix = LogPrefix({"t": t[:4], "state": np.zeros((4, 4)),
                        "wrench_measured": reading[:4].copy()}, {})
    assert _shared_rows(arrays, prefix) == 4
    prefix.recorded["state"][2, 3] = 1e-300  # any difference at all
    assert _shared_rows(arrays, prefix) == 2
    assert _shared_rows(arrays, None) == 0
