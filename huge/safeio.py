"""Reading and writing only what is safe to read and write, for every reader and writer.

- :func:`read_regular` opens an input without blocking and reads it only when it is a
  regular file: a FIFO would block forever, a device (``/dev/zero``) never ends.
- :func:`check_output_path` refuses to write over anything but a regular file: a device, a
  FIFO, a socket or a folder is an error, and so is a symbolic link (writing "through" it
  would replace the link, or a file elsewhere, by surprise). ``-`` is the only way to write
  to standard output.
- :func:`loads_json` is :func:`json.loads` behind a nesting-depth check that does not
  recurse, so a file of 100,000 nested brackets is a clear error, not a RecursionError.
- :func:`one_line` escapes newlines and control characters (``repr`` style) in a message,
  so every message printed is one line and a file name cannot move the terminal's cursor.
"""

from __future__ import annotations

import os
import re
import stat

from huge.errors import ParameterError
from huge.limits import MAX_JSON_DEPTH

__all__ = [
    "check_output_path",
    "file_kind",
    "loads_json",
    "one_line",
    "read_regular",
]


def file_kind(mode: int) -> str:
    """What a file of this ``st_mode`` is, in words (``"a FIFO (named pipe)"``)."""
    if stat.S_ISREG(mode):
        return "a regular file"
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISLNK(mode):
        return "a symbolic link"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode):
        return "a character device"
    if stat.S_ISBLK(mode):
        return "a block device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def read_regular(
    path: str | os.PathLike[str],
    *,
    error: type[Exception] = ParameterError,
    what: str = "",
    max_bytes: int | None = None,
    too_big=None,
) -> bytes:
    """The bytes of ``path``, when it is a regular file (symbolic links are followed).

    The file is opened with ``O_NONBLOCK``, so opening a FIFO returns at once instead of
    waiting for a writer; its type is then checked on the open descriptor (no race between
    the check and the read).

    Parameters
    ----------
    path : str or path-like
        The file to read.
    error : exception type
        The error raised for a file that is not regular (the caller's own kind, such as a
        FormatError or a ModelError); it takes one message argument.
    what : str
        What the file is for the message (``"model file"``); empty names only the path.
    max_bytes : int or None
        Refuse a larger file before reading it (``too_big(size)`` is then called, and
        should raise; without it ``error`` is raised).

    Returns
    -------
    bytes

    Raises
    ------
    error
        The path is a folder, FIFO, device or socket, or larger than ``max_bytes``.
    OSError
        It does not exist or cannot be opened.
    """
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0)
    descriptor = os.open(path, flags)
    try:
        status = os.fstat(descriptor)
        if not stat.S_ISREG(status.st_mode):
            name = f"{what} {str(path)!r}" if what else repr(str(path))
            raise error(
                f"cannot read {name}: it is {file_kind(status.st_mode)}, not a regular file; "
                "give a regular file (to pipe text in, use - for standard input)"
            )
        if max_bytes is not None and status.st_size > max_bytes:
            if too_big is not None:
                too_big(status.st_size)
            raise error(f"cannot read {str(path)!r}: larger than {max_bytes} bytes")
        with os.fdopen(descriptor, "rb") as stream:
            descriptor = -1
            return stream.read()
    finally:
        if descriptor >= 0:
            os.close(descriptor)


def check_output_path(path: str | os.PathLike[str]) -> None:
    """Raise ParameterError unless ``path`` is absent or an existing regular file.

    Parameters
    ----------
    path : str or path-like
        A file about to be written (replaced atomically).

    Raises
    ------
    ParameterError
        It is a folder, a device, a FIFO, a socket or a symbolic link.
    """
    try:
        status = os.lstat(path)
    except FileNotFoundError:
        return
    except OSError:
        return  # the write itself reports what is wrong (a folder that cannot be searched...)
    if stat.S_ISREG(status.st_mode):
        return
    if stat.S_ISLNK(status.st_mode):
        raise ParameterError(
            f"cannot write {str(path)!r}: it is a symbolic link; asa and huge never write "
            "through links: remove the link or give the path of its target"
        )
    advice = "give a file name inside it" if stat.S_ISDIR(status.st_mode) else "choose another name"
    raise ParameterError(
        f"cannot write {str(path)!r}: it is {file_kind(status.st_mode)}, not a regular file; "
        f"{advice} (use - for standard output)"
    )


_NOT_STRUCTURAL = bytes(b for b in range(256) if b not in b'"[]{}')
# Each byte's step of the depth, as int8: +1 opening, -1 (0xff) closing, 0 anything else.
_STEP = bytes(1 if b in b"[{" else 0xFF if b in b"]}" else 0 for b in range(256))
_TOKEN = re.compile(r'"(?:[^"\\]|\\.)*"|[\[\]{}]', re.DOTALL)


def _max_depth(data: bytes) -> int:
    # Without recursion, and mostly in C. Escapes go first: removing backslash pairs leaves
    # one backslash of each odd run, and with it the quote it escapes. Then only quotes and
    # brackets are kept, in file order; a bracket counts when an even number of quotes
    # precede it (it is outside every string), and the depth is the running sum of +1 per
    # opening and -1 per closing bracket.
    import numpy as np  # here: reading text for `asa speak` needs no numpy

    if b"\\" in data:
        data = data.replace(b"\\\\", b"").replace(b'\\"', b"")
    kept = np.frombuffer(data.translate(None, _NOT_STRUCTURAL), dtype=np.uint8)
    if not kept.size:
        return 0
    inside = np.cumsum(kept == ord('"'), dtype=np.int32) % 2 == 1
    steps = np.frombuffer(_STEP, dtype=np.int8)[kept]
    steps[inside] = 0
    return int(np.cumsum(steps, dtype=np.int32).max(initial=0))


def _too_deep_at(text: str, max_depth: int) -> int:
    # Only on the error path: where the nesting first passes the limit (a character index).
    depth = 0
    for match in _TOKEN.finditer(text):
        token = match.group()
        if token in "[{":
            depth += 1
            if depth > max_depth:
                return match.start()
        elif token in "]}":
            depth -= 1
    return 0


def loads_json(text: str | bytes, *, max_depth: int = MAX_JSON_DEPTH):
    """:func:`json.loads` of ``text`` after checking, without recursion, how deep it nests.

    Parameters
    ----------
    text : str or bytes
        A JSON document (bytes are decoded as UTF-8 by :func:`json.loads`).
    max_depth : int
        The deepest nesting of arrays and objects allowed.

    Returns
    -------
    The decoded document.

    Raises
    ------
    json.JSONDecodeError
        Not JSON, or nested deeper than ``max_depth`` (the message says so, with the
        position where the limit is passed), so callers report both the same way.
    UnicodeDecodeError
        Bytes that are not UTF-8.
    """
    import json  # not at the top: `asa speak` needs this module before its speech starts

    if isinstance(text, bytes):
        text = text.decode("utf-8")
    data = text.encode("utf-8", "surrogatepass")
    if _max_depth(data) > max_depth:
        raise json.JSONDecodeError(
            f"nested deeper than {max_depth} levels of arrays and objects",
            text,
            _too_deep_at(text, max_depth),
        )
    return json.loads(text)


def one_line(message: object) -> str:
    """``str(message)`` with every newline and control character escaped ``repr``-style.

    Printable text (any script, any language) is kept as it is; line breaks (``\\n``,
    ``\\r``, U+2028...), terminal escapes (``\\x1b``), other control and format characters
    and lone surrogates become their escape sequences, so the message stays on one line.
    """
    text = str(message)
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)
