"""The whole-body iCub stands up under momentum-based control: speed and verdict.

    python benchmarks/standup.py --out standup.json [--duration 10]
                                 [--bare-duration 5]

Runs ``runs.standup`` (the CoM task's reference from the method, the
momentum QP, the seat-off rule) from the seated start for ``--duration``
simulated s and the bare seated robot of ``benchmarks/standup_bare.py`` in
the same process, one after the other, so both see the same machine load.
Written:

``closed_loop_rtf``, ``bare_rtf``, ``rtf_ratio``
    simulated over wall seconds of the simulation (the diagram built
    before the clock starts; the stand-up's includes its 10 ms sampling of
    the verdict's signals); their ratio.
``control_ms_median``, ``qp_ms_median``
    the controller's update (the dynamics terms, the QP, the torques) and
    its QP solve alone, median over the run, per update and per 10 ms of
    simulated time (``CONTROL_PERIOD``, 10 ms: one update);
``summary``
    ``runs.standup_log.summarize``: stood up, the time to stand, the seat-off,
    the least CoP margin of a loaded foot, the largest foot slip.
``joint_limits_control_ratio``, ``joint_limits_qp_ratio``, ``joint_limits_wall_ratio``
    the same stand-up with the controller keeping no joint off its limits
    (``runs.standup.build_standup(joint_limits=())``), run next: the
    controller update's, QP's and wall time's medians with the kept joints
    over that run's;
``goals``
    closed loop >= 0.3x bare, controller < 2 ms per 10 ms, the stand-up
    faster than real time: each met or NOT MET (printed too).
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import time
from pathlib import Path

import numpy as np

from trajadv_drake.runs import standup, standup_log

_spec = importlib.util.spec_from_file_location(
    "standup_bare", Path(__file__).with_name("standup_bare.py"))
standup_bare = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(standup_bare)


def measure(duration: float, reflected_inertia: float = 0.0, **build) -> dict:
    built = standup.build_standup(reflected_inertia=reflected_inertia, **build)
    ctrl = built.controller
    times = []
    compute = ctrl.compute

    def timed(*args):  # the controller's whole update, timed
        start = time.perf_counter()
        out = compute(*args)
        times.append(1e3 * (time.perf_counter() - start))
        return out

    ctrl.compute = timed
    wall = time.perf_counter()
    log = standup_log.simulate(built, duration)
    wall = time.perf_counter() - wall
    period = standup.CONTROL_PERIOD
    per_10ms = 0.01 / period
    qp = np.asarray(log.qp_ms)
    return {
        "duration_s": duration,
        "control_period_s": period,
        "reflected_inertia_kg_m2": reflected_inertia,
        "closed_loop_rtf": duration / wall,
        "control_ms_median_per_update": float(np.median(times)),
        "qp_ms_median_per_update": float(np.median(qp)),
        "control_ms_median": float(np.median(times) * per_10ms),
        "qp_ms_median": float(np.median(qp) * per_10ms),
        "summary": standup_log.summarize(built, log),
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="JSON file to write")
    parser.add_argument("--duration", type=float, default=10.0, help="simulated s")
    parser.add_argument("--bare-duration", type=float, default=5.0, help="simulated s")
    parser.add_argument("--reflected-inertia", type=float, default=0.0,
                        help="each joint's motor inertia, kg m^2 (default: none)")
    args = parser.parse_args(argv)
    result = measure(args.duration, args.reflected_inertia)
    free = measure(args.duration, args.reflected_inertia, joint_limits=())
    result["joint_limits_control_ratio"] = (result["control_ms_median"]
                                            / free["control_ms_median"])
    result["joint_limits_qp_ratio"] = result["qp_ms_median"] / free["qp_ms_median"]
    result["joint_limits_wall_ratio"] = free["closed_loop_rtf"] / result["closed_loop_rtf"]
    bare = standup_bare.measure(duration=args.bare_duration)
    result["bare_rtf"] = bare["bare_rtf"]
    result["rtf_ratio"] = result["closed_loop_rtf"] / bare["bare_rtf"]
    result["goals"] = {
        "closed loop >= 0.3x bare": result["rtf_ratio"] >= 0.3,
        "controller < 2 ms per 10 ms": result["control_ms_median"] < 2.0,
        "10 s stand-up faster than real time": result["closed_loop_rtf"] > 1.0,
        "stood up": bool(result["summary"]["stood_up"]),
    }
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))
    for goal, met in result["goals"].items():
        print(f"{goal}: {'met' if met else 'NOT MET'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
