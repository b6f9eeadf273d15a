"""HUGE gesture XML: read and write a timeline of head gestures (and its timed words).

The same format holds corpus annotations and asa's output, so an output can go back into a
corpus. A file looks like this (times in seconds, angles in degrees)::

    <?xml version='1.0' encoding='UTF-8'?>
    <gestures version="1" duration="2.4000">
      <meta name="model" value="default"/>
      <text>Hello world.</text>
      <words>
        <word text="Hello" start="0.1000" end="0.4500" char-start="0" char-end="5"/>
        <word text="world" start="0.4500" end="0.9000" anchor="0.5200">
          <feature name="pos" value="noun"/>
        </word>
      </words>
      <gesture type="nod" direction="up-down" amplitude="4.500" start="0.3000"
               end="1.1000" peak="0.6500"/>
    </gestures>

``type`` and ``direction`` name a kind and direction of :mod:`huge.gestures`; ``amplitude``
is the maximum excursion in degrees (for the face kinds ``brow-raise``, ``frown`` and
``blink`` a 0-1 weight, for ``gaze`` degrees up to 45: ``<gesture type="blink"
direction="both" amplitude="1.000" .../>``); ``peak`` is the time of that maximum (optional: the
midpoint for kinds that return, the end for kinds that hold). A returning gesture may carry
``cycles`` (an integer >= 1, default 1) and ``decay`` (the fraction each cycle loses, in
[0, 1), default 0): a multi-cycle nod or shake, whose ``peak`` is its first cycle's; both are
written only when they differ from their defaults, so single-cycle files read and write as
before. ``<meta>``, ``<text>`` and
``<words>`` are optional. The schema is ``huge/schemas/gestures.xsd``; a reader validates
against it and then checks what a schema cannot (known kinds, ``end > start``, the peak inside
the gesture), and reports every problem of a file at once, with line numbers.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any

from huge.errors import ParameterError
from huge.gestures import KINDS, Gesture, Timeline, delta_for_peak
from huge.xmltext import attribute as _attribute
from huge.xmltext import text as _text

if TYPE_CHECKING:
    from lxml import etree

__all__ = [
    "FORMAT_VERSION",
    "SCHEMA_PATH",
    "GestureDocument",
    "XmlWord",
    "read_document",
    "read_timeline",
    "write_timeline",
]

#: The ``version`` attribute this module writes and reads.
FORMAT_VERSION = 1

#: The XML Schema of the format.
SCHEMA_PATH = Path(__file__).resolve().parent / "schemas" / "gestures.xsd"

# Rounding of written values: 0.1 ms and 1/1000 degree are far below what anyone can see,
# and fixed decimals keep the output byte-identical run to run.
_SECONDS = "{:.4f}"
_DEGREES = "{:.3f}"
_FRACTION = "{:.4f}"
# A written peak and end may differ by one rounding step.
_TOLERANCE = 1e-4


@dataclass(frozen=True)
class XmlWord:
    """A timed word as the file holds it.

    Parameters
    ----------
    text : str
        The word.
    start, end : float
        When it is spoken, seconds.
    anchor : float or None
        A synchronisation point inside the word (onset of the stressed vowel), seconds.
    char_start, char_end : int or None
        Its span in the document's ``<text>``, where the file gives one.
    features : mapping of str to str
        Categorical features (``pos``, ``given``...), for corpora.
    """

    text: str
    start: float
    end: float
    anchor: float | None = None
    char_start: int | None = None
    char_end: int | None = None
    features: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class GestureDocument:
    """Everything a gesture XML file holds.

    Parameters
    ----------
    timeline : Timeline
        The gestures; ``timeline.meta`` holds the ``<meta>`` entries.
    words : tuple of XmlWord
        The timed words, in file order (empty when the file has none).
    text : str or None
        The ``<text>`` element, when present.
    """

    timeline: Timeline
    words: tuple[XmlWord, ...] = ()
    text: str | None = None


# --------------------------------------------------------------------------- writing


def _word_fields(word: Any) -> tuple[str, float, float]:
    # Accept any word-like object: asa's TimedWord (text), huge's Inducement (label), XmlWord.
    text = getattr(word, "text", None)
    if text is None:
        text = getattr(word, "label", None)
    if text is None:
        raise ParameterError(f"word {word!r} has neither .text nor .label")
    start, end = float(word.start), float(word.end)
    if not (math.isfinite(start) and math.isfinite(end)) or start < 0 or end < start:
        raise ParameterError(
            f"word {text!r}: need finite 0 <= start <= end, got start={start!r}, end={end!r}"
        )
    return str(text), start, end


def write_timeline(
    timeline: Timeline,
    stream: IO[bytes],
    *,
    words: Iterable[Any] | None = None,
    text: str | None = None,
) -> None:
    """Write a timeline as HUGE gesture XML (UTF-8 bytes).

    The bytes are those lxml's ``tostring(..., pretty_print=True)`` gives for the document,
    written from a template: an element per word or gesture built in lxml cost more than
    the rest of a file.

    Parameters
    ----------
    timeline : Timeline
        The gestures; times in seconds, amplitudes in degrees. ``timeline.meta`` is written
        as ``<meta>`` entries, sorted by name.
    stream : binary file object
        Where the bytes go.
    words : iterable of word-like objects, optional
        Timed words, each with ``start`` and ``end`` (seconds) and ``text`` (or ``label``);
        ``anchor``, ``char_start``/``char_end`` and ``features`` are written when present.
    text : str, optional
        The text the words' character spans refer to.

    Raises
    ------
    ParameterError
        A word has no text, or impossible times, or a string holds characters that XML 1.0
        cannot carry (control characters).
    """
    try:
        document = _document(timeline, words, text)
    except ValueError as error:
        if isinstance(error, ParameterError):
            raise
        raise ParameterError(
            f"cannot write gesture XML: {error}; remove control characters"
        ) from None
    stream.write(document.encode("utf-8"))


def _document(timeline: Timeline, words: Iterable[Any] | None, text: str | None) -> str:
    lines = [
        "<?xml version='1.0' encoding='UTF-8'?>",
        f'<gestures version="{FORMAT_VERSION}" duration="{_SECONDS.format(timeline.duration)}"',
    ]
    body: list[str] = []
    for name in sorted(timeline.meta):
        value = _attribute(str(timeline.meta[name]))
        body.append(f'  <meta name="{_attribute(str(name))}" value="{value}"/>')
    if text is not None:
        body.append(f"  <text>{_text(text)}</text>")
    if words is not None:
        entries = _word_lines(words)
        body += ["  <words>", *entries, "  </words>"] if entries else ["  <words/>"]
    for gesture in timeline.gestures:
        extra = ""
        if gesture.cycles != 1:
            extra += f' cycles="{gesture.cycles}"'
        if gesture.decay != 0.0:
            extra += f' decay="{_FRACTION.format(gesture.decay)}"'
        body.append(
            f'  <gesture type="{_attribute(gesture.kind)}"'
            f' direction="{_attribute(gesture.direction)}"'
            f' amplitude="{_DEGREES.format(gesture.amplitude)}"'
            f' start="{_SECONDS.format(gesture.start)}" end="{_SECONDS.format(gesture.end)}"'
            f' peak="{_SECONDS.format(gesture.peak)}"{extra}/>'
        )
    if body:
        lines[-1] += ">"
        lines += [*body, "</gestures>"]
    else:
        lines[-1] += "/>"
    lines.append("")
    return "\n".join(lines)


def _word_lines(words: Iterable[Any]) -> list[str]:
    lines = []
    seconds = _SECONDS.format
    for word in words:
        word_text, start, end = _word_fields(word)
        line = (
            f'    <word text="{_attribute(word_text)}" start="{seconds(start)}"'
            f' end="{seconds(end)}"'
        )
        anchor = getattr(word, "anchor", None)
        if anchor is not None:
            line += f' anchor="{seconds(float(anchor))}"'
        char_start = getattr(word, "char_start", None)
        char_end = getattr(word, "char_end", None)
        if char_start is not None and char_end is not None:
            line += f' char-start="{int(char_start)}" char-end="{int(char_end)}"'
        features = getattr(word, "features", None) or {}
        if not features:
            lines.append(line + "/>")
            continue
        lines.append(line + ">")
        for name in sorted(features):
            lines.append(
                f'      <feature name="{_attribute(str(name))}"'
                f' value="{_attribute(str(features[name]))}"/>'
            )
        lines.append("    </word>")
    return lines


# --------------------------------------------------------------------------- reading


def _integer(element: etree._Element, name: str) -> int | None:
    raw = element.get(name)
    if raw is None:
        return None
    try:
        return int(raw)
    except ValueError:
        return None


def _check_gesture(element: etree._Element, problems: list[str]) -> Gesture | None:
    from huge.xmlsafe import element_place, number_attribute

    where = element_place(element)
    kind_name = element.get("type")
    direction = element.get("direction")
    amplitude = number_attribute(element, "amplitude")
    start = number_attribute(element, "start")
    end = number_attribute(element, "end")
    peak = number_attribute(element, "peak")
    decay = number_attribute(element, "decay")
    cycles = _integer(element, "cycles")
    ok = True
    kind = KINDS.get(kind_name) if kind_name is not None else None
    if kind_name is not None and kind is None:
        problems.append(
            f"{where}: unknown gesture type {kind_name!r}; known types: {', '.join(sorted(KINDS))}"
        )
        ok = False
    if kind is not None and direction is not None and direction not in kind.directions:
        problems.append(
            f"{where}: unknown direction {direction!r} for a {kind_name}; "
            f"known: {', '.join(kind.directions)}"
        )
        ok = False
    if start is not None and end is not None and not end > start:
        problems.append(f"{where}: end {end!r} s is not after start {start!r} s; make end > start")
        ok = False
    if (
        kind is not None
        and not kind.returns
        and (element.get("cycles") is not None or element.get("decay") is not None)
    ):
        problems.append(
            f"{where}: a {kind_name} holds its end pose and takes no cycles or decay; remove them"
        )
        ok = False
    if decay is not None and not decay < 1:
        problems.append(f"{where}: decay {decay!r} must be below 1 (a fraction of each cycle)")
        ok = False
    n_cycles = 1 if cycles is None else max(cycles, 1)
    if ok and peak is not None and start is not None and end is not None and kind is not None:
        first_end = start + (end - start) / n_cycles
        if kind.returns and n_cycles > 1 and not start < peak < first_end:
            problems.append(
                f"{where}: peak {peak!r} s lies outside the first of {n_cycles} cycles "
                f"({start!r}, {first_end!r}) s; the peak of a multi-cycle gesture is its first "
                "cycle's"
            )
            ok = False
        elif kind.returns and not start < peak < end:
            problems.append(
                f"{where}: peak {peak!r} s lies outside the gesture ({start!r}, {end!r}) s; "
                "put the peak strictly between start and end"
            )
            ok = False
        elif not kind.returns and abs(peak - end) > _TOLERANCE:
            problems.append(
                f"{where}: a {kind_name} holds its end value, so its peak must equal its end "
                f"{end!r} s, got {peak!r} s; set peak to the end or leave it out"
            )
            ok = False
    if not ok or None in (kind, direction, amplitude, start, end):
        return None
    duration = end - start
    n = 1 if cycles is None else cycles
    delta = (
        delta_for_peak(start=start, end=end, peak=peak, cycles=n)
        if (kind.returns and peak is not None)
        else 0.0
    )
    try:
        return Gesture(
            kind=kind_name,
            direction=direction,
            start=start,
            duration=duration,
            amplitude=amplitude,
            delta=delta,
            cycles=n,
            decay=0.0 if decay is None else decay,
        )
    except ParameterError as error:
        problems.append(f"{where}: {error}")
        return None


def _check_word(element: etree._Element, problems: list[str]) -> XmlWord | None:
    from huge.xmlsafe import element_place, number_attribute, word_features

    where = element_place(element)
    start = number_attribute(element, "start")
    end = number_attribute(element, "end")
    anchor = number_attribute(element, "anchor")
    char_start = _integer(element, "char-start")
    char_end = _integer(element, "char-end")
    text = element.get("text")
    ok = True
    if start is not None and end is not None and end < start:
        problems.append(f"{where}: end {end!r} s is before start {start!r} s; make end >= start")
        ok = False
    if anchor is not None and start is not None and end is not None and not start <= anchor <= end:
        problems.append(
            f"{where}: anchor {anchor!r} s lies outside the word [{start!r}, {end!r}] s"
        )
        ok = False
    if (element.get("char-start") is None) != (element.get("char-end") is None):
        problems.append(f"{where}: give both char-start and char-end, or neither")
        ok = False
    elif char_start is not None and char_end is not None and char_end < char_start:
        problems.append(
            f"{where}: char-end {char_end} is before char-start {char_start}; swap them"
        )
        ok = False
    features = word_features(element, problems)
    if features is None:
        ok = False
    if not ok or None in (text, start, end):
        return None
    return XmlWord(
        text=text,
        start=start,
        end=end,
        anchor=anchor,
        char_start=char_start,
        char_end=char_end,
        features=features,
    )


def read_document(data: bytes, *, source: str) -> GestureDocument:
    """Read a HUGE gesture XML file: gestures, words, text and meta.

    Parameters
    ----------
    data : bytes
        The file's content.
    source : str
        File name used in error messages.

    Returns
    -------
    GestureDocument
        Times in seconds, amplitudes in degrees.

    Raises
    ------
    CorpusError
        The file is not well-formed, breaks the schema, or holds impossible gestures or words.
        The message lists every problem of the file (``line N <element>: ...``), separated by
        ``"; "``; the exception's ``problems`` attribute holds them as a tuple.
    """
    # lxml is imported by reading, not by writing (huge.xmltext).
    from huge.xmlsafe import (
        element_place,
        load_schema,
        number_attribute,
        parse_xml,
        raise_problems,
        schema_problems,
    )

    tree = parse_xml(data, source=source)
    root = tree.getroot()
    problems = schema_problems(load_schema(SCHEMA_PATH), tree)
    if root.tag != "gestures":
        # Nothing below would mean anything; the schema error already says what is wrong.
        raise_problems(source, problems)
    version = _integer(root, "version")
    if version is not None and version != FORMAT_VERSION:
        problems.append(
            f"line {root.sourceline} <gestures>: version {version} is not supported "
            f"(this reader knows version {FORMAT_VERSION})"
        )
    meta: dict[str, str] = {}
    for element in root.iterchildren("meta"):
        name, value = element.get("name"), element.get("value")
        if name is None or value is None:
            continue
        if name in meta:
            problems.append(f"{element_place(element)}: meta {name!r} given twice")
        meta[name] = value
    text_element = root.find("text")
    text = None if text_element is None else (text_element.text or "")
    words: list[XmlWord] = []
    for container in root.iterchildren("words"):
        for element in container.iterchildren("word"):
            word = _check_word(element, problems)
            if word is None:
                continue
            if word.char_end is not None and (text is None or word.char_end > len(text)):
                problems.append(
                    f"{element_place(element)}: char-end {word.char_end} lies beyond the <text> "
                    f"({0 if text is None else len(text)} characters); fix the span or the text"
                )
                continue
            words.append(word)
    gestures = []
    for element in root.iterchildren("gesture"):
        gesture = _check_gesture(element, problems)
        if gesture is not None:
            gestures.append(gesture)
    if problems:
        raise_problems(source, problems)
    duration = number_attribute(root, "duration") or 0.0
    timeline = Timeline(gestures=tuple(gestures), duration=duration, meta=meta)
    return GestureDocument(timeline=timeline, words=tuple(words), text=text)


def read_timeline(data: bytes, *, source: str) -> Timeline:
    """Read the gestures of a HUGE gesture XML file.

    Parameters
    ----------
    data : bytes
        The file's content.
    source : str
        File name used in error messages.

    Returns
    -------
    Timeline
        Times in seconds, amplitudes in degrees; ``meta`` from the ``<meta>`` entries.

    Raises
    ------
    CorpusError
        As :func:`read_document`: every problem of the file at once, with line numbers.
    """
    return read_document(data, source=source).timeline
