"""What `asa speak` and `asa --help` import: only the libraries they use (issue 17: start-up).

Each import costs every call; scipy.special alone cost 0.2-0.5 s per speak, numpy 50-100 ms
of every `asa --help` before the commands stopped importing their implementations. The test
runs the CLI in a fresh interpreter and compares the modules it loaded with the list of what
the path needs. A new import on that path must be added here on purpose.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

#: Third-party (and our own) top-level packages a speak to BML, JSON and WAV may import
#: (no lxml: the BML writer fills templates, huge.xmltext; espeakng-loader's library and data
#: are found without importing it, on Linux).
SPEAK_PACKAGES = {"asa", "huge", "numpy", "punkt"}
#: Heavy standard-library packages the speak path must not load.
HEAVY_STDLIB = {"unittest", "pydoc", "asyncio", "multiprocessing", "sqlite3", "email", "http"}
#: Libraries that only other commands (train, evaluate, batch, plot, serve, tests) use.
NOT_FOR_SPEAK = {"scipy", "dask", "distributed", "matplotlib", "starlette", "uvicorn", "selenium"}
#: Interpreter and build plumbing that is not an import of ours.
PLUMBING = {"__main__", "_distutils_hack", "sitecustomize", "cython_runtime"}

_PROBE = """
import json, sys
from {program}.cli import main
try:
    main(sys.argv[1:])
except SystemExit as exit:
    assert not exit.code, exit.code
print(json.dumps(sorted(sys.modules)))
"""


# The modules loaded when espeak's helping copy is forked, that is when the speech starts.
_AT_FORK_PROBE = """
import os, sys
at_fork = []
fork = os.fork
def recording_fork():
    at_fork.append(sorted(sys.modules))
    return fork()
os.fork = recording_fork
from asa.cli import main
try:
    main(sys.argv[1:])
except SystemExit as exit:
    assert not exit.code, exit.code
import json  # here: it is one of the modules the speech must not wait for
print(json.dumps(at_fork[0] if at_fork else None))
"""


def _modules(tmp_path, *args: str, program: str = "asa", probe: str = _PROBE) -> set[str]:
    result = subprocess.run(
        [sys.executable, "-c", probe.format(program=program), *args],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert result.returncode == 0, result.stderr
    return set(json.loads(result.stdout.splitlines()[-1]))


def _top_level_modules(tmp_path, *args: str) -> set[str]:
    return {name.split(".")[0] for name in _modules(tmp_path, *args)}


def _third_party(modules: set[str]) -> set[str]:
    return {
        m
        for m in modules
        if m not in sys.stdlib_module_names and m not in PLUMBING and not m.startswith("_cython")
    }


@pytest.mark.slow
def test_speak_imports_only_what_it_uses(tmp_path):
    modules = _top_level_modules(
        tmp_path, "speak", "Hello, talking heads.", "-o", "x.bml", "-o", "x.json", "--wav", "x.wav"
    )
    assert (tmp_path / "x.bml").is_file() and (tmp_path / "x.wav").is_file()
    assert _third_party(modules) == SPEAK_PACKAGES
    assert not modules & HEAVY_STDLIB
    assert not modules & NOT_FOR_SPEAK
    # The command named first is the one whose module is imported (huge.cli._discover).
    commands = {m for m in _modules(tmp_path, "speak", "Hi.", "-o", "y.json") if ".commands." in m}
    assert commands == {"asa.commands.speak", "asa.commands._options", "asa.commands._outputs"}


@pytest.mark.slow
def test_speak_starts_speaking_before_numpy_and_the_later_stages_load(tmp_path):
    # A long text is spoken by two processes from the moment the copy is forked: every
    # import before that delays the whole speech, every one after it overlaps with it.
    text = " ".join(f"Sentence number {k} is here, and it is spoken." for k in range(30))
    modules = _modules(
        tmp_path, "speak", text, "-o", "x.bml", "--wav", "x.wav", probe=_AT_FORK_PROBE
    )
    assert modules, "the speech was not shared with a forked copy"
    assert (tmp_path / "x.bml").is_file() and (tmp_path / "x.wav").is_file()
    top = {name.split(".")[0] for name in modules}
    assert _third_party(top) == {"asa", "huge", "punkt"}
    later = {"asa.motion", "asa.script", "asa.inducement", "asa.lipsync", "huge.model"}
    later |= {"huge.sync", "huge.face", "huge.animate", "asa.formats.bml", "asa.speech.wav"}
    later |= {"json"}  # the gesture model's reader
    assert not modules & later
    assert {"asa.lexical.analyze", "asa.speech.espeak", "asa.pipeline"} <= modules
    # Nor the other commands' modules, nor punkt's trainer and model readers (its
    # tokenizer's modules come without the package's __init__: asa.lexical.resources).
    assert not {m for m in modules if m.startswith("asa.commands.")} - {
        "asa.commands.speak",
        "asa.commands._options",
        "asa.commands._outputs",
    }
    assert not {m for m in modules if m.startswith(("punkt.training", "punkt.model.reader"))}


@pytest.mark.slow
def test_estimate_speak_imports_no_more(tmp_path):
    modules = _top_level_modules(
        tmp_path, "speak", "Running quickly, she waved.", "--backend", "estimate", "-o", "x.csv"
    )
    assert _third_party(modules) <= SPEAK_PACKAGES
    assert not modules & NOT_FOR_SPEAK


@pytest.mark.slow
def test_speak_to_json_imports_only_the_json_writer(tmp_path):
    modules = _modules(tmp_path, "speak", "Hello world.", "-o", "x.json")
    assert (tmp_path / "x.json").is_file()
    writers = {m for m in modules if m.startswith("asa.formats.") and m != "asa.formats._common"}
    assert writers == {"asa.formats.jsonscript"}
    assert "lxml" not in {name.split(".")[0] for name in modules}


def test_help_imports_neither_numpy_nor_lxml_nor_any_command_implementation(tmp_path):
    modules = _modules(tmp_path, "--help")
    top = {name.split(".")[0] for name in modules}
    assert "numpy" not in top and "lxml" not in top
    assert not _third_party(top) - {"asa", "huge"}
    assert not top & HEAVY_STDLIB
    # The commands' modules are read for their one-line help; what they run is not imported.
    for package in ("asa.speech", "asa.formats", "asa.settings", "asa.lexical", "asa.pipeline"):
        assert package not in modules, package


@pytest.mark.slow
def test_huge_help_imports_neither_numpy_nor_lxml(tmp_path):
    # huge's command modules are read for their help too (huge demo's timeline lives in
    # huge.demonstration, imported when the command runs).
    top = {name.split(".")[0] for name in _modules(tmp_path, "--help", program="huge")}
    assert "numpy" not in top and "lxml" not in top
    assert not _third_party(top) - {"huge"}
