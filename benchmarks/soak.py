"""One closed loop for hours of simulated time: memory, psi_dot and tracking over time.

The default closed loop (10 ms control, 1 ms physics) with the reproduction's
realistic sensor noise runs for ``--hours`` of simulated time; a push every
``PUSH_EVERY_S`` cycles through Table I's six wrenches and a rest. The
Simulator advances in chunks of ``--chunk`` seconds. After each chunk the
chunk's logs are read (``log.npz``'s arrays, the same as ``trajadv run``)
and the logger is cleared, so the log held in memory never exceeds one
chunk: the resident set size (``VmRSS`` of /proc/self/status) should then
stay flat, and any growth beyond the log's own size is a leak. Written as
JSON: RSS and the log's size after every chunk, RSS growth after the first
chunk (warm-up) with the log's share taken out, the size a whole-run log
would have had, and per simulated hour psi_dot's bounds, the largest
tracking error, the advancement, saturated steps and the warnings.

    .venv/bin/python benchmarks/soak.py --hours 1 --out soak.json
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import resource
import sys
import time
from pathlib import Path

import numpy as np
from pydrake.systems.analysis import Simulator

from trajadv_drake.runs.closed_loop import build_closed_loop
from trajadv_drake.runs.diagnostics import run_warnings
from trajadv_drake.runs.run_log import RunLog
from trajadv_drake.runs.scenario import Scenario, WrenchPulse
from trajadv_drake.studies.paper import REALISTIC_SENSOR, TABLE_I
from trajadv_drake.world.human import pushes

PUSH_EVERY_S = 20.0
PUSH_OFFSET_S = 8.0
PUSH_DURATION_S = 0.75
WRENCHES = [wrench for wrench, _ in TABLE_I.values()] + [None]  # None: a rest


def rss_bytes() -> int:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) * 1024
    raise RuntimeError("no VmRSS in /proc/self/status")


def schedule(t0: float, t1: float) -> list[WrenchPulse]:
    """The pushes that overlap [t0, t1)."""
    found = []
    first = max(0, int(np.floor((t0 - PUSH_OFFSET_S - PUSH_DURATION_S) / PUSH_EVERY_S)))
    k = first
    while PUSH_OFFSET_S + k * PUSH_EVERY_S < t1:
        wrench = WRENCHES[k % len(WRENCHES)]
        start = PUSH_OFFSET_S + k * PUSH_EVERY_S
        if wrench is not None and start + PUSH_DURATION_S > t0:
            found.append(WrenchPulse(start=start, duration=PUSH_DURATION_S,
                                     wrench=[float(w) for w in wrench]))
        k += 1
    return found


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hours", type=float, default=1.0,
                        help="simulated hours")
    parser.add_argument("--chunk", type=float, default=60.0,
                        help="simulated seconds per AdvanceTo")
    parser.add_argument("--out", required=True, help="JSON file")
    args = parser.parse_args(argv)
    duration = args.hours * 3600.0
    scenario = Scenario(duration=duration, sensor=REALISTIC_SENSOR)
    loop = build_closed_loop(scenario)
    simulator = Simulator(loop.diagram)
    context = simulator.get_mutable_context()
    loop.set_initial_state(context, scenario.seed)
    human = loop.station.world.parts["human"]
    human_context = human.GetMyMutableContextFromRoot(context)
    logger = loop.run_logger.logger
    rows = sum(s.stop - s.start for s in loop.run_logger.rows.values())
    simulator.Initialize()

    samples, hours = [], {}
    start = time.perf_counter()
    chunks = int(np.ceil(duration / args.chunk - 1e-9))
    for i in range(chunks):
        t0, t1 = i * args.chunk, min((i + 1) * args.chunk, duration)
        chunk_pushes = schedule(t0, t1)
        human.set_pushes(human_context, pushes(chunk_pushes))
        simulator.AdvanceTo(t1)
        log_bytes = logger.FindLog(context).num_samples() * rows * 8
        log = RunLog(dataclasses.replace(scenario, wrenches=chunk_pushes),
                     loop.logs(context))
        logger.FindMutableLog(context).Clear()
        samples.append({"t_s": t1, "wall_s": time.perf_counter() - start,
                        "rss_mb": rss_bytes() / 2**20,
                        "log_mb": log_bytes / 2**20})
        hour = hours.setdefault(int(t0 // 3600), {
            "min_psi_dot": np.inf, "max_psi_dot": -np.inf,
            "max_tracking_error_m": 0.0, "saturated_steps": 0, "pushes": 0,
            "psi_start": float(log["psi"][0]) - float(log["t"][0]),
            "warnings": []})
        hour["min_psi_dot"] = min(hour["min_psi_dot"], float(log["psi_dot"].min()))
        hour["max_psi_dot"] = max(hour["max_psi_dot"], float(log["psi_dot"].max()))
        hour["max_tracking_error_m"] = max(hour["max_tracking_error_m"],
                                           float(log.tracking_error().max()))
        hour["saturated_steps"] += int(log["tau_saturated"].any(axis=1).sum())
        hour["pushes"] += sum(p.start >= t0 for p in chunk_pushes)
        hour["advancement_s"] = (float(log["psi"][-1] - log["t"][-1])
                                 - hour["psi_start"])
        hour["warnings"] += [f"t in [{t0:g}, {t1:g}) s: {w}"
                             for w in run_warnings(log)]
        print(f"t = {t1:7.0f} s  wall {samples[-1]['wall_s']:7.1f} s  RSS "
              f"{samples[-1]['rss_mb']:7.1f} MB", file=sys.stderr, flush=True)
    wall = time.perf_counter() - start
    first, last = samples[0], samples[-1]
    steps = duration / scenario.control_period
    report = {
        "hours": args.hours, "chunk_s": args.chunk, "wall_s": wall,
        "real_time_factor": duration / wall,
        "rss_after_first_chunk_mb": first["rss_mb"],
        "rss_end_mb": last["rss_mb"],
        "max_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        "rss_growth_beyond_log_mb": (last["rss_mb"] - first["rss_mb"])
        - (last["log_mb"] - first["log_mb"]),
        "whole_run_log_mb": steps * rows * 8 / 2**20,
        "per_hour": [{"hour": h, **{k: v for k, v in figures.items()
                                    if k != "psi_start"}}
                     for h, figures in sorted(hours.items())],
        "memory": samples,
    }
    Path(args.out).write_text(json.dumps(report, indent=2) + "\n")
    print(json.dumps({k: v for k, v in report.items() if k != "memory"},
                     indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
