"""Tables made block by block (one reused buffer) give the bytes of one block."""

from __future__ import annotations

import io

import numpy as np
import pytest

import asa.formats._common as common
import asa.formats.livelink as livelink
from asa.commands._outputs import RenderedOutput
from asa.formats._common import Numbers, integer_chars, number_chars, table_bytes, write_table


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(20)


def _fields(rng, n):
    values = rng.normal(0.0, 3.0, n)
    values[rng.random(n) < 0.3] = 0.0
    column = number_chars(values, 3)
    return [
        b"[",
        integer_chars(np.arange(n)),
        b",",
        Numbers(rng.uniform(-1, 1, n), 6),
        b",",
        column,
        b"|",
        column,  # the same column again: copied
        b"]\n",
    ]


@pytest.mark.parametrize("n", [1, 7, 64, 65, 333])
def test_blocks_of_any_size_give_the_bytes_of_one_block(monkeypatch, rng, n):
    fields = _fields(rng, n)
    whole = bytes(table_bytes(fields, n))
    assert whole.count(b"\n") == n and b"\0" not in whole
    for block_bytes in (64, 200, 1000):
        monkeypatch.setattr(common, "_TABLE_BLOCK", block_bytes)
        assert bytes(table_bytes(fields, n)) == whole
        kept = RenderedOutput()
        write_table(kept, fields, n, prefix=b"head\n")
        assert kept.getvalue() == b"head\n" + whole
        # Every block handed on is its own: none is changed by the blocks after it.
        assert len({id(piece.obj) for piece in kept.pieces[1:]}) == len(kept.pieces) - 1


def test_a_table_of_constants_only_hands_on_a_new_buffer_per_block(monkeypatch):
    monkeypatch.setattr(common, "_TABLE_BLOCK", 8)
    kept = RenderedOutput()
    write_table(kept, [b"ab", b"c\n"], 10)
    assert kept.getvalue() == b"abc\n" * 10
    assert len({id(piece.obj) for piece in kept.pieces}) == len(kept.pieces) > 1


def test_live_link_frames_in_several_blocks_give_the_same_take(monkeypatch, script):
    whole = io.BytesIO()
    livelink.write(script, whole)
    monkeypatch.setattr(livelink, "_FRAMES_PER_BLOCK", 50)
    monkeypatch.setattr(common, "_TABLE_BLOCK", 4096)
    blocks = io.BytesIO()
    livelink.write(script, blocks)
    assert blocks.getvalue() == whole.getvalue()


def test_optional_integers_mark_none_and_keep_every_integer_exact():
    from asa.formats._common import optional_integers

    numbers, missing = optional_integers([3, None, 0, None, 12])
    assert numbers.tolist() == [3, 0, 0, 0, 12]
    assert missing.tolist() == [False, True, False, True, False]
    big = 2**60 + 1  # beyond float64's exact integers: the slow path keeps it
    numbers, missing = optional_integers([big, None])
    assert numbers.tolist() == [big, 0] and missing.tolist() == [False, True]
    numbers, missing = optional_integers([])
    assert numbers.size == 0 and missing.size == 0


@pytest.mark.parametrize("short_first", [True, False])
def test_blocks_with_and_without_padding_each_keep_their_text(monkeypatch, short_first):
    # Two-digit integers: the rows of 1..9 are padded, those of 10..99 are not, so some
    # blocks go out as they are and others NUL-deleted; none may change another's text.
    values = np.concatenate([np.full(40, 7), np.full(40, 42)])
    if not short_first:
        values = values[::-1].copy()
    monkeypatch.setattr(common, "_TABLE_BLOCK", 40)  # ten rows of four bytes a block
    kept = RenderedOutput()
    write_table(kept, [integer_chars(values), b",\n"], values.size)
    assert kept.getvalue() == "".join(f"{v},\n" for v in values.tolist()).encode()
    assert len({id(piece.obj) for piece in kept.pieces}) == len(kept.pieces) == 8


def test_fields_of_any_layout_are_copied_row_by_row():
    # Broadcast, reversed, sliced and Fortran-ordered rows: each copied as one item a row.
    rows = np.arange(15, dtype=np.uint8).reshape(5, 3) + ord("a")
    wide = np.zeros((5, 7), dtype=np.uint8)
    wide[:, 2:5] = rows
    fields = [
        np.broadcast_to(np.frombuffer(b"<>", dtype=np.uint8), (5, 2)),
        rows[::-1],
        wide[:, 2:5],
        np.asfortranarray(rows),
        np.zeros((5, 0), dtype=np.uint8),
        b"\n",
    ]
    expected = b"".join(
        b"<>" + bytes(rows[4 - i]) + bytes(rows[i]) + bytes(rows[i]) + b"\n" for i in range(5)
    )
    assert bytes(table_bytes(fields, 5)) == expected
