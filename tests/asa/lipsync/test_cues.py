"""Discrete viseme and Rhubarb timelines: frame-safe, and faithful to the phoneme timing."""

from __future__ import annotations

import itertools

import numpy as np

from asa.lipsync import MIN_DURATION, rhubarb_cues, spoken_phones, symbol_set, viseme_cues
from asa.lipsync.cues import cue_timeline
from asa.lipsync.phones import Phone
from asa.lipsync.tables import ARTICULATION, BILABIALS


def _consecutive(cues, duration):
    assert cues[0].start == 0.0
    assert abs(cues[-1].end - duration) < 1e-9
    for a, b in itertools.pairwise(cues):
        assert a.end == b.start and a.value != b.value


def test_cues_cover_the_speech_and_none_is_shorter_than_a_frame(espeak_speech):
    for cues in (viseme_cues(espeak_speech), rhubarb_cues(espeak_speech)):
        _consecutive(cues, espeak_speech.duration)
        assert min(c.duration for c in cues) >= MIN_DURATION - 1e-9


def test_cue_boundaries_lie_within_one_frame_of_phoneme_boundaries(espeak_speech):
    edges = np.array(
        sorted({p.start for p in espeak_speech.phonemes} | {p.end for p in espeak_speech.phonemes})
    )
    for cues in (viseme_cues(espeak_speech), rhubarb_cues(espeak_speech)):
        for cue in cues[1:]:
            nearest = np.min(np.abs(edges - cue.start))
            assert nearest <= MIN_DURATION + 1e-9, cue


def test_every_bilabial_shows_a_closure_at_its_onset(espeak_speech):
    cues = viseme_cues(espeak_speech)
    shapes = rhubarb_cues(espeak_speech)
    starts = np.array([c.start for c in cues])
    rhubarb_starts = np.array([c.start for c in shapes])
    bilabials = [p for p in spoken_phones(espeak_speech) if p.phone in BILABIALS]
    assert len(bilabials) > 20
    for p in bilabials:
        assert cues[np.searchsorted(starts, p.start, side="right") - 1].value == "PP", p
        assert shapes[np.searchsorted(rhubarb_starts, p.start, side="right") - 1].value == "A", p


def test_a_short_closure_is_lengthened_and_a_short_shape_absorbed():
    phones = [
        Phone("sil", 0.0, 0.2),
        Phone("AA", 0.2, 0.4),
        Phone("B", 0.4, 0.42),  # 20 ms: shorter than a frame, but a closure
        Phone("AA", 0.42, 0.6),
        Phone("T", 0.6, 0.62),  # 20 ms: absorbed by the longer neighbour
        Phone("IY", 0.62, 0.9),
        Phone("sil", 0.9, 1.2),
    ]
    cues = cue_timeline(phones, lambda p: ARTICULATION[p].viseme, closure="PP")
    assert [(c.value, round(c.start, 3), round(c.end, 3)) for c in cues] == [
        ("sil", 0.0, 0.2),
        ("aa", 0.2, 0.4),
        ("PP", 0.4, 0.44),  # keeps its onset, grows into the vowel after it
        ("aa", 0.44, 0.6),
        ("ih", 0.6, 0.9),  # the T went to the longer IY
        ("sil", 0.9, 1.2),
    ]


def test_gaps_between_aligned_phones_are_silence(speech_of):
    speech = speech_of([("HH", 0.1), ("AH0", 0.1), ("L", 0.1), ("OW1", 0.2)], gap=0.15)
    assert symbol_set(speech) == "arpabet"
    phones = spoken_phones(speech)
    assert [p.phone for p in phones] == ["sil", "HH", "sil", "AH", "sil", "L", "sil", "OW", "sil"]
    values = [c.value for c in rhubarb_cues(speech)]
    assert values[0] == "X" and values[-1] == "X" and values.count("X") == 5


def test_symbol_sets_are_told_apart(speech_of):
    assert symbol_set(speech_of([("h", 0.1), ("@", 0.1)], backend="espeak")) == "espeak"
    assert symbol_set(speech_of([("p", 0.1), ("E", 0.1)], backend="polly")) == "polly"
    # An aligner's labels are told by their symbols.
    assert symbol_set(speech_of([("HH", 0.1), ("AH0", 0.1)], backend="textgrid")) == "arpabet"
    assert symbol_set(speech_of([("hh", 0.1), ("ah", 0.1)], backend="gentle")) == "arpabet"
    assert symbol_set(speech_of([("h", 0.1), ("@", 0.1), ("aI", 0.1)], backend="x")) == "espeak"


def test_an_unknown_symbol_falls_back_without_failing(speech_of):
    # A newer espeak's variant keeps its known prefix; anything else is neutral.
    speech = speech_of([("aI#", 0.1), ("%%", 0.1), ("m", 0.1)], backend="espeak")
    assert [p.phone for p in spoken_phones(speech)] == ["sil", "AY", "HH", "M", "sil"]


def test_polly_visemes_give_cues(speech_of):
    speech = speech_of([("p", 0.08), ("a", 0.15), ("t", 0.06), ("u", 0.2)], backend="polly")
    assert [c.value for c in viseme_cues(speech)] == ["sil", "PP", "aa", "DD", "ou", "sil"]
    assert [c.value for c in rhubarb_cues(speech)] == ["X", "A", "D", "B", "F", "X"]


def test_speech_without_phonemes_has_no_cues(speech_of):
    speech = speech_of([])
    assert viseme_cues(speech) == [] and rhubarb_cues(speech) == []


def _rule_by_rule(phones, shape_of, closure, least=MIN_DURATION):
    """The frame-safe rule of asa.lipsync.cues read one cue at a time, as a reference."""
    cues = []
    for p in phones:
        shape = shape_of(p.phone)
        if cues and cues[-1][0] == shape:
            cues[-1][2] = p.end
        else:
            cues.append([shape, p.start, p.end])
    out = []
    for i, cue in enumerate(cues):
        following = cues[i + 1] if i + 1 < len(cues) else None
        previous = out[-1] if out else None
        if cue[2] - cue[1] >= least - 1e-9 or (previous is None and following is None):
            out.append(cue)
            continue
        if cue[0] == closure:
            missing = least - (cue[2] - cue[1])
            after = following[2] - following[1] - least if following else -1.0
            before = previous[2] - previous[1] - least if previous else -1.0
            if after >= missing:
                cue[2] += missing
                following[1] = cue[2]
            elif before >= missing:
                cue[1] -= missing
                previous[2] = cue[1]
            out.append(cue)
            continue
        before = previous[2] - previous[1] if previous else -1.0
        after = following[2] - following[1] if following else -1.0
        if before >= after:
            previous[2] = cue[2]
        else:
            following[1] = cue[1]
    merged = []
    for cue in out:
        if merged and merged[-1][0] == cue[0]:
            merged[-1][2] = cue[2]
        else:
            merged.append(cue)
    return [tuple(cue) for cue in merged]


def test_the_cue_table_follows_the_rule_cue_by_cue_to_the_bit():
    rng = np.random.default_rng(5)
    shape = {"a": "A", "b": "B", "c": "C", "d": "A"}.get
    lengths = np.array([0.01, 0.02, 0.03, 0.04, 0.05, 0.1, 0.2])
    for trial in range(3000):
        n = int(rng.integers(1, 12))
        spans = rng.choice(lengths, size=n) * (rng.uniform(0.5, 1.5, size=n) if trial % 2 else 1)
        edges = np.concatenate(([0.0], np.cumsum(spans))).tolist()
        phones = [Phone(str(rng.choice(list("abcd"))), edges[i], edges[i + 1]) for i in range(n)]
        for closure in ("A", "B", "Z"):
            cues = cue_timeline(phones, shape, closure=closure)
            expected = _rule_by_rule(phones, shape, closure)
            assert [(c.value, c.start, c.end) for c in cues] == expected


def test_the_phones_of_a_speech_are_reused_by_a_copy_with_the_same_phonemes(speech_of):
    import dataclasses

    speech = speech_of([("p", 0.1), ("a", 0.2), ("m", 0.1)], backend="espeak")
    phones = spoken_phones(speech)
    shown = dataclasses.replace(speech, text="WORD")  # as the pipeline's shown text
    again = spoken_phones(shown)
    assert again == phones and all(a is b for a, b in zip(again, phones, strict=True))
    longer = dataclasses.replace(speech, duration=speech.duration + 1.0)
    assert spoken_phones(longer)[-1].end == speech.duration + 1.0
    assert viseme_cues(longer)[-1].end == speech.duration + 1.0
