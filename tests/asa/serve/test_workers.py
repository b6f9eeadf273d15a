"""The worker pool: jobs in other processes, a bounded queue, a worker that dies."""

from __future__ import annotations

import asyncio
import json
import os
import signal
import sys
import time

import numpy as np
import pytest

from asa.serve.workers import Busy, WorkerDied, WorkerPool, _rounded_channels, sentence_job
from asa.settings import Settings


@pytest.fixture
def small():
    workers = WorkerPool(workers=1, max_queue=2, model=None, backend="espeak")
    workers.start()
    yield workers
    workers.close()


def test_jobs_run_in_another_process(small):
    assert small.pids() and os.getpid() not in small.pids()
    result = asyncio.run(
        small.run(sentence_job, "Hello there.", Settings(backend="espeak", seed=3))
    )
    assert [w[0] for w in result["words"]] == ["Hello", "there"]
    assert len(result["pcm"]) == 2 * round(result["duration"] * result["sample_rate"])
    assert small.pending == 0 and small.completed >= 1


def test_sentence_jobs_repeat_byte_for_byte(small):
    async def twice():
        settings = Settings(backend="espeak", seed=9)
        first = await small.run(sentence_job, "Nobody saw it coming.", settings)
        again = await small.run(sentence_job, "Nobody saw it coming.", settings)
        return first, again

    first, again = asyncio.run(twice())
    assert first.keys() == again.keys()
    for name in first:
        if name == "channels":
            assert first[name].keys() == again[name].keys()
            assert all(np.array_equal(first[name][c], again[name][c]) for c in first[name])
        else:
            assert first[name] == again[name], name


def test_channels_json_is_what_json_writes_of_the_rounded_values():
    # The vectorised text must equal the plain json.dumps of values rounded by round().
    rng = np.random.default_rng(5)
    channels = {
        "pitch": rng.normal(0, 20, 300),
        "yaw": np.array([0.0, -0.0, -0.00004, 0.00005, 1e-4, -12.34565, 89.99999, 3.0, 0.5]),
        # Ties of the decimal value, huge and non-representable-as-table values: Python's path.
        "roll": np.array([0.00015, 2.67845, -1.00005, 999.99996, 1234.5, -1e17, 1e-300]),
        "blink": rng.uniform(0, 1, 50),
    }
    channels["pitch"][:3] = [-89.99995, 45.00005, 0.12345]
    arrays, text = _rounded_channels(channels)
    expected = {
        name: [round(float(v), 4) + 0.0 for v in values] for name, values in channels.items()
    }
    assert text == json.dumps(expected, separators=(",", ":"))
    assert {name: list(values) for name, values in arrays.items()} == expected
    assert json.loads(text) == expected


def test_a_full_queue_refuses_at_once(small):
    held = [small.submit(time.sleep, 0.5), small.submit(time.sleep, 0.5)]
    started = time.perf_counter()
    with pytest.raises(Busy) as caught:
        small.submit(time.sleep, 0.5)
    assert time.perf_counter() - started < 0.1
    assert caught.value.retry_after >= 1 and "busy" in str(caught.value)
    assert small.pending == 2
    for future in held:
        future.result()
    assert small.pending == 0
    small.submit(time.sleep, 0).result()


def test_a_dead_worker_is_replaced(small):
    before = small.pids()
    with pytest.raises(WorkerDied, match="restarted"):
        asyncio.run(small.run(os._exit, 3))
    assert small.pending == 0
    result = asyncio.run(small.run(sentence_job, "Back again.", Settings(backend="espeak")))
    assert result["words"]
    assert small.pids() and small.pids() != before


def _blocks_sigint(pid: int) -> bool:
    with open(f"/proc/{pid}/status") as status:
        line = next(line for line in status if line.startswith("SigBlk:"))
    return bool(int(line.split()[1], 16) & (1 << (signal.SIGINT - 1)))


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc/<pid>/status")
def test_workers_start_with_ctrl_c_blocked_and_the_server_keeps_it(small):
    # A Ctrl-C that reached a worker while its interpreter started printed a traceback.
    assert small.pids() and all(_blocks_sigint(pid) for pid in small.pids())
    assert signal.SIGINT not in signal.pthread_sigmask(signal.SIG_BLOCK, set())
    # A replacement, started from a thread of the pool, is spared as the first was.
    before = small.pids()
    with pytest.raises(WorkerDied):
        asyncio.run(small.run(os._exit, 3))
    asyncio.run(small.run(sentence_job, "Back again.", Settings(backend="espeak")))
    assert small.pids() != before and all(_blocks_sigint(pid) for pid in small.pids())
