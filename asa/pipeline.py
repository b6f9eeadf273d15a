"""The speaking agent, end to end: text -> Script (speech, gestures, head tracks).

The flow of ARCHITECTURE.md, one plain function per arrow::

    analyze -> synthesize -> text_inducements -> model.induce -> huge.sync.synchronize -> render

The analysis runs in two phases so that speech need not wait for the tagger: the sentences
and spoken words (:func:`asa.lexical.analyze.segment`) start the synthesis, and the tagging
(:func:`asa.lexical.analyze.analyze_segmented`) runs while espeak speaks, in another process
for a long text (:func:`asa.speech.start_synthesis`). The result is the same as analysing
first and speaking after.

Importing this module costs only what the speech needs to start (the segmentation and the
espeak backend, no numpy): the modules of the later stages are imported by :func:`speak`
once the synthesis has started, while a helping process speaks, and by :func:`rerender`.
A whole `asa speak` thus starts speaking before numpy and more than half of its import time
(``tests/asa/test_speak_imports.py`` checks what is loaded when the speech starts).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterable
from dataclasses import replace
from typing import TYPE_CHECKING

import asa
from asa.lexical.analyze import analyze_segmented, segment
from asa.settings import Settings, check_fps, load_gesture_model
from asa.speech import start_synthesis
from asa.speech.types import Speech, TimedWord
from huge.limits import check_duration

if TYPE_CHECKING:
    from concurrent.futures import Executor

    from asa.lexical.document import Document
    from asa.script import Script

__all__ = ["check_fps", "rerender", "speak", "speak_analysed", "speak_overlapped"]


def _check_text_duration(n_words: int, *, rate: float | None, timing) -> None:
    # Before synthesis, whose audio grows with the text: even spoken twice as fast as the
    # nominal rate (175 words per minute by default), a text beyond the duration limit
    # would exceed it. The speech's real duration is checked again afterwards.
    if timing is not None:
        return
    wpm = 175.0 if rate is None else float(rate)  # the settings checked its range
    shortest = n_words * 60.0 / (2.0 * wpm)
    check_duration(
        shortest, what=f"spoken at twice {wpm:g} words a minute, the speech of {n_words:,} words"
    )


#: Second entry of the face layer's seed (``[seed, FACE_STREAM]``).
FACE_STREAM = 18


def speak(
    text: str,
    settings: Settings | None = None,
    *,
    given: Iterable[str] = (),
    meanwhile: Callable[[], object] | None = None,
    frames: bool = True,
    **changes,
) -> Script:
    """Give ``text`` speech and head gestures (:func:`speak_analysed`, the script alone)."""
    return speak_analysed(
        text, settings, given=given, meanwhile=meanwhile, frames=frames, **changes
    )[0]


def speak_analysed(
    text: str,
    settings: Settings | None = None,
    *,
    given: Iterable[str] = (),
    meanwhile: Callable[[], object] | None = None,
    frames: bool = True,
    **changes,
) -> tuple[Script, Document]:
    """Give ``text`` speech and head gestures; also return the text's analysis.

    Parameters
    ----------
    text : str
        English text; ``*word*``, ``_word_`` and ALL CAPS mark emphasis.
    settings : Settings or None
        Model, speech backend, voice, rate, pitch, seed, frame rate, expressivity and
        imported timing (:class:`asa.settings.Settings`); None for the defaults.
    given : iterable of str
        Lemmas the speaker has already mentioned before this text (``Token.norm`` of its
        content words, :func:`asa.lexical.analyze`): their words are given, not new.
    meanwhile : callable or None
        Called with no arguments once the synthesis has started, before its speech is
        awaited: work of the caller's to overlap with it (``asa speak`` imports the writers
        of its outputs there). What it raises ends the synthesis and propagates.
    frames : bool
        False leaves the tracks unrendered, for writers that write no frames (those whose
        :attr:`asa.formats.Format.frames` is False): the script's tracks then have no
        frames, only the head channels and, where lip sync is on, the mouth's.
    **changes
        Fields of :class:`~asa.settings.Settings` to change (``speak(text, seed=1)``).

    Returns
    -------
    script : Script
        Speech (audio where the backend gives it), gestures and pitch/yaw/roll tracks (and,
        with ``face=True``, the face layer's gestures and channels, :mod:`huge.face`; with
        ``mouth=True`` and timed phonemes, the mouth channels, :mod:`asa.lipsync`); its
        ``meta`` records every setting that changed them (:meth:`Settings.meta`).
    document : Document
        The analysis of ``text`` (with ``given`` taken into account).

    Raises
    ------
    ParameterError
        A setting out of range (before anything is computed), or a model file that cannot
        be read.

    Notes
    -----
    With espeak, a long text is spoken by two processes while this one tags it
    (:class:`asa.speech.espeak.Synthesis`); the script is the same byte for byte.
    """
    settings = Settings() if settings is None else settings
    if changes:
        settings = settings.replace(**changes)
    segmented, synthesis = _started(text, settings)
    with synthesis:
        # While espeak speaks: the code of the later stages, the model, the rest of the
        # analysis.
        for module in _LATER_STAGES:
            importlib.import_module(module)
        gesture_model = load_gesture_model(settings.model)
        document = analyze_segmented(segmented, given=given)
        if meanwhile is not None:
            meanwhile()
        speech = synthesis.speech()
    return _scripted(speech, document, settings, gesture_model, frames=frames), document


def speak_overlapped(
    text: str,
    settings: Settings,
    *,
    helper: Executor,
    given: Iterable[str] = (),
    frames: bool = True,
    on_speech: Callable[[Speech], object] | None = None,
) -> tuple[Script, Document]:
    """:func:`speak_analysed`, with the analysis in ``helper``'s thread while this one speaks.

    espeak's C code runs without the GIL, so the text's tagging and the model's loading
    take none of the speech's time; the rest is as :func:`speak_analysed` does it, the same
    script and document byte for byte, and the same error where both would fail (the
    analysis's, which :func:`speak_analysed` meets first). For a process that speaks one
    short text at a time, such as an ``asa serve`` worker: a long text is spoken in two
    processes by :func:`speak_analysed` (in a process without other threads) instead.

    Parameters
    ----------
    text, settings, given, frames
        As :func:`speak_analysed` (``settings`` given whole).
    helper : concurrent.futures.Executor
        Runs the analysis (one thread is enough); it must not use espeak meanwhile.
    on_speech : callable or None
        Called with the speech as soon as it is there, before the stages that follow it
        (an ``asa serve`` worker sends the audio on meanwhile).

    Returns
    -------
    script : Script
    document : Document
    """
    segmented, synthesis = _started(text, settings)
    with synthesis:
        analysis = helper.submit(_analysed, segmented, settings.model, given)
        try:
            speech = synthesis.speech()
        finally:
            gesture_model, document = analysis.result()
    if on_speech is not None:
        on_speech(speech)
    return _scripted(speech, document, settings, gesture_model, frames=frames), document


# The modules of the stages after speech (imported while espeak speaks, see speak_analysed).
_LATER_STAGES = (
    "numpy",
    "asa.inducement",
    "asa.lipsync",
    "asa.motion",
    "asa.script",
    "huge.face",
    "huge.sync",
)


def _started(text: str, settings: Settings):
    """The text segmented, and its synthesis started (:func:`asa.speech.start_synthesis`)."""
    try:
        # Words counted by whitespace: at C speed, before the analysis, whose memory grows
        # with the text.
        n_words = len(text.split()) if isinstance(text, str) else 0
        _check_text_duration(n_words, rate=settings.rate, timing=settings.timing)
        segmented = segment(text)
        return segmented, start_synthesis(segmented, **settings.synthesis())
    except Exception:
        # A model file that cannot be read is the first thing said, as it always was.
        load_gesture_model(settings.model)
        raise


def _analysed(segmented, model, given: Iterable[str]):
    # The work of speak_overlapped's helping thread: the model, then the analysis, in
    # speak_analysed's order (the same first error).
    gesture_model = load_gesture_model(model)
    return gesture_model, analyze_segmented(segmented, given=given)


def _scripted(speech: Speech, document, settings: Settings, gesture_model, *, frames: bool):
    """The script of ``document`` spoken as ``speech``: gestures, face, tracks and meta."""
    import numpy as np

    from asa.inducement import text_inducements
    from asa.lipsync import with_mouth
    from asa.motion import KEEP_OFFSET, induce_rate, quickened, render_tracks
    from asa.script import Script
    from huge.face import with_face
    from huge.sync import synchronize

    rng = np.random.default_rng(settings.seed)
    check_duration(speech.duration, what=f"the {speech.backend} speech")
    inducements = text_inducements(document, speech)
    induced = gesture_model.induce(
        inducements, rng, duration=speech.duration, rate=induce_rate(settings.expressivity)
    )
    timeline = synchronize(
        induced,
        inducements,
        duration=speech.duration,
        factor=settings.expressivity,
        keep=KEEP_OFFSET,
    )
    timeline = quickened(timeline, settings.expressivity)
    if settings.face:
        # The face draws from its own stream, so turning it on leaves the head as it was.
        face_rng = np.random.default_rng([settings.seed, FACE_STREAM])
        timeline = with_face(
            timeline,
            inducements,
            rng=face_rng,
            expressivity=settings.expressivity,
            rules=gesture_model.face_rules,
        )
    if not frames:
        tracks = _frameless(settings, speech)
    else:
        tracks = render_tracks(timeline, speech, **_motion(settings, gesture_model))
        if settings.mouth:
            tracks = with_mouth(tracks, speech)  # lip sync
    meta = {
        "generator": f"asa {asa.__version__}",
        **settings.meta(backend=speech.backend, model_name=gesture_model.name),
    }
    return Script(speech=_shown(speech, document), timeline=timeline, tracks=tracks, meta=meta)


def _frameless(settings: Settings, speech: Speech):
    """The tracks of ``speak(frames=False)``: no frames, but the channels that tell a
    writer whether the script has lip sync (those :func:`asa.lipsync.with_mouth` adds)."""
    import numpy as np

    from asa.lipsync import MOUTH_CHANNELS, VISEME_CHANNELS
    from huge.gestures import CHANNELS
    from huge.tracks import Tracks

    names = list(CHANNELS)
    if settings.mouth and speech.phonemes:
        names += [*MOUTH_CHANNELS, *VISEME_CHANNELS]
    return Tracks(fps=settings.track_fps, channels={name: np.zeros(0) for name in names})


def _motion(settings: Settings, gesture_model) -> dict:
    """The options of :func:`asa.motion.render_tracks` that ``settings`` give."""
    return {
        "model": gesture_model,
        "fps": settings.track_fps,
        "expressivity": settings.expressivity,
        "shape": settings.shape,
        "seed": settings.seed,
    }


def _shown(speech: Speech, document) -> Speech:
    """The speech with the writer's markup taken out of its text (``*not*`` -> ``not``).

    Synthesis ran on ``document.speakable_text``, where markup is blanked to keep offsets;
    scripts show the text as written less its markup, so the word spans move by the
    document's map between spoken and shown offsets.
    """
    if not document.blanked:
        return speech
    shown = document.shown_offset
    # The constructor, not dataclasses.replace: a few times faster per word.
    words = tuple(
        TimedWord(word.text, shown(word.char_start), shown(word.char_end), word.start, word.end)
        for word in speech.words
    )
    return replace(speech, text=document.shown_text, words=words)


def rerender(script: Script, *, fps: float, model=None) -> Script:
    """The same script with its tracks rendered anew from its timeline at ``fps``.

    A script whose meta records a ``shape`` (made by this asa) is rendered as
    :func:`speak` rendered it: that shape, phrase-bound returns and the motion layer of
    ``model`` at the recorded expressivity and seed. One without (an older or a foreign
    script) is rendered plainly, as before: the paper's shapes, no motion layer.

    Parameters
    ----------
    script : Script
        Any script (its timeline is the source of truth).
    fps : float
        Frames per second of the new tracks, in [1, 1000].
    model : str or GestureModel or None
        Whose motion layer to use; None for the shipped model.

    Returns
    -------
    Script
    """
    check_fps(fps)
    if script.tracks.fps == fps:
        return script
    return replace(script, tracks=_with_mouth_of(script, _rerendered(script, fps, model)))


def _rerendered(script: Script, fps: float, model):
    from asa.motion import recorded_tracks

    # As the readers of formats without tracks render: the settings the meta records.
    return recorded_tracks(script.timeline, script.speech, script.meta, fps=fps, model=model)


def _with_mouth_of(script: Script, tracks):
    from asa.lipsync import has_mouth, with_mouth

    # A script with lip sync keeps it, rendered anew from its phonemes as speak() does.
    return with_mouth(tracks, script.speech) if has_mouth(script.tracks) else tracks
