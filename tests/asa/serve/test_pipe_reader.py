"""The worker pool read by the server's event loop (WorkerPool.serve_on): messages read
without blocking, in pieces, a worker that dies (even mid-message), and close."""

from __future__ import annotations

import asyncio
import os
import socket

import pytest

from asa.serve.workers import _PIPE_BYTES, WorkerDied, WorkerPool, _Frames, sentence_job
from asa.settings import Settings


def _framed(data: bytes) -> bytes:
    return len(data).to_bytes(4, "big", signed=True) + data


class _Ends:
    """A socket pair: ``connection`` stands for the pool's end, ``worker`` writes."""

    def __init__(self) -> None:
        self.connection, self.worker = socket.socketpair()
        self.frames = _Frames(self.connection)

    def close(self) -> None:
        self.frames.close()
        self.connection.close()
        self.worker.close()


def _read(frames: _Frames) -> tuple[list[bytes], bool]:
    """What the loop's reader hands on now (copied: each view lasts one call) and whether
    the pipe has ended."""
    messages: list[bytes] = []
    ended = frames.read(lambda view: messages.append(bytes(view)))
    return messages, ended


@pytest.fixture
def ends():
    pair = _Ends()
    yield pair
    pair.close()


def test_a_message_in_pieces_comes_whole_once_its_last_piece_is_read(ends):
    message = _framed(b"hello, pool")
    for cut in (1, 3, 4, 9):
        ends.worker.sendall(message[:cut])
        assert _read(ends.frames) == ([], False)
        ends.worker.sendall(message[cut:])
        assert _read(ends.frames) == ([b"hello, pool"], False)


def test_messages_written_together_are_read_apart_and_in_order(ends):
    ends.worker.sendall(_framed(b"one") + _framed(b"") + _framed(b"three") + _framed(b"four")[:6])
    assert _read(ends.frames) == ([b"one", b"", b"three"], False)
    assert _read(ends.frames) == ([], False)  # the fourth is not whole yet


def test_the_long_form_of_the_length_is_read(ends):
    # Connection.send_bytes writes -1 and an 8-byte length for 2 GiB and more.
    ends.worker.sendall((-1).to_bytes(4, "big", signed=True) + (5).to_bytes(8, "big") + b"large")
    assert _read(ends.frames) == ([b"large"], False)


def test_a_message_larger_than_the_buffer_comes_whole_and_the_buffer_shrinks_again(ends):
    large = bytes(range(256)) * 20_000  # 5 MB, five times the buffer
    message = _framed(large)
    ends.worker.setblocking(False)
    sent, received = 0, []
    while sent < len(message):
        try:
            sent += ends.worker.send(message[sent : sent + 300_000])
        except BlockingIOError:
            pass
        got, ended = _read(ends.frames)
        received += got
        assert not ended
    while not received:
        received += _read(ends.frames)[0]
    assert received == [large]
    ends.worker.sendall(_framed(b"small again"))
    assert _read(ends.frames) == ([b"small again"], False)
    assert len(ends.frames.buffer) == _PIPE_BYTES


def test_the_end_of_the_pipe_comes_after_what_was_written_before_it(ends):
    ends.worker.sendall(_framed(b"last words") + _framed(b"cut short")[:8])
    ends.worker.close()
    assert _read(ends.frames) == ([b"last words"], True)


def _half_a_message_then_exit() -> None:
    """Run in a worker: write the start of a reply that never ends, and die."""
    from asa.serve import workers

    os.write(workers._CONNECTION.fileno(), (1000).to_bytes(4, "big", signed=True) + b"x" * 10)
    os._exit(4)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True


def test_a_pool_read_by_the_loop_serves_and_replaces_workers_that_die():
    async def scenario() -> tuple[list[int], dict]:
        pool = WorkerPool(workers=1, max_queue=4, model=None, backend="espeak")
        await asyncio.to_thread(pool.start)
        pool.serve_on(asyncio.get_running_loop())
        seen = []
        try:
            assert not pool._reader.is_alive()  # the loop reads now, not the thread
            settings = Settings(backend="espeak", seed=3)
            result = await pool.run(sentence_job, "Hello there.", settings)
            assert [w[0] for w in result["words"]] == ["Hello", "there"]
            # Larger than the pipe's buffer: read over several wake-ups of the loop.
            assert await pool.run(bytes, 3_000_000) == bytes(3_000_000)
            # From another thread, while the loop reads.
            future = await asyncio.to_thread(pool.submit, sum, [1, 2, 3])
            assert await asyncio.wrap_future(future) == 6
            seen += pool.pids()
            with pytest.raises(WorkerDied, match="restarted"):
                await pool.run(os._exit, 3)
            again = await pool.run(sentence_job, "Hello there.", settings)
            assert again["channels_json"] == result["channels_json"]
            assert again["pcm"] == result["pcm"]
            seen += pool.pids()
            with pytest.raises(WorkerDied, match="restarted"):
                await pool.run(_half_a_message_then_exit)
            assert (await pool.run(sentence_job, "Still here.", settings))["words"]
            seen += pool.pids()
            assert pool.pending == 0
        finally:
            await asyncio.to_thread(pool.close)
        return seen, pool._watched

    seen, watched = asyncio.run(scenario())
    assert len(set(seen)) == 3  # each death brought a new worker
    assert not any(_alive(pid) for pid in seen)  # none left behind by close()
    assert watched == {}  # and the loop watches nothing of the pool


def test_a_pool_read_by_the_loop_is_closed_from_the_loop_too():
    async def scenario() -> list[int]:
        pool = WorkerPool(workers=1, max_queue=2, model=None, backend="espeak")
        await asyncio.to_thread(pool.start)
        pool.serve_on(asyncio.get_running_loop())
        assert await pool.run(sum, [4, 5]) == 9
        pids = pool.pids()
        pool.close()  # in the loop's own thread
        assert pool._watched == {}
        with pytest.raises(WorkerDied, match="stopped"):
            pool.submit(sum, [1])
        return pids

    pids = asyncio.run(scenario())
    assert pids and not any(_alive(pid) for pid in pids)


def _ahead_then_fail() -> None:
    """Run in a worker: send a result's entry ahead, then fail the job."""
    from asa.serve.workers import _send_ahead

    _send_ahead("pcm", b"not for the next job")
    raise ValueError("failed after sending ahead")


def _a_result_without_audio() -> dict:
    return {"pcm": None}


@pytest.mark.parametrize("read_by_the_loop", [False, True])
def test_the_audio_sent_ahead_is_put_back_in_its_own_result_only(read_by_the_loop):
    settings = Settings(backend="espeak", seed=4)
    here = sentence_job("Sent on ahead of the rest.", settings)

    async def scenario() -> tuple[dict, dict]:
        pool = WorkerPool(workers=1, max_queue=2, model=None, backend="espeak")
        await asyncio.to_thread(pool.start)
        if read_by_the_loop:
            pool.serve_on(asyncio.get_running_loop())
        try:
            there = await pool.run(sentence_job, "Sent on ahead of the rest.", settings)
            with pytest.raises(ValueError, match="after sending ahead"):
                await pool.run(_ahead_then_fail)
            after = await pool.run(_a_result_without_audio)
        finally:
            await asyncio.to_thread(pool.close)
        return there, after

    there, after = asyncio.run(scenario())
    assert there["pcm"] == here["pcm"] and len(here["pcm"]) > 1000
    assert there["channels_json"] == here["channels_json"]
    assert after == {"pcm": None}  # what the failed job sent ahead was dropped
