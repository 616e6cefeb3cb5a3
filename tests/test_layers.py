"""The package's folders are layers: a module imports only its own layer and
those below it, and no module is over 450 lines."""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "trajadv_drake"
# Lowest first; studies and sweeps are side by side (neither imports the other).
ORDER = {"common": 0, "method": 1, "world": 2, "robots": 3, "runs": 4,
         "studies": 5, "sweeps": 5, "apps": 6}
MODULES = sorted(p for p in PACKAGE.rglob("*.py") if p.parent != PACKAGE)


def imported_layers(path: Path) -> set[str]:
    """The layers of ``trajadv_drake`` that ``path`` imports from."""
    layer = path.parent.name
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level == 1:
                found.add(layer)
            elif node.level == 2 and node.module:
                found.add(node.module.split(".")[0])
            elif node.level == 2:  # the package root: only its version
                assert [a.name for a in node.names] == ["__version__"], path
            elif (node.module or "").startswith("trajadv_drake."):
                found.add(node.module.split(".")[1])
        elif isinstance(node, ast.Import):
            found |= {a.name.split(".")[1] for a in node.names
                      if a.name.startswith("trajadv_drake.")}
    return found


def test_every_module_lives_in_a_layer():
    assert {p.name for p in PACKAGE.glob("*.py")} == {"__init__.py", "__main__.py"}
    assert {p.parent.name for p in MODULES} == set(ORDER)


@pytest.mark.parametrize("path", MODULES, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_imports_only_go_down(path):
    layer = path.parent.name
    for other in imported_layers(path):
        assert other in ORDER, f"{path.name} imports an unknown layer {other!r}"
        assert ORDER[other] < ORDER[layer] or other == layer, (
            f"{layer}/{path.name} imports {other}, a layer above or beside it")
    assert len(path.read_text().splitlines()) <= 450, f"{path.name} is over 450 lines"


def test_the_check_catches_an_import_upwards(tmp_path):
    method = tmp_path / "method"
    method.mkdir()
    bad = method / "bad.py"
    bad.write_text("from ..runs.scenario import Scenario\n")
    assert imported_layers(bad) == {"runs"}
