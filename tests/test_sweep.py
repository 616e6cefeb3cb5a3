"""trajadv sweep: the sweep file, its cases, the two executors, the outputs, resuming."""

import csv
import io
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from trajadv_drake.apps.cli import main
from trajadv_drake.common.errors import InputError
from trajadv_drake.runs.scenario import dump_scenario, load_scenario
from trajadv_drake.sweeps import sweep_case
from trajadv_drake.sweeps.heatmap import heat_maps
from trajadv_drake.sweeps.overrides import apply, parse_key
from trajadv_drake.sweeps.sweep import run_sweep
from trajadv_drake.sweeps.sweep_file import Stability, build_sweep, load_sweep
from trajadv_drake.sweeps.sweep_progress import SweepProgress

# 8 cases of 1 s: a push from t = 0.2 s, while the
# reference moves in +x, along +x (assistive) or +y (agnostic).
TINY = """\
base:
  duration: 1.0
  wrenches: [{start: 0.2, duration: 0.5, wrench: [10, 0, 0, 0, 0, 0]}]
grid:
  psi_dot_upper: [2, 10]
polar:
  key: wrenches[0].wrench
  magnitude: [5, 40]
  direction: [xy:0, xy:90]
"""
N_TINY = 8


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    """The tiny sweep run once on the local pool: (sweep file, out dir, rows)."""
    root = tmp_path_factory.mktemp("sweep")
    path = root / "tiny.yaml"
    path.write_text(TINY)
    out = root / "local"
    rows = run_sweep(load_sweep(path), out, jobs=2, progress=io.StringIO())
    return path, out, rows


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


# --- dotted keys ---------------------------------------------------------

def test_parse_key_splits_names_and_indices():
    assert parse_key("wrenches[0].wrench[2]") == ("wrenches", 0, "wrench", 2)
    assert parse_key("sensor.noise_std[0]") == ("sensor", "noise_std", 0)
    assert parse_key("psi_dot_upper") == ("psi_dot_upper",)
    for bad in ("a..b", "a[x]", "[0]", "a[0", "a.b]", ""):
        with pytest.raises(InputError, match="key"):
            parse_key(bad)


def test_apply_sets_a_copy_and_names_the_missing_place():
    tree = {"wrenches": [{"wrench": [1, 2, 3]}], "seed": 0}
    new = apply(tree, {"wrenches[0].wrench[1]": 9, "seed": 4})
    assert new == {"wrenches": [{"wrench": [1, 9, 3]}], "seed": 4}
    assert tree["wrenches"][0]["wrench"] == [1, 2, 3]
    with pytest.raises(InputError, match=r"wrenches\[1\] is out of range \(1 items\)"):
        apply(tree, {"wrenches[1].wrench[0]": 1})
    with pytest.raises(InputError, match="unknown key 'wrenches\\[0\\].force'"):
        apply(tree, {"wrenches[0].force": 1})
    with pytest.raises(InputError, match="seed is not a list"):
        apply(tree, {"seed[0]": 1})


# --- the sweep file --------------------------------------------------------

def test_cases_are_the_grid_times_the_polar_axes_in_order():
    sweep = build_sweep(yaml.safe_load(TINY))
    assert list(sweep.axes) == ["psi_dot_upper", "polar.magnitude",
                                "polar.direction"]
    assert [c.id for c in sweep.cases] == [f"{i:04d}" for i in range(N_TINY)]
    # The last axis varies fastest.
    expected = [(p, m, d) for p in (2, 10) for m in (5, 40)
                for d in ("xy:0", "xy:90")]
    for case, (p, m, d) in zip(sweep.cases, expected):
        assert tuple(case.values.values()) == (p, m, d)
        s = case.scenario
        assert s.psi_dot_upper == p
        force = [m, 0, 0] if d == "xy:0" else [0, m, 0]
        assert s.wrenches[0].wrench == force + [0, 0, 0]
        # Everything else is the base's.
        assert s.duration == 1.0 and s.wrenches[0].start == 0.2


def test_polar_directions_are_unit_vectors_in_their_planes():
    spec = {"base": {"wrenches": [{}]},
            "polar": {"key": "wrenches[0].wrench", "magnitude": [10],
                      "direction": ["xy:45", "xz:90", "xz:-135", "yz:180"]}}
    forces = [c.scenario.wrenches[0].wrench[:3]
              for c in build_sweep(spec).cases]
    h = 10 / math.sqrt(2)
    np.testing.assert_allclose(forces, [[h, h, 0], [0, 0, 10], [-h, 0, -h],
                                        [0, -10, 0]], atol=1e-12)
    assert forces[1] == [0, 0, 10]  # exact on the axes


def test_random_draws_are_seeded_and_the_same_at_every_grid_point():
    spec = {"base": {"wrenches": [{}]}, "grid": {"psi_dot_upper": [2, 5]},
            "random": {"n": 3, "seed": 7,
                       "uniform": {"wrenches[0].wrench[1]": [-10, 10],
                                   "sensor.bias[0]": [0, 0.5]}}}
    sweep = build_sweep(spec)
    assert len(sweep.cases) == 6
    assert list(sweep.cases[0].values) == ["psi_dot_upper",
                                           "wrenches[0].wrench[1]", "sensor.bias[0]"]
    assert sweep.random_keys == ["wrenches[0].wrench[1]", "sensor.bias[0]"]
    rng = np.random.default_rng(7)
    fy, bias = rng.uniform(-10, 10, 3), rng.uniform(0, 0.5, 3)
    for i, case in enumerate(sweep.cases):
        assert case.scenario.psi_dot_upper == (2, 5)[i // 3]
        assert case.scenario.wrenches[0].wrench[1] == fy[i % 3]
        assert case.scenario.sensor.bias[0] == bias[i % 3]
    assert build_sweep(spec).cases[4].values == sweep.cases[4].values


def test_a_base_path_is_relative_to_the_sweep_file(tmp_path):
    (tmp_path / "scen").mkdir()
    (tmp_path / "scen" / "base.yaml").write_text("duration: 2.5\n")
    (tmp_path / "s.yaml").write_text("base: scen/base.yaml\n")
    (case,) = load_sweep(tmp_path / "s.yaml").cases
    assert case.scenario == load_scenario(data="duration: 2.5\n")
    assert load_sweep(tmp_path / "s.yaml").stability == Stability()


def test_a_relative_urdf_is_the_sweep_files_in_the_base_and_the_cases(tmp_path):
    arm = Path(__file__).parent / "six_joint_arm.urdf"
    (tmp_path / "robots").mkdir()
    (tmp_path / "robots" / "arm.urdf").write_text(arm.read_text())
    (tmp_path / "robots" / "other.urdf").write_text(arm.read_text())
    model = "{robot: urdf, urdf: robots/arm.urdf, base: base, frame: hand}"
    (tmp_path / "s.yaml").write_text(
        f"base: {{model: {model}, sensor: {{kind: ideal}}, reference: {{amplitude: 0.02}}}}\n"
        "grid: {model.urdf: [robots/other.urdf]}\n")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    cwd = os.getcwd()
    try:
        os.chdir(elsewhere)
        (case,) = load_sweep(tmp_path / "s.yaml").cases
    finally:
        os.chdir(cwd)
    assert case.scenario.model.urdf == str((tmp_path / "robots" / "other.urdf").resolve())


BAD_SWEEPS = {
    "unknown section": ("gird: {psi_dot_upper: [2]}\n", "unknown key 'gird'"),
    "unknown scenario key": ("grid: {psi_dot_uper: [2]}\n",
                             "sweep case 0000 (psi_dot_uper=2): key 'psi_dot_uper'"),
    "index past the pushes": (
        "base: {wrenches: [{}]}\ngrid: {'wrenches[1].wrench[0]': [1]}\n",
        "wrenches[1] is out of range"),
    "one bad case": ("grid: {psi_dot_upper: [2, 0.5, 5]}\n",
                     "sweep case 0001 (psi_dot_upper=0.5): psi_dot_upper must be >= 1"),
    "a bad value in a list": (
        "base: {wrenches: [{}]}\ngrid: {'wrenches[0].wrench[0]': [1, .nan]}\n",
        "sweep case 0001 (wrenches[0].wrench[0]=nan): wrenches[0].wrench[0] must be finite"),
    "bad base": ("base: {duration: -1}\n", "sweep base: duration must be"),
    "empty grid list": ("grid: {seed: []}\n", "sweep grid: seed must be a non-empty list"),
    "repeated value": ("grid: {seed: [1, 2, 1]}\n",
                       "sweep grid: seed must not repeat a value, got 1"),
    "bad direction": ("base: {wrenches: [{}]}\npolar: {key: 'wrenches[0].wrench', "
                      "magnitude: [1], direction: ['xw:10']}\n", "PLANE:DEGREES"),
    "reversed bounds": ("random: {n: 2, uniform: {seed: [3, 1]}}\n",
                        "sweep random: uniform: seed must be [low, high]"),
    "overlapping keys": ("base: {wrenches: [{}]}\ngrid: {'wrenches[0].wrench[0]': [1]}\n"
                         "polar: {key: 'wrenches[0].wrench', magnitude: [1], "
                         "direction: ['xy:0']}\n", "set the same value"),
    "unknown threshold": ("stability: {max_error: 1}\n",
                          "sweep stability: unknown key 'max_error'"),
    "a key given twice": ("grid: {seed: [1]}\ngrid: {seed: [2]}\n",
                          "duplicate key 'grid' (line 2)"),
    "not UTF-8": (b"grid: {seed: [1]}\n\xff\xfe\x00", "not UTF-8 text"),
}


@pytest.mark.parametrize("case", BAD_SWEEPS, ids=list(BAD_SWEEPS))
def test_bad_sweep_exits_2_with_one_line_before_anything_runs(
        case, tmp_path, capsys):
    text, message = BAD_SWEEPS[case]
    if isinstance(text, bytes):
        (tmp_path / "bad.yaml").write_bytes(text)
    else:
        (tmp_path / "bad.yaml").write_text(text)
    out = tmp_path / "out"
    assert main(["sweep", str(tmp_path / "bad.yaml"), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1, err
    assert err.startswith("trajadv sweep: error: ")
    assert message in err
    assert not out.exists()


def test_jobs_below_1_exits_2_naming_jobs(tiny, tmp_path, capsys):
    path, _, _ = tiny
    assert main(["sweep", str(path), "--out", str(tmp_path / "o"),
                 "--jobs", "0"]) == 2
    err = capsys.readouterr().err
    assert err == "trajadv sweep: error: --jobs must be an integer >= 1, got 0\n"
    # The library says so too, naming the option it comes from.
    with pytest.raises(InputError, match=r"^--jobs must be an integer >= 1, got 0$"):
        run_sweep(load_sweep(path), tmp_path / "o", jobs=0)
    assert not (tmp_path / "o").exists()


# --- running it ------------------------------------------------------------

def test_csv_rows_are_the_cases_summaries(tiny):
    path, out, rows = tiny
    table = read_csv(out / "sweep.csv")
    assert [r["case"] for r in table] == [f"{i:04d}" for i in range(N_TINY)]
    assert list(table[0])[:4] == ["case", "psi_dot_upper", "polar.magnitude",
                                  "polar.direction"]
    assert list(table[0])[-3:] == ["diverged", "error", "stable"]
    for row in table:
        summary = json.loads((out / "cases" / row["case"] / "summary.json")
                             .read_text())
        for key, value in summary.items():
            if key in ("scenario", "versions"):
                assert key not in row
            elif value is None:  # time_to_goal_s of the sinusoid
                assert row[key] == "", key
            elif isinstance(value, list):  # warnings
                assert row[key] == "; ".join(value), key
            else:  # every scalar, written exactly
                assert type(value)(row[key]) == value, key
        assert sorted(p.name for p in (out / "cases" / row["case"]).iterdir()) \
            == ["scenario.yaml", "summary.json"]  # no log without --keep-logs
        assert load_scenario(out / "cases" / row["case"] / "scenario.yaml") \
            == load_sweep(path).cases[int(row["case"])].scenario


def test_results_follow_the_paper(tiny):
    """+x pushes advance psi, +y pushes are rejected; psi_dot stays under its bound."""
    _, _, rows = tiny
    for row in rows:
        assert row["max_psi_dot"] <= row["psi_dot_upper"] + 1e-12
        if row["polar.direction"] == "xy:0":
            # The closed-loop test's bound on an assistive run's lead.
            assert row["advancement_s"] > 0.1
        else:
            # psi = t: a float sum of control periods (reproduction's 1e-9).
            assert abs(row["advancement_s"]) < 1e-9
    # A larger psi_dot_upper gives at least as much advancement.
    by = {(r["psi_dot_upper"], r["polar.magnitude"], r["polar.direction"]):
          r["advancement_s"] for r in rows}
    assert by[(10, 5, "xy:0")] > by[(2, 5, "xy:0")]


def test_stable_is_the_four_conditions(tiny):
    _, _, rows = tiny
    limits = Stability()
    for row in rows:
        expected = (row["saturated_steps"] == 0
                    and row["max_lyapunov"] <= limits.max_lyapunov
                    and row["max_tracking_error_m"] <= limits.max_tracking_error_m)
        assert row["stable"] == expected
    assert {r["stable"] for r in rows} == {True, False}  # 40 N along +x is not
    base = {"max_lyapunov": 0.1, "saturated_steps": 0,
            "max_tracking_error_m": 0.01, "advancement_s": 1.0}
    assert sweep_case.stable(base, limits)
    for change in ({"saturated_steps": 1}, {"max_lyapunov": 1.5},
                   {"max_tracking_error_m": 0.03}, {"advancement_s": math.nan},
                   {"diverged": "the closed loop diverged"}):
        assert not sweep_case.stable({**base, **change}, limits), change
    assert not sweep_case.stable(base, Stability(max_tracking_error_m=0.005))


def test_heat_maps_for_each_pair_and_their_cells(tiny, tmp_path):
    _, out, rows = tiny
    names = sorted(p.name for p in (out / "heatmaps").iterdir())
    pairs = ["polar.magnitude__polar.direction",
             "psi_dot_upper__polar.direction", "psi_dot_upper__polar.magnitude"]
    assert names == sorted(f"{p}{s}" for p in pairs for s in (".png", ".svg"))
    assert all((out / "heatmaps" / n).stat().st_size > 1000 for n in names)
    from trajadv_drake.sweeps.heatmap import _cells
    axes = load_sweep(tiny[0]).axes
    adv = _cells(rows, "polar.magnitude", "polar.direction", axes,
                 "advancement_s", np.max)
    # Cell (5 N, xy:0): the larger of the two psi_dot_upper values' runs.
    cell = [r["advancement_s"] for r in rows
            if r["polar.magnitude"] == 5 and r["polar.direction"] == "xy:0"]
    assert len(cell) == 2 and adv[0, 0] == max(cell)
    fraction = _cells(rows, "polar.magnitude", "polar.direction", axes,
                      "stable", np.mean)
    assert fraction[0, 1] == np.mean([r["stable"] for r in rows if
                                      r["polar.magnitude"] == 40
                                      and r["polar.direction"] == "xy:0"])
    assert heat_maps(rows, {"psi_dot_upper": [2, 10]}, tmp_path) == []


def test_dask_cluster_gives_the_same_results(tiny, tmp_path):
    distributed = pytest.importorskip(
        "distributed", reason="dask.distributed not installed (pip install -e '.[cluster]')")
    path, local, _ = tiny
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1,
                                  processes=False, dashboard_address=None) as cluster:
        assert main(["sweep", str(path), "--out", str(tmp_path / "dask"),
                     "--scheduler", cluster.scheduler_address]) == 0
    assert (tmp_path / "dask" / "sweep.csv").read_bytes() == \
        (local / "sweep.csv").read_bytes()
    for case in (local / "cases").iterdir():
        assert (tmp_path / "dask" / "cases" / case.name / "summary.json"
                ).read_bytes() == (case / "summary.json").read_bytes()
    for picture in (local / "heatmaps").iterdir():  # PNG and SVG alike
        assert (tmp_path / "dask" / "heatmaps" / picture.name).read_bytes() == \
            picture.read_bytes()


def test_unreachable_scheduler_is_one_line(tiny, tmp_path, capsys, monkeypatch):
    pytest.importorskip("distributed", reason="dask.distributed not installed")
    monkeypatch.setattr("trajadv_drake.common.processes.CONNECT_TIMEOUT", "0.5s")
    path, _, _ = tiny
    assert main(["sweep", str(path), "--out", str(tmp_path / "o"),
                 "--scheduler", "tcp://127.0.0.1:9"]) == 2
    err = capsys.readouterr().err
    assert "--scheduler tcp://127.0.0.1:9: cannot connect" in err
    assert len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


def test_keep_logs_writes_each_log(tmp_path):
    (tmp_path / "s.yaml").write_text("base: {duration: 0.3}\n")
    assert main(["sweep", str(tmp_path / "s.yaml"), "--out", str(tmp_path / "o"),
                 "--keep-logs", "--jobs", "1"]) == 0
    case = tmp_path / "o" / "cases" / "0000"
    with np.load(case / "log.npz") as log:
        summary = json.loads((case / "summary.json").read_text())
        assert summary["max_lyapunov"] == float(log["lyapunov"].max())
    assert not (tmp_path / "o" / "heatmaps").exists()  # fewer than two axes


def test_a_failed_case_is_finished_and_unstable(tmp_path):
    from trajadv_drake.runs.closed_loop import DivergedError

    scenario = load_scenario(data="duration: 0.1\n")
    for case_id, error, key, line in [
            ("0003", DivergedError("the closed loop diverged: tau is not finite"),
             "diverged", "the closed loop diverged: tau is not finite"),
            ("0004", RuntimeError("a solver failed\nand said more"),
             "error", "RuntimeError: a solver failed")]:
        result = sweep_case.case_result(case_id, scenario, None, error, 0.0)
        sweep_case.write_case(tmp_path, result)
        summary = sweep_case.read_summary(tmp_path, case_id)
        assert summary[key] == line
        assert summary["scenario"] == dump_scenario(scenario)
        assert not sweep_case.stable(summary, Stability())


# --- resuming --------------------------------------------------------------

def test_rerun_skips_every_finished_case(tiny, tmp_path, capsys):
    path, local, _ = tiny
    again = tmp_path / "again"
    shutil.copytree(local, again)
    stamps = {p: p.stat().st_mtime_ns for p in again.glob("cases/*/summary.json")}
    assert main(["sweep", str(path), "--out", str(again)]) == 0
    err = capsys.readouterr().err
    assert f"skipping {N_TINY} of {N_TINY} cases" in err
    assert "running" not in err
    assert stamps == {p: p.stat().st_mtime_ns
                      for p in again.glob("cases/*/summary.json")}
    assert (again / "sweep.csv").read_bytes() == (local / "sweep.csv").read_bytes()


def test_a_finished_case_of_another_sweep_is_an_error(tiny, tmp_path, capsys):
    path, local, _ = tiny
    other = tmp_path / "other"
    shutil.copytree(local, other)
    summary = other / "cases" / "0002" / "summary.json"
    data = json.loads(summary.read_text())
    data["scenario"] = data["scenario"].replace("psi_dot_upper: 2.0",
                                                "psi_dot_upper: 3.0")
    summary.write_text(json.dumps(data))
    assert main(["sweep", str(path), "--out", str(other)]) == 2
    err = capsys.readouterr().err
    assert "case 0002" in err and "another scenario" in err


def test_killed_sweep_resumes_losing_only_the_cases_in_flight(tiny, tmp_path,
                                                              capsys):
    path, local, _ = tiny
    out = tmp_path / "killed"
    # The command as a user runs it, one process, killed without warning.
    proc = subprocess.Popen(
        [sys.executable, "-m", "trajadv_drake.apps.cli", "sweep", str(path), "--out",
         str(out), "--jobs", "1"], stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.monotonic() + 120
    try:
        while len(list(out.glob("cases/*/summary.json"))) < 2:
            assert proc.poll() is None and time.monotonic() < deadline
            time.sleep(0.005)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    finished = sorted(p.parent.name for p in out.glob("cases/*/summary.json"))
    assert 2 <= len(finished) < N_TINY
    assert not (out / "sweep.csv").exists()
    # A case folder caught half-written is not finished, and is cleared.
    (out / "cases" / ".0007.partial-x").mkdir()
    (out / "cases" / ".0007.partial-x" / "summary.json").write_text("{}")
    capsys.readouterr()
    assert main(["sweep", str(path), "--out", str(out), "--jobs", "2"]) == 0
    err = capsys.readouterr().err
    assert f"skipping {len(finished)} of {N_TINY} cases" in err
    assert f"running {N_TINY - len(finished)} cases" in err
    assert (out / "sweep.csv").read_bytes() == (local / "sweep.csv").read_bytes()
    assert sorted(p.name for p in (out / "cases").iterdir()) == \
        [f"{i:04d}" for i in range(N_TINY)]


# --- progress ---------------------------------------------------------------

def test_progress_off_a_terminal_prints_every_tenth(monkeypatch):
    stream = io.StringIO()
    progress = SweepProgress(25, skipped=5, stream=stream)
    progress.start = 0.0  # each run takes 0.5 s
    monkeypatch.setattr("trajadv_drake.sweeps.sweep_progress.time.perf_counter",
                        lambda: progress.done * 0.5)
    for _ in range(20):
        progress.update()
    lines = stream.getvalue().splitlines()
    assert len(lines) == 10  # every 2 of the 20 left
    assert lines[0].startswith("[7/25] cases  28.0%, 5 skipped")
    # 2 runs in 1 s so far: 18 left take 9 s.
    assert lines[0].endswith("elapsed 00m01s, ETA 00m09s")
    assert lines[-1].startswith("[25/25]") and "ETA" not in lines[-1]
