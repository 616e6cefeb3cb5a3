"""What every benchmark shares: rounds, medians, ratios, goals, the machine, JSON.

A benchmark (``Benchmark``) names its measures, each a function of the
settings taken once per round, the values derived from them within each
round (a ratio of two measures of the same round: the shared machine's
speed drifts between rounds), what it measures once after the rounds, and
its goals. ``main`` runs one or several benchmarks in one process: each
round takes every measure of every benchmark back to back (a measure two
benchmarks share, such as the bare plant, once), a value is the median over
the rounds of its per-round values, and the JSON holds the values, their
per-round values (``runs``), the notes, the goals, the machine and the
settings. Goals print as ``met`` or ``NOT MET``; ``main`` returns 1 when a
goal is not met (the JSON is written all the same).

The module also holds what several benchmarks measure: the bare plant, the
real-time factor of a simulator, the closed loop's simulator at its start,
and the package's Python callbacks in a diagram, found by walking its
systems (for ``sys.setprofile`` observers; nothing is patched).
"""

from __future__ import annotations

import argparse
import gc
import inspect
import json
import os
import platform
import resource
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib.metadata import version
from pathlib import Path

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

import trajadv_drake
from trajadv_drake.robots.icub_leg import add_leg_plant
from trajadv_drake.runs.closed_loop import closed_loop_for
from trajadv_drake.runs.scenario import Scenario

PHYSICS_STEP = 0.001  # s, the plant's step in every measure
KHZ = 0.001  # s, the 1 kHz control period
PACKAGE = str(Path(trajadv_drake.__file__).parent)
# The settings every benchmark reads (--quick: one round of shorter runs).
SETTINGS = {"rounds": 3, "bare_duration_s": 20.0, "loop_duration_s": 10.0,
            "steps": 2000}
QUICK = {"rounds": 1, "bare_duration_s": 5.0, "loop_duration_s": 3.0,
         "steps": 500}


@dataclass(frozen=True)
class Goal:
    """``value <op> threshold``; ``what`` says it in words."""

    op: str  # "<=" or ">="
    threshold: float
    what: str

    def check(self, value) -> dict:
        ok = None if value is None else (
            value <= self.threshold if self.op == "<=" else value >= self.threshold)
        return {"goal": self.what, "value": value, "threshold": self.threshold,
                "pass": ok}


@dataclass
class Measured:
    """A measure's values of one round (by key) and a note on how they were taken."""

    values: dict
    note: dict | None = None


@dataclass
class Benchmark:
    """One benchmark: see the module docstring.

    ``measures``: key -> ``f(settings)``, taken each round in this order,
    returning a number (the key's value) or a ``Measured`` (several keys;
    a value may be a tree of dicts, each leaf the median over the rounds).
    ``derived``: key -> ``f(round_values)``, within each round.
    ``once``: ``f(settings) -> Measured``, after the rounds.
    ``settings``, ``quick``: the full and the ``--quick`` settings.
    ``table``: the keys printed, in order.
    """

    name: str
    measures: dict[str, Callable] = field(default_factory=dict)
    derived: dict[str, Callable] = field(default_factory=dict)
    once: Callable | None = None
    goals: dict[str, Goal] = field(default_factory=dict)
    settings: dict = field(default_factory=lambda: dict(SETTINGS))
    quick: dict = field(default_factory=lambda: dict(QUICK))
    table: tuple[str, ...] = ()
    report: Callable | None = None  # f(results) -> str, printed after the table


def ratio(numerator: str, denominator: str) -> Callable[[dict], float]:
    """A derived value: ``numerator / denominator`` of the same round."""
    return lambda r: r[numerator] / r[denominator]


def us_per_step(rtf_key: str) -> Callable[[dict], float]:
    """A derived value: wall microseconds per 1 ms physics step, ``1 ms / RTF``."""
    return lambda r: PHYSICS_STEP / r[rtf_key] * 1e6


def median_tree(values: list):
    """The median over rounds of each number of a tree of dicts (others: the first)."""
    first = values[0]
    if isinstance(first, dict):
        return {key: median_tree([v[key] for v in values]) for key in first}
    if isinstance(first, (int, float)) and not isinstance(first, bool):
        return statistics.median(values)
    return first


def machine() -> dict:
    return {"cores": os.cpu_count(), "python": platform.python_version(),
            "drake": version("drake"), "numpy": np.__version__,
            "platform": platform.platform(), "processor": platform.machine()}


# ------------------------------------------------------------- running

def _merged(benchmarks: list[Benchmark], attribute: str) -> dict:
    out = {}
    for benchmark in benchmarks:
        for key, value in getattr(benchmark, attribute).items():
            if key in out and out[key] != value:
                raise ValueError(f"{benchmark.name}: {attribute} {key!r} differs "
                                 "from another benchmark's")
            out[key] = value
    return out


def run(benchmarks: list[Benchmark], settings: dict) -> dict:
    """The results of ``benchmarks`` under ``settings`` (see the module docstring)."""
    started = time.perf_counter()
    load_before = os.getloadavg()
    measures = _merged(benchmarks, "measures")
    derived = _merged(benchmarks, "derived")
    rounds, notes = [], {}
    for i in range(settings["rounds"] if measures else 0):
        values = {}
        for key, measure in measures.items():
            gc.collect()
            got = measure(settings)
            if isinstance(got, Measured):
                values.update(got.values)
                if got.note is not None:
                    notes.setdefault(key, []).append(got.note)
            else:
                values[key] = got
        for key, function in derived.items():
            values[key] = function(values)
        rounds.append(values)
        shown = [k for k, v in values.items() if isinstance(v, float)][:6]
        print(f"round {i + 1}/{settings['rounds']}: " + ", ".join(
            f"{k} {values[k]:.3g}" for k in shown), file=sys.stderr, flush=True)
    keys = rounds[0] if rounds else {}
    results = {key: median_tree([r[key] for r in rounds]) for key in keys}
    runs = {key: [r[key] for r in rounds] for key in keys
            if not isinstance(keys[key], dict)}
    for benchmark in benchmarks:
        if benchmark.once is not None:
            got = benchmark.once(settings)
            results.update(got.values)
            if got.note is not None:
                notes.update(got.note)
    results["peak_rss_mb"] = resource.getrusage(
        resource.RUSAGE_SELF).ru_maxrss / 1024  # KiB on Linux
    goals = _merged(benchmarks, "goals")
    results["goals"] = {key: goal.check(results.get(key)) for key, goal in goals.items()}
    results["runs"] = runs
    results["notes"] = notes
    results["machine"] = machine() | {"load_average_before": load_before,
                                      "load_average_after": os.getloadavg()}
    results["settings"] = settings | {
        "benchmarks": [b.name for b in benchmarks],
        "physics_step_s": PHYSICS_STEP,
        "default_control_period_s": Scenario().control_period,
        "khz_control_period_s": KHZ,
        "bench_wall_s": time.perf_counter() - started}
    return results


def unmet(results: dict) -> list[str]:
    """The goals a run did not meet (a goal it could not measure is not one)."""
    return [key for key, goal in results["goals"].items() if goal["pass"] is False]


def table(results: dict, keys) -> str:
    lines = [f"{'measure':<44} {'value':>10}"]
    for key in keys:
        value = results.get(key)
        text = "null" if value is None else f"{value:10.3f}"
        lines.append(f"{key:<44} {text:>10}")
    if results["goals"]:
        lines.append("")
    for goal in results["goals"].values():
        verdict = {True: "met", False: "NOT MET", None: "n/a"}[goal["pass"]]
        value = "null" if goal["value"] is None else f"{goal['value']:.3f}"
        lines.append(f"{verdict:<7} {goal['goal']} (got {value})")
    missed = unmet(results)
    if missed:
        lines.append(f"{len(missed)} of {len(results['goals'])} goals not met")
    return "\n".join(lines)


def main(benchmarks: list[Benchmark], description: str, argv=None,
         extra: Callable | None = None) -> int:
    """The command line of ``benchmarks``: ``--out``, ``--quick``, ``--rounds``.

    ``extra(parser)`` adds arguments; ``extra(args, benchmarks)`` (the same
    function, called with the parsed arguments) returns the benchmarks to run.
    """
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--out", help="JSON file to write")
    parser.add_argument("--quick", action="store_true",
                        help="1 round, shorter runs (a smoke test)")
    parser.add_argument("--rounds", type=int, help="rounds (default: the settings')")
    if extra is not None:
        extra(parser)
    args = parser.parse_args(argv)
    if extra is not None:
        benchmarks = extra(args, benchmarks)
    settings = _merged(benchmarks, "quick" if args.quick else "settings")
    settings["rounds"] = args.rounds or (1 if args.quick else settings.get("rounds", 3))
    settings["quick"] = args.quick
    results = run(benchmarks, settings)
    print(table(results, [k for b in benchmarks for k in b.table]))
    for benchmark in benchmarks:
        if benchmark.report is not None:
            print("\n" + benchmark.report(results))
    if args.out:
        out = Path(args.out)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(results, indent=2) + "\n")
        print(f"\nwrote {out} ({results['settings']['bench_wall_s']:.0f} s)")
    return 1 if unmet(results) else 0


# ------------------------------------------------- common measures

def bare_plant() -> Diagram:
    """The leg alone: zero actuation from a ConstantVectorSource, gravity on."""
    builder = DiagramBuilder()
    plant = add_leg_plant(builder, time_step=PHYSICS_STEP)
    zero = builder.AddSystem(ConstantVectorSource(np.zeros(plant.num_actuators())))
    builder.Connect(zero.get_output_port(), plant.get_actuation_input_port())
    return builder.Build()


def bare_simulator() -> Simulator:
    simulator = Simulator(bare_plant())
    simulator.Initialize()
    return simulator


def advance_rtf(simulator: Simulator, duration: float) -> float:
    """Simulated over wall seconds of ``AdvanceTo`` for ``duration`` more."""
    start_time = simulator.get_context().get_time()
    gc.collect()
    start = time.perf_counter()
    simulator.AdvanceTo(start_time + duration)
    return duration / (time.perf_counter() - start)


def bare_plant_rtf(settings: dict) -> float:
    """The leg plant alone, from HOME at rest, for ``bare_duration_s``."""
    return advance_rtf(bare_simulator(), settings["bare_duration_s"])


def loop_simulator(scenario: Scenario):
    """``(simulator, loop)``: this process's closed loop for ``scenario``
    (``closed_loop_for``), its Context started (``ClosedLoop.start``), initialized."""
    loop = closed_loop_for(scenario)
    simulator = Simulator(loop.diagram)
    loop.start(simulator.get_mutable_context(), scenario)
    simulator.Initialize()
    return simulator, loop


def closed_loop_rtf(scenario: Scenario) -> float:
    """RTF of ``AdvanceTo(duration)`` of the closed loop from its start."""
    return advance_rtf(loop_simulator(scenario)[0], scenario.duration)


def leaf_systems(diagram: Diagram):
    """Every leaf system of ``diagram``, depth first."""
    for system in diagram.GetSystems():
        if isinstance(system, Diagram):
            yield from leaf_systems(system)
        else:
            yield system


def package_callbacks(diagram: Diagram) -> dict:
    """The functions of the package's classes of ``diagram``'s leaf systems:
    code object -> ``"SystemClass.method"`` (the system's own class, the
    method's name), for a profile hook to recognize. Drake calls some of
    them (its callbacks); the others are called from Python."""
    codes = {}
    for system in leaf_systems(diagram):
        cls = type(system)
        for base in cls.__mro__:
            if not base.__module__.startswith("trajadv_drake"):
                continue
            for name, member in vars(base).items():
                if inspect.isfunction(member):
                    codes.setdefault(member.__code__, f"{cls.__name__}.{name}")
    return codes


class CallCounter:
    """A ``sys.setprofile`` hook counting the calls entered straight from C++.

    A call is entered from C++ when a C function (a pybind11 method: a port's
    ``Eval``, ``AdvanceTo``) is the innermost call on the profile's stack.
    ``counts``: those calls of the ``codes`` given (label -> calls);
    ``entries``: every function of the package entered so, by qualified
    name (a check that ``codes`` holds every callback).
    """

    def __init__(self, codes: dict):
        self.codes = codes
        self.counts: dict[str, int] = {}
        self.entries: dict[str, int] = {}
        self._stack: list[bool] = []  # True for a C call, False for a Python call

    def __call__(self, frame, event, arg):
        stack = self._stack
        if event == "call":
            if stack and stack[-1]:
                code = frame.f_code
                label = self.codes.get(code)
                if label is not None:
                    self.counts[label] = self.counts.get(label, 0) + 1
                if code.co_filename.startswith(PACKAGE):
                    name = code.co_qualname
                    self.entries[name] = self.entries.get(name, 0) + 1
            stack.append(False)
        elif event == "c_call":
            stack.append(True)
        elif stack:  # return, c_return, c_exception
            stack.pop()
