"""Random bytes fed to every reader of asa: only asa's and huge's own errors come out.

Each reader gets purely random bytes and mutations of a valid file (truncated, with bytes
flipped or spliced in, brackets repeated), which reach deeper into the parsers than noise
does. Anything else escaping (a KeyError, a RecursionError, a MemoryError, an OverflowError)
would be a traceback shown to a user. Hypothesis runs derandomized: the same examples on
every run.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from asa.errors import AsaError, ParameterError
from asa.formats import FORMATS
from asa.pipeline import speak
from asa.speech.imported import read_timing
from asa.textinput import check_argument_text, decode_text
from huge.errors import HugeError

from ..conftest import FUZZ, byte_inputs

OWN_ERRORS = (AsaError, HugeError)
TEXT = "No, not tomorrow: today. Really?"


def _samples() -> dict[str, bytes]:
    import io

    script = speak(TEXT, backend="estimate", seed=3)
    samples = {}
    for name in ("json", "bml", "huge"):
        stream = io.BytesIO()
        FORMATS[name].writer(script, stream)
        samples[name] = stream.getvalue()
    words = list(script.speech.words)
    samples["polly"] = b"".join(
        (
            f'{{"time":{round(w.start * 1000)},"type":"word","start":{w.char_start},'
            f'"end":{w.char_end},"value":"{w.text}"}}\n'
        ).encode()
        for w in words
    )
    gentle_words = [
        {
            "word": w.text,
            "case": "success",
            "start": w.start,
            "end": w.end,
            "phones": [{"phone": "ah_I", "duration": w.end - w.start}],
        }
        for w in words
    ]
    samples["gentle"] = json.dumps({"transcript": TEXT, "words": gentle_words}).encode()
    intervals = "".join(
        f"        intervals [{i + 1}]:\n            xmin = {w.start}\n            xmax = {w.end}\n"
        f'            text = "{w.text}"\n'
        for i, w in enumerate(words)
    )
    samples["textgrid"] = (
        'File type = "ooTextFile"\nObject class = "TextGrid"\n\nxmin = 0\n'
        f"xmax = {script.speech.duration}\ntiers? <exists>\nsize = 1\nitem []:\n"
        '    item [1]:\n        class = "IntervalTier"\n        name = "words"\n'
        f"        xmin = 0\n        xmax = {script.speech.duration}\n"
        f"        intervals: size = {len(words)}\n{intervals}"
    ).encode()
    return samples


SAMPLES = _samples()


@pytest.mark.parametrize("name", ["polly", "gentle", "textgrid"])
def test_the_unmutated_timing_samples_are_read(tmp_path, name):
    path = tmp_path / f"timing.{name}"
    path.write_bytes(SAMPLES[name])
    assert [w.text for w in read_timing(TEXT, path).words] == [
        w.text for w in speak(TEXT, backend="estimate").speech.words
    ]


@pytest.mark.parametrize("name", ["json", "bml", "huge"])
def test_the_unmutated_script_samples_are_read(name):
    script = FORMATS[name].reader(SAMPLES[name], source="sample", fps=25.0)
    assert len(script.timeline) > 0


def _inputs(name: str):
    return byte_inputs(SAMPLES[name])


def _assert_own_errors_only(call) -> None:
    try:
        call()
    except OWN_ERRORS:
        pass


@pytest.mark.slow
@pytest.mark.parametrize("name", ["json", "bml", "huge"])
def test_script_readers_raise_only_their_own_errors(name):
    reader = FORMATS[name].reader

    @FUZZ
    @given(data=_inputs(name))
    def check(data):
        _assert_own_errors_only(lambda: reader(data, source="fuzz", fps=25.0))

    check()


@pytest.mark.slow
@pytest.mark.parametrize("name", ["polly", "gentle", "textgrid"])
def test_timing_readers_raise_only_their_own_errors(name):
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / f"timing.{name}"

        @FUZZ
        @given(data=_inputs(name))
        def check(data):
            path.write_bytes(data)
            _assert_own_errors_only(lambda: read_timing(TEXT, path))

        check()


@FUZZ
@given(data=st.binary(max_size=300))
def test_text_decoding_raises_only_its_own_errors(data):
    try:
        text = decode_text(data, source="fuzz")
    except OWN_ERRORS:
        return
    assert isinstance(text, str)
    # What Python's argv decoding would make of the same bytes is refused or kept whole.
    argument = os.fsdecode(data) if b"\x00" not in data else ""
    try:
        assert check_argument_text(argument) == argument
    except OWN_ERRORS:
        pass


@FUZZ
@given(
    data=st.one_of(
        st.binary(max_size=60),
        st.binary(max_size=60).map(lambda tail: b"\xef\xbb\xbf" + tail),
        st.text(max_size=30).map(lambda text: ("\ufeff" + text).encode("utf-8")),
    )
)
def test_text_decoding_is_the_utf_8_sig_codec(data):
    # decode_text drops the byte-order mark itself (the codec is not loaded before a
    # speech starts); text and error offsets must be the codec's.
    try:
        expected = data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        with pytest.raises(ParameterError, match=f"bad byte at offset {error.start}\\)"):
            decode_text(data, source="fuzz")
    else:
        assert decode_text(data, source="fuzz") == expected
