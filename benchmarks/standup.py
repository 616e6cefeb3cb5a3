"""The whole-body iCub stands up under momentum-based control: speed and verdict.

    python benchmarks/standup.py --out standup.json [--duration 10]
                                 [--bare-duration 5]

Runs the default stand-up (``icub_standup.DEFAULT_SCENARIO``: the CoM
task's reference from the method, the momentum QP, the seat-off rule)
through ``runs.closed_loop`` from the seated start for ``--duration``
simulated s and the bare seated robot of ``benchmarks/standup_bare.py`` in
the same process, one after the other, so both see the same machine load.
Written:

``closed_loop_rtf``, ``bare_rtf``, ``rtf_ratio``
    simulated over wall seconds of the simulation (the diagram built and
    the simulator initialized before the clock starts; the stand-up's
    includes its logger's 10 ms samples, not the log's columns computed
    after the run); their ratio.
``control_ms_median``, ``qp_ms_median``
    the controller's update (``MomentumController.compute``: the dynamics
    terms beyond the method's ``TaskTerms``, which it reads, the QP, the
    torques) and its QP solve alone, median over the run, per update and
    per 10 ms of simulated time (the scenario's ``control_period``, 10 ms:
    one update);
``summary``
    the run's verdict (``icub_standup_verdict``): stood up, the time to
    stand, the seat-off, the least CoP margin of a loaded foot, the largest
    foot slip.
``joint_limits_control_ratio``, ``joint_limits_qp_ratio``, ``joint_limits_wall_ratio``
    the same stand-up with the controller keeping no joint off its limits
    (its ``WholeBody``'s ``joint_limits`` empty), run next: the controller
    update's, QP's and wall time's medians with the kept joints over that
    run's;
``goals``
    closed loop >= 0.5x bare, controller <= 1 ms per 10 ms, the stand-up
    faster than real time: each met or NOT MET (printed too).
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib.util
import json
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np
from pydrake.systems.analysis import Simulator

from trajadv_drake.robots import registry
from trajadv_drake.robots.icub_standup import DEFAULT_SCENARIO
from trajadv_drake.runs.closed_loop import build_closed_loop, finish, run_to_end
from trajadv_drake.runs.scenario import load_scenario

_spec = importlib.util.spec_from_file_location(
    "standup_bare", Path(__file__).with_name("standup_bare.py"))
standup_bare = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(standup_bare)


@contextmanager
def no_joint_limits():
    """The icub entry's worlds, while in the block, keep no joint off its limits."""
    entry = registry.ROBOTS["icub"]

    def add_world(builder, scenario, path_for):
        world = entry.add_world(builder, scenario, path_for)
        world.controller_data = dataclasses.replace(world.controller_data, joint_limits=())
        return world

    # The same entry with another world, in place: registering anew would
    # move its scenario section.
    registry.ROBOTS["icub"] = dataclasses.replace(entry, add_world=add_world)
    try:
        yield
    finally:
        registry.ROBOTS["icub"] = entry


def measure(duration: float, reflected_inertia: float = 0.0,
            joint_limits: bool = True) -> dict:
    scenario = load_scenario(data=DEFAULT_SCENARIO)
    scenario = dataclasses.replace(scenario, duration=duration, standup=dataclasses.replace(
        scenario.standup, reflected_inertia=reflected_inertia))
    if joint_limits:
        loop = build_closed_loop(scenario)
    else:
        with no_joint_limits():
            loop = build_closed_loop(scenario)
    ctrl = loop.method.controller
    times = []
    compute = ctrl.compute

    def timed(*args, **kwargs):  # the controller's whole update, timed
        start = time.perf_counter()
        out = compute(*args, **kwargs)
        times.append(1e3 * (time.perf_counter() - start))
        return out

    ctrl.compute = timed
    qp_times = []
    solve = ctrl.qp.solve

    def timed_solve():  # the QP's own solve time, as the solver reports it
        solution = solve()
        qp_times.append(1e3 * solution.solve_time_s)
        return solution

    ctrl.qp.solve = timed_solve
    simulator = Simulator(loop.diagram)
    context = simulator.get_mutable_context()
    loop.start(context, scenario)
    simulator.Initialize()
    wall = time.perf_counter()
    error = run_to_end(loop, simulator, scenario)
    wall = time.perf_counter() - wall
    log = finish(loop, scenario, context, error=error)
    period = scenario.control_period
    per_10ms = 0.01 / period
    qp = np.asarray(qp_times)
    return {
        "duration_s": duration,
        "control_period_s": period,
        "reflected_inertia_kg_m2": reflected_inertia,
        "closed_loop_rtf": duration / wall,
        "control_ms_median_per_update": float(np.median(times)),
        "qp_ms_median_per_update": float(np.median(qp)),
        "control_ms_median": float(np.median(times) * per_10ms),
        "qp_ms_median": float(np.median(qp) * per_10ms),
        "summary": log.fields,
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
    free = measure(args.duration, args.reflected_inertia, joint_limits=False)
    result["joint_limits_control_ratio"] = (result["control_ms_median"]
                                            / free["control_ms_median"])
    result["joint_limits_qp_ratio"] = result["qp_ms_median"] / free["qp_ms_median"]
    result["joint_limits_wall_ratio"] = free["closed_loop_rtf"] / result["closed_loop_rtf"]
    bare = standup_bare.measure(duration=args.bare_duration)
    result["bare_rtf"] = bare["bare_rtf"]
    result["rtf_ratio"] = result["closed_loop_rtf"] / bare["bare_rtf"]
    result["goals"] = {
        "closed loop >= 0.5x bare": result["rtf_ratio"] >= 0.5,
        "controller <= 1 ms per 10 ms": result["control_ms_median"] <= 1.0,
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
