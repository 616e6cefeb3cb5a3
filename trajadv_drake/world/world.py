"""What a robot's entry adds to the station: its ``World``.

A robot entry (``robots.registry.RobotEntry``) builds its plant, the task
the method tracks on it, the human and the reading the method gets, into
the station's builder, and says what else the run needs of them:

- ``outputs``: ports the station exports by name besides the ones every
  station has (a controller input of the same name in the method is
  connected to each: the feet's measured forces for a whole-body
  controller's contact switch, say);
- ``columns``: the ``Columns`` the run's log adds for this world (recorded
  ports, columns derived after the run, summary fields);
- ``set_person`` and ``seed``: what a run sets in its Context (the human's
  plan, the noise's seed), so runs that differ only in them share a diagram;
- ``initial_positions``: the plant's positions at t = 0;
- ``controller_data``: what a controller choice of this robot reads
  besides the task (a whole-body controller's contacts and posture plan);
- ``failure``: ``"raise"``: a run Drake cannot finish is an error;
  ``"record"``: its log up to there is kept and its summary says why.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import OutputPort

FAILURES = ("raise", "record")


@dataclass
class Columns:
    """What a task or a world adds to a run's log, declared once.

    ``recorded``: ports (state outputs, or functions of the plant's state)
    the run's logger samples every control period, by log name.
    ``derive(arrays)``: columns computed after the run from the log's
    arrays (the recorded ones, and every run's), by name.
    ``summarize(arrays, summary)``: the summary fields they add, given the
    arrays and the fields every run has.
    """

    recorded: dict[str, OutputPort] = field(default_factory=dict)
    derive: Callable[[dict], dict] | None = None
    summarize: Callable[[dict, dict], dict] | None = None


@dataclass
class World:
    """One robot's world in the station; see the module docstring."""

    plant: MultibodyPlant
    task: object  # a method.tasks.task.Task
    path: object  # the task's ReferencePath
    wrench_applied: OutputPort  # the human's wrench as it acts (Drake order)
    wrench_measured: OutputPort  # what the method reads (Drake order; NaN: none)
    set_person: Callable  # (root_context, scenario) -> None
    seed: Callable  # (root_context, seed) -> None
    initial_positions: np.ndarray
    outputs: dict[str, OutputPort] = field(default_factory=dict)
    columns: Columns = field(default_factory=Columns)
    controller_data: object = None
    failure: str = "raise"
    parts: dict = field(default_factory=dict)  # its systems, by name, for studies
