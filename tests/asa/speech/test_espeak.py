"""The espeak backend: libespeak-ng audio with phoneme timing (bundled library)."""

from __future__ import annotations

import ctypes.util
import os
import subprocess
import sys
import threading
from dataclasses import replace

import numpy as np
import pytest

from asa.lexical import SpokenWord
from asa.speech import espeak, stressed_vowel_onsets, synthesize, write_wav

from .conftest import check_timing, needs_espeak, read_wav

pytestmark = needs_espeak

TEXT = "Hello world, this is a test of head nods. Do you agree?"


@pytest.fixture(scope="module")
def speech():
    return espeak.synthesize(TEXT)


def test_timings_are_monotone_and_phonemes_lie_inside_their_words(speech):
    check_timing(speech)
    assert [w.text for w in speech.words] == [
        "Hello", "world", "this", "is", "a", "test", "of", "head", "nods", "Do", "you", "agree",
    ]  # fmt: skip
    for i, w in enumerate(speech.words):
        own = [p for p in speech.phonemes if p.word == i]
        assert own, f"word {w.text!r} has no phonemes"
        # A word's onset is its first phoneme, its end the end of its last one.
        assert w.start == own[0].start
        assert w.end == max(p.end for p in own)


def test_last_phoneme_ends_with_the_audio(speech):
    audio_seconds = len(speech.audio) / speech.sample_rate
    assert speech.sample_rate == 22050
    assert speech.audio.dtype == np.int16
    assert abs(speech.phonemes[-1].end - audio_seconds) <= 0.010
    assert speech.duration == pytest.approx(audio_seconds)
    # The audio is speech, not silence.
    assert np.abs(speech.audio.astype(np.int32)).max() > 1000


def test_sentences_are_timed_and_separated_by_a_pause(speech):
    assert len(speech.sentences) == 2
    (s1, e1), (s2, e2) = speech.sentences
    assert s1 == speech.words[0].start and e1 == speech.words[8].end
    assert s2 == speech.words[9].start and e2 == speech.words[-1].end
    assert s2 - e1 > 0.1
    pauses = [p for p in speech.phonemes if p.word is None]
    assert pauses and all(p.symbol.startswith("_") for p in pauses)


def test_vowels_carry_stress_and_onsets_point_at_the_stressed_vowel(speech):
    hello = [p for p in speech.phonemes if p.word == 0]
    assert [(p.symbol, p.stress) for p in hello] == [("h", None), ("@", 0), ("l", None), ("oU", 1)]
    onsets = stressed_vowel_onsets(speech)
    assert onsets[0] == hello[3].start
    agree = [p for p in speech.phonemes if p.word == 11]
    primary = [p for p in agree if p.stress == 1]
    assert len(primary) == 1 and onsets[11] == primary[0].start
    assert primary[0] is not agree[0]  # a-GREE: stress on the second syllable


def test_rate_300_is_shorter_than_rate_120():
    fast = espeak.synthesize("The quick brown fox jumps over the lazy dog.", rate=300)
    slow = espeak.synthesize("The quick brown fox jumps over the lazy dog.", rate=120)
    assert fast.duration < 0.7 * slow.duration
    for s in (fast, slow):
        check_timing(s)
        assert abs(s.phonemes[-1].end - len(s.audio) / s.sample_rate) <= 0.010


def test_pitch_changes_the_audio_not_the_words():
    low = espeak.synthesize("Good morning.", pitch=10)
    high = espeak.synthesize("Good morning.", pitch=90)
    assert [w.text for w in low.words] == [w.text for w in high.words]
    assert not np.array_equal(low.audio[: len(high.audio)], high.audio[: len(low.audio)])


def test_same_input_gives_identical_timing_whatever_came_before():
    # espeak's pitch flutter carries over between calls (and moves the timing); the backend
    # turns it off.
    a = espeak.synthesize("Nod twice, then stop.", voice="en-us", rate=200)
    espeak.synthesize("Something else entirely, and longer than that.", rate=300)
    b = espeak.synthesize("Nod twice, then stop.", voice="en-us", rate=200)
    assert len(a.audio) == len(b.audio)
    assert a.words == b.words and a.phonemes == b.phonemes


@pytest.mark.parametrize(
    "voice",
    [
        "en-us",  # roughness: every 2nd glottal cycle of some vowels, counted across calls
        "en-us+f2",  # breath noise from espeak's own generator (seeded from the clock)
        "en-us+caleb",  # a Klatt voice, whose noise comes from the C library's rand()
    ],
)
def test_same_text_gives_identical_samples_whatever_was_spoken_before(voice):
    target = "The clouds gather."
    others = [
        "Hello world, this is a test.",
        "I wasn't sure what to expect.",
        "Do you agree?",
        "Several members argued that the plan would cut funding.",
    ]
    takes = [espeak.synthesize(target, voice=voice).audio]
    for other in others:
        espeak.synthesize(other, voice=voice)
        # Another voice in between changes more of the library's state.
        espeak.synthesize(other, voice="en-gb+m3", rate=260)
        takes.append(espeak.synthesize(target, voice=voice).audio)
    assert all(t.dtype == np.int16 and len(t) > 10000 for t in takes)
    for take in takes[1:]:
        assert np.array_equal(take, takes[0])


def test_a_sentence_sounds_the_same_on_its_own_and_after_another():
    alone = espeak.synthesize("The clouds gather.")
    espeak.synthesize("Something else entirely, and longer than that.")
    both = espeak.synthesize("Nod twice. The clouds gather.")
    # Sentences are synthesized one by one: the second is the tail of the audio.
    assert np.array_equal(both.audio[-len(alone.audio) :], alone.audio)


def test_audio_is_byte_identical_from_run_to_run():
    program = (
        "import hashlib; from asa.speech import espeak; "
        "s = espeak.synthesize('Nod twice, then stop.'); "
        "print(hashlib.sha256(s.audio.tobytes()).hexdigest())"
    )
    runs = [
        subprocess.run(
            [sys.executable, "-c", program], capture_output=True, text=True, check=True
        ).stdout
        for _ in range(2)
    ]
    assert runs[0] == runs[1] and len(runs[0].strip()) == 64


@pytest.mark.skipif(
    ctypes.util.find_library("espeak-ng") is None,
    reason="no system libespeak-ng (Debian: apt-get install libespeak-ng1)",
)
def test_the_system_library_finds_its_data_and_gets_the_steady_voices():
    program = """
from asa.speech import espeak
takes = []
for other in ("Hello world, this is a test.", "Nod."):
    takes.append(espeak.synthesize("The clouds gather.").audio.tobytes())
    espeak.synthesize(other)
engine = espeak._engine()
print(engine.description.split()[0], engine.steady, len(takes), len(set(takes)))
"""
    env = {**os.environ, "ASA_ESPEAK_LIBRARY": "system"}
    out = subprocess.run(
        [sys.executable, "-c", program], capture_output=True, text=True, check=True, env=env
    ).stdout
    assert out.split() == ["system", "True", "2", "1"]


def test_sentence_by_sentence_offsets_add_up():
    one = espeak.synthesize("First part here.")
    two = espeak.synthesize("Second part now.")
    both = espeak.synthesize("First part here. Second part now.")
    assert len(both.audio) == len(one.audio) + len(two.audio)
    offset = one.duration
    for w2, wb in zip(two.words, both.words[3:], strict=True):
        assert wb.start == pytest.approx(w2.start + offset)
        assert wb.char_start == w2.char_start + len("First part here. ")


def test_a_long_sentence_is_cut_into_bounded_chunks(monkeypatch):
    from asa.speech import _common

    text = ", ".join(["one more word"] * 12) + "."
    calls = []
    original = espeak._Engine.synth

    def spy(self, piece):
        calls.append(piece)
        return original(self, piece)

    monkeypatch.setattr(espeak, "chunk_spans", lambda t: _common.chunk_spans(t, limit=60))
    monkeypatch.setattr(espeak._Engine, "synth", spy)
    speech = espeak.synthesize(text)
    assert len(calls) > 2 and all(len(c) <= 60 for c in calls)
    assert len(speech.words) == 36
    check_timing(speech)


def test_numbers_and_accents_map_to_the_written_word():
    speech = espeak.synthesize("In 1990 the café closed.")
    assert [w.text for w in speech.words] == ["In", "1990", "the", "café", "closed"]
    number = [p for p in speech.phonemes if p.word == 1]
    assert len(number) > 8  # "nineteen (hundred) ninety" is many phonemes, one written word
    check_timing(speech)


def test_voices_are_listed_and_a_variant_is_accepted():
    voices = espeak.list_voices()
    assert "en-us" in voices and "en-gb" in voices and voices == sorted(voices)
    speech = espeak.synthesize("Hi there.", voice="en-gb+f3")
    assert speech.words[0].text == "Hi"


def test_threads_take_turns_on_the_library():
    texts = ["Alpha beta gamma.", "One two three four.", "Red green blue."]
    alone = {t: espeak.synthesize(t) for t in texts}
    results = {}

    def work(t):
        results[t] = espeak.synthesize(t)

    threads = [threading.Thread(target=work, args=(t,)) for t in texts * 2]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for t in texts:
        assert results[t].phonemes == alone[t].phonemes
        assert np.array_equal(results[t].audio, alone[t].audio)


def test_wav_file_is_valid_and_holds_the_audio(tmp_path, speech):
    path = write_wav(speech, tmp_path / "out.wav")
    samples, rate = read_wav(path)
    assert rate == speech.sample_rate
    assert np.array_equal(samples, speech.audio)
    assert [p.name for p in tmp_path.iterdir()] == ["out.wav"]


def test_auto_uses_espeak_when_it_loads():
    assert synthesize("Yes.").backend == "espeak"


def test_symbols_next_to_a_word_belong_to_it_and_a_lone_emoji_to_none():
    speech = espeak.synthesize("Pay 10% now 😀 please.")
    assert [w.text for w in speech.words] == ["Pay", "10", "now", "please"]
    ten = [p.symbol for p in speech.phonemes if p.word == 1]
    assert len(ten) > 6  # "ten percent": the % is read with its number
    spoken = [p for p in speech.phonemes if p.word is None and not p.symbol.startswith("_")]
    assert spoken, "the emoji is read out, but belongs to no word of the text"
    now, please = speech.words[2], speech.words[3]
    assert all(now.end <= p.start and p.end <= please.start for p in spoken)
    check_timing(speech)


def test_without_stress_marks_cmudict_stress_goes_on_the_vowels():
    # espeak-ng 1.51 (Debian's) puts no stress marks on phoneme events.
    marked = espeak.synthesize("Tomorrow, hello.")
    bare = tuple(replace(p, stress=0 if p.stress is not None else None) for p in marked.phonemes)
    restored = espeak._cmudict_stress(marked.words, bare)
    tomorrow = [(p.symbol, p.stress) for p in restored if p.word == 0 and p.stress is not None]
    assert [s for _, s in tomorrow] == [0, 1, 2]  # T AH0 M AA1 R OW2
    assert stressed_vowel_onsets(replace(marked, phonemes=restored)) == stressed_vowel_onsets(
        marked
    )


def test_merged_words_get_the_last_phonemes_of_the_first():
    tokens = [SpokenWord("has", 0, 3, 0), SpokenWord("been", 4, 8, 0), SpokenWord("done", 9, 13, 0)]
    symbols = ["h", "a", "z", "b", "i:", "n", "_", "d", "V", "n"]
    owner = [0, 0, 0, 0, 0, 0, None, 2, 2, 2]
    counts = {"has": 3, "been": 3, "done": 3}
    espeak._share_merged(owner, symbols, 0, range(3), tokens, counts.__getitem__)
    assert owner == [0, 0, 0, 1, 1, 1, None, 2, 2, 2]


def test_modifiers_follow_their_phoneme_and_skipped_words_stay_skipped():
    tokens = [
        SpokenWord("of", 0, 2, 0),
        SpokenWord("the", 3, 6, 0),
        SpokenWord("x", 7, 8, 0),
        SpokenWord("y", 9, 10, 0),
    ]
    # "of the" said as one word, with a palatal modifier after the vowel of "the".
    symbols = ["V", "v", "D", "I2", ";", "w", "aI"]
    owner = [0, 0, 0, 0, 0, 2, 2]
    counts = {"of": 2, "the": 2, "x": 3, "y": 2}
    espeak._share_merged(owner, symbols, 0, range(4), tokens, counts.__getitem__)
    # "y" got nothing and "x" holds only its own two of three phonemes: y was skipped.
    assert owner == [0, 0, 1, 1, 1, 2, 2]


def test_words_espeak_says_together_each_get_their_own_time():
    # espeak speaks "has been", "of the", "p.m." and "Nov. and" as single words.
    text = "The work has been done in the spring of the year, at 5 p.m. on Nov. and Dec. days."
    speech = synthesize(text, backend="espeak")
    check_timing(speech)
    for word in speech.words:
        assert word.end > word.start, word
    by_word = {}
    for phoneme in speech.phonemes:
        if phoneme.word is not None:
            by_word.setdefault(speech.words[phoneme.word].text, []).append(phoneme.symbol)
    assert by_word["been"][0] == "b" and by_word["has"][-1] == "z"
    assert by_word["and"][-1] == "d"


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the layout looked for is Linux's")
def test_the_bundled_library_is_found_where_espeakng_loader_says_without_importing_it():
    import espeakng_loader

    found = espeak._bundled_on_linux()
    assert found == (espeakng_loader.get_library_path(), espeakng_loader.get_data_path())
