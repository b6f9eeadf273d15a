"""CSV and Live Link Face CSV parsed with the csv module, columns checked by name; WAV."""

from __future__ import annotations

import csv
import io
import math
import re
import wave

import numpy as np
import pytest

from asa.errors import FormatError
from asa.formats import FORMATS, write_script
from asa.formats.livelink import BLEND_SHAPES, timecode


def _text(script, name) -> str:
    stream = io.BytesIO()
    FORMATS[name].writer(script, stream)
    return stream.getvalue().decode("ascii")


def test_csv_columns_by_name(script):
    rows = list(csv.DictReader(io.StringIO(_text(script, "csv"))))
    assert list(rows[0]) == ["time", "pitch", "yaw", "roll"]
    assert len(rows) == script.tracks.n_frames
    for i, row in enumerate(rows):
        assert float(row["time"]) == pytest.approx(i / 25.0, abs=1e-9)
        for channel in ("pitch", "yaw", "roll"):
            assert float(row[channel]) == pytest.approx(
                script.tracks.channels[channel][i], abs=5e-5
            )


def _livelink(script, **options) -> list[dict]:
    stream = io.BytesIO()
    FORMATS["livelink"].writer(script, stream, **options)
    return list(csv.DictReader(io.StringIO(stream.getvalue().decode("ascii"))))


def test_livelink_columns_by_name(script):
    reader = csv.DictReader(io.StringIO(_text(script, "livelink")))
    header = reader.fieldnames
    # As the app writes it (capital S; before issue 17 we wrote "Blendshape"): importers look
    # columns up by name.
    assert header[:2] == ["Timecode", "BlendShapeCount"]
    assert header[2:54] == list(BLEND_SHAPES)
    assert len(BLEND_SHAPES) == 52 and len(set(BLEND_SHAPES)) == 52
    assert header[54:] == [
        "HeadYaw", "HeadPitch", "HeadRoll",
        "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll",
        "RightEyeYaw", "RightEyePitch", "RightEyeRoll",
    ]  # fmt: skip


def test_livelink_is_written_at_60_fps_by_default(script):
    # Importers (Faceit) divide the frame field by a recorded rate that defaults to 60.
    rows = _livelink(script)
    tracks = script.tracks
    span = (tracks.n_frames - 1) / tracks.fps
    assert len(rows) == int(span * 60 + 1e-9) + 1
    source = np.arange(tracks.n_frames) / tracks.fps
    for i, row in enumerate(rows):
        assert row["BlendShapeCount"] == "61"
        assert re.fullmatch(r"\d\d:\d\d:\d\d:\d\d\.\d\d\d", row["Timecode"])
        for column, channel in (("HeadYaw", "yaw"), ("HeadPitch", "pitch"), ("HeadRoll", "roll")):
            expected = math.radians(np.interp(i / 60, source, tracks.channels[channel]))
            assert float(row[column]) == pytest.approx(expected, abs=6e-7)
        assert all(float(row[name]) == 0.0 for name in BLEND_SHAPES)
    assert rows[0]["Timecode"] == "00:00:00:00.000"
    assert rows[59]["Timecode"] == "00:00:00:59.000"
    assert rows[60]["Timecode"] == "00:00:01:00.000"


def test_livelink_at_the_track_rate_keeps_the_frames(script):
    rows = _livelink(script, fps=25.0)
    assert len(rows) == script.tracks.n_frames
    for i, row in enumerate(rows):
        expected = math.radians(script.tracks.channels["pitch"][i])
        assert float(row["HeadPitch"]) == pytest.approx(expected, abs=6e-7)
    assert rows[25]["Timecode"] == "00:00:01:00.000"
    assert rows[26]["Timecode"] == "00:00:01:01.000"


@pytest.mark.parametrize(
    ("frame", "fps", "expected"),
    [
        (0, 60.0, "00:00:00:00.000"),
        (59, 60.0, "00:00:00:59.000"),
        (60 * 3661 + 7, 60.0, "01:01:01:07.000"),
        (1, 29.97, "00:00:00:01.001"),  # timecode rate 30: 1/29.97 s is 1.001 frames
        (2997, 29.97, "00:01:40:00.000"),
    ],
)
def test_timecode(frame, fps, expected):
    assert timecode(frame, fps=fps) == expected


def test_wav_round_trips_the_samples(script, tmp_path):
    path = tmp_path / "speech.wav"
    write_script(script, path)
    with wave.open(str(path), "rb") as audio:
        assert (audio.getnchannels(), audio.getsampwidth()) == (1, 2)
        assert audio.getframerate() == script.speech.sample_rate
        samples = np.frombuffer(audio.readframes(audio.getnframes()), dtype="<i2")
    np.testing.assert_array_equal(samples, script.speech.audio)


def test_wav_without_audio_is_an_error(script, tmp_path):
    from dataclasses import replace

    silent = replace(script, speech=replace(script.speech, audio=None, backend="estimate"))
    path = tmp_path / "none.wav"
    with pytest.raises(FormatError, match=r"no audio.*'estimate'"):
        write_script(silent, path)
    assert not path.exists()
    assert list(tmp_path.iterdir()) == []
