"""Sensor dropouts: no reading (NaN) for given intervals, as a driver that loses packets.

``AddSensorDropouts`` puts the dropouts on a wrench reading: its output is
the reading plus ``d(t)``, with ``d`` NaN on the control steps whose time is
in ``[start, start + duration)`` of some dropout and 0 elsewhere, from
Drake's ``TrajectorySource`` (a zero-order-hold ``PiecewisePolynomial``,
its breaks half a period before each edge, so no step's rounding falls on
one) and ``Adder``: C++ systems, no Python in the loop. The sensor itself
(its filter) keeps running: only the delivery is lost. The method treats a
NaN reading as no push (``classifier.classify`` and ``controller``: no
correction, no wrench feed-forward, so ``psi_dot = 1``); ``log.npz``'s
``sensor_valid`` marks the steps that had a reading.
"""

from __future__ import annotations

import math

import numpy as np
from pydrake.systems.framework import DiagramBuilder, OutputPort
from pydrake.systems.primitives import Adder, TrajectorySource
from pydrake.trajectories import PiecewisePolynomial


def dropout_schedule(dropouts, period: float) -> tuple[list[float], list[float]]:
    """Knot times and values (0 or NaN, each held until the next knot).

    ``dropouts`` have a ``start`` and a ``duration`` (s, ``inf``: to the
    end); overlapping ones merge.
    """
    intervals = sorted((d.start, d.start + d.duration) for d in dropouts)
    merged = []
    for start, end in intervals:
        if merged and start <= merged[-1][1]:
            merged[-1][1] = max(merged[-1][1], end)
        else:
            merged.append([start, end])
    times, values = [-period], [0.0]
    for start, end in merged:
        times.append(start - 0.5 * period)
        values.append(math.nan)
        if math.isinf(end):
            break
        times.append(end - 0.5 * period)
        values.append(0.0)
    # A last knot with the last value: the polynomial holds it after the end.
    times.append(times[-1] + 1.0)
    values.append(values[-1])
    return times, values


def AddSensorDropouts(builder: DiagramBuilder, reading: OutputPort, dropouts,
                      period: float) -> OutputPort:
    """``reading`` (6) with NaN during ``dropouts`` (``start``, ``duration``)."""
    times, values = dropout_schedule(dropouts, period)
    schedule = PiecewisePolynomial.ZeroOrderHold(
        times, np.tile(values, (reading.size(), 1)))
    source = builder.AddNamedSystem("sensor_dropouts", TrajectorySource(schedule))
    adder = builder.AddNamedSystem("sensor_delivery", Adder(2, reading.size()))
    builder.Connect(reading, adder.get_input_port(0))
    builder.Connect(source.get_output_port(), adder.get_input_port(1))
    return adder.get_output_port()
