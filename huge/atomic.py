"""Atomic file output: a temporary file in the target's folder, then a rename.

Every file huge or asa writes goes through here, so a failure (or a kill) at any moment leaves
either the old file or the complete new one, never half of one. Temporary names have one
recognizable shape (:func:`is_temporary_name`) so an interrupted batch can clean them up.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from pathlib import Path
from typing import BinaryIO

from huge.safeio import check_output_path

__all__ = ["atomic_output", "is_temporary_name", "write_bytes"]

_PREFIX = ".huge-"
# What the temporaries were called before huge named them after itself: an interrupted
# batch of an older release left these, and a resumed one still cleans them up.
_OLD_PREFIX = ".asa-"
_SUFFIX = ".part"


def is_temporary_name(name: str) -> bool:
    """True for the file name of a temporary left by an interrupted atomic write."""
    return name.startswith((_PREFIX, _OLD_PREFIX)) and name.endswith(_SUFFIX)


# O_EXCL: a name someone else holds is never opened, a fresh one is tried instead.
_FLAGS = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0)
_ATTEMPTS = 100


def _create_temporary(target: Path) -> tuple[int, str]:
    """A new private (0600) file next to ``target``: its descriptor and path.

    What :func:`tempfile.mkstemp` does, without importing :mod:`tempfile` (its ``random``
    and ``hashlib`` cost a few milliseconds of a command's start-up): 48 random bits from
    ``os.urandom`` name the file, and ``O_EXCL`` makes sure it is new.
    """
    folder = target.parent
    for _ in range(_ATTEMPTS):
        temporary = os.path.join(folder, f"{_PREFIX}{target.name}.{os.urandom(6).hex()}{_SUFFIX}")
        try:
            return os.open(temporary, _FLAGS, 0o600), temporary
        except FileExistsError:
            continue
    raise FileExistsError(f"no free temporary name next to {str(target)!r}")


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike[str]) -> Iterator[BinaryIO]:
    """Open a binary stream whose bytes replace ``path`` only when the block succeeds.

    The rename makes the write atomic against a crash or a kill of the process at any
    moment. There is no ``fsync``: durability across a power cut is left to the file system,
    because syncing every file cost about 5 ms each, most of the work of a short batch item.

    The new file keeps the permissions of the file it replaces, or gets those a plain
    ``open()`` would give (0666 less the umask): the temporary is created private (0600)
    and gets that mode just before the rename.
    Only a regular file is ever replaced: a device, FIFO, socket, folder or symbolic link
    at ``path`` is an error (see :func:`huge.safeio.check_output_path`).

    Parameters
    ----------
    path : str or path-like
        The file to write; its folder must exist.

    Yields
    ------
    BinaryIO
        The stream to write to.

    Raises
    ------
    ParameterError
        ``path`` exists and is not a regular file.
    OSError
        The folder does not exist or is not writable.
    """
    target = Path(path)
    check_output_path(target)
    handle, temporary = _create_temporary(target)
    try:
        with os.fdopen(handle, "wb") as stream:
            yield stream
        try:
            mode = target.lstat().st_mode & 0o777
        except FileNotFoundError:
            mode = 0o666 & ~_umask()
        os.chmod(temporary, mode)
        os.replace(temporary, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temporary)
        raise


def write_bytes(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (see :func:`atomic_output`); returns the path."""
    with atomic_output(path) as stream:
        stream.write(data)
    return Path(path)
