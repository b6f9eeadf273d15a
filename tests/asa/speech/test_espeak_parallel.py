"""Two processes speaking one text (espeak.Synthesis): the same bytes as speaking it in order."""

from __future__ import annotations

import io
import multiprocessing
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from asa.errors import ParameterError, SpeechBackendError
from asa.formats import FORMATS
from asa.lexical.analyze import analyze_segmented, segment
from asa.speech import espeak, start_synthesis
from asa.speech._common import chunk_spans

from .conftest import check_timing, needs_espeak

pytestmark = [
    needs_espeak,
    pytest.mark.skipif(not hasattr(os, "fork"), reason="os.fork is POSIX only"),
]

SUBJECTS = ["The council", "Nobody", "My sister", "The old captain", "It", "Dr. Lee"]
VERBS = ["has been", "said", "would cut", "argued", "saw", "wasn't sure"]
ENDS = [
    "that the plan of the city was wrong",
    "the clouds gather since Tuesday",
    "about 1990, or maybe 1991",
    "the bridge, the river and the road",
    "what to expect at 10:30 p.m.",
]


def _text(rng: np.random.Generator, sentences: int) -> str:
    """A multi-sentence text drawn from the lists above (questions and exclamations too)."""
    out = []
    for _ in range(sentences):
        mark = rng.choice([".", ".", "?", "!"])
        words = [rng.choice(SUBJECTS), rng.choice(VERBS), rng.choice(ENDS)]
        out.append(" ".join(words) + mark)
    return " ".join(out)


@pytest.fixture(autouse=True)
def threads_of_earlier_tests_do_not_count(monkeypatch):
    # Other tests of the session leave idle threads behind (a queue feeder, a server's):
    # only the threads started during a test keep its synthesis in one process. A real
    # asa speak runs none (the Ctrl+C test below runs one as it is).
    before = threading.active_count()
    monkeypatch.setattr(espeak, "_other_threads", lambda: threading.active_count() > before)


@pytest.fixture
def forks(monkeypatch):
    """The pids of the processes the synthesis forks during a test."""
    pids = []
    fork = os.fork

    def spy():
        pid = fork()
        if pid:
            pids.append(pid)
        return pid

    monkeypatch.setattr(os, "fork", spy)
    return pids


def _sequential(monkeypatch, text, **options):
    with monkeypatch.context() as m:
        m.setattr(espeak, "_may_fork", lambda *a: False)
        return espeak.synthesize(text, **options)


def _same(a, b) -> None:
    assert a.audio.dtype == b.audio.dtype == np.int16
    assert a.audio.tobytes() == b.audio.tobytes()
    assert a.words == b.words
    assert a.phonemes == b.phonemes
    assert a.sentences == b.sentences
    assert (a.duration, a.sample_rate, a.text) == (b.duration, b.sample_rate, b.text)


def _lock_free() -> bool:
    # The library's lock is reentrant: ask from another thread.
    free = []

    def attempt():
        if espeak._LOCK.acquire(blocking=False):
            free.append(True)
            espeak._LOCK.release()

    worker = threading.Thread(target=attempt)
    worker.start()
    worker.join()
    return bool(free)


def _gone(pid: int) -> bool:
    # Reaped: no longer a child of this process.
    try:
        os.waitpid(pid, os.WNOHANG)
    except ChildProcessError:
        return True
    return False


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_two_processes_give_the_bytes_of_one(monkeypatch, forks, seed):
    text = _text(np.random.default_rng(seed), 14)
    pieces = len(chunk_spans(segment(text)))
    assert pieces >= 10
    alone = _sequential(monkeypatch, text)
    assert forks == []
    delivered = []
    results = espeak._Helper.results

    def spy(self):
        got = results(self)
        delivered.append((sorted(got), self.claims[0]))
        return got

    monkeypatch.setattr(espeak._Helper, "results", spy)
    shared = espeak.synthesize(text)
    assert len(forks) == 1 and _gone(forks[0])
    # The helper spoke the pieces from where this process stopped to the end.
    [(helped, front)] = delivered
    assert helped and helped[-1] == pieces - 1
    assert set(range(front)) | set(helped) == set(range(pieces))
    _same(shared, alone)
    check_timing(shared)


@pytest.mark.parametrize(
    "voice", ["en-gb", "en-029", "en-gb-scotland", "en-gb-x-rp", "en-us-nyc", "en-shaw"]
)
def test_every_plain_english_voice_is_spoken_alike_in_two_processes(monkeypatch, forks, voice):
    text = _text(np.random.default_rng(7), 14)
    options = {"voice": voice, "rate": 230, "pitch": 35}
    alone = _sequential(monkeypatch, text, **options)
    shared = espeak.synthesize(text, **options)
    assert len(forks) == 1
    _same(shared, alone)


def test_whichever_process_speaks_a_piece_it_sounds_the_same(monkeypatch, forks):
    # The helper takes pieces from the end; make this process slow to start, so that the
    # helper speaks most of them, then quick, so that this one does.
    text = _text(np.random.default_rng(3), 14)
    alone = _sequential(monkeypatch, text)
    for head_start in (True, False):
        with espeak.start(text) as synthesis:
            if head_start:
                threading.Event().wait(0.3)
            _same(synthesis.speech(), alone)
    assert len(forks) == 2 and all(_gone(pid) for pid in forks)


def test_the_pipeline_tags_while_espeak_speaks_and_gets_the_same_script(monkeypatch, forks):
    from asa.pipeline import speak

    text = _text(np.random.default_rng(4), 14)
    shared = speak(text, backend="espeak", seed=5)
    assert len(forks) == 1
    with monkeypatch.context() as m:
        m.setattr(espeak, "_may_fork", lambda *a: False)
        alone = speak(text, backend="espeak", seed=5)
    _same(shared.speech, alone.speech)
    for name in ("json", "bml", "wav"):
        written = []
        for script in (shared, alone):
            stream = io.BytesIO()
            FORMATS[name].writer(script, stream)
            written.append(stream.getvalue())
        assert written[0] == written[1], name


def test_start_synthesis_then_analysis_equals_analyze_then_synthesize(forks):
    text = _text(np.random.default_rng(5), 14)
    segmented = segment(text)
    with start_synthesis(segmented, backend="espeak") as synthesis:
        document = analyze_segmented(segmented)
        speech = synthesis.speech()
    assert len(forks) == 1
    _same(speech, espeak.synthesize(document))


def test_short_texts_variants_and_threads_are_spoken_here(forks):
    long_text = _text(np.random.default_rng(6), 14)
    espeak.synthesize("Short. Text.")  # below PARALLEL_MIN_CHARS
    espeak.synthesize(long_text, voice="en-us+f2")  # breath noise carries over: in order
    worker = threading.Thread(target=espeak.synthesize, args=(long_text,))
    worker.start()  # two threads in the process: no fork
    worker.join()
    assert forks == []


def test_the_environment_can_keep_it_in_one_process(monkeypatch, forks):
    text = _text(np.random.default_rng(6), 14)
    monkeypatch.setenv("ASA_ESPEAK_PROCESSES", "1")
    alone = espeak.synthesize(text)
    assert forks == []
    monkeypatch.setenv("ASA_ESPEAK_PROCESSES", "2")
    _same(espeak.synthesize(text), alone)
    assert len(forks) == 1
    monkeypatch.setenv("ASA_ESPEAK_PROCESSES", "many")
    with pytest.raises(ParameterError, match=r"ASA_ESPEAK_PROCESSES='many': give 1 .* or 2"):
        espeak.synthesize("Short.")
    assert _lock_free()


def _may_fork_here(queue) -> None:
    text = _text(np.random.default_rng(6), 14)
    with espeak._LOCK:
        engine = espeak._engine()
        may_fork = espeak._may_fork(engine, "en-us", chunk_spans(segment(text)))
        queue.put((may_fork, espeak._other_threads()))


def test_multiprocessing_workers_never_fork():
    # asa serve and asa batch speak in spawned multiprocessing workers.
    context = multiprocessing.get_context("spawn")
    queue = context.Queue()
    worker = context.Process(target=_may_fork_here, args=(queue,))
    worker.start()
    try:
        # Refused as a worker, not for threads (the worker runs none).
        assert queue.get(timeout=120) == (False, False)
    finally:
        worker.join(timeout=60)
    with espeak._LOCK:
        text = _text(np.random.default_rng(6), 14)
        assert espeak._may_fork(espeak._engine(), "en-us", chunk_spans(segment(text)))


@pytest.mark.parametrize("error", [KeyboardInterrupt, ParameterError])
def test_an_error_while_it_speaks_leaves_no_process(forks, error):
    text = _text(np.random.default_rng(8), 14)
    with pytest.raises(error), espeak.start(text):
        assert len(forks) == 1
        raise error("stop")
    assert _gone(forks[0])
    assert _lock_free()


def test_a_failing_helper_is_made_up_for_here(monkeypatch, forks):
    text = _text(np.random.default_rng(9), 14)
    alone = _sequential(monkeypatch, text)
    parent = os.getpid()
    piece = espeak.Synthesis._piece

    def dies_in_the_helper(self, i):
        if os.getpid() != parent:
            if i % 2:
                os._exit(3)  # a crash
            raise MemoryError  # an error
        return piece(self, i)

    monkeypatch.setattr(espeak.Synthesis, "_piece", dies_in_the_helper)
    _same(espeak.synthesize(text), alone)
    assert len(forks) == 1 and _gone(forks[0])


def test_a_library_failure_is_the_one_line_error_it_always_was(monkeypatch, forks):
    text = _text(np.random.default_rng(10), 14)
    synth = espeak._Engine.synth

    def fails_on_the_last(self, piece):
        if piece.startswith(last):
            raise SpeechBackendError("espeak: synthesis failed with status 1")
        return synth(self, piece)

    start, end = chunk_spans(segment(text))[-1]
    last = text[start:end]
    monkeypatch.setattr(espeak._Engine, "synth", fails_on_the_last)
    with pytest.raises(SpeechBackendError) as caught:
        espeak.synthesize(text)
    assert str(caught.value) == "espeak: synthesis failed with status 1"
    assert len(forks) == 1 and _gone(forks[0])


def test_the_duration_limit_names_the_same_length_as_in_order(monkeypatch, forks):
    text = _text(np.random.default_rng(11), 14)
    monkeypatch.setenv("HUGE_MAX_DURATION", "20")
    with pytest.raises(ParameterError, match="HUGE_MAX_DURATION") as in_order:
        _sequential(monkeypatch, text)
    with pytest.raises(ParameterError) as shared:
        espeak.synthesize(text)
    assert str(shared.value) == str(in_order.value)
    assert len(forks) == 1 and _gone(forks[0])


def test_speech_ends_the_synthesis_even_outside_a_with_block(monkeypatch, forks):
    text = _text(np.random.default_rng(11), 14)
    monkeypatch.setenv("HUGE_MAX_DURATION", "20")
    synthesis = espeak.start(text)
    with pytest.raises(ParameterError, match="HUGE_MAX_DURATION"):
        synthesis.speech()
    assert len(forks) == 1 and _gone(forks[0])
    assert _lock_free()
    with pytest.raises(RuntimeError, match="closed"):
        synthesis.speech()


def test_the_command_line_error_leaves_no_process(monkeypatch, forks, tmp_path, capsys):
    from asa.cli import main

    source = tmp_path / "long.txt"
    text = _text(np.random.default_rng(12), 14)
    source.write_text(text, encoding="utf-8")
    # Past the estimate made before synthesis (the words at twice 175 a minute), so that
    # the limit is found while espeak speaks.
    monkeypatch.setenv("HUGE_MAX_DURATION", str(1.3 * len(text.split()) * 60 / 350))
    out = tmp_path / "x.bml"
    assert main(["speak", "-f", str(source), "-o", str(out), "--backend", "espeak"]) == 2
    message = capsys.readouterr().err.strip()
    assert "\n" not in message and "the espeak speech lasts" in message
    assert not out.exists()
    assert len(forks) == 1 and _gone(forks[0])


def _children(pid: int) -> list[int]:
    found = []
    for task in os.listdir(f"/proc/{pid}/task"):
        with open(f"/proc/{pid}/task/{task}/children") as listing:
            found += [int(child) for child in listing.read().split()]
    return found


@pytest.mark.skipif(not os.path.exists("/proc/self/task"), reason="needs Linux /proc")
def test_ctrl_c_while_it_speaks_is_one_line_and_leaves_no_process(tmp_path):
    # Ctrl+C reaches the whole process group, often while espeak is inside its callback.
    source = tmp_path / "long.txt"
    source.write_text(_text(np.random.default_rng(13), 600), encoding="utf-8")
    command = [sys.executable, "-m", "asa", "speak", "-f", str(source), "-o", "x.bml"]
    with subprocess.Popen(
        command, cwd=tmp_path, stderr=subprocess.PIPE, text=True, start_new_session=True
    ) as speaking:
        try:
            helpers: list[int] = []
            deadline = time.monotonic() + 60
            while not helpers and speaking.poll() is None and time.monotonic() < deadline:
                helpers = _children(speaking.pid)
                time.sleep(0.005)
            assert helpers, "the helper process never started"
            time.sleep(0.6)  # past the tagging: this process speaks too
            os.killpg(speaking.pid, signal.SIGINT)
            _, errors = speaking.communicate(timeout=60)
        finally:
            if speaking.poll() is None:
                speaking.kill()
    assert speaking.returncode == 130
    assert errors.strip() == "asa: interrupted"
    assert not (tmp_path / "x.bml").exists()
    time.sleep(0.1)
    for pid in helpers:
        assert not os.path.exists(f"/proc/{pid}") or _zombie_of_init(pid)


def _zombie_of_init(pid: int) -> bool:
    # Reparented and about to be reaped by init: ended all the same.
    with open(f"/proc/{pid}/stat") as stat:
        return stat.read().rsplit(")", 1)[1].split()[0] == "Z"


def test_auto_falls_back_when_espeak_fails_while_it_speaks(monkeypatch, forks):
    # As synthesize(backend="auto") does: a failure during the synthesis, not only at its
    # start, passes the text to the next backend with a warning.
    from asa.speech import BACKENDS, SpeechWarning, synthesize

    text = _text(np.random.default_rng(14), 14)

    def fails(self, piece):
        raise SpeechBackendError("espeak: synthesis failed with status 1")

    monkeypatch.setattr(espeak._Engine, "synth", fails)
    monkeypatch.setitem(BACKENDS, "pyttsx3", _no_pyttsx3)  # the platform voice may vary
    with pytest.warns(SpeechWarning) as in_order:
        expected = synthesize(text)
    segmented = segment(text)
    with pytest.warns(SpeechWarning) as started, start_synthesis(segmented) as synthesis:
        speech = synthesis.speech()
    said = [[str(w.message) for w in record] for record in (in_order, started)]
    assert (
        said[0]
        == said[1]
        == [
            "espeak: synthesis failed with status 1; falling back to pyttsx3",
            "pyttsx3: not here; falling back to estimate",
        ]
    )
    assert speech.backend == expected.backend == "estimate"
    assert speech.words == expected.words and speech.phonemes == expected.phonemes
    assert all(_gone(pid) for pid in forks)


def _no_pyttsx3(*args, **kwargs):
    raise SpeechBackendError("pyttsx3: not here")


def test_the_helpers_samples_are_read_before_it_has_exited(monkeypatch, forks):
    # Its message is the last thing the helper writes: once it is whole, the samples are
    # read into place while the copy's exit (the teardown of a copy of this process) runs.
    text = _text(np.random.default_rng(15), 14)
    alone = _sequential(monkeypatch, text)
    parent, leave = os.getpid(), os._exit

    def lingering_exit(status):
        if os.getpid() != parent:
            time.sleep(30)  # ended sooner by the SIGKILL of Synthesis.close
        leave(status)

    monitored = []
    results = espeak._Helper.results

    def spy(self):
        got = results(self)
        monitored.append(os.waitpid(self._pid, os.WNOHANG))  # (0, 0): still running
        return got

    monkeypatch.setattr(os, "_exit", lingering_exit)
    monkeypatch.setattr(espeak._Helper, "results", spy)
    started = time.monotonic()
    _same(espeak.synthesize(text), alone)
    assert time.monotonic() - started < 20
    assert monitored == [(0, 0)]
    assert len(forks) == 1 and _gone(forks[0])


def test_samples_missing_from_the_helpers_file_are_spoken_here(monkeypatch, forks):
    text = _text(np.random.default_rng(16), 14)
    alone = _sequential(monkeypatch, text)
    parent, write_all = os.getpid(), espeak._write_all

    def loses_half(fd, data):
        if os.getpid() != parent:
            data = memoryview(data)[: len(data) // 2]
        write_all(fd, data)

    delivered = []
    results = espeak._Helper.results

    def spy(self):
        got = results(self)
        delivered.append(got)
        return got

    monkeypatch.setattr(espeak, "_write_all", loses_half)
    monkeypatch.setattr(espeak._Helper, "results", spy)
    _same(espeak.synthesize(text), alone)
    assert delivered == [{}]  # its message listed samples the file does not hold
    assert len(forks) == 1 and _gone(forks[0])


def test_a_failing_write_after_a_shared_speech_leaves_no_file_and_no_process(
    monkeypatch, forks, tmp_path, capsys
):
    # The disk fills up while the WAV is written: exit 2, one line, neither output nor a
    # temporary left, and the helper that spoke half of the text reaped.
    import errno

    from asa.cli import main
    from asa.commands import _outputs

    source = tmp_path / "long.txt"
    source.write_text(_text(np.random.default_rng(17), 14), encoding="utf-8")
    write_to = _outputs.RenderedOutput.write_to

    def fills_the_disk(self, stream):
        if self.size > 1_000_000:  # the WAV
            raise OSError(errno.ENOSPC, "No space left on device")
        write_to(self, stream)

    monkeypatch.setattr(_outputs.RenderedOutput, "write_to", fills_the_disk)
    bml, wav = tmp_path / "x.bml", tmp_path / "x.wav"
    assert main(["speak", "-f", str(source), "-o", str(bml), "--wav", str(wav)]) == 2
    message = capsys.readouterr().err.strip()
    assert message.startswith("asa: error: No space left on device") and "\n" not in message
    assert sorted(p.name for p in tmp_path.iterdir()) == ["long.txt"]
    assert len(forks) == 1 and _gone(forks[0])
