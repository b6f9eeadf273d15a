"""Lip sync: visemes and mouth shapes from the phonemes actually spoken.

A chain of small steps, one per module:

1. :mod:`asa.lipsync.phones` -- the speech's timed phonemes (espeak mnemonics, ARPAbet
   from aligners and cmudict, or Polly visemes) as ARPAbet phones covering the whole
   speech, pauses as ``sil`` (the tables, with their sources: :mod:`asa.lipsync.tables`);
2. :mod:`asa.lipsync.cues` -- discrete timelines of the 15 MPEG-4/Oculus visemes or of
   Rhubarb's mouth shapes A-H/X, none shorter than one frame at 25 fps;
3. :mod:`asa.lipsync.coarticulation` -- mouth channels (``jaw_open``, ``mouth_close``,
   ``lips_funnel``, ``lips_pucker``, ``mouth_smile``, ``mouth_stretch``) and the 15 viseme
   weights per frame, blended by Cohen & Massaro's dominance functions.

:func:`with_mouth` adds step 3 to a script's tracks; :func:`asa.pipeline.speak` calls it, so
every spoken script carries a moving mouth, and every writer that can express mouth motion
writes it when the tracks hold it.
"""

from __future__ import annotations

from asa.lipsync import phones
from asa.lipsync.coarticulation import MOUTH_CHANNELS, VISEME_CHANNELS, mouth_frames
from asa.lipsync.cues import MIN_DURATION, Cue, CueTable, cue_table
from asa.lipsync.phones import Phone, same_key, speech_key, spoken_phones, symbol_set
from asa.lipsync.tables import ARTICULATION, VISEMES

__all__ = [
    "MIN_DURATION",
    "MOUTH_CHANNELS",
    "VISEMES",
    "VISEME_CHANNELS",
    "Cue",
    "CueTable",
    "Phone",
    "clear_caches",
    "has_mouth",
    "mouth_channels",
    "rhubarb_cues",
    "rhubarb_table",
    "spoken_phones",
    "symbol_set",
    "viseme_cues",
    "viseme_table",
    "with_mouth",
]


def viseme_cues(speech, *, min_duration: float = MIN_DURATION) -> list[Cue]:
    """The speech as a timeline of the 15 visemes (names of :data:`VISEMES`).

    Parameters
    ----------
    speech : asa.speech.Speech
        Timed phonemes and duration (seconds).
    min_duration : float
        Shortest cue in seconds (default one frame at 25 fps).

    Returns
    -------
    list of Cue
        Consecutive from 0 to the speech's duration; empty without phonemes.
    """
    return viseme_table(speech, min_duration=min_duration).cues()


def rhubarb_cues(speech, *, min_duration: float = MIN_DURATION) -> list[Cue]:
    """The speech as a timeline of Rhubarb Lip Sync's mouth shapes A-H and X (silence).

    Parameters and result as in :func:`viseme_cues`.
    """
    return rhubarb_table(speech, min_duration=min_duration).cues()


def viseme_table(speech, *, min_duration: float = MIN_DURATION) -> CueTable:
    """:func:`viseme_cues` as columns (what the writers read; no :class:`Cue` per cue)."""
    return _table(speech, "viseme", "PP", min_duration)


def rhubarb_table(speech, *, min_duration: float = MIN_DURATION) -> CueTable:
    """:func:`rhubarb_cues` as columns (what the writers read; no :class:`Cue` per cue)."""
    return _table(speech, "rhubarb", "A", min_duration)


# The cue tables of the speech last asked about: the BML dialects and Rhubarb of one
# script share them (keyed as spoken_phones' cache).
_TABLES: dict = {}


def clear_caches(*, keep_phones: bool = False) -> None:
    """Forget the cue tables and (unless ``keep_phones``) the phones of the last speech, so
    that a benchmark times them anew (``keep_phones``: as a writer after ``speak``, whose
    mouth made the phones)."""
    _TABLES.clear()
    if not keep_phones:
        phones._LAST.clear()


def _table(speech, shape: str, closure: str, min_duration: float) -> CueTable:
    if not speech.phonemes:
        return cue_table([], str, closure=closure)
    key = speech_key(speech)
    last = _TABLES.get("entry")
    if last is None or not same_key(last[0], key):
        # One item, set at once: a thread reading meanwhile sees the old speech's or this one's.
        last = _TABLES["entry"] = (key, {})
    tables = last[1]
    table = tables.get((shape, min_duration))
    if table is None:
        table = cue_table(
            spoken_phones(speech),
            lambda phone: getattr(ARTICULATION[phone], shape),
            closure=closure,
            min_duration=min_duration,
        )
        tables[(shape, min_duration)] = table
    return table


def mouth_channels(speech, *, fps: float, n_frames: int) -> dict:
    """Mouth channels and viseme weights of ``speech`` at frames ``i / fps``.

    Parameters
    ----------
    speech : asa.speech.Speech
        Timed phonemes (seconds); without phonemes the mouth stays at rest.
    fps : float
        Frames per second, > 0.
    n_frames : int
        Number of frames.

    Returns
    -------
    dict of str to ndarray, shape (n_frames,)
        :data:`MOUTH_CHANNELS` then :data:`VISEME_CHANNELS`, weights in [0, 1].
    """
    phones = spoken_phones(speech) if speech.phonemes else []
    return mouth_frames(phones, fps=fps, n_frames=n_frames)


def has_mouth(tracks) -> bool:
    """True when ``tracks`` carry the mouth channels (``jaw_open`` and the rest)."""
    return all(name in tracks.channels for name in MOUTH_CHANNELS)


def with_mouth(tracks, speech):
    """``tracks`` with the mouth channels and viseme weights of ``speech`` added.

    Speech without phonemes (word timing only) leaves the tracks as they are.

    Parameters
    ----------
    tracks : huge.tracks.Tracks
        Head tracks at ``tracks.fps``.
    speech : asa.speech.Speech

    Returns
    -------
    huge.tracks.Tracks
    """
    from huge.tracks import Tracks

    if not speech.phonemes:
        return tracks
    mouth = mouth_channels(speech, fps=tracks.fps, n_frames=tracks.n_frames)
    return Tracks(fps=tracks.fps, channels={**tracks.channels, **mouth})
