"""Runners: bounded windows of jobs in flight, crashed workers, early stop."""

import signal
import sys
import textwrap

import pytest

from asa.batch.plan import Job
from asa.batch.runners import WINDOW_PER_WORKER, run_local, run_serial
from asa.batch.work import DONE, FAILED, Result


def _jobs(names):
    for name in names:
        yield Job(source=f"/nowhere/{name}", relative=name, kind="text", outputs=(), seed=0)


@pytest.fixture
def helpers(tmp_path, monkeypatch):
    """A job-function module importable by spawned workers (they inherit sys.path)."""
    (tmp_path / "batch_runner_helpers.py").write_text(
        textwrap.dedent(
            """
            import os
            import signal
            import time
            from asa.batch.work import Result

            def always_die(job):
                os._exit(3)

            def stubborn(job):
                # The first time: outlive the pool's SIGTERM while another worker dies.
                marker = os.environ["ASA_TEST_MARKER"]
                if "bomb" in job.relative:
                    while not os.path.exists(marker):
                        time.sleep(0.01)
                    os._exit(3)
                if not os.path.exists(marker):
                    signal.signal(signal.SIGTERM, signal.SIG_IGN)
                    open(marker, "w").close()
                    time.sleep(120)
                return Result(relative=job.relative, status="done")

            def interrupt_mask(job):
                # The signals this worker has blocked (SigBlk of /proc/self/status, hex).
                with open("/proc/self/status") as status:
                    line = next(line for line in status if line.startswith("SigBlk:"))
                return Result(relative=job.relative, status="done", reason=line.split()[1])

            def echo(job):
                if "bomb" in job.relative:
                    os._exit(3)  # a worker dying in native code looks like this
                return Result(relative=job.relative, status="done")
            """
        ),
        encoding="utf-8",
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    import batch_runner_helpers

    return batch_runner_helpers


def test_serial_runs_in_this_process_in_order():
    names = [f"f{index}.txt" for index in range(5)]
    results = list(run_serial(_jobs(names), function=lambda job: Result(job.relative, DONE)))
    assert [result.relative for result in results] == names


def test_local_pool_runs_everything_within_a_bounded_window(helpers):
    names = [f"f{index:03d}.txt" for index in range(60)]
    pulled = []

    def counted():
        for job in _jobs(names):
            pulled.append(job.relative)
            yield job

    seen = []
    for result in run_local(counted(), workers=2, function=helpers.echo):
        seen.append(result.relative)
        # Never more than the window of jobs taken ahead of the results.
        assert len(pulled) - len(seen) <= WINDOW_PER_WORKER * 2 - 1
    assert sorted(seen) == names


def test_a_dying_worker_fails_only_its_own_input(helpers):
    names = [f"f{index:02d}.txt" for index in range(14)]
    names[5] = "bomb-a.txt"
    names[11] = "bomb-b.txt"
    results = {r.relative: r for r in run_local(_jobs(names), workers=2, function=helpers.echo)}
    assert sorted(results) == sorted(names)
    failed = sorted(name for name, result in results.items() if result.status == FAILED)
    assert failed == ["bomb-a.txt", "bomb-b.txt"]
    assert "worker process died" in results["bomb-a.txt"].reason


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc/self/status")
def test_workers_start_with_ctrl_c_held_back_and_this_process_keeps_it(helpers):
    # A Ctrl-C that reached a worker while its interpreter started printed a traceback.
    names = [f"f{index:02d}.txt" for index in range(6)]
    results = list(run_local(_jobs(names), workers=2, function=helpers.interrupt_mask))
    assert sorted(r.relative for r in results) == names
    for result in results:
        assert int(result.reason, 16) & (1 << (signal.SIGINT - 1)), result.reason
    assert signal.SIGINT not in signal.pthread_sigmask(signal.SIG_BLOCK, set())


@pytest.mark.timeout(60)
def test_a_worker_that_outlives_a_broken_pool_does_not_hang_the_batch(
    helpers, tmp_path, monkeypatch
):
    # CPython's own shutdown of a broken pool would wait for it for ever.
    monkeypatch.setenv("ASA_TEST_MARKER", str(tmp_path / "started"))
    # (A third job: its submission makes the pool watch both workers; CPython 3.11 can miss
    # the death of a worker spawned by the latest submission until another event.)
    names = ["stubborn.txt", "bomb.txt", "plain.txt"]
    results = {r.relative: r for r in run_local(_jobs(names), workers=2, function=helpers.stubborn)}
    assert {name: r.status for name, r in results.items()} == {
        "stubborn.txt": DONE,
        "bomb.txt": FAILED,
        "plain.txt": DONE,
    }


def test_closing_the_results_stops_taking_jobs(helpers):
    names = [f"f{index:03d}.txt" for index in range(100)]
    pulled = []

    def counted():
        for job in _jobs(names):
            pulled.append(job)
            yield job

    results = run_local(counted(), workers=2, function=helpers.echo)
    next(results)
    results.close()
    assert len(pulled) <= WINDOW_PER_WORKER * 2 + 1


def test_zero_workers_is_refused():
    from asa.errors import ParameterError

    with pytest.raises(ParameterError, match="at least 1"):
        next(run_local(_jobs(["a.txt"]), workers=0))


def test_workers_that_always_die_stop_the_batch(helpers):
    from asa.errors import AsaError

    names = [f"f{index:02d}.txt" for index in range(20)]
    results = []
    with pytest.raises(AsaError, match=r"die on every input \(3 in a row"):
        for result in run_local(_jobs(names), workers=2, function=helpers.always_die):
            results.append(result)
    assert [r.status for r in results] == [FAILED, FAILED]


class _PoolBrokenAtSubmit:
    """Stands in for the process pool: runs jobs at once, but the first pool made finds
    itself broken at its third submission (a worker died between two submissions)."""

    made = 0

    def __init__(self):
        type(self).made += 1
        self.submissions = 0
        self.breaks = type(self).made == 1

    def submit(self, function, job):
        from concurrent.futures import Future
        from concurrent.futures.process import BrokenProcessPool

        self.submissions += 1
        if self.breaks and self.submissions >= 3:
            raise BrokenProcessPool("a child process terminated abruptly")
        future = Future()
        future.set_result(function(job))
        return future

    def shutdown(self, wait=True, cancel_futures=False):
        pass


def test_a_pool_broken_between_two_submissions_is_replaced(monkeypatch):
    from asa.batch import runners

    _PoolBrokenAtSubmit.made = 0
    monkeypatch.setattr(runners, "_pool", lambda workers: _PoolBrokenAtSubmit())
    names = [f"f{index:02d}.txt" for index in range(12)]
    results = list(run_local(_jobs(names), workers=2, function=lambda j: Result(j.relative, DONE)))
    assert sorted(r.relative for r in results) == names
    assert all(r.status == DONE for r in results)
    assert _PoolBrokenAtSubmit.made >= 2
