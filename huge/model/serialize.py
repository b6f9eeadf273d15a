"""The model file: deterministic JSON, and the checks that make loading it safe.

The JSON is written with sorted keys, two-space indentation and every float rounded to
:data:`DIGITS` significant digits, with no timestamps: the same corpus gives a
byte-identical file. Never pickle.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from huge.atomic import write_bytes
from huge.errors import ModelError
from huge.limits import check_file_size, limit
from huge.safeio import loads_json, read_regular

__all__ = ["DIGITS", "Checker", "dumps", "read_json", "write_atomic"]

#: Significant digits of every float in a model file.
DIGITS = 7


def _rounded(value: Any) -> Any:
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ModelError(f"cannot write a non-finite number {value!r} into a model file")
        if value == 0:
            return 0.0
        return float(f"{value:.{DIGITS}g}")
    if isinstance(value, dict):
        return {str(k): _rounded(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_rounded(v) for v in value]
    return value


def dumps(document: dict) -> str:
    """The canonical JSON text of a model document (ends with a newline)."""
    return json.dumps(_rounded(document), sort_keys=True, indent=2, ensure_ascii=False) + "\n"


def write_atomic(path: str | Path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` through a temporary file in the same folder."""
    write_bytes(path, text.encode("utf-8"))


def read_json(path: str | Path) -> dict:
    """Read a model file's JSON.

    Raises
    ------
    ModelError
        Not a regular file, not UTF-8, truncated or not JSON, nested too deep, or not a JSON
        object.
    ParameterError
        Larger than the model size limit (:mod:`huge.limits`, ``HUGE_MAX_MODEL_BYTES``).
    """
    path = Path(path)

    def too_big(size: int) -> None:
        check_file_size(size, what=f"model file {str(path)!r}")

    try:
        data = read_regular(
            path,
            error=ModelError,
            what="model file",
            max_bytes=limit("model_bytes"),
            too_big=too_big,
        )
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise ModelError(f"{path}: not a model file (not UTF-8 text)") from None
    try:
        document = loads_json(text)
    except json.JSONDecodeError as error:
        raise ModelError(
            f"{path}: truncated or not JSON (line {error.lineno} column {error.colno}: "
            f"{error.msg}); retrain it with `huge train` or restore the file"
        ) from None
    if not isinstance(document, dict):
        raise ModelError(f"{path}: a model file holds a JSON object, got {type(document).__name__}")
    return document


class Checker:
    """Type and range checks over a JSON document; errors name the field's path."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, path: str, message: str) -> ModelError:
        """A ModelError naming the file and the field."""
        return ModelError(f"{self.source}: field {path}: {message}")

    def get(self, obj: dict, key: str, path: str, kind: type | tuple[type, ...]) -> Any:
        """``obj[key]`` checked to be of ``kind``."""
        where = f"{path}.{key}" if path else key
        if not isinstance(obj, dict):
            raise self.fail(path or "(top)", f"must be an object, got {type(obj).__name__}")
        if key not in obj:
            raise self.fail(where, "is missing")
        value = obj[key]
        return self.check(value, where, kind)

    def check(self, value: Any, where: str, kind: type | tuple[type, ...]) -> Any:
        """``value`` checked to be of ``kind`` (bool is never a number here)."""
        if type(value) is kind:  # the common case, of a model's thousands of fields
            if kind is float and not math.isfinite(value):
                raise self.fail(where, f"must be finite, got {value!r}")
            return value
        kinds = kind if isinstance(kind, tuple) else (kind,)
        numeric = any(k in (int, float) for k in kinds)
        if isinstance(value, bool) and bool not in kinds:
            raise self.fail(where, f"must be {self._names(kinds)}, got a boolean")
        if float in kinds and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if not isinstance(value, kinds):
            raise self.fail(where, f"must be {self._names(kinds)}, got {type(value).__name__}")
        if numeric and isinstance(value, float) and not math.isfinite(value):
            raise self.fail(where, f"must be finite, got {value!r}")
        return value

    def number(
        self,
        obj: dict,
        key: str,
        path: str,
        *,
        low: float | None = None,
        high: float | None = None,
    ) -> float:
        """A finite float field within ``[low, high]``."""
        value = self.get(obj, key, path, float)
        where = f"{path}.{key}" if path else key
        if low is not None and value < low:
            raise self.fail(where, f"must be >= {low}, got {value!r}")
        if high is not None and value > high:
            raise self.fail(where, f"must be <= {high}, got {value!r}")
        return value

    def count(self, obj: dict, key: str, path: str) -> int:
        """A non-negative integer field."""
        value = self.get(obj, key, path, int)
        if value < 0:
            raise self.fail(f"{path}.{key}" if path else key, f"must be >= 0, got {value!r}")
        return value

    @staticmethod
    def _names(kinds: tuple[type, ...]) -> str:
        names = {
            int: "an integer",
            float: "a number",
            str: "a string",
            list: "a list",
            dict: "an object",
            bool: "a boolean",
        }
        return " or ".join(names.get(k, k.__name__) for k in kinds)
