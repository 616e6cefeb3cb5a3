"""Where a 1 kHz control step's time goes: each Python callback's exclusive time.

    python benchmarks/callback_breakdown.py [--out FILE.json] [--quick] [--rounds N]

``breakdown_us_per_control_step``: at 1 kHz, the exclusive wall time of
each of the package's callbacks in the closed loop, in microseconds per
control step, during the push (1.1 to 1.6 s of ``COUNT_PUSH``) and before it
(0.4 to 0.9 s), each figure the median over the rounds, each round on a
fresh Simulator. The callbacks are the functions of the package's classes
of the loop's leaf systems that Drake calls (``callback_count``'s
``CallCounter`` over the push's start finds them); their time is observed
with ``cProfile`` (a ``sys.setprofile`` hook in C; nothing is patched),
builtins off, so a C call's time (a port's ``Eval``, the Drake work behind
it) counts in the Python function that made it. A callback's exclusive time
is its own, plus that of the package's and numpy's Python functions it
calls, less the callbacks nested in it (reached through port ``Eval``s): a
helper called under several callbacks is shared among them in proportion to
its time under each caller. So a callback's time includes the Drake work of
the ports it evaluates that are not Python (e.g. the plant's reaction forces
for the sensor). The profiler adds its own time to every Python call
(``profiler_us_per_call``, measured on an empty function each round): that
times the Python calls under each callback is taken off its time and off
the step's ``wall``. What it adds to the C calls is left in,
and so is the slower path CPython 3.11 runs every bytecode on while a
profile hook is set (unspecialized), so the profiled step may be slower
than the loop it describes: ``unprofiled_wall`` is the loop's step over the
same windows on a fresh Simulator, unprofiled, in the same round. ``rest``
is the step's wall time less all callbacks: the plant and the framework
between them. ``calls_per_step``: the callbacks' calls per step;
``python_calls_per_step``: all the Python calls under them.
"""

from __future__ import annotations

import cProfile
import gc
import sys
import time

from callback_count import COUNT_PUSH, NO_PUSH_WINDOW, PUSH_WINDOW
from harness import KHZ, Benchmark, CallCounter, Measured, loop_simulator, main, package_callbacks

from trajadv_drake.runs.scenario import Scenario

WINDOWS = (("no_push", NO_PUSH_WINDOW), ("push", PUSH_WINDOW))  # in time order


def called_from_cpp(scenario: Scenario, window: tuple[float, float]) -> dict:
    """The package's functions Drake calls in ``window``: code -> label."""
    simulator, loop = loop_simulator(scenario)
    simulator.AdvanceTo(window[0])
    codes = package_callbacks(loop.diagram)
    counter = CallCounter(codes)
    sys.setprofile(counter)
    try:
        simulator.AdvanceTo(window[1])
    finally:
        sys.setprofile(None)
    return {code: label for code, label in codes.items() if label in counter.counts}


def profiler_s_per_call(n: int = 100_000) -> float:
    """What ``cProfile`` adds to one Python call, measured on an empty function."""

    def empty():
        pass

    def calls():
        for _ in range(n):
            empty()

    best = []
    for profiled in (False, True, False, True):
        profiler = cProfile.Profile(builtins=False)
        if profiled:
            profiler.enable()
        start = time.perf_counter()
        calls()
        best.append(time.perf_counter() - start)
        profiler.disable()
    return max(0.0, (min(best[1::2]) - min(best[0::2])) / n)


def exclusive_s(stats: list, callbacks: dict) -> tuple[dict, dict]:
    """Each callback's exclusive seconds and the Python calls made in that
    time, from ``cProfile.Profile.getstats()``."""
    inline = {entry.code: (entry.inlinetime, entry.callcount) for entry in stats}
    callers: dict = {}  # callee code -> [(caller code, the callee's time under it)]
    for entry in stats:
        for sub in entry.calls or ():
            callers.setdefault(sub.code, []).append((entry.code, sub.totaltime))
    shares: dict = {}

    def share(code, seen=()) -> dict:
        """The fraction of ``code``'s time under each callback."""
        if code in callbacks:
            return {code: 1.0}
        if code in shares:
            return shares[code]
        edges = [(c, t) for c, t in callers.get(code, ()) if c not in seen]
        total = sum(t for _, t in edges)
        out: dict = {}
        for caller, t in edges:
            if total <= 0.0:
                break
            for callback, fraction in share(caller, (*seen, code)).items():
                out[callback] = out.get(callback, 0.0) + fraction * t / total
        shares[code] = out
        return out

    seconds = dict.fromkeys(callbacks.values(), 0.0)
    calls = dict.fromkeys(callbacks.values(), 0.0)
    for code, (own, count) in inline.items():
        for callback, fraction in share(code).items():
            seconds[callbacks[callback]] += fraction * own
            calls[callbacks[callback]] += fraction * count
    return seconds, calls


def breakdown_once(settings: dict) -> Measured:
    """Exclusive microseconds per 1 kHz control step of each callback, once."""
    scenario = Scenario(control_period=KHZ, duration=PUSH_WINDOW[1],
                        wrenches=[COUNT_PUSH])
    callbacks = called_from_cpp(scenario, (COUNT_PUSH.start - 0.1, PUSH_WINDOW[0]))
    calls_of = {label: 0 for label in callbacks.values()}
    unprofiled = {}
    simulator, _ = loop_simulator(scenario)
    for name, window in WINDOWS:
        simulator.AdvanceTo(window[0])
        gc.collect()
        start = time.perf_counter_ns()
        simulator.AdvanceTo(window[1])
        unprofiled[name] = (time.perf_counter_ns() - start) / 1e3 / round(
            (window[1] - window[0]) / KHZ)
    simulator, _ = loop_simulator(scenario)
    overhead = profiler_s_per_call()
    out = {}
    for name, window in WINDOWS:
        simulator.AdvanceTo(window[0])
        steps = round((window[1] - window[0]) / KHZ)
        profiler = cProfile.Profile(builtins=False)
        gc.collect()
        start = time.perf_counter_ns()
        profiler.enable()
        simulator.AdvanceTo(window[1])
        profiler.disable()
        wall = (time.perf_counter_ns() - start) / 1e3 / steps
        stats = profiler.getstats()
        calls = dict(calls_of)
        for entry in stats:
            if entry.code in callbacks:
                calls[callbacks[entry.code]] += entry.callcount
        seconds, python_calls = exclusive_s(stats, callbacks)
        per = {label: (s - python_calls[label] * overhead) * 1e6 / steps
               for label, s in seconds.items()}
        total = sum(per.values())
        python = sum(python_calls.values()) / steps
        wall -= python * overhead * 1e6
        out[name] = {"per_callback": per, "callbacks_total": total,
                     "rest": wall - total, "wall": wall,
                     "unprofiled_wall": unprofiled[name],
                     "calls_per_step": sum(calls.values()) / steps,
                     "python_calls_per_step": python,
                     "profiler_us_per_call": overhead * 1e6,
                     "window_s": list(window)}
    # Largest first, by the time during the push.
    order = sorted(out["push"]["per_callback"], key=out["push"]["per_callback"].get,
                   reverse=True)
    for part in out.values():
        part["per_callback"] = {label: part["per_callback"][label] for label in order}
    return Measured({"breakdown_us_per_control_step": {
        "push": out["push"], "no_push": out["no_push"]}})


def report(results: dict) -> str:
    lines = ["breakdown at 1 kHz, exclusive us per control step "
             "(cProfile's cost per Python call taken off):"]
    parts = results["breakdown_us_per_control_step"]
    labels = list(parts["push"]["per_callback"])
    lines.append(f"  {'callback':<40} {'push':>8} {'no push':>8}")
    for label in [*labels, "callbacks_total", "rest", "wall", "unprofiled_wall",
                  "calls_per_step",
                  "python_calls_per_step", "profiler_us_per_call"]:
        row = [parts[name]["per_callback"].get(label, parts[name].get(label, 0.0))
               for name in ("push", "no_push")]
        lines.append(f"  {label:<40} {row[0]:8.2f} {row[1]:8.2f}")
    return "\n".join(lines)


BENCHMARK = Benchmark(
    name="callback_breakdown",
    measures={"breakdown_us_per_control_step": breakdown_once}, report=report)

if __name__ == "__main__":
    sys.exit(main([BENCHMARK], __doc__.splitlines()[0]))
