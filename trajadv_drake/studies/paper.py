"""The paper's experiments as scenarios: Table I's pushes, the real-robot push.

Table I's six test wrenches each push the right foot for 0.75 s at
``PUSH_START``, while the reference moves in +x, with ``psi_dot_upper = 10``;
``none`` has no wrench and ``none_ideal`` no wrench and an ideal sensor (the
paper's Fig. 3 floor). ``continuous`` is the real-robot scenario: a +x push
from t = 30 s to the end. Each has the assumed realistic sensor noise
(``REALISTIC_SENSOR``) but ``none_ideal``.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

from ..runs.scenario import Scenario, SensorConfig, WrenchPulse, dump_scenario

# Table I (forces in N); "assistive" is the paper's classification.
TABLE_I = {
    "a": ([10, 0, 0, 0, 0, 0], True),
    "b": ([5, 10, 0, 0, 0, 0], True),
    "c": ([5, 0, 10, 0, 0, 0], True),
    "d": ([-10, 0, 0, 0, 0, 0], False),
    "e": ([0, -10, 0, 0, 0, 0], False),
    "f": ([0, 0, 10, 0, 0, 0], False),
}
PUSH_START = 8.0  # s: psi = t = 8 is in the reference's +x phase (7.5 to 12.5 s)
TABLE_DURATION = 20.0  # s
CONTINUOUS_START = 30.0  # s, as in the paper's real-robot run
CONTINUOUS_DURATION = 60.0  # s
CONTINUOUS_FORCE = 10.0  # N along +x
CONTINUOUS_RAMP = 0.5  # s
# An assumed F/T noise profile (no figures for iCub's foot sensor are given in
# the paper): white noise of 0.2 N / 0.005 N m std, and residual offsets after
# the usual zeroing at start-up of 0.1 N / 0.002 N m.
REALISTIC_SENSOR = SensorConfig(
    noise_std=[0.2, 0.2, 0.2, 0.005, 0.005, 0.005],
    bias=[0.1, -0.1, 0.1, 0.002, -0.002, 0.002], cutoff=20.0)

NO_PUSH = ("none", "none_ideal")  # no wrench; realistic and ideal sensor


def paper_scenarios(base: Scenario | None = None) -> dict[str, Scenario]:
    """The reproduction's runs: Table I's a..f, ``none``, ``none_ideal``, ``continuous``.

    ``base`` gives every setting but the pushes and the duration (and the
    sensor of ``none_ideal``, which has none of its noise); by default the
    paper's, with the assumed realistic sensor noise.
    """
    base = base or Scenario(sensor=REALISTIC_SENSOR)

    def with_pushes(duration, pushes):
        return dataclasses.replace(base, duration=duration, wrenches=pushes)

    runs = {name: with_pushes(TABLE_DURATION, [WrenchPulse(
        start=PUSH_START, duration=0.75, wrench=[float(f) for f in wrench])])
        for name, (wrench, _) in TABLE_I.items()}
    runs["none"] = with_pushes(TABLE_DURATION, [])
    runs["none_ideal"] = dataclasses.replace(runs["none"], sensor=SensorConfig())
    runs["continuous"] = with_pushes(CONTINUOUS_DURATION, [WrenchPulse(
        start=CONTINUOUS_START, duration=math.inf,
        wrench=[CONTINUOUS_FORCE, 0, 0, 0, 0, 0], ramp=CONTINUOUS_RAMP)])
    return runs


def write_scenarios(folder: Path) -> None:
    """Writes the reproduction's scenarios as YAML (the ``scenarios/`` folder)."""
    folder.mkdir(parents=True, exist_ok=True)
    for name, scenario in paper_scenarios().items():
        (folder / f"{name}.yaml").write_text(dump_scenario(scenario))
