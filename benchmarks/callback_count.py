"""The Python callbacks per control step: how many times Drake calls into Python.

    python benchmarks/callback_count.py [--out FILE.json]

``python_callbacks_per_control_step``: the calls that Drake makes, per
control step at the default rates, into the functions of the package's
classes of the closed loop's leaf systems (``harness.package_callbacks``,
found by walking the diagram's systems), counted with ``sys.setprofile``
(``harness.CallCounter``: a 'call' event whose code object is one of them,
entered straight from C++), from t = 1.1 to 1.6 s during wrench pulse
``COUNT_PUSH`` (10 N, +x, from 1.0 s for 0.75 s);
``python_callbacks_per_control_step_no_push`` the same from 0.4 to 0.9 s,
before the push. The notes give the count of each callback, and every
function of the package entered straight from C++ (a check that the
callbacks found are all there are). The counts do not depend on the
machine: they are taken once, whatever the rounds.
"""

from __future__ import annotations

import sys

from harness import Benchmark, CallCounter, Measured, loop_simulator, main, package_callbacks

from trajadv_drake.runs.scenario import Scenario, WrenchPulse

COUNT_PUSH = WrenchPulse(start=1.0, duration=0.75, wrench=[10.0, 0, 0, 0, 0, 0])
PUSH_WINDOW = (1.1, 1.6)  # s, the push is active throughout
NO_PUSH_WINDOW = (0.4, 0.9)  # s, before the push


def count_callbacks(scenario: Scenario, window: tuple[float, float]) -> CallCounter:
    """The calls from C++ into the package's callbacks of ``scenario``'s loop
    over ``window``."""
    simulator, loop = loop_simulator(scenario)
    simulator.AdvanceTo(window[0])
    counter = CallCounter(package_callbacks(loop.diagram))
    sys.setprofile(counter)
    try:
        simulator.AdvanceTo(window[1])
    finally:
        sys.setprofile(None)
    return counter


def callbacks_per_control_step(settings: dict) -> Measured:
    """Callbacks per control step at the default rates, with and without a push."""
    results, notes = {}, {}
    for key, window, push in (
            ("python_callbacks_per_control_step", PUSH_WINDOW, [COUNT_PUSH]),
            ("python_callbacks_per_control_step_no_push", NO_PUSH_WINDOW, [])):
        scenario = Scenario(duration=window[1], wrenches=push)
        steps = round((window[1] - window[0]) / scenario.control_period)
        counter = count_callbacks(scenario, window)
        results[key] = sum(counter.counts.values()) / steps
        notes[key] = {
            "window_s": list(window), "control_steps": steps,
            "per_callback": {label: counter.counts[label] / steps
                             for label in sorted(counter.counts)},
            "package_entries_from_cpp": {
                name: n / steps for name, n in sorted(counter.entries.items())}}
    return Measured(results, {"callbacks": notes})


def report(results: dict) -> str:
    lines = ["Python callbacks per control step (push, no push):"]
    notes = results["notes"]["callbacks"]
    push = notes["python_callbacks_per_control_step"]["per_callback"]
    quiet = notes["python_callbacks_per_control_step_no_push"]["per_callback"]
    for label in sorted(set(push) | set(quiet)):
        lines.append(f"  {label:<40} {push.get(label, 0.0):6.2f} {quiet.get(label, 0.0):6.2f}")
    return "\n".join(lines)


BENCHMARK = Benchmark(
    name="callback_count", once=callbacks_per_control_step, report=report,
    table=("python_callbacks_per_control_step",
           "python_callbacks_per_control_step_no_push"))

if __name__ == "__main__":
    sys.exit(main([BENCHMARK], __doc__.splitlines()[0]))
