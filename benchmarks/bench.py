"""The speed benchmarks together, in one process: ``docs/performance/bench.json``.

    python benchmarks/bench.py --out bench.json [--skip-reproduce] [--quick] [--rounds N]

Runs every speed benchmark in ``SUITE`` as ``harness`` runs several: each
round takes all their measures back to back (the bare plant, shared, once),
so the ratios are within a round and a value is the median over the
rounds (3; ``--quick``: 1 round and shorter runs); then the callback counts
and ``trajadv reproduce``, once. Each benchmark's docstring defines its
measures; each runs alone as ``python benchmarks/NAME.py``. Writes the
numbers, their per-round values, the notes, the machine and the goals (met
or not) as JSON, prints a table, the goals, the counts and the breakdown,
and exits 1 when a goal is not met (the JSON is written all the same).
"""

from __future__ import annotations

import dataclasses
import sys

import callback_breakdown
import callback_count
import control_step_time
import controller_step
import cpp_controller
import drake_calls_floor
import framework_floor
import ideal_sensor
import real_time_factor
import reproduce_time
from harness import Benchmark, Measured, main

SUITE = [real_time_factor.BENCHMARK, framework_floor.BENCHMARK,
         ideal_sensor.BENCHMARK, drake_calls_floor.BENCHMARK,
         cpp_controller.BENCHMARK, control_step_time.BENCHMARK,
         controller_step.BENCHMARK, callback_breakdown.BENCHMARK,
         callback_count.BENCHMARK, reproduce_time.BENCHMARK]
MEMORY = Benchmark(name="memory", settings={}, quick={}, table=("peak_rss_mb",))


def skipped(settings: dict) -> Measured:
    return Measured({"reproduce_wall_s": None}, {"reproduce": "skipped"})


def options(parser_or_args, benchmarks=None):
    """``--skip-reproduce``: the reproduction's goal is then not measured."""
    if benchmarks is None:
        parser_or_args.add_argument("--skip-reproduce", action="store_true",
                                    help="do not time `trajadv reproduce`")
        return None
    if parser_or_args.skip_reproduce:
        benchmarks = [dataclasses.replace(b, once=skipped)
                      if b is reproduce_time.BENCHMARK else b for b in benchmarks]
    return benchmarks


if __name__ == "__main__":
    sys.exit(main([*SUITE, MEMORY], __doc__.splitlines()[0], extra=options))
