"""Random push profiles through the closed loop: the property test, many times.

``tests/test_properties.py`` runs a few examples; this runs ``--n`` of them
(seeded) and writes the figures as JSON: for each run the pushes and what
the logs show, and over all runs the worst values and the count of runs
that break a guarantee of ``trajadv_drake.studies.guarantees``.

    .venv/bin/python benchmarks/fuzz.py --n 200 --out fuzz.json
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

from trajadv_drake.runs.closed_loop import DivergedError, simulate
from trajadv_drake.runs.scenario import Scenario
from trajadv_drake.studies.guarantees import DURATION, broken, error_bound, random_scenario


def figures(scenario: Scenario) -> dict:
    """What one run shows, and which guarantees it breaks."""
    try:
        log = simulate(scenario)
    except DivergedError as e:
        return {"diverged": str(e), "broken": ["finite"]}
    summary = log.summary()
    psi_dot, psi = log["psi_dot"], log["psi"]
    return {"min_psi_dot": float(psi_dot.min()),
            "max_psi_dot": float(psi_dot.max()),
            "min_psi_step": float(np.diff(psi).min()),
            "max_tracking_error_m": float(log.tracking_error().max()),
            "error_bound_m": error_bound(log),
            "saturated_steps": summary["saturated_steps"],
            "advancement_s": summary["advancement_s"],
            "warnings": summary["warnings"], "broken": broken(log)}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=100, help="random profiles")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", required=True, help="JSON file")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    runs = []
    start = time.perf_counter()
    for i in range(args.n):
        scenario = random_scenario(rng)
        run = {"pushes": [{"start": p.start, "duration": p.duration,
                           "wrench": p.wrench} for p in scenario.wrenches],
               "seed": scenario.seed} | figures(scenario)
        runs.append(run)
        if run["broken"]:
            print(f"run {i}: breaks {run['broken']}", file=sys.stderr)
    done = [r for r in runs if "diverged" not in r]
    report = {
        "n": args.n, "seed": args.seed, "duration_s": DURATION,
        "wall_s": time.perf_counter() - start,
        "broken_runs": sum(bool(r["broken"]) for r in runs),
        "diverged_runs": len(runs) - len(done),
        "min_psi_dot": min(r["min_psi_dot"] for r in done),
        "max_psi_dot": max(r["max_psi_dot"] for r in done),
        "min_psi_step": min(r["min_psi_step"] for r in done),
        "max_tracking_error_m": max(r["max_tracking_error_m"] for r in done),
        "max_tracking_error_unsaturated_m": max(
            [r["max_tracking_error_m"] for r in done
             if r["saturated_steps"] == 0], default=None),
        "max_error_over_bound_unsaturated": max(
            [r["max_tracking_error_m"] / r["error_bound_m"] for r in done
             if r["saturated_steps"] == 0], default=None),
        "runs_saturated": sum(r["saturated_steps"] > 0 for r in done),
        "runs_with_warnings": sum(bool(r["warnings"]) for r in done),
        "runs": runs,
    }
    with open(args.out, "w") as f:
        json.dump(report, f, indent=2)
    print(json.dumps({k: v for k, v in report.items() if k != "runs"}, indent=2))
    return 1 if report["broken_runs"] else 0


if __name__ == "__main__":
    sys.exit(main())
