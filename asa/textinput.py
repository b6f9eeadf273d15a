"""Reading the text a command works on: an argument, a file (``-f``) or standard input (``-``)."""

from __future__ import annotations

import sys
from pathlib import Path

from asa.errors import ParameterError
from huge.safeio import read_regular

__all__ = [
    "add_text_arguments",
    "check_argument_text",
    "decode_text",
    "read_file_text",
    "read_text",
]

_BYTE_ORDER_MARK = b"\xef\xbb\xbf"


def add_text_arguments(parser, *, what: str = "the text to speak") -> None:
    """Add ``TEXT`` and ``-f/--file`` to an argparse parser."""
    parser.add_argument("text", nargs="?", metavar="TEXT", help=f"{what}, or - for stdin")
    parser.add_argument("-f", "--file", metavar="FILE", help="read the text from FILE (UTF-8)")


def decode_text(data: bytes, *, source: str) -> str:
    """Decode UTF-8 bytes (a leading byte-order mark is dropped).

    Raises
    ------
    ParameterError
        When the bytes are not UTF-8; the message gives the byte offset.
    """
    # As the "utf-8-sig" codec decodes (the offset counted after the mark), without loading
    # that codec before the speech can start.
    if data.startswith(_BYTE_ORDER_MARK):
        data = data[len(_BYTE_ORDER_MARK) :]
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise ParameterError(
            f"{source} is not valid UTF-8 (bad byte at offset {error.start}); "
            "save it as UTF-8 and try again"
        ) from None


def check_argument_text(text: str, *, source: str = "the text argument") -> str:
    """``text`` from the command line, refused when its bytes were not UTF-8.

    Python decodes command-line arguments with ``surrogateescape``: each byte that is not
    UTF-8 becomes a lone surrogate U+DC80..U+DCFF, which no speech engine or writer can
    encode. Such a text is refused here, at the door, as a bad ``-f`` file is.

    Raises
    ------
    ParameterError
        The text holds such a byte (or any lone surrogate); the message gives the byte
        offset in the argument as typed.
    """
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as error:
        char = text[error.start]
        # The offset counts the bytes as typed: escaped ones back to one byte each.
        offset = len(text[: error.start].encode("utf-8", "surrogateescape"))
        what = (
            f"byte 0x{ord(char) - 0xDC00:02x}"
            if "\udc80" <= char <= "\udcff"
            else "a lone surrogate"
        )
        raise ParameterError(
            f"{source} is not valid UTF-8 ({what} at offset {offset}); "
            "set a UTF-8 locale, or save the text as UTF-8 and use -f FILE"
        ) from None
    return text


def read_file_text(path: str | Path) -> str:
    """The UTF-8 text of a regular file (a FIFO or device is refused, never waited on).

    Raises
    ------
    ParameterError
        The file is not a regular file, or not UTF-8.
    OSError
        It cannot be opened.
    """
    data = read_regular(path, error=ParameterError)
    return decode_text(data, source=repr(str(path)))


def read_text(text: str | None = None, *, file: str | None = None) -> str:
    """The text itself, or read from ``file``, or from standard input when ``text`` is ``-``.

    Parameters
    ----------
    text : str or None
        The text (the command's ``TEXT``), or ``-`` for standard input.
    file : str or None
        A UTF-8 text file (the command's ``-f FILE``).

    Raises
    ------
    ParameterError
        When neither or both are given, the file is not a regular file or not UTF-8, or the
        argument's bytes are not UTF-8.
    """
    if file is not None and text is not None:
        raise ParameterError("give either TEXT or -f FILE, not both")
    if file is not None:
        return read_file_text(file)
    if text is None:
        raise ParameterError("no text given: pass TEXT, -f FILE, or - to read standard input")
    if text == "-":
        return decode_text(sys.stdin.buffer.read(), source="standard input")
    return check_argument_text(text)
