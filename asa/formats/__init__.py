"""Gesture script formats: a registry of writers and readers, and atomic file output.

Every format lives in its own module; this registry declares each one as a :class:`Format`
(name, extensions, options, which function of which module writes and reads it). A writer
has the shape ``write(script, stream, **options)`` on a binary stream; a reader has the
shape ``read(data, *, source, fps) -> Script``. The file handling (atomic replace, ``-``
for stdout) lives only in :func:`write_script` and :func:`read_script`.

A format's module is imported the first time its writer or reader is called, not when the
registry is: the command line checks names, extensions and options of every format on each
call, and ``asa speak -o x.json`` should not pay for lxml and the glTF code.

==========  =====================  ======  ==========================================
name        extensions             reads   what
==========  =====================  ======  ==========================================
huge        .huge.xml .xml         yes     HUGE gesture XML (corpus format)
bml         .bml .bml.xml          yes     BML 1.0 (or the SmartBody/NVBG or Greta dialect)
json        .json                  yes     words, phonemes, gestures and tracks
fap         .fap                   no      MPEG-4 FAP file (FAPs 48/49/50; mouth 1, 3-17)
bvh         .bvh                   no      BVH neck-head chain
csv         .csv                   no      time, pitch, yaw, roll (and mouth channels)
livelink    .livelink.csv          no      Live Link Face CSV (Unreal MetaHuman), 60 fps
gltf        .gltf                  no      glTF 2.0 head animation (embedded buffer)
glb         .glb                   no      binary glTF 2.0 head animation
vrma        .vrma                  no      VRM Animation (VRMC_vrm_animation 1.0)
ssml        .ssml                  no      SSML with a <mark> before every word
wav         .wav                   no      the speech audio, 16-bit mono
rhubarb     .rhubarb.json          no      Rhubarb Lip Sync JSON mouth cues (A-H, X)
==========  =====================  ======  ==========================================
"""

from __future__ import annotations

import importlib
import io
import os
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from asa.errors import AsaError, FormatError
from huge.atomic import atomic_output, is_temporary_name
from huge.errors import HugeError

if TYPE_CHECKING:
    from asa.script import Script

__all__ = [
    "FORMATS",
    "Deferred",
    "Format",
    "format_for_path",
    "is_temporary_name",
    "read_script",
    "register_format",
    "write_script",
]

Writer = Callable[..., None]
Reader = Callable[..., "Script"]


@dataclass(frozen=True)
class Format:
    """One file format.

    Parameters
    ----------
    name : str
        Registry key (``"bml"``).
    extensions : tuple of str
        File name endings, lower case with the dot; the first is the one to give new files.
    description : str
        One line for help texts.
    writer : callable
        ``write(script, stream, **options)`` writing bytes to a binary stream (for the
        built-in formats a :class:`Deferred` that imports the format's module when called).
    reader : callable or None
        ``read(data, *, source, fps) -> Script``, or None for write-only formats.
    binary : bool
        True for binary content (WAV, GLB); False for text.
    options : tuple of str
        Names of the writer's options, so that a command can hand each writer only its own.
    frames : bool
        Whether the writer writes the frames of the script's tracks. False (HUGE XML, BML,
        SSML, WAV, Rhubarb): its bytes depend on the tracks only through whether they carry
        lip sync (:func:`asa.lipsync.has_mouth`), so `asa speak` renders none when no
        output has frames (``asa.pipeline.speak(frames=False)``;
        ``tests/asa/formats/test_registry.py`` checks the bytes are the same).
    """

    name: str
    extensions: tuple[str, ...]
    description: str
    writer: Writer
    reader: Reader | None = None
    binary: bool = False
    options: tuple[str, ...] = ()
    frames: bool = True


class Deferred:
    """A function of a module, imported the first time it is called.

    Parameters
    ----------
    module : str
        The module's full name (``"asa.formats.bml"``).
    name : str
        The function's name in it (``"write"``).
    """

    __slots__ = ("_function", "module", "name")

    def __init__(self, module: str, name: str) -> None:
        self.module = module
        self.name = name
        self._function: Callable[..., Any] | None = None

    def resolve(self) -> Callable[..., Any]:
        """The function itself (its module imported on the first call)."""
        function = self._function
        if function is None:
            function = getattr(importlib.import_module(self.module), self.name)
            self._function = function
        return function

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        return self.resolve()(*args, **kwargs)

    def __repr__(self) -> str:
        return f"Deferred({self.module!r}, {self.name!r})"


#: Registry of formats by name.
FORMATS: dict[str, Format] = {}


def register_format(fmt: Format) -> None:
    """Add or replace a format in :data:`FORMATS`."""
    FORMATS[fmt.name] = fmt


def _known() -> str:
    return ", ".join(f"{f.name} ({' '.join(f.extensions)})" for f in FORMATS.values())


def _get(name: str) -> Format:
    try:
        return FORMATS[name]
    except KeyError:
        raise FormatError(f"unknown format {name!r}; known formats: {_known()}") from None


def format_for_path(path: str | os.PathLike[str]) -> str:
    """Name of the format a file name's extension stands for.

    The longest matching extension wins, so ``take.livelink.csv`` is Live Link Face and
    ``take.csv`` plain CSV.

    Parameters
    ----------
    path : str or path-like
        A file name; ``-`` (stdout) has no extension.

    Returns
    -------
    str
        A key of :data:`FORMATS`.

    Raises
    ------
    FormatError
        No known format has that extension; the message lists the known ones.
    """
    name = Path(path).name.lower()
    best: tuple[int, str] | None = None
    for fmt in FORMATS.values():
        for ext in fmt.extensions:
            if name.endswith(ext) and len(name) > len(ext) and (best is None or len(ext) > best[0]):
                best = (len(ext), fmt.name)
    if best is None:
        where = "standard output" if str(path) == "-" else repr(str(path))
        raise FormatError(
            f"cannot tell the format of {where} from its extension; give --format, "
            f"one of: {_known()}"
        )
    return best[1]


def write_script(
    script: Script,
    destination: str | os.PathLike[str],
    *,
    format: str | None = None,
    **options: Any,
) -> None:
    """Write a script to a file, atomically, or to standard output.

    A temporary file in the target folder receives the bytes and then replaces the target
    (``os.replace``), so a failing writer leaves no file behind and never clobbers an
    existing one.

    Parameters
    ----------
    script : Script
        What to write.
    destination : str or path-like
        A file name, or ``"-"`` for standard output (binary).
    format : str, optional
        A key of :data:`FORMATS`; None takes it from the destination's extension.
    **options
        Options of the format's writer (``dialect="smartbody"`` for BML, ``name=`` for FAP).

    Raises
    ------
    FormatError
        Unknown format or option, or a script the format cannot hold (WAV without audio).
    huge.errors.ParameterError
        The destination exists and is not a regular file (a device, FIFO, socket, folder or
        symbolic link; see :func:`huge.safeio.check_output_path`).
    OSError
        The target folder does not exist or is not writable.
    """
    fmt = _get(format if format is not None else format_for_path(destination))
    if str(destination) == "-":
        # Render fully first: a writer that fails must not leave half a file on stdout.
        buffer = io.BytesIO()
        fmt.writer(script, buffer, **options)
        out = sys.stdout.buffer
        out.write(buffer.getvalue())
        out.flush()
        return
    with atomic_output(destination) as stream:
        fmt.writer(script, stream, **options)


def read_script(
    path: str | os.PathLike[str],
    *,
    format: str | None = None,
    fps: float = 25.0,
) -> Script:
    """Read a gesture script (HUGE XML, BML or JSON).

    Formats that carry no tracks (HUGE XML, BML) are rendered with :func:`huge.animate.render`
    at ``fps``; JSON keeps its own tracks.

    Parameters
    ----------
    path : str or path-like
        The file.
    format : str, optional
        A key of :data:`FORMATS`; None takes it from the extension.
    fps : float
        Frames per second of rendered tracks.

    Raises
    ------
    FormatError
        Unknown or write-only format, not a regular file (a FIFO or device is never waited
        on), or a malformed file (the message names the file and the element, line or
        field).
    OSError
        The file cannot be read.
    """
    fmt = _get(format if format is not None else format_for_path(path))
    if fmt.reader is None:
        readable = ", ".join(f.name for f in FORMATS.values() if f.reader is not None)
        raise FormatError(f"cannot read {fmt.name} files; readable formats: {readable}")
    from asa.settings import check_fps
    from huge.safeio import read_regular

    check_fps(fps)  # a bad frame rate is the caller's ParameterError, not the file's
    data = read_regular(path, error=FormatError)
    try:
        return fmt.reader(data, source=str(path), fps=fps)
    except AsaError:
        raise  # asa's own errors already name the file
    except HugeError as error:
        # A limit of huge's (a duration, a number of elements) met while reading.
        raise FormatError(f"{path}: {error}") from None


def _builtin(
    module: str,
    name: str,
    extensions: tuple[str, ...],
    description: str,
    *,
    writer: str = "write",
    reader: str | None = None,
    binary: bool = False,
    options: tuple[str, ...] = (),
    frames: bool = True,
) -> Format:
    where = f"asa.formats.{module}"
    return Format(
        name=name,
        extensions=extensions,
        description=description,
        writer=Deferred(where, writer),
        reader=None if reader is None else Deferred(where, reader),
        binary=binary,
        options=options,
        frames=frames,
    )


# The built-in formats, in the order help texts list them.
for _format in (
    _builtin(
        "huge_xml",
        "huge",
        (".huge.xml", ".xml"),
        "HUGE gesture XML (the corpus format): gestures and timed words",
        reader="read",
        frames=False,
    ),
    _builtin(
        "bml",
        "bml",
        (".bml", ".bml.xml"),
        "BML 1.0 speech with head behaviours (dialect bml, smartbody or greta)",
        reader="read",
        options=("dialect", "character", "ref"),
        frames=False,
    ),
    _builtin(
        "jsonscript",
        "json",
        (".json",),
        "JSON: words, phonemes, gestures and tracks (schema_version 1)",
        reader="read",
    ),
    _builtin(
        "fap",
        "fap",
        (".fap",),
        "MPEG-4 FAP file: head FAPs 48-50, mouth 1 and 3-17, with --face eyes and brows",
        options=("name",),
    ),
    _builtin(
        "bvh", "bvh", (".bvh",), "BVH motion of a neck-head chain (Blender, MotionBuilder...)"
    ),
    _builtin(
        "csv_tracks",
        "csv",
        (".csv",),
        "CSV of tracks: time, pitch, yaw, roll (s, degrees), face channels with --face",
    ),
    _builtin(
        "livelink",
        "livelink",
        (".livelink.csv",),
        "Live Link Face CSV take (Unreal MetaHuman): head yaw/pitch/roll, mouth shapes",
        options=("fps",),
    ),
    _builtin(
        "gltf",
        "gltf",
        (".gltf",),
        "glTF 2.0 head-rotation animation of a Neck-Head node pair (embedded buffer)",
        writer="write_gltf",
    ),
    _builtin(
        "gltf",
        "glb",
        (".glb",),
        "binary glTF 2.0 head-rotation animation of a Neck-Head node pair",
        writer="write_glb",
        binary=True,
    ),
    _builtin(
        "vrma",
        "vrma",
        (".vrma",),
        "VRM Animation (VRMC_vrm_animation 1.0): head and neck bones of any VRM avatar",
        binary=True,
    ),
    _builtin(
        "ssml",
        "ssml",
        (".ssml",),
        "SSML 1.1 text with a <mark> before every word (for engines with speech marks)",
        options=("lang",),
        frames=False,
    ),
    _builtin(
        "wav", "wav", (".wav",), "WAV audio of the speech, 16-bit mono", binary=True, frames=False
    ),
    _builtin(
        "rhubarb",
        "rhubarb",
        (".rhubarb.json",),
        "Rhubarb Lip Sync JSON: mouth cues A-H and X from the spoken phonemes",
        options=("ref",),
        frames=False,
    ),
):
    register_format(_format)
del _format
