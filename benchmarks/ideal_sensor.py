"""What the F/T sensor costs: the closed loop with the ideal sensor.

    python benchmarks/ideal_sensor.py [--out FILE.json] [--quick] [--rounds N]

``ideal_sensor_rtf``, ``ideal_sensor_khz_rtf``: the default and the 1 kHz
closed loop (``real_time_factor``) with ``sensor.kind: ideal`` (the human's
held wrench, no F/T sensor, no noise), for ``loop_duration_s``;
``*_over_bare`` their RTF over the bare plant's of the same round.
"""

from __future__ import annotations

import sys

from harness import KHZ, Benchmark, bare_plant_rtf, closed_loop_rtf, main, ratio

from trajadv_drake.runs.scenario import Scenario, SensorConfig

IDEAL = SensorConfig(kind="ideal")


def ideal_rtf(settings: dict) -> float:
    return closed_loop_rtf(Scenario(duration=settings["loop_duration_s"], sensor=IDEAL))


def ideal_khz_rtf(settings: dict) -> float:
    return closed_loop_rtf(Scenario(duration=settings["loop_duration_s"],
                                    control_period=KHZ, sensor=IDEAL))


BENCHMARK = Benchmark(
    name="ideal_sensor",
    measures={"bare_plant_rtf": bare_plant_rtf, "ideal_sensor_rtf": ideal_rtf,
              "ideal_sensor_khz_rtf": ideal_khz_rtf},
    derived={"ideal_sensor_over_bare": ratio("ideal_sensor_rtf", "bare_plant_rtf"),
             "ideal_sensor_khz_over_bare": ratio("ideal_sensor_khz_rtf",
                                                 "bare_plant_rtf")},
    table=("ideal_sensor_rtf", "ideal_sensor_over_bare", "ideal_sensor_khz_rtf",
           "ideal_sensor_khz_over_bare"))

if __name__ == "__main__":
    sys.exit(main([BENCHMARK], __doc__.splitlines()[0]))
