"""A setting's unit, meaning and allowed range, kept on its dataclass field.

``setting(default, unit=..., doc=..., ...)`` is ``dataclasses.field`` with that
metadata. The same metadata is checked (``violation``: the scenario's range
checks) and documented (``scenario_reference``, which writes
``docs/scenario.md``), so the two cannot drift apart. A rule that relates two
fields is checked by ``scenario.validate`` and only described here (``rule``).

A registry adds settings to a dataclass of them when something is registered
(a law's, a controller's section): ``redefine`` re-creates the dataclass and
its subclasses in place, and ``Range.choices`` may be a function, read each
time, so a choice among the registered names is never a copy of them.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Iterable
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
    choices: tuple[str, ...] | Callable[[], tuple[str, ...]] = ()  # or what gives them
    size: int | None = None  # a list of exactly this many values
    item_size: int | None = None  # a list of lists of this many values each
    items: str = ""  # what the values are, e.g. "components [fx, ...]"
    rule: str = ""  # a rule across fields, checked in scenario.validate

    def options(self) -> tuple[str, ...]:
        """The choices, a function's read now (a registry's names)."""
        return tuple(self.choices() if callable(self.choices) else self.choices)

    def bounds(self) -> str:
        """``> 0``, ``in (0, 0.002]``, ``x, y or z`` or ``""``."""
        if self.choices:
            *first, last = self.options()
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
            return value in self.options()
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


# What ``dataclass`` writes into a class; ``redefine`` writes them anew.
_GENERATED = ("__init__", "__repr__", "__eq__", "__hash__", "__match_args__",
              "__lt__", "__le__", "__gt__", "__ge__", "__setattr__", "__delattr__")


def field_names(cls) -> dict[str, type]:
    """Every field name of the dataclass ``cls`` and of its dataclass
    subclasses, to the first class that has it."""
    names = {f.name: cls for f in dataclasses.fields(cls)}
    for sub in cls.__subclasses__():
        if dataclasses.is_dataclass(sub):
            names = field_names(sub) | names
    return names


def redefine(cls, *, add: dict | None = None, after: str | None = None,
             remove: Iterable[str] = ()) -> None:
    """Adds fields to the dataclass ``cls`` and removes others, in place.

    ``add``: name to ``(type, Field)`` (a ``setting``), inserted after the
    field ``after`` (None: last); ``remove``: names of ``cls``'s own fields.
    ``cls`` and its dataclass subclasses are re-created as the same class
    objects, so every reference to them stays valid (an import, an
    ``isinstance``, pickling by name), and every other field keeps its
    ``Field``: its default and metadata. For dataclasses whose special methods
    are ``dataclass``'s own.
    """
    annotations = {name: hint for name, hint in cls.__dict__["__annotations__"].items()
                   if name not in set(remove)}
    for name in set(cls.__dict__["__annotations__"]) - set(annotations):
        if name in cls.__dict__:
            delattr(cls, name)
    at = list(annotations).index(after) + 1 if after else len(annotations)
    items = list(annotations.items())
    new = [(name, hint) for name, (hint, _) in (add or {}).items()]
    cls.__annotations__ = dict(items[:at] + new + items[at:])
    for name, (_, declared) in (add or {}).items():
        setattr(cls, name, declared)
    _recreate(cls)


def _recreate(cls) -> None:
    """``cls`` through ``dataclass`` again, its fields restored, then its subclasses."""
    own = cls.__dict__["__annotations__"]
    for f in dataclasses.fields(cls):
        if f.name in own and not isinstance(cls.__dict__.get(f.name), dataclasses.Field):
            setattr(cls, f.name, f)
    params = cls.__dataclass_params__
    for name in _GENERATED:
        if name in cls.__dict__:
            delattr(cls, name)
    dataclass(cls, init=params.init, repr=params.repr, eq=params.eq,
              order=params.order, unsafe_hash=params.unsafe_hash,
              frozen=params.frozen)
    for sub in cls.__subclasses__():
        if "__dataclass_fields__" in sub.__dict__:
            _recreate(sub)
