"""All-or-nothing output of one script to several files (and standard output).

``asa speak -o a.json -o b.bml --wav c.wav`` must not leave ``a.json`` behind when ``c.wav``
cannot be written: every output is first checked (format, folder), then rendered in memory
(a writer that refuses the script fails before any file is touched), then written to a
temporary file next to its target (:mod:`huge.atomic`), and only when all of them are on
disk are they moved into place. A target that already exists is never clobbered by a run
that fails.

Rendering in memory copies nothing: a writer's pieces are kept as they are
(:class:`RenderedOutput`) and go to the file one after the other, where a ``BytesIO`` would
copy every piece into one growing buffer (9 MB of fresh memory for the WAV of a long text).
"""

from __future__ import annotations

import contextlib
import os
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from asa.errors import FormatError, ParameterError
from asa.formats import FORMATS, format_for_path
from asa.settings import Settings
from huge.atomic import atomic_output
from huge.safeio import check_output_path

if TYPE_CHECKING:  # asa speak plans its outputs before the script's modules load
    from asa.script import Script

__all__ = [
    "Output",
    "RenderedOutput",
    "add_format_option",
    "check_distinct",
    "plan_output",
    "render_output",
    "write_outputs",
]


def add_format_option(parser, *, help: str, dest: str = "format", action: str = "store") -> None:
    """Add ``--format NAME`` to a parser, its help listing the format names."""
    from asa.formats import FORMATS

    names = ", ".join(name for name, spec in FORMATS.items() if spec.writer is not None)
    parser.add_argument(
        "--format", dest=dest, action=action, metavar="NAME", help=f"{help}; one of: {names}"
    )


@dataclass(frozen=True)
class Output:
    """One destination: a file path (or ``-``), its format and writer options."""

    destination: str
    format: str
    options: dict[str, Any]


def plan_output(
    destination: str,
    *,
    format: str | None,
    settings: Settings | None = None,
    extra: dict[str, Any] | None = None,
) -> Output:
    """Check one destination before anything is computed or written.

    The writer's options come from ``settings`` (:meth:`Settings.writer_options`) and ``extra``
    (options that are no setting, such as the name of the WAV a BML speech refers to); each
    writer gets only the options it declares.

    Raises
    ------
    FormatError
        Unknown format, or none can be told from the extension.
    ParameterError
        The folder does not exist, is not writable, or the target is a folder, a device, a
        FIFO, a socket or a symbolic link.
    """
    if format is not None:
        name = format
    elif destination == "-":
        # Standard output has no extension; JSON is the format that holds everything.
        name = "json"
    else:
        name = format_for_path(destination)
    if name not in FORMATS:
        known = ", ".join(FORMATS)
        raise FormatError(f"unknown format {name!r}; known formats: {known}")
    if destination != "-":
        target = Path(destination)
        folder = target.parent
        if not folder.is_dir():
            raise ParameterError(
                f"cannot write {destination!r}: folder {str(folder)!r} does not exist; "
                "create it or choose another path"
            )
        if target.is_dir():
            raise ParameterError(
                f"cannot write {destination!r}: it is a folder; give a file name inside it"
            )
        if not os.access(folder, os.W_OK | os.X_OK):
            raise ParameterError(
                f"cannot write {destination!r}: folder {str(folder)!r} is not writable"
            )
        # A device, FIFO, socket or link is refused now, before anything is computed.
        check_output_path(target)
    settings = Settings() if settings is None else settings
    return Output(
        destination=destination, format=name, options=settings.writer_options(name, **(extra or {}))
    )


def check_distinct(outputs: list[Output]) -> None:
    """Raise ParameterError when two outputs would be the same file (or both stdout).

    Paths are compared resolved (``out/a.json`` and ``out/../out/a.json`` are one file), so
    one output can never silently replace another of the same run.
    """
    seen: dict[str, str] = {}
    for output in outputs:
        key = "-" if output.destination == "-" else os.path.realpath(output.destination)
        if key in seen:
            if key == "-":
                raise ParameterError("only one output can go to standard output (-o -)")
            raise ParameterError(
                f"{seen[key]!r} and {output.destination!r} are the same file; give each "
                "output its own name"
            )
        seen[key] = output.destination


class RenderedOutput:
    """A write-only binary stream that keeps what is written, piece by piece, uncopied.

    ``bytes`` and read-only buffers (``memoryview.toreadonly()``, a numpy array that is
    not writeable) are kept as they are: a writer hands over a read-only buffer only when
    the memory under it stays as it is until the output is written (as the WAV writer's
    samples of the speech, which nothing changes while :func:`write_outputs` runs).
    Anything else (a ``bytearray``, a writable view) is copied, as the ``write`` of any
    stream must assume its caller may reuse the buffer.

    Attributes
    ----------
    pieces : list of bytes or memoryview
        What was written, in order.
    size : int
        Bytes written.
    """

    def __init__(self) -> None:
        self.pieces: list[bytes | memoryview] = []
        self.size = 0

    def write(self, data) -> int:
        """Keep ``data`` (a bytes-like object); returns its length in bytes."""
        if type(data) is bytes:
            piece = data
        else:
            view = memoryview(data)
            if view.readonly and view.c_contiguous:
                piece = view if view.format == "B" and view.ndim == 1 else view.cast("B")
            else:
                piece = view.tobytes()
        if len(piece):
            self.pieces.append(piece)
            self.size += len(piece)
        return len(piece)

    def writable(self) -> bool:
        return True

    def seekable(self) -> bool:
        return False

    def flush(self) -> None:
        """Nothing to flush: the pieces are only kept."""

    def getvalue(self) -> bytes:
        """Every piece joined (a copy; for tests and small outputs)."""
        return b"".join(self.pieces)

    def write_to(self, stream) -> None:
        """Write every piece to ``stream``, in order."""
        for piece in self.pieces:
            stream.write(piece)


def render_output(script: Script, output: Output) -> RenderedOutput:
    """The bytes of ``output`` for ``script``, in memory (the writer's errors propagate)."""
    rendered = RenderedOutput()
    FORMATS[output.format].writer(script, rendered, **output.options)
    return rendered


def write_outputs(script: Script, outputs: list[Output]) -> None:
    """Write ``script`` to every output, or to none of them.

    Raises
    ------
    FormatError
        A format cannot hold the script (WAV without audio); nothing was written.
    ParameterError
        Two outputs are the same file; nothing was written.
    OSError
        A file could not be written; then no target was replaced (short of a failing
        rename in the last step, which would stop at the file it names).
    """
    check_distinct(outputs)
    rendered = [(output, render_output(script, output)) for output in outputs]
    files = [(output, data) for output, data in rendered if output.destination != "-"]
    # Every temporary file is written before the first one replaces its target: a failing
    # write unwinds all of them (huge.atomic removes its temporary on any exception).
    with contextlib.ExitStack() as stack:
        streams = [stack.enter_context(atomic_output(o.destination)) for o, _ in files]
        for stream, (_, data) in zip(streams, files, strict=True):
            data.write_to(stream)
    for output, data in rendered:
        if output.destination == "-":
            data.write_to(sys.stdout.buffer)
            sys.stdout.buffer.flush()
