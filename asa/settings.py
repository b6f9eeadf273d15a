"""Settings: every choice that shapes a performance, validated once, in one frozen object.

``asa speak``, ``asa batch``, ``asa plot``/``preview``, their Python functions
(:func:`asa.pipeline.speak`, :func:`asa.batch.run_batch`, :func:`asa.viz.source.script_from_source`)
and the jobs a batch sends to its workers all take one :class:`Settings`. Each field is checked
here and nowhere else, with one contract; a bad value raises
:class:`~asa.errors.ParameterError` naming the field, its command-line option and the range.

Adding a setting is three edits in this file: the field (with its default), its check in
:data:`_CHECKS`, and, if it changes the output, its entry in :meth:`Settings.meta`.

The model cache (:func:`load_gesture_model`) is here too: one per process, keyed by the
file's path and modification time, so a batch worker or a server loads a model once.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import numbers
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from asa.errors import ParameterError

__all__ = [
    "BML_DIALECTS",
    "DEFAULT_FPS",
    "GESTURE_SHAPES",
    "MAX_EXPRESSIVITY",
    "SPEECH_BACKENDS",
    "Settings",
    "check_fps",
    "load_gesture_model",
]

#: Track frame rate when none is given, frames per second.
DEFAULT_FPS = 25.0

#: Upper bound of ``expressivity`` (0 is a still head, 1 the model, 2 exaggerated).
MAX_EXPRESSIVITY = 2.0

#: ``backend`` names: ``auto`` then the backends of :data:`asa.speech.BACKENDS` in its order
#: (written out, so that checking settings imports no speech backend; a test compares them).
SPEECH_BACKENDS = ("auto", "espeak", "pyttsx3", "estimate")

#: ``bml_dialect`` names: BML 1.0, or SmartBody/NVBG style.
BML_DIALECTS = ("bml", "smartbody", "greta")

#: ``shape`` names: ``smooth`` (zero-velocity ends, the default: it fits the real nods of the
#: BEAT2 take better, median RMS error 0.075 against 0.195 of the peak over 17 nods,
#: ``benchmarks/bench_naturalness.py``) or ``paper`` (the seed paper's functions, the
#: reference).
GESTURE_SHAPES = ("smooth", "paper")

#: Speaking rates every backend with a rate accepts, words per minute.
RATE_RANGE = (80.0, 450.0)

#: espeak's pitch scale.
PITCH_RANGE = (0.0, 100.0)

#: Frame rates the tracks can be rendered at, frames per second.
FPS_RANGE = (1.0, 1000.0)

#: The command-line option of each field, named in messages.
OPTIONS = {
    "seed": "--seed",
    "fps": "--fps",
    "expressivity": "--expressivity",
    "backend": "--backend",
    "voice": "--voice",
    "rate": "--rate",
    "pitch": "--pitch",
    "model": "--model",
    "timing": "--timing",
    "bml_dialect": "--bml-dialect",
    "face": "--face",
    "shape": "--shape",
    "mouth": "--mouth",
}


def _bad(name: str, what: str, value: Any) -> ParameterError:
    return ParameterError(f"{name} ({OPTIONS[name]}) must be {what}, got {value!r}")


def _real(value: Any) -> bool:
    return (
        isinstance(value, numbers.Real)
        and not isinstance(value, bool)
        and math.isfinite(float(value))
    )


def _in_range(name: str, value: Any, low: float, high: float, unit: str) -> float:
    if not (_real(value) and low <= value <= high):
        raise _bad(name, f"between {low:g} and {high:g}{unit}", value)
    return float(value)


def _seed(value: Any) -> int:
    if not (isinstance(value, numbers.Integral) and not isinstance(value, bool) and value >= 0):
        raise _bad("seed", "a non-negative integer", value)
    return int(value)


def _fps(value: Any) -> float | None:
    if value is None:
        return None
    return _in_range("fps", value, *FPS_RANGE, " frames per second")


def _expressivity(value: Any) -> float:
    return _in_range("expressivity", value, 0.0, MAX_EXPRESSIVITY, "")


def _choice(name: str, what: str, choices: tuple[str, ...]) -> Callable[[Any], str]:
    def check(value: Any) -> str:
        if value not in choices:
            raise ParameterError(
                f"unknown {what} {value!r} ({OPTIONS[name]}); use one of: {', '.join(choices)}"
            )
        return value

    return check


def _name(name: str) -> Callable[[Any], str | None]:
    def check(value: Any) -> str | None:
        if value is None:
            return None
        if not isinstance(value, str) or not value.strip():
            raise _bad(name, "a non-empty name", value)
        return value

    return check


def _rate(value: Any) -> float | None:
    if value is None:
        return None
    return _in_range("rate", value, *RATE_RANGE, " words per minute")


def _pitch(value: Any) -> float | None:
    if value is None:
        return None
    return _in_range("pitch", value, *PITCH_RANGE, " (espeak's scale)")


def _path(name: str) -> Callable[[Any], str | None]:
    def check(value: Any) -> str | None:
        if value is None:
            return None
        if isinstance(value, os.PathLike):
            value = os.fspath(value)
        if not isinstance(value, str) or not value:
            raise _bad(name, "a file path", value)
        return value

    return check


def _flag(name: str) -> Callable[[Any], bool]:
    def check(value: Any) -> bool:
        if not isinstance(value, bool):
            raise _bad(name, "True or False", value)
        return value

    return check


def _model(value: Any) -> Any:
    if value is None or isinstance(value, (str, os.PathLike)):
        return _path("model")(value)  # a file: the model package is not imported for it
    from huge.model import GestureModel

    if isinstance(value, GestureModel):
        return value
    return _path("model")(value)


# One check per field: it returns the value in its canonical type or raises ParameterError.
_CHECKS: dict[str, Callable[[Any], Any]] = {
    "seed": _seed,
    "fps": _fps,
    "expressivity": _expressivity,
    "backend": _choice("backend", "speech backend", SPEECH_BACKENDS),
    "voice": _name("voice"),
    "rate": _rate,
    "pitch": _pitch,
    "model": _model,
    "timing": _path("timing"),
    "bml_dialect": _choice("bml_dialect", "BML dialect", BML_DIALECTS),
    "face": _flag("face"),
    "shape": _choice("shape", "gesture shape", GESTURE_SHAPES),
    "mouth": _flag("mouth"),
}


@dataclass(frozen=True, kw_only=True)
class Settings:
    """Every setting of a run, validated on construction (immutable, picklable).

    Parameters
    ----------
    seed : int
        Seed of the random generator, >= 0; the same seed gives the same bytes.
    fps : float or None
        Frame rate of the head tracks, frames per second, in [1, 1000]; None renders spoken
        text at :data:`DEFAULT_FPS` and keeps the rate of a script read back.
    expressivity : float
        Gesture amplitude factor in [0, 2]: 0 a still head, 1 the model, 2 exaggerated.
    backend : str
        Speech backend: ``auto``, ``espeak``, ``pyttsx3`` or ``estimate`` (no audio).
    voice : str or None
        A voice of the backend (``asa timing --list-voices``); None for its default.
    rate : float or None
        Speaking rate in [80, 450] words per minute; None for the backend's default (175).
    pitch : float or None
        espeak base pitch in [0, 100]; None for its default (50).
    model : str or GestureModel or None
        The gesture model file (or a loaded model); None for the shipped default.
    timing : str or None
        A timing file from another engine or aligner (Praat TextGrid, Polly speech marks,
        Gentle JSON) used instead of synthesis.
    bml_dialect : str
        BML flavour of the ``bml`` writer: ``bml`` (BML 1.0) or ``smartbody``.
    face : bool
        Add the face layer (brow raises, frowns, blinks, gaze: :mod:`huge.face`) and write
        its channels; False (default) keeps the head-only output of earlier versions byte
        for byte.
    shape : str
        Gesture shape: ``smooth`` (default; starts and stops at zero velocity) or ``paper``
        (the seed paper's functions, :data:`GESTURE_SHAPES`).
    mouth : bool
        Add lip sync (:mod:`asa.lipsync`): mouth channels and viseme weights from the
        speech's timed phonemes, written by every format that has them; False (default)
        keeps the earlier output byte for byte.

    Raises
    ------
    ParameterError
        For the first field out of its range or of the wrong type.

    Examples
    --------
    >>> Settings(seed=7).replace(fps=50).fps
    50.0
    """

    seed: int = 0
    fps: float | None = None
    expressivity: float = 1.0
    backend: str = "auto"
    voice: str | None = None
    rate: float | None = None
    pitch: float | None = None
    model: Any = None
    timing: str | None = None
    bml_dialect: str = "bml"
    face: bool = True
    shape: str = "smooth"
    mouth: bool = True

    def __post_init__(self) -> None:
        for field in dataclasses.fields(self):
            checked = _CHECKS[field.name](getattr(self, field.name))
            object.__setattr__(self, field.name, checked)

    def replace(self, **changes: Any) -> Settings:
        """A copy with ``changes`` (field names) applied and checked.

        Raises
        ------
        ParameterError
            For a name that is no setting, or a value out of range.
        """
        unknown = sorted(set(changes) - set(_CHECKS))
        if unknown:
            raise ParameterError(
                f"unknown setting {unknown[0]!r}; settings are: {', '.join(_CHECKS)}"
            )
        return dataclasses.replace(self, **changes)

    @property
    def track_fps(self) -> float:
        """The frame rate spoken text is rendered at: ``fps``, or :data:`DEFAULT_FPS`."""
        return DEFAULT_FPS if self.fps is None else self.fps

    def synthesis(self) -> dict[str, Any]:
        """The keyword arguments of :func:`asa.speech.synthesize` these settings give."""
        return {
            "backend": self.backend,
            "voice": self.voice,
            "rate": self.rate,
            "pitch": self.pitch,
            "timing": self.timing,
        }

    def writer_options(self, format: str, **extra: Any) -> dict[str, Any]:
        """The options these settings (and ``extra``) give the writer of ``format``.

        Only the options the format declares (``Format.options``) are kept: the BML dialect
        for BML, the frame rate for Live Link Face (``None``: the app's 60 fps), and so on.
        """
        from asa.formats import FORMATS

        offered = {"dialect": self.bml_dialect, "fps": self.fps, **extra}
        declared = FORMATS[format].options if format in FORMATS else ()
        return {key: value for key, value in offered.items() if key in declared}

    def meta(self, *, backend: str, model_name: str) -> dict[str, str]:
        """What a script's metadata records of these settings: all that changes its output.

        Defaults are recorded by their real values (espeak's ``en-us`` voice, 175 words per
        minute), so a script says how to make it again.

        Parameters
        ----------
        backend : str
            The backend that actually spoke (``auto`` resolved, or the timing file's kind).
        model_name : str
            The loaded model's name.
        """
        from asa.speech import espeak

        meta = {"model": model_name, "backend": backend}
        if backend == "espeak":
            meta["voice"] = self.voice or espeak.DEFAULT_VOICE
            meta["rate"] = f"{self.rate if self.rate is not None else espeak.DEFAULT_RATE:g}"
            meta["pitch"] = f"{self.pitch if self.pitch is not None else espeak.DEFAULT_PITCH:g}"
        elif backend == "pyttsx3":
            meta["voice"] = self.voice or "platform default"
            meta["rate"] = "platform default" if self.rate is None else f"{self.rate:g}"
        elif backend == "estimate":
            meta["voice"] = "none (estimate has no audio)"
            meta["rate"] = f"{self.rate if self.rate is not None else espeak.DEFAULT_RATE:g}"
        else:
            meta["voice"] = "none (imported timing)"
        if self.timing is not None:
            meta["timing"] = Path(self.timing).name
        meta["seed"] = str(self.seed)
        meta["expressivity"] = f"{self.expressivity:g}"
        meta["shape"] = self.shape
        if self.face:
            meta["face"] = "on"
        if self.mouth:
            meta["mouth"] = "on"
        return meta


def check_fps(fps: Any) -> float:
    """``fps`` (frames per second) as a float, or ParameterError unless it is in [1, 1000].

    The contract of :attr:`Settings.fps`, for the functions that take a frame rate alone
    (the script readers, :func:`asa.pipeline.rerender`).
    """
    if fps is None:
        raise _bad("fps", f"between {FPS_RANGE[0]:g} and {FPS_RANGE[1]:g} frames per second", fps)
    return _fps(fps)


@functools.lru_cache(maxsize=8)
def _load(path: str, mtime_ns: int):
    from huge.model import load_model

    return load_model(Path(path))


def load_gesture_model(model: Any = None):
    """The gesture model a setting names, loaded once per process per file version.

    Parameters
    ----------
    model : str or path-like or GestureModel or None
        A model file, a loaded model (returned as it is), or None for the shipped
        ``models/default.json`` (``asa where`` prints where it is).

    Returns
    -------
    huge.model.GestureModel

    Raises
    ------
    ParameterError
        The file cannot be read, or is a folder.
    huge.errors.ModelError
        The file is not a valid model.
    """
    from huge.model import GestureModel
    from huge.resources import default_model_path

    if isinstance(model, GestureModel):
        return model
    path = default_model_path() if model is None else Path(model)
    if path.is_dir():
        raise ParameterError(
            f"--model {str(path)!r} is a folder, not a model file; give a model's .json file "
            "(to make one from a corpus folder: huge train FOLDER -o model.json)"
        )
    try:
        mtime = path.stat().st_mtime_ns
    except OSError as error:
        raise ParameterError(
            f"cannot read model file {str(path)!r}: {error.strerror}; give an existing model "
            "file with --model (asa where prints the shipped one)"
        ) from None
    return _load(str(path.resolve()), mtime)
