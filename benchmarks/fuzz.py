"""Random push profiles through the closed loop: the property test, many times.

``tests/test_properties.py`` runs a few examples; this runs ``--n`` of them
(seeded) and writes the figures as JSON: for each run the pushes and what
the logs show, and over all runs the worst values and the count of runs
that break a property (no NaN, ``1 <= psi_dot <= psi_dot_upper``, psi
non-decreasing, tracking error under the bound of ``error_bound`` unless a
saturation warning was given).

    .venv/bin/python benchmarks/fuzz.py --n 200 --out fuzz.json
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

from trajadv_drake.robots.icub_leg import FOOT, make_leg_plant
from trajadv_drake.runs.closed_loop import DivergedError, simulate
from trajadv_drake.runs.scenario import Scenario, WrenchPulse
from trajadv_drake.world.robot import frame_jacobian

DURATION = 3.0  # s, each run
MAX_FORCE = 50.0  # N per axis
MAX_TORQUE = 2.0  # N m per axis


def random_scenario(rng: np.random.Generator) -> Scenario:
    """1 to 3 pushes anywhere in the run, up to 50 N and 2 N m per axis."""
    pushes = []
    for _ in range(rng.integers(1, 4)):
        wrench = np.concatenate([rng.uniform(-MAX_FORCE, MAX_FORCE, 3),
                                 rng.uniform(-MAX_TORQUE, MAX_TORQUE, 3)])
        pushes.append(WrenchPulse(
            start=float(rng.uniform(0.0, DURATION - 0.05)),
            duration=float(rng.uniform(0.05, 2.0)),
            wrench=[float(w) for w in wrench]))
    return Scenario(duration=DURATION, wrenches=pushes,
                    seed=int(rng.integers(0, 2**31)))


def _omega_at_home() -> np.ndarray:
    """The foot's linear acceleration per unit wrench, paper order ``[f; tau]``.

    ``Omega = J M^-1 J^T`` at the home posture, from the plant's own M and J.
    """
    plant = make_leg_plant()
    context = plant.CreateDefaultContext()
    J = frame_jacobian(plant, context, plant.GetFrameByName(FOOT))
    omega = J @ np.linalg.solve(plant.CalcMassMatrix(context), J.T)
    return np.hstack([omega[3:, 3:], omega[3:, :3]])  # Drake rows [w; v]


OMEGA_LINEAR = _omega_at_home()
BOUND_MARGIN = 1.25  # Omega away from home (the foot moves a few cm)
BOUND_FLOOR_M = 1e-3  # sensor compensation and the 10 ms torque hold


def error_bound(log) -> float:
    """The largest tracking error the unsaturated closed loop allows, m.

    With the measured wrench cancelled, each linear task axis obeys
    ``e'' + K_D e' + K_P e = u`` (critically damped at the default gains:
    a non-negative impulse response, so ``|e| <= max |u| / K_P``), where
    ``u`` is the classifier's correction plus the acceleration of the wrench
    the controller did not cancel: the push held over ``[t_k, t_k+1]``
    (``wrench_applied[k]``) less the reading it used
    (``wrench_measured[k]``, one period old).
    """
    correction = np.linalg.norm(log["correction"][:, :3], axis=1).max()
    missed = log["wrench_applied"] - log["wrench_measured"]
    lag = np.linalg.norm(missed @ OMEGA_LINEAR.T, axis=1).max()
    kp = min(log.scenario.controller.kp_linear)
    return BOUND_MARGIN * (correction + lag) / kp + BOUND_FLOOR_M


def figures(scenario: Scenario) -> dict:
    """What one run shows, and which properties it breaks."""
    try:
        log = simulate(scenario)
    except DivergedError as e:
        return {"diverged": str(e), "broken": ["finite"]}
    summary = log.summary()
    psi_dot, psi = log["psi_dot"], log["psi"]
    error = float(log.tracking_error().max())
    bound = error_bound(log)
    saturation_warned = any(w.startswith("torque at its limit")
                            for w in summary["warnings"])
    finite = all(np.isfinite(a).all() for a in log.arrays.values())
    broken = [name for name, ok in (
        ("finite", finite),
        ("psi_dot bounds", 1.0 <= psi_dot.min()
         and psi_dot.max() <= scenario.psi_dot_upper),
        ("psi non-decreasing", np.diff(psi).min() >= 0.0),
        ("tracking bounded or saturation warned",
         error <= bound or saturation_warned),
    ) if not ok]
    return {"min_psi_dot": float(psi_dot.min()),
            "max_psi_dot": float(psi_dot.max()),
            "min_psi_step": float(np.diff(psi).min()),
            "max_tracking_error_m": error,
            "error_bound_m": bound,
            "saturated_steps": summary["saturated_steps"],
            "advancement_s": summary["advancement_s"],
            "warnings": summary["warnings"], "broken": broken}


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
