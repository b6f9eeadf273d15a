"""Hand-built scripts at the edges of what the writers meet (for test_golden_edges).

Self-contained (public API only), so that the golden files can be made by any asa checkout:
the face kinds in every direction, multi-cycle nods, a mouth from ARPAbet phonemes, text
that is not ASCII, many gestures, track values that are negative zero, tiny, huge or next
to a rounding tie, a single frame and a script with no words, gestures or phonemes.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from asa.lipsync import with_mouth
from asa.script import Script
from asa.speech.types import Speech, TimedPhoneme, TimedWord
from huge.animate import render
from huge.gestures import Gesture, Timeline
from huge.tracks import Tracks

TEXT = "Grüße, 世界! Naïve café — “quoted” & <tagged> 🙂 done."
WORDS = ("Grüße", "世界", "Naïve", "café", "“quoted”", "&", "<tagged>", "🙂", "done")
PHONES = ("G R UW1 S", "SH IY1", "N AY0 IY1 V", "K AE0 F EY1", "K W OW1 T", "AE1 N D",
          "T AE1 G D", "S M AY1 L", "D AH1 N")  # fmt: skip
FACE_DIRECTIONS = ("up", "down", "left", "right", "up-left", "up-right", "down-left", "down-right")


def _words(rng) -> tuple[TimedWord, ...]:
    out, cursor, time = [], 0, 0.1
    for word in WORDS:
        at = TEXT.index(word, cursor)
        length = float(rng.uniform(0.15, 0.4))
        out.append(TimedWord(word, at, at + len(word), round(time, 4), round(time + length, 4)))
        cursor, time = at + len(word), time + length + float(rng.uniform(0.0, 0.2))
    return tuple(out)


def _phonemes(words) -> tuple[TimedPhoneme, ...]:
    out = []
    for index, (word, phones) in enumerate(zip(words, PHONES, strict=True)):
        symbols = phones.split()
        step = (word.end - word.start) / len(symbols)
        for k, symbol in enumerate(symbols):
            stress = int(symbol[-1]) if symbol[-1].isdigit() else None
            start = word.start + k * step
            out.append(TimedPhoneme(symbol, start, start + step, index, stress))
    out.append(TimedPhoneme("_", words[-1].end, words[-1].end + 0.2, None, None))  # a pause
    return tuple(out)


def _gestures(rng, duration: float) -> tuple[Gesture, ...]:
    gestures = []
    for k in range(60):  # many head gestures, some overlapping, some multi-cycle
        start = float(rng.uniform(0.0, duration - 0.8))
        length = float(rng.uniform(0.2, 0.7))
        kind = ("nod", "swing")[k % 2]
        direction = ("up-down", "left-right", "down-right")[k % 3] if kind == "nod" else "left"
        cycles = 1 + (k % 5 == 0) * 2 if kind == "nod" else 1
        gestures.append(
            Gesture(
                kind,
                direction,
                start=start,
                duration=length,
                amplitude=float(rng.uniform(0.0, 12.0)),
                delta=0.0,
                cycles=cycles,
                decay=0.25 if cycles > 1 else 0.0,
            )
        )
    for k, direction in enumerate(FACE_DIRECTIONS):
        gestures.append(
            Gesture("gaze", direction, start=0.1 + 0.3 * k, duration=0.5, amplitude=8.0 + k)
        )
    for k, kind in enumerate(("blink", "brow-raise", "frown") * 3):
        start, weight = 0.2 + 0.25 * k, 0.3 + 0.07 * k
        gestures.append(Gesture(kind, "both", start=start, duration=0.22, amplitude=weight))
    gestures.append(Gesture("nod", "up-down", start=0.5, duration=0.4, amplitude=0.0))  # still
    return tuple(sorted(gestures, key=lambda g: g.start))


def rich_script(seed: int = 17) -> Script:
    """Non-ASCII text, a mouth, 78 gestures of every kind, tracks with edge values."""
    rng = np.random.default_rng(seed)
    words = _words(rng)
    duration = round(words[-1].end + 0.5, 4)
    speech = Speech(
        text=TEXT,
        words=words,
        phonemes=_phonemes(words),
        sentences=((words[0].start, words[1].end), (words[2].start, words[-1].end)),
        duration=duration,
        backend="estimate",
    )
    timeline = Timeline(_gestures(rng, duration), duration=duration, meta={"model": "édge"})
    tracks = render(timeline, fps=25.0)
    channels = {name: np.array(values, dtype=float) for name, values in tracks.channels.items()}
    # Values a writer must still write as Python would: -0.0, tiny, huge, halves, ties.
    edges = [-0.0, 1e-12, -1e-12, 359.99999, -359.99995, 0.00005, -0.00005, 1e6 + 0.5, 12.34565]
    channels["yaw"][: len(edges)] = edges
    channels["pitch"][-3:] = [-0.0, -4e-7, 4e-7]
    tracks = Tracks(fps=25.0, channels=channels)
    script = Script(speech=speech, timeline=timeline, tracks=tracks, meta={"seed": str(seed)})
    return replace(script, tracks=with_mouth(script.tracks, speech))


def one_frame_script() -> Script:
    """One word, one gesture and tracks of a single frame."""
    speech = Speech(
        text="Hi.",
        words=(TimedWord("Hi", 0, 2, 0.0, 0.04),),
        phonemes=(TimedPhoneme("HH", 0.0, 0.02, 0, None), TimedPhoneme("AY1", 0.02, 0.04, 0, 1)),
        duration=0.04,
        backend="estimate",
    )
    timeline = Timeline(
        (Gesture("nod", "up-down", start=0.0, duration=0.04, amplitude=-0.0 + 3.0),),
        duration=0.04,
    )
    tracks = Tracks(fps=25.0, channels={"pitch": [-0.0], "yaw": [1e-9], "roll": [-2.5]})
    return Script(speech=speech, timeline=timeline, tracks=tracks, meta={})


def empty_script() -> Script:
    """No words, phonemes or gestures; still tracks (two frames of zeros)."""
    speech = Speech(text="", words=(), duration=0.04, backend="estimate")
    timeline = Timeline((), duration=0.04)
    tracks = Tracks(fps=25.0, channels={"pitch": [0.0, 0.0], "yaw": [0.0, -0.0], "roll": [0, 0]})
    return Script(speech=speech, timeline=timeline, tracks=tracks, meta={})


SCRIPTS = {"rich": rich_script, "one-frame": one_frame_script, "empty": empty_script}
