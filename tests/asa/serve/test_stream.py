"""WS /stream in process: order, the running clock, cancel, replay, limits, disconnects."""

from __future__ import annotations

import json
import time

import numpy as np
import pytest

from asa.serve.stream import sentence_chunks

WebSocketDisconnect = pytest.importorskip("starlette.websockets").WebSocketDisconnect
WebSocketDenialResponse = pytest.importorskip("starlette.testclient").WebSocketDenialResponse

THREE = "Good evening. Tonight, *nobody* expected this. The bridge is closed."


def _sentences(messages):
    """(sentence message, its audio bytes) pairs, checking that each audio follows its JSON."""
    pairs = []
    for i, item in enumerate(messages):
        if isinstance(item, dict) and item["type"] == "sentence":
            audio = messages[i + 1]
            assert isinstance(audio, bytes), "a sentence's audio must follow it at once"
            assert len(audio) == 2 * item["audio"]["samples"]
            pairs.append((item, audio))
    return pairs


def test_sentence_chunks_keep_every_character():
    chunks = sentence_chunks(THREE)
    assert [text.strip() for _, text in chunks] == [
        "Good evening.",
        "Tonight, *nobody* expected this.",
        "The bridge is closed.",
    ]
    assert "".join(text for _, text in chunks) == THREE
    assert all(THREE[offset:].startswith(text) for offset, text in chunks)


def test_sentences_arrive_in_order_on_one_running_clock(client, read_until):
    with client.websocket_connect("/stream") as ws:
        assert ws.receive_json()["type"] == "ready"
        ws.send_json({"type": "speak", "text": THREE})
        messages = read_until(ws)
        ws.send_text("And one more thing. Goodbye.")  # plain text is a speak message too
        messages += read_until(ws)
    accepted = [m for m in messages if isinstance(m, dict) and m["type"] == "accepted"]
    assert [(a["utterance"], a["sentences"]) for a in accepted] == [(1, 3), (2, 2)]
    pairs = _sentences(messages)
    assert [m["utterance"] for m, _ in pairs] == [1, 1, 1, 2, 2]
    assert [m["index"] for m, _ in pairs] == [0, 1, 2, 0, 1]
    assert [m["sequence"] for m, _ in pairs] == [1, 2, 3, 4, 5]
    clock = 0.0
    for message, _ in pairs:
        assert message["start"] == pytest.approx(clock, abs=2e-4)  # continuous clock
        rate = message["audio"]["sample_rate"]
        assert message["duration"] == pytest.approx(message["audio"]["samples"] / rate, abs=1e-4)
        assert message["tracks"]["start"] == message["start"]
        assert message["tracks"]["n_frames"] == len(message["tracks"]["channels"]["pitch"])
        for word in message["words"]:
            assert message["start"] <= word["start"] <= word["end"] <= message["end"] + 1e-4
        for gesture in message["gestures"]:
            assert gesture["start"] >= message["start"] - 1e-4
        clock = message["end"]
    done = [m for m in messages if isinstance(m, dict) and m["type"] == "done"]
    assert done[-1]["end"] == pytest.approx(clock, abs=2e-4)
    # A sentence says where it is in the utterance; its text is shown without the markup,
    # and its words' spans refer to that text.
    second = pairs[1][0]
    assert (
        THREE[second["char_start"] : second["char_end"]].strip()
        == "Tonight, *nobody* expected this."
    )
    assert second["text"].strip() == "Tonight, nobody expected this."
    for word in second["words"]:
        assert second["text"][word["char_start"] : word["char_end"]] == word["text"]


def _session(client, read_until, seed, texts):
    with client.websocket_connect("/stream") as ws:
        ws.receive_json()
        ws.send_json({"type": "config", "seed": seed})
        assert ws.receive_json() == {"type": "configured", "seed": seed, "pace": "asap"}
        out = []
        for text in texts:
            ws.send_json({"type": "speak", "text": text})
            out += read_until(ws)
    return [json.dumps(m).encode() if isinstance(m, dict) else m for m in out]


def test_same_seed_replays_byte_identical(client, read_until):
    texts = [THREE, "Nobody, and I mean nobody, saw the storm coming across the bay."]
    first = _session(client, read_until, 5, texts)
    again = _session(client, read_until, 5, texts)
    other = _session(client, read_until, 6, texts)
    assert first == again
    assert first != other


def test_cancel_stops_the_utterance_and_the_clock_goes_on(client, read_until):
    long_text = " ".join(f"This is sentence number {n} of a long story." for n in range(1, 13))
    with client.websocket_connect("/stream") as ws:
        ws.receive_json()
        ws.send_json({"type": "speak", "text": long_text})
        first = read_until(ws, kinds=("sentence",))
        assert first[-1]["index"] == 0
        ws.send_json({"type": "cancel"})
        rest = read_until(ws, kinds=("cancelled",))
        cancelled = rest[-1]
        assert cancelled["utterances"] == [1]
        sent = _sentences(first + rest)
        assert len(sent) < 12  # stopped at once, not after the whole story
        assert cancelled["clock"] == pytest.approx(sent[-1][0]["end"], abs=2e-4)
        ws.send_json({"type": "speak", "text": "Yes?"})
        after = read_until(ws)
    assert not any(
        isinstance(m, dict) and m["type"] == "done" and m["utterance"] == 1 for m in rest
    )
    ((message, _),) = _sentences(after)
    assert message["utterance"] == 2
    assert message["start"] == pytest.approx(cancelled["clock"], abs=2e-4)


def test_bad_messages_get_errors_and_the_stream_goes_on(make_client, read_until):
    client = make_client(max_text=200)
    with client.websocket_connect("/stream") as ws:
        assert ws.receive_json()["limits"]["max_text_characters"] == 200
        for bad, status in (
            ('{"type": "speak", "text": ', 400),
            ("[1, 2]", 400),
            ('{"type": "dance"}', 422),
            ('{"type": "speak"}', 422),
            ('{"type": "speak", "text": "Hi.", "colour": "red"}', 422),
            ('{"type": "speak", "text": "Hi.", "voice": "../x"}', 422),
            ('{"type": "speak", "text": "Hi.", "model": "/etc/passwd"}', 422),
            (json.dumps({"type": "speak", "text": "word " * 50}), 413),
            ('{"type": "config", "livelink": "192.0.2.7:11111"}', 403),
            ('{"type": "config", "pace": "slow"}', 422),
        ):
            ws.send_text(bad)
            reply = ws.receive_json()
            assert reply["type"] == "error" and reply["status"] == status, (bad, reply)
        ws.send_bytes(b"\x00\x01")
        assert ws.receive_json()["status"] == 400
        ws.send_json({"type": "speak", "text": "Still here."})
        messages = read_until(ws)
        ws.send_json({"type": "config", "seed": 1})
        late = ws.receive_json()
    assert len(_sentences(messages)) == 1
    assert late["status"] == 409


def test_unknown_voice_is_an_error_of_that_utterance(client, read_until):
    with client.websocket_connect("/stream") as ws:
        ws.receive_json()
        ws.send_json({"type": "speak", "text": "Hello.", "voice": "zz-nope"})
        messages = read_until(ws, kinds=("error",))
        ws.send_json({"type": "speak", "text": "Hello."})
        messages += read_until(ws)
    error = next(m for m in messages if isinstance(m, dict) and m["type"] == "error")
    assert error["status"] == 422 and error["utterance"] == 1 and "zz-nope" in error["message"]
    assert [m["utterance"] for m, _ in _sentences(messages)] == [2]


def test_too_big_message_closes_with_1009(make_client):
    client = make_client(max_message=1000)
    with client.websocket_connect("/stream") as ws:
        ws.receive_json()
        ws.send_text(json.dumps({"type": "speak", "text": "x" * 2000}))
        assert ws.receive_json()["status"] == 413
        with pytest.raises(WebSocketDisconnect) as closed:
            ws.receive_json()
    assert closed.value.code == 1009


def test_idle_connection_is_closed(make_client):
    client = make_client(idle_timeout=0.3)
    with client.websocket_connect("/stream") as ws:
        ws.receive_json()
        with pytest.raises(WebSocketDisconnect) as closed:
            ws.receive_json()
    assert closed.value.code == 1000


def test_token_is_checked_on_connect(make_client, read_until):
    client = make_client(token="s3cret-token")
    with pytest.raises(WebSocketDenialResponse) as refused:
        with client.websocket_connect("/stream") as ws:
            ws.receive_json()
    # Refused over HTTP with the JSON error any request gets.
    assert refused.value.status_code == 401
    assert refused.value.headers["www-authenticate"] == "Bearer"
    assert refused.value.json()["status"] == 401 and "token" in refused.value.json()["error"]
    with client.websocket_connect("/stream?token=s3cret-token") as ws:
        assert ws.receive_json()["type"] == "ready"
    headers = {"Authorization": "Bearer s3cret-token"}
    with client.websocket_connect("/stream", headers=headers) as ws:
        assert ws.receive_json()["type"] == "ready"


def test_realtime_pace_sends_frames_at_the_track_rate(client, read_until):
    with client.websocket_connect("/stream") as ws:
        ws.receive_json()
        ws.send_json({"type": "config", "pace": "realtime", "fps": 20})
        ws.receive_json()
        began = time.monotonic()
        ws.send_json({"type": "speak", "text": "One, two. Three."})
        messages = read_until(ws)
        elapsed = time.monotonic() - began
    pairs = _sentences(messages)
    frames = [m for m in messages if isinstance(m, dict) and m["type"] == "frame"]
    assert len(frames) == sum(m["tracks"]["n_frames"] for m, _ in pairs)
    assert all(m["tracks"]["fps"] == 20 for m, _ in pairs)
    # Frames of a sentence come after it, in order, on the running clock.
    for message, _ in pairs:
        own = [f for f in frames if f["sequence"] == message["sequence"]]
        assert [f["frame"] for f in own] == list(range(message["tracks"]["n_frames"]))
        assert own[0]["time"] == message["start"]
        assert own[1]["pitch"] == message["tracks"]["channels"]["pitch"][1]
        # The face and mouth channels come along, as in the sentence message.
        tracks = message["tracks"]["channels"]
        assert "jaw_open" in tracks and "brow_raise" in tracks
        for update in own[:5]:
            assert update["channels"] == {
                name: values[update["frame"]]
                for name, values in tracks.items()
                if name not in ("pitch", "yaw", "roll")
            }
    # Paced: sending took about as long as the speech lasts.
    last_frame = frames[-1]["time"]
    assert elapsed >= last_frame - 0.1


def test_disconnect_mid_stream_leaks_no_worker(client, pool, read_until, drain):
    pids, completed = pool.pids(), pool.completed
    long_text = " ".join(f"Here is sentence {n}, which goes on for a while." for n in range(1, 30))
    with client.websocket_connect("/stream") as ws:
        ws.receive_json()
        ws.send_json({"type": "speak", "text": long_text})
        read_until(ws, kinds=("sentence",))
    drain(pool, 10)
    assert pool.pending == 0
    assert pool.pids() == pids
    assert pool.completed - completed <= 6  # the other sentences were dropped, not spoken
    assert client.post("/speak", json={"text": "Still serving."}).status_code == 200


def test_full_queue_is_a_503_error_on_the_stream(make_client, read_until):
    from asa.serve.workers import WorkerPool

    small = WorkerPool(workers=1, max_queue=1, model=None, backend="espeak")
    small.start()
    try:
        client = make_client(pool_=small)
        with client.websocket_connect("/stream") as ws:
            ws.receive_json()
            blocker = small.submit(time.sleep, 1.5)
            ws.send_json({"type": "speak", "text": "Hello."})
            messages = read_until(ws, kinds=("error",))
            error = messages[-1]
            assert error["status"] == 503 and error["retry_after"] >= 1
            assert error["utterance"] == 1 and "busy" in error["message"]
            blocker.result()
            ws.send_json({"type": "speak", "text": "Hello again."})
            messages = read_until(ws)
        assert [m["utterance"] for m, _ in _sentences(messages)] == [2]
    finally:
        small.close()


def test_cancel_in_realtime_stops_the_frames(client, read_until):
    with client.websocket_connect("/stream") as ws:
        ws.receive_json()
        ws.send_json({"type": "config", "pace": "realtime"})
        ws.receive_json()
        ws.send_json({"type": "speak", "text": "This one sentence runs on for quite a long while."})
        first = read_until(ws, kinds=("frame",))
        ws.send_json({"type": "cancel"})
        rest = read_until(ws, kinds=("cancelled",))
        ws.send_json({"type": "speak", "text": "Next."})
        after = read_until(ws)
    ((sentence, _),) = _sentences(first + rest)
    frames = [m for m in first + rest if isinstance(m, dict) and m["type"] == "frame"]
    assert 1 <= len(frames) < sentence["tracks"]["n_frames"]  # stopped mid-sentence
    assert rest[-1]["utterances"] == [1]
    ((next_sentence, _),) = _sentences(after)
    assert next_sentence["start"] == pytest.approx(sentence["end"], abs=2e-4)


def test_websocket_from_another_sites_page_is_refused(client):
    with pytest.raises(WebSocketDenialResponse) as refused:
        with client.websocket_connect("/stream", headers={"Origin": "http://evil.example"}) as ws:
            ws.receive_json()
    assert refused.value.status_code == 403 and refused.value.json()["status"] == 403


def test_websocket_at_an_unknown_path_is_a_json_404(client):
    with pytest.raises(WebSocketDenialResponse) as refused:
        with client.websocket_connect("/nowhere") as ws:
            ws.receive_json()
    assert refused.value.status_code == 404
    assert "/stream" in refused.value.json()["error"]
    with client.websocket_connect("/stream", headers={"Origin": "http://testserver"}) as ws:
        assert ws.receive_json()["type"] == "ready"


def test_sentence_spans_are_the_sentences_of_the_analysis():
    from asa.lexical import analyze
    from asa.lexical.analyze import sentence_spans

    for text in (
        THREE,
        'Dr. Smith met me at 3 p.m. Then we left! "Stop!" and she stopped.',
        "Shopping list:\n- eggs\n- the *green* ham\n2) Call Mum. OK?",
        "NASA said NO. Really",
    ):
        assert sentence_spans(text) == [(s.start, s.end) for s in analyze(text).sentences]


def test_lemmas_are_remembered_in_order_of_last_mention_up_to_the_limit():
    from asa.lexical import analyze
    from asa.serve.given import remembered, text_lemmas

    assert text_lemmas("I bought a red car. The car was red, and red cars are fast!") == (
        "buy",
        "red",
        "car",
        "fast",
    )
    memory = remembered(("buy", "car"), ["red", "buy"], limit=3)
    assert memory == ("car", "red", "buy")  # buy said again: fresh again
    assert remembered(memory, ["fast"], limit=3) == ("red", "buy", "fast")  # car forgotten
    # One step or several: the same memory (a worker adds the lemmas of the sentence before
    # its own when that one is still being spoken).
    texts = ["I bought a red car.", "The car was red.", "Red cars are fast!", "Buy a boat."]
    stepwise = ()
    for text in texts:
        stepwise = remembered(stepwise, text_lemmas(text), limit=3)
    whole = remembered((), [lemma for text in texts for lemma in text_lemmas(text)], limit=3)
    assert stepwise == whole == ("fast", "buy", "boat")
    # What analyze makes of it: a content word remembered is given, others new.
    words = {t.text: t.given for t in analyze("The car was fast.", given=("car",)).words}
    assert words["car"] is True and words["fast"] is False


def test_a_sentence_job_adds_the_lemmas_of_the_texts_before_it():
    from asa.serve.given import remembered, text_lemmas
    from asa.serve.workers import sentence_job
    from asa.settings import Settings

    earlier = "The red car stopped near the old bridge."
    settings = Settings(backend="espeak", seed=4)
    text = "The old bridge shook, and the red car stopped."
    told = sentence_job(text, settings, ("shake",), (earlier,))
    known = sentence_job(text, settings, remembered(("shake",), text_lemmas(earlier)))
    told.pop("channels"), known.pop("channels")  # arrays; their JSON text stays
    assert told == known
    assert told["lemmas"] == ("old", "bridge", "shook", "red", "car", "stop")


_REPEATED = "The red car stopped near the old bridge, and the old bridge shook."


def test_words_of_earlier_utterances_are_given_in_later_ones(client, pool, read_until):
    import asyncio

    import numpy as np

    from asa.serve.given import text_lemmas
    from asa.serve.workers import sentence_job
    from asa.settings import Settings

    def direct(seed, given):
        job = sentence_job, _REPEATED, Settings(backend="espeak", seed=seed), given
        return asyncio.run(pool.run(*job))

    # A connection seed whose second utterance comes out otherwise when its words are given
    # (with the shipped model given/new moves only the brows, so not every seed shows it).
    given = text_lemmas(_REPEATED)
    for seed in range(300):
        second = int(np.random.default_rng(seed).integers(0, 2**63 - 1, size=2)[1])
        with_given, alone = direct(second, given), direct(second, ())
        if with_given["gestures"] != alone["gestures"]:
            break
    else:
        raise AssertionError("given/new changed no gesture of that text in 300 seeds")
    with client.websocket_connect("/stream") as ws:
        ws.receive_json()
        ws.send_json({"type": "config", "seed": seed})
        messages = read_until(ws, kinds=("configured",))
        for _ in range(2):
            ws.send_json({"type": "speak", "text": _REPEATED})
            messages += read_until(ws)
    spoken = [m for m, _ in _sentences(messages)][1]
    start = spoken["start"]
    gestures = [(g["type"], g["direction"], g["amplitude"]) for g in spoken["gestures"]]
    assert gestures == [(k, d, a) for k, d, a, *_ in with_given["gestures"]]
    assert [g["start"] for g in spoken["gestures"]] == pytest.approx(
        [start + g[3] for g in with_given["gestures"]], abs=2e-4
    )
    assert (
        json.dumps(spoken["tracks"]["channels"], separators=(",", ":"))
        == (with_given["channels_json"])
    )


def test_a_cancelled_utterance_leaves_its_words_given(client, read_until):
    # Whatever was cancelled, and however far it had come, the next utterance is spoken as
    # if the cancelled one had been spoken whole.
    import numpy as np

    from asa.serve.given import text_lemmas
    from asa.serve.workers import sentence_job
    from asa.settings import Settings

    story = "The city council met on Tuesday. " + _REPEATED + " Nobody expected that."
    other = "Good evening to you all. It is late, I know. We will begin soon."  # 3 as well

    def later_spoken(first, seed, *, cancel):
        with client.websocket_connect("/stream") as ws:
            ws.receive_json()
            ws.send_json({"type": "config", "seed": seed})
            read_until(ws, kinds=("configured",))
            ws.send_json({"type": "speak", "text": first})
            if cancel:
                ws.send_json({"type": "cancel"})
                read_until(ws, kinds=("cancelled",))
            else:
                read_until(ws)
            ws.send_json({"type": "speak", "text": _REPEATED})
            after = read_until(ws)
        # The speech and motion, leaving out the clock and the numbering.
        return [
            (
                m["text"],
                [(g["type"], g["direction"], g["amplitude"]) for g in m["gestures"]],
                m["tracks"]["channels"],
                audio,
            )
            for m, audio in _sentences(after)
        ]

    # A connection seed whose later sentence comes out otherwise after the other story.
    for seed in range(300):
        draw = int(np.random.default_rng(seed).integers(0, 2**63 - 1, size=4)[3])
        settings = Settings(backend="espeak", seed=draw)
        after_story = sentence_job(_REPEATED, settings, text_lemmas(story))["channels_json"]
        if sentence_job(_REPEATED, settings, text_lemmas(other))["channels_json"] != after_story:
            break
    else:
        raise AssertionError("the words before changed nothing of that text in 300 seeds")
    whole = later_spoken(story, seed, cancel=False)
    assert later_spoken(story, seed, cancel=True) == whole
    assert later_spoken(other, seed, cancel=False) != whole  # the test can tell


def test_sentence_message_is_json_dumps_of_the_message_object():
    # The channels are spliced in as the worker wrote them; the whole must be exactly the
    # text json.dumps writes of the message object, in its documented key order.
    import numpy as np

    from asa.serve.stream import sentence_message
    from asa.serve.workers import _rounded_channels

    channels, channels_json = _rounded_channels(
        {"pitch": np.array([0.0, 1.23456, -2.5]), "yaw": np.zeros(3), "roll": np.ones(3)}
    )
    result = {
        "duration": 0.12,
        "sample_rate": 22050,
        "backend": "espeak",
        "text": 'Say "ünïcode".',
        "words": [("Say", 0, 3, 0.0, 0.05), ('"ünïcode"', 4, 13, 0.05, 0.1)],
        "phonemes": [("s", 0.0, 0.02, 0, 0), ("eI", 0.02, 0.05, 0, 1)],
        "gestures": [("nod", "up-down", 1.5, 0.01, 0.09, 0.04)],
        "fps": 25.0,
        "n_frames": 3,
        "channels": channels,
        "channels_json": channels_json,
        "pcm": b"\0\0" * 2646,
    }
    text = sentence_message(result, start=1.00005, utterance=2, index=0, sequence=3)

    def r(value):
        return round(value, 4) + 0.0

    start = 1.00005
    expected = {
        "type": "sentence",
        "utterance": 2,
        "index": 0,
        "sequence": 3,
        "start": r(start),
        "end": r(start + 0.12),
        "duration": 0.12,
        "backend": "espeak",
        "text": 'Say "ünïcode".',
        "words": [
            {"text": w, "char_start": a, "char_end": b, "start": r(start + s), "end": r(start + e)}
            for w, a, b, s, e in result["words"]
        ],
        "phonemes": [
            {"symbol": p, "start": r(start + s), "end": r(start + e), "word": w, "stress": st}
            for p, s, e, w, st in result["phonemes"]
        ],
        "gestures": [
            {
                "type": "nod",
                "direction": "up-down",
                "amplitude": 1.5,
                "start": r(start + 0.01),
                "end": r(start + 0.09),
                "peak": r(start + 0.04),
            }
        ],
        "tracks": {
            "fps": 25.0,
            "start": r(start),
            "n_frames": 3,
            "channels": {"pitch": [0.0, 1.2346, -2.5], "yaw": [0.0] * 3, "roll": [1.0] * 3},
        },
        "audio": {"encoding": "pcm_s16le", "channels": 1, "sample_rate": 22050, "samples": 2646},
    }
    assert text == json.dumps(expected, ensure_ascii=False, separators=(",", ":"))


def test_a_worker_writes_the_message_the_stream_would():
    # Sent as soon as ready with nothing before it in flight, a sentence's message is
    # written by its worker; it must be the text the event loop writes of the result.
    from asa.serve.stream import sentence_message
    from asa.serve.workers import sentence_job
    from asa.settings import Settings

    text = "Nobody, and I mean *nobody*, saw it coming."
    settings = Settings(backend="espeak", seed=8)
    fields = {"utterance": 3, "index": 0, "sequence": 7, "char_start": 4, "char_end": 48}
    plain = sentence_job(text, settings)
    told = sentence_job(text, settings, (), (), False, (2.50001, fields))
    assert told["message"] == sentence_message(plain, start=2.50001, **fields)
    assert told["written"] == (2.50001, fields)
    assert told["words"] is None and told["channels"] is None
    assert told["pcm"] == plain["pcm"] and told["lemmas"] == plain["lemmas"]


def test_the_timed_lists_are_what_json_dumps_writes_of_them():
    # Written fast (vectorised rounding, json's own string escaping): the same text as
    # json.dumps of the message's objects, for times at rounding ties, negative zero,
    # large values, missing words and stresses, and strings json must escape.
    from asa.serve.stream import _timed_lists, _timed_lists_dumped

    rng = np.random.default_rng(20)
    ties = [0.00005, 0.00015, 1.23445, 2.50005, -0.0, 1e-9, 0.1 + 0.2, 12345.678915]
    for trial in range(200):
        n = int(rng.integers(0, 30))
        times = np.concatenate([rng.uniform(0, 30, 3 * n), rng.choice(ties, 3 * n)])
        times = rng.permutation(times)[: 3 * n].reshape(n, 3) if n else np.zeros((0, 3))
        names = ["a", 'say "hi"', "ünï", "tab\there", "back\\slash", "\u2028", "e\u0301"]
        words = [
            (names[k % len(names)], k, k + 3, float(s), float(e))
            for k, (s, e, _) in enumerate(times)
        ]
        phonemes = [
            (names[(k + 1) % len(names)], float(s), float(e), None if k % 4 else k, k % 3 or None)
            for k, (s, e, _) in enumerate(times)
        ]
        gestures = [
            ("nod", "up-down", round(float(s) / 7, 3) + 0.0, float(s), float(e), float(p))
            for s, e, p in times[: n // 3]
        ]
        start = float(rng.choice([0.0, 1.00005, 61.23449999, 1234.5]))
        fast = _timed_lists(words, phonemes, gestures, start)
        assert fast == _timed_lists_dumped(words, phonemes, gestures, start), trial


def test_a_time_that_is_not_finite_is_refused_as_json_refuses_it():
    from asa.serve.stream import _timed_lists

    with pytest.raises(ValueError, match="JSON"):
        _timed_lists([("a", 0, 1, 0.0, float("nan"))], [], [], 0.0)
