"""Docstrings and comments name modules that exist.

In the package's docstrings and comments, a backquoted ``name.py`` is a
module of the package (or a file of the repository), and ``layer.module``
(and ``trajadv_drake.layer.module``) is a module of that layer. (A
``module.name`` is not checked: ``controller.mode`` is a scenario key.)
"""

import ast
import io
import re
import tokenize
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "trajadv_drake"
TOKEN = re.compile(r"``?([A-Za-z_][\w.]*\.py|[A-Za-z_]\w*(?:\.\w+)+)``?")


def texts(path: Path):
    """``(line, text)`` of the docstrings and comments of ``path``."""
    source = path.read_text()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef,
                             ast.AsyncFunctionDef)):
            doc = ast.get_docstring(node, clean=False)
            if doc:
                yield node.body[0].lineno, doc
    for token in tokenize.generate_tokens(io.StringIO(source).readline):
        if token.type == tokenize.COMMENT:
            yield token.start[0], token.string


def repository_file(root: Path, name: str) -> bool:
    """Whether ``name`` is a path from ``root`` or a file's name in its folders."""
    return (root / name).exists() or any(
        next((root / folder).rglob(Path(name).name), None) is not None
        for folder in ("tests", "benchmarks", "models", "scenarios", "sweeps")
        if (root / folder).is_dir())


def stale_names(package: Path) -> list[str]:
    """``path:line: token`` for each backquoted module name that does not resolve."""
    modules = {p.relative_to(package).with_suffix("").as_posix().replace("/", "."): p
               for p in package.rglob("*.py") if p.name != "__init__.py"}
    layers = {p.name for p in package.iterdir() if (p / "__init__.py").is_file()}
    by_stem = {}
    for name, path in modules.items():
        by_stem.setdefault(name.rsplit(".", 1)[-1], []).append(path)
    found = []
    for path in sorted(package.rglob("*.py")):
        for line, text in texts(path):
            for token in TOKEN.findall(text):
                parts = token.split(".")
                if token.endswith(".py"):
                    ok = Path(token).stem in by_stem or repository_file(package.parent, token)
                elif parts[0] == package.name:
                    ok = ".".join(parts[1:3]) in modules or parts[1:2] == ["models"]
                elif parts[0] in layers:
                    ok = ".".join(parts[:2]) in modules
                else:
                    continue  # not a module's name: a key, a file, an attribute
                if not ok:
                    found.append(f"{path.relative_to(package.parent)}:{line}: {token}")
    return found


def test_docstrings_and_comments_name_modules_that_exist():
    assert stale_names(PACKAGE) == []


def test_the_check_finds_a_stale_name(tmp_path):
    package = tmp_path / "trajadv_drake"
    (package / "runs").mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "runs" / "__init__.py").write_text("")
    (package / "runs" / "metrics.py").write_text(
        '"""See ``runs.metrics``, ``metrics.py``, ``trajadv_drake.runs.metrics``,\n'
        '``visualization.py`` and ``runs.visualization``."""\n'
        "def rms():\n    pass  # ``trajadv_drake.runs.old``\n")
    assert stale_names(package) == [
        "trajadv_drake/runs/metrics.py:1: visualization.py",
        "trajadv_drake/runs/metrics.py:1: runs.visualization",
        "trajadv_drake/runs/metrics.py:4: trajadv_drake.runs.old",
    ]
