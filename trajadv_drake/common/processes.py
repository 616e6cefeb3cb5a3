"""The one place that makes processes: local forked workers, or a Dask cluster.

``map_unordered(function, tasks, jobs=..., scheduler=...)`` calls
``function(*task)`` for every task and yields the results as they finish.

- **Local** (no scheduler): ``jobs`` worker processes, forked from this one,
  so they start warm and inherit ``function`` and ``tasks`` as they are:
  a closure over a built diagram and a Context runs without being pickled
  (the reproduction's branches, the figure pool); only the results travel
  back, pickled. ``launch`` starts the workers at once and returns the
  ``Batch`` to iterate later, so that work can go on in this process
  meanwhile (the reproduction runs a shared prefix while a lone run goes on
  in a worker).
- **Dask** (``scheduler``: ``tcp://HOST:PORT``, or any address
  ``distributed.Client`` accepts): the calls are submitted to that cluster,
  whose workers must have this package installed; ``function`` must then be
  picklable (a module-level function).

``in_child(function, *args)`` calls ``function(*args)`` in a child forked
for that call alone, so that what the call allocates and cannot free (a
pydrake diagram of Python systems is never freed) goes with the child; a
worker does this, local or on Dask, once it has built its share of
diagrams (``runs.branching``).

Either way ``function`` and its arguments are the same, so the results are
too. An exception in a call is raised here, in the caller, with its type
and message. A worker that dies (killed, out of memory) is an error naming
its exit code, not a hang.

The interrupt policy, for every pool: workers are forked with SIGINT and
SIGTERM blocked, then ignore SIGINT (a Ctrl-C reaches the whole process
group; this process ends them) and die on SIGTERM (``interrupts``). When the
caller stops early (an error, Ctrl-C, SIGTERM) the workers are ended and the
calls not yet started never run.
"""

from __future__ import annotations

import ctypes
import multiprocessing
import os
import pickle
import signal
import sys
from collections.abc import Callable, Iterator, Sequence
from multiprocessing.connection import wait

from .errors import InputError
from .interrupts import deferred_interrupts, signals_blocked, worker_handlers

CONNECT_TIMEOUT = "10s"  # to reach a Dask scheduler
# Where a process may fork while Drake's and numpy's threads run: Linux.
# Elsewhere (macOS forbids it: a forked child may crash in a system
# library) local work runs in this process, one call at a time.
CAN_FORK = sys.platform.startswith("linux")
_STOP = None  # sent to a worker: no more tasks


def check_jobs(jobs: int | None) -> int:
    """The local processes for ``jobs`` (None: the core count); < 1 is an error."""
    jobs = (os.cpu_count() or 1) if jobs is None else jobs
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise InputError(f"--jobs must be an integer >= 1, got {jobs!r}")
    return jobs


def map_unordered(function: Callable, tasks: Sequence[tuple], *,
                  jobs: int | None = None, scheduler: str | None = None
                  ) -> Iterator:
    """Yields ``function(*task)`` for each task, in the order they finish."""
    if scheduler is not None:
        return _dask(_connect(scheduler), function, tasks)
    return iter(launch(function, tasks, jobs=jobs))


def workers(*, jobs: int | None = None, scheduler: str | None = None) -> int:
    """How many calls ``map_unordered`` runs at once: ``jobs``, or the Dask
    cluster's threads."""
    if scheduler is None:
        return check_jobs(jobs)
    with _connect(scheduler) as client:
        info = client.scheduler_info()["workers"]
        return max(1, sum(w.get("nthreads", 1) for w in info.values()))


class WorkerDied(RuntimeError):
    """A worker process ended without returning its call's result."""


class Batch:
    """Local workers already running ``function`` over ``tasks``; iterate for
    the results as they finish. Iterating to the end, or leaving the ``with``
    block, ends the workers."""

    def __init__(self, function: Callable, tasks: Sequence[tuple], jobs: int):
        self._tasks = list(tasks)
        self._next = 0
        self._workers: dict = {}  # connection -> (process, task index)
        self._serial = None if CAN_FORK else function
        if not CAN_FORK:
            return
        context = multiprocessing.get_context("fork")
        with signals_blocked():  # no worker unaccounted for, see interrupts
            for _ in range(min(jobs, len(self._tasks))):
                parent, child = context.Pipe()
                process = context.Process(
                    target=_serve, args=(child, function, self._tasks), daemon=True)
                process.start()
                child.close()
                self._workers[parent] = [process, None]
        for connection in list(self._workers):
            self._assign(connection)

    def _assign(self, connection) -> None:
        if self._next < len(self._tasks):
            connection.send(self._next)
            self._workers[connection][1] = self._next
            self._next += 1
        else:
            connection.send(_STOP)
            self._workers[connection][1] = None

    def __iter__(self) -> Iterator:
        if self._serial is not None:  # no fork: in this process
            for task in self._tasks:
                yield self._serial(*task)
            return
        try:
            while busy := {c: w for c, w in self._workers.items() if w[1] is not None}:
                sentinels = {w[0].sentinel: c for c, w in busy.items()}
                for ready in wait([*busy, *sentinels]):
                    connection = sentinels.get(ready, ready)
                    if self._workers[connection][1] is None:
                        continue  # answered in this round already
                    yield self._receive(connection)
                    self._assign(connection)
        finally:
            self.close()

    def _receive(self, connection):
        process, index = self._workers[connection]
        try:
            ok, value = connection.recv()
        except (EOFError, OSError):
            process.join()
            raise WorkerDied(f"a worker process died (exit code {process.exitcode}) "
                             f"running task {index}") from None
        if not ok:
            raise value
        return value

    def close(self) -> None:
        """Ends the workers (those still running are terminated)."""
        with deferred_interrupts():
            for connection, (process, _) in self._workers.items():
                if process.is_alive():
                    process.terminate()
                process.join()
                connection.close()
            self._workers = {}

    def __enter__(self) -> Batch:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def launch(function: Callable, tasks: Sequence[tuple], *,
           jobs: int | None = None) -> Batch:
    """Starts ``jobs`` forked workers on ``tasks`` now; see ``Batch``."""
    return Batch(function, tasks, check_jobs(jobs))


def _serve(connection, function: Callable, tasks: list[tuple]) -> None:
    """A worker: calls ``function(*tasks[i])`` for each index it is sent."""
    worker_handlers()
    while (index := connection.recv()) is not _STOP:
        try:
            result = (True, function(*tasks[index]))
        except Exception as error:  # raised again in the caller
            result = (False, error)
        try:
            connection.send(result)
        except (pickle.PicklingError, TypeError, AttributeError) as error:
            connection.send((False, RuntimeError(
                f"task {index}: its result cannot be sent back ({error})")))
    connection.close()


def in_child(function: Callable, *args):
    """``function(*args)`` in a child process forked for it; its result, or
    its exception raised here. The child dies with this process (Linux's
    parent-death signal) and takes its memory with it when the call ends.
    Where no process may fork (``CAN_FORK``), the call runs here."""
    if not CAN_FORK:
        return function(*args)
    read, write = os.pipe()
    with signals_blocked():
        pid = os.fork()
        if pid == 0:  # the child: no return from this branch
            os.close(read)
            _die_with_parent()
            worker_handlers()
            _call_and_send(os.fdopen(write, "wb"), function, args)
            os._exit(0)
    os.close(write)
    with os.fdopen(read, "rb") as pipe:
        data = pipe.read()
    _, status = os.waitpid(pid, 0)
    if not data:
        raise WorkerDied(f"a child process died (wait status {status}) "
                         f"running {getattr(function, '__name__', function)}")
    ok, value = pickle.loads(data)
    if not ok:
        raise value
    return value


def _call_and_send(pipe, function: Callable, args: tuple) -> None:
    try:
        result = (True, function(*args))
    except Exception as error:  # raised again in the parent
        result = (False, error)
    with pipe:
        try:
            pipe.write(pickle.dumps(result))
        except (pickle.PicklingError, TypeError, AttributeError) as error:
            pipe.write(pickle.dumps((False, RuntimeError(
                f"the child's result cannot be sent back ({error})"))))


def _die_with_parent() -> None:
    """SIGTERM when the parent dies (Linux), so a killed worker's child goes too."""
    if sys.platform.startswith("linux"):
        PR_SET_PDEATHSIG = 1
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGTERM)


def _connect(scheduler: str):
    """A Dask client of ``scheduler``; a one-line error if there is none."""
    try:
        from distributed import Client
    except ImportError:
        raise InputError("--scheduler needs dask.distributed: "
                         "pip install -e \".[cluster]\"") from None
    try:
        return Client(scheduler, timeout=CONNECT_TIMEOUT)
    except (OSError, TimeoutError, ValueError) as e:
        reason = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise InputError(f"--scheduler {scheduler}: cannot connect ({reason})") from None


def _dask(client, function, tasks) -> Iterator:
    from distributed import as_completed

    with client:
        futures = [client.submit(function, *task, pure=False) for task in tasks]
        try:
            for future in as_completed(futures):
                yield future.result()
        finally:
            client.cancel(futures)
