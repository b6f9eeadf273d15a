"""XML text as lxml (libxml2) serializes it, for writers that fill templates.

A writer that builds an lxml element per word, phoneme or gesture pays more for the
elements than for the rest of its file, and a writer that uses lxml at all pays for importing
it (milliseconds of a command). These helpers give the text lxml would write for an
attribute value or element text in a UTF-8 document; a string with nothing to escape (the
common case) is returned as it is, without lxml, and only any other string is handed to lxml,
so its escapes and its refusals (control characters: ``ValueError``) stay exactly lxml's.
"""

from __future__ import annotations

__all__ = ["attribute", "check_text", "text"]


# A string with nothing to escape: printable (no control character, surrogate, format or
# unassigned character: str.isprintable) and no markup character. Checked with str
# methods, not a regular expression: compiling one over the Unicode ranges costs
# milliseconds at import. A string these checks do not clear goes to lxml, so a character
# they are strict about costs time, never a wrong byte.
def _plain_attribute(value: str) -> bool:
    if value.isalnum():  # letters and digits of any script: the common word
        return True
    return (
        value.isprintable()
        and '"' not in value
        and "&" not in value
        and "<" not in value
        and ">" not in value
    )


def _without_white(value: str, white: str) -> str:
    for character in white:
        if character in value:
            value = value.replace(character, "")
    return value


def _plain_text(value: str) -> bool:
    return (
        _without_white(value, "\n\t").isprintable()
        and "&" not in value
        and "<" not in value
        and ">" not in value
    )


def attribute(value: str) -> str:
    """``value`` as lxml writes it between the double quotes of an attribute.

    Raises
    ------
    ValueError
        lxml refuses the string (control characters, NUL bytes), with lxml's message.
    """
    if _plain_attribute(value):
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
    if _plain_text(value):
        return value
    from lxml import etree

    element = etree.Element("x")
    element.text = value
    return etree.tostring(element, encoding="unicode")[len("<x>") : -len("</x>")]


def check_text(value: str) -> None:
    """Raise ValueError (lxml's) where lxml would refuse ``value`` as element text."""
    if _without_white(value, "\n\t\r").isprintable():
        return
    from lxml import etree

    etree.Element("x").text = value
