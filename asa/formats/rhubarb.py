"""Rhubarb Lip Sync's JSON export (``.rhubarb.json``): mouth cues A-H and X over time.

The layout Rhubarb Lip Sync writes with ``--exportFormat json``, so that tools built for it
(its Spine, After Effects, Godot and Unity importers, web players) take our timing as it is::

    {
      "metadata": {
        "soundFile": "take.wav",
        "duration": 2.45
      },
      "mouthCues": [
        { "start": 0.00, "end": 0.05, "value": "X" },
        { "start": 0.05, "end": 0.27, "value": "D" },
        ...
      ]
    }

Times are seconds with two decimals, as Rhubarb writes them; cues are consecutive from 0 to
the duration, neighbours always of different shapes, none shorter than one frame at 25 fps
(:func:`asa.lipsync.rhubarb_cues`). The shapes are Rhubarb's six basic ones (A closed for
P B M, B clenched teeth, C open, D wide open, E rounded, F puckered) and its three extended
ones (G F/V, H L, X idle), so an importer should run with all extended shapes on (Rhubarb's
default). ``soundFile`` is the WAV written beside it (``--wav``), or empty.

:func:`parse` reads such a file back (for tests and for checking another tool's output).
"""

from __future__ import annotations

import json
from typing import IO, Any

import numpy as np

from asa.errors import FormatError
from asa.formats._common import Numbers, check_options, choice_chars, table_bytes
from asa.lipsync import Cue, rhubarb_table
from asa.lipsync.tables import RHUBARB_SHAPES
from asa.script import Script

__all__ = ["parse", "write"]


def _cs(seconds: float) -> int:
    return round(float(seconds) * 100)


def write(script: Script, stream: IO[bytes], **options: Any) -> None:
    """Write the mouth cues of ``script``'s phonemes in Rhubarb's JSON layout.

    Options
    -------
    ref : str or None
        The sound file named in ``metadata.soundFile`` (default: empty).

    Raises
    ------
    FormatError
        The speech has no timed phonemes (word timing alone gives no mouth shapes).
    """
    opts = check_options("rhubarb", options, {"ref": None})
    speech = script.speech
    if not speech.phonemes:
        raise FormatError(
            "cannot write Rhubarb mouth cues: the speech has no timed phonemes; speak the "
            "text with espeak or estimate, or give --timing a TextGrid with a phones tier"
        )
    # Whole centiseconds: a boundary rounds once, and both cues beside it share it.
    # A cue that rounds to nothing is dropped; neighbours of one shape are then joined
    # (cues are consecutive: a dropped cue's rounded start is its neighbours' boundary).
    cues = rhubarb_table(speech)
    starts = np.rint(cues.starts * 100).astype(np.int64)
    ends = np.rint(cues.ends * 100).astype(np.int64)
    kept = np.flatnonzero(ends > starts)
    shapes = list(dict.fromkeys(cues.values))
    index = {shape: code for code, shape in enumerate(shapes)}
    codes = np.fromiter(map(index.__getitem__, cues.values), dtype=np.intp, count=len(cues))
    codes = codes[kept]
    # A run of kept cues of one shape is one cue: from its first start to its last end.
    firsts = np.flatnonzero(np.diff(codes, prepend=-1) != 0)
    lasts = np.append(firsts[1:] - 1, codes.size - 1) if codes.size else firsts
    begins = starts[kept[firsts]] / 100
    finals = ends[kept[lasts]] / 100
    last_end = float(finals[-1]) if finals.size else 0.0
    duration = _cs(max(speech.duration, last_end))
    # One row per cue (f"{start:.2f}", as every number of the table is written).
    rows = table_bytes(
        [
            b'    { "start": ',
            Numbers(begins, 2),
            b', "end": ',
            Numbers(finals, 2),
            b', "value": "',
            choice_chars([shape.encode("ascii") for shape in shapes], codes[firsts]),
            b'" },\n',
        ],
        firsts.size,
    )
    cue_lines = bytes(rows[:-2]).decode("ascii") + "\n" if firsts.size else ""
    sound = json.dumps("" if opts["ref"] is None else str(opts["ref"]), ensure_ascii=False)
    text = (
        "{\n"
        '  "metadata": {\n'
        f'    "soundFile": {sound},\n'
        f'    "duration": {duration / 100:.2f}\n'
        "  },\n"
        '  "mouthCues": [\n' + cue_lines + "  ]\n}\n"
    )
    stream.write(text.encode("utf-8"))


def parse(data: bytes, *, source: str = "<rhubarb>") -> tuple[dict[str, Any], list[Cue]]:
    """Read a Rhubarb JSON export: its metadata and its mouth cues.

    Parameters
    ----------
    data : bytes
        The file's content (UTF-8 JSON).
    source : str
        Name for messages.

    Returns
    -------
    (dict, list of Cue)
        ``metadata`` as it is, and the cues (seconds, shapes A-H or X) in file order.

    Raises
    ------
    FormatError
        Not JSON, no ``mouthCues`` list, a cue without numeric ``start`` <= ``end`` or with
        a value that is no Rhubarb shape.
    """
    try:
        document = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise FormatError(f"{source}: not a Rhubarb JSON file ({error})") from None
    if not isinstance(document, dict) or not isinstance(document.get("mouthCues"), list):
        raise FormatError(f'{source}: no "mouthCues" list; not a Rhubarb JSON export')
    metadata = document.get("metadata", {})
    if not isinstance(metadata, dict):
        raise FormatError(f'{source}: "metadata" must be an object')
    cues = []
    for i, item in enumerate(document["mouthCues"]):
        where = f"{source}: mouthCues[{i}]"
        if not isinstance(item, dict):
            raise FormatError(f"{where}: expected an object with start, end and value")
        start, end, value = item.get("start"), item.get("end"), item.get("value")
        numbers = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (start, end))
        if not numbers or not 0 <= start <= end:
            raise FormatError(f"{where}: needs numbers 0 <= start <= end, got {start!r}, {end!r}")
        if value not in RHUBARB_SHAPES:
            raise FormatError(
                f"{where}: value {value!r} is no Rhubarb shape ({', '.join(RHUBARB_SHAPES)})"
            )
        cues.append(Cue(value, float(start), float(end)))
    return metadata, cues
