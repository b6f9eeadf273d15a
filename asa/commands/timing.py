"""``asa timing``: speak a text and print the time of each word and phoneme."""

from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from asa.speech.types import Speech

HELP = "speak a text and print the timing of its words and phonemes (table or JSON)"

_MARKS = {1: "'", 2: ","}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from asa.commands._options import add_speech_options
    from asa.textinput import add_text_arguments

    add_text_arguments(parser)
    add_speech_options(parser)
    parser.add_argument("--wav", metavar="OUT.wav", help="write the speech audio to this file")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")
    parser.add_argument(
        "--list-voices", action="store_true", help="print the voices of --backend and exit"
    )


def _as_json(speech: Speech) -> dict:
    from asa.speech import stressed_vowel_onsets

    onsets = stressed_vowel_onsets(speech)
    return {
        "backend": speech.backend,
        "duration": speech.duration,
        "sample_rate": speech.sample_rate,
        "sentences": [list(s) for s in speech.sentences],
        "words": [
            {
                "text": w.text,
                "char_start": w.char_start,
                "char_end": w.char_end,
                "start": w.start,
                "end": w.end,
                "stressed_vowel_onset": onset,
            }
            for w, onset in zip(speech.words, onsets, strict=True)
        ],
        "phonemes": [
            {"symbol": p.symbol, "start": p.start, "end": p.end, "word": p.word, "stress": p.stress}
            for p in speech.phonemes
        ],
    }


def _table(speech: Speech) -> str:
    from asa.speech import stressed_vowel_onsets

    per_word: dict[int, list[str]] = {}
    for p in speech.phonemes:
        if p.word is not None:
            per_word.setdefault(p.word, []).append(_MARKS.get(p.stress, "") + p.symbol)
    onsets = stressed_vowel_onsets(speech)
    audio = f", {speech.sample_rate} Hz audio" if speech.audio is not None else ", no audio"
    lines = [
        f"# backend {speech.backend}, {speech.duration:.3f} s, {len(speech.words)} words, "
        f"{len(speech.sentences)} sentences{audio}",
        f"{'start':>8} {'end':>8} {'stress':>8}  {'word':<16} phonemes",
    ]
    for i, w in enumerate(speech.words):
        onset = "-" if onsets[i] is None else f"{onsets[i]:.3f}"
        phones = " ".join(per_word.get(i, []))
        lines.append(f"{w.start:8.3f} {w.end:8.3f} {onset:>8}  {w.text:<16} {phones}")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    from asa.commands._options import settings_from_arguments
    from asa.errors import ParameterError
    from asa.speech import list_voices, synthesize, write_wav
    from asa.textinput import read_text

    settings = settings_from_arguments(args)
    if args.list_voices:
        backend = "espeak" if settings.backend == "auto" else settings.backend
        voices = list_voices(backend)
        if not voices:
            raise ParameterError(
                f"the {backend} backend has no voices (it gives timing without audio); "
                "list those of --backend espeak or pyttsx3"
            )
        print("\n".join(voices))
        return 0
    text = read_text(args.text, file=args.file)
    # A backend that auto skips gives a SpeechWarning: one "asa: warning:" line.
    speech = synthesize(text, **settings.synthesis())
    if args.wav is not None:
        if speech.audio is None:
            raise ParameterError(
                f"--wav {args.wav}: the {speech.backend} timing has no audio: "
                "use --backend espeak or pyttsx3 without --timing"
            )
        write_wav(speech, args.wav)
    if args.json:
        import json

        json.dump(_as_json(speech), sys.stdout, ensure_ascii=False, indent=1)
        sys.stdout.write("\n")
    else:
        print(_table(speech))
    return 0
