"""A sweep's progress: counts, elapsed time and ETA, on stderr.

On a terminal one line is redrawn after every finished run. Elsewhere (a log
file, CI) a line is printed after every tenth of the runs, and after the
last one. The ETA is the time per run so far in this invocation times the
runs left, so skipped runs do not make it optimistic.
"""

from __future__ import annotations

import sys
import time


def _clock(seconds: float) -> str:
    seconds = int(round(seconds))
    hours, rest = divmod(seconds, 3600)
    return (f"{hours}h" if hours else "") + f"{rest // 60:02d}m{rest % 60:02d}s"


class SweepProgress:
    """Counts ``total`` runs, ``skipped`` of them already done."""

    def __init__(self, total: int, *, skipped: int = 0, stream=None,
                 label: str = "cases"):
        self.stream = sys.stderr if stream is None else stream
        self.total, self.skipped, self.label = total, skipped, label
        self.done, self.failed = 0, 0
        self.start = time.perf_counter()
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        todo = total - skipped
        self.every = max(1, todo // 10)

    def line(self) -> str:
        finished = self.skipped + self.done
        elapsed = time.perf_counter() - self.start
        left = self.total - finished
        eta = elapsed / self.done * left if self.done else float("nan")
        text = (f"[{finished}/{self.total}] {self.label} "
                f"{100.0 * finished / max(self.total, 1):5.1f}%")
        if self.skipped:
            text += f", {self.skipped} skipped"
        if self.failed:
            text += f", {self.failed} diverged"
        text += f", elapsed {_clock(elapsed)}"
        if left and self.done:
            text += f", ETA {_clock(eta)}"
        return text

    def update(self, *, failed: bool = False) -> None:
        """One more run finished (``failed``: its loop diverged)."""
        self.done += 1
        self.failed += failed
        last = self.skipped + self.done == self.total
        if self.tty:
            end = "\n" if last else ""
            print(f"\r{self.line()}\x1b[K", end=end, file=self.stream, flush=True)
        elif self.done % self.every == 0 or last:
            print(self.line(), file=self.stream, flush=True)
