"""The offline resources load from the installed wheels, safely and once."""

from asa.lexical import resources


def test_tagger_model_has_the_penn_tags_and_weights():
    model = resources.tagger_model()
    assert len(model.classes) == 45
    assert {"NN", "VB", "JJ", "``", "''", "-LRB-"} <= set(model.classes)
    assert model.tagdict["the"] == "DT"
    assert "bias" in model.index
    assert len(model.row_starts) == len(model.index) + 2
    assert model.rows([0, len(model.index)]).shape == (2, 45)


def test_resources_are_loaded_once_per_process():
    assert resources.tagger_model() is resources.tagger_model()
    assert resources.pronunciations() is resources.pronunciations()
    assert resources.sentence_splitter() is resources.sentence_splitter()


def test_cmudict_first_pronunciation_with_stress_digits():
    entries = resources.pronunciations()
    assert entries["hello"] == "HH AH0 L OW1"
    assert "hello(2)" not in entries
    assert len(entries) > 100_000


def test_punkt_knows_the_added_abbreviations():
    splitter = resources.sentence_splitter()
    text = "Bring fruit, e.g. apples and pears. Then go."
    assert splitter.tokenize(text) == ["Bring fruit, e.g. apples and pears.", "Then go."]


def test_compiled_tables_load_alike_mapped_or_compressed(tmp_path):
    import numpy as np

    arrays = {
        "format": np.array([3], dtype=np.int32),
        "odd": np.frombuffer(b"abc", dtype=np.uint8),  # puts the next member off alignment
        "ints": np.arange(1000, dtype=np.int32),
        "empty": np.zeros(0, dtype=np.uint8),
        "grid": np.arange(12.0).reshape(3, 4),
    }
    stored, packed = tmp_path / "stored.npz", tmp_path / "packed.npz"
    np.savez(stored, **arrays)
    np.savez_compressed(packed, **arrays)
    for path in (stored, packed):
        loaded = resources.load_arrays(path, tuple(arrays), what="test tables", version=3)
        for name, array in arrays.items():
            assert loaded[name].dtype == array.dtype and np.array_equal(loaded[name], array)
            assert loaded[name].flags.aligned, name


def test_a_truncated_table_says_reinstall(tmp_path):
    import numpy as np
    import pytest

    path = tmp_path / "cut.npz"
    np.savez(path, format=np.array([1], dtype=np.int32), ints=np.arange(5000, dtype=np.int32))
    data = path.read_bytes()
    for cut in (len(data) // 2, 10, 0):
        path.write_bytes(data[:cut])
        with pytest.raises(resources.ResourceError, match="reinstall asa"):
            resources.load_arrays(path, ("format", "ints"), what="test tables", version=1)


_LEAN_PROBE = """
import json, sys
{first}
from asa.lexical import resources
text = "Dr. Lee met Mr. Smith at 10 a.m. on Jan. 5. They spoke. \\"Why?\\" he asked."
spans = list(resources.sentence_splitter().span_tokenize(text))
loaded = sorted(m for m in sys.modules if m.startswith("punkt"))
import punkt
whole = [punkt.sent_tokenize("Hi there. How are you?"), callable(punkt.train)]
whole.append(punkt.model.load_model is punkt.load_model)
print(json.dumps([spans, loaded, whole]))
"""


def _lean_probe(first: str):
    import json
    import subprocess
    import sys

    result = subprocess.run(
        [sys.executable, "-c", _LEAN_PROBE.format(first=first)],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    )
    return json.loads(result.stdout)


def test_the_splitter_imports_only_punkts_tokenizer_and_punkt_stays_whole():
    # punkt's __init__ imports its trainer and model readers (8 ms of a speak before the
    # speech starts): the splitter's classes come from their modules, and the package's
    # __init__ runs when other code first uses it.
    spans, loaded, whole = _lean_probe("")
    assert "punkt.inference.tokenizer" in loaded and "punkt.model.parameters" in loaded
    assert not [m for m in loaded if m.startswith(("punkt.training", "punkt.model.reader"))]
    assert whole == [["Hi there.", "How are you?"], True, True]
    # The same splitter as with the whole package imported first.
    imported_first, loaded_first, _ = _lean_probe("import punkt")
    assert spans == imported_first and len(spans) == 4
    assert "punkt.training" in loaded_first
