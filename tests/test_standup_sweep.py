"""`trajadv sweep` and `trajadv run` on stand-up scenarios: the cases run, a run that does
not stand up says why, and a seat out of the legs' reach is refused before anything runs."""

import csv
import json
from pathlib import Path

import numpy as np
import yaml

from trajadv_drake.apps.cli import main
from trajadv_drake.robots import icub_standup
from trajadv_drake.sweeps.sweep_file import load_sweep

ROOT = Path(__file__).resolve().parents[1]
# 3 s stand-ups: a 2.2 s rise stands, a 1.5 s rise falls (the committed sweep's
# 1.5 s rise falls from this seat too).
BASE = {"duration": 3.0, "psi_dot_upper": 1.0, "model": {"robot": "icub"},
        "standup": {"seat_height": 0.20, "start": 0.3, "rise_time": 2.2}}


def write_sweep(path: Path, grid: dict) -> Path:
    path.write_text(yaml.safe_dump({"base": BASE, "grid": grid}))
    return path


def test_the_committed_sweep_file_loads_its_grid():
    sweep = load_sweep(ROOT / "sweeps" / "standup.yaml")
    assert len(sweep.cases) == 20
    assert all(c.scenario.model.robot == "icub" for c in sweep.cases)
    heights = {c.scenario.standup.seat_height for c in sweep.cases}
    assert min(heights) == icub_standup.SEAT_RANGE[0]
    assert max(heights) == icub_standup.SEAT_RANGE[1]


def test_a_standup_sweep_runs_and_a_fall_is_a_row_that_says_why(tmp_path, capsys):
    spec = write_sweep(tmp_path / "s.yaml", {"standup.rise_time": [2.2, 1.0]})
    out = tmp_path / "out"
    assert main(["sweep", str(spec), "--out", str(out), "--jobs", "2", "--keep-logs"]) == 0
    with open(out / "sweep.csv", newline="") as f:
        stands, falls = list(csv.DictReader(f))
    assert stands["stood_up"] == stands["stable"] == "True" and stands["why_not"] == ""
    assert stands["error"] == "" and float(stands["max_foot_slip_m"]) < 0.005
    assert falls["stood_up"] == falls["stable"] == "False" and falls["fell"] == "True"
    assert falls["why_not"].startswith("fell: the CoM went ") and falls["error"] == ""
    assert "\n" not in falls["why_not"]
    # Each case's folder is a run's: its log and summary.
    summary = json.loads((out / "cases" / "0001" / "summary.json").read_text())
    assert summary["stood_up"] is False and summary["why_not"] == falls["why_not"]
    log = np.load(out / "cases" / "0000" / "log.npz")
    assert log["seat_force"].shape == (len(log["t"]), 3)
    assert (out / "heatmaps").is_dir() is False  # one axis: no pair to map
    assert "Traceback" not in capsys.readouterr().err
    # Run again: both cases are finished, nothing runs.
    assert main(["sweep", str(spec), "--out", str(out)]) == 0
    assert "skipping 2 of 2 cases" in capsys.readouterr().err


def test_a_run_that_falls_ends_with_stood_up_false_and_why(tmp_path, capsys):
    scenario = tmp_path / "fast.yaml"
    scenario.write_text(yaml.safe_dump({**BASE, "standup": {**BASE["standup"],
                                                             "rise_time": 1.0}}))
    assert main(["run", str(scenario), "--out", str(tmp_path / "out")]) == 0
    out = capsys.readouterr()
    assert "Traceback" not in out.err
    assert "did not stand up: fell: the CoM went " in out.out
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["stood_up"] is False and summary["fell"] is True
    assert 0.3 < summary["fell_s"] < 3.0  # measured, after the lean began
    assert summary["why_not"].startswith("fell:") and summary["time_to_stand_s"] is None
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [
        "log.npz", "scenario.yaml", "summary.json"]


def test_a_seat_out_of_reach_is_refused_before_the_run(tmp_path, capsys):
    high = icub_standup.SEAT_RANGE[1] + 0.05
    scenario = tmp_path / "high.yaml"
    scenario.write_text(yaml.safe_dump({**BASE, "standup": {**BASE["standup"],
                                                             "seat_height": high}}))
    assert main(["run", str(scenario), "--out", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("trajadv run: error: standup.seat_height") and err.count("\n") == 1
    assert not (tmp_path / "run").exists()
    # In a sweep: the whole sweep is refused, naming the case and the key; no folder.
    spec = write_sweep(tmp_path / "s.yaml", {"standup.seat_height": [0.20, high]})
    assert main(["sweep", str(spec), "--out", str(tmp_path / "sweep")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("trajadv sweep: error: sweep case 0001") and err.count("\n") == 1
    assert "standup.seat_height" in err
    assert not (tmp_path / "sweep").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["high.yaml", "s.yaml"]
