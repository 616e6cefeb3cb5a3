"""Runs that differ only in the method's numbers share one diagram (goal: <= 1.1x).

Three sweeps of ``--cases`` cases (default 32), ``--duration`` s each
(default 0.5), every case pushed by Table I's (a) from 0.1 s for 0.3 s:

- ``seeds``: the cases differ only in ``seed`` (one diagram, always);
- ``gains``: only in ``controller.posture_kp`` and ``controller.kp_linear``;
- ``psi_dot_upper``: only in ``psi_dot_upper``.

Each sweep runs in a fresh process through ``runs.branching.run_cases``
with one local job, so its time includes every diagram it builds; the
three alternate over ``--rounds`` rounds (the shared machine drifts) and
the figure to quote is the median over rounds of each sweep's time over
the seeds sweep's time in the same round.

    .venv/bin/python benchmarks/shared_diagram.py --out shared_diagram.json
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

GOAL = 1.1
VARIANTS = ("seeds", "gains", "psi_dot_upper")


def cases(variant: str, n: int, duration: float) -> dict:
    from trajadv_drake.method.config import Gains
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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=32)
    parser.add_argument("--duration", type=float, default=0.5)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--out", help="JSON file to write")
    parser.add_argument("--variant", choices=VARIANTS, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.variant:  # a child: one sweep
        print(run_one(args.variant, args.cases, args.duration))
        return 0
    seconds = {v: [] for v in VARIANTS}
    for _ in range(args.rounds):
        for variant in VARIANTS:
            out = subprocess.run(
                [sys.executable, __file__, "--variant", variant,
                 "--cases", str(args.cases), "--duration", str(args.duration)],
                check=True, capture_output=True, text=True).stdout
            seconds[variant].append(float(out.split()[-1]))
    ratios = {v: statistics.median(s / b for s, b in zip(seconds[v], seconds["seeds"]))
              for v in VARIANTS[1:]}
    result = {"cases": args.cases, "duration_s": args.duration, "rounds": args.rounds,
              "seconds": seconds, "over_seeds_median": ratios, "goal": GOAL}
    for variant in VARIANTS:
        print(f"{variant:<14} median {statistics.median(seconds[variant]):6.2f} s")
    met = all(r <= GOAL for r in ratios.values())
    for variant, ratio in ratios.items():
        print(f"{variant} / seeds: {ratio:.3f} (goal <= {GOAL}: "
              f"{'met' if ratio <= GOAL else 'NOT MET'})")
    if args.out:
        Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    return 0 if met else 1


if __name__ == "__main__":
    sys.exit(main())
