"""The SSML writer's template writes what lxml writes for the same document."""

from __future__ import annotations

import io
import subprocess
import sys
from dataclasses import replace

import pytest
from lxml import etree

from asa.errors import FormatError
from asa.formats import FORMATS
from asa.speech.types import Speech

from ..conftest import timed_words


def _written(script, **options) -> bytes:
    stream = io.BytesIO()
    FORMATS["ssml"].writer(script, stream, **options)
    return stream.getvalue()


def _as_lxml_writes_it(data: bytes) -> bytes:
    root = etree.fromstring(data)
    if root.text is None and not len(root):
        root.text = ""  # the parser keeps no empty text; the writer always gives one
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8") + b"\n"


@pytest.mark.parametrize(
    "value", ["a & b", "<x>", 'say "hi"', "cr\rlf", "two\nlines", "é 中 🙂", "\u00a0", ""]
)
def test_awkward_text_and_language_are_escaped_as_lxml_escapes_them(script, value):
    text = f"{value} Hello & <world>{value}"
    words = timed_words(text, (("Hello", 0.1, 0.4), ("world", 0.45, 0.9)))
    odd = replace(script, speech=replace(script.speech, text=text, words=words))
    data = _written(odd, lang=value or "en")
    assert _as_lxml_writes_it(data) == data


def test_a_speech_without_words_or_text_is_written_as_lxml_writes_it(script):
    for text in ("", "Only text."):
        empty = Speech(text=text, words=(), duration=1.0, backend="fixture")
        data = _written(replace(script, speech=empty))
        assert _as_lxml_writes_it(data) == data


@pytest.mark.parametrize("bad", ["bell\x07", "nul\x00"])
def test_control_characters_are_refused(script, bad):
    with pytest.raises(FormatError, match="cannot write SSML"):
        _written(script, lang=bad)
    odd = replace(script, speech=replace(script.speech, text=script.speech.text + bad))
    with pytest.raises(FormatError, match="cannot write SSML"):
        _written(odd)


def test_writing_ssml_imports_no_lxml():
    code = (
        "import io, sys\n"
        "from tests.asa.formats.conftest import build_script\n"
        "from asa.formats import FORMATS\n"
        "FORMATS['ssml'].writer(build_script(), io.BytesIO())\n"
        "print('lxml' in sys.modules)"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    )
    assert result.stdout.strip() == "False"
