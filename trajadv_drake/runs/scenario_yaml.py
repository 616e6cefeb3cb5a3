"""A scenario's YAML, read: the file's text, its parse, its types.

The first checks of ``scenario.load_scenario``, each a one-line
ScenarioError: a file that cannot be read or is not UTF-8, text that is not
YAML or gives a key twice (YAML would let the last win), and a value of the
wrong type or an unknown key (``check_types``, walking the parsed YAML
against the scenario's dataclasses, before Drake's ``yaml_load_typed``).
Before the types, a scenario's ``plugins`` are imported (``plugins``).
"""

from __future__ import annotations

import dataclasses
import typing
from pathlib import Path

import yaml
from pydrake.common.yaml import yaml_load_typed

from ..common.errors import InputError

_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # LibYAML's, when built in


class ScenarioError(InputError):
    """A scenario that cannot be run; the message is one line naming the field."""


class _UniqueKeyLoader(_LOADER):
    """The safe loader, refusing a mapping that repeats a key (YAML's last
    would silently win)."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = key_node.value if isinstance(key_node, yaml.ScalarNode) else None
            if key is not None and key in seen:
                raise ScenarioError(
                    f"duplicate key '{key}' (line {key_node.start_mark.line + 1})")
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


def parse_yaml(data: str, what: str):
    """``data`` parsed as safe YAML; ScenarioError naming ``what`` (e.g.
    ``scenario``) for invalid YAML or a repeated key."""
    try:
        return yaml.load(data, Loader=_UniqueKeyLoader)
    except ScenarioError as e:
        raise ScenarioError(f"{what}: {e}") from None
    except yaml.YAMLError as e:
        raise ScenarioError(f"{what} is not valid YAML: {_yaml_problem(e)}") from None


def load_typed(schema, data: str, defaults, what: str):
    """Drake's ``yaml_load_typed``; its own parser (PyYAML's pure-Python one,
    stricter than LibYAML's, e.g. on a tab) may still refuse ``data``."""
    try:
        return yaml_load_typed(schema=schema, data=data, defaults=defaults)
    except yaml.YAMLError as e:
        raise ScenarioError(f"{what} is not valid YAML: {_yaml_problem(e)}") from None


def _yaml_problem(error: yaml.YAMLError) -> str:
    """What PyYAML found wrong, and the line, on one line."""
    problem = getattr(error, "problem", None)
    mark = getattr(error, "problem_mark", None)
    if problem and mark is not None:
        return f"{problem} (line {mark.line + 1})"
    lines = str(error).splitlines()
    return lines[0] if lines else type(error).__name__


def read_text(path: str | Path, what: str) -> str:
    """The UTF-8 text of ``path``; ScenarioError naming ``what`` and the file."""
    try:
        return Path(path).read_text(encoding="utf-8")
    except OSError as e:
        raise ScenarioError(f"cannot read {what} {path}: {e.strerror}") from None
    except UnicodeDecodeError:
        raise ScenarioError(f"cannot read {what} {path}: not UTF-8 text "
                            "(a YAML file is)") from None


def check_types(schema, value, where: str) -> None:
    """Walks YAML data against a dataclass schema; names the first bad field."""
    if dataclasses.is_dataclass(schema):
        if not isinstance(value, dict):
            raise ScenarioError(f"{where or 'scenario'}: expected a mapping")
        hints = typing.get_type_hints(schema)
        for key, item in value.items():
            name = f"{where}.{key}" if where else str(key)
            if key not in hints:
                raise ScenarioError(f"unknown key '{name}'")
            check_types(hints[key], item, name)
    elif typing.get_origin(schema) is list:
        if not isinstance(value, list):
            raise ScenarioError(f"{where}: expected a list")
        (item_type,) = typing.get_args(schema)
        for i, item in enumerate(value):
            check_types(item_type, item, f"{where}[{i}]")
    elif schema is float:
        if isinstance(value, bool) or not (isinstance(value, (int, float))
                                           or _is_float_text(value)):
            raise ScenarioError(f"{where}: expected a number, got {value!r}")
    elif schema is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ScenarioError(f"{where}: expected an integer, got {value!r}")
    elif schema is bool:
        if not isinstance(value, bool):
            raise ScenarioError(f"{where}: expected true or false, got {value!r}")
    elif schema is str and not isinstance(value, str):
        raise ScenarioError(f"{where}: expected a string, got {value!r}")


def _is_float_text(value) -> bool:
    """A YAML 1.2 float that PyYAML's 1.1 resolver leaves as text (``1e-4``)."""
    if not isinstance(value, str):
        return False
    try:
        float(value)
    except ValueError:
        return False
    return True


def given(tree: dict, key: str) -> bool:
    """Whether the YAML ``tree`` gives the dotted ``key``."""
    for part in key.split("."):
        if not isinstance(tree, dict) or part not in tree:
            return False
        tree = tree[part]
    return True


def without(value, drop: set[str], where: str = ""):
    """``value`` (a dataclass) as an instance of a dataclass made without the
    fields ``drop`` names (dotted, below ``where``); the others as they are."""
    kept = []
    for f in dataclasses.fields(value):
        name = f"{where}.{f.name}" if where else f.name
        if name in drop:
            continue
        item = getattr(value, f.name)
        if dataclasses.is_dataclass(item) and any(d.startswith(name + ".") for d in drop):
            item = without(item, drop, name)
            kept.append((f.name, type(item), item))
        else:
            kept.append((f.name, typing.get_type_hints(type(value))[f.name], item))
    trimmed = dataclasses.make_dataclass(type(value).__name__, [(n, k) for n, k, _ in kept])
    return trimmed(**{n: v for n, _, v in kept})
