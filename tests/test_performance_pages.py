"""docs/performance.md's tables of one diagram for many Contexts are the
stored benchmarks (``benchmarks/shared_diagram.py``, ``benchmarks/compare.py``)."""

import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def table(page: str, name: str) -> list[list[str]]:
    body = page.split(f"<!-- {name}:begin -->")[1].split(f"<!-- {name}:end -->")[0]
    lines = [line for line in body.strip().splitlines()[2:] if line.startswith("|")]
    return [[cell.strip() for cell in line.strip("|").split("|")] for line in lines]


def stored(name: str) -> dict:
    return json.loads((ROOT / "docs" / "performance" / name).read_text())


def test_the_shared_diagram_table_is_the_stored_benchmark():
    page = (ROOT / "docs" / "performance.md").read_text()
    new, base = stored("shared_diagram.json"), stored("shared_diagram_base.json")
    assert base["revision"] == "010ff1e"
    rows = {row[0]: row[1:] for row in table(page, "shared")}
    for label, key in (("32 gains", "gains_over_seeds"),
                       ("32 psi_dot_upper", "psi_dot_upper_over_seeds")):
        assert rows[label] == [f"{new[key]:.2f}", f"{base[key]:.2f}"], label
        assert new["goals"][key]["pass"]  # at most 1.1
        assert not base["goals"][key]["pass"]  # a diagram per case was not
    for result in (new, base):
        assert result["settings"]["cases"] == 32
        assert result["settings"]["duration_s"] == 0.5
        assert result["settings"]["rounds"] == 3 and not result["settings"]["quick"]


def test_the_step_table_is_the_stored_comparison():
    page = (ROOT / "docs" / "performance.md").read_text()
    rows = {row[0]: row[1] for row in table(page, "step")}
    for label, name, period in (("10 ms", "compare_10ms.json", None),
                                ("1 ms", "compare_1khz.json", 0.001)):
        result = stored(name)
        assert result["base"] == "010ff1e" and result["control_period_s"] == period
        assert rows[label] == f"{result['new_over_base_median']:.3f}", label
        assert result["new_over_base_median"] <= 1.05  # the goal is met
