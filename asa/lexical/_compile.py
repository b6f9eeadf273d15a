"""The command that compiles a shipped resource file (``python -m asa.lexical.X [OUT.npz]``)."""

from __future__ import annotations

import io
import struct
import sys
import zipfile
from collections.abc import Callable
from pathlib import Path
from typing import BinaryIO

import numpy as np

from asa.errors import AsaError

__all__ = ["ALIGNMENT", "compile_command", "write_npz"]

# Where each uncompressed member's .npy file starts in the archive. numpy pads an .npy header
# so that the array's data follows at a multiple of 64 bytes from the .npy's start; the
# member at a multiple of 64 of the file then has its data aligned in a memory map of it, and
# the loader (asa.lexical.resources) can use it in place instead of copying it.
ALIGNMENT = 64
# The extra field that pads a local header (the id Android's zipalign uses; readers skip ids
# they do not know).
_PADDING_ID = 0xD935
# A fixed timestamp (the earliest a zip can hold), so that the same arrays give the same bytes.
_DATE_TIME = (1980, 1, 1, 0, 0, 0)


def write_npz(stream: BinaryIO, arrays: dict[str, np.ndarray], *, compressed: bool) -> None:
    """Write ``arrays`` as an ``.npz`` archive (read by ``numpy.load``) to ``stream``.

    Uncompressed, each member's data starts at a multiple of :data:`ALIGNMENT` bytes of the
    file (a padding extra field in its local header), and the same arrays always give the
    same bytes. Compressed, it is ``numpy.savez_compressed``'s archive.

    Parameters
    ----------
    stream : binary file
        Seekable, positioned where the archive starts (its offsets are ``stream.tell()``).
    arrays : dict of str to numpy.ndarray
        Member name (without ``.npy``) -> array; no Python objects.
    compressed : bool
        Deflate the members (smaller; but then they cannot be used from a memory map).
    """
    from numpy.lib import format as npy

    if compressed:
        np.savez_compressed(stream, **arrays)
        return
    with zipfile.ZipFile(stream, "w", zipfile.ZIP_STORED) as archive:
        for name, array in arrays.items():
            data = io.BytesIO()
            npy.write_array(data, np.asanyarray(array), allow_pickle=False)
            info = zipfile.ZipInfo(f"{name}.npy", date_time=_DATE_TIME)
            info.compress_type = zipfile.ZIP_STORED
            info.external_attr = 0o644 << 16
            # Local header: 30 bytes, the name, then the extra field (4 bytes + padding).
            before = stream.tell() + 30 + len(info.filename.encode("utf-8")) + 4
            padding = -before % ALIGNMENT
            info.extra = struct.pack("<HH", _PADDING_ID, padding) + bytes(padding)
            archive.writestr(info, data.getvalue())


def compile_command(
    argv: list[str] | None,
    *,
    program: str,
    shipped: Path,
    build: Callable[[], dict[str, np.ndarray]],
    describe: Callable[[dict[str, np.ndarray]], str],
    compressed: bool,
) -> int:
    """Build the arrays, write them atomically to OUT (default ``shipped``), report.

    Returns
    -------
    int
        0, or 2 after one ``program: error: ...`` line (bad arguments, or what ``build``
        raised as AsaError or OSError).
    """
    from huge.atomic import atomic_output

    args = sys.argv[1:] if argv is None else argv
    if len(args) > 1 or (args and args[0].startswith("-")):
        print(f"usage: python -m {program} [OUT.npz]", file=sys.stderr)
        return 2
    out = Path(args[0]) if args else shipped
    try:
        arrays = build()
        with atomic_output(out) as stream:
            write_npz(stream, arrays, compressed=compressed)
    except (AsaError, OSError) as error:
        print(f"{program.rpartition('.')[2]}: error: {error}", file=sys.stderr)
        return 2
    print(f"wrote {out}: {describe(arrays)}")
    return 0
