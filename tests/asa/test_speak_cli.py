"""asa speak and asa convert from the command line (asa.cli.main, and once as python -m asa)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from asa.cli import main
from asa.formats import FORMATS, read_script

TEXT = (
    "The harbour was quiet until the storm arrived. Nobody had warned the fishermen, and "
    "most of them were still at sea. Did anyone expect it? No, not really, but the old "
    "captain said he had seen the clouds gather since Tuesday. By midnight every boat was "
    "back, and the town was grateful, tired and very, very wet."
)

# One file name per format, the extension telling the format.
NAMES = {
    "huge": "take.huge.xml",
    "bml": "take.bml",
    "json": "take.json",
    "fap": "take.fap",
    "bvh": "take.bvh",
    "csv": "take.csv",
    "livelink": "take.livelink.csv",
    "gltf": "take.gltf",
    "glb": "take.glb",
    "vrma": "take.vrma",
    "ssml": "take.ssml",
    "rhubarb": "take.rhubarb.json",
}


@pytest.fixture(scope="module")
def espeak():
    pytest.importorskip("espeakng_loader", reason="espeakng_loader (bundled espeak) missing")


def _speak_argv(folder, *extra: str) -> list[str]:
    folder.mkdir()
    argv = ["speak", TEXT, "--backend", "espeak", *extra, "--wav", str(folder / "take.wav")]
    for name in NAMES.values():
        argv += ["-o", str(folder / name)]
    return argv


def _speak_all(folder, *extra: str) -> None:
    assert main(_speak_argv(folder, *extra)) == 0


def _gestures(script):
    return [
        (g.kind, g.direction, g.start, g.duration, g.amplitude, g.delta)
        for g in script.timeline.gestures
    ]


def test_every_format_is_byte_identical_for_the_same_seed(espeak, tmp_path):
    # Two runs of the program, as a user makes them (fresh processes: see the next test).
    assert set(NAMES) | {"wav"} == set(FORMATS)
    for folder in ("a", "b"):
        argv = [sys.executable, "-m", "asa", *_speak_argv(tmp_path / folder, "--seed", "5")]
        result = subprocess.run(argv, capture_output=True, timeout=120, check=False)
        assert result.returncode == 0, result.stderr.decode()
    for name in [*NAMES.values(), "take.wav"]:
        first = (tmp_path / "a" / name).read_bytes()
        assert first, name
        assert first == (tmp_path / "b" / name).read_bytes(), name


def test_same_seed_in_one_process_gives_identical_scripts(espeak, tmp_path):
    # In one process libespeak-ng's audio of some sentences ("the clouds gather.") alternates
    # between two versions from call to call (library state carries over; the timing does
    # not change), so WAV is left out here.
    _speak_all(tmp_path / "a", "--seed", "5")
    _speak_all(tmp_path / "b", "--seed", "5")
    for name in NAMES.values():
        first = (tmp_path / "a" / name).read_bytes()
        assert first, name
        assert first == (tmp_path / "b" / name).read_bytes(), name


def test_different_seeds_give_different_gestures(espeak, tmp_path):
    outputs = []
    for seed in ("1", "2"):
        out = tmp_path / f"seed{seed}.json"
        assert main(["speak", TEXT, "--backend", "espeak", "--seed", seed, "-o", str(out)]) == 0
        outputs.append(read_script(out))
    # The speech is the same; only the drawn gestures differ.
    assert outputs[0].speech.words == outputs[1].speech.words
    assert _gestures(outputs[0]) != _gestures(outputs[1])


def test_outputs_agree_with_each_other(espeak, tmp_path):
    _speak_all(tmp_path / "out", "--seed", "3", "--fps", "30")
    from_json = read_script(tmp_path / "out" / "take.json")
    assert from_json.tracks.fps == 30.0
    assert len(from_json.timeline) >= 3
    for name in ("take.huge.xml", "take.bml"):
        other = read_script(tmp_path / "out" / name)
        assert [g[:2] for g in _gestures(other)] == [g[:2] for g in _gestures(from_json)]
    wav = (tmp_path / "out" / "take.wav").read_bytes()
    assert wav[:4] == b"RIFF" and wav[8:12] == b"WAVE"
    rows = (tmp_path / "out" / "take.csv").read_text().splitlines()
    assert len(rows) - 1 == from_json.tracks.n_frames


def test_stdout_gets_the_script_and_nothing_else(espeak, capfd):
    assert main(["speak", "Hello world, how are you?", "--backend", "espeak", "-o", "-"]) == 0
    out, err = capfd.readouterr()
    document = json.loads(out)  # fails on any stray text around the JSON
    assert [w["text"] for w in document["speech"]["words"]] == [
        "Hello",
        "world",
        "how",
        "are",
        "you",
    ]
    assert err == ""


def test_wav_alone_writes_only_the_audio(espeak, tmp_path, capfd):
    wav = tmp_path / "only.wav"
    assert main(["speak", "Just the audio, please.", "--wav", str(wav)]) == 0
    assert wav.read_bytes()[:4] == b"RIFF"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["only.wav"]
    assert capfd.readouterr().out == ""


def test_stdout_with_a_named_format(espeak, capfd):
    assert main(["speak", "Hello world.", "-o", "-", "--format", "bml", "--seed", "2"]) == 0
    out, err = capfd.readouterr()
    assert out.startswith("<?xml") and "<bml" in out
    assert err == ""


def test_python_dash_m_asa_with_no_options(espeak, tmp_path):
    # The installed entry point, in a fresh process, from a folder outside the project, with
    # no options at all: the embedded defaults (bundled espeak, the shipped model), and the
    # script in JSON on standard output.
    result = subprocess.run(
        [sys.executable, "-m", "asa", "speak", "Good morning, everyone."],
        cwd=tmp_path,
        capture_output=True,
        timeout=120,
        check=False,
    )
    assert result.returncode == 0, result.stderr.decode()
    assert result.stderr == b""
    document = json.loads(result.stdout)
    assert document["meta"]["backend"] == "espeak"
    assert document["meta"]["model"] == "default"
    assert list(tmp_path.iterdir()) == []


def test_text_from_a_file_and_from_stdin(tmp_path, monkeypatch, capfd):
    source = tmp_path / "text.txt"
    source.write_text("\ufeffA short text, read from a file.\n", encoding="utf-8")
    out = tmp_path / "file.json"
    assert main(["speak", "-f", str(source), "--backend", "estimate", "-o", str(out)]) == 0
    assert read_script(out).speech.words[0].text == "A"

    class Stdin:
        buffer = __import__("io").BytesIO(b"Read from standard input.")

    monkeypatch.setattr(sys, "stdin", Stdin)
    piped = tmp_path / "piped.json"
    assert main(["speak", "-", "--backend", "estimate", "-o", str(piped)]) == 0
    assert [w.text for w in read_script(piped).speech.words][-1] == "input"
    assert capfd.readouterr().out == ""


def test_timing_file_through_the_command_line(tmp_path):
    grid = tmp_path / "hello.TextGrid"
    words = [("", 0.0, 0.2), ("hello", 0.2, 0.6), ("there", 0.6, 1.0), ("", 1.0, 1.3)]
    phones = [
        ("", 0.0, 0.2),
        ("HH", 0.2, 0.3),
        ("AH0", 0.3, 0.4),
        ("L", 0.4, 0.5),
        ("OW1", 0.5, 0.6),
        ("DH", 0.6, 0.75),
        ("EH1", 0.75, 0.9),
        ("R", 0.9, 1.0),
        ("", 1.0, 1.3),
    ]

    def tier(name, items):
        body = "".join(
            f"            intervals [{k}]:\n"
            f"                xmin = {a}\n                xmax = {b}\n"
            f'                text = "{t}"\n'
            for k, (t, a, b) in enumerate(items, start=1)
        )
        return (
            f'        class = "IntervalTier"\n        name = "{name}"\n        xmin = 0\n'
            f"        xmax = 1.3\n        intervals: size = {len(items)}\n{body}"
        )

    grid.write_text(
        'File type = "ooTextFile"\nObject class = "TextGrid"\n\nxmin = 0\nxmax = 1.3\n'
        "tiers? <exists>\nsize = 2\nitem []:\n    item [1]:\n"
        + tier("words", words)
        + "    item [2]:\n"
        + tier("phones", phones),
        encoding="utf-8",
    )
    out = tmp_path / "hello.json"
    assert main(["speak", "Hello there!", "--timing", str(grid), "-o", str(out)]) == 0
    script = read_script(out)
    assert [(w.text, w.start, w.end) for w in script.speech.words] == [
        ("Hello", 0.2, 0.6),
        ("there", 0.6, 1.0),
    ]
    assert script.meta["backend"] != "espeak"


@pytest.fixture()
def spoken(tmp_path):
    source = tmp_path / "source.json"
    argv = ["speak", TEXT, "--backend", "estimate", "--seed", "11", "-o", str(source)]
    assert main(argv) == 0
    script = read_script(source)
    assert len(script.timeline) >= 3
    return source, script


def _same_gestures(left, right, *, places: int = 3) -> None:
    assert len(left) == len(right)
    for a, b in zip(left, right, strict=True):
        assert a[:2] == b[:2]
        for x, y in zip(a[2:], b[2:], strict=True):
            assert x == pytest.approx(y, abs=10**-places)


@pytest.mark.parametrize(
    "chain",
    [
        ("take.huge.xml", "take.json"),
        ("take.bml", "take.json"),
        ("take.huge.xml", "take.bml", "take.huge.xml", "take.json"),
        ("take.bml", "take.huge.xml", "take.bml", "take.json"),
    ],
)
def test_convert_round_trips_the_gestures(spoken, tmp_path, chain):
    source, script = spoken
    current = source
    for name in chain:
        target = tmp_path / f"{len(str(current))}-{name}"
        assert main(["convert", str(current), "-o", str(target)]) == 0
        current = target
    back = read_script(current)
    _same_gestures(_gestures(back), _gestures(script))
    assert [w.text for w in back.speech.words] == [w.text for w in script.speech.words]


def test_convert_json_to_json_keeps_the_bytes(spoken, tmp_path):
    source, _ = spoken
    target = tmp_path / "copy.json"
    assert main(["convert", str(source), "-o", str(target)]) == 0
    assert target.read_bytes() == source.read_bytes()


def test_convert_with_fps_50_renders_twice_the_frames(spoken, tmp_path):
    source, script = spoken
    assert script.tracks.fps == 25.0
    for name in ("fast.json", "fast.csv"):
        assert main(["convert", str(source), "-o", str(tmp_path / name), "--fps", "50"]) == 0
    fast = read_script(tmp_path / "fast.json")
    assert fast.tracks.fps == 50.0
    assert abs(fast.tracks.n_frames - 2 * script.tracks.n_frames) <= 1
    rows = (tmp_path / "fast.csv").read_text().splitlines()
    assert len(rows) - 1 == fast.tracks.n_frames
    _same_gestures(_gestures(fast), _gestures(script))


def test_convert_to_stdout_and_with_explicit_formats(spoken, tmp_path, capfd):
    source, script = spoken
    renamed = tmp_path / "script.data"
    renamed.write_bytes(source.read_bytes())
    assert main(["convert", str(renamed), "--from", "json", "-o", "-", "--format", "huge"]) == 0
    out, err = capfd.readouterr()
    assert err == ""
    (tmp_path / "piped.huge.xml").write_text(out, encoding="utf-8")
    _same_gestures(_gestures(read_script(tmp_path / "piped.huge.xml")), _gestures(script))


def test_every_format_with_a_face_is_byte_identical_for_the_same_seed(tmp_path):
    # Fresh processes, so that nothing hangs on the iteration order of a set or a dict.
    for folder in ("a", "b"):
        folder_path = tmp_path / folder
        folder_path.mkdir()
        argv = [sys.executable, "-m", "asa", "speak", TEXT, "--backend", "estimate", "--face"]
        argv += ["--seed", "3"]
        for name in NAMES.values():
            argv += ["-o", str(folder_path / name)]
        result = subprocess.run(argv, capture_output=True, timeout=120, check=False)
        assert result.returncode == 0, result.stderr.decode()
    for name in NAMES.values():
        first = (tmp_path / "a" / name).read_bytes()
        assert first == (tmp_path / "b" / name).read_bytes(), name
    assert b"blink" in (tmp_path / "a" / "take.huge.xml").read_bytes()


def test_speak_runs_without_the_cyclic_collector_and_leaves_it_as_it_was(tmp_path, monkeypatch):
    import gc

    import asa.pipeline

    seen = []
    real = asa.pipeline.speak
    monkeypatch.setattr(
        asa.pipeline, "speak", lambda *a, **k: seen.append(gc.isenabled()) or real(*a, **k)
    )
    assert gc.isenabled()
    assert main(["speak", "Hello.", "--backend", "estimate", "-o", str(tmp_path / "a.json")]) == 0
    assert gc.isenabled() and seen == [False]
    gc.disable()
    try:
        assert (
            main(["speak", "Hello.", "--backend", "estimate", "-o", str(tmp_path / "b.json")]) == 0
        )
        assert not gc.isenabled()
    finally:
        gc.enable()
    assert main(["speak", "", "-o", str(tmp_path / "c.json")]) == 2  # an error: on again too
    assert gc.isenabled()
