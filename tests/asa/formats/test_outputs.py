"""write_outputs' in-memory rendering: the pieces a writer hands over, kept uncopied."""

from __future__ import annotations

import io
import os
import stat

import numpy as np
import pytest

from asa.commands._outputs import RenderedOutput, plan_output, render_output, write_outputs
from asa.errors import FormatError
from asa.formats import FORMATS
from huge.atomic import is_temporary_name


def test_bytes_and_read_only_views_are_kept_as_they_are():
    rendered = RenderedOutput()
    data = b"header"
    samples = np.arange(4, dtype="<i2")
    samples.flags.writeable = False
    assert rendered.write(data) == 6
    assert rendered.write(memoryview(samples)) == 8
    assert rendered.pieces[0] is data
    assert np.shares_memory(np.frombuffer(rendered.pieces[1], dtype="<i2"), samples)
    assert rendered.size == 14
    assert rendered.getvalue() == data + samples.tobytes()


def test_a_buffer_its_writer_may_change_is_copied():
    rendered = RenderedOutput()
    block = bytearray(b"first")
    writable = np.frombuffer(bytearray(b"view"), dtype=np.uint8)
    rendered.write(block)
    rendered.write(memoryview(writable))
    block[:] = b"xxxxx"  # a writer reusing its buffer does not change what was written
    writable[:] = 0
    assert rendered.getvalue() == b"firstview"


def test_empty_writes_keep_no_piece_and_a_strided_view_is_copied_in_order():
    rendered = RenderedOutput()
    rendered.write(b"")
    every_other = memoryview(np.arange(6, dtype=np.uint8))[::2].toreadonly()
    rendered.write(every_other)
    assert rendered.pieces == [bytes([0, 2, 4])]


@pytest.mark.parametrize("name", sorted(FORMATS))
def test_every_format_renders_the_bytes_it_writes_to_a_bytesio(script, name):
    expected = io.BytesIO()
    FORMATS[name].writer(script, expected)
    output = plan_output("-", format=name)
    assert render_output(script, output).getvalue() == expected.getvalue()


def test_the_wav_samples_are_not_copied_and_stay_writeable(script, tmp_path):
    rendered = render_output(script, plan_output(str(tmp_path / "x.wav"), format=None))
    audio = script.speech.audio
    assert any(
        np.shares_memory(np.frombuffer(piece, dtype=np.uint8), audio) for piece in rendered.pieces
    )
    assert audio.flags.writeable  # the script's own array is left as it was


def test_write_outputs_writes_every_piece_and_leaves_no_temporary(script, tmp_path):
    names = ["a.json", "b.bml", "c.wav", "d.livelink.csv"]
    outputs = [plan_output(str(tmp_path / n), format=None) for n in names]
    write_outputs(script, outputs)
    for name, output in zip(names, outputs, strict=True):
        expected = io.BytesIO()
        FORMATS[output.format].writer(script, expected)
        assert (tmp_path / name).read_bytes() == expected.getvalue()
    assert not [p for p in os.listdir(tmp_path) if is_temporary_name(p)]


def test_new_files_get_the_mode_a_plain_open_gives(script, tmp_path):
    mask = os.umask(0o027)
    try:
        write_outputs(script, [plan_output(str(tmp_path / "x.json"), format=None)])
    finally:
        os.umask(mask)
    assert stat.S_IMODE((tmp_path / "x.json").stat().st_mode) == 0o640


def test_a_refusing_writer_touches_no_file(script, tmp_path):
    import dataclasses

    silent = dataclasses.replace(script, speech=dataclasses.replace(script.speech, audio=None))
    outputs = [plan_output(str(tmp_path / n), format=None) for n in ("a.json", "b.wav")]
    with pytest.raises(FormatError):
        write_outputs(silent, outputs)
    assert os.listdir(tmp_path) == []
