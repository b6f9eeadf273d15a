"""The writers' byte-matrix tables give the bytes of Python's own formatting, row by row."""

from __future__ import annotations

import numpy as np
import pytest
from lxml import etree

from asa.formats._common import (
    Numbers,
    choice_chars,
    integer_chars,
    integer_columns,
    num,
    number_chars,
    number_columns,
    resample,
    rounded,
    table_bytes,
)
from asa.formats.bml import _Escapes
from huge import xmltext


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(2026)


def _values(rng, n: int = 20_000) -> np.ndarray:
    return np.concatenate(
        [
            rng.normal(0, 5, n),
            -rng.random(n // 4) * 1e-4,  # rounds to -0.0000: written without the sign
            np.round(rng.normal(0, 3, n // 4), 4),
            np.round(rng.normal(0, 3, n // 4), 5) + 5e-5,  # next to rounding ties
            np.arange(-800, 800) / 16,  # exact binary halves and quarters
            rng.normal(0, 1e8, n // 10),  # large whole parts
            [0.0, -0.0, 0.5, -0.5, 2.5, -2.5, 9.99995, -9.99995, 99999.99995, 1e14, -3e13],
        ]
    )


def _python(values: np.ndarray, decimals: int) -> list[bytes]:
    # f"{x:.{d}f}" writes "-0.0000" for small negatives; num() and the writers never do.
    out = []
    for x in values.tolist():
        text = f"{x:.{decimals}f}"
        if text.startswith("-") and float(text) == 0.0:
            text = text[1:]
        out.append(text.encode("ascii"))
    return out


@pytest.mark.parametrize("decimals", [0, 1, 3, 4, 6, 7])
def test_a_table_of_numbers_is_python_formatting_line_by_line(rng, decimals):
    values = _values(rng)
    # Numbers formatted straight into the table's rows, and as padded rows of their own.
    for field in (Numbers(values, decimals), number_chars(values, decimals)):
        lines = bytes(table_bytes([field, b"\n"], values.size)).split(b"\n")[:-1]
        assert lines == _python(values, decimals)


@pytest.mark.parametrize("decimals", [1, 3, 4, 6])
def test_trimmed_numbers_are_json_of_the_rounded_float(rng, decimals):
    values = _values(rng)
    lines = bytes(table_bytes([Numbers(values, decimals, trim=True), b"\n"], values.size))
    expected = [repr(round(v, decimals) + 0.0).encode() for v in values.tolist()]
    assert lines.split(b"\n")[:-1] == expected


@pytest.mark.parametrize("decimals", [1, 4, 6])
def test_columns_mostly_of_zeros_are_written_as_any_other(rng, decimals):
    # A face or a mouth at rest: most values exactly 0 (or -0.0), the others anything,
    # ties included; only the others are formatted, the zeros get one row's text.
    values = _values(rng, 4000)
    values[rng.random(values.size) < 0.9] = 0.0
    values[rng.random(values.size) < 0.05] = -0.0
    assert np.count_nonzero(values) * 4 < values.size
    for field in (Numbers(values, decimals), number_chars(values, decimals)):
        lines = bytes(table_bytes([field, b"\n"], values.size)).split(b"\n")[:-1]
        assert lines == _python(values, decimals)
    trimmed = bytes(table_bytes([Numbers(values, decimals, trim=True), b"\n"], values.size))
    expected = [repr(round(v, decimals) + 0.0).encode() for v in values.tolist()]
    assert trimmed.split(b"\n")[:-1] == expected


def test_non_finite_and_huge_values_are_written_as_num_writes_them():
    values = np.array([np.nan, np.inf, -np.inf, 1e20, -1e16, 1.25, -0.0])
    lines = bytes(table_bytes([Numbers(values, 4), b";"], values.size)).split(b";")[:-1]
    assert lines == [num(v, 4).encode() for v in values.tolist()]


def test_columns_made_together_are_each_columns_own_text(rng):
    columns = [rng.normal(0, 50, 300), rng.random(300), -rng.random(200), rng.random(0)]
    made = number_columns(columns, 4)
    for column, chars in zip(columns, made, strict=True):
        lines = bytes(table_bytes([chars, b"\n"], column.size)).split(b"\n")[:-1]
        assert lines == _python(column, 4)
    integers = [rng.integers(-(10**6), 10**6, 500), rng.integers(0, 9, 500), np.arange(12)]
    for column, chars in zip(integers, integer_columns(integers), strict=True):
        lines = bytes(table_bytes([chars, b"\n"], column.size)).split(b"\n")[:-1]
        assert lines == [str(v).encode() for v in column.tolist()]


@pytest.mark.parametrize("digits", [1, 2, 3, 5, 7])
def test_zero_padded_integers_are_python_formatting(rng, digits):
    values = np.concatenate([rng.integers(0, 10**8, 5000), rng.integers(0, 120, 5000), [0, 9]])
    lines = bytes(table_bytes([integer_chars(values, digits=digits), b"\n"], values.size))
    assert lines.split(b"\n")[:-1] == [f"{v:0{digits}d}".encode() for v in values.tolist()]


def test_rows_join_fields_and_constants_in_order(rng):
    a, b = rng.normal(0, 3, 4000), rng.integers(-50, 50, 4000)
    words = [b"x", b"longer", b"", b"mid"]
    codes = rng.integers(0, len(words), 4000)
    fields = [b"[", Numbers(a, 2), b"|", integer_chars(b), b"|", choice_chars(words, codes)]
    text = bytes(table_bytes([*fields, b"]\n"], 4000, prefix=b"head\n"))
    expected = b"head\n" + b"".join(
        b"[%s|%d|%s]\n" % (num(x, 2).encode(), y, words[c])
        for x, y, c in zip(a.tolist(), b.tolist(), codes.tolist(), strict=True)
    )
    assert text == expected


def test_a_field_given_twice_is_written_twice(rng):
    values = rng.normal(0, 1, 3000)
    field = Numbers(values, 3)
    text = bytes(table_bytes([field, b",", field, b"\n"], values.size))
    assert text.split(b"\n")[:-1] == [b"%s,%s" % (t, t) for t in _python(values, 3)]


def test_dense_and_sparse_padding_give_the_same_text(rng):
    # Mostly zeros pad heavily (deleted by translate), varied numbers little (by replace).
    for values in (np.where(rng.random(50_000) < 0.9, 0.0, rng.random(50_000)), rng.random(9)):
        text = bytes(table_bytes([Numbers(values, 4, trim=True), b" "], values.size))
        assert text == b"".join(repr(round(v, 4) + 0.0).encode() + b" " for v in values.tolist())


def test_empty_tables_give_their_prefix_only():
    assert table_bytes([Numbers(np.zeros(0), 4), b"\n"], 0, prefix=b"h\n") == b"h\n"


def test_nul_bytes_are_refused_where_they_would_vanish():
    with pytest.raises(ValueError, match="NUL"):
        table_bytes([b"a\0b"], 2)
    with pytest.raises(ValueError, match="NUL"):
        choice_chars([b"ok", b"bad\0"], np.array([0, 1]))


def test_resampling_is_np_interp_bit_for_bit(rng):
    for _ in range(60):
        n = int(rng.integers(1, 400))
        fps = float(rng.choice([25.0, 30.0, 29.97, 7.3, 1.0]))
        rate = float(rng.choice([60.0, 25.0, 100.0, 13.1]))
        channels = rng.normal(0, 10, (3, n))
        channels[0, :: max(1, n // 5)] = -0.0
        span = (n - 1) / fps
        times = np.arange(int(np.floor(span * rate + 1e-9)) + 1) / rate
        times = np.concatenate([[-1.0], times, [span + 2.0]])
        out = resample(channels, fps=fps, times=times)
        source = np.arange(n) / fps
        for row, channel in zip(out, channels, strict=True):
            expected = np.interp(times, source, channel)
            assert np.array_equal(row.view(np.int64), expected.view(np.int64))


def test_text_is_escaped_as_lxml_escapes_it(rng):
    alphabet = [*"ab <>&\"'\r\n\t;#é€😀", "]]>", "&amp;"]
    for _ in range(300):
        text = "".join(rng.choice(alphabet, size=int(rng.integers(0, 12))).tolist())
        element = etree.Element("x")
        element.text = text
        serialized = etree.tostring(element, encoding="UTF-8")
        inner = serialized[3:-4] if text else b""
        assert xmltext.checked_text(text).encode("utf-8") == inner
        attribute = etree.Element("x")
        attribute.set("a", text)
        expected = etree.tostring(attribute, encoding="UTF-8")[6:-3]
        assert _Escapes().attribute(text).encode("utf-8") == expected


@pytest.mark.parametrize(
    ("value", "decimals"),
    [(9.5, 0), (-9.5, 0), (99.5, 0), (-0.5, 0), (0.5, 0), (9.99995, 4), (-9.99995, 4),
     (0.95, 1), (-0.45, 1), (999.9995, 3), (-0.00005, 4), (0.00015, 4)],
)  # fmt: skip
def test_a_column_whose_extreme_is_a_tie_has_room_for_its_rounding(value, decimals):
    # Alone in its column, the tie decides the column's width; Python's rounding of it
    # (up to a new digit, or to a sign) must fit.
    for values in (np.array([value]), np.array([value, 0.0, -value / 3])):
        text = bytes(table_bytes([Numbers(values, decimals), b"\n"], values.size))
        assert text.split(b"\n")[:-1] == _python(values, decimals)


def test_the_digit_tables_hold_the_four_digit_texts():
    from asa.formats._common import _LEADING, _PADDED, _TRIMMED

    def words(texts) -> np.ndarray:
        return np.frombuffer(b"".join(t.encode("ascii") for t in texts), dtype="<u4")

    numbers = range(10_000)
    assert np.array_equal(_PADDED, words(f"{i:04d}" for i in numbers))
    assert np.array_equal(_LEADING, words(f"{i:>4d}".replace(" ", "\0") for i in numbers))
    trimmed = ((f"{i:04d}".rstrip("0") or "0").ljust(4, "\0") for i in numbers)
    assert np.array_equal(_TRIMMED, words(trimmed))


def test_sync_references_made_at_once_are_each_references_own(rng):
    from asa.formats.bml import _reference, _references, _texts_of

    for _ in range(30):
        n = int(rng.integers(1, 60))
        times = np.sort(np.round(rng.random(n) * 30, 4)).tolist()
        ids = [f"w{i}" for i in range(n)]
        queries = np.concatenate(
            [rng.random(50) * 32 - 1, times[: n // 2], np.array(times[: n // 3]) + 5e-5]
        ).tolist()
        made = _texts_of(_references(ids, times, queries))
        assert made == [_reference(ids, times, t) for t in queries]


@pytest.mark.parametrize("decimals", [0, 1, 3, 4, 6])
def test_rounded_values_are_the_floats_of_their_texts(rng, decimals):
    values = _values(rng)
    expected = [float(num(v, decimals)) for v in values.tolist()]
    got = rounded(values, decimals)
    assert got.tolist() == expected
    assert not np.signbit(got[got == 0.0]).any()  # never -0.0, as num never writes "-0"
    special = np.array([np.inf, -np.inf, np.nan, 1e300, -0.0])
    assert [repr(v) for v in rounded(special, 4).tolist()] == [
        repr(float(num(v, 4))) for v in special.tolist()
    ]
