"""``docs/scenario.md``: every scenario key, its unit, default and range, from the dataclasses.

``trajadv scenario-reference --out docs/scenario.md`` writes it; a test fails
when the committed file and the dataclasses (``Scenario`` in
``runs.scenario`` and the sections it nests, some from ``config.py`` and
``choices.py`` of ``method``; their ``settings`` metadata) drift apart. The
page's header names the files they come from. It is made from the registries as they are
when it is made: a registered law's settings and controller's section are
on it (``trajadv scenario-reference --plugin MODULE``).
"""

from __future__ import annotations

import dataclasses
import sys
import typing
from pathlib import Path

from ..common.settings import Range
from ..robots import registry
from .scenario import Scenario

PATH = "docs/scenario.md"
TYPES = {float: "number", int: "integer", bool: "true or false", str: "string"}

def _robot_defaults() -> str:
    """What each iCub robot changes of the reference's defaults, in words."""
    parts = [f"`model.robot: {name}` brings " + ", ".join(
        f"`reference.{key}: {value}`" for key, value in entry.reference.items())
        for name, entry in registry.ROBOTS.items() if entry.reference]
    return "; ".join(parts) + " (a path within its reach)"


def _sources() -> str:
    """The files of the dataclasses the page is made from, package-relative
    (a plugin's: its module's name)."""
    root = Path(sys.modules[Scenario.__module__.split(".")[0]].__file__).parent.parent
    files = set()
    for _, schema, _, _ in _sections(Scenario):
        path = Path(sys.modules[schema.__module__].__file__)
        files.add(path.relative_to(root).as_posix() if path.is_relative_to(root)
                  else schema.__module__)
    files = sorted(files)
    return ", ".join(files[:-1]) + " and " + files[-1] if len(files) > 1 else files[0]


def _header() -> str:
    return f"""# Scenario reference

<!-- Generated from the dataclasses in {_sources()} by
`trajadv scenario-reference --out {PATH}`; do not edit. -->

A scenario is a YAML mapping with the keys below (`trajadv run SCENARIO.yaml`;
`scenarios/` has the reproduction's). Every key has a default, so `{{}}` is a
valid scenario; {_robot_defaults()}. A 6-vector is in the paper's order, `[fx, fy, fz, tx, ty, tz]`
(N for forces, N m for torques). An unknown key, a value of the wrong type or
one out of its range stops the run with a one-line error naming the key
(exit code 2). A nested key is written as a nested mapping:
`reference: {{axis: x}}` sets `reference.axis`. `.inf` is YAML's infinity.
"""


def _type(hint, plural: bool = False) -> str:
    """``number``, ``list of numbers``, ``list of lists of numbers``, ..."""
    if typing.get_origin(hint) is list:
        (item,) = typing.get_args(hint)
        return f"list{'s' if plural else ''} of {_type(item, plural=True)}"
    return TYPES[hint] + ("s" if plural else "")


def _value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return f"{value:g}".replace("inf", ".inf")
    if isinstance(value, list):
        return "[" + ", ".join(_value(v) for v in value) + "]"
    return str(value) or '""'


def _range(r: Range, hint) -> str:
    parts = []
    if r.size is not None:
        parts.append(f"{r.size} {r.items}")
    if r.item_size is not None:
        parts.append(f"each {r.item_size} {r.items}")
    bounds = r.bounds()
    numbers = "float" in str(hint)
    if numbers and r.finite:
        bounds = f"finite, {bounds}" if bounds else "finite"
    elif numbers and bounds:
        bounds += " (.inf allowed)"
    if bounds:
        listed = typing.get_origin(hint) is list
        parts.append(f"each {bounds}" if listed else bounds)
    if r.rule:
        parts.append(r.rule)
    return "; ".join(parts) or "any"


def _default(f: dataclasses.Field):
    if f.default_factory is not dataclasses.MISSING:
        return f.default_factory()
    return f.default


def _rows(schema, prefix: str) -> list[str]:
    hints = typing.get_type_hints(schema)
    rows = []
    for f in dataclasses.fields(schema):
        if "doc" not in f.metadata:
            continue  # a section of its own
        key = f"`{prefix}{f.name}`"
        unit = f.metadata["unit"] or ""
        cells = [key, _type(hints[f.name]), unit, f"`{_value(_default(f))}`",
                 _range(f.metadata["range"], hints[f.name]), f.metadata["doc"]]
        rows.append("| " + " | ".join(cells) + " |")
    return rows


def _table(schema, prefix: str) -> str:
    head = ("| key | type | unit | default | range | meaning |\n"
            "|---|---|---|---|---|---|\n")
    return head + "\n".join(_rows(schema, prefix)) + "\n"


def _summary(schema) -> str:
    first = (schema.__doc__ or "").strip().split("\n\n")[0]
    return first.replace("\n    ", " ").replace("``", "`")


def _optional(hint):
    """The dataclass of an ``Optional[dataclass]`` hint, else None."""
    args = [a for a in typing.get_args(hint) if a is not type(None)]
    if type(None) in typing.get_args(hint) and len(args) == 1 \
            and dataclasses.is_dataclass(args[0]):
        return args[0]
    return None


def _sections(schema, prefix: str = ""):
    """``(title, schema, key prefix, note)`` for the scenario and each nested section."""
    yield (f"`{prefix.rstrip('.')}`" if prefix else "Top level", schema, prefix, "")
    hints = typing.get_type_hints(schema)
    owners = registry.sections()
    for f in dataclasses.fields(schema):
        hint = hints[f.name]
        if dataclasses.is_dataclass(hint):
            yield from _sections(hint, f"{prefix}{f.name}.")
        elif _optional(hint) is not None:  # a robot's own section
            title, section, key, _ = next(_sections(_optional(hint), f"{prefix}{f.name}."))
            yield (title, section, key, f"Only for `model.robot: {owners[f.name]}`, "
                   "refused in any other robot's scenario.")
        elif typing.get_args(hint) and dataclasses.is_dataclass(typing.get_args(hint)[0]):
            (item,) = typing.get_args(hint)
            note = (f"A list, default `{_value(_default(f))}`; each item is a "
                    "mapping with these keys.")
            yield f"`{prefix}{f.name}[]`", item, f"{prefix}{f.name}[].", note


def markdown() -> str:
    """The scenario reference, as committed in ``docs/scenario.md``."""
    parts = [_header()]
    for title, schema, prefix, note in _sections(Scenario):
        parts.append(f"## {title}\n\n{_summary(schema)}"
                     + (f" {note}" if note else "") + "\n\n" + _table(schema, prefix))
    return "\n".join(parts)

