"""JSON: the whole script (words, phonemes, gestures and tracks) in one documented file.

Schema (``schema_version`` 1); times in seconds, angles in degrees::

    {
      "format": "asa-script",
      "schema_version": 1,
      "units": {"time": "s", "angle": "deg"},
      "meta": {"model": "default", "seed": "0", ...},
      "speech": {
        "text": "Hello world.", "backend": "espeak", "duration": 1.2,
        "sample_rate": 22050 | null,
        "words": [{"text": "Hello", "char_start": 0, "char_end": 5,
                   "start": 0.05, "end": 0.41}, ...],
        "phonemes": [{"symbol": "h", "start": 0.05, "end": 0.1,
                      "word": 0 | null, "stress": 1 | null}, ...],
        "sentences": [[0.05, 1.1], ...]
      },
      "timeline": {
        "duration": 1.2, "meta": {...},
        "gestures": [{"type": "nod", "direction": "up-down", "amplitude": 4.5,
                      "start": 0.3, "end": 1.1, "peak": 0.65}, ...]
      },
      "tracks": {"fps": 25.0, "n_frames": 31,
                 "channels": {"pitch": [...], "yaw": [...], "roll": [...]}} | null
    }

With the face layer (``--face``) the gestures include the face kinds (``blink``,
``brow-raise``, ``frown``: amplitude a 0-1 weight; ``gaze``: degrees) and the channels the
face channels of :mod:`huge.channels` (``brow_raise``, ``frown``, ``blink``, ``gaze_yaw``,
``gaze_pitch``), every channel written.

Mouth channels (``jaw_open``, ``mouth_close``, ``lips_funnel``, ``lips_pucker``,
``mouth_smile``, ``mouth_stretch``) and the 15 viseme weights (``viseme_sil`` ...
``viseme_ou``), present in a spoken script (:mod:`asa.lipsync`), are weights from 0 to 1;
channels follow the order of :mod:`huge.channels`.

Numbers are rounded (0.1 ms, 1/1000 degree, 1/10000 degree for track samples) so that the
same script always gives the same bytes. The audio is not stored (write a WAV for it). A
reader keeps the stored tracks; ``"tracks": null`` makes it render them.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from json.encoder import encode_basestring, encode_basestring_ascii
from typing import IO, Any

import numpy as np

from asa.errors import FormatError
from asa.formats._common import (
    Numbers,
    check_options,
    choice_chars,
    distinct_codes,
    integer_chars,
    merged_meta,
    number_columns,
    optional_integers,
    ragged_chars,
    same_room,
    script_from_parts,
    table_bytes,
)
from asa.script import Script
from asa.speech.types import Speech, TimedPhoneme, TimedWord
from huge.channels import CHANNEL_INFO
from huge.errors import HugeError
from huge.gestures import CHANNELS, KINDS, Gesture, Timeline, delta_for_peak
from huge.limits import check_duration, check_gestures
from huge.safeio import loads_json
from huge.tracks import Tracks

__all__ = ["FORMAT_NAME", "SCHEMA_VERSION", "read", "write"]

#: The ``format`` field of every file.
FORMAT_NAME = "asa-script"
#: The ``schema_version`` this module writes and reads.
SCHEMA_VERSION = 1


def _r(value: float, decimals: int) -> float:
    # Adding 0.0 turns -0.0 into 0.0, so equal scripts give equal bytes.
    return round(float(value), decimals) + 0.0


# Each list set aside from json.dumps stands in the document as one of these integers: no
# string of the script can be written as a bare number, so only its own member matches.
_MARKS = {
    key: 987_654_321_987_654_321_000 + i
    for i, key in enumerate(("words", "phonemes", "sentences", "gestures"))
}


def _floats(values, decimals: int = 4) -> Numbers:
    """json's text of ``_r(v, decimals)`` for every value (a column of :func:`table_bytes`)."""
    numbers = np.asarray(values, dtype=float).reshape(-1)
    if not np.isfinite(numbers).all():
        raise ValueError("Out of range float values are not JSON compliant")
    return Numbers(numbers, decimals, trim=True)


def _texts(values: Sequence[str]) -> np.ndarray:
    """json's text (``ensure_ascii=False``) of every string, as padded rows."""
    distinct, index = distinct_codes(values)
    # json.dumps(ensure_ascii=False) writes a string as encode_basestring does (in C).
    return choice_chars([encode_basestring(v).encode("utf-8") for v in distinct], index)


def _integers(values: Sequence[int | None]) -> np.ndarray:
    """json's text of every integer, ``null`` for None, as padded rows."""
    # One C conversion of the whole list (optional_integers): several times faster than a
    # dict of the distinct values (a phoneme's stress) and a code looked up per row.
    numbers, missing = optional_integers(values)
    chars = integer_chars(numbers)
    if not missing.any():
        return chars
    width = max(chars.shape[1], 4)
    out = np.zeros((len(values), width), dtype=np.uint8)
    out[:, width - chars.shape[1] :] = chars
    out[missing] = 0
    out[missing, width - 4 :] = np.frombuffer(b"null", dtype=np.uint8)
    return out


def _key(name: str) -> str:
    """``json.dumps(name)`` of a string (its C escaping, without an encoder made per call)."""
    return encode_basestring_ascii(name)


_Text = list  # pieces of text (bytes or read-only views), written one after the other


def _object_list(members: list[tuple[str, Any]], n: int, *, indent: int, extra=None) -> _Text:
    """A list of ``n`` flat objects as json.dumps(indent=2) writes it at depth ``indent``.

    ``members`` are (key, field of :func:`table_bytes`) in order; ``extra`` is a field of
    members some objects add at their end (padded rows, empty for the others).
    """
    if not n:
        return [b"[]"]
    inner, member = " " * (indent + 2), " " * (indent + 4)
    fields: list[Any] = [f"{inner}{{\n".encode("ascii")]
    for i, (key, field) in enumerate(members):
        separator = "" if i == 0 else ",\n"
        fields += [f"{separator}{member}{_key(key)}: ".encode(), field]
    if extra is not None:
        fields.append(extra)
    fields.append(f"\n{inner}}},\n".encode("ascii"))
    body = memoryview(table_bytes(fields, n)).toreadonly()
    return [b"[\n", body[:-2], f"\n{' ' * indent}]".encode("ascii")]


def _words(speech: Speech, times: dict[str, np.ndarray]) -> _Text:
    words = speech.words
    if not words:
        return [b"[]"]
    # One comprehension per field: several times faster than zip(*map(attrgetter(...))).
    text = [w.text for w in words]
    char_start = [w.char_start for w in words]
    char_end = [w.char_end for w in words]
    return _object_list(
        [
            ("text", _texts(text)),
            ("char_start", _integers(char_start)),
            ("char_end", _integers(char_end)),
            ("start", times["word start"]),
            ("end", times["word end"]),
        ],
        len(words),
        indent=4,
    )


def _phonemes(speech: Speech, times: dict[str, np.ndarray]) -> _Text:
    phonemes = speech.phonemes
    if not phonemes:
        return [b"[]"]
    symbol = [p.symbol for p in phonemes]
    word = [p.word for p in phonemes]
    stress = [p.stress for p in phonemes]
    return _object_list(
        [
            ("symbol", _texts(symbol)),
            ("start", times["phoneme start"]),
            ("end", times["phoneme end"]),
            ("word", _integers(word)),
            ("stress", _integers(stress)),
        ],
        len(phonemes),
        indent=4,
    )


def _sentences(speech: Speech, times: dict[str, np.ndarray]) -> _Text:
    sentences = speech.sentences
    if not sentences:
        return [b"[]"]
    fields = [
        b"      [\n        ",
        times["sentence start"],
        b",\n        ",
        times["sentence end"],
        b"\n      ],\n",
    ]
    body = memoryview(table_bytes(fields, len(sentences))).toreadonly()
    return [b"[\n", body[:-2], b"\n    ]"]


def _gestures(timeline: Timeline, times: dict[str, np.ndarray]) -> _Text:
    gestures = timeline.gestures
    # Only multi-cycle gestures carry cycles and decay, so other scripts keep their bytes.
    extra = [
        f',\n        "cycles": {json.dumps(g.cycles)},'
        f'\n        "decay": {json.dumps(_r(g.decay, 4))}'
        if _multi(g)
        else ""
        for g in gestures
    ]
    return _object_list(
        [
            ("type", _texts([g.kind for g in gestures])),
            ("direction", _texts([g.direction for g in gestures])),
            ("amplitude", _floats([g.amplitude for g in gestures], 3)),
            ("start", times["gesture start"]),
            ("end", times["gesture end"]),
            ("peak", times["gesture peak"]),
        ],
        len(gestures),
        indent=4,
        extra=ragged_chars([e.encode("utf-8") for e in extra]) if any(extra) else None,
    )


def _times(speech: Speech, timeline: Timeline) -> dict[str, np.ndarray]:
    """json's text of every time of the lists (seconds, 4 decimals) as padded rows, by name.

    Made together (:func:`number_columns`): one formatting pass for the times of the words,
    phonemes, sentences and gestures instead of one per list and member.
    """
    words, phonemes, gestures = speech.words, speech.phonemes, timeline.gestures
    columns = {
        "word start": [w.start for w in words],
        "word end": [w.end for w in words],
        "phoneme start": [p.start for p in phonemes],
        "phoneme end": [p.end for p in phonemes],
        "sentence start": [a for a, _ in speech.sentences],
        "sentence end": [b for _, b in speech.sentences],
        "gesture start": [g.start for g in gestures],
        "gesture end": [g.end for g in gestures],
        "gesture peak": [g.peak for g in gestures],
    }
    arrays = [np.asarray(values, dtype=float).reshape(-1) for values in columns.values()]
    if not all(np.isfinite(a).all() for a in arrays):
        raise ValueError("Out of range float values are not JSON compliant")
    return dict(zip(columns, number_columns(arrays, 4, trim=True), strict=True))


def _channel_names(tracks: Tracks) -> list[str]:
    # Head channels, then the registered ones (face, mouth, viseme weights) in the order of
    # huge.channels, then any other channel by name.
    names = [c for c in CHANNELS if c in tracks.channels]
    names += [c for c in CHANNEL_INFO if c in tracks.channels and c not in names]
    names += sorted(c for c in tracks.channels if c not in names)
    return names


def _channels(tracks: Tracks, names: list[str]) -> list[bytes | memoryview]:
    """The pieces of the "channels" members: one line per channel, its samples in a list."""
    n = tracks.n_frames
    if not n:
        lines = [f"      {_key(name)}: []".encode() for name in names]
        return [b",\n".join(lines)]
    # The samples of channels whose numbers take the same room (a sign or not, digits of
    # the whole part) go in one table, each followed by ", " and the last of a channel by
    # a line end instead, so the channels' texts are found between line ends.
    arrays = [np.asarray(tracks.channels[name], dtype=float) for name in names]
    texts: dict[str, memoryview] = {}
    for indices in same_room(arrays, 4).values():
        members = [names[i] for i in indices]
        separators = np.empty((n * len(members), 2), dtype=np.uint8)
        # As two-byte words: a fill of short rows byte by byte is several times slower.
        words = separators.view("<u2")[:, 0]
        words[:] = int.from_bytes(b", ", "little")
        words[n - 1 :: n] = int.from_bytes(b"\n\0", "little")
        samples = _floats(np.concatenate([tracks.channels[c] for c in members]))
        table = table_bytes([samples, separators], n * len(members))
        # Read-only: the table is ours alone, so a stream may keep its slices uncopied.
        view, begin = memoryview(table).toreadonly(), 0
        for name in members:
            end = table.find(b"\n", begin)
            texts[name] = view[begin:end]
            begin = end + 1
    pieces: list[bytes | memoryview] = []
    for i, name in enumerate(names):
        opening = ",\n" if i else ""
        pieces += [f"{opening}      {_key(name)}: [".encode(), texts[name], b"]"]
    return pieces


def write(script: Script, stream: IO[bytes], **options: Any) -> None:
    """Write ``script`` as JSON (no options)."""
    check_options("json", options, {})
    speech = script.speech
    tracks = script.tracks
    document = {
        "format": FORMAT_NAME,
        "schema_version": SCHEMA_VERSION,
        "units": {"time": "s", "angle": "deg"},
        "meta": merged_meta(script),
        "speech": {
            "text": speech.text,
            "backend": speech.backend,
            "duration": _r(speech.duration, 4),
            "sample_rate": speech.sample_rate,
            "words": _MARKS["words"],
            "phonemes": _MARKS["phonemes"],
            "sentences": _MARKS["sentences"],
        },
        "timeline": {
            "duration": _r(script.timeline.duration, 4),
            "meta": {str(k): str(v) for k, v in sorted(script.timeline.meta.items())},
            "gestures": _MARKS["gestures"],
        },
    }
    # json's indenting encoder is pure Python: the long lists are set aside and written in
    # numpy (_object_list), then put in their places; "tracks" is the last member and
    # follows by hand with one channel per line.
    head = json.dumps(document, indent=2, ensure_ascii=False, allow_nan=False).encode("utf-8")
    times = _times(speech, script.timeline)
    lists = {
        "words": _words(speech, times),
        "phonemes": _phonemes(speech, times),
        "sentences": _sentences(speech, times),
        "gestures": _gestures(script.timeline, times),
    }
    # The head is cut at its marks (in document order) and the lists go between the cuts,
    # so the long texts are never copied into a document that grows.
    pieces: list[bytes | memoryview] = []
    begin = 0
    for key, text in lists.items():
        mark = f"{_key(key)}: {_MARKS[key]}".encode()
        at = head.index(mark, begin)
        pieces += [head[begin : at + len(mark) - len(str(_MARKS[key]))], *text]
        begin = at + len(mark)
    tail = head[begin:]
    pieces.append(tail[: tail.rindex(b"}")].rstrip())
    names = _channel_names(tracks)
    for piece in pieces:
        stream.write(piece)
    stream.write(
        (
            ',\n  "tracks": {\n'
            f'    "fps": {json.dumps(float(tracks.fps))},\n'
            f'    "n_frames": {json.dumps(tracks.n_frames)},\n'
            '    "channels": {\n'
        ).encode("ascii")
    )
    for piece in _channels(tracks, names):
        stream.write(piece)
    stream.write(b"\n    }\n  }\n}\n")


# ----------------------------------------------------------------------------- reading


class _Reader:
    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, path: str, message: str) -> FormatError:
        return FormatError(f"{self.source}: {path}: {message}")

    def field(self, obj: Mapping[str, Any], key: str, path: str, kinds: tuple, *, null=False):
        if key not in obj:
            raise self.fail(f"{path}.{key}" if path else key, "missing")
        value = obj[key]
        if value is None and null:
            return None
        # bool is an int in Python; a JSON true is never a number here.
        if isinstance(value, bool) and bool not in kinds:
            raise self.fail(
                f"{path}.{key}" if path else key, f"expected {_names(kinds)}, got {value!r}"
            )
        if not isinstance(value, kinds):
            raise self.fail(
                f"{path}.{key}" if path else key,
                f"expected {_names(kinds)}, got {type(value).__name__} {value!r:.40}",
            )
        if isinstance(value, float) and not math.isfinite(value):
            raise self.fail(f"{path}.{key}", "must be finite")
        return value

    def number(self, obj, key, path, *, null=False) -> float | None:
        value = self.field(obj, key, path, (int, float), null=null)
        return None if value is None else float(value)

    def mapping(self, obj, key, path) -> Mapping[str, Any]:
        return self.field(obj, key, path, (dict,))

    def items(self, obj, key, path) -> list:
        return self.field(obj, key, path, (list,))


def _names(kinds: tuple) -> str:
    words = {int: "integer", float: "number", str: "string", list: "array", dict: "object"}
    return " or ".join(words.get(k, k.__name__) for k in kinds)


def _strings(r: _Reader, obj: Mapping[str, Any], path: str) -> dict[str, str]:
    out = {}
    for key, value in obj.items():
        if not isinstance(value, str):
            raise r.fail(f"{path}.{key}", f"expected string, got {value!r:.40}")
        out[str(key)] = value
    return out


def _speech(r: _Reader, obj: Mapping[str, Any]) -> Speech:
    words = []
    for i, item in enumerate(r.items(obj, "words", "speech")):
        path = f"speech.words[{i}]"
        if not isinstance(item, dict):
            raise r.fail(path, "expected object")
        start, end = r.number(item, "start", path), r.number(item, "end", path)
        if not 0 <= start <= end:
            raise r.fail(path, f"need 0 <= start <= end, got {start} and {end}")
        words.append(
            TimedWord(
                text=r.field(item, "text", path, (str,)),
                char_start=r.field(item, "char_start", path, (int,)),
                char_end=r.field(item, "char_end", path, (int,)),
                start=start,
                end=end,
            )
        )
    phonemes = []
    for i, item in enumerate(r.items(obj, "phonemes", "speech")):
        path = f"speech.phonemes[{i}]"
        if not isinstance(item, dict):
            raise r.fail(path, "expected object")
        word = r.field(item, "word", path, (int,), null=True)
        if word is not None and not 0 <= word < len(words):
            raise r.fail(f"{path}.word", f"index {word} is not one of the {len(words)} words")
        phonemes.append(
            TimedPhoneme(
                symbol=r.field(item, "symbol", path, (str,)),
                start=r.number(item, "start", path),
                end=r.number(item, "end", path),
                word=word,
                stress=r.field(item, "stress", path, (int,), null=True),
            )
        )
    sentences = []
    for i, item in enumerate(r.items(obj, "sentences", "speech")):
        ok = isinstance(item, list) and len(item) == 2
        ok = ok and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in item)
        if not ok:
            raise r.fail(f"speech.sentences[{i}]", "expected [start, end] in seconds")
        sentences.append((float(item[0]), float(item[1])))
    duration = r.number(obj, "duration", "speech")
    try:
        check_duration(duration, what="the speech")
    except HugeError as error:
        raise r.fail("speech.duration", str(error)) from None
    return Speech(
        text=r.field(obj, "text", "speech", (str,)),
        words=tuple(words),
        phonemes=tuple(phonemes),
        sentences=tuple(sentences),
        duration=duration,
        sample_rate=r.field(obj, "sample_rate", "speech", (int,), null=True),
        backend=r.field(obj, "backend", "speech", (str,)),
    )


def _multi(gesture: Gesture) -> bool:
    return gesture.cycles != 1 or gesture.decay != 0.0


def _timeline(r: _Reader, obj: Mapping[str, Any]) -> Timeline:
    gestures = []
    items = r.items(obj, "gestures", "timeline")
    try:
        check_gestures(len(items), what="timeline.gestures")
    except HugeError as error:
        raise r.fail("timeline.gestures", str(error)) from None
    for i, item in enumerate(items):
        path = f"timeline.gestures[{i}]"
        if not isinstance(item, dict):
            raise r.fail(path, "expected object")
        kind = r.field(item, "type", path, (str,))
        start, end = r.number(item, "start", path), r.number(item, "end", path)
        peak = r.number(item, "peak", path)
        returns = kind in KINDS and KINDS[kind].returns
        cycles = r.field(item, "cycles", path, (int,)) if "cycles" in item else 1
        decay = r.number(item, "decay", path) if "decay" in item else 0.0
        try:
            gestures.append(
                Gesture(
                    kind=kind,
                    direction=r.field(item, "direction", path, (str,)),
                    start=start,
                    duration=end - start,
                    amplitude=r.number(item, "amplitude", path),
                    delta=delta_for_peak(start=start, end=end, peak=peak, cycles=cycles)
                    if returns
                    else 0.0,
                    cycles=cycles,
                    decay=decay,
                )
            )
        except HugeError as error:
            raise r.fail(path, str(error)) from None
    meta = _strings(r, r.mapping(obj, "meta", "timeline"), "timeline.meta")
    try:
        return Timeline(
            gestures=tuple(gestures), duration=r.number(obj, "duration", "timeline"), meta=meta
        )
    except HugeError as error:
        raise r.fail("timeline", str(error)) from None


def _tracks(r: _Reader, obj: Mapping[str, Any]) -> Tracks:
    fps = r.number(obj, "fps", "tracks")
    channels = {}
    for name, values in r.mapping(obj, "channels", "tracks").items():
        path = f"tracks.channels.{name}"
        if not isinstance(values, list):
            raise r.fail(path, "expected an array of degrees")
        for i, v in enumerate(values):
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise r.fail(f"{path}[{i}]", f"expected a number of degrees, got {v!r:.40}")
        channels[str(name)] = values
    n_frames = r.field(obj, "n_frames", "tracks", (int,))
    lengths = {len(v) for v in channels.values()}
    if lengths and lengths != {n_frames}:
        raise r.fail("tracks.n_frames", f"says {n_frames} but the channels hold {sorted(lengths)}")
    try:
        return Tracks(fps=fps, channels=channels)
    except HugeError as error:
        raise r.fail("tracks", str(error)) from None


def read(data: bytes, *, source: str, fps: float = 25.0) -> Script:
    """Read a JSON script; a null ``tracks`` is rendered at ``fps`` frames per second."""
    r = _Reader(source)
    try:
        document = loads_json(data.decode("utf-8"))
    except UnicodeDecodeError as error:
        raise FormatError(
            f"{source}: not UTF-8 text (byte {error.start}); save it as UTF-8"
        ) from None
    except json.JSONDecodeError as error:
        raise FormatError(
            f"{source}:{error.lineno}:{error.colno}: not valid JSON: {error.msg}"
        ) from None
    if not isinstance(document, dict) or document.get("format") != FORMAT_NAME:
        raise FormatError(f'{source}: not an asa JSON script (its "format" is not {FORMAT_NAME!r})')
    version = document.get("schema_version")
    if version != SCHEMA_VERSION:
        raise FormatError(
            f"{source}: schema_version {version!r} is not supported "
            f"(this asa reads version {SCHEMA_VERSION})"
        )
    meta = _strings(r, r.mapping(document, "meta", ""), "meta")
    speech = _speech(r, r.mapping(document, "speech", ""))
    timeline = _timeline(r, r.mapping(document, "timeline", ""))
    if "tracks" not in document:
        raise r.fail("tracks", "missing (give null to have the tracks rendered)")
    if document["tracks"] is None:
        return script_from_parts(speech, timeline, fps=fps, meta=meta)
    tracks = _tracks(r, r.mapping(document, "tracks", ""))
    return Script(speech=speech, timeline=timeline, tracks=tracks, meta=meta)
