"""The one process engine (common.processes): forked workers run closures,
an error in a call comes back as itself, a dead worker is an error, not a hang."""

import os
import signal

import pytest

from trajadv_drake.common.errors import InputError
from trajadv_drake.common.processes import WorkerDied, check_jobs, launch, map_unordered
from trajadv_drake.runs.closed_loop import DivergedError


def test_every_task_runs_once_in_a_worker_and_closures_need_no_pickling():
    parent = os.getpid()
    unpicklable = lambda x: x * 10  # noqa: E731 (a closure's state: not sent)

    def call(x):
        return x, unpicklable(x), os.getpid()

    results = list(map_unordered(call, [(i,) for i in range(7)], jobs=2))
    assert sorted(r[:2] for r in results) == [(i, 10 * i) for i in range(7)]
    pids = {r[2] for r in results}
    assert parent not in pids and 1 <= len(pids) <= 2


def test_an_error_in_a_call_is_raised_in_the_caller_as_itself():
    def fails(x):
        if x == 3:
            raise DivergedError("the closed loop diverged: tau is not finite")
        return x

    with pytest.raises(DivergedError, match="tau is not finite"):
        list(map_unordered(fails, [(i,) for i in range(6)], jobs=2))


def test_a_worker_that_dies_is_an_error_naming_it():
    def dies(x):
        if x == 1:
            os.kill(os.getpid(), signal.SIGKILL)
        return x

    with pytest.raises(WorkerDied, match="exit code -9"):
        list(map_unordered(dies, [(i,) for i in range(3)], jobs=1))


def test_a_batch_runs_while_the_caller_works_and_its_workers_end():
    with launch(lambda x: x + 1, [(1,), (2,)], jobs=2) as batch:
        workers = [w[0] for w in batch._workers.values()]
        assert all(w.is_alive() for w in workers)
        assert sorted(batch) == [2, 3]
    for worker in workers:
        assert not worker.is_alive()


@pytest.mark.parametrize("jobs", [0, -1, 1.5, True])
def test_jobs_is_checked_in_one_place(jobs):
    with pytest.raises(InputError, match="--jobs must be an integer >= 1"):
        check_jobs(jobs)
