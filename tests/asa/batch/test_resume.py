"""A batch killed with SIGKILL leaves only complete files, and a re-run finishes the job."""

import os
import signal
import subprocess
import sys
import time

import pytest

from asa.formats import read_script
from huge.atomic import is_temporary_name


def _command(source, out, fast, *, workers=2):
    return [
        sys.executable,
        "-m",
        "asa",
        "batch",
        str(source),
        "-o",
        str(out),
        "-j",
        str(workers),
        *fast,
        "--format",
        "huge,json,bml",
    ]


def _finals(out):
    return [p for p in out.rglob("*") if p.is_file() and not is_temporary_name(p.name)]


def _wait_for_finals(process, out, count: int, what: str) -> None:
    """Wait (2 min at most) until the running batch has written ``count`` complete files."""
    deadline = time.monotonic() + 120
    while len(_finals(out) if out.exists() else []) < count:
        assert process.poll() is None, f"the batch ended before it could be {what}"
        assert time.monotonic() < deadline
        time.sleep(0.005)


@pytest.mark.slow
def test_kill_9_then_resume_equals_an_uninterrupted_run(fast, tmp_path, write_texts, tree_bytes):
    source = tmp_path / "in"
    names = write_texts(source, 30, seed=21, sentences=4)
    # The reference runs in one process: the interrupted two-worker batch must equal it.
    reference = tmp_path / "reference"
    done = subprocess.run(
        _command(source, reference, fast, workers=1), capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, done.stderr
    expected = tree_bytes(reference)
    assert len(expected) == 3 * len(names)

    out = tmp_path / "out"
    process = subprocess.Popen(
        _command(source, out, fast),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    try:
        _wait_for_finals(process, out, 6, "killed")
        # The whole process group: the workers die mid-write as the main process does.
        os.killpg(process.pid, signal.SIGKILL)
        process.wait(timeout=30)
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
    assert process.returncode == -signal.SIGKILL
    finals = _finals(out)
    assert 6 <= len(finals) < len(expected)
    for path in finals:
        # Complete files only: each parses and equals the uninterrupted run's bytes.
        relative = path.relative_to(out).as_posix()
        assert path.read_bytes() == expected[relative], relative
        if path.name.endswith((".huge.xml", ".json")):
            read_script(path)

    resumed = subprocess.run(
        _command(source, out, fast), capture_output=True, text=True, timeout=300
    )
    assert resumed.returncode == 0, resumed.stderr
    assert " skipped, 0 failed" in resumed.stderr
    assert tree_bytes(out) == expected
    assert not any(is_temporary_name(p.name) for p in out.rglob("*"))


@pytest.mark.slow
def test_ctrl_c_reports_what_was_done_and_a_rerun_resumes(fast, tmp_path, write_texts, tree_bytes):
    source = tmp_path / "in"
    names = write_texts(source, 60, seed=22, sentences=4)
    out = tmp_path / "out"
    process = subprocess.Popen(
        _command(source, out, fast),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    try:
        _wait_for_finals(process, out, 3, "interrupted")
        # As a terminal's Ctrl-C does: SIGINT to the whole process group.
        os.killpg(process.pid, signal.SIGINT)
        _, err = process.communicate(timeout=60)
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
    assert process.returncode == 130
    assert "interrupted: run the same command again to resume" in err
    assert "Traceback" not in err
    assert not any(is_temporary_name(p.name) for p in out.rglob("*"))
    partial = len(_finals(out))
    assert partial < 3 * len(names)

    resumed = subprocess.run(_command(source, out, fast), capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stderr
    reference = tmp_path / "reference"
    subprocess.run(_command(source, reference, fast, workers=1), check=True, capture_output=True)
    assert tree_bytes(out) == tree_bytes(reference)
