"""The espeak data overlay is made once per user and data folder and reused safely."""

import os
import tempfile

import pytest

from asa.speech import espeak
from huge.atomic import is_temporary_name


@pytest.fixture
def data(tmp_path):
    """A data folder of espeak's shape: files, voices/ and voices/!v/ with a variant."""
    root = tmp_path / "espeak-ng-data"
    (root / "voices" / "!v").mkdir(parents=True)
    (root / "phontab").write_bytes(b"\x00\x01")
    (root / "en_dict").write_bytes(b"dict")
    (root / "voices" / "en").mkdir()
    (root / "voices" / "!v" / "f1").write_text("name f1\nformant 1 100 100 100\n")
    return root


@pytest.fixture
def temporary(tmp_path, monkeypatch):
    """A temporary folder of this test's own (where the shared overlays are kept)."""
    folder = tmp_path / "tmp"
    folder.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(folder))
    return folder


def test_the_overlay_is_made_once_and_reused(data, temporary):
    first, steady = espeak._overlay_data(str(data))
    second, _ = espeak._overlay_data(str(data))
    assert steady and first == second
    assert first.startswith(str(temporary))
    # One kept folder, nothing half-built beside it.
    assert len(os.listdir(temporary)) == 1
    assert os.path.realpath(os.path.join(first, "phontab")) == str(data / "phontab")
    assert os.path.realpath(os.path.join(first, "voices", "en")) == str(data / "voices" / "en")
    variant = os.path.join(first, "voices", "!v")
    assert os.path.realpath(os.path.join(variant, "f1")) == str(data / "voices" / "!v" / "f1")
    with open(os.path.join(variant, espeak._STEADY), encoding="utf-8") as steady_file:
        assert "flutter 0" in steady_file.read()
    assert not [name for name in os.listdir(variant) if is_temporary_name(name)]


def test_new_names_in_the_data_give_a_new_overlay(data, temporary):
    first, _ = espeak._overlay_data(str(data))
    (data / "voices" / "!v" / "m2").write_text("name m2\n")
    second, _ = espeak._overlay_data(str(data))
    assert first != second
    assert os.path.lexists(os.path.join(second, "voices", "!v", "m2"))


def test_a_folder_others_may_write_is_not_used(data, temporary):
    shared = espeak._shared_overlay(str(data))
    folder = os.path.dirname(shared)
    os.chmod(folder, 0o777)
    try:
        assert espeak._shared_overlay(str(data)) is None
        # The speech still gets an overlay: a private one of its own.
        private, steady = espeak._overlay_data(str(data))
        assert steady and os.path.dirname(private) != folder
    finally:
        os.chmod(folder, 0o700)


def test_a_name_taken_by_a_file_is_not_used(data, temporary):
    key = espeak._overlay_key(str(data))
    taken = temporary / f"asa-espeak-{os.getuid()}-{key}"
    taken.write_text("not an overlay")
    assert espeak._shared_overlay(str(data)) is None
    assert taken.read_text() == "not an overlay"  # left as it was


def test_an_unfinished_overlay_is_not_used(data, temporary):
    key = espeak._overlay_key(str(data))
    unfinished = temporary / f"asa-espeak-{os.getuid()}-{key}"
    (unfinished / "espeak-ng-data").mkdir(parents=True)
    os.chmod(unfinished, 0o700)
    assert espeak._shared_overlay(str(data)) is None


def test_an_overlay_of_another_data_folder_with_the_same_name_is_not_used(data, temporary):
    # The name is a CRC-32 of what the overlay depends on: the overlay keeps all of it, and
    # one made for something else whose name happens to be the same is not used.
    shared = espeak._shared_overlay(str(data))
    marker = os.path.join(os.path.dirname(shared), espeak._OVERLAY_DONE)
    with open(marker, "rb") as stream:
        assert stream.read() == espeak._overlay_description(str(data))
    with open(marker, "wb") as stream:
        stream.write(b"another data folder")
    assert espeak._shared_overlay(str(data)) is None
    private, steady = espeak._overlay_data(str(data))  # a private one instead
    assert steady and os.path.dirname(private) != os.path.dirname(shared)
