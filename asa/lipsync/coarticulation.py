"""Step 3: mouth channels and viseme weights per frame, blended by dominance functions.

The model is Cohen & Massaro's (1993, "Modeling coarticulation in synthetic visual speech",
in N. Magnenat-Thalmann & D. Thalmann (eds.), Models and Techniques in Computer Animation,
pp. 139-156): each phone ``s`` has a target ``T_s`` per channel and a dominance over time

    D_s(t) = alpha_s * exp(-theta * tau),

with ``tau`` the time from ``t`` to the phone (0 inside it; before it ``theta`` is the
anticipation rate, after it the carry-over rate), and a channel's value is the
dominance-weighted mean of the targets, ``F(t) = sum D_s(t) T_s / sum D_s(t)``. Lips and
jaw have their own magnitudes (``lips_dominance``, ``jaw_dominance`` of
:class:`asa.lipsync.tables.Articulation`), so a vowel rounds the lips of the consonants
around it while those consonants keep the jaw up. We take the exponent ``c = 1`` and measure
``tau`` from the phone's edges rather than its centre, so a phone holds its own target
throughout (the plateau long vowels need). Diphthongs are two targets, one per half.
Only the ``NEIGHBOURS`` (2) targets on each side of a frame's own target count: a third
one lies 100 ms or more away in running speech, where its dominance has fallen below
exp(-3) of its magnitude.

Lip closure is not blended: ``mouth_close`` is a pulse per lip closure, rising linearly
over :data:`CLOSE_AHEAD` seconds to its height at the phone's onset, holding through the
phone and falling over :data:`RELEASE` seconds after it (height 1 for p, b, m; 0.3 for f, v,
whose lower lip only meets the teeth), the largest pulse winning where they overlap.
Bilabials close the lips fully: ``mouth_close`` is exactly 1 at the frame nearest each
bilabial's onset and at every frame inside it, and the viseme weights there move towards
``PP`` by as much as the lips are closed. Silence closes the mouth: its targets are all 0
(the jaw shut, the lips at rest), firm enough that any pause longer than about 0.25 s
reaches rest.

Bound on motion (``tests/asa/lipsync`` checks it on real speech): between two frames at
25 fps no mouth channel moves by more than :data:`MAX_STEP_25FPS`. The closure's ramps set
it: the frame before the one nearest an onset lies at most 60 ms before it (0.75 of the
80 ms rise), the frame after a closure at most 40 ms after its end (0.67 of the 60 ms
release); the blended channels move by less (about 0.45 at most, measured).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from asa.lipsync.phones import Phone
from asa.lipsync.tables import ARTICULATION, BILABIALS, DIPHTHONGS, VISEMES
from huge.channels import MOUTH, VISEME_WEIGHTS

__all__ = [
    "ANTICIPATION",
    "CARRY_OVER",
    "CLOSE_AHEAD",
    "CLOSURES",
    "LIP_CHANNELS",
    "MAX_STEP_25FPS",
    "MOUTH_CHANNELS",
    "NEIGHBOURS",
    "RELEASE",
    "VISEME_CHANNELS",
    "mouth_frames",
    "viseme_channel",
]

#: Dominance decay before a phone (anticipatory coarticulation), per second.
ANTICIPATION = 30.0
#: Dominance decay after a phone (carry-over coarticulation), per second.
CARRY_OVER = 35.0
#: Phones on each side of a frame's own phone whose dominance counts.
NEIGHBOURS = 2
#: Rise of a lip closure before its onset, seconds.
CLOSE_AHEAD = 0.08
#: Release of a lip closure after its end, seconds.
RELEASE = 0.06
#: ``mouth_close`` of each closing phone: full for bilabials, the lip on the teeth for f, v.
CLOSURES = {"P": 1.0, "B": 1.0, "M": 1.0, "F": 0.3, "V": 0.3}
#: Largest change of a mouth channel between consecutive frames at 25 fps (weights 0-1).
MAX_STEP_25FPS = 0.75

#: The mouth channels, as named in :mod:`huge.channels`, jaw first.
MOUTH_CHANNELS = tuple(c.name for c in MOUTH)
#: The channels the lips' dominance governs.
LIP_CHANNELS = MOUTH_CHANNELS[1:]
#: Track channels of the 15 viseme weights, in MPEG-4 order (``viseme_`` + lower-case name).
VISEME_CHANNELS = tuple(c.name for c in VISEME_WEIGHTS)


def viseme_channel(viseme: str) -> str:
    """Track channel of a viseme's weight (``"PP"`` -> ``"viseme_pp"``)."""
    return VISEME_CHANNELS[VISEMES.index(viseme)]


_BLOCK = 8192  # frames blended at once
_REST = 1e-12  # dominance of rest (all targets 0) everywhere

_PHONES = sorted(ARTICULATION)
_INDEX = {phone: i for i, phone in enumerate(_PHONES)}
_TARGETS = np.array([[getattr(ARTICULATION[p], c) for c in MOUTH_CHANNELS] for p in _PHONES])
_JAW_ALPHA = np.array([ARTICULATION[p].jaw_dominance for p in _PHONES])
_LIPS_ALPHA = np.array([ARTICULATION[p].lips_dominance for p in _PHONES])
_VISEME = np.array([VISEMES.index(ARTICULATION[p].viseme) for p in _PHONES])
# Per phone, the articulation of its first and second half (-1: not a diphthong).
_FIRST_HALF = np.array([_INDEX[DIPHTHONGS[p][0]] if p in DIPHTHONGS else -1 for p in _PHONES])
_SECOND_HALF = np.array([_INDEX[DIPHTHONGS[p][1]] if p in DIPHTHONGS else -1 for p in _PHONES])


def _targets(phones: Sequence[Phone]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Start and end times and the articulation index of each target (diphthongs split)."""
    n = len(phones)
    index = np.fromiter((_INDEX[p.phone] for p in phones), dtype=int, count=n)
    start = np.fromiter((p.start for p in phones), dtype=float, count=n)
    end = np.fromiter((p.end for p in phones), dtype=float, count=n)
    split = _FIRST_HALF[index] >= 0
    copies = 1 + split
    first = np.cumsum(copies) - copies  # where each phone's first target goes
    starts, ends, kinds = np.repeat(start, copies), np.repeat(end, copies), np.repeat(index, copies)
    middle = (start[split] + end[split]) / 2
    ends[first[split]] = middle
    starts[first[split] + 1] = middle
    kinds[first[split]] = _FIRST_HALF[index[split]]
    kinds[first[split] + 1] = _SECOND_HALF[index[split]]
    return starts, ends, kinds


def mouth_frames(phones: Sequence[Phone], *, fps: float, n_frames: int) -> dict[str, np.ndarray]:
    """The mouth channels and viseme weights of ``phones`` at frames ``i / fps``.

    Parameters
    ----------
    phones : sequence of Phone
        Consecutive phones (:func:`asa.lipsync.phones.spoken_phones`), seconds.
    fps : float
        Frames per second, > 0.
    n_frames : int
        Number of frames, >= 0.

    Returns
    -------
    dict of str to ndarray, shape (n_frames,)
        :data:`MOUTH_CHANNELS` and :data:`VISEME_CHANNELS`, each in [0, 1]; the viseme
        weights of a frame sum to 1.
    """
    times = np.arange(n_frames) / float(fps)
    names = (*MOUTH_CHANNELS, *VISEME_CHANNELS)
    if n_frames == 0 or not phones:
        out = {name: np.zeros(n_frames) for name in names}
        if n_frames:
            out[viseme_channel("sil")][:] = 1.0
        return out
    starts, ends, kinds = _targets(phones)
    out = {name: np.empty(n_frames) for name in MOUTH_CHANNELS}
    weights = np.empty((n_frames, len(VISEMES)))
    # In blocks of frames, so that memory stays small however long the speech.
    for first in range(0, n_frames, _BLOCK):
        frames = slice(first, min(first + _BLOCK, n_frames))
        _blend(times[frames], starts, ends, kinds, out, weights, frames)
    _close_lips(phones, fps, out, weights)
    # The viseme columns clipped in one call: the same values as one by one.
    np.clip(weights, 0.0, 1.0, out=weights)
    for name in MOUTH_CHANNELS:
        np.clip(out[name], 0.0, 1.0, out=out[name])
    for v, name in enumerate(VISEME_CHANNELS):
        out[name] = weights[:, v]
    return out


def _blend(times, starts, ends, kinds, out, weights, frames: slice) -> None:
    """The dominance-weighted targets of the frames at ``times`` into ``out[frames]``."""
    n = len(starts)
    own = np.clip(np.searchsorted(starts, times, side="right") - 1, 0, n - 1)
    near = own[:, None] + np.arange(-NEIGHBOURS, NEIGHBOURS + 1)[None, :]
    valid = (near >= 0) & (near < n)
    near = np.clip(near, 0, n - 1)
    t = times[:, None]
    ahead = np.maximum(starts[near] - t, 0.0)  # the phone is still to come
    behind = np.maximum(t - ends[near], 0.0)  # the phone is over
    decay = np.exp(-ANTICIPATION * ahead - CARRY_OVER * behind) * valid
    kind = kinds[near]
    jaw_d = _JAW_ALPHA[kind] * decay
    lips_d = _LIPS_ALPHA[kind] * decay
    targets = _TARGETS[kind]  # (frames, window, channels)
    # _REST: a frame beyond every phone (tracks outlasting the speech) rests, never 0 / 0.
    out["jaw_open"][frames] = (jaw_d * targets[:, :, 0]).sum(1) / (jaw_d.sum(1) + _REST)
    lips_sum = lips_d.sum(1) + _REST
    for c, name in enumerate(LIP_CHANNELS, start=1):
        out[name][frames] = (lips_d * targets[:, :, c]).sum(1) / lips_sum
    both = jaw_d + lips_d
    block = np.zeros((len(times), len(VISEMES)))
    rows = np.arange(len(times))
    visemes = _VISEME[kind]
    for j in range(visemes.shape[1]):  # one column at a time: no index repeats within it
        block[rows, visemes[:, j]] += both[:, j]
    block[:, 0] += _REST  # viseme 0 is silence
    weights[frames] = block / block.sum(1, keepdims=True)


def _ranges(lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(owner, index): every index of every range [lo[k], hi[k]) and the k it belongs to."""
    counts = np.maximum(hi - lo, 0)
    owner = np.repeat(np.arange(len(lo)), counts)
    starts = np.repeat(np.cumsum(counts) - counts, counts)
    return owner, lo[owner] + np.arange(counts.sum()) - starts


def _close_lips(phones, fps: float, out: dict[str, np.ndarray], weights: np.ndarray) -> None:
    """``mouth_close`` as closure pulses, and the viseme weights drawn towards ``PP``."""
    n_frames = len(weights)
    closing = [(p.start, p.end, CLOSURES[p.phone], p.phone in BILABIALS) for p in phones
               if p.phone in CLOSURES]  # fmt: skip
    close = np.zeros(n_frames)
    bilabial = np.zeros(n_frames)
    if closing:
        start, end, height, full = (np.array(column) for column in zip(*closing, strict=True))
        lo = np.clip(np.ceil((start - CLOSE_AHEAD) * fps - 1e-9).astype(int), 0, n_frames)
        hi = np.clip(np.floor((end + RELEASE) * fps + 1e-9).astype(int) + 1, 0, n_frames)
        owner, frame = _ranges(lo, hi)
        t = frame / fps
        rise = 1.0 - (start[owner] - t) / CLOSE_AHEAD
        fall = 1.0 - (t - end[owner]) / RELEASE
        pulse = height[owner] * np.clip(np.minimum(rise, fall), 0.0, 1.0)
        # A bilabial is shut at every frame inside it and at the frame nearest its onset.
        nearest = np.floor(start[owner] * fps + 0.5).astype(int) == frame
        inside = (t >= start[owner]) & (t <= end[owner])
        pulse[full[owner] & (inside | nearest)] = 1.0
        np.maximum.at(close, frame, pulse)
        on_lips = full[owner]
        np.maximum.at(bilabial, frame[on_lips], pulse[on_lips])
    out["mouth_close"] = close
    # Where the lips are shut the mouth shows PP, whatever the blend said.
    pp = VISEMES.index("PP")
    weights *= (1.0 - bilabial)[:, None]
    weights[:, pp] += bilabial
