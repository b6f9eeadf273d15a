"""The JSON writer's own pieces of text are json's, byte for byte."""

from __future__ import annotations

import json

import pytest

from asa.formats._common import table_bytes
from asa.formats.jsonscript import _integers, _key, _texts


@pytest.mark.parametrize("name", ["pitch", "viseme_aa", "é", "\u2028", '"q"', "\\", "\x00", "🙂"])
def test_keys_are_json_dumps_of_the_name(name):
    assert _key(name) == json.dumps(name)


def test_strings_and_integers_are_json_of_each_value():
    texts = ["a", "é", "a", '"', "🙂", "a"]
    ints = [None, 0, 1, None, 2, 1]  # a phoneme's stress
    many = [None, *range(-40, 40)]  # negative ones too
    large = [2**62, None, -(2**53) - 1, 7]  # beyond float64's exact integers
    cases = [(_texts(texts), texts), *((_integers(v), v) for v in (ints, many, large, [3, 10]))]
    for chars, values in cases:
        lines = bytes(table_bytes([chars, b"\n"], len(values))).decode().split("\n")[:-1]
        assert lines == [json.dumps(v, ensure_ascii=False) for v in values]


@pytest.mark.parametrize("values", [[], ["a"], ["b", "b"], ["x", "é", "x", "", "🙂", "é"]])
def test_distinct_codes_give_each_value_back(values):
    from asa.formats._common import distinct_codes

    distinct, codes = distinct_codes(values)
    assert sorted(distinct) == sorted(set(values))
    assert [distinct[c] for c in codes.tolist()] == values
