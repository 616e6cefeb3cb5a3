"""The benchmarks' harness and floors: rounds, ratios, goals; the floor's shape.

The benchmarks are scripts in ``benchmarks/``; their shared ``harness`` and
the framework floor are imported from there.
"""

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import harness


def toy(values):
    """A benchmark whose measure gives ``values`` one round after another."""
    given = iter(values)
    return harness.Benchmark(
        name="toy", settings={"rounds": len(values)}, quick={"rounds": 1},
        measures={"a": lambda settings: next(given), "b": lambda settings: 2.0},
        derived={"a_over_b": harness.ratio("a", "b")},
        goals={"a_over_b": harness.Goal(">=", 1.0, "a at least b")},
        table=("a", "a_over_b"))


def test_values_are_medians_over_rounds_and_ratios_are_per_round(tmp_path, capsys):
    out = tmp_path / "toy.json"
    assert harness.main([toy([1.0, 3.0, 4.0])], "toy", ["--out", str(out)]) == 0
    results = json.loads(out.read_text())
    assert results["a"] == 3.0
    assert results["runs"]["a_over_b"] == [0.5, 1.5, 2.0]
    assert results["a_over_b"] == 1.5
    assert results["goals"]["a_over_b"]["pass"] is True
    assert {"cores", "python", "drake", "load_average_before",
            "load_average_after"} <= set(results["machine"])
    assert "met     a at least b" in capsys.readouterr().out
    assert harness.main([toy([1.0])], "toy", ["--quick"]) == 1
    assert "NOT MET a at least b" in capsys.readouterr().out


def test_a_tree_of_values_takes_the_median_of_each_leaf():
    assert harness.median_tree([{"x": {"y": 1.0}, "w": [0]},
                                {"x": {"y": 5.0}, "w": [1]},
                                {"x": {"y": 2.0}, "w": [2]}]) == {"x": {"y": 2.0}, "w": [0]}


def test_a_measure_two_benchmarks_share_runs_once_a_round():
    calls = []

    def shared(settings):
        calls.append(1)
        return 1.0

    one = harness.Benchmark(name="one", measures={"s": shared})
    two = harness.Benchmark(name="two", measures={"s": shared})
    harness.run([one, two], {"rounds": 2})
    assert len(calls) == 2


def test_the_framework_floor_has_the_closed_loops_shape():
    from framework_floor import shape_differences

    from trajadv_drake.runs.scenario import Scenario

    assert shape_differences(Scenario()) == []


def test_the_callbacks_found_are_every_function_drake_calls():
    from callback_count import count_callbacks

    from trajadv_drake.runs.scenario import Scenario

    counter = count_callbacks(Scenario(duration=0.3), (0.1, 0.3))
    assert counter.counts
    assert sum(counter.counts.values()) == sum(counter.entries.values())
