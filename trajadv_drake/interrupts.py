"""SIGINT and SIGTERM end a command as an exception, so its cleanup runs.

Inside ``interrupts_raise()`` (the CLI's every command) both signals raise
``Interrupted`` in the main thread, as Python's SIGINT handler raises
``KeyboardInterrupt``: ``finally`` blocks and context managers (the staged
output folder, the process pool) undo what was half done, and the CLI prints
one line and exits with ``128 + signal`` (130, 143). Inside
``deferred_interrupts()`` a signal waits until the block ends, for work
that must not stop halfway (moving a finished output folder into place).
Forked workers call ``worker_handlers``: they ignore SIGINT (a Ctrl-C
reaches the whole process group; the parent ends them) and die on SIGTERM.
"""

from __future__ import annotations

import contextlib
import signal
from collections.abc import Iterator

SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Interrupted(KeyboardInterrupt):
    """The process received ``signum`` (SIGINT or SIGTERM)."""

    def __init__(self, signum: int):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum

    @property
    def exit_code(self) -> int:
        return 128 + self.signum


_deferring = 0
_pending: int | None = None


def _handler(signum, frame):
    global _pending
    if _deferring:
        _pending = signum
        return
    raise Interrupted(signum)


@contextlib.contextmanager
def interrupts_raise() -> Iterator[None]:
    """In the block, SIGINT and SIGTERM raise ``Interrupted`` (main thread only).

    The previous handlers come back when the block ends.
    """
    previous = {signum: signal.signal(signum, _handler) for signum in SIGNALS}
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


def worker_handlers() -> None:
    """For a pool worker: SIGINT ignored, SIGTERM ends it at once."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


@contextlib.contextmanager
def deferred_interrupts() -> Iterator[None]:
    """A signal received in the block is raised when the block ends."""
    global _deferring, _pending
    _deferring += 1
    try:
        yield
    finally:
        _deferring -= 1
        if not _deferring and _pending is not None:
            signum, _pending = _pending, None
            raise Interrupted(signum)
