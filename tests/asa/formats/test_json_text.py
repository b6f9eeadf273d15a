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
    ints = [None, 0, 1, None, 2, 1]  # a few distinct values: chosen from their texts
    many = [None, *range(-40, 40)]  # many: written by the integer table
    for chars, values in ((_texts(texts), texts), (_integers(ints), ints), (_integers(many), many)):
        lines = bytes(table_bytes([chars, b"\n"], len(values))).decode().split("\n")[:-1]
        assert lines == [json.dumps(v, ensure_ascii=False) for v in values]
