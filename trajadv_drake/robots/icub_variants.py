"""The whole-body iCub of any installed ``icub-models`` robot (``model.variant``).

The default, ``icub_whole_body.SOURCE_ROBOT``, is the committed model. Any
other robot of the installed ``icub-models`` with the authors' 23 joints is
generated the same way (``icub_whole_body.generate``: byte-stable) into a
cache, ``$XDG_CACHE_HOME/trajadv_drake/icub_whole_body/<icub-models
version>/<robot>`` (``~/.cache`` without it), once; nothing is downloaded.
A robot the package does not have, or one that lacks a joint the stand-up
needs, is refused in one line naming it.
"""

from __future__ import annotations

import importlib.metadata
import os
from pathlib import Path

import icub_models

from ..common.errors import InputError
from . import icub_whole_body as wb
from .icub_model import committed_model

KEY = "model.variant"


def cache_root() -> Path:
    """Where generated variants are kept."""
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "trajadv_drake" / "icub_whole_body"


def variant_violation(name: str) -> str | None:
    """Why ``name`` is no ``icub-models`` robot (one line), or None."""
    if not name or name == wb.SOURCE_ROBOT:
        return None
    robots = sorted(icub_models.get_robot_names())
    if name not in robots:
        return f"{KEY} must be a robot of icub-models, one of {', '.join(robots)}; got {name!r}"
    return None


def variant_model(name: str) -> Path:
    """The whole-body model file of the robot ``name`` (empty: the default)."""
    if not name or name == wb.SOURCE_ROBOT:
        return committed_model(wb.MODEL_FILE)
    problem = variant_violation(name)
    if problem:
        raise InputError(problem)
    version = importlib.metadata.version("icub-models")
    folder = cache_root() / version / name
    path = folder / wb.MODEL_FILE
    if not path.is_file():
        try:
            wb.generate(folder, name)
        except InputError as e:
            reason = str(e).removeprefix("--source: ")
            raise InputError(f"{KEY} {name!r}: {reason}") from None
    return path
