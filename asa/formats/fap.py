"""MPEG-4 FAP file (as Xface and Greta read it): head pitch, yaw and roll as FAPs 48, 49, 50.

Layout (text, one frame = two lines)::

    2.1 asa 25 3
    0 0 ... 0 1 1 1 0 ... 0          <- mask: 68 integers, 1 for FAPs 48, 49, 50
    0 -8727 0 0                      <- frame index, then the values of the masked FAPs
    ...

The header is ``<version> <name> <fps> <number of frames>``; the name has no spaces.
Values are integers in the MPEG-4 angle unit (AU) of 1e-5 rad. MPEG-4's positive
directions (ISO/IEC 14496-2, FAP table) are: FAP 48 head_pitch *down*, FAP 49 head_yaw
*left*, FAP 50 head_roll *right*, all from the speaker's point of view. Our convention
(:mod:`huge.gestures`) is pitch positive = nose up, yaw positive = to the speaker's left,
roll positive = tilt to the speaker's left, so::

    FAP48 = round(-pitch_rad * 1e5)
    FAP49 = round(+yaw_rad * 1e5)
    FAP50 = round(-roll_rad * 1e5)

Xface reads the frame rate as a number and truncates it to an integer, so write whole
frame rates (25, 30) for Xface.

Face (``--face``; without it the file is exactly the head-only one above). The mask then sets
exactly the FAPs written: eyelids 19-22, eyeballs 23-26, eyebrows 31-36 and the head 48-50,
values in mask order. Each FAP is in its own FAP unit (FAPU, ISO/IEC 14496-2 Annex C): the
eyelids in IRISD = IRISD0/1024 (the iris diameter of the neutral face), the eyebrows in
ENS = ENS0/1024 (the eye-nose separation), the eyeballs in AU = 1e-5 rad like the head.

- Blink (closure ``b``): the neutral face has the lids tangent to the iris, so a closed eye
  has the lids meeting after covering one iris diameter, 1024 IRISD between them; the upper
  lid does most of it (:data:`UPPER_LID_SHARE`). FAP 19/20 close_t_l/r_eyelid (positive
  down) = ``round(1024 b UPPER_LID_SHARE)``, FAP 21/22 close_b_l/r_eyelid (positive up) =
  ``round(1024 b (1 - UPPER_LID_SHARE))``.
- Gaze: FAP 23/24 yaw_l/r_eyeball (positive to the left) = ``round(+gaze_yaw_rad 1e5)``,
  FAP 25/26 pitch_l/r_eyeball (positive down) = ``round(-gaze_pitch_rad 1e5)``.
- Brows: FAP 31/32 raise_l/r_i_eyebrow, 33/34 ..._m_..., 35/36 ..._o_... (positive up) =
  ``round(raise * R - frown * F)`` ENS with the inner/middle/outer full-scale values of
  :data:`BROW_ENS` (a full AU1+2 raise lifts the whole brow, a full AU4 frown lowers mostly
  its inner end); these scales are our choice, about a third of ENS0 for a full raise.

Mouth (tracks with the channels of :mod:`asa.lipsync`; see :data:`MOUTH_FAPS`): FAP 1
(``viseme``) carries four values in the order of its bitstream syntax (ISO/IEC 14496-2,
``viseme()``): ``viseme_select1 viseme_select2 viseme_blend viseme_def``, the two strongest
of the 15 MPEG-4 visemes in the frame and the share of the first out of 63
(``blend = round(63 * w1 / (w1 + w2))``; the standard blends
``(v1 * blend + v2 * (63 - blend)) / 63``), ``viseme_def`` 0. The low-level lip FAPs follow,
each the weight of a mouth channel times a full scale in its FAP unit (MNS: mouth-nose
separation / 1024, MW: mouth width / 1024): FAP 3 ``open_jaw`` (down), FAP 5
``raise_b_midlip`` (the lower lip raised back to the upper one by as much as the jaw opened,
times ``mouth_close``: a closure that holds whatever the jaw does), FAPs 6/7
``stretch_l/r_cornerlip`` (out: stretch and half the smile, in: pucker), FAPs 12/13
``raise_l/r_cornerlip`` (smile) and FAPs 16/17 ``push_b/t_lip`` (forward: pucker and half
the funnel). These are the FAPs MPEG-4 gives the lips; values are masked in only when the
tracks hold a mouth, so head-only tracks write FAPs 48-50 alone.
"""

from __future__ import annotations

import math
import re
from typing import IO, Any

import numpy as np

from asa.errors import FormatError
from asa.formats._common import check_options, integer_columns, table_blocks
from asa.script import Script

__all__ = [
    "BROW_ENS",
    "FACE_FAPS",
    "FAPS",
    "FAP_COUNT",
    "MOUTH_FAPS",
    "UPPER_LID_SHARE",
    "VERSION",
    "face_values",
    "mouth_values",
    "write",
]

#: Number of FAPs in a mask line (2 high-level + 66 low-level).
FAP_COUNT = 68
#: FAP number, our channel and the sign that turns our convention into MPEG-4's.
FAPS: tuple[tuple[int, str, int], ...] = ((48, "pitch", -1), (49, "yaw", 1), (50, "roll", -1))
#: IRISD units between open and closed lids, and the share of it the upper lid moves.
LID_TRAVEL = 1024
UPPER_LID_SHARE = 0.8
#: ENS units of a full brow raise and of a full frown, for the inner, middle and outer brow.
BROW_ENS: dict[str, tuple[float, float]] = {
    "inner": (320.0, 200.0),
    "middle": (320.0, 140.0),
    "outer": (280.0, 60.0),
}
#: The face FAPs written with the face channels, in mask order.
FACE_FAPS: tuple[int, ...] = (19, 20, 21, 22, 23, 24, 25, 26, 31, 32, 33, 34, 35, 36)
#: The version field of the header.
VERSION = "2.1"

#: Low-level mouth FAPs: number, name, and full scale (FAP units at weight 1).
MOUTH_FAPS: tuple[tuple[int, str, float], ...] = (
    (3, "open_jaw", 900.0),
    (5, "raise_b_midlip", 900.0),
    (6, "stretch_l_cornerlip", 250.0),
    (7, "stretch_r_cornerlip", 250.0),
    (12, "raise_l_cornerlip", 200.0),
    (13, "raise_r_cornerlip", 200.0),
    (16, "push_b_lip", 250.0),
    (17, "push_t_lip", 250.0),
)

_UNITS_PER_DEGREE = math.pi / 180.0 * 1e5
_NAME = re.compile(r"^\S+$")


def _fps(fps: float) -> str:
    return str(int(fps)) if float(fps).is_integer() else f"{fps:g}"


def face_values(tracks) -> np.ndarray:
    """FAPs 19-26 and 31-36 per frame in their FAPUs (unrounded), shape (n_frames, 14).

    Parameters
    ----------
    tracks : huge.tracks.Tracks
        With the face channels (``blink``, ``brow_raise``, ``frown``, ``gaze_yaw``,
        ``gaze_pitch``).
    """
    c = tracks.channels
    upper = LID_TRAVEL * UPPER_LID_SHARE * c["blink"]
    lower = LID_TRAVEL * (1 - UPPER_LID_SHARE) * c["blink"]
    yaw = c["gaze_yaw"] * _UNITS_PER_DEGREE
    pitch = -c["gaze_pitch"] * _UNITS_PER_DEGREE
    brows = [
        raise_ens * c["brow_raise"] - frown_ens * c["frown"]
        for raise_ens, frown_ens in BROW_ENS.values()
    ]
    # Left and right alike: 19/20, 21/22, 23/24, 25/26, 31/32, 33/34, 35/36.
    columns = [upper, lower, yaw, pitch, *brows]
    return np.stack([col for col in columns for _ in (0, 1)], axis=1)


def write(script: Script, stream: IO[bytes], **options: Any) -> None:
    """Write the head tracks as an MPEG-4 FAP file.

    Options
    -------
    name : str
        The header's sequence name, without whitespace (default ``"asa"``).
    """
    opts = check_options("fap", options, {"name": "asa"})
    name = str(opts["name"])
    if not _NAME.match(name):
        raise FormatError(f"FAP sequence name {name!r} must be one word without spaces")
    tracks = script.tracks
    face = "blink" in tracks.channels
    masked = {number for number, _, _ in FAPS} | (set(FACE_FAPS) if face else set())
    mouth = _mouth_columns(tracks)
    if mouth is not None:
        masked |= {1, *(number for number, _, _ in MOUTH_FAPS)}
    mask = " ".join("1" if n in masked else "0" for n in range(1, FAP_COUNT + 1))
    head = np.stack(
        [sign * tracks.channels[channel] * _UNITS_PER_DEGREE for _, channel, sign in FAPS],
        axis=1,
    )
    values = np.hstack([face_values(tracks), head]) if face else head
    header = f"{VERSION} {name} {_fps(tracks.fps)} {tracks.n_frames}".encode("ascii")
    # np.rint rounds half to even, as round() does, on the same float64 values.
    units = np.rint(values).astype(np.int64)
    # Every frame is its mask line, then its values: the mask opens each row of the table.
    # Mask order: the mouth's FAPs 1-17 come before the face's and the head's.
    columns = [np.arange(tracks.n_frames), *(mouth or []), *units.T]
    # Left and right FAPs mostly hold the same values: such a column is formatted once and
    # given to the table twice (it copies the text).
    unique = [i for i, c in enumerate(columns) if i == 0 or not np.array_equal(c, columns[i - 1])]
    made = dict(zip(unique, integer_columns([columns[i] for i in unique]), strict=True))
    texts = []
    for i in range(len(columns)):
        texts.append(made[i] if i in made else texts[-1])
    # The table holds the values only, a line each: its padding is dropped from them alone,
    # and each line end becomes the mask line before the next frame's values (one replace
    # pass over a block, where the mask would otherwise go through the padding's deletion).
    fields: list[np.ndarray | bytes] = [texts[0]]
    for text in texts[1:]:
        fields += [b" ", text]
    fields.append(b"\n")
    stream.write(header)
    opening = b"\n" + mask.encode("ascii") + b"\n"
    for block in table_blocks(fields, tracks.n_frames):
        # Values never hold a line end: every one in a block ends a frame's values.
        lines = block.replace(b"\n", opening)
        stream.write(opening)
        # The block's own new text, handed on read-only (uncopied by RenderedOutput).
        stream.write(memoryview(lines)[: -len(opening)].toreadonly())
    stream.write(b"\n")


def mouth_values(tracks) -> list[str] | None:
    """Per frame, the values of FAP 1 and :data:`MOUTH_FAPS` as written; None without a mouth.

    Parameters
    ----------
    tracks : huge.tracks.Tracks
        With the mouth channels and viseme weights of :mod:`asa.lipsync` (weights 0-1).

    Returns
    -------
    list of str or None
        One line piece per frame: ``select1 select2 blend 0`` then the FAPs 3 ... 17 as
        integers in their units.
    """
    columns = _mouth_columns(tracks)
    if columns is None:
        return None
    return [" ".join(map(str, row)) for row in np.stack(columns, axis=1).tolist()]


def _two_strongest(weights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per row, the columns of the largest and the second largest weight; ties go to the
    lower column (as the first two of a stable sort, descending)."""
    rows = np.arange(len(weights))
    first = np.argmax(weights, axis=1)  # the first of equal maxima
    rest = weights.astype(float, copy=True)
    rest[rows, first] = -np.inf
    return first, np.argmax(rest, axis=1)


def _mouth_columns(tracks) -> list[np.ndarray] | None:
    """The integers of :func:`mouth_values`, column by column (12 arrays of n_frames)."""
    from asa.lipsync import VISEME_CHANNELS, has_mouth

    if not has_mouth(tracks) or not all(c in tracks.channels for c in VISEME_CHANNELS):
        return None
    ch = tracks.channels
    weights = np.stack([ch[c] for c in VISEME_CHANNELS], axis=1)
    first, second = _two_strongest(weights)
    rows = np.arange(len(weights))
    w1, w2 = weights[rows, first], weights[rows, second]
    blend = np.round(63 * w1 / np.maximum(w1 + w2, 1e-12)).astype(int)
    jaw = ch["jaw_open"] * MOUTH_FAPS[0][2]
    smile, stretch, pucker = ch["mouth_smile"], ch["mouth_stretch"], ch["lips_pucker"]
    corners = (stretch + 0.5 * smile - 0.6 * pucker) * MOUTH_FAPS[2][2]
    raise_corners = smile * MOUTH_FAPS[4][2]
    push = np.minimum(1.0, pucker + 0.5 * ch["lips_funnel"]) * MOUTH_FAPS[6][2]
    low = np.stack(
        [jaw, jaw * ch["mouth_close"], corners, corners, raise_corners, raise_corners, push, push],
        axis=1,
    )
    low = np.round(low).astype(int) + 0  # + 0 keeps -0 out of the text
    return [first, second, blend, np.zeros_like(blend), *low.T]
