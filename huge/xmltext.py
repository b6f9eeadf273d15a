"""XML text as lxml (libxml2) serializes it, for writers that fill templates.

A writer that builds an lxml element per word, phoneme or gesture pays more for the
elements than for the rest of its file, and a writer that uses lxml at all pays for importing
it (milliseconds of a command). These helpers give the text lxml would write for an
attribute value or element text in a UTF-8 document; a string with nothing to escape (the
common case) or only markup characters to escape is escaped here, without lxml; any other
string is handed to lxml, so the escapes and refusals (control characters: ``ValueError``)
of those stay exactly lxml's.
"""

from __future__ import annotations

__all__ = ["attribute", "check_text", "checked_text", "text"]


def _without_white(value: str, white: str) -> str:
    for character in white:
        if character in value:
            value = value.replace(character, "")
    return value


def _writable(value: str) -> bool:
    """True for a string libxml2 writes with its markup escapes only.

    Printable but for tabs and line ends (str.isprintable: no control character,
    surrogate, format or unassigned character). Checked with str methods, not a regular
    expression: compiling one over the Unicode ranges costs milliseconds at import. A
    string this does not clear goes to lxml, so a character it is strict about costs time,
    never a wrong byte.
    """
    return _without_white(value, "\t\n\r").isprintable()


# libxml2's escapes (xmlEscapeEntities, xmlAttrSerializeTxtContent) in a UTF-8 document.
_TEXT_ESCAPES = (("&", "&amp;"), ("<", "&lt;"), (">", "&gt;"), ("\r", "&#13;"))
_ATTRIBUTE_ESCAPES = (
    *_TEXT_ESCAPES,
    ('"', "&quot;"),
    ("\n", "&#10;"),
    ("\t", "&#9;"),
)


def _escaped(value: str, escapes: tuple[tuple[str, str], ...]) -> str:
    for character, escape in escapes:
        if character in value:
            value = value.replace(character, escape)
    return value


def attribute(value: str) -> str:
    """``value`` as lxml writes it between the double quotes of an attribute.

    Raises
    ------
    ValueError
        lxml refuses the string (control characters, NUL bytes), with lxml's message.
    """
    if value.isalnum():  # letters and digits of any script: the common word
        return value
    if _writable(value):
        return _escaped(value, _ATTRIBUTE_ESCAPES)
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
    if _writable(value):
        return _escaped(value, _TEXT_ESCAPES)
    from lxml import etree

    element = etree.Element("x")
    element.text = value
    return etree.tostring(element, encoding="unicode")[len("<x>") : -len("</x>")]


def checked_text(value: str) -> str:
    """``value`` as lxml writes it as the text of an element, for a piece of a text that
    has passed :func:`check_text` (lxml writes every character of such a text as it is but
    for its markup escapes, so nothing here needs lxml)."""
    return _escaped(value, _TEXT_ESCAPES)


def check_text(value: str) -> None:
    """Raise ValueError (lxml's) where lxml would refuse ``value`` as element text."""
    if _writable(value):
        return
    from lxml import etree

    etree.Element("x").text = value
