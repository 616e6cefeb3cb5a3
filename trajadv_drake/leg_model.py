"""The right leg's model, ``models/icub_right_leg.urdf``, as its header says to make it.

``generate(Path('models'))`` is ``icub_model.generate`` for ``icub_leg.LIMB``;
the committed leg's header names this command (and must stay byte-identical).
"""

from __future__ import annotations

import pathlib

from . import icub_model
from .icub_leg import LIMB


def generate(out_dir: pathlib.Path, robot: str = icub_model.SOURCE_ROBOT
             ) -> pathlib.Path:
    """Writes the leg's URDF and meshes into ``out_dir`` (``icub_model.generate``)."""
    return icub_model.generate(out_dir, LIMB, robot)
