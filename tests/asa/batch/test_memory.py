"""10,000 inputs are streamed: memory does not hold their texts, jobs or results at once.

The batch runs in a child process of its own: tracemalloc counts every thread of the process,
and threads another test left running (dask.distributed's event loop after a LocalCluster
closes) would otherwise add their allocations to this batch's peak.
"""

import subprocess
import sys
import tracemalloc
from pathlib import Path

import pytest

from asa.batch import registry, run_batch
from asa.batch.work import DONE, Result

TEXT = ("The council approved the new bridge on Tuesday. " * 40).encode("utf-8")  # ~2 kB
N_FOLDERS, PER_FOLDER = 100, 100


def _read_and_forget(job):
    # Stands in for the pipeline: reads the whole input, as the real job does.
    size = len(Path(job.source).read_bytes())
    return Result(relative=job.relative, status=DONE, reason=str(size))


def measure(tmp_path: Path) -> tuple[int, int, int]:
    """(done, failed, peak traced bytes) of a batch of N_FOLDERS x PER_FOLDER inputs."""
    source = tmp_path / "in"
    for folder in range(N_FOLDERS):
        (source / f"d{folder:02d}").mkdir(parents=True)
        for index in range(PER_FOLDER):
            (source / f"d{folder:02d}" / f"t{index:02d}.txt").write_bytes(TEXT)
    # Loaded once whatever the number of inputs (the model, the format modules, the progress
    # bar's tqdm and numpy.random for the files' seeds): not memory of the inputs. (asa's
    # settings no longer import the speech backends, which imported some of these before.)
    registry.check_model(None)
    registry.script_extensions()
    import numpy.random  # noqa: F401
    import tqdm  # noqa: F401

    tracemalloc.start()
    try:
        summary = run_batch(
            [str(source)],
            tmp_path / "out",
            formats=("json",),
            workers=1,
            progress=False,
            function=_read_and_forget,
        )
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    return summary.done, summary.failed, peak


@pytest.mark.slow
def test_ten_thousand_inputs_run_in_bounded_memory(tmp_path):
    child = subprocess.run(
        [sys.executable, __file__, str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert child.returncode == 0, child.stderr
    done, failed, peak = (int(field) for field in child.stdout.split())
    assert (done, failed) == (N_FOLDERS * PER_FOLDER, 0)
    # What grows with the inputs is one output path per input (to detect collisions), a
    # few hundred bytes each; holding the texts alone would take 20 MB.
    total_bytes = N_FOLDERS * PER_FOLDER * len(TEXT)
    assert peak < total_bytes / 4, f"peak {peak / 1e6:.1f} MB"


if __name__ == "__main__":
    print(*measure(Path(sys.argv[1])))
