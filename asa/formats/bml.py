"""BML (Behavior Markup Language) in three dialects: BML 1.0, SmartBody/NVBG and Greta.

What we write (dialect ``bml``, checked against AsapRealizer's parser, saiba OpenBMLParser)::

    <bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" xmlns:asa="urn:x-asa:bml:1"
         id="bml1" characterId="Agent">
      <speech id="s1">
        <text><sync id="w0" asa:time="0.1000" asa:end="0.4200" asa:length="5"/>Hello
          <sync id="w1" .../>world<sync id="w2" asa:time="0.8500"/>.</text>
        <description priority="0" type="urn:x-asa:bml:1">
          <asa:timeline duration="3.0000"><asa:meta name="model" value="default"/></asa:timeline>
        </description>
      </speech>
      <head id="h1" lexeme="NOD" start="s1:w0+0.2000" stroke="s1:w1+0.3300"
            end="s1:w2+0.2500" amount="0.23" repetition="1" asa:type="nod" .../>
    </bml>

OpenBMLParser (``BehaviourBlock.decodeAttributes``) refuses any attribute on ``<bml>`` beyond
``id``, ``characterId`` and ``composition``, and ``BehaviourBlock.decodeContent`` refuses any
child of ``<bml>`` that is not a behaviour, a ``<required>`` or a ``<constraint>``; so the
timeline's duration and notes travel in a ``<description>`` of the speech, which BML 1.0
defines for extensions and which the parser skips when it does not know the ``type``
(``Description.decodeContent``). Foreign attributes on ``<sync>`` and ``<head>`` are only
warnings there: they carry the exact times (``asa:time``...) and gesture (``asa:type``,
``asa:direction``, ``asa:amplitude`` in degrees, ``asa:start``/``asa:peak``/``asa:end`` in
seconds) that our reader uses, so a BML file converts back without loss.

Every reference carries the offset that puts start, stroke and end at their exact times:
``s1:wK+seconds`` from the last sync point at or before the time (``-seconds`` only before
the first word), so a realizer that ignores our attributes still times each gesture exactly.
A ``<sync>`` stands before every word and one after the last. Lexemes: a gesture mostly in
pitch is ``NOD``, mostly in yaw ``SHAKE``, mostly in roll ``TILT``; ``amount`` is the
amplitude over 20 degrees (at most 1); ``repetition="1"``. BML core has no head lexeme that
turns and holds without a gaze target, so a swing is written as the nod or shake of its
direction. Gestures of zero amplitude (``--expressivity 0``) are not written.

The ``smartbody`` dialect writes what SmartBody and NVBG read: ``<bml>`` without namespace;
``<speech>`` first (SmartBody's ``BML::Processor::parseBehaviorGroup`` only accepts a speech
as the first behaviour), ``type="application/ssml+xml"`` with ``<mark name="T0"/>`` marks and
``ref`` naming the WAV when one is written; ``<head type="NOD|SHAKE|TOSS" amount repeats>``
with SmartBody's own scale and signs (:data:`SMARTBODY_FULL`, :data:`SMARTBODY_SIGN`); our
notes follow the behaviours as ``<asa:meta>`` (SmartBody only warns about unknown tags).

The ``greta`` dialect writes what Greta's ``Speech.readFromXML`` reads: time markers
``<tm id="tm0"/>`` directly inside ``<speech>`` (any other child element would be spoken as
text; ``<description>`` is skipped), and head lexemes of Greta's head lexicon
(``NOD``, ``SHAKE``, ``TILT``; ``Up``, ``Down``, ``Leftward``, ``Rightward``, ``Up_Left``...
for swings). Without words, times are plain seconds from the start of the block.

Face (``--face``; none is written without it, so head-only files keep their bytes): after
the head behaviours, a brow raise is ``<faceLexeme lexeme="RAISE_BROWS" start attackPeak end
amount>`` (``amount`` the 0-1 weight), a frown ``LOWER_BROWS`` (BML 1.0's core lexemes have
no ``FROWN``; AU4 is the brows lowered), a blink ``CLOSE_EYES`` over the blink's span, and a
gaze aversion ``<gaze target="camera" influence="EYES" offsetAngle offsetDirection start
ready relax end>`` (BML 1.0's ``gaze`` holds for its span and then returns; ``ready`` and
``relax`` bound the hold, the target names the listener and must exist in the realizer's
scene). SmartBody gets ``<face type="facs" au="1">`` and ``au="2"`` for a raise, ``au="4"``
for a frown and ``au="45"`` for a blink, with ``amount``, ``start`` and ``end``, and
``<gaze target="camera" direction="LEFT" angle joint-range="EYES">``. Greta gets the BML
1.0 elements with the lexemes of its face library, which its parser looks up as
``faceexp=LEXEME``: ``raise_brows`` (AU1 + AU2), ``lower_brows`` (AU4) and ``AU45`` (the
blink). Every face element carries the ``asa:`` attributes, so it reads back exactly.

Mouth (tracks with the channels of :mod:`asa.lipsync`; head-only tracks write none of it):
BML 1.0 has no viseme behaviour (a realizer lip-syncs its ``<speech>`` itself), and Greta
computes its lips from the phonemes of its own speech, so in the ``bml`` and ``greta``
dialects the viseme timeline travels in our description, as ``<asa:viseme value="PP"
start="0.4200" end="0.4600"/>`` (the 15 MPEG-4 / Oculus visemes) inside ``<asa:timeline>``,
which realizers skip. The ``smartbody`` dialect writes SmartBody's lip-sync input,
``<lips viseme="PBM" articulation="1.0" start ready relax end/>`` per cue (seconds from the
start of the block; ready and relax a quarter of the cue in from its ends), in the facial
pose set of SmartBody's lip sync (Xu, Feng, Marsella & Shapiro 2013, "A practical and
configurable lip sync method for games": open, wide, W, ShCh, PBM, FV, tBack, tRoof, tTeeth;
:data:`SMARTBODY_VISEMES`); silence is no cue.
"""

from __future__ import annotations

import bisect
import dataclasses
import functools
import re
from collections.abc import Callable, Sequence
from typing import IO, Any

import numpy as np

from asa.errors import FormatError
from asa.formats._common import (
    Numbers,
    check_options,
    choice_chars,
    distinct_codes,
    integer_chars,
    locate,
    merged_meta,
    num,
    number_chars,
    number_columns,
    optional_integers,
    ragged_chars,
    rounded,
    script_from_parts,
    spans_fit,
    speech_from_words,
    table_bytes,
)
from asa.script import Script
from asa.speech.types import TimedPhoneme
from huge import xmltext
from huge.errors import HugeError
from huge.face_trajectory import saccade_duration
from huge.gestures import CHANNELS, FACE_KINDS, KINDS, Gesture, Timeline, delta_for_peak

__all__ = [
    "ASA_NS",
    "BML_NS",
    "DIALECTS",
    "FULL_AMOUNT",
    "GAZE_TARGET",
    "SMARTBODY_FULL",
    "SMARTBODY_SIGN",
    "SMARTBODY_VISEMES",
    "read",
    "write",
]

#: The BML 1.0 namespace.
BML_NS = "http://www.bml-initiative.org/bml/bml-1.0"
#: Our extension namespace for the exact gesture and timing (also the description type).
ASA_NS = "urn:x-asa:bml:1"
#: Supported dialects.
DIALECTS = ("bml", "smartbody", "greta")
#: Amplitude in degrees written as ``amount="1"`` (BML 1.0 and Greta).
FULL_AMOUNT = 20.0
#: Degrees SmartBody turns for ``amount="1"``, per channel: ``NodRequest::NodRequest`` in
#: SmartBody's bml/bml.cpp scales amount by DFL_NOD_REF_DEG 30 (NOD), DFL_SHAKE_REF_DEG 45
#: (SHAKE) and DFL_TOSS_REF_DEG 30 (TOSS), after clipping amount to [-1, 1].
SMARTBODY_FULL = {"pitch": 30.0, "yaw": 45.0, "roll": 30.0}
#: Sign of ``amount`` that moves first towards our positive direction, per channel.
#: ``MeCtSimpleNod::controller_evaluate`` (SmartBody controllers/me_ct_simple_nod.cpp) plays
#: angle = -magnitude * sin(2 pi repeats t / D) as a rotation about the head joint's local
#: X (NOD), Y (SHAKE) or Z (TOSS) axis (``localGlobalAxis(0|1|2)``). SmartBody skeletons are
#: Y up and face +Z, so +X is the character's left; a right-handed rotation by a negative
#: angle about +X raises the nose, about +Y turns the nose to -X (the character's right) and
#: about +Z tips the top of the head to +X (left). So a positive amount nods up first
#: (our pitch +), shakes to the right first (our yaw -) and tosses to the left (our roll +).
#: This takes gwiz's quat_t(angle, axis) as the usual right-handed axis-angle rotation and
#: the head joint's local axes as the skeleton's (true of SmartBody's shipped characters).
SMARTBODY_SIGN = {"pitch": 1.0, "yaw": -1.0, "roll": 1.0}
#: ``repeats`` of one out-and-back movement: SmartBody's curve -sin(2 pi repeats x) makes
#: one lobe at repeats 0.5 (as NVBG writes a single nod); a full cycle would be two lobes.
SMARTBODY_REPEATS_PER_LOBE = 0.5

#: Our viseme (MPEG-4 / Oculus name) -> SmartBody's lip-sync facial pose; None for silence.
SMARTBODY_VISEMES: dict[str, str | None] = {
    "sil": None, "PP": "PBM", "FF": "FV", "TH": "tTeeth", "DD": "tRoof", "kk": "tBack",
    "CH": "ShCh", "SS": "wide", "nn": "tRoof", "RR": "W", "aa": "open", "E": "open",
    "ih": "wide", "oh": "W", "ou": "W",
}  # fmt: skip

_LEXEMES = {
    "bml": {"pitch": "NOD", "yaw": "SHAKE", "roll": "TILT"},
    "smartbody": {"pitch": "NOD", "yaw": "SHAKE", "roll": "TOSS"},
    "greta": {"pitch": "NOD", "yaw": "SHAKE", "roll": "TILT"},
}
# Greta's head lexicon (bin/BehaviorRealizer/BehaviorLexicon/HeadGestures.xml) names head
# turns by direction; a swing is written as the one of its direction.
_GRETA_SWINGS = {
    "up": "Up",
    "down": "Down",
    "left": "Leftward",
    "right": "Rightward",
    "up-left": "Up_Left",
    "up-right": "Up_Right",
    "down-left": "Down_Left",
    "down-right": "Down_Right",
}
# Face lexemes of BML 1.0's core faceLexeme list (it has no FROWN: a frown, FACS AU4, is
# LOWER_BROWS; a blink is CLOSE_EYES for the blink's span).
_FACE_LEXEMES = {"brow-raise": "RAISE_BROWS", "frown": "LOWER_BROWS", "blink": "CLOSE_EYES"}
# Greta reads <faceLexeme lexeme="X"> as the face library entry "faceexp=X" (its BML parser;
# bin/BehaviorRealizer/BehaviorLexicon/facelibrary.xml): raise_brows is AU1 + AU2,
# lower_brows AU4, and AU45 the blink.
_GRETA_FACE_LEXEMES = {"brow-raise": "raise_brows", "frown": "lower_brows", "blink": "AU45"}
# SmartBody's <face type="facs">: AU1 + AU2 inner and outer brow raiser, AU4 brow lowerer,
# AU45 blink.
_SMARTBODY_AUS = {"brow-raise": ("1", "2"), "frown": ("4",), "blink": ("45",)}
#: The gaze target our gaze aversions leave and return to (the listener, at the camera).
GAZE_TARGET = "camera"
# BML 1.0 offsetDirection (and SmartBody's direction) of each gaze direction.
_GAZE_DIRECTIONS = {
    "up": "UP",
    "down": "DOWN",
    "left": "LEFT",
    "right": "RIGHT",
    "up-left": "UPLEFT",
    "up-right": "UPRIGHT",
    "down-left": "DOWNLEFT",
    "down-right": "DOWNRIGHT",
}
# What a foreign head behaviour without asa: attributes is read as.
_FALLBACK = {"NOD": ("nod", "up-down"), "SHAKE": ("nod", "left-right")}
# Per dialect: the sync element, its key attribute and the prefix of its ids.
_SYNC = {
    "bml": ("sync", "id", "w"),
    "smartbody": ("mark", "name", "T"),
    "greta": ("tm", "id", "tm"),
}


def _a(name: str) -> str:
    return f"{{{ASA_NS}}}{name}"


def _dominant(gesture: Gesture) -> str:
    return _dominant_of(tuple(gesture.weights.items()))


@functools.lru_cache(maxsize=256)
def _dominant_of(weights: tuple[tuple[str, float], ...]) -> str:
    # By the weights themselves (a few directions' worth), each looked at once.
    # Ties (diagonals) go to the first channel, pitch: a diagonal nod reads as a nod.
    unit = dict(weights)
    return max(CHANNELS, key=lambda c: (abs(unit.get(c, 0.0)), -CHANNELS.index(c)))


def _lexeme(gesture: Gesture, dialect: str) -> str:
    if dialect == "greta" and not KINDS[gesture.kind].returns:
        return _GRETA_SWINGS.get(gesture.direction, _LEXEMES["greta"][_dominant(gesture)])
    return _LEXEMES[dialect][_dominant(gesture)]


def _amount(gesture: Gesture, dialect: str) -> float:
    """The ``amount`` of a head behaviour (written with 2 decimals)."""
    if dialect != "smartbody":
        return min(1.0, gesture.amplitude / FULL_AMOUNT)
    channel = _dominant(gesture)
    signed = SMARTBODY_SIGN[channel] * gesture.weights[channel] * gesture.amplitude
    return max(-1.0, min(1.0, signed / SMARTBODY_FULL[channel]))


def _syncs(script: Script) -> tuple[str, list[tuple[int, int]] | None]:
    speech = script.speech
    words = speech.words
    spans = [(w.text, w.char_start, w.char_end) for w in words]
    if spans_fit(speech.text, spans):
        return speech.text, [(w.char_start, w.char_end) for w in words]
    located = locate(speech.text, [w.text for w in words])
    if located is not None:
        return speech.text, located
    text = " ".join(w.text for w in words)
    return text, locate(text, [w.text for w in words])


def _reference(ids: list[str], times: list[float], t: float) -> str:
    """``s1:ID+offset`` from the last sync at or before ``t`` (a binary search: linear overall).

    ``times`` are the sync times as written (rounded to 0.1 ms) and ``t`` is rounded the same
    way, so a file read back and written again gives the same references. The writer makes
    them all at once (:func:`_references`); this one time at a time is their definition.
    """
    t = float(num(t, 4))
    i = max(0, bisect.bisect_right(times, t) - 1)
    offset = num(t - times[i], 4)
    if offset == num(0.0, 4):
        return f"s1:{ids[i]}"
    return f"s1:{ids[i]}{offset if offset.startswith('-') else '+' + offset}"


def write(script: Script, stream: IO[bytes], **options: Any) -> None:
    """Write ``script`` as BML.

    Parameters
    ----------
    script : Script
        Its words give the sync points, its timeline the head behaviours.
    stream : binary file object
        Where the UTF-8 bytes go.
    **options
        ``dialect``: ``"bml"`` (BML 1.0, default), ``"smartbody"`` or ``"greta"``;
        ``character``: the ``characterId`` (default ``"Agent"``, BML dialect only);
        ``ref``: the audio file the speech refers to (SmartBody and Greta; default none).
    """
    opts = check_options("bml", options, {"dialect": "bml", "character": "Agent", "ref": None})
    dialect = opts["dialect"]
    if dialect not in DIALECTS:
        raise FormatError(f"unknown BML dialect {dialect!r}; known: {', '.join(DIALECTS)}")
    ref = None if opts["ref"] is None else str(opts["ref"])
    try:
        root = _tree(script, dialect, str(opts["character"]), ref)
    except ValueError as error:
        # Strings XML cannot carry (control characters), refused as lxml refuses them
        # (huge.xmltext hands every string it does not clear to lxml).
        raise FormatError(f"cannot write BML: {error}; remove control characters") from None
    pieces: list[bytes | memoryview] = [b"<?xml version='1.0' encoding='UTF-8'?>\n"]
    root.dump(pieces, level=0, formatted=True)
    pieces.append(b"\n")
    # The runs' tables (read-only views) go out as they are, the short texts between them
    # joined: the document is not copied whole.
    between: list[bytes] = []
    for piece in pieces:
        if isinstance(piece, memoryview):
            if between:
                stream.write(b"".join(between))
                between = []
            stream.write(piece)
        else:
            between.append(piece)
    if between:
        stream.write(b"".join(between))


def _description(script: Script, cues: list, times: dict[str, np.ndarray]) -> _Node:
    # One child only: OpenBMLParser skips an unknown description's first element section.
    description = _Node("description", [("priority", "0"), ("type", ASA_NS)])
    timeline = description.add("asa:timeline", [("duration", num(script.timeline.duration, 4))])
    for name, value in merged_meta(script).items():
        timeline.add("asa:meta", [("name", name), ("value", value)])
    timeline.run([*_viseme_notes(cues, times), *_phoneme_notes(script, cues, times)])
    return description


def _mouth_cues(script: Script):
    """The viseme cues (a :class:`asa.lipsync.CueTable`) of a script whose tracks carry a
    mouth, else none."""
    from asa.lipsync import has_mouth, viseme_table

    return viseme_table(script.speech) if has_mouth(script.tracks) else []


class _Node:
    """An element, written as lxml's ``tostring(..., pretty_print=True)`` writes one.

    A BML document has a few elements and long runs of them (a sync per word, a phoneme
    note per phoneme, a behaviour per gesture); the few are these nodes, the runs tables of
    rows (:class:`_Run`). Without lxml the writer does not import it (milliseconds of a
    command) and builds no element per phoneme.

    Parameters
    ----------
    tag : str
        The name as written (``"speech"``, ``"asa:timeline"``).
    attributes : list of (str, str)
        Names as written and values (escaped here as lxml escapes them).
    """

    __slots__ = ("attributes", "children", "tag", "tail", "text")

    def __init__(self, tag: str, attributes: Sequence[tuple[str, str]] = ()) -> None:
        self.tag = tag
        self.attributes = "".join(f' {k}="{xmltext.attribute(v)}"' for k, v in attributes)
        self.children: list[_Node | _Run] = []
        self.text: str | None = None  # escaped
        self.tail: str | None = None  # escaped

    def add(self, tag: str, attributes: Sequence[tuple[str, str]] = ()) -> _Node:
        """A new child element, after the others."""
        child = _Node(tag, attributes)
        self.children.append(child)
        return child

    def run(self, parts: list, *, mixed: bool = False) -> None:
        """A run of elements after the other children: ``parts`` are tables (rows, fields)
        or functions of the prefix giving elements' texts (None and tables without rows
        are skipped).

        ``mixed``: the run stands in text (the parent's own text, and the run's rows carry
        their texts), so the parent's children are not indented (libxml2 indents no child of
        an element that holds text).
        """
        parts = [p for p in parts if p is not None and (callable(p) or p[0])]
        if parts:
            self.children.append(_Run(parts, tail="" if mixed else None))

    def dump(self, out: list[bytes | memoryview], *, level: int, formatted: bool) -> None:
        """Append the element's UTF-8 text to ``out``, as libxml2 formats it at ``level``."""
        head = f"<{self.tag}{self.attributes}"
        if not self.children and self.text is None:
            out.append(f"{head}/>".encode())
            return
        out.append(f"{head}>{self.text or ''}".encode())
        # libxml2 indents the children of an element only when none of them is text (an
        # empty text counts), and nothing below an element it does not indent.
        indented = formatted and self.text is None and all(c.tail is None for c in self.children)
        indent = ("\n" + "  " * (level + 1)).encode("ascii") if indented else b""
        for child in self.children:
            if isinstance(child, _Run):
                child.dump(out, between=indent)
            else:
                out.append(indent)
                child.dump(out, level=level + 1, formatted=indented)
            if child.tail:
                out.append(child.tail.encode())
        if indented and self.children:
            out.append(("\n" + "  " * level).encode("ascii"))
        out.append(f"</{self.tag}>".encode())


class _Run:
    """Elements written as rows of a table (:func:`table_bytes`) or texts made one by one,
    each after ``between`` (the indentation of a sibling, or nothing inside text)."""

    __slots__ = ("parts", "tail")

    def __init__(self, parts: list, *, tail: str | None) -> None:
        self.parts = parts
        self.tail = tail

    def dump(self, out: list[bytes | memoryview], *, between: bytes) -> None:
        for part in self.parts:
            if callable(part):  # elements made with our namespace's prefix
                for item in part(_ASA):
                    out += [between, item]
            else:
                n, fields = part
                row = [between, *(_resolved(field) for field in fields)]
                # Read-only: the table is ours alone, so a stream may keep it uncopied.
                out.append(memoryview(table_bytes(row, n)).toreadonly())


_ASA = b"asa:"  # the prefix of our namespace, declared on <bml>


def _resolved(field):
    """A field of a run's table with our namespace's prefix in place."""
    if field is _TAG:
        return b"<" + _ASA
    if field is _PREFIX:
        return _ASA
    if callable(field):  # made with the prefix (text that holds it)
        return field(_ASA)
    return field


def _references(ids: Sequence[str] | str, times: list[float], ts: list[float]) -> np.ndarray:
    """:func:`_reference` of every time in ``ts`` at once, as padded rows (ASCII and NULs).

    ``ids`` are the sync ids, or the writer's: their prefix alone, the ids being it and the
    sync's number (``w0``, ``w1`` ...), whose digits are then made at once.
    """
    if not ts:
        return np.zeros((0, 0), dtype=np.uint8)
    points = rounded(np.array(ts, dtype=float), 4)
    syncs = np.array(times, dtype=float)
    index = np.maximum(np.searchsorted(syncs, points, side="right") - 1, 0)
    offsets = points - syncs[index]
    written = rounded(offsets, 4)  # the offset as its text says: none where that is zero
    digits = number_chars(offsets, 4)
    digits[written == 0.0] = 0
    # "+" before an offset after the sync (before the first word one is negative: its "-").
    sign = np.where(written > 0.0, np.uint8(ord("+")), np.uint8(0))[:, None]
    if isinstance(ids, str):
        opening = f"s1:{ids}".encode("ascii")
        names = integer_chars(index)
    else:
        opening = b"s1:"
        names = choice_chars([i.encode("ascii") for i in ids], index)
    head = np.broadcast_to(np.frombuffer(opening, dtype=np.uint8), (len(ts), len(opening)))
    return np.concatenate([head, names, sign, digits], axis=1)


def _stacked(columns: list[np.ndarray]) -> np.ndarray:
    """Padded rows of several columns one after the other (NULs in front of the narrower)."""
    width = max(column.shape[1] for column in columns)
    out = np.zeros((sum(column.shape[0] for column in columns), width), dtype=np.uint8)
    begin = 0
    for column in columns:
        out[begin : begin + column.shape[0], width - column.shape[1] :] = column
        begin += column.shape[0]
    return out


def _texts_of(rows: np.ndarray) -> list[str]:
    """The ASCII texts of padded rows (their NULs dropped)."""
    n = rows.shape[0]
    return bytes(table_bytes([rows, b"\n"], n)).decode("ascii").split("\n")[:n]


class _Escapes:
    """Attribute values as lxml escapes them in a UTF-8 file, each escaped once."""

    def __init__(self) -> None:
        self.attributes: dict[str, str] = {}

    def attribute(self, value: str) -> str:
        if value not in self.attributes:
            self.attributes[value] = xmltext.attribute(value)
        return self.attributes[value]


class _Tag:
    """Marks where a run's element name begins: our namespace's prefix goes there."""


_TAG = _Tag()
_PREFIX = _Tag()  # where an attribute of our namespace begins: the prefix goes there


def _escaped_texts(texts: list[str]) -> np.ndarray:
    """Padded rows of XML text pieces (lxml's escapes; the text between the words, most of
    them alike): each distinct piece escaped once."""
    distinct, index = distinct_codes(texts)
    return choice_chars([xmltext.checked_text(t).encode("utf-8") for t in distinct], index)


def _text_pieces(text: str, begins: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """Padded rows of ``text[b:e]`` for every (b, e), escaped as lxml escapes text (the text
    has passed :func:`xmltext.check_text`).

    Gathered at once from the text's bytes where it is ASCII with nothing to escape (the
    common text: each piece is then its bytes); otherwise each distinct piece is escaped.
    """
    lengths = ends - begins
    width = int(lengths.max(initial=0))
    if not width:
        return np.zeros((begins.size, 0), dtype=np.uint8)
    if text.isascii() and xmltext.checked_text(text) == text:
        data = np.frombuffer(text.encode("ascii"), dtype=np.uint8)
        columns = np.arange(width)
        rows = data[np.minimum(begins[:, None] + columns, data.size - 1)]
        rows[columns >= lengths[:, None]] = 0
        return rows
    return _escaped_texts([text[b:e] for b, e in zip(begins.tolist(), ends.tolist(), strict=True)])


def _escaped(values) -> list[bytes]:
    """Attribute values as lxml writes them in a UTF-8 file (escapes and all)."""
    return [xmltext.attribute(value).encode("utf-8") for value in values]


def _choice(values: list[str]) -> np.ndarray:
    """Escaped attribute texts of ``values`` as padded rows (:func:`choice_chars`)."""
    distinct, index = distinct_codes(values)
    return choice_chars(_escaped(distinct), index)


def _optional(name: str, values: Sequence[int | None]) -> np.ndarray:
    """`` name="value"`` where a value is given, nothing (NULs) where it is None."""
    # One C conversion of the whole list (optional_integers): several times faster than a
    # dict of the distinct values (a phoneme's stress) and a code looked up per row.
    numbers, missing = optional_integers(values)
    digits = integer_chars(numbers)
    opening = f' {name}="'.encode("ascii")
    width = len(opening) + digits.shape[1] + 1
    out = np.empty((len(values), width), dtype=np.uint8)
    out[:, : len(opening)] = np.frombuffer(opening, dtype=np.uint8)
    out[:, len(opening) : -1] = digits
    out[:, -1] = ord('"')
    out[missing] = 0
    return out


def _viseme_notes(cues: list, times: dict[str, np.ndarray]) -> list:
    """``<asa:viseme>`` per viseme cue, for the BML 1.0 and Greta dialects (a run's table)."""
    if not cues:
        return []
    fields = [
        _TAG,
        b'viseme value="',
        _choice(cues.values),
        b'" start="',
        times["viseme start"],
        b'" end="',
        times["viseme end"],
        b'"/>',
    ]
    return [(len(cues), fields)]


def _phoneme_notes(script: Script, cues: list, times: dict[str, np.ndarray]) -> list:
    """``<asa:phoneme>`` per timed phoneme of a script with a mouth, so that reading the file
    back renders the same lip sync (BML itself carries no phonemes); a run's table."""
    phonemes = script.speech.phonemes
    if not cues or not phonemes:
        return []
    # One comprehension per field: several times faster than zip(*map(attrgetter(...))).
    symbol = [p.symbol for p in phonemes]
    word = [p.word for p in phonemes]
    stress = [p.stress for p in phonemes]
    fields = [
        _TAG,
        b'phoneme symbol="',
        _choice(symbol),
        b'" start="',
        times["phoneme start"],
        b'" end="',
        times["phoneme end"],
        b'"',
        _optional("word", word),
        _optional("stress", stress),
        b"/>",
    ]
    return [(len(phonemes), fields)]


def _read_phonemes(ctx: _Context, root) -> tuple[TimedPhoneme, ...]:
    phonemes = []
    for element in root.iter(_a("phoneme")):
        try:
            start, end = float(element.get("start", "")), float(element.get("end", ""))
            word = element.get("word")
            stress = element.get("stress")
            phonemes.append(
                TimedPhoneme(
                    symbol=element.get("symbol", ""),
                    start=start,
                    end=end,
                    word=None if word is None else int(word),
                    stress=None if stress is None else int(stress),
                )
            )
        except ValueError:
            raise ctx.fail(element, "a phoneme needs numeric start, end, word and stress") from None
    return tuple(phonemes)


def _smartbody_lips(script: Script, cues: list) -> list:
    """SmartBody's ``<lips>`` per viseme cue that is not silence (a run's table)."""
    if not cues:
        return []
    poses = [SMARTBODY_VISEMES[value] for value in cues.values]
    spoken = np.array([pose is not None for pose in poses], dtype=bool)
    if not spoken.any():
        return []
    # From the times as written, so a file read back (its phonemes rounded) writes the
    # same bytes.
    start = rounded(cues.starts[spoken], 4)
    end = rounded(cues.ends[spoken], 4)
    quarter = (end - start) / 4
    fields = [
        b'<lips viseme="',
        _choice([pose for pose in poses if pose is not None]),
        b'" articulation="1.0" start="',
        Numbers(start, 4),
        b'" ready="',
        Numbers(start + quarter, 4),
        b'" relax="',
        Numbers(end - quarter, 4),
        b'" end="',
        Numbers(end, 4),
        b'"/>',
    ]
    return [(len(start), fields)]


def _tree(script: Script, dialect: str, character: str, ref: str | None) -> _Node:
    bml = dialect == "bml"
    declarations = [("xmlns", BML_NS)] if bml else []
    attributes = [*declarations, ("xmlns:asa", ASA_NS), ("id", "bml1")]
    if bml:
        attributes.append(("characterId", character))
    if dialect == "smartbody":
        # SmartBody reads no attribute of <bml> it does not know; none are refused.
        attributes.append(("asa:duration", num(script.timeline.duration, 4)))
    root = _Node("bml", attributes)
    cues = _mouth_cues(script)  # once: the notes, the lips and the phonemes all ask
    # A still head (--expressivity 0) has no behaviours.
    moving = [g for g in script.timeline.gestures if g.amplitude != 0.0]
    head_gestures = [g for g in moving if g.kind not in FACE_KINDS]
    times = _times(script, cues, head_gestures)

    words = script.speech.words
    tag, key, prefix = _SYNC[dialect]
    sync_ids = ""  # the prefix of the sync ids (their number follows) where there are words
    sync_times = np.zeros(0)
    if words or script.speech.text or dialect != "smartbody":
        text, spans = _syncs(script)
        speech_attributes = [("id", "s1")]
        if dialect == "smartbody":
            speech_attributes.append(("type", "application/ssml+xml"))
        if dialect == "greta":
            speech_attributes.append(("language", "english"))
        if ref is not None and not bml:
            speech_attributes.append(("ref", ref))
        speech = root.add("speech", speech_attributes)
        holder = speech.add("text") if bml else speech
        xmltext.check_text(text)  # every piece of text below is part of it
        holder.text = xmltext.checked_text(text[: spans[0][0]] if spans else text)
        marks: list = []
        tails = np.zeros((0, 0), dtype=np.uint8)
        if words:
            # A sync before every word (a table: one row per word), then one after the last;
            # after each sync its word and the text up to the next word.
            begins = np.array([start for start, _ in spans], dtype=np.int64)
            ends = np.array([end for _, end in spans], dtype=np.int64)
            tails = _text_pieces(text, begins, np.append(begins[1:], ends[-1]))
            lengths = ends - begins
            opening = f'<{tag} {key}="{prefix}'.encode("ascii")
            fields = [
                opening,
                integer_chars(np.arange(len(words))),
                b'" ',
                _PREFIX,
                b'time="',
                times["word start"],
                b'" ',
                _PREFIX,
                b'end="',
                times["word end"],
                b'" ',
                _PREFIX,
                b'length="',
                integer_chars(lengths),
                b'"/>',
                tails,
            ]
            last = [
                f'<{tag} {key}="{prefix}{len(words)}" '.encode("ascii"),
                _PREFIX,
                b'time="',
                times["word end"][-1:],
                b'"/>',
                ragged_chars([xmltext.checked_text(text[spans[-1][1] :]).encode("utf-8")]),
            ]
            marks = [(len(words), fields), (1, last)]
            sync_ids = prefix
            starts = [w.start for w in words] + [words[-1].end]
            sync_times = rounded(np.array(starts, dtype=float), 4)
        # Inside text lxml indents nothing: the marks follow one another as they are.
        mixed = (
            bool(holder.text) or bool(tails.any()) or bool(text[spans[-1][1] :] if spans else "")
        )
        holder.run(marks, mixed=mixed)
        if dialect != "smartbody":
            # Greta skips a <description> inside the speech; the text around it stays.
            speech.children.append(_description(script, cues, times))

    # Head behaviours (one table: a row per gesture), then the face's (built one by one).
    heads = _heads(head_gestures, dialect, sync_ids, sync_times, times)
    root.run([heads, _face_behaviours(script, dialect, sync_ids, sync_times)])

    if dialect == "smartbody":
        root.run(_smartbody_lips(script, cues))
        for name, value in merged_meta(script).items():
            root.add("asa:meta", [("name", name), ("value", value)])
        root.run(_phoneme_notes(script, cues, times))
    return root


def _times(script: Script, cues, gestures: list[Gesture]) -> dict[str, np.ndarray]:
    """The 4-decimal texts of the times the runs write (words, viseme cues, phonemes, head
    gestures) as padded rows by name, made together (:func:`number_columns`): one pass of
    formatting instead of one per run and attribute."""
    words, phonemes = script.speech.words, script.speech.phonemes
    columns = {
        "word start": [w.start for w in words],
        "word end": [w.end for w in words],
        "viseme start": cues.starts if cues else [],
        "viseme end": cues.ends if cues else [],
        "phoneme start": [p.start for p in phonemes] if cues else [],
        "phoneme end": [p.end for p in phonemes] if cues else [],
        "head start": [g.start for g in gestures],
        "head peak": [g.peak for g in gestures],
        "head end": [g.end for g in gestures],
    }
    arrays = [np.asarray(values, dtype=float).reshape(-1) for values in columns.values()]
    return dict(zip(columns, number_columns(arrays, 4), strict=True))


def _heads(
    gestures: list[Gesture],
    dialect: str,
    ids: str,
    times: list[float],
    formatted: dict[str, np.ndarray],
) -> tuple:
    """The ``<head>`` behaviours of ``gestures`` as a run's table (rows, fields)."""
    n = len(gestures)
    if not n:
        return (0, [])
    starts = [g.start for g in gestures]
    peaks = [g.peak for g in gestures]
    ends = [g.end for g in gestures]
    points = [*starts, *peaks, *ends]
    if ids:
        references = _references(ids, times, points)
    else:
        references = number_chars(np.array(points, dtype=float), 4)

    lexeme = "type" if dialect == "smartbody" else "lexeme"
    fields: list = [
        b'<head id="h',
        integer_chars(np.arange(1, n + 1)),
        f'" {lexeme}="'.encode("ascii"),
        _choice([_lexeme(g, dialect) for g in gestures]),
        b'" start="',
        references[:n],
        b'" stroke="',
        references[n : 2 * n],
        b'" end="',
        references[2 * n :],
        b'" amount="',
        Numbers(np.array([_amount(g, dialect) for g in gestures], dtype=float), 2),
    ]
    cycles = np.array([g.cycles for g in gestures], dtype=np.int64)
    if dialect == "smartbody":
        # One lobe per cycle: 0.5 for a single down-and-back, 1.5 for a three-cycle nod.
        fields += [b'" repeats="', Numbers(SMARTBODY_REPEATS_PER_LOBE * cycles, 1)]
    else:
        fields += [b'" repetition="', integer_chars(cycles)]
    for name, values in (
        ("type", _choice([g.kind for g in gestures])),
        ("direction", _choice([g.direction for g in gestures])),
        ("amplitude", Numbers([g.amplitude for g in gestures], 3)),
        ("start", formatted["head start"]),
        ("peak", formatted["head peak"]),
        ("end", formatted["head end"]),
    ):
        fields += [b'" ', _PREFIX, f'{name}="'.encode("ascii"), values]
    fields.append(b'"')
    multi = [g for g in gestures if g.cycles != 1 or g.decay != 0.0]
    if multi:

        def extra(prefix: bytes) -> np.ndarray:
            # Only multi-cycle gestures carry these, so other scripts keep their bytes.
            asa = prefix.decode("ascii")
            return ragged_chars(
                [
                    f' {asa}cycles="{g.cycles}" {asa}decay="{num(g.decay, 4)}"'.encode("ascii")
                    if g.cycles != 1 or g.decay != 0.0
                    else b""
                    for g in gestures
                ]
            )

        fields.append(extra)
    fields.append(b"/>")
    return (n, fields)


def _face_behaviours(
    script: Script, dialect: str, sync_ids: str, sync_times: np.ndarray
) -> Callable[[bytes], list[bytes]] | None:
    """The face gestures after the head behaviours (none without a face: same bytes).

    Returns what makes their elements' texts given the prefix of our namespace (a part of a
    run): numbers and sync references made at once, an element a string.
    """
    gestures = [g for g in script.timeline.gestures if g.kind in FACE_KINDS and g.amplitude]
    if not gestures:
        return None

    n = len(gestures)
    amplitudes = np.array([g.amplitude for g in gestures], dtype=float)
    moments = np.array(
        [g.start for g in gestures] + [g.peak for g in gestures] + [g.end for g in gestures],
        dtype=float,
    )
    # The values as written (rounded() is float() of a number's text), so a file read back
    # writes the same bytes: a gaze's span and hold, and the amount from the amplitude.
    written = rounded(amplitudes, 3)
    spans = rounded(moments[:n], 4).tolist(), rounded(moments[2 * n :], 4).tolist()
    # Every element's (attribute, time) points, their references made at once below.
    points: list[list[tuple[str, float]]] = []
    for gesture, begin, finish, amplitude in zip(gestures, *spans, written.tolist(), strict=True):
        if gesture.kind == "gaze" and dialect != "smartbody":
            hold = float(num(saccade_duration(amplitude, duration=finish - begin), 4))
            points.append(
                [
                    ("start", begin),
                    ("ready", begin + hold),
                    ("relax", finish - hold),
                    ("end", finish),
                ]
            )
        elif gesture.kind == "gaze" or dialect == "smartbody":
            points.append([("start", gesture.start), ("end", gesture.end)])
        else:
            points.append(
                [("start", gesture.start), ("attackPeak", gesture.peak), ("end", gesture.end)]
            )
    times = [t for element in points for _, t in element]
    if sync_ids:
        timing = _references(sync_ids, sync_times, times)
    else:
        timing = number_chars(np.array(times, dtype=float), 4)
    # Every text at once: one table of the padded rows of all of them.
    texts = _texts_of(
        _stacked(
            [
                number_chars(amplitudes, 3),
                number_chars(moments, 4),
                number_chars(amplitudes, 1),
                number_chars(written, 2),
                timing,
            ]
        )
    )
    amplitude, starts, peaks, ends = (
        texts[:n],
        texts[n : 2 * n],
        texts[2 * n : 3 * n],
        texts[3 * n : 4 * n],
    )
    angles, amounts = texts[4 * n : 5 * n], texts[5 * n : 6 * n]
    references = iter(texts[6 * n :])
    at = [{name: next(references) for name, _ in element} for element in points]
    escape = _Escapes()

    def elements(prefix: bytes) -> list[bytes]:
        asa = prefix.decode("ascii")
        out = []
        for i, gesture in enumerate(gestures):
            refs = at[i]
            ours = (
                f' {asa}type="{escape.attribute(gesture.kind)}"'
                f' {asa}direction="{escape.attribute(gesture.direction)}"'
                f' {asa}amplitude="{amplitude[i]}" {asa}start="{starts[i]}"'
                f' {asa}peak="{peaks[i]}" {asa}end="{ends[i]}"'
            )
            timing = "".join(f' {name}="{refs[name]}"' for name in refs)
            if gesture.kind == "gaze":
                direction = _GAZE_DIRECTIONS[gesture.direction]
                if dialect == "smartbody":
                    middle = f'direction="{direction}" angle="{angles[i]}" joint-range="EYES"'
                else:
                    middle = (
                        f'influence="EYES" offsetAngle="{angles[i]}" offsetDirection="{direction}"'
                    )
                out.append(f'<gaze id="g{i + 1}" target="{GAZE_TARGET}" {middle}{timing}{ours}/>')
            elif dialect == "smartbody":
                units = _SMARTBODY_AUS[gesture.kind]
                for unit in units:
                    first = unit == units[0]
                    out.append(
                        f'<face id="f{i + 1}{"" if first else "au" + unit}" type="facs"'
                        f' au="{unit}" amount="{amounts[i]}"{timing}{ours if first else ""}/>'
                    )
            else:
                lexemes = _GRETA_FACE_LEXEMES if dialect == "greta" else _FACE_LEXEMES
                out.append(
                    f'<faceLexeme id="f{i + 1}" lexeme="{lexemes[gesture.kind]}"'
                    f' amount="{amounts[i]}"{timing}{ours}/>'
                )
        return [text.encode("utf-8") for text in out]

    return elements


# ----------------------------------------------------------------------------- reading


@functools.cache
def _reference_pattern() -> re.Pattern:
    """``behaviour:sync+offset`` or seconds (compiled when a file is first read)."""
    return re.compile(
        r"^\s*(?:(?P<behaviour>[A-Za-z_][\w.]*):(?P<sync>[A-Za-z_][\w.]*)"
        r"\s*(?P<offset>[+-]\s*\d+(?:\.\d*)?)?|(?P<time>\d+(?:\.\d*)?))\s*$"
    )


class _Context:
    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, element, message: str) -> FormatError:
        from lxml import etree

        tag = etree.QName(element).localname
        return FormatError(f"{self.source}:{element.sourceline}: <{tag}>: {message}")

    def seconds(
        self, element, name: str, *, required: bool = True, unit: str = "time", symbol: str = "s"
    ) -> float | None:
        raw = element.get(name)
        label = name.replace(f"{{{ASA_NS}}}", "asa:")
        if raw is None:
            if required:
                raise self.fail(element, f"missing {label}")
            return None
        try:
            value = float(raw)
        except ValueError:
            raise self.fail(element, f"{label}={raw!r} is not a number ({symbol})") from None
        if not (value >= 0 and value < float("inf")):
            raise self.fail(element, f"{label}={raw!r} must be a finite {unit} >= 0 {symbol}")
        return value


def _is_description(element) -> bool:
    from lxml import etree

    return etree.QName(element).localname == "description"


def _speech_marks(ctx: _Context, holder, ns: str):
    from lxml import etree

    # Walk the text, noting where each sync point stands (<sync id>, <mark name> or <tm id>).
    tags = {f"{ns}sync": "id"} if ns else {"mark": "name", "tm": "id"}
    pieces = [holder.text or ""]
    marks = []
    position = len(pieces[0])
    for child in holder:
        if child.tag in tags:
            key = child.get(tags[child.tag])
            if key is None:
                what = etree.QName(child).localname
                raise ctx.fail(child, f"a <{what}> needs {'a name' if what == 'mark' else 'an id'}")
            marks.append((key, position, child))
        elif not (isinstance(child, etree._Comment) or _is_description(child)):
            raise ctx.fail(child, "only sync points may stand inside the speech text")
        pieces.append(child.tail or "")
        position += len(child.tail or "")
    return "".join(pieces), marks


def _notes(ctx: _Context, root, speech, ns: str) -> tuple[dict[str, str], float | None]:
    # Our notes: <asa:meta> under <bml> (SmartBody, and files of earlier versions) or in the
    # speech's description (BML 1.0, Greta).
    elements = list(root.iterchildren(_a("meta")))
    duration = ctx.seconds(root, _a("duration"), required=False)
    if speech is not None:
        for description in speech.iterchildren(f"{ns}description", "description"):
            if description.get("type") != ASA_NS:
                continue
            for timeline in description.iterchildren(_a("timeline")):
                duration = ctx.seconds(timeline, "duration", required=False)
                elements.extend(timeline.iterchildren(_a("meta")))
    meta = {}
    for element in elements:
        name, value = element.get("name"), element.get("value")
        if name is None or value is None:
            raise ctx.fail(element, "asa:meta needs name and value")
        meta[name] = value
    return meta, duration


def read(data: bytes, *, source: str, fps: float = 25.0) -> Script:
    """Read BML as asa writes it (any dialect) and render its tracks at ``fps``."""
    from huge.xmlsafe import parse_xml  # lxml: imported by reading, not by writing

    ctx = _Context(source)
    try:
        tree = parse_xml(data, source=source)
    except HugeError as error:
        raise FormatError(str(error)) from None
    root = tree.getroot()
    if root.tag == f"{{{BML_NS}}}bml":
        ns = f"{{{BML_NS}}}"
    elif root.tag == "bml":
        ns = ""
    else:
        raise ctx.fail(
            root,
            f"the root must be <bml> (BML 1.0 namespace {BML_NS}, or none for SmartBody and Greta)",
        )

    times: dict[str, float] = {}
    words = []
    text = None
    speeches = list(root.iterchildren(f"{ns}speech"))
    if len(speeches) > 1:
        raise ctx.fail(speeches[1], "this reader reads one speech per BML block")
    speech = speeches[0] if speeches else None
    meta, duration = _notes(ctx, root, speech, ns)
    if speech is not None:
        speech_id = speech.get("id") or ""
        if ns:
            holder = speech.find(f"{ns}text")
            if holder is None:
                raise ctx.fail(speech, "a speech needs a <text>")
        else:
            holder = speech
        text, marks = _speech_marks(ctx, holder, ns)
        for k, (key, position, element) in enumerate(marks):
            start = ctx.seconds(element, _a("time"))
            times[f"{speech_id}:{key}"] = start
            if k == len(marks) - 1 and element.get(_a("length")) is None:
                continue
            end = ctx.seconds(element, _a("end"))
            raw = element.get(_a("length"))
            if raw is None or not raw.isdigit():
                raise ctx.fail(element, "missing or bad asa:length (characters of the word)")
            length = int(raw)
            if end < start or position + length > len(text):
                raise ctx.fail(element, "asa:end before asa:time, or a word beyond the text")
            words.append(
                (text[position : position + length], start, end, position, position + length)
            )

    gestures = []
    for element in root.iterchildren():
        if element.tag == f"{ns}head":
            gestures.append(_gesture(ctx, element, times))
        elif element.tag in _face_tags(ns) and element.get(_a("type")) in FACE_KINDS:
            # Our face behaviours (a SmartBody brow raise's second AU carries no asa:type).
            gestures.append(_gesture(ctx, element, times))
    try:
        timeline = Timeline(gestures=tuple(gestures), duration=duration or 0.0, meta=meta)
    except HugeError as error:
        raise ctx.fail(root, str(error)) from None
    speech_obj = speech_from_words(words, text=text, duration=timeline.duration, backend="bml")
    phonemes = _read_phonemes(ctx, root)
    if phonemes:
        try:
            speech_obj = dataclasses.replace(speech_obj, phonemes=phonemes)
        except (HugeError, ValueError) as error:
            raise ctx.fail(root, str(error)) from None
    return script_from_parts(speech_obj, timeline, fps=fps, meta=meta)


def _face_tags(ns: str) -> tuple[str, ...]:
    return (f"{ns}faceLexeme", f"{ns}gaze", "face")


def _resolve(ctx: _Context, head, point: str, times: dict[str, float]) -> float | None:
    raw = head.get(point)
    if raw is None:
        return None
    match = _reference_pattern().match(raw)
    if match is None:
        raise ctx.fail(head, f"{point}={raw!r} is neither seconds nor a behaviour:sync reference")
    if match["time"] is not None:
        return float(match["time"])
    key = f"{match['behaviour']}:{match['sync']}"
    if key not in times:
        raise ctx.fail(head, f"{point}={raw!r} refers to a sync point that is not in the speech")
    offset = float(match["offset"].replace(" ", "")) if match["offset"] else 0.0
    return max(0.0, times[key] + offset)


def _gesture(ctx: _Context, head, times: dict[str, float]) -> Gesture:
    kind = head.get(_a("type"))
    if kind is not None:
        direction = head.get(_a("direction"))
        if direction is None:
            raise ctx.fail(head, "missing asa:direction")
        amplitude = ctx.seconds(head, _a("amplitude"), unit="amplitude", symbol="degrees")
        start = ctx.seconds(head, _a("start"))
        end = ctx.seconds(head, _a("end"))
        peak = ctx.seconds(head, _a("peak"))
        cycles, decay = _cycles(ctx, head)
    else:
        # A behaviour without our attributes: read what BML itself says.
        lexeme = head.get("lexeme", head.get("type"))
        if lexeme not in _FALLBACK:
            raise ctx.fail(
                head, f"head lexeme {lexeme!r} cannot be read (known: {', '.join(_FALLBACK)})"
            )
        kind, direction = _FALLBACK[lexeme]
        start = _resolve(ctx, head, "start", times)
        end = _resolve(ctx, head, "end", times)
        if start is None or end is None:
            raise ctx.fail(head, "a head behaviour needs start and end")
        peak = _resolve(ctx, head, "stroke", times)
        if peak is None or not start < peak < end:
            peak = (start + end) / 2
        try:
            amount = float(head.get("amount", "0.5"))
        except ValueError:
            raise ctx.fail(head, f"amount={head.get('amount')!r} is not a number") from None
        amplitude = abs(amount) * FULL_AMOUNT
        cycles, decay = 1, 0.0
    if kind not in KINDS:
        raise ctx.fail(head, f"unknown gesture type {kind!r}; known: {', '.join(sorted(KINDS))}")
    returns = KINDS[kind].returns
    try:
        return Gesture(
            kind=kind,
            direction=direction,
            start=start,
            duration=end - start,
            amplitude=amplitude,
            delta=delta_for_peak(start=start, end=end, peak=peak, cycles=cycles)
            if returns
            else 0.0,
            cycles=cycles,
            decay=decay,
        )
    except HugeError as error:
        raise ctx.fail(head, str(error)) from None


def _cycles(ctx: _Context, head) -> tuple[int, float]:
    # Our exact cycle count and decay (absent on one-cycle gestures).
    text = head.get(_a("cycles"))
    if text is None:
        return 1, 0.0
    if not text.isdigit():
        raise ctx.fail(head, f"asa:cycles={text!r} is not a whole number of cycles")
    decay = head.get(_a("decay"), "0")
    try:
        return int(text), float(decay)
    except ValueError:
        raise ctx.fail(head, f"asa:decay={decay!r} is not a number") from None
