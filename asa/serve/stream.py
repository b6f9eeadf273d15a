"""``WS /stream``: text in, sentence after sentence of speech and head motion out.

One connection is one speaker with one running clock: the time, in seconds, since the start
of the first sentence it was sent (the audio of all its sentences laid end to end). The
client sends JSON messages (or plain text not starting with ``{`` or ``[``, taken as the
text of a ``speak``):

- ``{"type": "config", "seed": 7, "pace": "realtime", "livelink": "127.0.0.1:11111",
  "voice": ..., "rate": ..., "fps": ..., "expressivity": ...}`` before the first ``speak``:
  the connection's seed and defaults;
- ``{"type": "speak", "text": "...", "voice": ..., ...}``: one or many sentences; more may
  follow and are spoken in turn;
- ``{"type": "cancel"}``: stops everything being spoken or waiting at once (barge-in).

The server answers ``ready`` on connecting (with the seed, the pace and the limits),
``accepted`` per ``speak`` (with its number of
sentences), then per sentence a ``sentence`` JSON message (words, phonemes, gestures and
tracks, all times on the running clock) followed by one binary message of its 16-bit mono
PCM; ``done`` after an utterance's last sentence, ``cancelled`` after a cancel, ``error``
(with an HTTP-like ``status``) for a bad message, after which the connection goes on. With
pace ``realtime`` each sentence is sent when its time comes, followed by one ``frame``
message per track frame at the track fps (``pitch``, ``yaw``, ``roll``, and a ``channels``
object with the face and mouth channels when the tracks have them); a Live Link target
gets the frames as Live Link Face packets at the same pace.

One connection is one speaker: a content word it has said once is given, not new, in the
later sentences of that connection, as it would be in one text spoken whole, while its lemma
is among the :data:`~asa.serve.given.GIVEN_LIMIT` last mentioned (:mod:`asa.serve.given`).
The workers find each sentence's lemmas as they analyse it. Every accepted ``speak`` leaves
its words given, even if it is cancelled.

The connection holds one :class:`numpy.random.Generator` seeded by its seed. Each accepted
``speak`` draws the seeds of its sentences from it, in order, so the same messages sent with
the same seed give the same bytes back, whatever was cancelled in between.
"""

from __future__ import annotations

import asyncio
import itertools
import json
import logging
from collections import deque
from dataclasses import dataclass
from json.encoder import encode_basestring
from typing import Any

import numpy as np

from asa.errors import AsaError, ParameterError
from asa.formats.livelink import frame_values
from asa.serve.config import PACES, ServerConfig, is_loopback
from asa.serve.given import remembered, text_lemmas
from asa.serve.livelink import LiveLinkSender, parse_target
from asa.serve.options import SPEAK_FIELDS, speak_options
from asa.serve.workers import Busy, WorkerDied, WorkerPool, _json_numbers, sentence_job
from asa.settings import Settings
from huge.errors import HugeError

__all__ = ["LOOKAHEAD", "sentence_chunks", "sentence_message", "stream_session"]

#: Sentences of one connection being synthesized at once (the next is ready when one ends).
LOOKAHEAD = 2
_CONFIG_FIELDS = {"type", "seed", "pace", "livelink", *SPEAK_FIELDS}
_SPEAK_FIELDS = {"type", "text", *SPEAK_FIELDS}
_LOG = logging.getLogger("asa.serve")
_HEAD = ("pitch", "yaw", "roll")
_timeout = getattr(asyncio, "timeout", None)
# Texts up to this many characters are cut into sentences on the event loop (well under a
# millisecond); longer ones in a thread, so that other connections' frames keep their pace.
_INLINE_TEXT = 1000


def sentence_chunks(text: str) -> list[tuple[int, str]]:
    """``text`` cut into its sentences (as :func:`asa.lexical.analyze` finds them).

    Every character belongs to one piece: a cut falls at the first space after a sentence's
    last token, so markup such as ``*word*`` stays with its sentence.

    Returns
    -------
    list of (int, str)
        Each piece's character offset in ``text`` and the piece.

    Raises
    ------
    ParameterError
        The text holds nothing to speak.
    """
    from asa.lexical.analyze import sentence_spans

    sentences = sentence_spans(text)
    if not sentences:
        raise ParameterError("the text holds nothing to speak; send some words")
    cuts = [0]
    for (_, before_end), (after_start, _) in itertools.pairwise(sentences):
        cut = after_start
        for i in range(before_end, after_start):
            if text[i].isspace():
                cut = i
                break
        cuts.append(cut)
    cuts.append(len(text))
    return [(a, text[a:b]) for a, b in itertools.pairwise(cuts) if text[a:b].strip()]


def _remembered_texts(memory: tuple[str, ...], texts: list[str]) -> tuple[str, ...]:
    # A text that cannot be analysed (its worker said why) leaves nothing given.
    for text in texts:
        try:
            memory = remembered(memory, text_lemmas(text))
        except (AsaError, HugeError):
            pass
    return memory


def _r(value: float) -> float:
    return round(float(value), 4) + 0.0


def _dumps(message: Any) -> str:
    return json.dumps(message, ensure_ascii=False, separators=(",", ":"), allow_nan=False)


def sentence_message(result: dict[str, Any], *, start: float, **fields: Any) -> str:
    """The ``sentence`` message of one worker result as JSON text, its times moved to
    ``start`` (s).

    The text is ``json.dumps`` of the message object (no spaces), in this key order: type,
    the ``fields``, start, end, duration, backend, text, words, phonemes, gestures, tracks
    (fps, start, n_frames, channels), audio. The tracks' channels, most of the message,
    come as the text the worker wrote (``result["channels_json"]``) and are spliced in.

    Parameters
    ----------
    result : dict
        What :func:`asa.serve.workers.sentence_job` returned.
    start : float
        Running-clock time of the sentence's first sample, seconds.
    **fields
        Put first in the message (``utterance``, ``index``, ``sequence``, ``char_start``,
        ``char_end``: where the sentence is in the utterance's text).
    """
    duration = result["duration"]
    audio = None
    if result["pcm"] is not None:
        audio = {
            "encoding": "pcm_s16le",
            "channels": 1,
            "sample_rate": result["sample_rate"],
            "samples": len(result["pcm"]) // 2,
        }
    head = {
        "type": "sentence",
        **fields,
        "start": _r(start),
        "end": _r(start + duration),
        "duration": _r(duration),
        "backend": result["backend"],
        "text": result["text"],
    }
    lists = _timed_lists(result["words"], result["phonemes"], result["gestures"], start)
    tracks = _dumps({"fps": result["fps"], "start": _r(start), "n_frames": result["n_frames"]})
    return (
        f'{_dumps(head)[:-1]},{lists},"tracks":{tracks[:-1]},"channels":{result["channels_json"]}}},'
        f'"audio":{_dumps(audio)}}}'
    )


def _timed_lists(words, phonemes, gestures, start: float) -> str:
    """``"words":[...],"phonemes":[...],"gestures":[...]`` of a sentence message, as
    ``json.dumps`` writes them with their times moved to ``start`` and rounded (``_r``).

    The times (a hundred or more a sentence) are rounded and written in one vectorised
    pass (:func:`asa.serve.workers._json_numbers`, exactly ``repr(_r(start + t))``), the
    strings by json's own escaping: the same text as :func:`_timed_lists_dumped`, in a
    third of its time.
    """
    times = [t for _, _, _, s, e in words for t in (s, e)]
    times += [t for _, s, e, _, _ in phonemes for t in (s, e)]
    times += [t for _, _, _, s, e, peak in gestures for t in (s, e, peak)]
    values = start + np.asarray(times, dtype=float)
    if not np.isfinite(values).all():
        return _timed_lists_dumped(words, phonemes, gestures, start)  # json's own error
    texts = _json_numbers(values)[0].astype(str).tolist() if times else []
    quoted = encode_basestring
    parts = []
    at = 0
    for text, a, b, _, _ in words:
        parts.append(
            f'{{"text":{quoted(text)},"char_start":{int(a)},"char_end":{int(b)},'
            f'"start":{texts[at]},"end":{texts[at + 1]}}}'
        )
        at += 2
    shown_words = ",".join(parts)
    parts = []
    for symbol, _, _, word, stress in phonemes:
        parts.append(
            f'{{"symbol":{quoted(symbol)},"start":{texts[at]},"end":{texts[at + 1]},'
            f'"word":{_json_int(word)},"stress":{_json_int(stress)}}}'
        )
        at += 2
    shown_phonemes = ",".join(parts)
    parts = []
    for kind, direction, amplitude, _, _, _ in gestures:
        parts.append(
            f'{{"type":{quoted(kind)},"direction":{quoted(direction)},'
            f'"amplitude":{float(amplitude)!r},"start":{texts[at]},"end":{texts[at + 1]},'
            f'"peak":{texts[at + 2]}}}'
        )
        at += 3
    shown_gestures = ",".join(parts)
    return f'"words":[{shown_words}],"phonemes":[{shown_phonemes}],"gestures":[{shown_gestures}]'


def _json_int(value: int | None) -> str:
    return "null" if value is None else str(int(value))


def _timed_lists_dumped(words, phonemes, gestures, start: float) -> str:
    """What :func:`_timed_lists` writes, by ``json.dumps`` of the message's objects."""
    lists = {
        "words": [
            {
                "text": text,
                "char_start": a,
                "char_end": b,
                "start": _r(start + s),
                "end": _r(start + e),
            }
            for text, a, b, s, e in words
        ],
        "phonemes": [
            {"symbol": p, "start": _r(start + s), "end": _r(start + e), "word": w, "stress": st}
            for p, s, e, w, st in phonemes
        ],
        "gestures": [
            {
                "type": kind,
                "direction": direction,
                "amplitude": amplitude,
                "start": _r(start + s),
                "end": _r(start + e),
                "peak": _r(start + peak),
            }
            for kind, direction, amplitude, s, e, peak in gestures
        ],
    }
    return _dumps(lists)[1:-1]


class _ClientError(Exception):
    """A bad message: answered with an ``error`` message, and the connection goes on."""

    def __init__(self, status: int, message: str, **extra: Any) -> None:
        super().__init__(message)
        self.status = status
        self.extra = extra


class _Closing(Exception):
    """The session must end (slow client): close with ``code`` and ``reason``."""

    def __init__(self, code: int, reason: str) -> None:
        super().__init__(reason)
        self.code = code
        self.reason = reason


@dataclass(frozen=True)
class _Sentence:
    text: str  # the JSON message
    start: float  # running-clock time of its first sample, s
    sequence: int


@dataclass
class _Utterance:
    number: int
    chunks: list[tuple[int, str]]
    seeds: list[int]
    settings: Settings
    # Sentences whose lemmas the connection's memory holds (their results came in).
    remembered: int = 0


class _Session:
    def __init__(
        self, websocket, *, config: ServerConfig, pool: WorkerPool, base: Settings
    ) -> None:
        self.ws = websocket
        self.config = config
        self.pool = pool
        self.base = base
        self.peer = websocket.client.host if websocket.client else ""
        self.seed = 0
        self.rng: np.random.Generator | None = None
        self.defaults: dict[str, Any] = {}
        self.pace = config.pace
        self.livelink = (
            LiveLinkSender(config.livelink, subject=config.livelink_subject)
            if config.livelink
            else None
        )
        self.clock = 0.0
        # Content lemmas of the sentences whose results came in (or that were dropped),
        # least recently mentioned first (asa.serve.given).
        self.given: tuple[str, ...] = ()
        self.sequence = 0
        self.next_number = 1
        self.utterances: deque[_Utterance] = deque()
        self.waiting_sentences = 0
        self.work = asyncio.Event()
        self.playlist: asyncio.Queue = asyncio.Queue()
        self.send_lock = asyncio.Lock()
        self.failure: _Closing | None = None
        self.producer: asyncio.Task | None = None
        self.player: asyncio.Task | None = None
        self.main: asyncio.Task | None = None
        self.busy = 0  # sentences produced but not yet played (pace realtime / Live Link)
        self.playing: int | None = None  # the utterance whose frames are being played

    # ---- sending
    async def _send(self, message: dict[str, Any] | str | bytes) -> None:
        if isinstance(message, bytes):
            sending = self.ws.send_bytes(message)
        else:  # a dict, or the JSON text of one
            sending = self.ws.send_text(message if isinstance(message, str) else _dumps(message))
        try:
            if _timeout is None:  # Python 3.10
                await asyncio.wait_for(sending, self.config.send_timeout)
            else:  # a deadline on this task, not a task per message as wait_for makes
                async with _timeout(self.config.send_timeout):
                    await sending
        except TimeoutError:
            raise _Closing(1008, "client too slow: a message took too long to send") from None

    async def send(self, *messages: dict[str, Any] | str | bytes) -> None:
        """Send messages next to each other (a sentence and its audio are never split)."""
        async with self.send_lock:
            for message in messages:
                await self._send(message)

    def _fail(self, closing: _Closing) -> None:
        # Called from the producer or player: the receiving loop ends the session.
        if self.failure is None:
            self.failure = closing
            if self.main is not None:
                self.main.cancel()

    # ---- receiving
    async def run(self) -> None:
        self.main = asyncio.current_task()
        await self.ws.accept()
        self._start_tasks()
        try:
            limits = {
                "max_message_bytes": self.config.max_message,
                "max_text_characters": self.config.max_text,
                "max_waiting_sentences": self.config.max_sentences,
                "idle_timeout_s": self.config.idle_timeout,
            }
            await self.send(
                {"type": "ready", "seed": self.seed, "pace": self.pace, "limits": limits}
            )
            await self._receive_loop()
        except _Closing as closing:
            self.failure = closing
        except asyncio.CancelledError:
            if self.failure is None:
                raise
            # Our own cancel (from _fail) is handled here: the task may go on to close.
            uncancel = getattr(asyncio.current_task(), "uncancel", None)
            if uncancel is not None:
                uncancel()
        finally:
            self._stop_tasks()
            if self.livelink is not None:
                self.livelink.close()
        if self.failure is not None:
            try:
                await asyncio.wait_for(
                    self.ws.close(code=self.failure.code, reason=self.failure.reason), 1.0
                )
            except Exception:
                pass  # the client is gone already

    def _idle(self) -> bool:
        return not self.utterances and self.busy == 0 and self.waiting_sentences == 0

    async def _receive_loop(self) -> None:
        while True:
            try:
                if _timeout is None:  # Python 3.10
                    message = await asyncio.wait_for(self.ws.receive(), self.config.idle_timeout)
                else:  # a deadline on this task, not a task per message as wait_for makes
                    async with _timeout(self.config.idle_timeout):
                        message = await self.ws.receive()
            except TimeoutError:
                if not self._idle():
                    continue
                raise _Closing(1000, "idle: nothing received or to send") from None
            if message["type"] == "websocket.disconnect":
                return
            text = message.get("text")
            data = text if text is not None else message.get("bytes") or b""
            size = len(data.encode("utf-8")) if isinstance(data, str) else len(data)
            if size > self.config.max_message:
                await self.send(
                    {
                        "type": "error",
                        "status": 413,
                        "message": f"message of {size} bytes is larger than the limit of "
                        f"{self.config.max_message} bytes; send shorter pieces",
                    }
                )
                raise _Closing(1009, "message too big")
            try:
                await self._handle(data)
            except _ClientError as error:
                await self.send(
                    {"type": "error", "status": error.status, "message": str(error), **error.extra}
                )

    async def _handle(self, data: str | bytes) -> None:
        if isinstance(data, bytes):
            raise _ClientError(400, "binary messages are not understood; send text or JSON")
        if data.lstrip()[:1] not in ("{", "["):
            request = {"type": "speak", "text": data}
        else:
            try:
                request = json.loads(data)
            except (ValueError, RecursionError) as error:
                raise _ClientError(400, f"malformed JSON message: {error}") from None
            if not isinstance(request, dict):
                raise _ClientError(400, "a message must be a JSON object with a 'type'")
        kind = request.get("type")
        if kind == "cancel":
            if len(request) > 1:
                raise _ClientError(422, "a cancel message has no other fields")
            await self._cancel()
        elif kind == "speak":
            self._check_fields(request, _SPEAK_FIELDS)
            await self._speak(request)
        elif kind == "config":
            self._check_fields(request, _CONFIG_FIELDS)
            await self._configure(request)
        else:
            raise _ClientError(
                422, f"unknown message type {kind!r}; send one of: speak, cancel, config"
            )

    @staticmethod
    def _check_fields(request: dict, allowed: set[str]) -> None:
        unknown = sorted(set(request) - allowed)
        if unknown:
            raise _ClientError(
                422,
                f"unknown field(s) {', '.join(unknown)} in a {request['type']} message; "
                f"allowed: {', '.join(sorted(allowed))}",
            )

    async def _configure(self, request: dict) -> None:
        if self.rng is not None:
            raise _ClientError(409, "config must come before the first speak message")
        try:
            speak_options(request, base=self.base)
        except (AsaError, HugeError) as error:
            raise _ClientError(422, str(error)) from None
        if "seed" in request:
            seed = request["seed"]
            if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**63:
                raise _ClientError(422, f"seed must be an integer from 0 to 2**63-1, got {seed!r}")
            self.seed = seed
        if "pace" in request:
            if request["pace"] not in PACES:
                raise _ClientError(
                    422, f"pace must be one of {', '.join(PACES)}, got {request['pace']!r}"
                )
            self.pace = request["pace"]
        if "livelink" in request:
            self._set_livelink(request["livelink"])
        self.defaults = {k: v for k, v in request.items() if k in SPEAK_FIELDS}
        reply = {"type": "configured", "seed": self.seed, "pace": self.pace}
        if self.livelink is not None:
            reply["livelink"] = str(self.livelink.target)
        await self.send(reply)

    def _set_livelink(self, value: Any) -> None:
        if value is None:
            if self.livelink is not None:
                self.livelink.close()
            self.livelink = None
            return
        try:
            target = parse_target(value)
        except ParameterError as error:
            raise _ClientError(422, str(error)) from None
        # A client may only aim packets at this machine or at itself, never at a third host.
        if not (is_loopback(target.host) or target.host == self.peer):
            raise _ClientError(
                403,
                f"livelink target {value!r} is neither a loopback address nor the client's own "
                f"address ({self.peer}); start the server with --livelink HOST:PORT instead",
            )
        if self.livelink is not None:
            self.livelink.close()
        self.livelink = LiveLinkSender(target, subject=self.config.livelink_subject)

    async def _speak(self, request: dict) -> None:
        text = request.get("text")
        if not isinstance(text, str) or not text.strip():
            raise _ClientError(422, "a speak message needs a non-empty 'text' string")
        if len(text) > self.config.max_text:
            raise _ClientError(
                413,
                f"text of {len(text)} characters is longer than the limit of "
                f"{self.config.max_text}; send it in several messages",
            )
        try:
            settings = speak_options({**self.defaults, **request}, base=self.base)
            if len(text) <= _INLINE_TEXT:
                chunks = sentence_chunks(text)
            else:  # a long text is analysed beside the event loop, which goes on serving
                chunks = await asyncio.to_thread(sentence_chunks, text)
        except (AsaError, HugeError) as error:
            raise _ClientError(422, str(error)) from None
        if self.waiting_sentences + len(chunks) > self.config.max_sentences:
            raise _ClientError(
                429,
                f"{self.waiting_sentences} sentences are already waiting on this connection "
                f"(limit {self.config.max_sentences}); wait for 'done' before sending more",
            )
        if self.rng is None:
            self.rng = np.random.default_rng(self.seed)
        seeds = [int(s) for s in self.rng.integers(0, 2**63 - 1, size=len(chunks))]
        utterance = _Utterance(self.next_number, chunks, seeds, settings)
        self.next_number += 1
        self.utterances.append(utterance)
        self.waiting_sentences += len(chunks)
        self.work.set()
        # Sent by a task that runs right after the producer has queued the first job (the
        # producer was woken first), so synthesis starts without waiting for this send; it
        # still takes the send lock before any sentence of the utterance can.
        task = asyncio.ensure_future(
            self.send({"type": "accepted", "utterance": utterance.number, "sentences": len(chunks)})
        )
        task.add_done_callback(self._sent)

    def _remember(self, utterance: _Utterance, lemmas) -> None:
        # Called as each result comes in, before anything awaits: in sentence order.
        self.given = remembered(self.given, lemmas)
        utterance.remembered += 1

    async def _remember_dropped(self, utterances) -> None:
        """Remember the lemmas of the sentences of ``utterances`` no result brought (they
        were cancelled, or an earlier one failed), so that every accepted text leaves its
        words given and a replay of the same messages gives the same bytes."""
        texts = [text for u in utterances for _, text in u.chunks[u.remembered :]]
        for u in utterances:
            u.remembered = len(u.chunks)
        if not texts:
            return
        if sum(map(len, texts)) <= _INLINE_TEXT:
            self.given = _remembered_texts(self.given, texts)
        else:  # a long text is analysed beside the event loop, which goes on serving
            self.given = await asyncio.to_thread(_remembered_texts, self.given, texts)

    def _sent(self, task: asyncio.Future) -> None:
        if task.cancelled():
            return
        error = task.exception()
        if isinstance(error, _Closing):
            self._fail(error)
        elif error is not None:
            self._fail(_Closing(1011, "the stream stopped"))

    async def _cancel(self) -> None:
        stopped = [u.number for u in self.utterances]
        self._stop_tasks()
        await self._remember_dropped(list(self.utterances))
        playing = set()
        while not self.playlist.empty():
            item = self.playlist.get_nowait()
            playing.add(item[1])
        if self.playing is not None:
            playing.add(self.playing)
            self.playing = None
        stopped = sorted(set(stopped) | playing)
        self.utterances.clear()
        self.waiting_sentences = 0
        self.busy = 0
        self._start_tasks()
        await self.send({"type": "cancelled", "utterances": stopped, "clock": _r(self.clock)})

    # ---- producing and playing
    def _start_tasks(self) -> None:
        self.producer = asyncio.ensure_future(self._guard(self._produce()))
        self.player = asyncio.ensure_future(self._guard(self._play()))

    def _stop_tasks(self) -> None:
        for task in (self.producer, self.player):
            if task is not None:
                task.cancel()

    async def _guard(self, work) -> None:
        try:
            await work
        except _Closing as closing:
            self._fail(closing)
        except Exception as error:  # the client went away mid-send, or a bug of ours
            _LOG.debug("stream task ended: %r", error)
            self._fail(_Closing(1011, "the stream stopped"))

    async def _produce(self) -> None:
        while True:
            await self.work.wait()
            self.work.clear()
            while self.utterances:
                utterance = self.utterances[0]
                try:
                    await self._produce_one(utterance)
                except _ClientError as error:
                    await self._remember_dropped([utterance])
                    await self.send(
                        {
                            "type": "error",
                            "status": error.status,
                            "message": str(error),
                            "utterance": utterance.number,
                            **error.extra,
                        }
                    )
                finally:
                    if self.utterances and self.utterances[0] is utterance:
                        self.utterances.popleft()

    async def _produce_one(self, utterance: _Utterance) -> None:
        chunks, count = utterance.chunks, len(utterance.chunks)
        futures: deque[asyncio.Future] = deque()
        submitted = produced = 0
        try:
            for index in range(count):
                while submitted < count and len(futures) < LOOKAHEAD:
                    _offset, text = chunks[submitted]
                    try:
                        settings = utterance.settings.replace(seed=utterance.seeds[submitted])
                        # The sentences still being synthesized: the worker adds their lemmas.
                        before = tuple(t for _, t in chunks[utterance.remembered : submitted])
                        job = self.pool.submit(
                            sentence_job,
                            text,
                            settings,
                            self.given,
                            before,
                            self._frames(),
                            self._written(utterance, submitted),
                        )
                        futures.append(asyncio.wrap_future(job))
                    except Busy as busy:
                        if futures:
                            break  # the next sentence waits for a free place in the queue
                        raise _ClientError(503, str(busy), retry_after=busy.retry_after) from None
                    except WorkerDied as died:
                        raise _ClientError(503, str(died), retry_after=1) from None
                    submitted += 1
                try:
                    result = await futures.popleft()
                except WorkerDied as died:
                    raise _ClientError(503, str(died), retry_after=1) from None
                except (AsaError, HugeError) as error:
                    raise _ClientError(422, str(error)) from None
                except Exception as error:  # a fault of the worker itself
                    raise _ClientError(
                        503, f"speech worker failed: {error}", retry_after=1
                    ) from None
                self._remember(utterance, result["lemmas"])
                produced += 1
                self.waiting_sentences -= 1
                await self._emit(utterance, index, result, last=index == count - 1)
        finally:
            for future in futures:
                future.cancel()
            self.waiting_sentences = max(0, self.waiting_sentences - (count - produced))

    def _frames(self) -> bool:
        # Whether this connection plays frames (and so needs the channels as arrays).
        return self.pace == "realtime" or self.livelink is not None

    def _fields(self, utterance: _Utterance, index: int) -> dict[str, Any]:
        # The message's first fields, were sentence ``index`` the next one sent.
        offset, text = utterance.chunks[index]
        return {
            "utterance": utterance.number,
            "index": index,
            "sequence": self.sequence + 1,
            "char_start": offset,
            "char_end": offset + len(text),
        }

    def _written(self, utterance: _Utterance, index: int) -> tuple[float, dict] | None:
        """What a worker needs to write sentence ``index``'s message itself, when that is
        known as it is queued: sent as soon as ready, with no sentence before it still
        being spoken (its start is the clock now)."""
        if self.pace != "asap" or index != utterance.remembered:
            return None
        return self.clock, self._fields(utterance, index)

    def _message(self, utterance: _Utterance, index: int, result: dict) -> _Sentence:
        start, fields = self.clock, self._fields(utterance, index)
        written = result.get("message")
        if written is not None and (start, fields) == result["written"]:
            message = written  # the worker wrote it, and nothing has changed since
        else:
            message = sentence_message(result, start=start, **fields)
        self.sequence += 1
        self.clock += result["duration"]
        return _Sentence(message, start, self.sequence)

    async def _emit(self, utterance: _Utterance, index: int, result: dict, *, last: bool) -> None:
        if self.pace == "realtime":
            self.busy += 1
            await self.playlist.put((result, utterance.number, utterance, index, last))
            return
        message = self._message(utterance, index, result)
        await self._send_sentence(message, result)
        if self.livelink is not None:
            self.busy += 1
            await self.playlist.put((result, utterance.number, message, None, last))
        if last:
            await self.send({"type": "done", "utterance": utterance.number, "end": _r(self.clock)})

    async def _send_sentence(self, message: _Sentence, result: dict) -> None:
        messages: list = [message.text]
        if result["pcm"] is not None:
            messages.append(result["pcm"])
        # Shielded: a cancel never splits a sentence from its audio.
        await asyncio.shield(self.send(*messages))

    async def _play(self) -> None:
        loop = asyncio.get_running_loop()
        anchor: float | None = None  # loop time of running-clock time 0
        while True:
            result, number, source, index, last = await self.playlist.get()
            self.playing = number
            try:
                realtime = index is not None
                message = self._message(source, index, result) if realtime else source
                start, fps = _r(message.start), result["fps"]
                now = loop.time()
                if anchor is None or anchor + start < now:
                    anchor = now - start  # late (or the first sentence): the clock moves on
                await _sleep_until(loop, anchor + start)
                if realtime:
                    await self._send_sentence(message, result)
                channels = result["channels"]
                # Live Link gets the rows of the Live Link Face take: head, face and mouth.
                rows = frame_values(channels) if self.livelink is not None else None
                # A frame message carries the head and, when the tracks have them, the face
                # and mouth channels (values rounded as in the sentence message).
                head = np.column_stack([channels[name] for name in _HEAD]).tolist()
                others = [name for name in channels if name not in _HEAD]
                rest = np.column_stack([channels[n] for n in others]).tolist() if others else []
                for frame in range(len(channels["pitch"])):
                    time = start + frame / fps
                    await _sleep_until(loop, anchor + time)
                    if self.livelink is not None and rows is not None:
                        self.livelink.send(rows[frame], time=time, fps=fps)
                    if realtime:
                        update = {
                            "type": "frame",
                            "utterance": number,
                            "sequence": message.sequence,
                            "frame": frame,
                            "time": _r(time),
                            **dict(zip(_HEAD, head[frame], strict=True)),
                        }
                        if others:
                            update["channels"] = dict(zip(others, rest[frame], strict=True))
                        await self.send(update)
                if realtime and last:
                    await self.send({"type": "done", "utterance": number, "end": _r(self.clock)})
            finally:
                self.busy = max(0, self.busy - 1)
                self.playing = None


async def _sleep_until(loop: asyncio.AbstractEventLoop, deadline: float) -> None:
    delay = deadline - loop.time()
    if delay > 0:
        await asyncio.sleep(delay)


async def stream_session(
    websocket, *, config: ServerConfig, pool: WorkerPool, base: Settings | None = None
) -> None:
    """Serve one WebSocket, from its handshake until the client leaves (see the module text).

    ``base`` is the settings every utterance starts from (default: ``config.settings()``).
    """
    base = config.settings() if base is None else base
    await _Session(websocket, config=config, pool=pool, base=base).run()
