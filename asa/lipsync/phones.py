"""Step 1: the spoken phonemes as ARPAbet phones covering the whole speech, pauses included."""

from __future__ import annotations

import re
from dataclasses import dataclass

from asa.lipsync.tables import (
    ARPABET_PHONES,
    ESPEAK_TO_ARPABET,
    POLLY_TO_ARPABET,
    SILENCE,
)

__all__ = [
    "SYMBOL_SETS",
    "Phone",
    "same_key",
    "speech_key",
    "spoken_phones",
    "symbol_set",
    "to_arpabet",
]

#: The symbol sets we read, and the table of each.
SYMBOL_SETS = ("espeak", "arpabet", "polly")

# Backends whose phoneme symbols are known (any other is recognised by its symbols).
_BACKEND_SETS = {"espeak": "espeak", "polly": "polly", "estimate": "arpabet"}
_ALIGNER_SILENCES = frozenset({"", "sil", "sp", "spn", "<sil>", "<eps>", "{sl}", "pau", "_", "#"})
_STRESS_DIGIT = re.compile(r"[012]$")
# The phones of the speech last asked about, by what they are made of (see _key).
_LAST: dict = {}


@dataclass(frozen=True, slots=True)
class Phone:
    """A span of the speech as one ARPAbet phone (or ``sil``).

    Parameters
    ----------
    phone : str
        A key of :data:`asa.lipsync.tables.ARTICULATION`.
    start, end : float
        Seconds from the start of the speech.
    """

    phone: str
    start: float
    end: float


def _arpabet(symbol: str) -> str | None:
    if symbol.strip().lower() in _ALIGNER_SILENCES:
        return SILENCE
    phone = _STRESS_DIGIT.sub("", symbol.strip().upper())
    return phone if phone in ARPABET_PHONES else None


def to_arpabet(symbol: str, symbols: str) -> str | None:
    """The ARPAbet phone (or ``sil``) a phoneme symbol of set ``symbols`` stands for.

    Parameters
    ----------
    symbol : str
        As in :attr:`asa.speech.TimedPhoneme.symbol`.
    symbols : str
        One of :data:`SYMBOL_SETS`.

    Returns
    -------
    str or None
        None for a symbol the set's table does not hold.
    """
    if symbols == "espeak":
        if symbol.startswith("_"):
            return SILENCE  # every espeak pause mark starts with "_"
        return ESPEAK_TO_ARPABET.get(symbol)
    if symbols == "polly":
        return POLLY_TO_ARPABET.get(symbol)
    return _arpabet(symbol)


def symbol_set(speech) -> str:
    """Which symbol set ``speech``'s phonemes are in: by backend, else by the symbols.

    Aligners (TextGrid, Gentle) and unknown backends are told apart by counting the
    symbols each table knows; ARPAbet wins ties.
    """
    known = _BACKEND_SETS.get(speech.backend)
    if known is not None:
        return known
    symbols = {p.symbol for p in speech.phonemes}
    counts = {
        name: sum(to_arpabet(s, name) is not None for s in symbols)
        for name in ("arpabet", "espeak", "polly")
    }
    return max(counts, key=lambda name: (counts[name], name == "arpabet"))


def _fallback(symbol: str, symbols: str) -> str:
    # A symbol no table holds (a newer espeak, an aligner's noise label): its longest known
    # prefix, else a neutral open consonant that neither closes nor rounds the lips.
    for cut in range(len(symbol) - 1, 0, -1):
        phone = to_arpabet(symbol[:cut], symbols)
        if phone is not None:
            return phone
    return "HH"


def spoken_phones(speech) -> list[Phone]:
    """The speech as consecutive phones from 0 to its duration.

    Gaps between phonemes (aligners leave silences out) and the time before the first and
    after the last become ``sil``; zero-length phonemes are dropped; overlaps are cut at the
    later phoneme's start.

    Parameters
    ----------
    speech : asa.speech.Speech
        Its phonemes (any symbol set of :data:`SYMBOL_SETS`) and duration, in seconds.

    Returns
    -------
    list of Phone
        In time order, each starting where the previous one ends.
    """
    key = speech_key(speech)
    last = _LAST.get("entry")
    if last is not None and same_key(last[0], key):
        return list(last[1])
    symbols = symbol_set(speech)
    out: list[Phone] = []
    cursor = 0.0
    cache: dict[str, str] = {}
    last = None  # the phone of out[-1]
    for p in speech.phonemes:
        start, end = p.start, p.end
        if start < cursor:
            start = cursor
        if end <= start:
            continue
        phone = cache.get(p.symbol)
        if phone is None:
            phone = to_arpabet(p.symbol, symbols) or _fallback(p.symbol, symbols)
            cache[p.symbol] = phone
        if start > cursor:
            # A gap (aligners leave pauses out) is silence, one with a pause beside it.
            if last == SILENCE:
                out[-1] = Phone(SILENCE, out[-1].start, start)
            else:
                out.append(Phone(SILENCE, cursor, start))
                last = SILENCE
        if phone == SILENCE and last == SILENCE:
            out[-1] = Phone(SILENCE, out[-1].start, end)
        else:
            out.append(Phone(phone, start, end))
            last = phone
        cursor = end
    duration = max(float(speech.duration), cursor)
    if duration > cursor:
        if last == SILENCE:
            out[-1] = Phone(SILENCE, out[-1].start, duration)
        else:
            out.append(Phone(SILENCE, cursor, duration))
    # Speech is immutable: the mouth tracks and the viseme cues of one speech share this.
    # One item, set at once: a thread reading meanwhile sees the old pair or the new one.
    _LAST["entry"] = (key, tuple(out))
    return out


def speech_key(speech) -> tuple:
    """What the phones of ``speech`` are made of: its phonemes (the tuple itself), backend
    and duration.

    The script a pipeline returns holds a copy of the speech its mouth was made from (the
    text shown without markup, the same phonemes), so a cache of the last speech's phones
    keyed on this is hit by the writers; holding the phonemes keeps their identity valid.
    """
    return (speech.phonemes, speech.backend, float(speech.duration))


def same_key(cached: tuple | None, key: tuple) -> bool:
    """Whether two :func:`speech_key` keys name the same phones (the phonemes by identity)."""
    return cached is not None and cached[0] is key[0] and cached[1:] == key[1:]
