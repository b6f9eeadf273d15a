"""The ``huge`` command line: a thin layer over importable functions.

Each subcommand is a module of :mod:`huge.commands` with ``HELP`` (one line),
``add_arguments(parser)`` and ``run(args) -> int``; they are discovered, not listed.
:func:`run_commands` is shared with the ``asa`` command line.

Start-up is paid on every call, so a command module imports nothing heavy at its top
(its ``add_arguments`` and ``run`` import what they use), and only the chosen command's
``add_arguments`` is called: ``asa --help`` reads the ``HELP`` lines and nothing else. A
call that names its command first (``asa speak ...``) imports that command's module alone.
"""

from __future__ import annotations

import argparse
import functools
import gc
import importlib
import os
import sys
import warnings
from collections.abc import Sequence
from types import ModuleType

from huge.errors import HugeError

__all__ = ["main", "run_commands"]


def _command_names(package: ModuleType) -> list[str]:
    # The package's modules and subpackages, found by listing its folder: pkgutil would cost
    # more start-up than the listing (it imports typing and the zip-import machinery).
    names = set()
    for folder in package.__path__:
        for entry in os.scandir(folder):
            name, _, suffix = entry.name.partition(".")
            if name.startswith("_") or not name.isidentifier():
                continue
            if suffix == "py" or (
                not suffix and os.path.isfile(os.path.join(entry.path, "__init__.py"))
            ):
                names.add(name)
    return sorted(names)


def _discover(package: ModuleType, argv: Sequence[str]) -> dict[str, ModuleType]:
    """The commands' modules by command name: that of the command ``argv`` names first, if
    it names one, else all of them (for the program's ``--help`` and its usage errors).

    One command's module and parser, rather than a dozen, are what a command needs: the
    others cost an `asa speak` 5-7 ms before its speech can start (their imports, and an
    argparse parser each, whose messages are looked up in gettext's catalogues).
    """
    names = {name.replace("_", "-"): name for name in _command_names(package)}
    if argv and argv[0] in names:
        names = {argv[0]: names[argv[0]]}
    return {
        command: importlib.import_module(f"{package.__name__}.{name}")
        for command, name in names.items()
    }


def _one_line(message: object) -> str:
    from huge.safeio import one_line  # safeio imports numpy: only when there is a message

    return one_line(message)


class _Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line, like every other error."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {_one_line(message)} (see {self.prog} --help)\n")


class _CommandParser(_Parser):
    """The parser of one subcommand, given its arguments only when it is used.

    ``add_arguments`` may import what its options list (the settings, the formats): that
    is done for the command that runs (or whose ``--help`` is asked), not for every one.
    """

    def __init__(self, *args, module: ModuleType, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._module: ModuleType | None = module

    def _complete(self) -> None:
        module, self._module = self._module, None
        if module is not None:
            module.add_arguments(self)
            self.set_defaults(_run=module.run)

    def parse_known_args(self, args=None, namespace=None):
        self._complete()
        return super().parse_known_args(args, namespace)

    def format_usage(self) -> str:
        self._complete()
        return super().format_usage()

    def format_help(self) -> str:
        self._complete()
        return super().format_help()


#: The variables a user sets to choose how many threads numpy's BLAS (OpenBLAS) runs.
BLAS_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "OMP_NUM_THREADS")


def _single_threaded_blas() -> None:
    # Before any command imports numpy. The matrices here are small, and OpenBLAS starts
    # one thread per core when numpy loads, which then spin ~0.1 s of a core each: on a
    # 2-core machine, the core on which espeak's helping copy speaks (`asa speak`). Workers
    # (asa batch, asa serve) inherit the setting, and would otherwise run a pool each.
    if not any(os.environ.get(name) for name in BLAS_THREAD_VARIABLES):
        os.environ["OPENBLAS_NUM_THREADS"] = "1"


def _show_warning(prog: str, message, category, filename, lineno, file=None, line=None) -> None:
    # A warning reaches the user as one line, like an error, not as a source location.
    print(f"{prog}: warning: {_one_line(message)}", file=sys.stderr)


def run_commands(
    *,
    prog: str,
    description: str,
    package: ModuleType,
    argv: Sequence[str] | None,
    user_errors: tuple[type[BaseException], ...],
) -> int:
    """Parse ``argv``, run the chosen subcommand and turn user errors into exit status 2.

    Parameters
    ----------
    prog : str
        Program name shown in usage and error lines.
    description : str
        One paragraph for ``--help``.
    package : module
        The package whose modules are the subcommands.
    argv : sequence of str or None
        Arguments without the program name; None reads ``sys.argv``, as the program does:
        then the process ends here once the command has run, with its exit status, as the
        interpreter's exit would end it but without tearing down every module and object
        (:func:`_end_process`: 7 ms of an `asa speak`). The program also runs numpy's BLAS
        in one thread (``OPENBLAS_NUM_THREADS=1``) unless the environment names a thread
        count (:data:`BLAS_THREAD_VARIABLES`).
    user_errors : tuple of exception types
        Errors caused by bad input: printed as one line on stderr, exit status 2.

    Returns
    -------
    int
        The exit status (with ``argv`` None, only if the standard streams could not be
        flushed: the interpreter's exit then reports it as usual).
    """
    if argv is None:
        _single_threaded_blas()
        # The commands' modules and their options are imported next, and nearly nothing
        # of that is garbage: no collector passes over it (2-3 ms). On again for the command.
        collecting = gc.isenabled()
        gc.disable()
    parser = _Parser(prog=prog, description=description)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_CommandParser)
    sub.required = True
    arguments = sys.argv[1:] if argv is None else argv
    for name, module in _discover(package, arguments).items():
        sub.add_parser(name, help=module.HELP, description=module.HELP, module=module)
    args = parser.parse_args(argv)
    if argv is None and collecting:
        gc.enable()
    try:
        status = _run(args, prog=prog, user_errors=user_errors)
    finally:
        if argv is None:
            # Should the exit below not happen, the interpreter's exit skips the
            # collector's passes over what is left (everything written is closed by now).
            gc.freeze()
    if argv is None:
        _end_process(status)
    return status


def _run(args, *, prog: str, user_errors: tuple[type[BaseException], ...]) -> int:
    try:
        with warnings.catch_warnings():
            warnings.showwarning = functools.partial(_show_warning, prog)
            # Warnings addressed to the user (UserWarning and its kind) are shown, never raised.
            warnings.simplefilter("default", UserWarning)
            return int(args._run(args) or 0)
    except BrokenPipeError:
        # The reader of our output went away (`asa ... | head`): not an error of ours.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1
    except user_errors as error:
        # Messages quote file names and third-party text: escaped, they stay one line.
        print(f"{prog}: error: {_one_line(error)}", file=sys.stderr)
        return 2
    except OSError as error:
        # A file the user named could not be read or written.
        where = f": {error.filename!r}" if error.filename else ""
        print(f"{prog}: error: {_one_line(error.strerror or error)}{where}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130


def _end_process(status: int) -> None:
    """End the program with ``status``: the interpreter's exit, less its teardown.

    What that exit does for a program is done here, in its order, by the functions the
    interpreter's exit calls: the threads' shutdown (``threading._shutdown``: the handlers
    registered for it, such as a thread pool's, then a wait for the non-daemon threads), the
    exit handlers (:mod:`atexit`: a private espeak data folder's removal, multiprocessing's
    clean-up...) and the flushing of the standard streams; then the process ends
    (:func:`os._exit`). Skipped is the destruction of every module and object one by one,
    which frees nothing the system would not free at once. Returns, without ending anything,
    when a stream cannot be flushed (a closed pipe), so that the interpreter's own exit
    reports it (both functions above do nothing when called again).
    """
    import atexit
    import threading

    threading._shutdown()
    atexit._run_exitfuncs()  # and forgets them: a return here does not run them twice
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except (OSError, ValueError):
        return
    os._exit(status)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``huge`` program."""
    from huge import commands

    return run_commands(
        prog="huge",
        description="HUGE: train and inspect statistical models of head gestures.",
        package=commands,
        argv=argv,
        user_errors=(HugeError,),
    )
