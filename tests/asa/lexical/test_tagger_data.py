"""The shipped tagger weights: compiled faithfully from textblob-aptagger's pickle."""

import importlib.util
import pickle

import numpy as np
import pytest

from asa.errors import AsaError
from asa.lexical import resources, tagger_data

CLASSES = tuple(sorted(["NN", "VB", "DT", "JJ", *(f"X{i:02d}" for i in range(41))]))


def _tiny_model():
    weights = {
        "bias": {"NN": 1.5, "DT": -0.25},
        "i word dog": {"NN": 2.0, "VB": 0.125},
        "i word run": {"VB": 3.0, "NN": 0.5},
        "i-1 tag DT": {"NN": 1.0, "JJ": 0.75},
    }
    return weights, {"the": "DT"}, CLASSES


@pytest.mark.skipif(
    importlib.util.find_spec("textblob_aptagger") is None,
    reason="textblob-aptagger (a dev dependency) is not installed",
)
def test_shipped_file_is_what_the_installed_pickle_compiles_to():
    shipped = np.load(tagger_data.SHIPPED, allow_pickle=False)
    compiled = tagger_data._compile_installed()
    assert sorted(shipped.files) == sorted(compiled)
    for name, array in compiled.items():
        assert shipped[name].dtype == array.dtype, name
        assert np.array_equal(shipped[name], array), name


def test_compiled_arrays_load_back_to_the_same_weights(tmp_path):
    weights, tagdict, classes = _tiny_model()
    arrays = tagger_data.compile_arrays(weights, tagdict, classes, source="hand-made")
    path = tmp_path / "tiny.npz"
    tagger_data.write_arrays(arrays, path)
    model = resources._load_tagger(path)
    assert model.classes == classes and model.tags == classes[::-1]
    assert model.tagdict == tagdict
    assert sorted(model.index) == sorted(weights)
    for feature, expected in weights.items():
        row = model.rows([model.index[feature]])[0]
        assert {t: float(row[k]) for k, t in enumerate(model.tags) if row[k]} == expected
    assert not model.rows([0]).any()
    assert tagger_data.split_text(arrays["source"]) == ["hand-made"]


def test_compile_refuses_what_the_arrays_cannot_hold_exactly():
    weights, tagdict, classes = _tiny_model()
    for bad, match in (
        ({"bias": {"NN": 0.0001}}, "k/1000"),
        ({"bias": {"NN": 0.0}}, "k/1000"),
        ({"bias": {"ZZ": 1.0}}, "unknown tag"),
        ({"a\nb": {"NN": 1.0}}, "newline"),
    ):
        with pytest.raises(AsaError, match=match):
            tagger_data.compile_arrays(bad, tagdict, classes, source="x")
    with pytest.raises(AsaError, match="newline"):
        tagger_data.compile_arrays(weights, {"a\nb": "NN"}, classes, source="x")


def test_text_arrays_round_trip():
    for strings in ([], ["one"], ["a b", "ü’", ""], ["x"] * 3):
        if strings == [""]:
            continue
        assert tagger_data.split_text(tagger_data.join_text(strings)) == strings


def test_the_unpickler_refuses_any_class_but_set():
    class Evil:
        def __reduce__(self):
            import os

            return (os.system, ("echo pwned",))

    with pytest.raises(AsaError, match="refusing"):
        tagger_data.read_pickle(pickle.dumps(({}, {}, Evil()), protocol=2))
    fine = pickle.dumps(({"bias": {"NN": 1.0}}, {}, {"NN"}), protocol=2)
    assert tagger_data.read_pickle(fine) == ({"bias": {"NN": 1.0}}, {}, ("NN",))
    with pytest.raises(AsaError, match="expected"):
        tagger_data.read_pickle(pickle.dumps([1, 2], protocol=2))
    with pytest.raises(AsaError, match="not a valid"):
        tagger_data.read_pickle(b"garbage")


def test_main_writes_the_file_or_exits_2(tmp_path, capsys):
    assert tagger_data.main(["-h"]) == 2
    assert "usage" in capsys.readouterr().err
    if importlib.util.find_spec("textblob_aptagger") is None:
        pytest.skip("textblob-aptagger (a dev dependency) is not installed")
    out = tmp_path / "weights.npz"
    assert tagger_data.main([str(out)]) == 0
    assert capsys.readouterr().out.startswith(f"wrote {out}: ")
    assert resources._load_tagger(out).rows([1]).shape == (1, 45)
    assert tagger_data.main([str(tmp_path / "missing" / "w.npz")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("tagger_data: error:") and err.count("\n") == 1


def test_the_feature_index_finds_every_feature_and_nothing_else(tmp_path):
    weights, tagdict, classes = _tiny_model()
    path = tmp_path / "tiny.npz"
    tagger_data.write_arrays(
        tagger_data.compile_arrays(weights, tagdict, classes, source="x"), path
    )
    index = resources._load_tagger(path).index
    features = sorted(weights)
    assert len(index) == len(features) and list(index) == features
    for row, feature in enumerate(features, 1):
        assert index[feature] == row and index.get(feature) == row and feature in index
        assert index[feature] == row  # the second lookup comes from the remembered ones
    for absent in ("", "bia", "bias ", "i word dogs", "i word do", "\ud800", "i word dög"):
        assert index.get(absent, 0) == 0 and absent not in index
        with pytest.raises(KeyError):
            index[absent]
    assert 3 not in index


def test_hash_slots_hold_every_key_even_when_they_collide():
    rng = np.random.default_rng(11)
    for _ in range(200):
        count = int(rng.integers(1, 12))
        keys = sorted({bytes(rng.integers(97, 100, int(rng.integers(1, 4)))) for _ in range(count)})
        slots = tagger_data.hash_slots(keys)
        size = len(slots)
        assert size >= 2 * len(keys) and size & (size - 1) == 0
        assert sorted(slots[slots > 0].tolist()) == list(range(1, len(keys) + 1))
        starts = np.cumsum([0, *(len(k) + 1 for k in keys)]).astype(np.int32)
        index = resources.FeatureIndex(b"\n".join(keys), starts, slots)
        assert [index.get(k.decode()) for k in keys] == list(range(1, len(keys) + 1))
        assert index.get("abcd") is None and index.get("d") is None


def test_written_members_are_aligned_and_the_same_bytes_each_time(tmp_path):
    import struct
    import zipfile

    from asa.lexical._compile import ALIGNMENT, write_npz

    rng = np.random.default_rng(17)
    arrays = {
        "format": np.array([2], dtype=np.int32),
        "text": np.frombuffer(b"odd length", dtype=np.uint8),
        "numbers": rng.integers(-1000, 1000, size=777, dtype=np.int32),
        "empty": np.zeros(0, dtype=np.int32),
    }
    first, second = tmp_path / "a.npz", tmp_path / "b.npz"
    for path in (first, second):
        with path.open("wb") as stream:
            write_npz(stream, arrays, compressed=False)
    assert first.read_bytes() == second.read_bytes()
    data = first.read_bytes()
    with zipfile.ZipFile(first) as archive:
        for info in archive.infolist():
            name_size, extra_size = struct.unpack("<HH", data[info.header_offset + 26 :][:4])
            assert (info.header_offset + 30 + name_size + extra_size) % ALIGNMENT == 0
    with np.load(first, allow_pickle=False) as stored:
        assert sorted(stored.files) == sorted(arrays)
        for name, array in arrays.items():
            assert stored[name].dtype == array.dtype and np.array_equal(stored[name], array)
    mapped = resources._mapped_arrays(first)
    assert np.array_equal(mapped["numbers"], arrays["numbers"])
    assert not mapped["numbers"].flags.writeable  # the file's memory, not a copy of it


def test_shipped_arrays_are_used_in_place_not_copied():
    from asa.lexical import pronouncing

    for path in (tagger_data.SHIPPED, pronouncing.SHIPPED):
        for name, array in resources._mapped_arrays(path).items():
            assert array.size == 0 or not array.flags.writeable, (path.name, name)
