"""Ctrl-C and the worker processes that asa batch and asa serve start."""

from __future__ import annotations

import contextlib
import signal
from collections.abc import Iterator

__all__ = ["children_spared"]


@contextlib.contextmanager
def children_spared() -> Iterator[None]:
    """Block SIGINT in the calling thread while it starts worker processes.

    Ctrl-C reaches the whole process group, and only the main process acts on it. A
    worker ignores it once its start-up code has run, but one that Ctrl-C reaches before
    (while its interpreter starts) prints a KeyboardInterrupt traceback. A process starts
    with the signal mask of the thread that started it, so a worker started in this block
    has SIGINT blocked from its first instruction. A Ctrl-C meanwhile is not lost: another
    thread takes it, or this one as the block ends. Does nothing where signal masks do not
    exist (Windows).
    """
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    held = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, held)
