"""Cost of lip sync (visemes and mouth tracks) against speech synthesis, on the 615-word text.

Run: .venv/bin/python benchmarks/bench_lipsync.py [--words 600] [--repeat 7] [--fps 25]

1. The benchmark text of ``bench_speak.py`` (examples/newscast.txt, then the bootstrap
   texts, cut at the first sentence end after ``--words`` words: 615 words) is spoken once
   with ``asa.speech.synthesize(text, backend="espeak")``; its time, the median of
   ``--repeat`` runs, is the synthesis time.
2. Lip sync of that speech, as ``asa speak`` does it: the viseme timeline
   (:func:`asa.lipsync.viseme_cues`) and the mouth channels and viseme weights added to
   the tracks at ``--fps`` (:func:`asa.lipsync.with_mouth`); the median of ``--repeat``
   runs, and its ratio to synthesis. Target: <= 5%. The Rhubarb cues (only for the
   ``rhubarb`` format) are timed and printed apart.
3. Where the ``rhubarb`` program (Rhubarb Lip Sync) is on PATH, it is run on the same WAV
   with the text as its dialog file, and the share of the speech's time during which its
   mouth shape and ours agree is printed (its extended shapes G, H, X on, as ours). Where
   it is not, the comparison is skipped with the reason: nothing is downloaded.
"""

from __future__ import annotations

import argparse
import io
import json
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_speak import build_text

TARGET = 0.05


def _median_time(function, repeat: int) -> tuple[float, object]:
    times, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def _agreement(ours, theirs, duration: float, step: float = 0.01) -> float:
    """Share of [0, duration] (sampled every ``step`` s) where both show the same shape."""
    grid = np.arange(0.0, duration, step)

    def shape_at(cues):
        starts = np.array([c[0] for c in cues])
        index = np.clip(np.searchsorted(starts, grid, side="right") - 1, 0, len(cues) - 1)
        return np.array([cues[i][2] for i in index])

    return float(np.mean(shape_at(ours) == shape_at(theirs)))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--words", type=int, default=600)
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--fps", type=float, default=25.0)
    args = parser.parse_args()

    from asa.formats.wav import write_wav_stream
    from asa.lipsync import clear_caches, rhubarb_cues, viseme_cues, with_mouth
    from asa.speech import synthesize
    from huge.tracks import Tracks

    text = build_text(args.words)
    n_words = len(text.split())
    synthesis, speech = _median_time(lambda: synthesize(text, backend="espeak"), args.repeat)
    n_frames = int(np.floor(speech.duration * args.fps)) + 1
    head = Tracks(fps=args.fps, channels={c: np.zeros(n_frames) for c in ("pitch", "yaw", "roll")})

    def lip_sync():
        clear_caches()  # every run starts from the phonemes, as for a new speech
        return viseme_cues(speech), with_mouth(head, speech)

    lips, (cues, _) = _median_time(lip_sync, args.repeat)

    def rhubarb():
        clear_caches()
        return rhubarb_cues(speech)

    rhubarb_time, shapes = _median_time(rhubarb, args.repeat)
    ratio = lips / synthesis
    print(
        f"text: {n_words} words, {speech.duration:.1f} s of speech, {len(speech.phonemes)} "
        f"phonemes, {len(cues)} viseme cues, {n_frames} frames at {args.fps:g} fps"
    )
    print(f"synthesis (espeak):           {synthesis * 1000:8.1f} ms (median of {args.repeat})")
    print(f"visemes + mouth tracks:       {lips * 1000:8.1f} ms = {ratio:.1%} of synthesis")
    print(f"rhubarb cues (format only):   {rhubarb_time * 1000:8.1f} ms")
    print(f"target <= {TARGET:.0%}: {'met' if ratio <= TARGET else 'NOT met'}")

    program = shutil.which("rhubarb")
    if program is None:
        print("rhubarb comparison: skipped: the rhubarb program is not on PATH (no download)")
        return 0 if ratio <= TARGET else 1
    with tempfile.TemporaryDirectory() as folder:
        wav, dialog, out = (Path(folder) / n for n in ("take.wav", "take.txt", "rhubarb.json"))
        buffer = io.BytesIO()
        write_wav_stream(speech, buffer)
        wav.write_bytes(buffer.getvalue())
        dialog.write_text(text, encoding="utf-8")
        subprocess.run(
            [program, "-f", "json", "-o", str(out), "--dialogFile", str(dialog), str(wav)],
            check=True,
            capture_output=True,
        )
        theirs = [
            (c["start"], c["end"], c["value"]) for c in json.loads(out.read_text())["mouthCues"]
        ]
    ours = [(c.start, c.end, c.value) for c in shapes]
    share = _agreement(ours, theirs, speech.duration)
    print(f"rhubarb comparison: same shape {share:.1%} of the time")
    return 0 if ratio <= TARGET else 1


if __name__ == "__main__":
    raise SystemExit(main())
