"""Runs that differ only in the method's numbers share one diagram (goal: <= 1.1x).

Three sweeps of ``--cases`` cases (default 32), ``--duration`` s each
(default 0.5), every case pushed by Table I's (a) from 0.1 s for 0.3 s:

- ``seeds``: the cases differ only in ``seed`` (one diagram, always);
- ``gains``: only in ``controller.posture_kp`` and ``controller.kp_linear``;
- ``psi_dot_upper``: only in ``psi_dot_upper``.

Each sweep runs in a fresh process through ``runs.branching.run_cases``
with one local job, so its time includes every diagram it builds
(``seeds_s``, ``gains_s``, ``psi_dot_upper_s``); the three alternate over
``--rounds`` rounds (``harness``; the shared machine drifts) and the
figures to quote, ``gains_over_seeds`` and ``psi_dot_upper_over_seeds``,
are the median over rounds of each sweep's time over the seeds sweep's time
in the same round. ``--quick``: one round of 4 cases of 0.2 s.

    .venv/bin/python benchmarks/shared_diagram.py --out shared_diagram.json
"""

from __future__ import annotations

import argparse
import dataclasses
import subprocess
import sys
import time

from harness import Benchmark, Goal, main, ratio

GOAL = 1.1
VARIANTS = ("seeds", "gains", "psi_dot_upper")


def cases(variant: str, n: int, duration: float) -> dict:
    from trajadv_drake.method.core.config import Gains
    from trajadv_drake.runs.scenario import Scenario, WrenchPulse

    push = [WrenchPulse(start=0.1, duration=0.3, wrench=[10.0, 0, 0, 0, 0, 0])]
    out = {}
    for i in range(n):
        settings = {
            "seeds": dict(seed=i),
            "gains": dict(controller=Gains(posture_kp=40.0 + i,
                                           kp_linear=[380.0 + i] * 3)),
            "psi_dot_upper": dict(psi_dot_upper=2.0 + 0.25 * i),
        }[variant]
        out[f"{variant}_{i}"] = Scenario(duration=duration, wrenches=push, **settings)
    return out


def finish(name, scenario, log, error, seconds):
    if error is not None:
        raise error
    return name, float(log["psi"][-1])


def run_one(variant: str, n: int, duration: float) -> float:
    """Seconds to run the sweep in this (fresh) process."""
    from trajadv_drake.runs.branching import run_cases

    todo = cases(variant, n, duration)
    start = time.perf_counter()
    results = dict(run_cases(todo, finish, jobs=1))
    seconds = time.perf_counter() - start
    assert len(results) == n
    return seconds


def sweep_seconds(variant: str):
    """A measure: the seconds of ``variant``'s sweep in a fresh process."""
    def measure(settings: dict) -> float:
        out = subprocess.run(
            [sys.executable, __file__, "--variant", variant,
             "--cases", str(settings["cases"]), "--duration", str(settings["duration_s"])],
            check=True, capture_output=True, text=True).stdout
        return float(out.split()[-1])
    return measure


SETTINGS = {"rounds": 3, "cases": 32, "duration_s": 0.5}
QUICK = {"rounds": 1, "cases": 4, "duration_s": 0.2}
BENCHMARK = Benchmark(
    name="shared_diagram", settings=SETTINGS, quick=QUICK,
    measures={f"{v}_s": sweep_seconds(v) for v in VARIANTS},
    derived={f"{v}_over_seeds": ratio(f"{v}_s", "seeds_s") for v in VARIANTS[1:]},
    goals={f"{v}_over_seeds": Goal("<=", GOAL, f"{v} sweep <= {GOAL} x the seeds sweep")
           for v in VARIANTS[1:]},
    table=(*(f"{v}_s" for v in VARIANTS), *(f"{v}_over_seeds" for v in VARIANTS[1:])))


def options(parser_or_args, benchmarks=None):
    """``--cases``, ``--duration``: the sweeps' size (default: the settings')."""
    if benchmarks is None:
        parser_or_args.add_argument("--cases", type=int, help="cases per sweep")
        parser_or_args.add_argument("--duration", type=float, help="s per case")
        return None
    given = {key: value for key, value in (("cases", parser_or_args.cases),
                                           ("duration_s", parser_or_args.duration))
             if value is not None}
    return [dataclasses.replace(b, settings=b.settings | given, quick=b.quick | given)
            for b in benchmarks]


def child(argv: list[str]) -> int:
    """One sweep, in this process: prints its seconds."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--variant", choices=VARIANTS, required=True)
    parser.add_argument("--cases", type=int, required=True)
    parser.add_argument("--duration", type=float, required=True)
    args = parser.parse_args(argv)
    print(run_one(args.variant, args.cases, args.duration))
    return 0


if __name__ == "__main__":
    argv = sys.argv[1:]
    if "--variant" in argv:
        sys.exit(child(argv))
    sys.exit(main([BENCHMARK], __doc__.splitlines()[0], extra=options))
