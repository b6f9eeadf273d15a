"""Helpers shared by the format modules: options, number tables, rebuilding a Script."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from operator import itemgetter
from typing import IO, Any

import numpy as np

from asa.errors import FormatError
from asa.script import Script
from asa.settings import check_fps
from asa.speech.types import Speech, TimedWord
from huge.gestures import Timeline
from huge.limits import check_duration

__all__ = [
    "Numbers",
    "Resampler",
    "check_options",
    "choice_chars",
    "concat",
    "distinct_codes",
    "fixed_text",
    "integer_chars",
    "integer_columns",
    "integer_text",
    "locate",
    "merged_meta",
    "num",
    "number_chars",
    "number_columns",
    "optional_integers",
    "ragged_chars",
    "resample",
    "rounded",
    "same_room",
    "script_from_parts",
    "spans_fit",
    "speech_from_words",
    "split_rows",
    "strings_chars",
    "table_blocks",
    "table_bytes",
    "write_table",
]


def check_options(fmt: str, options: Mapping[str, Any], allowed: Mapping[str, Any]) -> dict:
    """Options of a writer with their defaults filled in; FormatError for an unknown one."""
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        known = ", ".join(sorted(allowed)) or "none"
        raise FormatError(
            f"the {fmt} writer has no option {', '.join(map(repr, unknown))}; its options: {known}"
        )
    return {**allowed, **options}


def num(value: float, decimals: int) -> str:
    """``value`` with fixed decimals; never ``-0.000`` (keeps output byte-stable)."""
    text = f"{float(value):.{decimals}f}"
    if text.startswith("-") and float(text) == 0.0:
        text = text[1:]
    return text


# Beyond this many units of the last decimal a float64 no longer holds every integer exactly
# (and %f would print binary noise digits), so such values go to Python's formatting.
_EXACT_LIMIT = 1e15
_NUL = 0


def _digit_tables() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The four-digit texts of 0-9999 as little-endian uint32: one gather gives four bytes.

    Zero-padded (``0042``), with NULs for the leading zeros (whole numbers) and with NULs for
    the trailing zeros (a fraction trimmed as json writes it; zero keeps one ``0``). Made
    with integer arithmetic: microseconds at import, not a Python loop of 30 000 texts.
    """
    i = np.arange(10_000, dtype=np.uint32)
    chars = [d + np.uint32(ord("0")) for d in (i // 1000, i // 100 % 10, i // 10 % 10, i % 10)]
    # A whole number keeps its last digit, and every digit from its first non-zero one.
    leading = [*(np.where(i >= 10 ** (3 - k), chars[k], 0) for k in (0, 1, 2)), chars[3]]
    # A fraction keeps its first digit, and every digit up to its last non-zero one.
    trimmed = [chars[0], *(np.where(i % 10 ** (4 - k) != 0, chars[k], 0) for k in (1, 2, 3))]

    def words(columns) -> np.ndarray:
        return sum(c.astype(np.uint32) << np.uint32(8 * k) for k, c in enumerate(columns)).astype(
            "<u4"
        )

    return words(chars), words(leading), words(trimmed)


_PADDED, _LEADING, _TRIMMED = _digit_tables()
# "w.dd" of 0-999 (w.dd000 as little-endian uint32): a number of one whole digit and six
# decimals is two gathers, this one of its first three digits and _PADDED of its last four.
_POINTED = ((_PADDED[:1000] >> np.uint32(8)) & np.uint32(0xFF)) | np.uint32(ord(".") << 8)
_POINTED |= _PADDED[:1000] & np.uint32(0xFFFF0000)


def _bytes_of(words: np.ndarray) -> np.ndarray:
    """uint32 words as their four bytes each: shape (n, 4)."""
    return words.view(np.uint8).reshape(words.size, 4)


def _whole_chars(whole: np.ndarray, width: int) -> np.ndarray:
    """Non-negative integers right-aligned in ``width`` bytes, NULs in front: (n, width)."""
    n = whole.size
    chunks = -(-width // 4)
    out = np.empty((n, 4 * chunks), dtype=np.uint8)
    rest = whole
    for k in range(chunks):  # k = 0 is the lowest four digits
        high = rest // 10_000
        low = rest - high * 10_000
        if k == 0:
            words = (
                _LEADING.take(low)
                if chunks == 1
                else np.where(high > 0, _PADDED.take(low), _LEADING.take(low))
            )
        else:
            words = np.where(rest > 0, _LEADING.take(low), 0).astype("<u4")
            if k < chunks - 1:
                words = np.where(high > 0, _PADDED.take(low), words)
        out[:, 4 * (chunks - 1 - k) : 4 * (chunks - k)] = _bytes_of(words)
        rest = high
    return out[:, 4 * chunks - width :]


class Numbers:
    """A column of floats written as :func:`num` (or json, with ``trim``) writes them.

    A field of :func:`table_bytes` that formats itself straight into the table's rows
    (:meth:`render`), or padded rows of its own (:meth:`chars`). Digits come from
    four-digit lookup tables over integer arithmetic; values whose scaled form lies too
    close to a rounding tie for float64 to decide, non-finite ones and huge ones are
    formatted by Python instead.

    Parameters
    ----------
    values : ndarray of float, shape (n,)
        Any unit; the caller has converted it.
    decimals : int
        Digits after the point (0 writes no point).
    trim : bool
        Drop trailing zeros of the fraction but keep one digit: ``repr(round(v, decimals))``
        for ``decimals >= 1``, the text ``json`` writes for a rounded float.
    """

    def __init__(self, values: np.ndarray, decimals: int, *, trim: bool = False) -> None:
        values = np.asarray(values, dtype=float).reshape(-1)
        if trim and decimals < 1:
            raise ValueError("trim needs at least one decimal")
        factor = 10.0**decimals
        with np.errstate(invalid="ignore", over="ignore"):
            # Scaling by a positive factor and rounding keep the order: the extremes of the
            # values give the widest whole part and whether any sign is written.
            low = float(values.min(initial=0.0)) * factor
            high = float(values.max(initial=0.0)) * factor
            top = max(high, -low)
            plain = top < _EXACT_LIMIT  # False for NaN too
            if not plain:
                magnitude = np.abs(values) * factor
                fast = magnitude < _EXACT_LIMIT
                top = float(magnitude[fast].max(initial=0.0))
                low = min(0.0, -float(magnitude[fast & (values < 0)].max(initial=0.0)))
        self.values = values
        self.layout = _Layout(
            decimals=decimals,
            trim=trim,
            # Room for any rounding of the extremes, also a tie that Python rounds away
            # from where float64 puts it: at most floor(top) + 1 units, and a sign only
            # where a value reaches -0.5 units.
            signs=int(low < -0.25),
            digits=len(str((int(np.floor(top)) + 1) // 10**decimals)),
            tolerance=top * 2.0**-51,
            plain=plain,
        )
        self.width = self.layout.width
        # Non-finite or huge values may need more room: those columns are made up front.
        self._chars = None if plain else self._made()

    def _python(self, rows: np.ndarray) -> list[bytes]:
        decimals, trim = self.layout.decimals, self.layout.trim
        return [
            (repr(round(v, decimals) + 0.0) if trim else num(v, decimals)).encode("ascii")
            for v in self.values[rows].tolist()
        ]

    def _made(self) -> np.ndarray:
        chars = np.empty((self.values.size, self.layout.width), dtype=np.uint8)
        slow = []
        for begin in range(0, self.values.size, _BLOCK):
            end = begin + _BLOCK
            rows = _number_block(self.values[begin:end], chars[begin:end], self.layout)
            if rows.size:
                slow.append(rows + begin)
        if slow:
            where = np.concatenate(slow)
            chars = _put_rows(chars, where, self._python(where))
        self.width = chars.shape[1]
        return chars

    def render(self, out: np.ndarray, begin: int, end: int) -> None:
        """Write rows ``begin:end`` into ``out`` (shape (end - begin, width), any strides)."""
        if self._chars is not None:
            out[:] = self._chars[begin:end]
            return
        rows = _number_block(self.values[begin:end], out, self.layout)
        for row, text in zip(rows.tolist(), self._python(rows + begin), strict=True):
            if len(text) > self.width:  # the layout has room for every rounding
                raise RuntimeError(f"{text!r} does not fit a column of {self.width} bytes")
            out[row] = 0
            out[row, self.width - len(text) :] = np.frombuffer(text, dtype=np.uint8)

    def chars(self) -> np.ndarray:
        """Padded rows: ASCII bytes and NULs, shape (n, width) (see :func:`table_bytes`)."""
        if self._chars is None:
            chars = np.empty((self.values.size, self.width), dtype=np.uint8)
            for begin in range(0, self.values.size, _BLOCK):
                end = min(begin + _BLOCK, self.values.size)
                self.render(chars[begin:end], begin, end)
            self._chars = chars
        return self._chars


def number_chars(values: np.ndarray, decimals: int, *, trim: bool = False) -> np.ndarray:
    """Floats as the bytes of :func:`num` (or json's, with ``trim``), one padded row each.

    The text of value ``i`` is row ``i`` with its NUL bytes dropped; the NULs sit where a
    shorter number has no sign, digit or trailing zero, so a whole table of such rows
    becomes text by deleting every NUL once (:func:`table_bytes`). See :class:`Numbers`.

    Returns
    -------
    ndarray of uint8, shape (n, width)
        ASCII bytes and NUL padding.
    """
    return Numbers(values, decimals, trim=trim).chars()


_BLOCK = 16384


class _Layout:
    """Where a column of numbers puts its sign, whole digits, point and decimals.

    A plain class with slots: a dataclass would be made (its methods generated and
    compiled) at every import, half a millisecond of the first write of a command.
    """

    __slots__ = ("decimals", "digits", "plain", "signs", "tolerance", "trim", "width")

    def __init__(
        self, *, decimals: int, trim: bool, signs: int, digits: int, tolerance: float, plain: bool
    ) -> None:
        self.decimals = decimals
        self.trim = trim
        self.signs = signs  # 1: a sign column in front
        self.digits = digits  # columns of the whole part
        self.tolerance = tolerance  # of a rounding tie, in units of the last decimal
        self.plain = plain  # every value finite and below _EXACT_LIMIT
        self.width = signs + digits + (decimals + 1 if decimals else 0)


def _put(chars: np.ndarray, offset: int, words: np.ndarray, count: int) -> None:
    """Write the first ``count`` (1-4) bytes of little-endian uint32 ``words`` at ``offset``."""
    if count == 4:
        chars[:, offset : offset + 4].view("<u4")[:, 0] = words
    elif count == 2:
        chars[:, offset : offset + 2].view("<u2")[:, 0] = words
    elif count == 1:
        chars[:, offset] = words
    else:  # 3
        chars[:, offset : offset + 2].view("<u2")[:, 0] = words
        chars[:, offset + 2] = words >> 16


def _number_block(values: np.ndarray, chars: np.ndarray, layout: _Layout) -> np.ndarray:
    """Fill ``chars`` with the numbers of ``values``; the rows left for Python."""
    decimals = layout.decimals
    with np.errstate(invalid="ignore", over="ignore"):
        scaled = values * 10.0**decimals
        units = np.rint(scaled)
        if layout.plain:
            # The product is rounded to binary; only where it sits within that rounding of
            # a half-way point could it round the other way from the exact decimal value.
            np.subtract(scaled, units, out=scaled)
            np.abs(scaled, out=scaled)
            slow = scaled >= 0.5 - layout.tolerance
        else:
            magnitude = np.abs(scaled)
            tie = np.abs(np.abs(scaled - np.trunc(scaled)) - 0.5) <= magnitude * 2.0**-51
            slow = ~(magnitude < _EXACT_LIMIT) | tie
    if layout.trim and decimals > 4:
        # repr() writes 0 < |x| < 1e-4 in exponent notation (7.9e-05): Python's job.
        tiny = np.abs(units)
        slow |= (tiny > 0) & (tiny < 10.0 ** (decimals - 4))
    where = np.flatnonzero(slow) if slow.any() else np.zeros(0, dtype=np.intp)
    if where.size:
        units[where] = 0.0
    if layout.signs:
        # -0.0 is not below 0: num() never writes "-0.000".
        chars[:, 0] = (units < 0).view(np.uint8) * np.uint8(ord("-"))
    np.abs(units, out=units)
    # int32 arithmetic where it holds the numbers (most columns): about twice as fast.
    small = layout.digits + decimals <= 9
    magnitude = units.astype(np.int32 if small else np.int64)
    signs, digits = layout.signs, layout.digits
    if digits == 1 and decimals == 6 and not layout.trim:  # Live Link's weights and angles
        high = magnitude // 10_000
        _put(chars, signs, _POINTED.take(high), 4)
        _put(chars, signs + 4, _PADDED.take(magnitude - high * 10_000), 4)
        return where
    scale = 10**decimals
    whole = magnitude // scale if decimals else magnitude
    if digits == 1:
        if decimals:
            # The digit and the point in one two-byte write.
            chars[:, signs : signs + 2].view("<u2")[:, 0] = whole + (ord("0") + (ord(".") << 8))
        else:
            chars[:, signs] = whole + ord("0")
    elif digits <= 4:
        _put(chars, signs, _LEADING.take(whole) >> (8 * (4 - digits)), digits)
    else:
        chars[:, signs : signs + digits] = _whole_chars(whole.astype(np.int64), digits)
    if not decimals:
        return where
    point = signs + digits
    if digits != 1:
        chars[:, point] = ord(".")
    fraction = magnitude - whole * scale
    chunks = -(-decimals // 4)
    if 4 * chunks != decimals:
        # Whole four-digit chunks; int32 holds two of them (far faster than int64 here).
        kind = np.int32 if chunks <= 2 else np.int64
        fraction = fraction.astype(kind, copy=False) * kind(10 ** (4 * chunks - decimals))
    parts = []
    for k in range(chunks):  # k = 0 is the lowest four digits
        if k < chunks - 1:
            high = fraction // 10_000
            parts.append(fraction - high * 10_000)
            fraction = high
        else:
            parts.append(fraction)
    parts.reverse()  # most significant first
    if layout.trim:
        # Trailing zero chunks vanish; the last non-zero one loses its trailing zeros
        # (one "0" stays when the whole fraction is zero).
        words = []
        later = None  # a non-zero chunk follows
        for k in range(chunks - 1, -1, -1):
            part = parts[k]
            if later is None:
                word = _TRIMMED.take(part)
                later = part > 0
            else:
                word = np.where(later, _PADDED.take(part), _TRIMMED.take(part))
                later = later | (part > 0)
            if k > 0:
                word = np.where(later, word, np.uint32(0))
            words.append(word)
        words.reverse()
    else:
        words = [_PADDED.take(part) for part in parts]
    for k, word in enumerate(words):
        count = min(4, decimals - 4 * k)
        _put(chars, point + 1 + 4 * k, word, count)
    return where


def rounded(values: np.ndarray, decimals: int) -> np.ndarray:
    """``float(num(v, decimals))`` of every value at once: what a reader of the text gets.

    The rounded units over ``10 ** decimals`` are the double nearest the text's decimal
    value, which is what ``float`` of the text gives; values within float64's error of a
    rounding tie, huge and non-finite ones go through :func:`num`.

    Parameters
    ----------
    values : ndarray of float, shape (n,)
    decimals : int

    Returns
    -------
    ndarray of float, shape (n,)
        Never -0.0 (as ``num`` never writes ``-0``).
    """
    values = np.asarray(values, dtype=float).reshape(-1)
    factor = 10.0**decimals
    with np.errstate(invalid="ignore", over="ignore"):
        scaled = values * factor
        units = np.rint(scaled)
        magnitude = np.abs(scaled)
        slow = ~(magnitude < _EXACT_LIMIT) | (np.abs(scaled - units) >= 0.5 - magnitude * 2.0**-51)
        out = units / factor + 0.0
    if slow.any():
        where = np.flatnonzero(slow)
        out[where] = [float(num(v, decimals)) for v in values[where].tolist()]
    return out


def same_room(columns: Sequence[np.ndarray], decimals: int) -> dict[tuple, list[int]]:
    """Indices of the columns whose numbers take the same room (:class:`Numbers`' layout).

    Columns of one group can be formatted as one: the same sign column and whole digits,
    so no more padding than each alone. From one min/max pass over the columns.
    """
    if columns and len({c.size for c in columns}) == 1 and columns[0].size:
        stack = np.stack(columns)
        lows, highs = stack.min(axis=1).tolist(), stack.max(axis=1).tolist()
    else:
        lows = [float(c.min(initial=0.0)) for c in columns]
        highs = [float(c.max(initial=0.0)) for c in columns]
    factor = 10.0**decimals
    groups: dict[tuple, list[int]] = {}
    for i, (low, high) in enumerate(zip(lows, highs, strict=True)):
        low, high = min(low, 0.0) * factor, max(high, 0.0) * factor
        top = max(high, -low)
        # The room Numbers gives the column (its _Layout), from the same extremes.
        plain = top < _EXACT_LIMIT
        key = (low < -0.25, len(str((int(np.floor(top)) + 1) // 10**decimals))) if plain else (i,)
        groups.setdefault(key, []).append(i)
    return groups


def number_columns(
    columns: Sequence[np.ndarray], decimals: int, *, trim: bool = False
) -> list[np.ndarray]:
    """:func:`number_chars` of every column, made together.

    Columns whose numbers take the same room (sign or not, digits of the whole part) are
    formatted in one pass over their values: numpy's cost per call, not per number, is
    what a column of a few thousand frames mostly pays.

    Parameters
    ----------
    columns : sequence of ndarray of float, shape (n_i,)
    decimals, trim
        As for :class:`Numbers`.

    Returns
    -------
    list of ndarray of uint8, shape (n_i, width_i)
    """
    arrays = [np.asarray(column, dtype=float).reshape(-1) for column in columns]
    groups = same_room(arrays, decimals)
    out: list[np.ndarray] = [np.zeros((0, 0), np.uint8)] * len(columns)
    for members in groups.values():
        chars = number_chars(np.concatenate([arrays[i] for i in members]), decimals, trim=trim)
        for i, rows in zip(members, split_rows(chars, [arrays[i] for i in members]), strict=True):
            out[i] = rows
    return out


def split_rows(rows: np.ndarray, parts: Sequence[np.ndarray]) -> list[np.ndarray]:
    """``rows`` made of ``parts`` concatenated, cut back into one view per part.

    The columns of a table are formatted in one pass over their concatenation; this hands
    each column its own rows (``rows[k]`` belongs to the part holding value ``k``).
    """
    pieces, begin = [], 0
    for part in parts:
        pieces.append(rows[begin : begin + part.size])
        begin += part.size
    return pieces


def _put_rows(chars: np.ndarray, rows: np.ndarray, texts: list[bytes]) -> np.ndarray:
    """``chars`` with the given rows replaced by ``texts`` (NUL-padded; wider if need be)."""
    width = max(chars.shape[1], *map(len, texts))
    if width > chars.shape[1]:
        chars = np.concatenate(
            [np.zeros((chars.shape[0], width - chars.shape[1]), np.uint8), chars], axis=1
        )
    chars[rows] = 0
    for row, text in zip(rows.tolist(), texts, strict=True):
        chars[row, width - len(text) :] = np.frombuffer(text, dtype=np.uint8)
    return chars


def integer_chars(values: np.ndarray, *, digits: int = 1) -> np.ndarray:
    """Integers as ``str(v)`` writes them, zero-padded to ``digits`` (for ``v >= 0``).

    Rows of ASCII bytes and NUL padding as :func:`number_chars` gives them.

    Parameters
    ----------
    values : ndarray of int, shape (n,)
        Negative values get a ``-`` before their digits (use ``digits=1`` for those).
    digits : int
        Zero-padded to at least this many digits.

    Returns
    -------
    ndarray of uint8, shape (n, width)
    """
    values = np.asarray(values).reshape(-1)
    if values.dtype != np.int32:  # int32 is kept (its arithmetic is the faster), else int64
        values = values.astype(np.int64)
    low, high = int(values.min(initial=0)), int(values.max(initial=0))
    if low == -(2**31):  # no int32 magnitude for it
        values = values.astype(np.int64)
    width = max(len(str(max(high, -low))), digits)
    signs = int(low < 0)
    chars = np.empty((values.size, signs + width), dtype=np.uint8)
    # '0' is 0x30 and a digit 0x3N: OR-ing 0x30 into the last `digits` bytes turns their
    # NUL padding into zeros and leaves the digits as they are.
    zeros = sum(0x30 << (8 * (3 - k)) for k in range(min(digits, 4)))
    for begin in range(0, values.size, _BLOCK):
        block = values[begin : begin + _BLOCK]
        out = chars[begin : begin + _BLOCK]
        if signs:
            out[:, 0] = (block < 0).view(np.uint8) * np.uint8(ord("-"))
        magnitude = np.abs(block)
        if width == 1:
            out[:, signs] = magnitude + ord("0")
        elif width <= 4:
            _put(
                out,
                signs,
                (_LEADING.take(magnitude) | np.uint32(zeros)) >> (8 * (4 - width)),
                width,
            )
        elif width <= 8 and digits <= 4:
            # Two four-digit chunks: the high one NUL-padded, the low one zero-padded
            # under it (or NUL-padded, with the zeros of `digits`, where there is none).
            high = magnitude // 10_000
            low = magnitude - high * 10_000
            above = high > 0
            _put(
                out, signs, np.where(above, _LEADING.take(high), 0) >> (8 * (8 - width)), width - 4
            )
            words = np.where(above, _PADDED.take(low), _LEADING.take(low) | np.uint32(zeros))
            _put(out, signs + width - 4, words, 4)
        else:
            body = _whole_chars(magnitude, width)
            padded = body[:, width - digits :]
            padded[padded == _NUL] = ord("0")
            out[:, signs:] = body
    return chars


def optional_integers(values: Sequence[int | None]) -> tuple[np.ndarray, np.ndarray]:
    """Integers that may be None (a phoneme's word, its stress) as an array and a mask.

    Returns
    -------
    (ndarray of int64, ndarray of bool), shape (n,) each
        The values with 0 where one is None, and where one is None.
    """
    # Through float64 (None becomes NaN in one C conversion, not a Python loop per value);
    # exact for every integer below 2**53, and any larger one takes the loop.
    numbers = np.array(values, dtype=float)
    missing = np.isnan(numbers)
    if np.abs(np.where(missing, 0.0, numbers)).max(initial=0.0) < 2.0**53:
        return np.where(missing, 0.0, numbers).astype(np.int64), missing
    exact = np.array([0 if v is None else int(v) for v in values], dtype=np.int64)
    return exact, missing


def integer_columns(columns: Sequence[np.ndarray]) -> list[np.ndarray]:
    """:func:`integer_chars` of every column, those of the same width made in one pass."""
    groups: dict[tuple[int, int], list[int]] = {}
    for i, column in enumerate(columns):
        low, high = int(np.min(column, initial=0)), int(np.max(column, initial=0))
        groups.setdefault((low < 0, len(str(max(high, -low)))), []).append(i)
    out: list[np.ndarray] = [np.zeros((0, 0), np.uint8)] * len(columns)
    for members in groups.values():
        parts = [np.asarray(columns[i], dtype=np.int64).reshape(-1) for i in members]
        for i, rows in zip(
            members, split_rows(integer_chars(np.concatenate(parts)), parts), strict=True
        ):
            out[i] = rows
    return out


def ragged_chars(texts: Sequence[bytes]) -> np.ndarray:
    """One row per text, NUL-padded in front to the longest (for :func:`table_bytes`).

    Parameters
    ----------
    texts : sequence of bytes
        None may hold a NUL byte.

    Returns
    -------
    ndarray of uint8, shape (len(texts), longest)
    """
    data = b"".join(texts)
    if b"\0" in data:
        raise ValueError("a text of a table may not hold a NUL byte")
    lengths = np.fromiter(map(len, texts), dtype=np.int64, count=len(texts))
    width = int(lengths.max(initial=0))
    if not width:
        return np.zeros((len(texts), 0), dtype=np.uint8)
    # Row r ends where its text ends in the joined bytes: a gather of the last `width`
    # bytes before that end, the ones before the row's own text set to NUL.
    ends = np.cumsum(lengths)
    columns = np.arange(width - 1, -1, -1)
    source = ends[:, None] - 1 - columns[None, :]
    flat = np.frombuffer(data, dtype=np.uint8)
    out = flat[np.maximum(source, 0)]
    out[columns[None, :] >= lengths[:, None]] = 0
    return out


def distinct_codes(values: Sequence[str]) -> tuple[list[str], np.ndarray]:
    """The distinct ``values`` and the index of each value among them (for :func:`choice_chars`).

    Parameters
    ----------
    values : sequence of str (any hashable)

    Returns
    -------
    (list, ndarray of intp, shape (len(values),))
        The distinct values in no particular order (a set's: a text chosen by its code is
        the same text whatever the order), and ``distinct.index(v)`` of every value.
    """
    distinct = list(set(values))
    codes = dict(zip(distinct, range(len(distinct)), strict=True))
    if len(values) < 2:  # itemgetter of one key gives the item, not a tuple
        return distinct, np.fromiter(map(codes.__getitem__, values), np.intp, len(values))
    # One itemgetter call looks every value up in C: a third faster than map() and fromiter.
    return distinct, np.array(itemgetter(*values)(codes), dtype=np.intp)


def choice_chars(texts: Sequence[bytes], codes: np.ndarray) -> np.ndarray:
    """Row ``i`` holds ``texts[codes[i]]`` (NUL-padded in front), for :func:`table_bytes`.

    Parameters
    ----------
    texts : sequence of bytes
        The distinct texts; none may hold a NUL byte.
    codes : ndarray of int, shape (n,)
        Index into ``texts`` of every row.
    """
    return ragged_chars(texts)[np.asarray(codes, dtype=np.intp).reshape(-1)]


def strings_chars(strings: Sequence[bytes]) -> np.ndarray:
    """One row per string (NUL-padded), for :func:`table_bytes`; repeated strings shared."""
    texts, codes = np.unique(np.array(strings, dtype=object), return_inverse=True)
    return choice_chars(texts.tolist(), codes)


_SAMPLE = 1 << 16
_NUL_SHARE = 20  # above one NUL in this many bytes translate() wins (measured: 15-25)
_TABLE_BLOCK = 1 << 20  # bytes of a block of rows (a thousand or more; half the L2 cache)


def table_bytes(
    fields: Sequence[np.ndarray | bytes], n: int, *, prefix: bytes = b""
) -> bytes | bytearray:
    """``n`` rows, each its fields' texts one after the other, as one text.

    Parameters
    ----------
    fields : sequence of Numbers, (ndarray of uint8, shape (n, w)) or bytes
        A column of numbers (:class:`Numbers`, formatted into the table's rows), per-row
        texts padded with NULs (:func:`number_chars`, :func:`integer_chars`,
        :func:`choice_chars`) or a text the same in every row (separators, line ends;
        without NUL bytes). A field given twice is made once and copied.
    n : int
        Number of rows.
    prefix : bytes
        Text before the first row (a header; without NUL bytes).

    Returns
    -------
    bytes or bytearray
        The prefix, then row after row (put line ends in the fields), the NUL padding
        dropped.

    Notes
    -----
    Every field keeps one column range in a byte matrix of a block of rows: the constant
    texts are laid down once as a repeated row, each field is one strided copy, and one
    pass deletes the padding (``bytearray.replace``, a memchr loop, while NULs are few, as
    when numbers of a column mostly have the same width; ``translate`` where they are many).
    """
    if b"\0" in prefix:
        raise ValueError("the prefix of a table may not hold a NUL byte")
    chunks = list(_table_chunks(fields, n))
    if len(chunks) == 1:
        return prefix + chunks[0] if prefix else chunks[0]
    return b"".join([prefix, *chunks])


def write_table(
    stream: IO[bytes], fields: Sequence[np.ndarray | bytes], n: int, *, prefix: bytes = b""
) -> None:
    """Write :func:`table_bytes` to ``stream`` block by block (no whole copy in memory).

    A block of rows is made, its padding dropped and written before the next: each step
    works on a few hundred kilobytes that stay in the cache, where a whole take of
    megabytes would be allocated (and faulted in) twice more.
    """
    if b"\0" in prefix:
        raise ValueError("the prefix of a table may not hold a NUL byte")
    stream.write(prefix)
    for chunk in _table_chunks(fields, n):
        # Read-only: the block is nobody else's, so a stream may keep it without a copy
        # (asa.commands._outputs.RenderedOutput).
        stream.write(memoryview(chunk).toreadonly())


def table_blocks(fields: Sequence[np.ndarray | bytes], n: int):
    """The text of :func:`table_bytes` a block of rows at a time (new objects, each whole
    rows, in order): for a writer that changes the text of each block before writing it."""
    return _table_chunks(fields, n)


def _table_chunks(fields: Sequence[np.ndarray | bytes], n: int):
    """The text of the rows of :func:`table_bytes`, a block of rows at a time."""
    template = bytearray()
    slots: list[tuple[int, Any]] = []
    first: dict[int, int] = {}  # id of a field -> offset of its first slot
    copies: list[tuple[int, int, int]] = []  # (offset, offset of the first slot, width)
    for field in fields:
        if isinstance(field, (bytes, bytearray)):
            if b"\0" in field:
                raise ValueError("a constant field may not hold a NUL byte")
            template += field
            continue
        width = field.width if isinstance(field, Numbers) else field.shape[1]
        if id(field) in first:
            # The same column again (a left and a right shape): copied, not made twice.
            copies.append((len(template), first[id(field)], width))
        else:
            first[id(field)] = len(template)
            slots.append((len(template), field))
        template += bytes(width)
    if not n or not template:
        return
    # Row block by row block (the rows in the cache, numpy's temporaries small). Arrays go in
    # as 8-, 4-, 2- and 1-byte words: one strided copy per word size is several times
    # faster than numpy's copy of short byte rows.
    step = max(1, min(_BLOCK, _TABLE_BLOCK // len(template)))
    step = -(-n // -(-n // step))  # blocks of equal size: no last block of a few rows
    # Each row's text of a field is copied as one item (a numpy void of its width): one
    # strided copy per field, several times faster than numpy's copy of short byte rows
    # and than words of 8, 4, 2 and 1 bytes, which rows of odd widths leave unaligned.
    pieces = [
        (offset, _row_items(field), np.dtype((np.void, field.shape[1])))
        for offset, field in slots
        if not isinstance(field, Numbers) and field.shape[1]
    ]
    copied = [
        (offset, source, np.dtype((np.void, width))) for offset, source, width in copies if width
    ]
    numbers = [(offset, field) for offset, field in slots if isinstance(field, Numbers)]
    dense = None  # whether NULs are many (decided on the first block that has some)
    spare = None  # the buffer of a block whose text went out NUL-deleted (a new object)
    for begin in range(0, n, step):
        end = min(begin + step, n)
        if spare is not None and end - begin == step:
            # Every slot is written whole in every block, so the buffer of a block handed
            # on as a copy (its NULs deleted) serves the next one as it is.
            buffer = spare
        else:
            buffer = template * (end - begin)
        block = np.frombuffer(buffer, dtype=np.uint8).reshape(end - begin, len(template))
        for offset, field in numbers:
            field.render(block[:, offset : offset + field.width], begin, end)
        for target, items, kind in pieces:
            block[:, target : target + kind.itemsize].view(kind)[:, 0] = items[begin:end]
        for target, source, kind in copied:
            rows = block[:, source : source + kind.itemsize].view(kind)[:, 0]
            block[:, target : target + kind.itemsize].view(kind)[:, 0] = rows
        del block  # the buffer is not resized under numpy's view
        # A block without padding (every number of a column as wide: Live Link's take) is
        # its own text and goes out as it is; one memchr tells, and stops at a first NUL.
        if not slots or buffer.find(0) < 0:
            spare = None
            yield buffer
            continue
        if dense is None:
            # Deleting NULs: replace() costs a memchr and a copy per NUL, translate() a
            # fixed cost per byte; the rows are alike, so their first 64 kB tell which is
            # cheaper (counting a whole block would cost as much as deleting).
            sample = min(len(buffer), _SAMPLE)
            dense = buffer.count(0, 0, sample) * _NUL_SHARE > sample
        yield buffer.translate(None, b"\0") if dense else buffer.replace(b"\0", b"")
        spare = buffer if end - begin == step else None


def _row_items(chars: np.ndarray) -> np.ndarray:
    """Padded rows as one numpy void item each (shape (n,)), copied if need be to do so."""
    if chars.strides[1] != 1:
        chars = np.ascontiguousarray(chars)
    return chars.view(np.dtype((np.void, chars.shape[1])))[:, 0]


def resample(channels: np.ndarray, *, fps: float, times: np.ndarray) -> np.ndarray:
    """Channels sampled at ``fps`` read at ``times`` by linear interpolation.

    The values of ``np.interp(times, np.arange(n) / fps, row)`` for every row, bit for bit
    (the same operations in the same order), with the search for each time done once for
    all channels instead of once per channel. See :class:`Resampler` to read the same
    channels at several sets of times.

    Parameters
    ----------
    channels : ndarray of float, shape (k, n)
        One channel per row, frame ``i`` at ``i / fps`` seconds.
    fps : float
        Frames per second of the channels.
    times : ndarray of float, shape (m,)
        Seconds, ascending; before the first frame the first value holds, after the last the
        last.

    Returns
    -------
    ndarray of float, shape (k, m)
    """
    return Resampler(channels, fps=fps).at(times)


class Resampler:
    """Channels sampled at ``fps``, to be read at other times (see :func:`resample`)."""

    def __init__(self, channels: np.ndarray, *, fps: float) -> None:
        self.channels = np.asarray(channels, dtype=float)
        n = self.channels.shape[1]
        if n == 0:
            raise ValueError("cannot resample channels without frames")
        self.source = np.arange(n) / fps
        # As np.interp's slopes: (y[j + 1] - y[j]) / (x[j + 1] - x[j]).
        self.slopes = np.diff(self.channels, axis=1) / np.diff(self.source) if n > 1 else None

    def at(self, times: np.ndarray) -> np.ndarray:
        """The channels at ``times`` (seconds, ascending): shape (k, len(times))."""
        channels, source = self.channels, self.source
        n = source.size
        times = np.asarray(times, dtype=float)
        if self.slopes is None:
            return np.repeat(channels, times.size, axis=1)
        # As np.interp: index j with source[j] <= t < source[j + 1]; the ends hold their values.
        j = np.searchsorted(source, times, side="right") - 1
        base = np.clip(j, 0, n - 2)
        out = np.take(self.slopes, base, axis=1)
        out *= times - source[base]
        out += np.take(channels, base, axis=1)
        # Where np.interp takes a value as it is: a time on a frame, or outside the frames.
        held = np.flatnonzero((j < 0) | (j >= n - 1) | (source[base] == times))
        if held.size:
            out[:, held] = channels[:, np.clip(j[held], 0, n - 1)]
        return out


def _left_aligned_text(chars: np.ndarray) -> np.ndarray:
    """Padded rows as numpy bytes (``S``) with the padding dropped."""
    n = chars.shape[0]
    if not n:
        return np.zeros(0, dtype="S1")
    lines = bytes(table_bytes([chars, b"\n"], n)).split(b"\n")[:-1]
    return np.array(lines, dtype=f"S{max(chars.shape[1], 1)}")


def integer_text(values: np.ndarray, *, digits: int = 1) -> np.ndarray:
    """Integers as decimal text, as ``f"{v:0{digits}d}"`` writes them (for ``v >= 0``).

    Parameters
    ----------
    values : ndarray of int, shape (n,)
        Negative values get a ``-`` before their digits (as ``str(v)`` writes them; use
        ``digits=1`` for those).
    digits : int
        Zero-padded to at least this many digits.

    Returns
    -------
    ndarray of bytes (numpy ``S``), shape (n,)
        ASCII text of each value; join with :func:`concat` and ``b"".join(...tolist())``.
    """
    return _left_aligned_text(integer_chars(values, digits=digits))


def fixed_text(values: np.ndarray, decimals: int, *, trim: bool = False) -> np.ndarray:
    """Floats as text with ``decimals`` fixed decimals, the bytes :func:`num` writes.

    The text of :func:`number_chars` as numpy bytes (``S``), one string per value.

    Parameters
    ----------
    values : ndarray of float, shape (n,)
        Any unit; the caller has converted it.
    decimals : int
        Digits after the point (0 writes no point).
    trim : bool
        Drop trailing zeros of the fraction but keep one digit: ``repr(round(v, decimals))``
        for ``decimals >= 1``, the text ``json`` writes for a rounded float.

    Returns
    -------
    ndarray of bytes (numpy ``S``), shape (n,)
        ASCII text of each value.
    """
    return _left_aligned_text(number_chars(values, decimals, trim=trim))


def concat(*parts: np.ndarray | bytes) -> np.ndarray:
    """Element-wise concatenation of bytes arrays and constant bytes (numpy ``S``)."""
    result = parts[0]
    for part in parts[1:]:
        result = np.strings.add(result, part)
    return np.asarray(result)


def merged_meta(script: Script) -> dict[str, str]:
    """The timeline's notes overlaid with the script's provenance, sorted by name."""
    meta = {str(k): str(v) for k, v in script.timeline.meta.items()}
    meta.update({str(k): str(v) for k, v in script.meta.items()})
    return dict(sorted(meta.items()))


def spans_fit(text: str, spans: Sequence[tuple[str, int | None, int | None]]) -> bool:
    """True when each (word, start, end) span holds its word, in order, inside ``text``."""
    position = 0
    for word, start, end in spans:
        if start is None or end is None or start < position or end > len(text):
            return False
        if text[start:end] != word:
            return False
        position = end
    return True


def locate(text: str, words: Sequence[str]) -> list[tuple[int, int]] | None:
    """Spans of ``words`` found in order in ``text``; None when one is missing."""
    spans, position = [], 0
    for word in words:
        start = text.find(word, position)
        if start < 0:
            return None
        spans.append((start, start + len(word)))
        position = start + len(word)
    return spans


def speech_from_words(
    words: Sequence[tuple[str, float, float, int | None, int | None]],
    *,
    text: str | None,
    duration: float,
    backend: str,
) -> Speech:
    """A Speech (without audio) from timed words read from a file.

    Parameters
    ----------
    words : sequence of (text, start, end, char_start, char_end)
        Times in seconds; character spans into ``text`` or None.
    text : str or None
        The speech text; when absent, or when the spans do not fit it, the words joined by
        spaces stand in for it (and the spans are recomputed).
    duration : float
        Seconds; raised to the end of the last word.
    backend : str
        Where the timing came from (for provenance).

    Raises
    ------
    huge.errors.ParameterError
        The speech would end beyond the duration limit (:mod:`huge.limits`).
    """
    spans = [(w, cs, ce) for w, _, _, cs, ce in words]
    if text is None or not spans_fit(text, spans):
        located = locate(text, [w for w, *_ in words]) if text is not None else None
        if located is None:
            text = " ".join(w for w, *_ in words)
            located = locate(text, [w for w, *_ in words])
        spans = [(w, a, b) for (w, *_), (a, b) in zip(words, located, strict=True)]
    timed = tuple(
        TimedWord(text=w, char_start=int(cs), char_end=int(ce), start=float(s), end=float(e))
        for (w, s, e, _, _), (_, cs, ce) in zip(words, spans, strict=True)
    )
    last = max((w.end for w in timed), default=0.0)
    # Checked here, once for every reader: a word ending in a billion seconds is refused.
    check_duration(max(float(duration), last), what="the speech (its last word)", ends=True)
    return Speech(
        text=text,
        words=timed,
        duration=max(float(duration), last),
        backend=backend,
    )


def script_from_parts(
    speech: Speech, timeline: Timeline, *, fps: float, meta: Mapping[str, str]
) -> Script:
    """A Script whose tracks are rendered from its timeline at ``fps`` (HUGE XML, BML).

    Rendered as the asa that made the script rendered it, from the shape, seed and
    expressivity its ``meta`` records (:func:`asa.motion.recorded_tracks`; plainly when it
    records none). The mouth channels are rendered from the speech's phonemes when the
    ``meta`` says it was made with lip sync (``mouth: on``; :func:`asa.lipsync.with_mouth`).
    """
    # Imported here: rendering is only needed by readers of formats without tracks.
    from asa.lipsync import with_mouth
    from asa.motion import recorded_tracks

    check_fps(fps)  # the one contract of a frame rate (asa.settings)
    tracks = recorded_tracks(timeline, speech, meta, fps=float(fps))
    if meta.get("mouth") == "on":
        tracks = with_mouth(tracks, speech)
    return Script(speech=speech, timeline=timeline, tracks=tracks, meta=dict(meta))
