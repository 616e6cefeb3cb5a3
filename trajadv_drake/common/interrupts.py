"""SIGINT and SIGTERM end a command as an exception, so its cleanup runs.

Inside ``interrupts_raise()`` (the CLI's every command) both signals raise
``Interrupted`` in the main thread, as Python's SIGINT handler raises
``KeyboardInterrupt``: ``finally`` blocks and context managers (the staged
output folder, the process pool) undo what was half done, and the CLI prints
one line and exits with ``128 + signal`` (130, 143). ``received()`` is the
signal that came in the block, if any: an ``Interrupted`` raised inside a
Drake call's argument conversion comes out of it as another exception
(pybind11 tries the next overload and raises ``TypeError``), and the CLI
still reports the signal. Inside ``deferred_interrupts()`` a signal waits
until the block ends, for work that must not stop halfway (moving a
finished output folder into place, Drake's first import).
A process pool is made inside ``signals_blocked()`` and its workers call
``worker_handlers``: they ignore SIGINT (a Ctrl-C reaches the whole process
group; the parent ends them) and die on SIGTERM.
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
_received: int | None = None


def _handler(signum, frame):
    global _pending, _received
    _received = signum
    if _deferring:
        _pending = signum
        return
    raise Interrupted(signum)


@contextlib.contextmanager
def interrupts_raise() -> Iterator[None]:
    """In the block, SIGINT and SIGTERM raise ``Interrupted`` (main thread only).

    The previous handlers come back when the block ends.
    """
    global _received
    _received = None
    previous = {signum: signal.signal(signum, _handler) for signum in SIGNALS}
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


def received() -> Interrupted | None:
    """The signal received in the current ``interrupts_raise`` block, if any."""
    return None if _received is None else Interrupted(_received)


def worker_handlers() -> None:
    """For a pool worker forked in ``signals_blocked``: SIGINT ignored, SIGTERM
    ends it at once; then the signals are unblocked."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, SIGNALS)


@contextlib.contextmanager
def signals_blocked() -> Iterator[None]:
    """SIGINT and SIGTERM wait (blocked) until the block ends.

    For starting a process pool: a signal halfway through would leave it
    half made, and workers forked here start with the signals blocked, so
    none is handled before ``worker_handlers`` sets the workers' own.
    """
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, SIGNALS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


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
