"""Step 2: a discrete timeline of mouth shapes (visemes or Rhubarb shapes), frame-safe.

Consecutive phones of one shape become one cue. Then no cue shorter than ``min_duration``
(one frame at 25 fps, 0.04 s) is left standing alone: a short cue is absorbed by its longer
neighbour, except a lip closure (viseme ``PP``, Rhubarb ``A``), which is lengthened to
``min_duration`` instead, taking the time from its longer neighbour, so that every p, b and
m shows its closure for at least one frame. Every cue boundary is therefore a phone boundary,
or one moved by less than ``min_duration``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from asa.lipsync.phones import Phone

__all__ = ["MIN_DURATION", "Cue", "CueTable", "cue_table", "cue_timeline"]

#: One frame at 25 fps, seconds: the shortest shape a cue timeline holds.
MIN_DURATION = 0.04


@dataclass(frozen=True, slots=True)
class Cue:
    """One mouth shape over a span of time.

    Parameters
    ----------
    value : str
        A viseme (:data:`asa.lipsync.tables.VISEMES`) or a Rhubarb shape (A-H, X).
    start, end : float
        Seconds from the start of the speech.
    """

    value: str
    start: float
    end: float

    @property
    def duration(self) -> float:
        """``end - start`` in seconds."""
        return self.end - self.start


class CueTable:
    """A cue timeline as columns: what the writers read, without a :class:`Cue` per cue.

    Attributes
    ----------
    values : tuple of str
        The shape of each cue.
    starts, ends : ndarray of float64, read-only
        Seconds from the start of the speech.
    """

    __slots__ = ("ends", "starts", "values")

    def __init__(self, values: Sequence[str], starts: np.ndarray, ends: np.ndarray) -> None:
        # Read-only: one speech's table is shared by every writer that asks for it.
        self.values = tuple(values)
        self.starts = np.array(starts, dtype=np.float64)
        self.ends = np.array(ends, dtype=np.float64)
        self.starts.setflags(write=False)
        self.ends.setflags(write=False)

    def __len__(self) -> int:
        return len(self.values)

    def cues(self) -> list[Cue]:
        """The table as a list of :class:`Cue`."""
        return list(map(Cue, self.values, self.starts.tolist(), self.ends.tolist()))


def _runs(codes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """First and last index of every run of equal neighbours in ``codes``."""
    firsts = np.flatnonzero(np.concatenate(([True], codes[1:] != codes[:-1])))
    lasts = np.concatenate((firsts[1:] - 1, [len(codes) - 1]))
    return firsts, lasts


def cue_table(
    phones: Sequence[Phone],
    shape_of: Callable[[str], str],
    *,
    closure: str,
    min_duration: float = MIN_DURATION,
) -> CueTable:
    """:func:`cue_timeline` as columns (:class:`CueTable`).

    Runs of one shape are joined at once; only the cues too short to stand alone and the
    ones after them (whose start an absorption or a lengthening moves) are visited one by
    one, in time order, as the rule reads: the same cues, to the bit.
    """
    if not phones:
        return CueTable([], np.empty(0), np.empty(0))
    shapes = {name: shape_of(name) for name in {p.phone for p in phones}}
    names = list(shapes.values())
    code_of = {name: i for i, name in enumerate(dict.fromkeys(names))}
    shape_codes = {phone: code_of[shape] for phone, shape in shapes.items()}
    shape_names = list(code_of)
    codes = np.fromiter((shape_codes[p.phone] for p in phones), dtype=np.intp, count=len(phones))
    firsts, lasts = _runs(codes)
    values = codes[firsts]
    # Converted from Python lists once each (a few thousand floats cost more than the rest).
    first_starts = np.array([p.start for p in phones], dtype=np.float64)[firsts]
    last_ends = np.array([p.end for p in phones], dtype=np.float64)[lasts]
    starts, ends = first_starts.tolist(), last_ends.tolist()
    n = len(starts)
    least = min_duration - 1e-9
    durations = last_ends - first_starts
    short = np.flatnonzero(durations < least)
    closure_code = code_of.get(closure, -1)
    kept = np.ones(n, dtype=bool)
    # The kept cue before each visited one (absorbed cues are not kept).
    before_of: dict[int, int | None] = {}
    visits = sorted({*short.tolist(), *(short[short + 1 < n] + 1).tolist()})
    for i in visits:
        j = i - 1
        if j >= 0 and not kept[j]:
            j = before_of[j]
        previous = None if j is None or j < 0 else j
        before_of[i] = previous
        following = i + 1 if i + 1 < n else None
        if ends[i] - starts[i] >= least or (previous is None and following is None):
            continue
        if values[i] == closure_code:
            _lengthen_at(i, previous, following, starts, ends, min_duration)
            continue
        before = ends[previous] - starts[previous] if previous is not None else -1.0
        after = ends[following] - starts[following] if following is not None else -1.0
        if before >= after:
            ends[previous] = ends[i]  # absorbed by the cue before
        else:
            starts[following] = starts[i]  # absorbed by the cue after
        kept[i] = False
    index = np.flatnonzero(kept)
    firsts, lasts = _runs(values[index])
    return CueTable(
        [shape_names[code] for code in values[index[firsts]].tolist()],
        np.array(starts, dtype=np.float64)[index[firsts]],
        np.array(ends, dtype=np.float64)[index[lasts]],
    )


def cue_timeline(
    phones: Sequence[Phone],
    shape_of: Callable[[str], str],
    *,
    closure: str,
    min_duration: float = MIN_DURATION,
) -> list[Cue]:
    """Phones as cues of ``shape_of(phone)``, with no cue shorter than ``min_duration``.

    Parameters
    ----------
    phones : sequence of Phone
        Consecutive, in time order (:func:`asa.lipsync.phones.spoken_phones`).
    shape_of : callable
        ARPAbet phone -> shape name.
    closure : str
        The shape of a lip closure, lengthened rather than absorbed.
    min_duration : float
        Seconds, > 0.

    Returns
    -------
    list of Cue
        Consecutive cues, neighbours always of different shapes.
    """
    return cue_table(phones, shape_of, closure=closure, min_duration=min_duration).cues()


def _lengthen_at(
    i: int, previous: int | None, following: int | None, starts: list, ends: list, least: float
) -> None:
    missing = least - (ends[i] - starts[i])
    spare_after = ends[following] - starts[following] - least if following is not None else -1.0
    spare_before = ends[previous] - starts[previous] - least if previous is not None else -1.0
    # The lips close at the phone's onset: grow into the next cue first, keeping the onset.
    if spare_after >= missing:
        ends[i] += missing
        starts[following] = ends[i]
    elif spare_before >= missing:
        starts[i] -= missing
        ends[previous] = starts[i]
