"""How long the reference check (``trajadv_drake.runs.reachability``) adds to a run.

Times ``check_scenario_reference`` on an already built closed loop, as
``simulate`` calls it, once a round (``harness``: the median over
``--rounds``, default 5): for the default 20 s run (``default_s``), the
position task (``position_task_s``), a refused reference (``refused_s``;
the notes give its message), the reproduction's eight runs (one check over
all of them, as ``runs.branching`` does: ``reproduction_s``) and an
aperiodic path (the sinusoid with its period hidden: every 0.1 of psi over
the whole run is solved: ``aperiodic_s``). Goal: ``default_s`` < 0.5 s.

    .venv/bin/python benchmarks/reachability.py --out reach.json
"""

from __future__ import annotations

import sys
import time

from harness import Benchmark, Goal, Measured, main

from trajadv_drake.common.errors import InputError
from trajadv_drake.runs.closed_loop import closed_loop_for
from trajadv_drake.runs.reachability import (
    check_reference,
    check_scenario_reference,
    scenario_psi_end,
)
from trajadv_drake.runs.scenario import load_scenario
from trajadv_drake.studies.paper import paper_scenarios


class Aperiodic:
    """A path with no period: the check samples all of it."""

    def __init__(self, path):
        self._path = path
        self.period = self.end = None

    def evaluate(self, psi):
        return self._path.evaluate(psi)


def timed(key: str, check) -> Measured:
    """The seconds of ``check()`` and its outcome: ``ok`` or the InputError's message."""
    outcome = "ok"
    start = time.perf_counter()
    try:
        check()
    except InputError as e:
        outcome = str(e)
    return Measured({key: time.perf_counter() - start}, {"outcome": outcome})


def scenario_check(key: str, text: str):
    """A measure: the check of the scenario ``text`` on its loop."""
    def measure(settings: dict) -> Measured:
        scenario = load_scenario(data=text)
        loop = closed_loop_for(scenario)
        return timed(key, lambda: check_scenario_reference(
            loop.plant, loop.station.frame, loop.path, [scenario]))
    return measure


def reproduction(settings: dict) -> Measured:
    runs = paper_scenarios()
    loop = closed_loop_for(runs["none"])
    return timed("reproduction_s", lambda: check_scenario_reference(
        loop.plant, loop.station.frame, loop.path, runs.values()))


def aperiodic(settings: dict) -> Measured:
    scenario = load_scenario(data="{}")
    loop = closed_loop_for(scenario)
    return timed("aperiodic_s", lambda: check_reference(
        loop.plant, loop.station.frame, Aperiodic(loop.path), scenario_psi_end(scenario)))


BENCHMARK = Benchmark(
    name="reachability", settings={"rounds": 5}, quick={"rounds": 1},
    measures={"default_s": scenario_check("default_s", "{}"),
              "position_task_s": scenario_check(
                  "position_task_s", "controller: {task: position}"),
              "refused_s": scenario_check("refused_s", "reference: {amplitude: 0.5}"),
              "reproduction_s": reproduction, "aperiodic_s": aperiodic},
    goals={"default_s": Goal("<=", 0.5, "the default run's reference check <= 0.5 s")},
    table=("default_s", "position_task_s", "refused_s", "reproduction_s", "aperiodic_s"))

if __name__ == "__main__":
    sys.exit(main([BENCHMARK], __doc__.splitlines()[0]))
