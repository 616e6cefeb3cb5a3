"""How long ``trajadv reproduce`` takes, as a user runs it.

    python benchmarks/reproduce_time.py [--out FILE.json]

``reproduce_wall_s``: the wall seconds of ``trajadv reproduce --out TMP``
in a subprocess (the console script next to ``sys.executable``, else
``python -m trajadv_drake.apps.cli``), once. Goal: at most 10 s.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from harness import Benchmark, Goal, Measured, main

TIMEOUT_S = 1800.0


def reproduce_wall_s(settings: dict) -> Measured:
    """Wall seconds of ``trajadv reproduce --out TMP``, or None and why."""
    trajadv = shutil.which("trajadv", path=os.path.dirname(sys.executable))
    command = ([trajadv] if trajadv else
               [sys.executable, "-m", "trajadv_drake.apps.cli"]) + ["reproduce", "--out"]
    with tempfile.TemporaryDirectory(prefix="trajadv-bench-") as tmp:
        start = time.perf_counter()
        try:
            done = subprocess.run(command + [str(Path(tmp) / "out")],
                                  capture_output=True, text=True, timeout=TIMEOUT_S)
        except subprocess.TimeoutExpired:
            return Measured({"reproduce_wall_s": None},
                            {"reproduce": f"timed out after {TIMEOUT_S:.0f} s"})
        wall = time.perf_counter() - start
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["no output"])[-1]
        return Measured({"reproduce_wall_s": None},
                        {"reproduce": f"exit {done.returncode}: {last[:200]}"})
    return Measured({"reproduce_wall_s": wall}, {"reproduce": "ok"})


BENCHMARK = Benchmark(
    name="reproduce_time", once=reproduce_wall_s,
    goals={"reproduce_wall_s": Goal("<=", 10.0, "trajadv reproduce <= 10 s")},
    table=("reproduce_wall_s",))

if __name__ == "__main__":
    sys.exit(main([BENCHMARK], __doc__.splitlines()[0]))
