"""The package's folders are layers: a module imports only its own layer and
those below it, no two modules import each other (directly or round a
longer cycle), no module is over 450 lines and no library function over 60.
Inside ``method`` its sub-packages are layers too (``METHOD_ORDER``)."""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "trajadv_drake"
# Lowest first; studies and sweeps are side by side (neither imports the other).
ORDER = {"common": 0, "method": 1, "world": 2, "robots": 3, "runs": 4,
         "studies": 5, "sweeps": 5, "apps": 6}
# method's own layers: the task protocol, the core (psi, laws, classifier,
# reference, settings), the controllers, whole-body control, and the
# method's builder at method's top (""), which wires them all.
METHOD_ORDER = {"tasks": 0, "core": 1, "controllers": 2, "whole_body": 3, "": 4}
MODULES = sorted(p for p in PACKAGE.rglob("*.py") if p.parent != PACKAGE)
MAX_FUNCTION_LINES = 60


def absolute_imports(path: Path, root: Path = PACKAGE) -> set[tuple[str, ...]]:
    """The dotted paths below ``root`` that ``path`` imports from, as parts."""
    folder = list(path.parent.relative_to(root).parts)
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            module = node.module.split(".") if node.module else []
            if node.level:
                package = folder[:len(folder) - node.level + 1] + module
                if not package:  # the package root: only its version
                    assert [a.name for a in node.names] == ["__version__"], path
                    continue
            elif module[:1] == [root.name]:
                package = module[1:]
            else:
                continue
            found.add(tuple(package))
        elif isinstance(node, ast.Import):
            found |= {tuple(a.name.split(".")[1:]) for a in node.names
                      if a.name.startswith(root.name + ".")}
    return found


def imported_layers(path: Path, root: Path = PACKAGE) -> set[str]:
    """The layers of ``trajadv_drake`` that ``path`` imports from."""
    return {parts[0] for parts in absolute_imports(path, root) if parts}


def method_layer(parts: tuple[str, ...]) -> str:
    """The method sub-layer of a module path below ``method`` ("" at its top)."""
    return parts[1] if len(parts) > 2 and parts[1] in METHOD_ORDER else ""


def test_every_module_lives_in_a_layer():
    assert {p.name for p in PACKAGE.glob("*.py")} == {"__init__.py", "__main__.py"}
    assert {p.relative_to(PACKAGE).parts[0] for p in MODULES} == set(ORDER)
    method = {p.relative_to(PACKAGE / "method").parts[0] for p in MODULES
              if (PACKAGE / "method") in p.parents and p.parent != PACKAGE / "method"}
    assert method == set(METHOD_ORDER) - {""}


@pytest.mark.parametrize("path", MODULES, ids=lambda p: "/".join(p.relative_to(PACKAGE).parts))
def test_imports_only_go_down(path):
    layer = path.relative_to(PACKAGE).parts[0]
    for other in imported_layers(path):
        assert other in ORDER, f"{path.name} imports an unknown layer {other!r}"
        assert ORDER[other] < ORDER[layer] or other == layer, (
            f"{layer}/{path.name} imports {other}, a layer above or beside it")
    if layer == "method":
        mine = method_layer(path.relative_to(PACKAGE).with_suffix("").parts)
        for parts in absolute_imports(path):
            if parts[:1] == ("method",):
                other = method_layer(parts + ("x",))
                assert METHOD_ORDER[other] <= METHOD_ORDER[mine], (
                    f"method/{mine}/{path.name} imports method/{other}, above it")
    assert len(path.read_text().splitlines()) <= 450, f"{path.name} is over 450 lines"


@pytest.mark.parametrize("path", MODULES, ids=lambda p: "/".join(p.relative_to(PACKAGE).parts))
def test_no_function_is_over_sixty_lines(path):
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            lines = node.end_lineno - node.lineno + 1
            assert lines <= MAX_FUNCTION_LINES, f"{node.name} is {lines} lines"


def test_the_check_catches_an_import_upwards(tmp_path):
    core = tmp_path / "method" / "core"
    core.mkdir(parents=True)
    bad = core / "bad.py"
    bad.write_text("from ...runs.scenario import Scenario\n"
                   "from ..whole_body.contacts import Contact\n")
    assert imported_layers(bad, tmp_path) == {"runs", "method"}
    assert ("method", "whole_body", "contacts") in absolute_imports(bad, tmp_path)


def module_name(path: Path, root: Path) -> str:
    """``layer.module`` under ``root``; a folder's ``__init__.py`` is the
    folder's name (``layer``, or ``root``'s own name for the package)."""
    parts = path.relative_to(root).with_suffix("").parts
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts) or root.name


def import_graph(root: Path) -> dict[str, set[str]]:
    """Which of ``root``'s modules each of them imports, from their AST.

    Every import counts, also those inside functions: ``from .x import y``
    and ``from ..layer.x import y`` import ``x``; ``from . import x`` imports
    the module ``x`` if there is one, else the folder's ``__init__``;
    ``import root.layer.x`` and ``from root.layer.x import y`` likewise.
    """
    paths = sorted(root.rglob("*.py"))
    modules = {module_name(p, root) for p in paths}

    def targets(package: list[str], names: list[str]) -> set[str]:
        """What ``from package import names`` imports of ``modules``."""
        base = ".".join(package) or root.name
        subs = {f"{'.'.join(package)}.{n}".lstrip(".") for n in names}
        found = subs & modules
        if base in modules and (not names or subs - modules):
            found.add(base)  # a name that is no module comes from base
        return found

    graph = {}
    for path in paths:
        name = module_name(path, root)
        folder = list(path.parent.relative_to(root).parts)
        found = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                module = node.module.split(".") if node.module else []
                if node.level:
                    package = folder[:len(folder) - node.level + 1] + module
                elif module[:1] == [root.name]:
                    package = module[1:]
                else:
                    continue  # outside the package
                found |= targets(package, [a.name for a in node.names])
            elif isinstance(node, ast.Import):
                for alias in node.names:
                    parts = alias.name.split(".")
                    if parts[0] == root.name:
                        found |= targets(parts[1:], [])
        found.discard(name)
        graph[name] = found
    return graph


def import_cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan's)."""
    index, low, stack, on_stack, cycles = {}, {}, [], set(), []

    def visit(node):
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for other in sorted(graph.get(node, ())):
            if other not in index:
                visit(other)
                low[node] = min(low[node], low[other])
            elif other in on_stack:
                low[node] = min(low[node], index[other])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                cycles.append(sorted(component))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return cycles


def test_no_import_cycles():
    graph = import_graph(PACKAGE)
    # The graph sees the package's real edges, lazy ones too.
    assert "studies.comparison_figures" in graph["studies.comparison"]
    assert "common.interrupts" in graph["apps.cli"]
    assert import_cycles(graph) == []


def test_the_check_catches_a_planted_cycle(tmp_path):
    root = tmp_path / "trajadv_drake"
    (root / "studies").mkdir(parents=True)
    (root / "runs").mkdir()
    for folder in (root, root / "studies", root / "runs"):
        (folder / "__init__.py").write_text("")
    # a -> b by `from . import b`, b -> c by `from .c import y` (inside a
    # function), c -> a by an absolute import; d imports a but is no part
    # of the cycle; runs.e is imported by `from ..runs import e`.
    (root / "studies" / "a.py").write_text("from . import b\n")
    (root / "studies" / "b.py").write_text("def f():\n    from .c import y\n")
    (root / "studies" / "c.py").write_text(
        "import trajadv_drake.studies.a\nfrom ..runs import e\ny = 1\n")
    (root / "studies" / "d.py").write_text("from trajadv_drake.studies.a import z\n")
    (root / "runs" / "e.py").write_text("")
    graph = import_graph(root)
    assert graph["studies.a"] == {"studies.b"}
    assert graph["studies.c"] == {"studies.a", "runs.e"}
    assert import_cycles(graph) == [["studies.a", "studies.b", "studies.c"]]
    (root / "studies" / "c.py").write_text("y = 1\n")
    assert import_cycles(import_graph(root)) == []
