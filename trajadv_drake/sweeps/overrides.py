"""Dotted keys with list indices, ``wrenches[0].wrench[0]``, set in YAML data.

A key names one place in a scenario's YAML tree: mapping keys joined by dots,
each optionally followed by list indices in brackets. ``apply`` replaces the
value there; the place must already exist (the tree is the complete dump of a
scenario, so every field does), so a misspelt key or an index past a list's
end is an error that names the key.
"""

from __future__ import annotations

import copy
import re

from ..common.errors import InputError

_PART = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)")
_INDEX = re.compile(r"\[(\d+)\]")


class OverrideError(InputError):
    """A dotted key that is malformed or names no place in the tree."""


def parse_key(key: str) -> tuple[str | int, ...]:
    """``"wrenches[0].wrench[2]"`` -> ``("wrenches", 0, "wrench", 2)``."""
    if not isinstance(key, str):
        raise OverrideError(f"key {key!r}: expected a dotted key such as "
                        "'wrenches[0].wrench[0]'")
    parts: list[str | int] = []
    for piece in key.split("."):
        match = _PART.fullmatch(piece)
        if match is None:
            raise OverrideError(f"key '{key}': '{piece}' is not NAME or NAME[INDEX]")
        parts.append(match.group(1))
        parts.extend(int(i) for i in _INDEX.findall(match.group(2)))
    return tuple(parts)


def apply(tree: dict, overrides: dict[str, object]) -> dict:
    """A copy of ``tree`` with each ``key: value`` of ``overrides`` set."""
    tree = copy.deepcopy(tree)
    for key, value in overrides.items():
        parts = parse_key(key)
        node = tree
        for depth, part in enumerate(parts):
            where = _name(parts[:depth + 1])
            if isinstance(part, int):
                if not isinstance(node, list):
                    raise OverrideError(f"key '{key}': {_name(parts[:depth])} is not a list")
                if part >= len(node):
                    raise OverrideError(f"key '{key}': {where} is out of range "
                                    f"({len(node)} items)")
            elif not isinstance(node, dict) or part not in node:
                raise OverrideError(f"key '{key}': unknown key '{where}'")
            if depth == len(parts) - 1:
                node[part] = copy.deepcopy(value)
            else:
                node = node[part]
    return tree


def _name(parts) -> str:
    text = ""
    for part in parts:
        text += f"[{part}]" if isinstance(part, int) else (
            f".{part}" if text else part)
    return text
