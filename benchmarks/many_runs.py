"""Many runs: worker memory per case, cases per second, and shared prefixes' gain.

Parts (``--parts``, all by default), each against the same cases run alone,
in one run of this script, on ``--jobs`` local workers:

- ``memory``: ``--cases`` short cases (``--case-duration`` s each; pushes,
  seeds and ``STRUCTURES`` values of psi_dot_upper, more than a worker keeps
  diagrams of) through ``runs.branching.run_cases`` in one local worker, and
  again on one Dask worker (a LocalCluster of one process, if
  dask.distributed is installed). Each case reports its worker's resident
  set size (VmRSS) when it ends; ``sweep_rss_mb_per_case`` is the slope of
  a least-squares line through it over the cases after the first tenth
  (warm-up). ``alone_rss_mb_per_case`` is the same for a diagram built per
  case (``run_on(build_closed_loop(s), s)``), over ``--alone-cases``.
  ``sweep_cases_per_s`` is the local run's cases over its wall time.
- ``stability``: ``sweeps/stability.yaml`` (882 cases, every push at 8 s of
  10 s, 9 trunks) through the sweep's engine (``run_cases`` with the sweep's
  ``case_result``), and each case alone on a diagram of its own on the same
  workers, a trunk's cases at a time, alternating which goes first; wall
  and worker CPU seconds. Goal: at most 0.3 of the time alone. Then the
  whole ``run_sweep`` once (``run_sweep_s``: the command's time).
- ``push``: 24 cases that differ only in the push (size and direction) at
  8 s of 10 s, as above. Goal: at most 0.45.
- ``commands``: ``reproduce`` and ``compare`` as the CLI runs them, wall
  seconds (goal: 5 s each), their runs alone on the workers, and each run
  alone in this process: the longest (``*_longest_run_s``) and their sum
  over the jobs (``*_runs_over_jobs_s``).

Prints each goal as met or NOT MET (``harness.Goal``) and exits 1 when one
is not met; the JSON has them and the machine.

    .venv/bin/python benchmarks/many_runs.py --out many_runs.json
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import io
import json
import os
import resource
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import numpy as np
import reproduce_time
from harness import Goal, machine

from trajadv_drake.common.processes import map_unordered
from trajadv_drake.runs.branching import prefix_key, run_cases
from trajadv_drake.runs.closed_loop import build_closed_loop, run_on
from trajadv_drake.runs.scenario import Scenario, WrenchPulse
from trajadv_drake.studies.comparison import compare, compare_scenarios
from trajadv_drake.studies.paper import REALISTIC_SENSOR, paper_scenarios
from trajadv_drake.studies.reproduction import reproduce
from trajadv_drake.sweeps.sweep import run_sweep
from trajadv_drake.sweeps.sweep_case import case_result
from trajadv_drake.sweeps.sweep_file import load_sweep

ROOT = Path(__file__).resolve().parent.parent
STRUCTURES = 24  # psi_dot_upper values in the memory part (a worker keeps 16)


def rss_mb(pid: int | str = "self") -> float:
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    raise RuntimeError("no VmRSS in /proc/self/status")


def memory_cases(n: int, duration: float) -> dict[str, Scenario]:
    rng = np.random.default_rng(0)
    base = Scenario(sensor=REALISTIC_SENSOR, duration=duration)
    cases = {}
    for i in range(n):
        start = duration * rng.uniform(0.2, 0.8)
        cases[f"{i:05d}"] = dataclasses.replace(
            base, seed=int(rng.integers(4)),
            psi_dot_upper=2.0 + (i % STRUCTURES) * 0.25,
            wrenches=[WrenchPulse(start=start, duration=duration, wrench=[
                *rng.uniform(-10, 10, 3), 0, 0, 0])])
    return cases


def rss_after(name, scenario, log, error, seconds):
    """The memory part's ``finish``: the process's id and memory, and its
    parent's (a chunk run in a child: the worker is its parent)."""
    if error is not None:
        raise error
    return name, (os.getpid(), rss_mb(), os.getppid(), rss_mb(os.getppid()))


def worker_rss(results) -> list[float]:
    """The worker's memory after each case, in case order: the process that
    ran most cases is the worker."""
    readings = [reading for _, reading in sorted(results)]
    worker = Counter(pid for pid, *_ in readings).most_common(1)[0][0]
    return [rss if pid == worker else parent_rss
            for pid, rss, _, parent_rss in readings]


def slope(rss: list[float]) -> float:
    """MB a case: a least-squares line past the first tenth."""
    y = np.asarray(rss[len(rss) // 10:])
    return float(np.polyfit(np.arange(y.size), y, 1)[0])


def memory(args) -> dict:
    cases = memory_cases(args.cases, args.case_duration)
    start = time.perf_counter()
    local = worker_rss(run_cases(cases, rss_after, jobs=1))
    wall = time.perf_counter() - start
    result = {"cases": len(cases), "case_duration_s": args.case_duration,
              "structures": STRUCTURES,
              "sweep_rss_mb_per_case": slope(local),
              "sweep_rss_mb_first_last": [local[len(local) // 10], local[-1]],
              "sweep_cases_per_s": len(cases) / wall}
    alone = dict(list(cases.items())[:args.alone_cases])
    rss = [rss for _, rss in sorted(map_unordered(
        _alone_rss, list(alone.items()), jobs=1))]
    result["alone_rss_mb_per_case"] = slope(rss)
    try:
        from distributed import LocalCluster
    except ImportError:
        return result
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        dask = worker_rss(run_cases(cases, rss_after,
                                    scheduler=cluster.scheduler_address))
    result["dask_rss_mb_per_case"] = slope(dask)
    result["dask_rss_mb_first_last"] = [dask[len(dask) // 10], dask[-1]]
    return result


def _alone_rss(name: str, scenario: Scenario):
    run_on(build_closed_loop(scenario), scenario)
    return name, rss_mb()


def _alone(name: str, scenario: Scenario) -> str:
    run_on(build_closed_loop(scenario), scenario)
    return name


def _children_cpu_s() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _timed(function) -> tuple[float, float]:
    """Wall and worker CPU seconds of ``function()`` (its workers end in it)."""
    cpu, start = _children_cpu_s(), time.perf_counter()
    function()
    return time.perf_counter() - start, _children_cpu_s() - cpu


def alone_wall(cases: dict[str, Scenario], jobs: int) -> float:
    """Each case on a diagram of its own, on ``jobs`` workers."""
    return _timed(lambda: list(map_unordered(_alone, list(cases.items()), jobs=jobs)))[0]


def sweep_against_alone(sweep, jobs: int, out: Path | None = None) -> dict:
    """The sweep's engine against its cases alone, a trunk group at a time,
    alternating which goes first (a shared machine drifts); then the whole
    ``run_sweep`` once, for its wall time as a command."""
    groups: dict = {}
    for case in sweep.cases:
        groups.setdefault(prefix_key(case.scenario), {})[case.id] = case.scenario
    times = {"shared": [0.0, 0.0], "alone": [0.0, 0.0]}
    finish = functools.partial(case_result, keep_logs=False)
    for i, cases in enumerate(groups.values()):
        runs = {"shared": lambda c=cases: list(run_cases(c, finish, jobs=jobs)),
                "alone": lambda c=cases: list(map_unordered(_alone, list(c.items()),
                                                            jobs=jobs))}
        for name in (("shared", "alone") if i % 2 == 0 else ("alone", "shared")):
            wall, cpu = _timed(runs[name])
            times[name][0] += wall
            times[name][1] += cpu
    with tempfile.TemporaryDirectory() as tmp:
        command_s = _timed(lambda: run_sweep(sweep, out or Path(tmp) / "o", jobs=jobs,
                                             progress=io.StringIO()))[0]
    return {"cases": len(sweep.cases), "trunk_groups": len(groups),
            "shared_s": times["shared"][0], "alone_s": times["alone"][0],
            "shared_over_alone": times["shared"][0] / times["alone"][0],
            "cpu_shared_over_alone": times["shared"][1] / times["alone"][1],
            "run_sweep_s": command_s}


def stability(args) -> dict:
    return sweep_against_alone(load_sweep(ROOT / "sweeps" / "stability.yaml"),
                               args.jobs, args.stability_out)


def push(args) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "push.yaml"
        path.write_text(
            "base:\n  duration: 10.0\n"
            "  sensor: {noise_std: [0.2, 0.2, 0.2, 0.005, 0.005, 0.005], cutoff: 20.0}\n"
            "  wrenches: [{start: 8.0, duration: 0.75, wrench: [10, 0, 0, 0, 0, 0]}]\n"
            "polar:\n  key: wrenches[0].wrench\n  magnitude: [2, 10, 30]\n"
            "  direction: [xy:0, xy:45, xy:90, xy:135, xy:180, xy:225, xy:270, xy:315]\n")
        return sweep_against_alone(load_sweep(path), args.jobs)


def commands(args) -> dict:
    """Each command's wall time, its runs alone, and two floors no way of
    sharing prefixes goes under at this loop's speed: the longest run alone
    (a run is sequential) and every run's time over the jobs when no two
    runs share a diagram (``compare``: each controller and person is one)."""
    result = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, command, scenarios in (
                ("reproduce", reproduce, paper_scenarios()),
                ("compare", compare, compare_scenarios())):
            start = time.perf_counter()
            command(Path(tmp) / name, jobs=args.jobs, progress=io.StringIO())
            result[f"{name}_wall_s"] = time.perf_counter() - start
            result[f"{name}_runs_alone_s"] = alone_wall(scenarios, args.jobs)
            each = {case: _timed(lambda s=s: run_on(build_closed_loop(s), s))[0]
                    for case, s in scenarios.items()}
            result[f"{name}_longest_run_s"] = max(each.values())
            result[f"{name}_runs_over_jobs_s"] = sum(each.values()) / args.jobs
    return result


PARTS = {"memory": memory, "stability": stability, "push": push, "commands": commands}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--parts", nargs="+", choices=PARTS, default=list(PARTS))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--cases", type=int, default=2000)
    ap.add_argument("--case-duration", type=float, default=0.05)
    ap.add_argument("--alone-cases", type=int, default=200)
    ap.add_argument("--stability-out", type=Path, default=None,
                    help="keep the stability sweep's folder here (a new path)")
    ap.add_argument("--out", type=Path, default=None, help="JSON results")
    args = ap.parse_args()
    results = {}
    for part in args.parts:
        results[part] = PARTS[part](args)
        print(part, json.dumps(results[part], indent=1), flush=True)
    goals = {("memory", "sweep_rss_mb_per_case"): 0.05,
             ("memory", "dask_rss_mb_per_case"): 0.05,
             ("stability", "shared_over_alone"): 0.3,
             ("push", "shared_over_alone"): 0.45,
             # reproduce's goal is reproduce_time.py's, declared there.
             ("commands", "reproduce_wall_s"): reproduce_time.BENCHMARK.goals[
                 "reproduce_wall_s"].threshold,
             ("commands", "compare_wall_s"): 5.0}
    checked = {f"{part}.{key}": Goal("<=", goal, f"{part}.{key} <= {goal}").check(
        results[part][key]) for (part, key), goal in goals.items()
        if key in results.get(part, {})}
    for name, goal in checked.items():
        verdict = "met" if goal["pass"] else "NOT MET"
        print(f"{verdict:<7} {name} = {goal['value']:.4g} (goal <= {goal['threshold']})")
    results["goals"] = checked
    results["machine"] = machine() | {"load_average_after": os.getloadavg()}
    if args.out:
        args.out.write_text(json.dumps(results, indent=1) + "\n")
    return 1 if any(goal["pass"] is False for goal in checked.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
