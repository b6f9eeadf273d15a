"""huge.atomic: temporaries made without tempfile, their names, modes and clean-up."""

from __future__ import annotations

import stat
import subprocess
import sys

import pytest

import huge.atomic
from huge.atomic import atomic_output, is_temporary_name, write_bytes


def test_the_temporary_is_private_while_it_is_written(tmp_path):
    with atomic_output(tmp_path / "out.bml") as stream:
        stream.write(b"x")
        (temporary,) = tmp_path.iterdir()
        assert is_temporary_name(temporary.name)
        assert stat.S_IMODE(temporary.stat().st_mode) == 0o600
    assert (tmp_path / "out.bml").read_bytes() == b"x"
    assert [p.name for p in tmp_path.iterdir()] == ["out.bml"]


def test_a_name_already_taken_is_skipped(tmp_path, monkeypatch):
    draws = iter([b"\x00" * 6, b"\x00" * 6, b"\x01" * 6])
    monkeypatch.setattr(huge.atomic.os, "urandom", lambda n: next(draws))
    taken = tmp_path / f".huge-out.bml.{'00' * 6}.part"
    taken.write_bytes(b"someone else's")
    write_bytes(tmp_path / "out.bml", b"mine")
    assert taken.read_bytes() == b"someone else's"
    assert (tmp_path / "out.bml").read_bytes() == b"mine"


def test_no_free_name_is_an_error_that_leaves_nothing(tmp_path, monkeypatch):
    monkeypatch.setattr(huge.atomic.os, "urandom", lambda n: b"\x00" * n)
    taken = tmp_path / f".huge-out.bml.{'00' * 6}.part"
    taken.write_bytes(b"")
    with pytest.raises(FileExistsError, match="no free temporary name"):
        write_bytes(tmp_path / "out.bml", b"mine")
    assert sorted(p.name for p in tmp_path.iterdir()) == [taken.name]


def test_a_failing_block_removes_its_temporary_and_keeps_the_target(tmp_path):
    target = tmp_path / "out.bml"
    target.write_bytes(b"old")
    with pytest.raises(RuntimeError), atomic_output(target) as stream:
        stream.write(b"new")
        raise RuntimeError("writer failed")
    assert target.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["out.bml"]


def test_a_missing_folder_is_an_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        write_bytes(tmp_path / "missing" / "out.bml", b"x")


def test_writing_imports_no_tempfile(tmp_path):
    # tempfile brings random and hashlib: milliseconds of every command that writes a file.
    code = (
        "import os, sys, huge.atomic\n"
        "huge.atomic.write_bytes(os.path.join(sys.argv[1], 'x.bin'), b'x')\n"
        "print('tempfile' in sys.modules)"
    )
    result = subprocess.run(
        [sys.executable, "-c", code, str(tmp_path)], capture_output=True, text=True, check=True
    )
    assert result.stdout.strip() == "False"
    assert (tmp_path / "x.bin").read_bytes() == b"x"
