"""write_timeline's template gives the bytes lxml's serializer gives for the same document."""

from __future__ import annotations

import io

import numpy as np
import pytest
from lxml import etree

from huge.errors import ParameterError
from huge.gesture_xml import XmlWord, write_timeline
from huge.gestures import Gesture, Timeline


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(17)


def _reference(timeline: Timeline, words, text) -> bytes:
    """The document built element by element in lxml (how write_timeline used to write)."""
    root = etree.Element("gestures")
    root.set("version", "1")
    root.set("duration", f"{timeline.duration:.4f}")
    for name in sorted(timeline.meta):
        meta = etree.SubElement(root, "meta")
        meta.set("name", str(name))
        meta.set("value", str(timeline.meta[name]))
    if text is not None:
        etree.SubElement(root, "text").text = text
    if words is not None:
        container = etree.SubElement(root, "words")
        for word in words:
            element = etree.SubElement(container, "word")
            element.set("text", word.text)
            element.set("start", f"{word.start:.4f}")
            element.set("end", f"{word.end:.4f}")
            if word.anchor is not None:
                element.set("anchor", f"{word.anchor:.4f}")
            if word.char_start is not None and word.char_end is not None:
                element.set("char-start", str(word.char_start))
                element.set("char-end", str(word.char_end))
            for name in sorted(word.features):
                feature = etree.SubElement(element, "feature")
                feature.set("name", name)
                feature.set("value", word.features[name])
    for g in timeline.gestures:
        element = etree.SubElement(root, "gesture")
        for name, value in (
            ("type", g.kind),
            ("direction", g.direction),
            ("amplitude", f"{g.amplitude:.3f}"),
            ("start", f"{g.start:.4f}"),
            ("end", f"{g.end:.4f}"),
            ("peak", f"{g.peak:.4f}"),
        ):
            element.set(name, value)
        if g.cycles != 1:
            element.set("cycles", str(g.cycles))
        if g.decay != 0.0:
            element.set("decay", f"{g.decay:.4f}")
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8", pretty_print=True)


def _written(timeline, words, text) -> bytes:
    stream = io.BytesIO()
    write_timeline(timeline, stream, words=words, text=text)
    return stream.getvalue()


# Markup, quotes, white space that attributes escape, non-ASCII of every plane.
_AWKWARD = ['a&b', '<x>', 'say "hi"', "it's", "tab\there", "two\nlines", "cr\rlf", "é ß 中 🙂",
            "\u00a0", "\ufffd", "", "  ", "&amp;", "]]>", "\x7f", "\x85"]  # fmt: skip


@pytest.mark.parametrize("value", _AWKWARD)
def test_awkward_strings_are_written_as_lxml_writes_them(value):
    timeline = Timeline(
        gestures=(Gesture("nod", "up-down", start=0.1, duration=0.5, amplitude=2.0, delta=0.05),),
        duration=1.0,
        meta={value or "empty": value},
    )
    words = [
        XmlWord(value, 0.0, 0.2, char_start=0, char_end=len(value)),
        XmlWord("w", 0.2, 0.4, anchor=0.25, features={"pos": value, "given": "no"}),
    ]
    text = f"{value} w"
    assert _written(timeline, words, text) == _reference(timeline, words, text)


def test_documents_without_some_parts_are_written_as_lxml_writes_them(rng):
    gestures = tuple(
        Gesture(
            "nod",
            "left-right",
            start=float(s),
            duration=0.6,
            amplitude=float(a),
            delta=0.0,
            cycles=int(c),
            decay=0.25 if c > 1 else 0.0,
        )
        for s, a, c in zip(rng.uniform(0, 5, 4), rng.uniform(0, 9, 4), [1, 2, 1, 3], strict=True)
    )
    for timeline, words, text in [
        (Timeline(gestures=(), duration=0.0), None, None),
        (Timeline(gestures=(), duration=2.0), [], None),
        (Timeline(gestures=gestures, duration=6.0), None, ""),
        (Timeline(gestures=gestures, duration=6.0, meta={"b": "2", "a": "1"}), [], "x"),
    ]:
        assert _written(timeline, words, text) == _reference(timeline, words, text)


@pytest.mark.parametrize("bad", ["nul\x00", "bell\x07", "esc\x1b"])
def test_control_characters_are_refused_with_the_same_error(bad):
    timeline = Timeline(gestures=(), duration=1.0)
    for words, text in [([XmlWord(bad, 0.0, 0.1)], None), (None, bad)]:
        with pytest.raises(ParameterError, match="remove control characters"):
            _written(timeline, words, text)


def test_many_random_words_match(rng):
    letters = np.array(list("abc &<>\"'é\t\n"))
    words = [
        XmlWord(
            "".join(rng.choice(letters, size=int(rng.integers(1, 6)))), float(t), float(t) + 0.1
        )
        for t in np.sort(rng.uniform(0, 10, 50))
    ]
    timeline = Timeline(gestures=(), duration=11.0)
    assert _written(timeline, words, "text") == _reference(timeline, words, "text")


def test_writing_imports_no_lxml():
    import subprocess
    import sys

    code = (
        "import io, sys\n"
        "from huge.gesture_xml import XmlWord, write_timeline\n"
        "from huge.gestures import Gesture, Timeline\n"
        "nod = Gesture('nod', 'up-down', start=0.1, duration=0.5, amplitude=2.0, delta=0.0)\n"
        "write_timeline(Timeline(gestures=(nod,), duration=1.0), io.BytesIO(), text='a b')\n"
        "print('lxml' in sys.modules)"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert run.stdout.strip() == "False"
