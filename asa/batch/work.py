"""The work of one input: :func:`convert_one` turns a :class:`~asa.batch.plan.Job` into files.

It runs in a worker process (of a local pool or of a dask cluster), so it is a plain
top-level function of a small picklable argument, and it never raises for a bad input: the
:class:`Result` says what went wrong, and the batch goes on. The model is loaded once per
process (:func:`asa.settings.load_gesture_model` caches it by path), not once per file.
"""

from __future__ import annotations

import threading
import time
import warnings
from dataclasses import dataclass, replace
from pathlib import Path

from asa.batch.plan import Job
from asa.errors import AsaError
from huge.errors import HugeError

__all__ = ["DONE", "FAILED", "Result", "convert_one", "failure"]

DONE = "done"
FAILED = "failed"

# The speech library keeps global state (one synthesis at a time per process), and so does
# the warnings machinery that collects a job's warnings. A dask worker may run several tasks
# in threads of one process: they take turns here.
_JOB_LOCK = threading.Lock()


@dataclass(frozen=True, slots=True)
class Result:
    """What became of one input.

    Parameters
    ----------
    relative : str
        The input's relative path.
    status : str
        ``"done"`` or ``"failed"``.
    reason : str
        Why it failed (one line); empty when done.
    written : tuple of str
        Output files written.
    seconds : float
        Wall time of the conversion, seconds.
    warnings : tuple of str
        Messages of the warnings addressed to the user (``UserWarning`` and its subclasses,
        such as a speech backend falling back to another), each once.
    """

    relative: str
    status: str
    reason: str = ""
    written: tuple[str, ...] = ()
    seconds: float = 0.0
    warnings: tuple[str, ...] = ()


def failure(job: Job, reason: str, *, seconds: float = 0.0) -> Result:
    """A failed :class:`Result` for ``job``."""
    return Result(relative=job.relative, status=FAILED, reason=reason, seconds=seconds)


def _read_text(path: Path) -> str:
    from asa.textinput import decode_text
    from huge.safeio import read_regular

    # A FIFO or device among the inputs is reported, never waited on.
    data = read_regular(path, error=AsaError)
    text = decode_text(data, source="the file")
    if not text.strip():
        raise AsaError("the file is empty; write some English text in it")
    return text


def _script(job: Job):
    path = Path(job.source)
    if job.kind == "text":
        from asa.formats import FORMATS
        from asa.pipeline import speak

        text = _read_text(path)
        # Tracks are rendered only when an output writes their frames (as in `asa speak`).
        frames = any(FORMATS[fmt].frames for fmt, _ in job.outputs)
        return speak(text, job.settings, seed=job.seed, frames=frames)
    if job.kind == "script":
        from asa.formats import read_script

        script = read_script(path, fps=job.settings.track_fps)
        if job.settings.fps is not None:
            from asa.pipeline import rerender

            script = rerender(script, fps=job.settings.fps, model=job.settings.model)
        return script
    raise AsaError("not a text (.txt) nor a gesture script of a known format; rename or remove it")


def _describe(error: BaseException) -> str:
    if isinstance(error, (AsaError, HugeError)):
        return str(error)
    if isinstance(error, OSError):
        what = error.strerror or str(error)
        where = f": {error.filename}" if error.filename else ""
        return f"{what}{where}"
    # A bug, not bad input: name the exception so that it can be reported, but keep the
    # batch going.
    return f"internal error {type(error).__name__}: {error} (please report this)"


def convert_one(job: Job) -> Result:
    """Convert one input: speak a text or read a script, then write every output atomically.

    Parameters
    ----------
    job : Job
        The input, its outputs and the options.

    Returns
    -------
    Result
        ``"done"`` with the files written, or ``"failed"`` with a one-line reason (a bad,
        empty, unreadable or non-UTF-8 input, a malformed script, a failing backend...).
    """
    with _JOB_LOCK, warnings.catch_warnings(record=True) as caught:
        # A worker's stderr is not the user's (a dask worker's goes to its log): the
        # warnings travel back in the result and the batch shows each once.
        warnings.simplefilter("always", UserWarning)
        result = _convert(job)
    for other in caught:
        if not issubclass(other.category, UserWarning):
            # Not addressed to the user (a deprecation...): handled as if never caught.
            warnings.warn_explicit(other.message, other.category, other.filename, other.lineno)
    messages = tuple(
        dict.fromkeys(str(w.message) for w in caught if issubclass(w.category, UserWarning))
    )
    return replace(result, warnings=messages) if messages else result


def _convert(job: Job) -> Result:
    started = time.perf_counter()
    try:
        script = _script(job)
        if any(fmt == "wav" for fmt, _ in job.outputs) and script.speech.audio is None:
            raise AsaError(
                f"WAV output needs audio, but the {script.speech.backend or 'script'!r} timing "
                "has none; use --backend espeak or pyttsx3"
            )
        from asa.formats import write_script

        written = []
        for fmt, output in job.outputs:
            options = job.settings.writer_options(fmt)
            Path(output).parent.mkdir(parents=True, exist_ok=True)
            write_script(script, output, format=fmt, **options)
            written.append(output)
    except Exception as error:
        return failure(job, _describe(error), seconds=time.perf_counter() - started)
    return Result(
        relative=job.relative,
        status=DONE,
        written=tuple(written),
        seconds=time.perf_counter() - started,
    )
