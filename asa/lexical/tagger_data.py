"""The tagger's weights as compact arrays, compiled from textblob-aptagger's pickle.

asa ships ``asa/lexical/data/perceptron.npz``: NLTK's English averaged-perceptron model (as
``textblob-aptagger`` distributes it, MIT licence, see ``data/LICENSE-perceptron.txt``) in a
form that opens in a few milliseconds with ``numpy.load(allow_pickle=False)`` and is used as
it is, instead of a pickle of 94,000 dictionaries (0.2 s). Not even a dictionary of the
features is built (that alone took 30 ms of every `asa speak`): a feature is found through
an open-addressing hash table stored in the file (``slots``).

Arrays in the file (text arrays are UTF-8 bytes of ``"\\n"``-joined strings)::

    format          int32 (1,)     FORMAT
    source          uint8 text     where the weights came from (package, file, sha256)
    classes         uint8 text     the 45 Penn Treebank tags, sorted
    features        uint8 text     feature strings, sorted
    feature_starts  int32 (F+1,)   byte offset of each feature in features; the last is
                                   len(features) + 1 (as if a newline ended the text)
    slots           int32 (S,)     hash table, S a power of two >= 2F: feature f (from 1)
                                   sits at crc32(its UTF-8 bytes) mod S or, when that slot is
                                   taken, at the first free slot after it (wrapping); 0 is
                                   an empty slot
    row_starts      int32 (F+1,)   CSR offsets: feature f owns entries row_starts[f]:[f+1]
    columns         uint8 (N,)     tag of each entry, an index into classes
    milli           int32 (N,)     weight of each entry times 1000 (the model rounds its
                                   averaged weights to 3 decimals; k / 1000 gives the
                                   very same float64 back, which compile checks)
    tagdict_words   uint8 text     words the tagger never scores...
    tagdict_tags    uint8 text     ...and their one tag

Regenerate (needs the dev dependency textblob-aptagger)::

    python -m asa.lexical.tagger_data            # writes the shipped file
    python -m asa.lexical.tagger_data OUT.npz
"""

from __future__ import annotations

import io
import pickle
import zlib
from pathlib import Path

import numpy as np

from asa.errors import AsaError
from asa.lexical._compile import compile_command, write_npz
from asa.lexical.resources import ResourceError, package_dir

__all__ = [
    "FORMAT",
    "SHIPPED",
    "compile_arrays",
    "hash_slots",
    "join_text",
    "main",
    "read_pickle",
    "source_pickle",
    "split_text",
    "write_arrays",
]

FORMAT = 2
SHIPPED = Path(__file__).resolve().parent / "data" / "perceptron.npz"
_PACKAGE = "textblob_aptagger"
_PICKLE = "trontagger-0.1.0.pickle"


class _SetOnlyUnpickler(pickle.Unpickler):
    """Builds nothing but the builtin ``set`` (the only class in the model): a tampered
    pickle cannot run code."""

    def find_class(self, module: str, name: str):  # type: ignore[override]
        if module in ("__builtin__", "builtins") and name == "set":
            return set
        raise pickle.UnpicklingError(f"refusing to load {module}.{name} from the tagger model")


def source_pickle() -> Path:
    """The path of textblob-aptagger's model pickle (the package is found, not imported:
    its ``__init__`` would import textblob).

    Raises
    ------
    AsaError
        If textblob-aptagger is not installed.
    """
    try:
        return package_dir(_PACKAGE) / _PICKLE
    except ResourceError:
        raise AsaError(
            "compiling the tagger weights needs textblob-aptagger: "
            "`pip install textblob-aptagger` (or `pip install -e '.[dev]'`)"
        ) from None


def read_pickle(data: bytes) -> tuple[dict, dict, tuple[str, ...]]:
    """``(weights, tagdict, classes)`` from the bytes of an averaged-perceptron pickle.

    Returns
    -------
    tuple
        ``weights``: feature -> {tag: weight}; ``tagdict``: word -> tag; ``classes``: the
        tags, sorted.

    Raises
    ------
    AsaError
        If the bytes are not such a pickle, or hold any class but ``set``.
    """
    try:
        loaded = _SetOnlyUnpickler(io.BytesIO(data), encoding="latin1").load()
    except (pickle.UnpicklingError, EOFError, ValueError, TypeError) as error:
        raise AsaError(f"not a valid tagger model pickle ({error})") from None
    if not (
        isinstance(loaded, tuple)
        and len(loaded) == 3
        and isinstance(loaded[0], dict)
        and isinstance(loaded[1], dict)
        and isinstance(loaded[2], set)
    ):
        raise AsaError("not a tagger model pickle: expected (weights, tagdict, classes)")
    weights, tagdict, classes = loaded
    return weights, tagdict, tuple(sorted(classes))


def join_text(strings) -> np.ndarray:
    """Strings as one uint8 array of their ``"\\n"``-joined UTF-8 bytes."""
    return np.frombuffer("\n".join(strings).encode("utf-8"), dtype=np.uint8).copy()


def split_text(array: np.ndarray) -> list[str]:
    """The strings of :func:`join_text` back (``[]`` for an empty array)."""
    return array.tobytes().decode("utf-8").split("\n") if array.size else []


def hash_slots(keys: list[bytes]) -> np.ndarray:
    """The ``slots`` table of the module docstring for ``keys`` (distinct byte strings).

    Returns
    -------
    numpy.ndarray
        int32, shape (S,): ``k + 1`` at the slot of ``keys[k]``, 0 elsewhere; S is the
        smallest power of two >= 2 len(keys) (and >= 2), so at most half the slots are
        taken and a probe ends after few steps.
    """
    size = 2
    while size < 2 * len(keys):
        size *= 2
    mask = size - 1
    slots = [0] * size
    for number, key in enumerate(keys, 1):
        slot = zlib.crc32(key) & mask
        while slots[slot]:
            slot = (slot + 1) & mask
        slots[slot] = number
    return np.array(slots, dtype=np.int32)


def compile_arrays(
    weights: dict, tagdict: dict, classes: tuple[str, ...], *, source: str
) -> dict[str, np.ndarray]:
    """The arrays of the compact file (see the module docstring) for one model.

    Parameters
    ----------
    weights, tagdict, classes
        As :func:`read_pickle` gives them.
    source : str
        Provenance recorded in the file.

    Raises
    ------
    AsaError
        If a feature or word holds a newline, a weight names an unknown tag, or a weight is
        not exactly a multiple of 0.001 in float64 (the ``milli`` encoding would change it).
    """
    column_of = {tag: i for i, tag in enumerate(classes)}
    features = sorted(weights)
    row_starts = [0]
    columns: list[int] = []
    milli: list[int] = []
    for feature in features:
        if "\n" in feature:
            raise AsaError(f"tagger feature {feature!r} holds a newline")
        for tag, weight in sorted(weights[feature].items()):
            if tag not in column_of:
                raise AsaError(f"feature {feature!r} weighs the unknown tag {tag!r}")
            k = round(weight * 1000)
            if k / 1000 != weight or weight == 0.0:
                raise AsaError(f"weight {weight!r} of {feature!r} is not a non-zero k/1000")
            columns.append(column_of[tag])
            milli.append(k)
        row_starts.append(len(columns))
    words = sorted(tagdict)
    if any("\n" in w or "\n" in tagdict[w] for w in words):
        raise AsaError("a tag-dictionary entry holds a newline")
    keys = [feature.encode("utf-8") for feature in features]
    feature_starts = np.cumsum([0, *(len(key) + 1 for key in keys)])
    return {
        "format": np.array([FORMAT], dtype=np.int32),
        "source": join_text([source]),
        "classes": join_text(classes),
        "features": join_text(features),
        "feature_starts": feature_starts.astype(np.int32),
        "slots": hash_slots(keys),
        "row_starts": np.array(row_starts, dtype=np.int32),
        "columns": np.array(columns, dtype=np.uint8),
        "milli": np.array(milli, dtype=np.int32),
        "tagdict_words": join_text(words),
        "tagdict_tags": join_text(tagdict[w] for w in words),
    }


def write_arrays(arrays: dict[str, np.ndarray], path: Path) -> None:
    """Write the arrays as an uncompressed ``.npz`` file, atomically.

    Uncompressed: 4.2 MB instead of 1.4 MB on disk, but every `asa speak` that tags a word
    then skips 30-50 ms of inflating it; and each member aligned (see
    :func:`asa.lexical._compile.write_npz`), so that its arrays are used from the memory map
    of the file instead of being copied (3.3 MB of int32 arrays on every load).
    """
    from huge.atomic import atomic_output

    with atomic_output(path) as stream:
        write_npz(stream, arrays, compressed=False)


def _compile_installed() -> dict[str, np.ndarray]:
    path = source_pickle()
    try:
        data = path.read_bytes()
    except OSError as error:
        raise AsaError(
            f"cannot read {path}: {error.strerror}; reinstall textblob-aptagger"
        ) from None
    weights, tagdict, classes = read_pickle(data)
    # Only compiling needs these (importlib.metadata alone took 15 ms of every speak).
    import hashlib
    import importlib.metadata

    version = importlib.metadata.version("textblob-aptagger")
    source = f"textblob-aptagger {version} {_PICKLE} sha256={hashlib.sha256(data).hexdigest()}"
    return compile_arrays(weights, tagdict, classes, source=source)


def main(argv: list[str] | None = None) -> int:
    """``python -m asa.lexical.tagger_data [OUT.npz]``: compile, write, report; exit 0/2."""
    return compile_command(
        argv,
        program="asa.lexical.tagger_data",
        shipped=SHIPPED,
        build=_compile_installed,
        describe=lambda a: f"{len(a['row_starts']) - 1} features, {len(a['milli'])} weights",
        compressed=False,
    )


if __name__ == "__main__":
    raise SystemExit(main())
