"""Masks: the rows of a task's 6-vector that it constrains (``task.Task.mask``).

Drake order ``[wx, wy, wz, vx, vy, vz]``, as TSID's ``setMask`` on a 6D task:
``POSE`` (all six, the paper's), ``POSITION``, ``ORIENTATION``; ``MASKS``
names them (a scenario's ``controller.task``). No Drake here: the settings
(``config``) read the names.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ...common.errors import InputError

ROW_NAMES = ("wx", "wy", "wz", "vx", "vy", "vz")
POSE = (True,) * 6
POSITION = (False,) * 3 + (True,) * 3
ORIENTATION = (True,) * 3 + (False,) * 3
MASKS = {"pose": POSE, "position": POSITION, "orientation": ORIENTATION}


def check_mask(mask: Sequence[bool], owner: str) -> tuple[bool, ...]:
    """``mask`` as 6 booleans; an InputError naming ``owner`` otherwise."""
    values = tuple(mask) if isinstance(mask, Sequence | np.ndarray) else ()
    if len(values) != 6 or not all(isinstance(v, bool | np.bool_) for v in values):
        raise InputError(f"{owner}: mask must be 6 booleans [wx, wy, wz, vx, "
                         f"vy, vz], got {mask!r}")
    if not any(values):
        raise InputError(f"{owner}: mask constrains no row; give at least one")
    return tuple(bool(v) for v in values)


def mask_name(mask: Sequence[bool]) -> str:
    """``pose``, ``position``, ``orientation``, or the rows by name (``wx, vz``)."""
    mask = tuple(mask)
    for name, known in MASKS.items():
        if mask == known:
            return name
    return ", ".join(row for row, kept in zip(ROW_NAMES, mask) if kept)


def row_index(rows: Sequence[int]) -> slice | np.ndarray:
    """``rows`` as an index into a 6-vector: a slice where they are
    contiguous (a view, as cheap as no index), else the indices."""
    rows = np.asarray(rows, dtype=int)
    if rows.size and np.array_equal(rows, np.arange(rows[0], rows[-1] + 1)):
        return slice(int(rows[0]), int(rows[-1]) + 1)
    return rows
