"""The workers' sentence: analysed in a thread while espeak speaks it in another
(asa.pipeline.speak_overlapped), with the same bytes and errors as one after the other."""

from __future__ import annotations

import io
import os
import threading
from concurrent.futures import ThreadPoolExecutor

import pytest

import asa.pipeline as pipeline
from asa.errors import AsaError, ParameterError
from asa.formats import FORMATS
from asa.pipeline import speak_analysed, speak_overlapped
from asa.settings import Settings
from asa.speech import espeak, synthesize


@pytest.fixture(scope="module")
def helper():
    with ThreadPoolExecutor(1) as executor:
        yield executor


def _json_bytes(script) -> bytes:
    buffer = io.BytesIO()
    FORMATS["json"].writer(script, buffer)
    return buffer.getvalue()


CASES = [
    ("The city council said on Tuesday that the old bridge would close.", {"seed": 3}, ()),
    ("*Never* say THAT again, Bob. Is it 3.5 km to Zürich?", {"seed": 11}, ("bridge",)),
    ("We walked home slowly.", {"seed": 5, "face": False, "mouth": False}, ()),
    ("Well, they did win in the end.", {"seed": 8, "expressivity": 1.7}, ("win",)),
    ("Nobody saw it coming.", {"seed": 2, "voice": "en-gb+f3", "rate": 210, "pitch": 60}, ()),
]


@pytest.mark.parametrize(("text", "fields", "given"), CASES)
@pytest.mark.parametrize("frames", [True, False])
def test_overlapped_speech_is_byte_identical_to_speak_analysed(helper, text, fields, given, frames):
    settings = Settings(backend="espeak", **fields)
    script, document = speak_analysed(text, settings, given=given, frames=frames)
    overlapped, overlapped_document = speak_overlapped(
        text, settings, given=given, frames=frames, helper=helper
    )
    assert _json_bytes(overlapped) == _json_bytes(script)
    assert overlapped.speech.audio.tobytes() == script.speech.audio.tobytes()
    assert overlapped.tracks.channels.keys() == script.tracks.channels.keys()
    for name, values in script.tracks.channels.items():
        assert overlapped.tracks.channels[name].tobytes() == values.tobytes(), name
    assert overlapped_document == document


def test_a_model_that_cannot_be_read_is_the_same_first_error(helper, tmp_path):
    missing = str(tmp_path / "missing.json")
    settings = Settings(backend="espeak", model=missing)
    with pytest.raises(ParameterError) as sequential:
        speak_analysed("Hello there.", settings)
    with pytest.raises(ParameterError) as overlapped:
        speak_overlapped("Hello there.", settings, helper=helper)
    assert str(overlapped.value) == str(sequential.value)


def _library_is_free() -> bool:
    # From another thread: the lock of a synthesis left behind would be held.
    free = []

    def probe():
        if espeak._LOCK.acquire(blocking=False):
            espeak._LOCK.release()
            free.append(True)

    thread = threading.Thread(target=probe)
    thread.start()
    thread.join()
    return bool(free)


def test_an_analysis_that_fails_while_espeak_speaks_is_raised_and_frees_espeak(helper, monkeypatch):
    def broken(segmented, *, given=()):
        raise AsaError("the tagger broke")

    monkeypatch.setattr(pipeline, "analyze_segmented", broken)
    with pytest.raises(AsaError, match="the tagger broke"):
        speak_overlapped("The speech goes on meanwhile.", Settings(), helper=helper)
    assert _library_is_free()
    assert synthesize("Still speaking.").words


def _crash_while_analysing(word: str) -> None:
    """Run in a worker: from now on, its analysis of a text holding ``word`` ends the
    process (as a fault in the tagger's C code would), while espeak speaks the text."""

    analysed = pipeline._analysed

    def crashing(segmented, model, given):
        if word in segmented.text:
            os._exit(9)
        return analysed(segmented, model, given)

    pipeline._analysed = crashing


def test_a_worker_that_dies_during_the_overlapped_analysis_is_a_json_error(make_client, read_until):
    from asa.serve.workers import WorkerPool

    small = WorkerPool(workers=1, max_queue=4, model=None, backend="espeak")
    small.start()
    try:
        small.submit(_crash_while_analysing, "Doomed").result()
        before = small.pids()
        client = make_client(pool_=small)
        with client.websocket_connect("/stream") as ws:
            ws.receive_json()
            ws.send_json({"type": "speak", "text": "Doomed words are spoken."})
            error = read_until(ws, kinds=("error",))[-1]
            assert error["status"] == 503 and error["utterance"] == 1
            assert "restarted" in error["message"]
            ws.send_json({"type": "speak", "text": "Doomed words, again."})
            messages = read_until(ws)
        spoken = [m for m in messages if isinstance(m, dict) and m["type"] == "sentence"]
        assert [m["utterance"] for m in spoken] == [2]
        assert small.pids() and small.pids() != before
    finally:
        small.close()
