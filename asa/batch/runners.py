"""Run jobs: in this process, in a local process pool, or on a dask.distributed cluster.

Each runner takes an iterator of jobs and yields one :class:`~asa.batch.work.Result` per job
as it completes. None of them holds more than a bounded window of jobs in flight (four per
worker), so a batch of 10,000 inputs never becomes 10,000 futures; the jobs are planned only
as the window drains. Closing the generator (as ``--fail-fast`` does) cancels what has not
started and waits for what has, so no output is left half written.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
from collections import deque
from collections.abc import Callable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool

from asa.batch.plan import Job
from asa.batch.work import Result, convert_one, failure
from asa.errors import AsaError, MissingExtraError, ParameterError
from asa.interrupts import children_spared

__all__ = [
    "CONNECT_TIMEOUT",
    "DEATHS_IN_A_ROW",
    "WINDOW_PER_WORKER",
    "default_workers",
    "run_dask",
    "run_local",
    "run_serial",
]

#: Jobs in flight per worker: enough that no worker waits for the planner, few enough that
#: memory does not grow with the number of inputs.
WINDOW_PER_WORKER = 4

#: Seconds to wait for a dask scheduler to answer.
CONNECT_TIMEOUT = 10.0

JobFunction = Callable[[Job], Result]

#: Inputs in a row that each killed a fresh worker before the batch gives up: a worker
#: that cannot even start (a broken installation) would otherwise fail every input slowly.
DEATHS_IN_A_ROW = 3

_DIED = (
    "the worker process died while converting it (a crash of the speech library, or out of "
    "memory); try it alone with asa speak -f"
)


def default_workers() -> int:
    """The number of CPUs this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def run_serial(jobs: Iterator[Job], *, function: JobFunction = convert_one) -> Iterator[Result]:
    """Run every job in this process, one after the other (``-j 1``)."""
    for job in jobs:
        yield function(job)


def _ignore_interrupts() -> None:
    # Ctrl-C reaches the whole process group. Only the main process acts on it: it stops
    # submitting, lets the running jobs finish their atomic writes and shuts the pool down;
    # a worker interrupted in the speech library would only print a traceback.
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _pool(workers: int) -> ProcessPoolExecutor:
    # Never fork: the speech library's global state (and any threads of this process) must
    # not be copied into the workers. "spawn" starts each worker from a fresh interpreter.
    return ProcessPoolExecutor(
        max_workers=workers,
        mp_context=multiprocessing.get_context("spawn"),
        initializer=_ignore_interrupts,
    )


def _end_broken(pool: ProcessPoolExecutor) -> None:
    # A broken pool can hang its own shutdown on CPython before 3.14: the pool's thread
    # sends its other workers SIGTERM and then waits for them, forever for one that
    # outlives it (seen in 1 run in about 40 of the dying-worker test, on 3.11.7). Every
    # job of a broken pool has failed already, so its workers are killed first.
    kill = getattr(pool, "kill_workers", None)  # Python 3.14+
    if kill is not None:
        kill()
    else:
        processes = getattr(pool, "_processes", None) or {}
        for process in list(processes.values()):
            process.kill()
    pool.shutdown(wait=True, cancel_futures=True)


def run_local(
    jobs: Iterator[Job], *, workers: int, function: JobFunction = convert_one
) -> Iterator[Result]:
    """Run the jobs in a pool of ``workers`` processes, yielding results as they complete.

    A worker that dies (a crash in native code, the out-of-memory killer) breaks the pool:
    the jobs that were in flight are then retried one at a time in a new pool, so that only
    the input that kills its worker is reported as failed. When
    :data:`DEATHS_IN_A_ROW` inputs in a row each kill their worker, the workers are taken to
    be unable to run at all and the batch stops with an :class:`~asa.errors.AsaError`.

    Parameters
    ----------
    jobs : iterator of Job
        Consumed lazily, at most ``4 * workers`` ahead of the results.
    workers : int
        Worker processes, >= 1.
    function : callable
        The job function, a picklable top-level function (default :func:`convert_one`).

    Returns
    -------
    iterator of Result
    """
    if workers < 1:
        raise ParameterError(f"the number of workers must be at least 1, got {workers}")
    window = WINDOW_PER_WORKER * workers
    jobs = iter(jobs)
    suspects: deque[Job] = deque()
    pending: dict[Future, tuple[Job, bool]] = {}
    exhausted = False
    broken = False
    deaths = 0
    pool = _pool(workers)

    def count_death(job: Job) -> None:
        nonlocal deaths
        deaths += 1
        if deaths >= DEATHS_IN_A_ROW:
            raise AsaError(
                f"worker processes die on every input ({deaths} in a row, the last on "
                f"{job.relative}); check that `python -c 'import asa.pipeline'` works "
                "here, or use -j 1"
            )

    def submit(job: Job, alone: bool) -> bool:
        # A worker may die between two submissions; the pool then refuses new work.
        try:
            with children_spared():  # submit starts the pool's workers
                future = pool.submit(function, job)
        except BrokenProcessPool:
            return False
        pending[future] = (job, alone)
        return True

    try:
        while True:
            broken = False
            if suspects:
                if not pending:
                    job = suspects.popleft()
                    if not submit(job, True):
                        # A fresh pool that breaks before its first job: its worker died
                        # starting up, which counts towards DEATHS_IN_A_ROW.
                        suspects.appendleft(job)
                        count_death(job)
                        broken = True
            else:
                while not exhausted and len(pending) < window:
                    job = next(jobs, None)
                    if job is None:
                        exhausted = True
                    elif not submit(job, False):
                        suspects.append(job)  # never started: it is retried alone
                        broken = True
                        break
            if not broken:
                if not pending:
                    return
                done, _ = wait(pending, return_when=FIRST_COMPLETED)
                for future in done:
                    job, alone = pending.pop(future)
                    try:
                        result = future.result()
                    except BrokenProcessPool:
                        broken = True
                        if alone:
                            count_death(job)
                            yield failure(job, _DIED)
                        else:
                            suspects.append(job)
                        continue
                    deaths = 0
                    yield result
            if broken:
                # Every other job of the broken pool fails the same way (or finished just
                # before the crash): collect them, then start a new pool.
                for future in list(pending):
                    job, alone = pending.pop(future)
                    try:
                        result = future.result()
                    except BrokenProcessPool:
                        suspects.append(job)
                    else:
                        deaths = 0
                        yield result
                _end_broken(pool)
                pool = _pool(workers)
    finally:
        if broken:
            _end_broken(pool)  # a batch given up on (DEATHS_IN_A_ROW) ends here
        else:
            pool.shutdown(wait=True, cancel_futures=True)


def _check_address(address: str) -> None:
    # A malformed address must fail before a Client exists: one that fails to parse it
    # half-way is left for the garbage collector, whose close() waits 20 s and then prints
    # an ignored TimeoutError.
    from distributed.comm import get_address_host_port, parse_address

    try:
        scheme, _ = parse_address(address)
        if scheme in ("tcp", "tls", "ws", "wss"):
            get_address_host_port(address)
    except ValueError as error:
        raise ParameterError(
            f"{address!r} is not a dask scheduler address ({error}); give one such as "
            "tcp://host:8786"
        ) from None


def run_dask(
    jobs: Iterator[Job], *, address: str, function: JobFunction = convert_one
) -> Iterator[Result]:
    """Run the jobs on the dask.distributed cluster whose scheduler is at ``address``.

    The workers read the inputs and write the outputs themselves, so the input and output
    folders must be reachable under the same absolute paths on every worker (one machine,
    or a shared filesystem). Run workers with one thread each (``--nthreads 1``) and as many
    processes as cores: speech synthesis takes turns within a process.

    Parameters
    ----------
    jobs : iterator of Job
        Consumed lazily, at most four per worker thread ahead of the results.
    address : str
        The scheduler, such as ``tcp://10.0.0.5:8786``.
    function : callable
        The job function (default :func:`convert_one`).

    Returns
    -------
    iterator of Result

    Raises
    ------
    MissingExtraError
        When dask.distributed is not installed.
    ParameterError
        When the scheduler cannot be reached.
    """
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise MissingExtraError(
            "--scheduler needs dask.distributed; install it with: pip install 'asa[dask]'"
        ) from None
    _check_address(address)
    try:
        client = Client(address, set_as_default=False, timeout=CONNECT_TIMEOUT)
    except (OSError, TimeoutError, ValueError) as error:
        raise ParameterError(
            f"cannot reach the dask scheduler at {address!r} ({error}); check the address "
            "and that the scheduler is running"
        ) from None
    jobs = iter(jobs)
    pending: dict[str, Job] = {}
    completed = as_completed(loop=client.loop)
    try:
        threads = sum(client.nthreads().values()) or 1
        window = WINDOW_PER_WORKER * threads

        def submit() -> bool:
            job = next(jobs, None)
            if job is None:
                return False
            # pure=False: the task writes files, so it must run even if an equal one ran.
            future = client.submit(function, job, pure=False)
            pending[future.key] = job
            completed.add(future)
            return True

        while len(pending) < window and submit():
            pass
        for future in completed:
            job = pending.pop(future.key)
            try:
                result = future.result()
            except Exception as error:
                # A worker died on this job more often than the scheduler allows
                # (KilledWorker), or the task could not run there.
                result = failure(job, f"the dask task failed: {type(error).__name__}: {error}")
            future.release()
            yield result
            while len(pending) < window and submit():
                pass
    finally:
        for future in list(completed.futures):
            future.cancel()
        client.close()
