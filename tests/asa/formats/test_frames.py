"""Formats that write no track frames: their bytes are the same whether tracks were rendered.

``asa speak`` renders no tracks when none of its outputs writes frames (``Format.frames``
False, ``asa.pipeline.speak(frames=False)``); this is what makes that safe.
"""

from __future__ import annotations

import io

import pytest

from asa.errors import FormatError
from asa.formats import FORMATS
from asa.pipeline import speak

TEXT = "Well, I *never* said that. Did you? Ten people came at 3 p.m., and nobody left!"


def _written(script, name: str) -> bytes | str:
    stream = io.BytesIO()
    try:
        FORMATS[name].writer(script, stream)
    except FormatError as error:  # e.g. WAV of a speech without audio: the same error
        return str(error)
    return stream.getvalue()


def test_the_formats_without_frames_are_those_that_hold_no_tracks():
    frameless = {name for name, fmt in FORMATS.items() if not fmt.frames}
    assert frameless == {"huge", "bml", "ssml", "wav", "rhubarb"}


@pytest.mark.parametrize("backend", ["espeak", "estimate"])
@pytest.mark.parametrize(("face", "mouth"), [(True, True), (False, False), (False, True)])
def test_a_script_without_frames_writes_the_same_bytes(backend, face, mouth):
    options = {"backend": backend, "seed": 3, "face": face, "mouth": mouth}
    rendered = speak(TEXT, **options)
    frameless = speak(TEXT, frames=False, **options)
    assert frameless.tracks.n_frames == 0 < rendered.tracks.n_frames
    assert frameless.timeline == rendered.timeline and frameless.meta == rendered.meta
    for name, fmt in FORMATS.items():
        if not fmt.frames:
            assert _written(frameless, name) == _written(rendered, name), name
    # A format with frames does write them (so the flag says something).
    assert _written(frameless, "json") != _written(rendered, "json")
