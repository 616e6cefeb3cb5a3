"""Sensitivities that choose the defaults: regularization, psi_ddot filter, dead-band.

    python benchmarks/sensitivity.py --out sensitivity.json

1. The advancement law's regularization against advancement: the paper's
   wrench (a) and no wrench, with a noise-free sensor and with sensor noise
   (0.5 N std on each force axis, 60 s), and the literal law (no gate).
2. The psi_ddot low-pass cutoff against the psi_ddot spikes when the clamp
   switches, the torques and the tracking error under wrench (a).
3. The classifier's dead-band alpha_min against the cross-coupling of a
   sideways push (Table I e) and the advancement of the weakest assistive
   push (c).
Runs go in parallel over the cores; each prints one line. ``--quick``:
the first value of each study, each run cut to 1 s after the push.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import multiprocessing
import os

import numpy as np

from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import Scenario, SensorConfig, WrenchPulse
from trajadv_drake.studies.paper import PUSH_START, TABLE_I

NOISE = SensorConfig(noise_std=[0.5, 0.5, 0.5, 0.0, 0.0, 0.0])


def push(name: str) -> list[WrenchPulse]:
    return [WrenchPulse(start=PUSH_START, duration=0.75,
                        wrench=[float(f) for f in TABLE_I[name][0]])]


def cases() -> list[tuple[str, dict, Scenario]]:
    out = []
    for reg in (0.0, 1e-5, 3e-5, 1e-4, 3e-4, 1e-3):
        out += [
            ("regularization", {"reg": reg, "run": "a"},
             Scenario(duration=12.0, regularization=reg, wrenches=push("a"))),
            ("regularization", {"reg": reg, "run": "none+noise"},
             Scenario(duration=60.0, regularization=reg, sensor=NOISE)),
            ("regularization", {"reg": reg, "run": "none+noise, no gate"},
             Scenario(duration=60.0, regularization=reg, sensor=NOISE,
                      advance_only_when_assistive=False)),
            ("regularization", {"reg": reg, "run": "none, no gate"},
             Scenario(duration=20.0, regularization=reg,
                      advance_only_when_assistive=False)),
        ]
    for cutoff in (0.0, 10.0, 30.0, 100.0):
        out.append(("psi_ddot_cutoff", {"cutoff_hz": cutoff, "run": "a"},
                    Scenario(duration=12.0, psi_ddot_cutoff=cutoff,
                             wrenches=push("a"))))
    for alpha_min in (0.0, 0.05, 0.1, 0.3):
        for name in ("a", "c", "e"):
            out.append(("alpha_min", {"alpha_min": alpha_min, "run": name},
                        Scenario(duration=12.0, alpha_min=alpha_min,
                                 wrenches=push(name))))
    return out


def measure(case):
    study, params, scenario = case
    log = simulate(scenario)
    on = np.any(log["wrench_applied"] != 0, axis=1)
    result = {
        "study": study, **params,
        "advancement_s": log.summary()["advancement_s"],
        "max_psi_dot": float(log["psi_dot"].max()),
        "max_abs_psi_ddot": float(np.abs(log["psi_ddot"]).max()),
        "max_tracking_error_mm": 1e3 * float(log.tracking_error().max()),
        "max_abs_tau": float(np.abs(log["tau"]).max()),
        "max_alpha_during_push": float(log["alpha"][on].max()) if on.any() else None,
        "corrected_fraction": float(np.mean(np.any(log["correction"] != 0, axis=1))),
    }
    print(json.dumps(result), flush=True)
    return result


def quick(work: list) -> list:
    """The first case of each study and run, cut to 1 s after the push."""
    first = {}
    for study, params, scenario in work:
        key = (study, params["run"])
        if key not in first:
            first[key] = (study, params, dataclasses.replace(
                scenario, duration=min(scenario.duration, PUSH_START + 1.0)))
    return list(first.values())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--quick", action="store_true",
                        help="one value per study, short runs (a smoke test)")
    args = parser.parse_args()
    work = quick(cases()) if args.quick else cases()
    work = sorted(work, key=lambda c: -c[2].duration)
    with multiprocessing.get_context("fork").Pool(os.cpu_count()) as pool:
        results = pool.map(measure, work, chunksize=1)
    with open(args.out, "w") as f:
        json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()
