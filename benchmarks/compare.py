"""Before and after in one process: the closed loop of a git revision against this tree.

    python benchmarks/compare.py --base REV [--rounds 20] [--control-period S]
                                 [--out FILE.json]

The shared machine's speed drifts by tens of percent between processes and
minutes, more than most changes move it. So this script puts both versions in
one process: ``git archive REV`` unpacks the package under another name
(``trajadv_base``; its imports are relative), and both closed loops run the
paper's push (a), held for the whole run, advancing in alternate 0.25 s
chunks, at the default control period or ``--control-period`` (0.001: every
block at 1 kHz). It prints each version's microseconds per 1 ms step (min
and median over the chunks) and the median of the chunk-by-chunk ratios,
new over base: the figure to quote. ``--out`` writes them as JSON, with the
machine (``harness.machine``) and its load average before and after.
"""

from __future__ import annotations

import argparse
import importlib
import json
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

from harness import machine
from pydrake.systems.analysis import Simulator

ROOT = Path(__file__).resolve().parents[1]
CHUNK = 0.25  # s simulated per chunk


def unpack(revision: str, folder: Path) -> str:
    """``trajadv_drake`` and ``models`` of ``revision`` as ``folder/trajadv_base``."""
    archive = folder / "base.tar"
    subprocess.run(["git", "-C", str(ROOT), "archive", "-o", str(archive),
                    revision, "trajadv_drake", "models"], check=True)
    with tarfile.open(archive) as tar:
        tar.extractall(folder, filter="data")
    (folder / "trajadv_drake").rename(folder / "trajadv_base")
    return "trajadv_base"


def start(package: str, rounds: int, control_period: float | None
          ) -> Simulator:
    """A simulator of ``package``'s closed loop under push (a), initialized."""
    try:  # the layered package, or a revision of the flat one
        scenario = importlib.import_module(f"{package}.runs.scenario")
        diagram = importlib.import_module(f"{package}.runs.closed_loop")
    except ModuleNotFoundError:
        scenario = importlib.import_module(f"{package}.scenario")
        diagram = importlib.import_module(f"{package}.simulation")
    push = scenario.WrenchPulse(start=0.0, duration=CHUNK * (rounds + 1),
                                wrench=[10.0, 0, 0, 0, 0, 0])
    rates = {} if control_period is None else {"control_period": control_period}
    loop = diagram.build_closed_loop(scenario.Scenario(wrenches=[push], **rates))
    simulator = Simulator(loop.diagram)
    loop.plant.SetPositionsAndVelocities(
        loop.plant.GetMyMutableContextFromRoot(simulator.get_mutable_context()),
        loop.initial_state)
    simulator.Initialize()
    return simulator


def main(argv: list[str] | None = None) -> int:
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("--base", required=True, help="git revision to compare with")
    args.add_argument("--rounds", type=int, default=20, help="chunks per version")
    args.add_argument("--control-period", type=float,
                      help="s (default: the scenario's)")
    args.add_argument("--out", help="JSON file to write")
    args = args.parse_args(argv)
    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory(prefix="trajadv-compare-") as tmp:
        sys.path.insert(0, tmp)
        sys.path.insert(0, str(ROOT))
        packages = {"base": unpack(args.base, Path(tmp)), "new": "trajadv_drake"}
        simulators = {k: start(p, args.rounds, args.control_period)
                      for k, p in packages.items()}
        us = {k: [] for k in simulators}
        for round_ in range(1, args.rounds + 1):
            for key, simulator in simulators.items():
                begin = time.perf_counter()
                simulator.AdvanceTo(round_ * CHUNK)
                us[key].append((time.perf_counter() - begin) / CHUNK * 1e3)
    ratios = [new / base for new, base in zip(us["new"], us["base"])]
    result = {"base": args.base, "chunk_s": CHUNK, "rounds": args.rounds,
              "control_period_s": args.control_period,
              "us_per_step": us, "new_over_base_median": statistics.median(ratios),
              "machine": machine() | {"load_average_before": load_before,
                                      "load_average_after": os.getloadavg()}}
    for key, values in us.items():
        print(f"{key:<5} min {min(values):7.1f}  median "
              f"{statistics.median(values):7.1f} us per step")
    print(f"new / base, median of paired chunks: {result['new_over_base_median']:.3f}")
    if args.out:
        Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
