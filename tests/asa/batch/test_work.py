"""The job function: one input to its outputs, never raising for a bad input."""

import warnings
from dataclasses import replace
from pathlib import Path

import pytest

from asa.batch import BatchWarning, run_batch
from asa.batch.plan import Job
from asa.batch.work import DONE, FAILED, convert_one
from asa.formats import read_script
from asa.settings import Settings


def _job(tmp_path, name, text, *, outputs=("json",), kind="text", **kwargs):
    source = tmp_path / name
    if text is not None:
        source.write_bytes(text)
    ext = {"json": ".json", "huge": ".huge.xml", "bml": ".bml", "wav": ".wav"}
    return Job(
        source=str(source),
        relative=name,
        kind=kind,
        outputs=tuple((fmt, str(tmp_path / "out" / f"x{ext[fmt]}")) for fmt in outputs),
        seed=4,
        settings=Settings(backend="estimate", **kwargs),
    )


def test_a_text_becomes_every_output(tmp_path):
    job = _job(tmp_path, "a.txt", b"Good evening. No, really.", outputs=("json", "huge"))
    result = convert_one(job)
    assert (result.status, result.reason) == (DONE, "")
    assert result.written == tuple(path for _, path in job.outputs)
    script = read_script(job.outputs[0][1])
    assert script.meta["seed"] == "4"
    assert [w.text for w in script.speech.words] == ["Good", "evening", "No", "really"]


def test_a_leading_byte_order_mark_is_dropped(tmp_path):
    result = convert_one(_job(tmp_path, "bom.txt", "\ufeffHello there.".encode()))
    assert result.status == DONE
    script = read_script(result.written[0])
    assert script.speech.text == "Hello there."


@pytest.mark.parametrize(
    ("name", "data", "kind", "reason"),
    [
        ("empty.txt", b"", "text", "the file is empty"),
        (
            "latin.txt",
            "Caf\xe9".encode("latin-1"),
            "text",
            "not valid UTF-8 (bad byte at offset 3)",
        ),
        ("gone.txt", None, "text", "No such file or directory"),
        ("bad.json", b"{", "script", "bad.json"),
        ("odd.md", b"Hello.", "unknown", "not a text (.txt) nor a gesture script"),
    ],
)
def test_bad_inputs_give_a_failed_result_and_no_output(tmp_path, name, data, kind, reason):
    result = convert_one(_job(tmp_path, name, data, kind=kind))
    assert result.status == FAILED
    assert reason in result.reason
    assert "\n" not in result.reason
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


def test_wav_without_audio_fails_before_writing_anything(tmp_path):
    result = convert_one(_job(tmp_path, "a.txt", b"Hello.", outputs=("json", "wav")))
    assert result.status == FAILED
    assert "needs audio" in result.reason
    assert not (tmp_path / "out" / "x.json").exists()


def test_user_warnings_come_back_in_the_result_and_are_shown_once(tmp_path, monkeypatch):
    import asa.pipeline

    real = asa.pipeline.speak

    def speak_with_a_fallback(text, settings=None, **options):
        warnings.warn("espeak: cannot load; falling back to estimate", UserWarning, stacklevel=2)
        return real(text, settings, **options)

    monkeypatch.setattr(asa.pipeline, "speak", speak_with_a_fallback)
    result = convert_one(_job(tmp_path, "a.txt", b"Hello."))
    assert result.warnings == ("espeak: cannot load; falling back to estimate",)

    for name in ("b.txt", "c.txt"):
        (tmp_path / "in").mkdir(exist_ok=True)
        (tmp_path / "in" / name).write_text("Hello again.", encoding="utf-8")
    with pytest.warns(BatchWarning) as shown:
        summary = run_batch(
            [str(tmp_path / "in")],
            tmp_path / "out2",
            workers=1,
            settings=Settings(backend="estimate"),
            progress=False,
        )
    assert summary.done == 2
    assert [str(w.message) for w in shown] == [
        "espeak: cannot load; falling back to estimate (first on b.txt)"
    ]


def test_an_internal_error_is_named_and_does_not_escape(tmp_path, monkeypatch):
    import asa.pipeline

    def broken(text, settings=None, **options):
        raise KeyError("tracks")

    monkeypatch.setattr(asa.pipeline, "speak", broken)
    result = convert_one(_job(tmp_path, "a.txt", b"Hello."))
    assert result.status == FAILED
    assert result.reason.startswith("internal error KeyError: 'tracks'")
    assert not Path(tmp_path / "out").exists()


@pytest.mark.parametrize(
    ("outputs", "frames"), [(("huge", "bml", "wav"), False), (("bml", "json"), True)]
)
def test_tracks_are_rendered_only_for_outputs_with_frames(tmp_path, monkeypatch, outputs, frames):
    import asa.pipeline
    from asa.formats import write_script

    text = b"Well, I *never* said that. Did you? Ten people came at 3 p.m."
    job = replace(_job(tmp_path, "a.txt", text, outputs=outputs), settings=Settings(mouth=True))
    real = asa.pipeline.speak
    asked = []

    def spy(text, settings=None, **options):
        asked.append(options.get("frames", True))
        return real(text, settings, **options)

    monkeypatch.setattr(asa.pipeline, "speak", spy)
    result = convert_one(job)
    assert (result.status, asked) == (DONE, [frames])
    # The same bytes as the outputs of a script whose tracks were rendered.
    rendered = real(text.decode(), job.settings, seed=job.seed)
    for fmt, path in job.outputs:
        expected = tmp_path / "expected" / Path(path).name
        expected.parent.mkdir(exist_ok=True)
        write_script(rendered, expected, format=fmt, **job.settings.writer_options(fmt))
        assert Path(path).read_bytes() == expected.read_bytes(), fmt
