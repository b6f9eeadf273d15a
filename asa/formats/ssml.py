"""SSML (W3C Speech Synthesis Markup Language 1.1) with a ``<mark>`` before every word.

What we write::

    <?xml version='1.0' encoding='UTF-8'?>
    <speak xmlns="http://www.w3.org/2001/10/synthesis" version="1.1" xml:lang="en-US">
    <mark name="w0"/>Hello <mark name="w1"/>world.</speak>

The text is the speech's own text; ``<mark name="wK"/>`` stands before word K (K counts the
words of the script from 0). A cloud engine that returns speech marks (Amazon Polly's
``SpeechMarkTypes=["word", "ssml"]``, Azure's bookmark events, Google's timepoints) then
speaks the text and reports when each word and mark was reached; Polly's word marks
(JSON lines) import straight back as ``--timing``. ``lang`` (default ``en-US``) becomes
``xml:lang``.
"""

from __future__ import annotations

from typing import IO, Any

from asa.errors import FormatError
from asa.formats._common import check_options, locate, spans_fit
from asa.script import Script
from huge import xmltext

__all__ = ["SSML_NS", "write"]

#: The SSML namespace.
SSML_NS = "http://www.w3.org/2001/10/synthesis"


def _spans(script: Script) -> tuple[str, list[tuple[int, int]]]:
    speech = script.speech
    words = speech.words
    if spans_fit(speech.text, [(w.text, w.char_start, w.char_end) for w in words]):
        return speech.text, [(w.char_start, w.char_end) for w in words]
    located = locate(speech.text, [w.text for w in words])
    if located is not None:
        return speech.text, located
    text = " ".join(w.text for w in words)
    return text, locate(text, [w.text for w in words]) or []


def write(script: Script, stream: IO[bytes], **options: Any) -> None:
    """Write the speech text as SSML with a mark before each word.

    Options
    -------
    lang : str
        The ``xml:lang`` of ``<speak>`` (default ``"en-US"``).
    """
    opts = check_options("ssml", options, {"lang": "en-US"})
    text, spans = _spans(script)
    # What lxml writes for the element tree (huge.xmltext: its escapes and refusals) without
    # an element per word, and without importing lxml.
    try:
        pieces = [
            "<?xml version='1.0' encoding='UTF-8'?>\n",
            f'<speak xmlns="{SSML_NS}" version="1.1" xml:lang="',
            xmltext.attribute(str(opts["lang"])),
            '">',
            xmltext.text(text[: spans[0][0]] if spans else text),
        ]
        for i, (start, _) in enumerate(spans):
            tail = text[start : spans[i + 1][0] if i + 1 < len(spans) else len(text)]
            pieces += [f'<mark name="w{i}"/>', xmltext.text(tail)]
    except ValueError as error:
        raise FormatError(f"cannot write SSML: {error}; remove control characters") from None
    pieces.append("</speak>\n")
    stream.write("".join(pieces).encode("utf-8"))
