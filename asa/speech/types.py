"""The Speech result: audio and the timing of its words and phonemes (seconds)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the audio is an array, but the types need no numpy to be defined
    import numpy as np

__all__ = ["Speech", "TimedPhoneme", "TimedWord"]


@dataclass(frozen=True, slots=True)
class TimedWord:
    """A spoken word.

    Parameters
    ----------
    text : str
        The word as written in the input text.
    char_start, char_end : int
        Its span in the input text: ``text == input[char_start:char_end]``.
    start, end : float
        When it is spoken, in seconds from the start of the speech.
    """

    text: str
    char_start: int
    char_end: int
    start: float
    end: float

    @property
    def duration(self) -> float:
        """How long the word is spoken, in seconds."""
        return self.end - self.start


@dataclass(frozen=True, slots=True)
class TimedPhoneme:
    """A spoken phoneme.

    Parameters
    ----------
    symbol : str
        The backend's phoneme symbol (espeak mnemonic, ARPAbet, or an aligner's label).
    start, end : float
        Seconds from the start of the speech.
    word : int or None
        Index into :attr:`Speech.words` of the word it belongs to; None for a pause (or
        for speech of no word of the text, such as an emoji espeak reads out).
    stress : int or None
        Lexical stress of a vowel (0 none, 1 primary, 2 secondary); None where unknown or
        not a vowel.
    """

    symbol: str
    start: float
    end: float
    word: int | None
    stress: int | None = None


@dataclass(frozen=True)
class Speech:
    """What a speech backend produced for one text.

    Parameters
    ----------
    text : str
        The text the character spans refer to: the speakable text that was spoken (in a
        :class:`asa.script.Script`, the text as shown, markup removed).
    words : tuple of TimedWord
        In spoken order; from a backend, one per word of ``document.spoken`` (same index).
    phonemes : tuple of TimedPhoneme
        In spoken order; may be empty where the timing source has only words.
    sentences : tuple of (float, float)
        Start and end of each sentence in seconds.
    duration : float
        Length of the speech in seconds (of the audio, where there is audio).
    audio : ndarray of int16, shape (n_samples,), or None
        Mono PCM samples, or None for a backend without audio.
    sample_rate : int or None
        Samples per second of ``audio``.
    backend : str
        Name of the backend that produced it (``"espeak"``, ``"estimate"``, ``"textgrid"``...).
    """

    text: str
    words: tuple[TimedWord, ...]
    phonemes: tuple[TimedPhoneme, ...] = ()
    sentences: tuple[tuple[float, float], ...] = ()
    duration: float = 0.0
    audio: np.ndarray | None = field(default=None, repr=False)
    sample_rate: int | None = None
    backend: str = ""
