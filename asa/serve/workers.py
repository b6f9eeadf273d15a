"""Speech synthesis in worker processes, shared by every connection through a bounded queue.

espeak is not re-entrant and holds the GIL inside its synthesis callback, so the server's
event loop never synthesizes: each job runs :func:`asa.pipeline.speak` in one of N worker
processes (started with ``spawn``, warmed up once). At most ``max_queue`` jobs are waiting
or running at a time; one more raises :class:`Busy`, which the server answers with 503 and
a ``Retry-After`` worked out from the measured job time.

The job functions at the top of this module run in the workers; they return plain data
(dicts, lists, bytes), never a whole Script, to keep what crosses the process boundary small.
"""

from __future__ import annotations

import asyncio
import functools
import gc
import io
import json
import logging
import math
import multiprocessing
import os
import pickle
import signal
import socket
import threading
import time
from collections import deque
from collections.abc import Callable, Iterable
from concurrent.futures import Future, ThreadPoolExecutor
from multiprocessing import connection as mp_connection
from typing import Any

import numpy as np

from asa.errors import AsaError
from asa.interrupts import children_spared
from asa.settings import Settings

__all__ = [
    "Busy",
    "WorkerDied",
    "WorkerPool",
    "document_job",
    "sentence_job",
    "voices_job",
]


class Busy(AsaError):
    """Every worker is busy and the queue is full; retry after :attr:`retry_after` seconds."""

    def __init__(self, message: str, retry_after: int) -> None:
        super().__init__(message)
        self.retry_after = retry_after


class WorkerDied(AsaError):
    """A worker process ended while it held a job (the pool is started anew)."""


def _start_worker(model: str | None, backend: str) -> None:
    # Ctrl+C reaches the whole process group: the server stops its workers itself, and a
    # worker interrupted on its own would only print a traceback.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # Load the model, the tagger and the speech engine before the first request needs them.
    try:
        sentence_job(
            "Ready.", Settings(model=model, backend=backend), (), ("Ready.",), True, (0, {})
        )
    except Exception:
        pass
    # What the warm-up loaded (the tagger, the dictionaries, the model: some 30,000 objects,
    # a 7 ms full collection) lives as long as the worker: the collector leaves it be.
    gc.collect()
    gc.freeze()


_ANALYSER: ThreadPoolExecutor | None = None


def _analyser() -> ThreadPoolExecutor:
    # The thread that tags each sentence while espeak speaks it (asa.pipeline.speak_overlapped).
    global _ANALYSER
    if _ANALYSER is None:
        _ANALYSER = ThreadPoolExecutor(1, thread_name_prefix="asa-analysis")
    return _ANALYSER


def _r(value: float, decimals: int = 4) -> float:
    # Adding 0.0 turns -0.0 into 0.0: equal results give equal bytes.
    return round(float(value), decimals) + 0.0


def document_job(text: str, settings: Settings, format_name: str, format_options: dict) -> bytes:
    """Speak ``text`` whole with ``settings`` and write it in ``format_name``; runs in a worker.

    Returns
    -------
    bytes
        What the format's writer wrote.
    """
    from asa.formats import FORMATS
    from asa.pipeline import speak

    script = speak(text, settings)
    if format_name == "wav" and script.speech.audio is None:
        raise AsaError(f"format wav needs audio, but the {script.speech.backend!r} timing has none")
    buffer = io.BytesIO()
    FORMATS[format_name].writer(script, buffer, **format_options)
    return buffer.getvalue()


def sentence_job(
    text: str,
    settings: Settings,
    given: Iterable[str] = (),
    before: tuple[str, ...] = (),
    frames: bool = True,
    written: tuple[float, dict] | None = None,
) -> dict[str, Any]:
    """Speak one sentence with ``settings`` (its seed included); runs in a worker.

    ``given`` holds the lemmas the speaker mentioned before, least recently mentioned first
    (their words are given, not new: :mod:`asa.serve.given`), and ``before`` the texts
    spoken after those and just before this one (the sentence still being synthesized when
    this one was queued): their lemmas are remembered here, in order, first. ``frames``
    False leaves the rounded arrays out (``channels`` None): a client served as soon as
    ready needs only their JSON, and the arrays are most of the time a result spends in
    pickling. ``written``, ``(start, fields)``, asks for the sentence's message too,
    :func:`asa.serve.stream.sentence_message` of the result with those arguments: it comes
    as ``message`` (with ``written`` as it was given), and the words, phonemes and
    gestures, which only the message needs, as None.

    The tracks are rounded and written as JSON here, in the worker, with numpy: the event
    loop only splices that text into the sentence's message (see
    :func:`asa.serve.stream.sentence_message`).

    Returns
    -------
    dict
        ``duration`` (s), ``sample_rate``, ``text`` (as shown: markup taken out), ``words``
        (spans in ``text``), ``phonemes``, ``gestures`` (times in seconds from the start of
        this sentence), ``fps``, ``n_frames``, ``channels`` (name -> values in degrees or
        weights, rounded to 4 decimals, a float array per channel; None unless ``frames``),
        ``channels_json`` (the JSON object of
        those lists, as ``json.dumps`` writes it with no spaces), ``pcm`` (16-bit
        little-endian mono samples, or None) and ``lemmas`` (:func:`asa.serve.given.lemmas_of`
        the sentence: what it leaves given). In a worker the PCM is sent to the pool as
        soon as espeak has spoken, ahead of the rest (:func:`_send_ahead`), and the pool
        puts it back in the result.
    """
    from asa.pipeline import speak_overlapped
    from asa.serve.given import lemmas_of, remembered, text_lemmas

    memory = tuple(given)
    for earlier in before:
        memory = remembered(memory, text_lemmas(earlier))
    ahead: dict[str, bytes] = {}

    def send_audio(speech) -> None:
        # The audio (most of the result's bytes) goes to the pool while the gestures,
        # tracks and message are made: the result that follows is a fifth of its size.
        if speech.audio is not None:
            ahead["pcm"] = _pcm(speech.audio)
            _send_ahead("pcm", ahead["pcm"])

    script, document = speak_overlapped(
        text,
        settings,
        given=memory,
        helper=_analyser(),
        on_speech=send_audio if _CONNECTION is not None else None,
    )
    speech, tracks = script.speech, script.tracks
    audio = speech.audio
    channels, channels_json = _rounded_channels(tracks.channels)
    pcm = ahead.get("pcm")
    if pcm is None and audio is not None:
        pcm = _pcm(audio)
    result = {
        "duration": float(speech.duration),
        "sample_rate": speech.sample_rate if audio is not None else None,
        "backend": speech.backend,
        "text": speech.text,
        "words": [(w.text, w.char_start, w.char_end, w.start, w.end) for w in speech.words],
        "phonemes": [(p.symbol, p.start, p.end, p.word, p.stress) for p in speech.phonemes],
        "gestures": [
            (g.kind, g.direction, _r(g.amplitude, 3), g.start, g.end, g.peak)
            for g in script.timeline.gestures
        ],
        "fps": float(tracks.fps),
        "n_frames": tracks.n_frames,
        "channels": channels if frames else None,
        "channels_json": channels_json,
        "pcm": pcm,
        "lemmas": lemmas_of(document),
    }
    if written is not None:
        from asa.serve.stream import sentence_message

        start, fields = written
        result["message"] = sentence_message(result, start=start, **fields)
        result["written"] = written
        result["words"] = result["phonemes"] = result["gestures"] = None
    if ahead:
        result["pcm"] = None  # sent ahead: the pool puts it back in (WorkerPool._finish)
    return result


def _pcm(audio: np.ndarray) -> bytes:
    return audio.astype("<i2").tobytes()


def _send_ahead(name: str, data: bytes) -> None:
    """In a worker, during a job: send ``data`` to the pool now, as the entry ``name`` of
    the job's result (a dict) to come. A job that fails drops what it sent ahead."""
    _CONNECTION.send_bytes(b"".join((_AHEAD, name.encode("ascii"), b"\0", data)))


# The first byte of a message sent ahead (a result is a pickle: b"\x80"; or b"ready"),
# and how far its name's end may be.
_AHEAD = b"+"
_AHEAD_NAME = 64


# JSON text of the fractions .0000 to .9999 (trailing zeros dropped, one digit kept) and of
# the whole numbers below _WHOLE_LIMIT: a value's text is looked up, not formatted.
_FRACTIONS = np.array([f".{i:04d}".rstrip("0").ljust(2, "0") for i in range(10_000)], dtype="S5")
_WHOLE_LIMIT = 1000
_WHOLES = np.array([str(i) for i in range(_WHOLE_LIMIT)], dtype="S3")


def _json_numbers(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``round(v, 4) + 0.0`` of every value, and json's text of it, vectorised.

    Returns
    -------
    texts : ndarray of bytes (numpy ``S``), shape (n,)
        ``repr(round(v, 4) + 0.0)`` of each value.
    rounded : ndarray of float, shape (n,)
        The rounded values (what each text reads back as).
    """
    values = np.asarray(values, dtype=float)
    with np.errstate(invalid="ignore", over="ignore"):
        scaled = values * 1e4
        units = np.rint(scaled)
        # Only where the product sits within its own rounding of a half-way point could the
        # exact decimal value round the other way: those (and huge values) go to Python.
        tie = np.abs(np.abs(scaled - np.trunc(scaled)) - 0.5) <= np.abs(scaled) * 2.0**-51
        slow = ~(np.abs(units) < _WHOLE_LIMIT * 10_000) | tie
    units = np.where(slow, 0.0, units).astype(np.int64)
    # Zero is most values of a sentence's channels (the face and mouth at rest): "0.0".
    texts = np.full(len(units), b"0.0", dtype="S9")
    moving = np.flatnonzero(units)
    if moving.size:
        some = units[moving]
        whole, fraction = np.divmod(np.abs(some), 10_000)
        part = np.strings.add(_WHOLES[whole], _FRACTIONS[fraction]).astype("S9")
        negative = some < 0
        part[negative] = np.strings.add(b"-", part[negative])
        texts[moving] = part
    # An integer over 10**4, both exact in binary, divides to the double nearest the
    # decimal: the value round() gives and float() reads from the text.
    rounded = units / 1e4 + 0.0
    if slow.any():
        where = np.flatnonzero(slow)
        exact = [round(v, 4) + 0.0 for v in values[where].tolist()]
        text = [repr(v).encode("ascii") for v in exact]
        texts = texts.astype(f"S{max(texts.itemsize, *map(len, text))}")
        texts[where] = text
        rounded[where] = exact
    return texts, rounded


@functools.lru_cache(maxsize=256)
def _json_name(name: str) -> str:
    # The same few channel names in every sentence.
    return json.dumps(name)


def _rounded_channels(channels) -> tuple[dict[str, np.ndarray], str]:
    """Every channel rounded to 4 decimals, and the JSON object of their lists.

    The text is what ``json.dumps({name: [round(v, 4) + 0.0 for v in values]},
    separators=(",", ":"))`` writes, made for all channels in one vectorised pass.
    """
    names = list(channels)
    lengths = [len(channels[name]) for name in names]
    values = np.concatenate([np.asarray(channels[name], dtype=float) for name in names])
    texts, rounded = _json_numbers(values)
    # A channel at rest (most of the face and mouth, most of the time) is all "0.0".
    if all(lengths):
        moving = np.add.reduceat(rounded != 0, np.cumsum([0, *lengths[:-1]])).tolist()
    else:
        moving = [True] * len(names)
    pieces, arrays, at = [], {}, 0
    for name, length, moves in zip(names, lengths, moving, strict=True):
        arrays[name] = rounded[at : at + length]
        if moves:
            body = b",".join(texts[at : at + length].tolist()).decode("ascii")
        else:
            body = ",".join(["0.0"] * length)
        pieces.append(f"{_json_name(name)}:[{body}]")
        at += length
    return arrays, "{" + ",".join(pieces) + "}"


def voices_job(backend: str) -> list[str]:
    """The voices of ``backend``; runs in a worker (espeak is loaded only there)."""
    from asa.speech import list_voices

    return list_voices("espeak" if backend == "auto" else backend)


_PIPE_BYTES = 1 << 20
_LOG = logging.getLogger("asa.serve")


class _Job:
    __slots__ = ("args", "function", "future", "started")

    def __init__(self, function: Callable[..., Any], args: tuple, future: Future) -> None:
        self.function, self.args, self.future = function, args, future
        self.started = time.perf_counter()


class _Worker:
    """One worker process and the parent's end of its pipe."""

    def __init__(self, context, model: str | None, backend: str) -> None:
        self.connection, child = context.Pipe()
        for end in (self.connection, child):
            _widen(end)
        self.process = context.Process(
            target=_serve, args=(child, model, backend), name="asa-serve-worker", daemon=True
        )
        with children_spared():
            self.process.start()
        child.close()
        self.ready = threading.Event()  # warmed up
        self.job: _Job | None = None
        self.ahead: dict[str, bytes] = {}  # what its job sent ahead of its result

    def stop(self) -> None:
        try:
            self.connection.send_bytes(b"")  # the worker ends after its current job
        except OSError:
            pass
        self.process.join(5)
        if self.process.is_alive():
            self.process.kill()
            self.process.join(5)
        self.connection.close()


class _Frames:
    """The messages coming down one worker's pipe, read without ever blocking.

    The worker writes each message as :meth:`multiprocessing.connection.Connection.send_bytes`
    does: a 4-byte big-endian signed length (-1, then an 8-byte length, for a message of 2 GiB
    or more), then the bytes. They are read into one buffer kept for the pipe's life (no
    allocation per read), where what has come of a message not yet whole waits for the rest.
    """

    def __init__(self, connection) -> None:
        # A socket of its own (a duplicate of the pipe's descriptor) for MSG_DONTWAIT reads:
        # the pipe itself stays blocking for the pool's writes.
        self.sock = socket.socket(fileno=os.dup(connection.fileno()))
        self.buffer = bytearray(_PIPE_BYTES)
        self.filled = 0  # bytes at the start of buffer: a message begun

    def read(self, handle: Callable[[memoryview], object]) -> bool:
        """Call ``handle`` with each message made whole by what can be read now (a view
        of the buffer, valid during the call only); return whether the pipe has ended."""
        while True:
            if self.filled == len(self.buffer):
                self._grow(2 * len(self.buffer))
            with memoryview(self.buffer) as view:
                try:
                    count = self.sock.recv_into(view[self.filled :], 0, socket.MSG_DONTWAIT)
                except (BlockingIOError, InterruptedError):
                    return False
                except OSError:
                    return True
            if count == 0:
                return True
            self.filled += count
            self._hand_on(handle)

    def _hand_on(self, handle) -> None:
        at, filled = 0, self.filled
        with memoryview(self.buffer) as view:
            while filled - at >= 4:
                size, head = int.from_bytes(view[at : at + 4], "big", signed=True), 4
                if size == -1:
                    if filled - at < 12:
                        break
                    size, head = int.from_bytes(view[at + 4 : at + 12], "big"), 12
                if filled - at - head < size:
                    break
                with view[at + head : at + head + size] as message:
                    handle(message)
                at += head + size
        if at:  # what is left of a message begun moves to the start
            self.buffer[: filled - at] = self.buffer[at:filled]
            self.filled = filled - at
        if self.filled == 0 and len(self.buffer) > _PIPE_BYTES:
            self.buffer = bytearray(_PIPE_BYTES)  # after a message larger than the pipe
        elif self.filled >= 4:
            size = int.from_bytes(self.buffer[:4], "big", signed=True)
            if size >= 0 and 4 + size > len(self.buffer):
                self._grow(4 + size)  # room for the whole of it, once

    def _grow(self, size: int) -> None:
        bigger = bytearray(size)
        bigger[: self.filled] = self.buffer[: self.filled]
        self.buffer = bigger

    def close(self) -> None:
        self.sock.close()


def _widen(connection) -> None:
    # A sentence's result (its PCM, about 300 KB) then passes in one write, not in pieces
    # each waiting for the other process to be scheduled and read.
    try:
        with socket.socket(fileno=os.dup(connection.fileno())) as sock:
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, _PIPE_BYTES)
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, _PIPE_BYTES)
    except OSError:
        pass  # the system's default buffers


_CONNECTION = None  # in a worker: its end of the pipe


def _serve(connection, model: str | None, backend: str) -> None:
    """A worker's life: warm up, then run the jobs its pipe brings, one at a time."""
    global _CONNECTION
    _CONNECTION = connection
    _start_worker(model, backend)
    connection.send_bytes(b"ready")
    while True:
        try:
            message = connection.recv_bytes()
        except (EOFError, OSError):
            return  # the server is gone
        if not message:
            return
        function, args = pickle.loads(message)
        try:
            reply = (True, function(*args))
        except Exception as error:
            reply = (False, error)
        try:
            data = pickle.dumps(reply, protocol=pickle.HIGHEST_PROTOCOL)
        except Exception as error:  # an unpicklable result or exception: say what it was
            data = pickle.dumps((False, AsaError(f"a speech worker could not reply: {error!r}")))
        connection.send_bytes(data)


class WorkerPool:
    """N worker processes behind a bounded queue of jobs.

    Each worker has its own pipe: a job is written straight to an idle worker's pipe by the
    thread that submits it, and one reader of the pool receives every result (and notices
    a worker that died, which it replaces) and hands the worker its next queued job: a
    thread of the pool's, or, once :meth:`serve_on` is called, the server's event loop
    itself. A :class:`concurrent.futures.ProcessPoolExecutor` passes every job and result
    through a management thread and a queue feeder thread besides.

    Parameters
    ----------
    workers : int
        Number of processes, >= 1.
    max_queue : int
        Jobs waiting or running at once, >= ``workers``; one more raises :class:`Busy`.
    model : str or None
        Model file every worker uses (None: the shipped default).
    backend : str
        Speech backend the workers warm up.
    """

    def __init__(self, *, workers: int, max_queue: int, model: str | None, backend: str) -> None:
        self.workers = workers
        self.max_queue = max_queue
        self._model = model
        self._backend = backend
        self._context = multiprocessing.get_context("spawn")
        # Reentrant: a future's done-callbacks run where its result is set, under the lock.
        self._lock = threading.RLock()
        self._pending = 0
        self._completed = 0
        self._mean_seconds = 0.05  # a first guess of one job's time, updated as jobs end
        self._queue: deque[_Job] = deque()
        self._pool: list[_Worker] = []
        self._wake_reader, self._wake_writer = self._context.Pipe(duplex=False)
        self._closed = False
        self._reader: threading.Thread | None = None
        # Once serve_on(loop): the loop that reads the pipes, and each watched pipe's reader.
        self._loop: asyncio.AbstractEventLoop | None = None
        self._watched: dict[_Worker, _Frames] = {}

    def start(self) -> None:
        """Start every worker and wait until each has warmed up (seconds, once)."""
        with self._lock:
            if self._reader is None:
                self._pool = [
                    _Worker(self._context, self._model, self._backend) for _ in range(self.workers)
                ]
                self._reader = threading.Thread(
                    target=self._read, name="asa-serve-results", daemon=True
                )
                self._reader.start()
            pool = list(self._pool)
        for worker in pool:
            while not worker.ready.wait(0.1):
                if not worker.process.is_alive():
                    break  # the reader replaces it; its replacement warms up in turn

    def serve_on(self, loop: asyncio.AbstractEventLoop) -> None:
        """Read the workers' results in ``loop`` from now on (call it there, once started).

        The loop then watches every pipe itself (``add_reader``), so a result reaches the
        request awaiting it in the thread that reads it, without a hand-off from the pool's
        reader thread, which ends (that hand-off, a wake-up of the loop from another thread,
        took 0.2 ms a result, and some milliseconds at the 99th percentile). Partial messages
        wait for their rest without blocking the loop. The pool is the loop's from then on:
        :meth:`close` it before the loop ends.
        """
        with self._lock:
            if self._closed or self._loop is not None:
                return
            self._loop = loop
        if self._reader is not None:
            try:
                self._wake_writer.send_bytes(b"")  # the reader thread sees the loop and ends
            except OSError:
                pass
            self._reader.join()
        with self._lock:
            pool = list(self._pool)
        for worker in pool:
            self._watch(worker)

    @property
    def pending(self) -> int:
        """Jobs waiting or running now."""
        with self._lock:
            return self._pending

    @property
    def completed(self) -> int:
        """Jobs run to their end (with a result or an error) since the start."""
        with self._lock:
            return self._completed

    def pids(self) -> list[int]:
        """Process ids of the live workers."""
        with self._lock:
            return sorted(w.process.pid for w in self._pool if w.process.is_alive())

    def retry_after(self) -> int:
        """Seconds a refused client should wait: the queue's expected drain time, >= 1."""
        with self._lock:
            seconds = self._pending * self._mean_seconds / self.workers
        return max(1, math.ceil(seconds))

    def submit(self, function: Callable[..., Any], *args: Any) -> Future:
        """Queue ``function(*args)`` for a worker (``asyncio.wrap_future`` it to await it).

        Raises
        ------
        Busy
            The queue is full (nothing was queued).
        WorkerDied
            The pool is closed.
        """
        if self._reader is None:
            self.start()
        future: Future = Future()
        with self._lock:
            if self._closed:
                raise WorkerDied("the speech workers have stopped")
            if self._pending >= self.max_queue:
                seconds = max(1, math.ceil(self._pending * self._mean_seconds / self.workers))
                raise Busy(
                    f"the server is busy ({self._pending} jobs queued for {self.workers} "
                    f"workers); retry in {seconds} s",
                    seconds,
                )
            self._pending += 1
            self._queue.append(_Job(function, args, future))
            self._dispatch()
        return future

    async def run(self, function: Callable[..., Any], *args: Any) -> Any:
        """Run ``function(*args)`` in a worker and return its result.

        Raises
        ------
        Busy
            The queue is full.
        WorkerDied
            The worker ended during the job; it was started anew.
        """
        return await asyncio.wrap_future(self.submit(function, *args))

    # ---- under self._lock
    def _dispatch(self) -> None:
        # Give queued jobs to idle, warm workers; a job cancelled while it waited is dropped.
        for worker in self._pool:
            if not self._queue:
                return
            if worker.job is not None or not worker.ready.is_set():
                continue
            while self._queue:
                job = self._queue.popleft()
                if not job.future.set_running_or_notify_cancel():
                    self._pending -= 1
                    continue
                try:
                    message = pickle.dumps((job.function, job.args), pickle.HIGHEST_PROTOCOL)
                except Exception as error:
                    self._pending -= 1
                    job.future.set_exception(
                        AsaError(f"a job for the speech workers could not be sent: {error!r}")
                    )
                    continue
                try:
                    worker.connection.send_bytes(message)
                except OSError:  # it died: the reader replaces it
                    worker.ready.clear()
                    self._pending -= 1
                    job.future.set_exception(
                        WorkerDied("a speech worker had stopped; it was restarted, retry")
                    )
                    break
                job.started = time.perf_counter()
                worker.job, worker.ahead = job, {}
                break

    def _finish(self, worker: _Worker, ok: bool, value: Any) -> None:
        job, worker.job = worker.job, None
        ahead, worker.ahead = worker.ahead, {}
        if ok and ahead and isinstance(value, dict):
            value.update(ahead)
        if job is None:
            return
        self._pending -= 1
        self._completed += 1
        seconds = time.perf_counter() - job.started
        self._mean_seconds += 0.1 * (seconds - self._mean_seconds)
        if ok:
            job.future.set_result(value)
        else:
            job.future.set_exception(value)

    # ---- the reader thread
    def _read(self) -> None:
        # Every result passes here: a fault must not end the thread (and hang every job).
        while True:
            try:
                if not self._read_once():
                    return
            except Exception:
                _LOG.exception("the worker pool's reader met an error; it goes on")
                time.sleep(0.1)

    def _read_once(self) -> bool:
        # Wait for results, ended workers or the wake-up of close() or serve_on(); False
        # once closed or once the loop reads.
        while True:
            with self._lock:
                if self._closed or self._loop is not None:
                    return False
                ends = {w.connection: w for w in self._pool}
                ends.update({w.process.sentinel: w for w in self._pool})
            ready = mp_connection.wait([*ends, self._wake_reader])
            for end in ready:
                if end is self._wake_reader:
                    try:
                        self._wake_reader.recv_bytes()
                    except (EOFError, OSError):
                        return False
                    continue
                worker = ends[end]
                with self._lock:
                    if worker not in self._pool:
                        continue  # replaced a moment ago (its pipe and its end both woke)
                if end is worker.connection:
                    try:
                        data = worker.connection.recv_bytes()
                    except (EOFError, OSError):
                        self._replace(worker)
                        continue
                    self._received(worker, data)
                elif not worker.connection.poll():
                    self._replace(worker)  # ended, with nothing left to read

    def _received(self, worker: _Worker, data: bytes | memoryview) -> None:
        # One message of a worker: it is warm, or here is its job's result.
        with self._lock:
            if worker not in self._pool:
                return
            if data[:1] == _AHEAD:
                end = bytes(data[:_AHEAD_NAME]).index(b"\0")
                worker.ahead[bytes(data[1:end]).decode("ascii")] = bytes(data[end + 1 :])
                return
            if data == b"ready":
                worker.ready.set()
            else:
                try:
                    ok, value = pickle.loads(data)
                except Exception as error:  # e.g. an exception type not rebuilt
                    ok, value = False, AsaError(f"a speech worker's reply: {error!r}")
                self._finish(worker, ok, value)
            self._dispatch()

    def _dropped(self, worker: _Worker) -> bool:
        # Take an ended worker out of the pool (its job fails); whether it was in it.
        with self._lock:
            if self._closed or worker not in self._pool:
                return False
            self._pool.remove(worker)
            if worker.job is not None:
                self._finish(
                    worker,
                    False,
                    WorkerDied("a speech worker stopped during the job; it was restarted, retry"),
                )
            return True

    def _replace(self, worker: _Worker) -> None:
        if self._dropped(worker):
            self._respawn(worker)

    def _respawn(self, dead: _Worker) -> None:
        # Outside the lock and, once a loop reads, outside the loop: slow (a new process).
        dead.process.join(1)
        dead.connection.close()
        fresh = _Worker(self._context, self._model, self._backend)
        with self._lock:
            closed = self._closed
            if not closed:
                self._pool.append(fresh)
            loop = self._loop
        if closed:
            fresh.stop()
        elif loop is not None:
            try:
                loop.call_soon_threadsafe(self._watch, fresh)
            except RuntimeError:
                pass  # the loop has ended (close() stops the worker)

    # ---- the event loop's reading (serve_on)
    def _watch(self, worker: _Worker) -> None:
        with self._lock:
            if self._closed or worker not in self._pool or worker in self._watched:
                return
            frames = self._watched[worker] = _Frames(worker.connection)
        self._loop.add_reader(frames.sock.fileno(), self._on_pipe, worker)
        self._loop.add_reader(worker.process.sentinel, self._on_end, worker)

    def _on_pipe(self, worker: _Worker) -> None:
        frames = self._watched.get(worker)
        if frames is None:
            return
        try:
            ended = frames.read(lambda data: self._received(worker, data))
        except Exception:  # a fault here must not leave the loop watching a broken pipe
            _LOG.exception("reading a speech worker's pipe failed; the worker is restarted")
            ended = True
        if ended:
            self._lost(worker)

    def _on_end(self, worker: _Worker) -> None:
        self._on_pipe(worker)  # what it wrote before it ended comes first
        if worker in self._watched:
            self._lost(worker)

    def _unwatch(self, worker: _Worker) -> None:
        frames = self._watched.pop(worker, None)
        if frames is None:
            return
        if not self._loop.is_closed():
            self._loop.remove_reader(frames.sock.fileno())
            self._loop.remove_reader(worker.process.sentinel)
        frames.close()

    def _lost(self, worker: _Worker) -> None:
        self._unwatch(worker)
        if self._dropped(worker):
            self._loop.run_in_executor(None, self._respawn, worker)

    def _unwatch_all(self) -> None:
        for worker in list(self._watched):
            self._unwatch(worker)

    def _stop_watching(self) -> None:
        # Called by close(), in whichever thread: the loop's readers are removed in the loop.
        loop = self._loop
        if loop is None:
            return
        try:
            running = asyncio.get_running_loop()
        except RuntimeError:
            running = None
        if running is loop or loop.is_closed() or not loop.is_running():
            self._unwatch_all()
            return
        done = threading.Event()

        def unwatch() -> None:
            try:
                self._unwatch_all()
            finally:
                done.set()

        try:
            loop.call_soon_threadsafe(unwatch)
        except RuntimeError:  # closed meanwhile
            self._unwatch_all()
            return
        done.wait(5)

    def close(self) -> None:
        """Stop the workers: queued jobs are dropped, running ones finish first."""
        with self._lock:
            if self._closed:
                return
            self._closed = True
            for job in self._queue:
                job.future.cancel()
                self._pending -= 1
            self._queue.clear()
            pool, self._pool = self._pool, []
        self._stop_watching()
        try:
            self._wake_writer.send_bytes(b"")
        except OSError:
            pass
        if self._reader is not None:
            self._reader.join(5)
        for worker in pool:
            worker.stop()
        with self._lock:
            for worker in pool:
                if worker.job is not None:
                    self._finish(worker, False, WorkerDied("the speech workers have stopped"))
