"""A setting's unit, meaning and allowed range, kept on its dataclass field.

``setting(default, unit=..., doc=..., ...)`` is ``dataclasses.field`` with that
metadata. The same metadata is checked (``violation``: the scenario's range
checks) and documented (``scenario_reference``, which writes
``docs/scenario.md``), so the two cannot drift apart. A rule that relates two
fields is checked by ``scenario.validate`` and only described here (``rule``).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Range:
    """What a value may be: bounds, choices, a list's length. Empty: anything of its type.

    In a list (or a list of lists), the bounds apply to each number.
    """

    low: float | None = None
    high: float | None = None
    low_open: bool = False  # low itself is excluded
    high_open: bool = False
    finite: bool = True  # False: .inf is allowed
    choices: tuple[str, ...] = ()
    size: int | None = None  # a list of exactly this many values
    item_size: int | None = None  # a list of lists of this many values each
    items: str = ""  # what the values are, e.g. "components [fx, ...]"
    rule: str = ""  # a rule across fields, checked in scenario.validate

    def bounds(self) -> str:
        """``> 0``, ``in (0, 0.002]``, ``x, y or z`` or ``""``."""
        if self.choices:
            *first, last = self.choices
            return f"{', '.join(first)} or {last}" if first else last
        low, high = _number(self.low), _number(self.high)
        if self.low is not None and self.high is not None:
            return (f"in {'(' if self.low_open else '['}{low}, {high}"
                    f"{')' if self.high_open else ']'}")
        if self.low is not None:
            return f"{'>' if self.low_open else '>='} {low}"
        if self.high is not None:
            return f"{'<' if self.high_open else '<='} {high}"
        return ""

    def contains(self, value) -> bool:
        if self.choices:
            return value in self.choices
        if self.low is not None and (value < self.low or
                                     (self.low_open and value == self.low)):
            return False
        return self.high is None or not (value > self.high or
                                         (self.high_open and value == self.high))


def _number(value) -> str:
    return "" if value is None else f"{value:g}"


def setting(default=dataclasses.MISSING, *, unit: str = "", doc: str,
            default_factory=dataclasses.MISSING, **range_):
    """A dataclass field with its unit, a one-line ``doc`` and its ``Range``."""
    metadata = {"unit": unit, "doc": doc, "range": Range(**range_)}
    if default_factory is not dataclasses.MISSING:
        return field(default_factory=default_factory, metadata=metadata)
    return field(default=default, metadata=metadata)


def _unit(f: dataclasses.Field) -> str:
    """The unit after a bound in a message; none for "-" or mixed units."""
    unit = f.metadata["unit"]
    return f" {unit}" if unit and unit != "-" and "," not in unit else ""


def violation(settings, where: str = "") -> str | None:
    """The first field of ``settings`` (a dataclass, walked into) out of its range.

    Returns a one-line message naming the field, e.g.
    ``controller.kp_linear[2] must be > 0, got -1.0``, or None.
    """
    for f in dataclasses.fields(settings):
        name = f"{where}.{f.name}" if where else f.name
        value = getattr(settings, f.name)
        if dataclasses.is_dataclass(value):
            found = violation(value, name)
        elif isinstance(value, list) and value and dataclasses.is_dataclass(value[0]):
            found = next((m for i, item in enumerate(value)
                          if (m := violation(item, f"{name}[{i}]"))), None)
        elif "range" in f.metadata:
            found = _value_violation(f, value, name)
        else:
            found = None
        if found:
            return found
    return None


def _value_violation(f: dataclasses.Field, value, name: str) -> str | None:
    r: Range = f.metadata["range"]
    named = [(name, value)]
    if isinstance(value, list):
        if r.size is not None and len(value) != r.size:
            return f"{name} must have {r.size} {r.items}, got {value!r}"
        named = [(f"{name}[{i}]", v) for i, v in enumerate(value)]
    if r.item_size is not None:
        for where, v in named:
            if len(v) != r.item_size:
                return f"{where} must have {r.item_size} {r.items}, got {v!r}"
        named = [(f"{where}[{j}]", x) for where, v in named for j, x in enumerate(v)]
    for where, v in named:
        if isinstance(v, float) and r.finite and not math.isfinite(v):
            return f"{where} must be finite, got {v!r}"
        if isinstance(v, float) and math.isnan(v):
            return f"{where} must be a number, got {v!r}"
        if not r.contains(v):
            return f"{where} must be {r.bounds()}{_unit(f)}, got {v!r}"
    return None
