"""Where a sweep's cases run: a local process pool, or a Dask cluster.

``map_unordered(function, tasks, jobs=..., scheduler=...)`` calls
``function(*task)`` for every task and yields the results as they finish.
Without a scheduler the calls run in ``jobs`` local processes (forked, so
they start warm); with ``scheduler`` (``tcp://HOST:PORT``, or any address
``distributed.Client`` accepts) they are submitted to that Dask cluster,
whose workers must have this package installed. Either way ``function`` and
its arguments are the same, so the results are too. When the caller stops
early (an error, Ctrl-C, SIGTERM) the calls not yet started are cancelled.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed

from .errors import InputError
from .interrupts import deferred_interrupts, signals_blocked, worker_handlers

CONNECT_TIMEOUT = "10s"  # to reach a Dask scheduler


def map_unordered(function: Callable, tasks: Sequence[tuple], *,
                  jobs: int | None = None, scheduler: str | None = None
                  ) -> Iterator:
    """Yields ``function(*task)`` for each task, in the order they finish."""
    if scheduler is not None:
        return _dask(_connect(scheduler), function, tasks)
    return _local(function, tasks, check_jobs(jobs))


def check_jobs(jobs: int | None) -> int:
    """The local processes for ``jobs`` (None: the core count); < 1 is an error."""
    jobs = (os.cpu_count() or 1) if jobs is None else jobs
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise InputError(f"--jobs must be an integer >= 1, got {jobs!r}")
    return jobs


def _local(function, tasks, jobs) -> Iterator:
    # The workers ignore SIGINT (a Ctrl-C stops the sweep once, in its own
    # process) and are forked with the signals blocked: see ``interrupts``.
    pool = ProcessPoolExecutor(max(1, min(jobs, len(tasks))),
                               mp_context=multiprocessing.get_context("fork"),
                               initializer=worker_handlers)
    try:
        with signals_blocked():
            futures = [pool.submit(function, *task) for task in tasks]
        for future in as_completed(futures):
            yield future.result()
    finally:
        with deferred_interrupts():
            pool.shutdown(wait=False, cancel_futures=True)


def _connect(scheduler: str):
    """A Dask client of ``scheduler``; a one-line error if there is none."""
    try:
        from distributed import Client
    except ImportError:
        raise InputError("--scheduler needs dask.distributed: "
                         "pip install -e \".[cluster]\"")
    try:
        return Client(scheduler, timeout=CONNECT_TIMEOUT)
    except (OSError, TimeoutError, ValueError) as e:
        reason = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise InputError(f"--scheduler {scheduler}: cannot connect ({reason})")


def _dask(client, function, tasks) -> Iterator:
    from distributed import as_completed

    with client:
        futures = [client.submit(function, *task, pure=False) for task in tasks]
        try:
            for future in as_completed(futures):
                yield future.result()
        finally:
            client.cancel(futures)
