"""The command-line runner shared by `huge` and `asa`."""

import importlib
import os
import subprocess
import sys
import textwrap
import warnings

import pytest

from huge.cli import run_commands
from huge.errors import ParameterError


@pytest.fixture
def package(tmp_path, monkeypatch):
    root = tmp_path / "fakecommands"
    root.mkdir()
    (root / "__init__.py").write_text("")
    (root / "shout.py").write_text(
        textwrap.dedent(
            """
            import warnings
            from huge.errors import ParameterError

            HELP = "warn, then maybe fail"

            def add_arguments(parser):
                parser.add_argument("--fail", action="store_true")

            def run(args):
                warnings.warn("the voice is missing, using another", UserWarning)
                if args.fail:
                    raise ParameterError("bad value 3; give 1 or 2")
                return 0
            """
        )
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    return importlib.import_module("fakecommands")


def _run(package, argv):
    return run_commands(
        prog="fake", description="", package=package, argv=argv, user_errors=(ParameterError,)
    )


def test_a_warning_is_one_line_on_stderr_even_where_warnings_are_errors(package, capsys):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert _run(package, ["shout"]) == 0
    assert capsys.readouterr().err == "fake: warning: the voice is missing, using another\n"


def test_a_user_error_is_one_line_and_status_2(package, capsys):
    assert _run(package, ["shout", "--fail"]) == 2
    assert capsys.readouterr().err.splitlines()[-1] == "fake: error: bad value 3; give 1 or 2"


def test_a_closed_pipe_ends_quietly():
    text = "Hello there, my friend. " * 3000
    process = subprocess.Popen(
        [sys.executable, "-m", "asa", "analyze", "-"],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    process.stdin.write(text.encode())
    process.stdin.close()
    process.stdout.read(100)
    process.stdout.close()
    stderr = process.stderr.read().decode()
    process.stderr.close()
    process.wait(timeout=120)
    assert stderr == ""
    assert process.returncode == 1


def test_a_usage_error_is_one_line_and_status_2(package, capsys):
    with pytest.raises(SystemExit) as stopped:
        _run(package, ["shout", "--loud"])
    assert stopped.value.code == 2
    err = capsys.readouterr().err
    assert err == "fake: error: unrecognized arguments: --loud (see fake --help)\n"


def test_only_the_chosen_command_gets_its_arguments(package, capsys):
    # A command whose add_arguments fails (as one whose options need a missing library
    # would): the other commands and the program's --help do not call it.
    root = package.__path__[0]
    with open(f"{root}/broken.py", "w") as module:
        module.write(
            textwrap.dedent(
                """
                HELP = "a command whose options cannot be built"

                def add_arguments(parser):
                    raise RuntimeError("add_arguments of broken was called")

                def run(args):
                    return 0
                """
            )
        )
    importlib.invalidate_caches()
    assert _run(package, ["shout"]) == 0
    with pytest.raises(SystemExit) as stopped:
        _run(package, ["--help"])
    assert stopped.value.code == 0
    out = capsys.readouterr().out
    assert "a command whose options cannot be built" in out and "warn, then maybe fail" in out
    with pytest.raises(RuntimeError, match="broken was called"):
        _run(package, ["broken"])


def test_a_command_named_first_is_the_one_module_imported(package, capsys):
    # `asa speak ...` needs neither the other commands' modules nor their parsers; the
    # program's --help and a name that is no command still see all of them.
    root = package.__path__[0]
    with open(f"{root}/quiet_down.py", "w") as module:
        module.write('HELP = "say nothing"\ndef add_arguments(parser):\n    pass\n')
        module.write("def run(args):\n    return 0\n")
    importlib.invalidate_caches()
    other = "fakecommands.quiet_down"
    assert _run(package, ["shout"]) == 0
    assert other not in sys.modules
    with pytest.raises(SystemExit) as stopped:
        _run(package, ["shoot"])
    assert stopped.value.code == 2 and other in sys.modules
    assert "invalid choice: 'shoot'" in capsys.readouterr().err
    del sys.modules[other]
    assert _run(package, ["quiet-down"]) == 0
    assert "fakecommands.shout" in sys.modules  # imported by the first call
    with pytest.raises(SystemExit):
        _run(package, ["--help"])
    out = capsys.readouterr().out
    assert "say nothing" in out and "warn, then maybe fail" in out


_BLAS_PROBE = """
import atexit, os, sys
from huge.cli import main
atexit.register(lambda: print("BLAS threads:", os.environ.get("OPENBLAS_NUM_THREADS")))
sys.argv = ["huge", "where"]
main()
"""


@pytest.mark.parametrize(
    ("environment", "expected"),
    [({}, "1"), ({"OPENBLAS_NUM_THREADS": "3"}, "3"), ({"OMP_NUM_THREADS": "2"}, None)],
)
def test_the_program_runs_blas_in_one_thread_unless_told(environment, expected):
    # OpenBLAS's pool spins a core for ~0.1 s after numpy loads: the core espeak's helper
    # speaks on. A thread count the user chose is kept.
    from huge.cli import BLAS_THREAD_VARIABLES

    env = {k: v for k, v in os.environ.items() if k not in BLAS_THREAD_VARIABLES}
    result = subprocess.run(
        [sys.executable, "-c", _BLAS_PROBE],
        env={**env, **environment},
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines()[-1] == f"BLAS threads: {expected}"


def test_a_call_with_arguments_leaves_the_environment_alone(package, monkeypatch):
    # Only the program (argv None) sets the thread count: a caller's process is its own.
    from huge.cli import BLAS_THREAD_VARIABLES

    for name in BLAS_THREAD_VARIABLES:
        monkeypatch.delenv(name, raising=False)
    run_commands(
        prog="t", description="d", package=package, argv=["shout"], user_errors=(ParameterError,)
    )
    assert "OPENBLAS_NUM_THREADS" not in os.environ


_EXIT_PROBE = """
import atexit, concurrent.futures, sys, threading, time
from huge.cli import main
atexit.register(print, "exit handler ran", flush=True)
later = threading.Thread(target=lambda: (time.sleep(0.2), print("thread ended", flush=True)))
later.start()
pool = concurrent.futures.ThreadPoolExecutor(2)  # left running: its workers wait for work
pool.submit(print, "pool job ran", flush=True).result()
sys.stdout.write("x" * 100_000)  # buffered: the program's end must flush it
sys.argv = ["huge", *sys.argv[1:]]
main()
print("main returned")  # never: the program ends in main
"""


@pytest.mark.parametrize(("args", "status"), [(["where"], 0), (["info", "no-such.json"], 2)])
def test_the_program_ends_in_main_as_the_interpreter_would(args, status):
    result = subprocess.run(
        [sys.executable, "-c", _EXIT_PROBE, *args],
        capture_output=True,
        text=True,
        timeout=60,  # a pool left running must not keep the program from ending
        check=False,
    )
    assert result.returncode == status, result.stderr
    assert result.stdout.startswith("pool job ran\n" + "x" * 100_000)
    assert "main returned" not in result.stdout
    # Threads are waited for, then the exit handlers run, as at the interpreter's exit.
    assert result.stdout.index("thread ended") < result.stdout.index("exit handler ran")
    assert (status == 2) == result.stderr.startswith("huge: error:")
