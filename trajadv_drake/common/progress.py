"""A run's progress on one terminal line: a Simulator monitor for ``trajadv run``."""

from __future__ import annotations

import time
from typing import TextIO


class Progress:
    """Shows ``simulated t / duration s`` on ``stream``, redrawn in place with ``\\r``.

    Called by the Simulator after every step (``simulate(..., monitor=)``),
    it writes at most once per ``interval`` of wall-clock time, so a run
    prints about five times a second whatever its speed; ``close`` writes the
    last time and ends the line.
    """

    def __init__(self, duration: float, stream: TextIO, *,
                 interval: float = 0.2, clock=time.monotonic):
        self.duration = duration
        self.stream = stream
        self.interval = interval
        self.clock = clock
        self.start = clock()
        self.last = -float("inf")
        self.t = 0.0

    def __call__(self, context) -> None:
        self.t = context.get_time()
        now = self.clock()
        if now - self.last >= self.interval:
            self.last = now
            self._show(now)

    def _show(self, now: float) -> None:
        self.stream.write(f"\rsimulated {self.t:7.2f} / {self.duration:.2f} s "
                          f"({now - self.start:5.1f} s elapsed)")
        self.stream.flush()

    def close(self) -> None:
        self._show(self.clock())
        self.stream.write("\n")
        self.stream.flush()
