"""The BML writer's own serializer writes what lxml writes, escapes and refusals included."""

from __future__ import annotations

import io
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest
from lxml import etree

from asa.errors import FormatError
from asa.formats import FORMATS
from asa.formats.bml import BML_NS
from asa.speech.types import Speech

from ..conftest import timed_words

DIALECTS = ("bml", "smartbody", "greta")


def _written(script, **options) -> bytes:
    stream = io.BytesIO()
    FORMATS["bml"].writer(script, stream, **options)
    return stream.getvalue()


def _as_lxml_writes_it(data: bytes) -> bytes:
    """The document parsed and written again by lxml: its escapes, its empty elements.

    The parser keeps no empty text, so the speech text's holder (``<text>``, or the
    ``<speech>`` itself), which the writer gives a text even when it is empty, gets it back.
    """
    root = etree.fromstring(data)
    for holder in (*root.iter(f"{{{BML_NS}}}text"), *root.iter("speech")):
        if holder.text is None and not len(holder):
            holder.text = ""
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8") + b"\n"


# Markup, quotes, white space attributes escape, non-ASCII of every plane.
_AWKWARD = ['a & b', '<x>', 'say "hi"', "it's", "tab\there", "two\nlines", "cr\rlf", "é 中 🙂",
            "\x7f\x85", ""]  # fmt: skip


@pytest.mark.parametrize("dialect", DIALECTS)
@pytest.mark.parametrize("value", _AWKWARD)
def test_awkward_strings_are_escaped_as_lxml_escapes_them(script, dialect, value):
    text = f"{value} Hello & <world>\r\n"
    words = timed_words(text, (("Hello", 0.1, 0.4), ("world", 0.45, 0.9)))
    speech = replace(script.speech, text=text, words=words)
    odd = replace(script, speech=speech, meta={**script.meta, f"n{value}": value})
    options = {"character": value} if dialect == "bml" else {"ref": value}
    data = _written(odd, dialect=dialect, **options)
    assert _as_lxml_writes_it(data) == data


@pytest.mark.parametrize("dialect", DIALECTS)
def test_documents_with_little_in_them_are_written_as_lxml_writes_them(script, dialect):
    empty = Speech(text="", words=(), duration=3.0, backend="fixture")
    for odd in (
        replace(script, speech=empty),
        replace(script, speech=replace(empty, text="Just text."), meta={}),
        replace(script, speech=empty, timeline=replace(script.timeline, gestures=()), meta={}),
    ):
        data = _written(odd, dialect=dialect)
        assert _as_lxml_writes_it(data) == data


@pytest.mark.parametrize("dialect", DIALECTS)
def test_the_fixture_is_written_as_lxml_writes_it(script, dialect):
    data = _written(script, dialect=dialect)
    assert _as_lxml_writes_it(data) == data


@pytest.mark.parametrize("bad", ["nul\x00", "bell\x07", "esc\x1b", "\ud800"])
def test_strings_lxml_refuses_are_refused(script, bad):
    with pytest.raises(FormatError, match="cannot write BML"):
        _written(script, character=bad)
    with pytest.raises(FormatError, match="cannot write BML"):
        _written(replace(script, speech=replace(script.speech, text=script.speech.text + bad)))


def test_writing_bml_imports_no_lxml():
    code = (
        "import io, sys\n"
        "from tests.asa.formats.conftest import build_script\n"
        "from asa.formats import FORMATS\n"
        "FORMATS['bml'].writer(build_script(), io.BytesIO())\n"
        "print('lxml' in sys.modules)"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd="."
    )
    assert result.stdout.strip() == "False"


def test_optional_bml_attributes_are_written_where_a_value_is_given():
    from asa.formats._common import table_bytes
    from asa.formats.bml import _optional

    values = [None, 0, 12, None, -3, 2**62]
    chars = _optional("word", values)
    lines = bytes(table_bytes([chars, b"\n"], len(values))).decode().split("\n")[:-1]
    assert lines == ["" if v is None else f' word="{v}"' for v in values]


def test_references_to_numbered_syncs_are_those_to_their_ids():
    from asa.formats.bml import _references, _texts_of

    rng = np.random.default_rng(17)
    times = np.sort(np.round(rng.random(120) * 30, 4))
    queries = np.concatenate([rng.random(200) * 32 - 1, times[:40]]).tolist()
    ids = [f"tm{i}" for i in range(times.size)]
    by_prefix = _texts_of(_references("tm", times.tolist(), queries))
    assert by_prefix == _texts_of(_references(ids, times.tolist(), queries))


@pytest.mark.parametrize(
    "text", ["Hello there, world.", "A & b <c> d.", "Café au lait, s'il vous plaît."]
)
def test_text_pieces_are_the_escaped_slices_of_the_text(text):
    from asa.formats._common import table_bytes
    from asa.formats.bml import _text_pieces
    from huge import xmltext

    begins = np.array([0, 2, 6, 6, len(text) - 1])
    ends = np.array([2, 6, 6, len(text), len(text)])
    rows = _text_pieces(text, begins, ends)
    lines = bytes(table_bytes([rows, b"\n"], len(begins))).decode().split("\n")[:-1]
    assert lines == [xmltext.text(text[b:e]) for b, e in zip(begins, ends, strict=True)]
