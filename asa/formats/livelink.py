"""Live Link Face CSV: the take layout Epic's Live Link Face app records (Unreal MetaHuman).

Columns, by name: ``Timecode``, ``BlendShapeCount`` (61; spelled as the app writes it, a take
it recorded begins ``Timecode,BlendShapeCount,EyeBlinkLeft``), the 52 ARKit blend shapes in the
app's order (``EyeBlinkLeft`` ... ``TongueOut``), then ``HeadYaw, HeadPitch, HeadRoll`` and
``LeftEyeYaw, LeftEyePitch, LeftEyeRoll, RightEyeYaw, RightEyePitch, RightEyeRoll``.
Without the face layer we move only the head: the blend shapes and eyes are 0. With it
(``--face``, :data:`FACE_SHAPES`): ``BrowInnerUp``, ``BrowOuterUpLeft`` and
``BrowOuterUpRight`` take ``brow_raise`` (AU1+2 lift the inner and outer brow), ``BrowDownLeft``
and ``BrowDownRight`` take ``frown``, ``EyeBlinkLeft`` and ``EyeBlinkRight`` take ``blink``
(all 0-1, as ARKit's coefficients), and both eyes' yaw and pitch columns take ``gaze_yaw``
and ``gaze_pitch`` in radians with the head's signs; eye roll stays 0.

- Frames are written at 60 per second by default, the rate the app records: importers such
  as Faceit turn the ``FF`` field into time by dividing by a recorded frame rate that
  defaults to 60, so a take at another rate plays with sawtooth timing unless the importer's
  frame rate is set to it. The head tracks are resampled (linear interpolation) to the rate;
  the ``fps`` option (``--fps``) writes another rate, which the importer must then be told.
- ``Timecode`` is written as the app writes it, ``HH:MM:SS:FF.mmm``: frames ``FF`` counted at
  the timecode rate (the fps rounded to a whole number) and the sub-frame fraction in
  thousandths, starting at ``00:00:00:00.000``.
- Numbers: the blend shapes' 0-1 weights with six decimals (``0.094158``); every angle
  (head and eyes) in nine bytes whatever its sign (below 10 radians), six decimals and, after
  those of a number that is not negative, a padding ``0`` (``-0.040386``, ``0.0403860``;
  :func:`angle_text`). The precision is six decimals for both; the fixed width lets a take
  go out without a pass that deletes padding (0.2 ms of every megabyte of the take). A
  column that nothing moves in the take (a shape no channel drives, the eyes' roll, the
  face's columns without the face layer) is ``0.0`` on every row, weight or angle: a third
  less text for a head-and-face take than ``0.000000``, the same value to any reader.
  Unreal's importer of these takes (``ULiveLinkFaceImporterFactory::FactoryCreateText``,
  the LiveLinkFaceImporter plugin) splits each line at the commas and reads every value
  with ``FCString::Atof``, which, as C's ``atof``, takes any number of decimals. The app
  itself writes ten decimals, zeros included (``0.0000000000``, ``-0.1475610286``: takes
  recorded with it in github.com/alexdjulin/LiveLinkFace-CSV-Retarget-For-Motionbuilder,
  ``anim/S07-001.csv``); our six decimals and short zeros read as the same kind of numbers.
- Head rotations are in radians (ARKit gives the face anchor's rotation in radians; readers
  such as importers of these takes treat them as radians). Signs follow our convention
  (:mod:`huge.gestures`): yaw positive = to the speaker's left, pitch positive = nose up,
  roll positive = tilt to the speaker's left. The app's own sign of each angle depends on
  the phone's orientation (importers offer to invert pitch and yaw); flip in the importer if
  your rig turns the wrong way.
- Mouth: tracks with the channels of :mod:`asa.lipsync` fill the ARKit mouth shapes of
  :data:`MOUTH_SHAPES`, each a weighted sum of mouth channels and viseme weights clipped to
  [0, 1] (``JawOpen`` = ``jaw_open``, ``MouthFunnel``, ``MouthPucker``, both
  ``MouthSmile`` and ``MouthStretch`` sides from their channels). ``MouthClose`` is
  ``mouth_close * jaw_open``: ARKit's mouthClose closes the lips *against* the jaw's
  opening, so more than jawOpen would push the lips through each other. The visemes add
  what the six channels lack: the lower lip rolled under the upper teeth for f/v
  (``MouthRollLower``, ``MouthUpperUp``), lips pressed for p/b/m (``MouthPress``), the lower
  lip dropped for open vowels (``MouthLowerDown``). Head-only tracks leave them at 0.
"""

from __future__ import annotations

import math
from typing import IO, Any

import numpy as np

from asa.formats._common import (
    Numbers,
    Resampler,
    check_options,
    integer_chars,
    num,
    number_columns,
    ragged_chars,
    split_rows,
    table_bytes,
    write_table,
)
from asa.script import Script
from asa.settings import check_fps

__all__ = [
    "BLEND_SHAPES",
    "DEFAULT_FPS",
    "EYE_CHANNELS",
    "EYE_COLUMNS",
    "FACE_SHAPES",
    "HEADER",
    "HEAD_COLUMNS",
    "MOUTH_SHAPES",
    "angle_text",
    "frame_values",
    "timecode",
    "write",
]

_WORDS = {8: np.uint64, 4: np.uint32, 2: np.uint16, 1: np.uint8}

#: Frames per second of a take as the Live Link Face app records it.
DEFAULT_FPS = 60.0

#: The 52 ARKit blend shapes in Live Link Face's column order.
BLEND_SHAPES: tuple[str, ...] = (
    "EyeBlinkLeft", "EyeLookDownLeft", "EyeLookInLeft", "EyeLookOutLeft", "EyeLookUpLeft",
    "EyeSquintLeft", "EyeWideLeft", "EyeBlinkRight", "EyeLookDownRight", "EyeLookInRight",
    "EyeLookOutRight", "EyeLookUpRight", "EyeSquintRight", "EyeWideRight", "JawForward",
    "JawRight", "JawLeft", "JawOpen", "MouthClose", "MouthFunnel", "MouthPucker", "MouthRight",
    "MouthLeft", "MouthSmileLeft", "MouthSmileRight", "MouthFrownLeft", "MouthFrownRight",
    "MouthDimpleLeft", "MouthDimpleRight", "MouthStretchLeft", "MouthStretchRight",
    "MouthRollLower", "MouthRollUpper", "MouthShrugLower", "MouthShrugUpper", "MouthPressLeft",
    "MouthPressRight", "MouthLowerDownLeft", "MouthLowerDownRight", "MouthUpperUpLeft",
    "MouthUpperUpRight", "BrowDownLeft", "BrowDownRight", "BrowInnerUp", "BrowOuterUpLeft",
    "BrowOuterUpRight", "CheekPuff", "CheekSquintLeft", "CheekSquintRight", "NoseSneerLeft",
    "NoseSneerRight", "TongueOut",
)  # fmt: skip
#: Head rotation columns and the channel each comes from.
HEAD_COLUMNS: tuple[tuple[str, str], ...] = (
    ("HeadYaw", "yaw"),
    ("HeadPitch", "pitch"),
    ("HeadRoll", "roll"),
)
#: Blend shapes the face channels drive, and the channel of each.
FACE_SHAPES: tuple[tuple[str, str], ...] = (
    ("EyeBlinkLeft", "blink"),
    ("EyeBlinkRight", "blink"),
    ("BrowDownLeft", "frown"),
    ("BrowDownRight", "frown"),
    ("BrowInnerUp", "brow_raise"),
    ("BrowOuterUpLeft", "brow_raise"),
    ("BrowOuterUpRight", "brow_raise"),
)
#: Eye rotation columns the gaze drives, and the channel of each (the rolls stay 0).
EYE_CHANNELS: dict[str, str] = {
    "LeftEyeYaw": "gaze_yaw",
    "LeftEyePitch": "gaze_pitch",
    "RightEyeYaw": "gaze_yaw",
    "RightEyePitch": "gaze_pitch",
}
#: Eye rotation columns (0 without the face layer).
EYE_COLUMNS: tuple[str, ...] = (
    "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll", "RightEyeYaw", "RightEyePitch", "RightEyeRoll",
)  # fmt: skip
#: The full header row.
HEADER: tuple[str, ...] = (
    "Timecode",
    "BlendShapeCount",
    *BLEND_SHAPES,
    *(name for name, _ in HEAD_COLUMNS),
    *EYE_COLUMNS,
)
#: ARKit mouth shape -> ((channel, factor), ...): its weight is the sum, clipped to [0, 1].
MOUTH_SHAPES: dict[str, tuple[tuple[str, float], ...]] = {
    "JawOpen": (("jaw_open", 1.0),),
    "MouthFunnel": (("lips_funnel", 1.0),),
    "MouthPucker": (("lips_pucker", 1.0),),
    "MouthSmileLeft": (("mouth_smile", 1.0),),
    "MouthSmileRight": (("mouth_smile", 1.0),),
    "MouthStretchLeft": (("mouth_stretch", 1.0),),
    "MouthStretchRight": (("mouth_stretch", 1.0),),
    "MouthRollLower": (("viseme_ff", 0.6),),
    "MouthUpperUpLeft": (("viseme_ff", 0.3),),
    "MouthUpperUpRight": (("viseme_ff", 0.3),),
    "MouthPressLeft": (("viseme_pp", 0.4),),
    "MouthPressRight": (("viseme_pp", 0.4),),
    "MouthLowerDownLeft": (("viseme_aa", 0.35), ("viseme_e", 0.2)),
    "MouthLowerDownRight": (("viseme_aa", 0.35), ("viseme_e", 0.2)),
}
_COUNT = len(BLEND_SHAPES) + len(HEAD_COLUMNS) + len(EYE_COLUMNS)
#: The lip-sync channels the mouth shapes are made of.
_MOUTH_CHANNELS = ("mouth_close", *sorted({c for terms in MOUTH_SHAPES.values() for c, _ in terms}))


def timecode(frame: int, *, fps: float) -> str:
    """Timecode ``HH:MM:SS:FF.mmm`` of frame ``frame`` at ``fps`` frames per second.

    ``FF`` counts frames at the whole-number timecode rate ``round(fps)``; ``mmm`` is the
    fraction of a timecode frame, in thousandths (non-zero only for fractional rates).
    """
    rate = max(1, round(fps))
    # Work in thousandths of a timecode frame, so the digits never round up past a field.
    ticks = round(frame / fps * rate * 1000)
    sub = ticks % 1000
    frames_total = ticks // 1000
    ff = frames_total % rate
    seconds_total = frames_total // rate
    hh, rest = divmod(seconds_total, 3600)
    mm, ss = divmod(rest, 60)
    return f"{hh:02d}:{mm:02d}:{ss:02d}:{ff:02d}.{sub:03d}"


def _timecodes(n_frames: int, *, fps: float) -> np.ndarray:
    """:func:`timecode` of frames ``0 .. n_frames - 1`` at once (numpy bytes)."""
    frames = np.arange(n_frames)
    lines = bytes(table_bytes([*_timecode_fields(frames, fps=fps), b"\n"], n_frames))
    return np.array(lines.split(b"\n")[:-1], dtype="S")


def _timecode_fields(frames: np.ndarray, *, fps: float) -> list[np.ndarray | bytes]:
    """:func:`timecode` of ``frames`` (indices) as fields of :func:`table_bytes`."""
    rate = max(1, round(fps))
    # The same float64 operations as timecode(); np.rint rounds half to even as round() does.
    ticks = np.rint(frames / fps * rate * 1000).astype(np.int64)
    if ticks.size and ticks[-1] < 2**31:  # ascending: int32 arithmetic is several times faster
        ticks = ticks.astype(np.int32)
    frames_total, sub = np.divmod(ticks, 1000)
    seconds_total, ff = np.divmod(frames_total, rate)
    hh, rest = np.divmod(seconds_total, 3600)
    mm, ss = np.divmod(rest, 60)
    return [
        integer_chars(hh, digits=2),
        b":",
        integer_chars(mm, digits=2),
        b":",
        integer_chars(ss, digits=2),
        b":",
        integer_chars(ff, digits=2),
        b".",
        integer_chars(sub, digits=3),
    ]


_ZERO = b"0.0"
_RADIANS = math.pi / 180.0  # the constant math.radians multiplies by


def write(script: Script, stream: IO[bytes], **options: Any) -> None:
    """Write the head tracks as a Live Link Face CSV take.

    Options
    -------
    fps : float or None
        Frames per second of the take (default 60, the app's rate; None means 60 too). The
        tracks are resampled to it by linear interpolation over their own span.
    """
    opts = check_options("livelink", options, {"fps": None})
    # The frame rate has one contract, the settings' (a ParameterError outside [1, 1000]).
    fps = DEFAULT_FPS if opts["fps"] is None else check_fps(opts["fps"])
    tracks = script.tracks
    span = (tracks.n_frames - 1) / tracks.fps
    n_frames = math.floor(span * fps + 1e-9) + 1 if tracks.n_frames else 0
    header = ",".join(HEADER).encode("ascii")
    if not n_frames:
        stream.write(header + b"\n")
        return
    take = _Take(tracks)
    stream.write(header + b"\n")
    # A block of frames at a time, from resampling to text: all of it stays in the cache.
    # Blocks of equal size: a last block of a few frames would cost a whole one's calls.
    step = -(-n_frames // -(-n_frames // _FRAMES_PER_BLOCK))
    for begin in range(0, n_frames, step):
        frames = np.arange(begin, min(begin + step, n_frames))
        columns = take.columns(frames / fps)
        # Every column is formatted once (the left and right shapes of a pair share theirs).
        texts = _column_texts(columns)
        fields = [*_timecode_fields(frames, fps=fps), f",{_COUNT}".encode()]
        for name in HEADER[2:]:
            key = _SOURCES.get(name)
            fields += [b",", texts[key] if key in texts else _ZEROS[name]]
        fields.append(b"\n")
        write_table(stream, fields, frames.size)


_FRAMES_PER_BLOCK = 8192


def _column_texts(columns: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The padded rows (:func:`table_bytes`) of every moving column, by source key.

    Weights with six decimals; angles (keys ``angle:...``) as :func:`angle_text` writes them,
    negative or not in nine bytes.
    """
    angles = [key for key in columns if key.startswith("angle:")]
    others = [key for key in columns if not key.startswith("angle:")]
    texts = dict(zip(others, number_columns([columns[k] for k in others], 6), strict=True))
    if angles:
        values = [columns[k] for k in angles]
        chars = _angle_chars(np.concatenate(values))
        texts.update(zip(angles, split_rows(chars, values), strict=True))
    return texts


def _angle_chars(radians: np.ndarray) -> np.ndarray:
    """Padded rows of :func:`angle_text` of every angle (one pass of :class:`Numbers`)."""
    numbers = Numbers(radians, 6)
    if not numbers.layout.plain:  # non-finite or huge: Python writes every one
        return ragged_chars([angle_text(v).encode("ascii") for v in radians.tolist()])
    chars = numbers.chars()
    if not numbers.layout.signs:
        return np.pad(chars, ((0, 0), (0, 1)), constant_values=ord("0"))
    # A signed layout: the sign's byte leads every row, a NUL where the number is not
    # negative; that one drops its NUL and takes the padding zero at its end instead.
    if numbers.layout.digits == 1:
        negative = chars[:, 0] == ord("-")
    else:  # a shorter whole part is NUL-padded after the sign, and a tie Python wrote before it
        negative = (chars == ord("-")).any(axis=1)
    # Row by row as 8-, 4-, 2- and 1-byte words and the last byte: the negative rows as
    # they are, the others one byte to the front with the padding zero after them.
    width = chars.shape[1]
    out = np.empty_like(chars)
    begin = 0
    while begin < width - 1:
        size = next(size for size in _WORDS if size <= width - 1 - begin)
        kind = _WORDS[size]
        kept = chars[:, begin : begin + size].view(kind)[:, 0]
        moved = chars[:, begin + 1 : begin + 1 + size].view(kind)[:, 0]
        out[:, begin : begin + size].view(kind)[:, 0] = np.where(negative, kept, moved)
        begin += size
    out[:, -1] = np.where(negative, chars[:, -1], np.uint8(ord("0")))
    return out


def angle_text(radians: float) -> str:
    """The text of an angle in the take: six decimals (as :func:`asa.formats._common.num`),
    and a padding ``0`` after those of a number that is not negative, so that negative or not
    (and below 10 radians) every angle takes nine bytes.

    What :func:`write` writes for every head and eye angle, one at a time (its definition).
    """
    text = num(radians, 6)
    return text if text.startswith("-") else text + "0"


#: The text of each column where nothing moves it, weight or angle: the shortest text of
#: 0 as a float (Unreal's importer reads it with FCString::Atof as any other value).
_ZEROS = dict.fromkeys(HEADER[2:], _ZERO)


class _Take:
    """The moving columns of the take by source key, read at any times.

    Head angles always; the face's shapes and eye angles with the face channels; the
    mouth's shapes with the lip-sync channels (:func:`_mouth_shapes`).
    """

    def __init__(self, tracks) -> None:
        channels = tracks.channels
        self.face = "blink" in channels
        self.mouth = _has_mouth(channels)
        names = [c for _, c in HEAD_COLUMNS]
        if self.face:
            names += sorted({c for _, c in FACE_SHAPES} | set(EYE_CHANNELS.values()))
        if self.mouth:
            names += sorted(_MOUTH_CHANNELS)
        self.names = names
        # One interpolation for every channel (np.interp's values, bit for bit).
        self.resampler = Resampler(np.stack([channels[c] for c in names]), fps=tracks.fps)

    def columns(self, times: np.ndarray) -> dict[str, np.ndarray]:
        """Values per time of every moving column."""
        resampled = dict(zip(self.names, self.resampler.at(times), strict=True))
        return _moving_columns(resampled, face=self.face, mouth=self.mouth)


def _moving_columns(channels, *, face: bool, mouth: bool) -> dict[str, np.ndarray]:
    # The moving columns by source key (_SOURCES), from channel values at the frames' times.
    columns = {f"angle:{c}": channels[c] * _RADIANS for _, c in HEAD_COLUMNS}
    if face:
        columns.update({f"weight:{c}": channels[c] for _, c in FACE_SHAPES})
        eyes = {f"angle:{c}": channels[c] * _RADIANS for c in EYE_CHANNELS.values()}
        columns.update(eyes)
    if mouth:
        for name, values in _mouth_shapes(channels).items():
            columns[_mouth_key(name)] = values
    return columns


def _has_mouth(channels) -> bool:
    return all(c in channels for c in _MOUTH_CHANNELS)


def _mouth_key(shape: str) -> str:
    # Shapes with the same terms (the left and right of a pair) have the same values.
    if shape == "MouthClose":
        return "mouth:close"
    return "mouth:" + repr(MOUTH_SHAPES[shape])


#: Column name -> the key of its values in _columns (absent: always 0).
_SOURCES: dict[str, str] = {
    **{name: f"angle:{c}" for name, c in HEAD_COLUMNS},
    **{name: f"angle:{c}" for name, c in EYE_CHANNELS.items()},
    **{name: _mouth_key(name) for name in ("MouthClose", *MOUTH_SHAPES)},
    **{name: f"weight:{c}" for name, c in FACE_SHAPES},
}


def _mouth_shapes(resampled: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The ARKit mouth shapes' weights per frame from the resampled lip-sync channels.

    Shapes of the same terms (the left and right of a pair) share one array.
    """
    made: dict[tuple, np.ndarray] = {}
    shapes = {}
    for name, terms in MOUTH_SHAPES.items():
        if terms not in made:
            # The terms summed in turn; the clip's + 0.0 turns a -0.0 into 0.0 as a zero
            # column to add into would.
            (channel, factor), *rest = terms
            column = factor * resampled[channel]
            for channel, factor in rest:
                column += factor * resampled[channel]
            made[terms] = _clipped(column)
        shapes[name] = made[terms]
    shapes["MouthClose"] = _clipped(resampled["jaw_open"] * resampled["mouth_close"])
    return shapes


def _clipped(weights: np.ndarray) -> np.ndarray:
    """``weights`` (a fresh array) clipped to [0, 1] in place; + 0.0: never "-0.000000"."""
    np.clip(weights, 0.0, 1.0, out=weights)
    weights += 0.0
    return weights


def frame_values(channels) -> np.ndarray:
    """The 61 values of every frame, in the app's order (:data:`HEADER` after ``Timecode``
    and ``BlendShapeCount``), by the same mapping as the CSV rows.

    What Live Link Face sends per frame, and what :mod:`asa.serve.livelink` puts in its UDP
    packets: the 52 blend shapes (face shapes from :data:`FACE_SHAPES`, mouth shapes from
    :data:`MOUTH_SHAPES`, each where the channels are there, else 0), then head yaw, pitch
    and roll and the eyes' angles (gaze) in radians.

    Parameters
    ----------
    channels : mapping of str to ndarray, shape (n_frames,)
        Track channels (:attr:`huge.tracks.Tracks.channels`): degrees and 0-1 weights.

    Returns
    -------
    ndarray of float, shape (n_frames, 61)
    """
    given = {name: np.asarray(values, dtype=float) for name, values in channels.items()}
    columns = _moving_columns(given, face="blink" in given, mouth=_has_mouth(given))
    values = np.zeros((len(given["pitch"]), _COUNT))
    for k, name in enumerate(HEADER[2:]):
        key = _SOURCES.get(name)
        if key in columns:
            values[:, k] = columns[key]
    return values
