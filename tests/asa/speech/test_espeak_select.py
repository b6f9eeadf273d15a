"""espeak's voice is loaded again only when it changed, or when its variant keeps state."""

from __future__ import annotations

import pytest

from asa.speech import espeak, synthesize

TEXTS = [
    "The city council said on Tuesday that the old bridge would close.",
    "Is it really 3.5 km to Zürich, or 42?",
    "Hmm... WHAT?! No way; absolutely not.",
]


@pytest.fixture
def loads(monkeypatch):
    """The names espeak_SetVoiceByName is called with, from now on."""
    engine = espeak._engine()
    if not engine.steady:
        pytest.skip("the bundled espeak data (steady voices) is not in use")
    real = engine.lib.espeak_SetVoiceByName
    names: list[bytes] = []

    def counted(name):
        names.append(name)
        return real(name)

    monkeypatch.setattr(engine.lib, "espeak_SetVoiceByName", counted)
    synthesize("Hello.", voice="en-gb")  # another voice first: the next one is loaded
    names.clear()
    return names


def _bytes(text: str, **voice) -> bytes:
    speech = synthesize(text, **voice)
    return speech.audio.tobytes() + repr(speech.phonemes).encode()


def test_an_unchanged_plain_voice_is_loaded_once_and_speaks_alike(loads):
    first = [_bytes(text) for text in TEXTS]
    again = [_bytes(text) for text in reversed(TEXTS)][::-1]
    assert again == first
    assert len(loads) == 1


def test_a_new_rate_or_voice_is_set(loads):
    synthesize("One.")
    synthesize("Two.", rate=220)
    synthesize("Three.", voice="en-gb")
    assert len(loads) == 3


def test_a_variant_is_loaded_for_every_text_and_speaks_alike(loads):
    voice = {"voice": "en-gb+f3", "rate": 210, "pitch": 60}
    first = [_bytes(text, **voice) for text in TEXTS]
    again = [_bytes(text, **voice) for text in TEXTS]
    assert again == first
    assert len(loads) == 2 * len(TEXTS)
