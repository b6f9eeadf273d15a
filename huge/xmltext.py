"""XML text as lxml (libxml2) serializes it, for writers that fill templates.

A writer that builds an lxml element per word, phoneme or gesture pays more for the
elements than for the rest of its file, and a writer that uses lxml at all pays for importing
it (milliseconds of a command). These helpers give the text lxml would write for an
attribute value or element text in a UTF-8 document; a string with nothing to escape (the
common case) is returned as it is, without lxml, and only any other string is handed to lxml,
so its escapes and its refusals (control characters: ``ValueError``) stay exactly lxml's.
"""

from __future__ import annotations

import re

__all__ = ["attribute", "check_text", "text"]

# Characters libxml2 writes as they are in a UTF-8 document, in an attribute value between
# double quotes and in element text; none of them is one lxml refuses (no control
# character, surrogate, U+FFFE or U+FFFF).
_WIDE = "\\xa0-\\ud7ff\\ue000-\\ufffd\\U00010000-\\U0010ffff"
_PLAIN_ATTRIBUTE = re.compile(f"[\\x20\\x21\\x23-\\x25\\x27-\\x3b\\x3d\\x3f-\\x7e{_WIDE}]*")
_PLAIN_TEXT = re.compile(f"[\\t\\n\\x20-\\x25\\x27-\\x3b\\x3d\\x3f-\\x7e{_WIDE}]*")
# Text lxml accepts as it is, markup characters included (they are escaped, not refused).
_ACCEPTED_TEXT = re.compile(f"[\\t\\n\\r\\x20-\\x7e{_WIDE}]*")


def attribute(value: str) -> str:
    """``value`` as lxml writes it between the double quotes of an attribute.

    Raises
    ------
    ValueError
        lxml refuses the string (control characters, NUL bytes), with lxml's message.
    """
    if _PLAIN_ATTRIBUTE.fullmatch(value):
        return value
    from lxml import etree

    element = etree.Element("x")
    element.set("a", value)
    return etree.tostring(element, encoding="unicode")[len('<x a="') : -len('"/>')]


def text(value: str) -> str:
    """``value`` as lxml writes it as the text of an element.

    Raises
    ------
    ValueError
        As :func:`attribute`.
    """
    if _PLAIN_TEXT.fullmatch(value):
        return value
    from lxml import etree

    element = etree.Element("x")
    element.text = value
    return etree.tostring(element, encoding="unicode")[len("<x>") : -len("</x>")]


def check_text(value: str) -> None:
    """Raise ValueError (lxml's) where lxml would refuse ``value`` as element text."""
    if _ACCEPTED_TEXT.fullmatch(value):
        return
    from lxml import etree

    etree.Element("x").text = value
