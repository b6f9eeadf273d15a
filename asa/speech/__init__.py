"""Speech and phoneme timing: audio plus the time of every word and phoneme spoken.

Backends, by name:

- ``espeak``: libespeak-ng through ctypes (bundled by ``espeakng-loader``): audio, exact
  word and phoneme times, vowel stress.
- ``pyttsx3``: the platform voice for audio; timing from espeak (or the estimator) stretched
  to the audio produced.
- ``estimate``: no audio; timing from cmudict phones and Klatt's phone durations.
- ``auto``: the first of these that loads, with a :class:`SpeechWarning` for each skipped.

``synthesize(text, timing=path)`` instead reads the timing another engine or aligner wrote
(Praat TextGrid, Amazon Polly speech marks, Gentle JSON), matched to the words of ``text``.

``start_synthesis`` begins the same work and hands it back unfinished, so that a caller can
do something else (the rest of the text analysis) while a long text is spoken: the espeak
backend speaks it in two processes (:class:`asa.speech.espeak.Synthesis`).

Every backend speaks the words of the lexical analysis (:class:`asa.lexical.Document`; a str
is analysed first): :attr:`Speech.words` align by index with ``document.spoken`` and
:attr:`Speech.sentences` are the document's sentences. This package knows no English of its
own (no word or sentence splitter, no number words, no dictionary).
"""

from __future__ import annotations

import importlib
import os
import warnings
from collections.abc import Callable

from asa.errors import ParameterError, SpeechBackendError
from asa.speech import espeak, estimate
from asa.speech._common import spoken_document
from asa.speech.types import Speech, TimedPhoneme, TimedWord

__all__ = [
    "BACKENDS",
    "Speech",
    "SpeechWarning",
    "TimedPhoneme",
    "TimedWord",
    "list_voices",
    "read_timing",
    "start_synthesis",
    "stressed_vowel_onset",
    "stressed_vowel_onsets",
    "synthesize",
    "write_wav",
]


# Imported when first used: `asa speak` starts espeak before numpy (which it needs) loads.
_LATER = {"write_wav": "asa.speech.wav"}


def __getattr__(name: str):
    if name not in _LATER:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(_LATER[name]), name)


def read_timing(text, path):
    """Timing of ``text`` from a file: :func:`asa.speech.imported.read_timing`, whose
    module (and its text matching) is imported on first use."""
    from asa.speech.imported import read_timing

    return read_timing(text, path)


class SpeechWarning(UserWarning):
    """A backend could not load and ``auto`` fell back to the next one."""


def _estimate(text, *, voice: str | None, rate: float | None, pitch: float | None) -> Speech:
    # Voice and pitch change no timing the estimator models.
    del voice, pitch
    return estimate.synthesize(text, rate=rate)


def _pyttsx3(text, **options) -> Speech:
    from asa.speech import pyttsx3_backend  # numpy and subprocess: only when asked for

    return pyttsx3_backend.synthesize(text, **options)


#: Speech backends by name, in the order ``auto`` tries them.
BACKENDS: dict[str, Callable[..., Speech]] = {
    "espeak": espeak.synthesize,
    "pyttsx3": _pyttsx3,
    "estimate": _estimate,
}


def synthesize(
    text,
    *,
    backend: str = "auto",
    voice: str | None = None,
    rate: float | None = None,
    pitch: float | None = None,
    timing: str | os.PathLike[str] | None = None,
) -> Speech:
    """Speak ``text`` (or read its timing from a file) and time every word and phoneme.

    Parameters
    ----------
    text : str or asa.lexical.Document
        The text, or its analysis (a str is analysed first). Its speakable text is spoken;
        :attr:`Speech.words` align by index with ``document.spoken`` and their character
        spans refer to the text.
    backend : str
        ``"auto"`` (default), or a name of :data:`BACKENDS`.
    voice : str, optional
        A voice of the backend (see :func:`list_voices`).
    rate : float, optional
        Speaking rate in words per minute (espeak and pyttsx3: 80..450); default 175.
    pitch : float, optional
        espeak's base pitch, 0..100 (default 50); pyttsx3 has none.
    timing : path, optional
        An imported timing file (TextGrid, Polly speech marks, Gentle JSON). Then the
        Speech comes from the file (no audio) and backend, voice, rate and pitch are unused.

    Returns
    -------
    Speech
        Words, phonemes and sentences timed in seconds; audio where the backend speaks.

    Raises
    ------
    ParameterError
        Empty text, an unknown backend or voice, a rate or pitch out of range.
    SpeechBackendError
        The chosen backend cannot load (with what to install); with ``auto`` only when
        even the estimator fails.
    TimingError
        A malformed timing file, or one whose words do not match ``text``.
    """
    if timing is not None:
        return read_timing(text, timing)
    names = _backend_names(backend)
    return _first_that_speaks(names, spoken_document(text), voice=voice, rate=rate, pitch=pitch)


def _backend_names(backend: str) -> list[str]:
    if backend not in ("auto", *BACKENDS):
        raise ParameterError(f"unknown speech backend {backend!r}: use auto, {', '.join(BACKENDS)}")
    return list(BACKENDS) if backend == "auto" else [backend]


def _fall_back(error: SpeechBackendError, to: str, *, stacklevel: int) -> None:
    # stacklevel counts from the caller of this function (1: that caller).
    warnings.warn(f"{error}; falling back to {to}", SpeechWarning, stacklevel=stacklevel + 2)


def _first_that_speaks(names: list[str], document, **options) -> Speech:
    for k, name in enumerate(names):
        try:
            return BACKENDS[name](document, **options)
        except SpeechBackendError as error:
            if k + 1 == len(names):
                raise
            _fall_back(error, names[k + 1], stacklevel=2)  # synthesize()'s caller
    raise AssertionError("unreachable")  # pragma: no cover


class _Handle:
    # What start_synthesis returns: a context manager whose exit closes it.
    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        pass


class _Later(_Handle):
    """A synthesis that runs when its speech is asked for (no backend work to overlap)."""

    def __init__(self, work: Callable[[], Speech]) -> None:
        self._work = work

    def speech(self) -> Speech:
        return self._work()


def start_synthesis(
    text,
    *,
    backend: str = "auto",
    voice: str | None = None,
    rate: float | None = None,
    pitch: float | None = None,
    timing: str | os.PathLike[str] | None = None,
):
    """Begin :func:`synthesize`; the speech comes from ``.speech()`` of what it returns.

    The espeak backend starts speaking at once (a long text in two processes, see
    :class:`asa.speech.espeak.Synthesis`); the others, and imported timing, run when the
    speech is asked for. Use it as a context manager: the end of the ``with`` block ends
    the synthesis (and any process it started) however the block ends::

        with start_synthesis(segment(text)) as synthesis:
            document = analyze_segmented(...)  # while espeak speaks
            speech = synthesis.speech()

    Parameters
    ----------
    text : str, asa.lexical.Document or asa.lexical.analyze.Segmented
        As :func:`synthesize` (a segmentation has the spoken words already).
    backend, voice, rate, pitch, timing
        As :func:`synthesize`.

    Returns
    -------
    context manager
        Its ``speech()`` returns the :class:`Speech` that ``synthesize`` would, once.

    Raises
    ------
    ParameterError, SpeechBackendError, TimingError
        As :func:`synthesize`; those of a backend that starts at once are raised here.
    """
    options = {"voice": voice, "rate": rate, "pitch": pitch}
    if timing is not None:
        return _Later(lambda: read_timing(text, timing))
    names = _backend_names(backend)
    document = spoken_document(text)
    if names[0] == "espeak":
        try:
            return _Started(espeak.start(document, **options), names[1:], document, options)
        except SpeechBackendError as error:
            if len(names) == 1:
                raise
            _fall_back(error, names[1], stacklevel=1)  # start_synthesis()'s caller
            names = names[1:]
    return _Later(lambda: _first_that_speaks(names, document, **options))


class _Started(_Handle):
    """An espeak synthesis under way, and the backends ``auto`` falls back to if it fails."""

    def __init__(self, synthesis, rest: list[str], document, options: dict) -> None:
        self._synthesis = synthesis
        self._rest = rest
        self._document = document
        self._options = options

    def speech(self) -> Speech:
        try:
            return self._synthesis.speech()
        except SpeechBackendError as error:
            if not self._rest:
                raise
            _fall_back(error, self._rest[0], stacklevel=1)
            return _first_that_speaks(self._rest, self._document, **self._options)

    def close(self) -> None:
        self._synthesis.close()


def list_voices(backend: str = "espeak") -> list[str]:
    """Voices a backend accepts as ``voice=``.

    Parameters
    ----------
    backend : str
        ``"espeak"`` (language codes such as ``en-us``), ``"pyttsx3"`` (platform voice
        ids) or ``"estimate"`` (none).

    Returns
    -------
    list of str
        Sorted voice names.
    """
    if backend == "espeak":
        return espeak.list_voices()
    if backend == "pyttsx3":
        from asa.speech import pyttsx3_backend

        return pyttsx3_backend.list_voices()
    if backend == "estimate":
        return []
    raise ParameterError(f"unknown speech backend {backend!r}: use {', '.join(BACKENDS)}")


def stressed_vowel_onsets(speech: Speech) -> list[float | None]:
    """Onset (seconds) of each word's primary-stressed vowel.

    Falls back to the secondary-stressed vowel, then to the word's first vowel of known
    stress (an unstressed function word); None where the word has no phoneme of known
    stress (no phones in the timing source).

    Parameters
    ----------
    speech : Speech
        A synthesis or imported timing result.

    Returns
    -------
    list of float or None
        One entry per word of ``speech.words``.
    """
    best: list[tuple[int, float] | None] = [None] * len(speech.words)
    rank = {1: 0, 2: 1, 0: 2}
    for phoneme in speech.phonemes:
        w = phoneme.word
        if w is None or phoneme.stress is None or not 0 <= w < len(best):
            continue
        candidate = (rank.get(phoneme.stress, 3), phoneme.start)
        if best[w] is None or candidate < best[w]:
            best[w] = candidate
    return [None if b is None else b[1] for b in best]


def stressed_vowel_onset(speech: Speech, word_index: int) -> float | None:
    """Onset (seconds) of the primary-stressed vowel of word ``word_index``.

    See :func:`stressed_vowel_onsets` for the fallbacks; prefer that one for all words.
    """
    if not 0 <= word_index < len(speech.words):
        raise ParameterError(
            f"word_index {word_index} is out of range: the speech has {len(speech.words)} words"
        )
    return stressed_vowel_onsets(speech)[word_index]
