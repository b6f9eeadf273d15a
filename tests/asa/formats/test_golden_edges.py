"""Every writer on the edge scripts (:mod:`.edge_scripts`) gives the bytes of its golden file.

The golden files of ``golden/edges`` were written by the writers before issue 17's speed work
(main at dd430e5; Live Link by its nine-byte angles, the one deliberate change), so the faster
writers are held to the bytes of the ones they replace: faces of every kind, a mouth, text
that is not ASCII, many gestures, negative zero and values next to rounding ties, one frame,
no words. Regenerate (after a deliberate change only) with ``ASA_REGENERATE_GOLDEN=1``.
"""

from __future__ import annotations

import io
import os
from pathlib import Path

import pytest

from asa.formats import FORMATS

from .edge_scripts import SCRIPTS

GOLDEN = Path(__file__).resolve().parent / "golden" / "edges"

CASES = [
    ("huge", {}, "huge.xml"),
    ("bml", {}, "bml"),
    ("bml", {"dialect": "smartbody", "ref": "x.wav"}, "smartbody.bml"),
    ("bml", {"dialect": "greta"}, "greta.bml"),
    ("json", {}, "json"),
    ("fap", {"name": "edge"}, "fap"),
    ("bvh", {}, "bvh"),
    ("csv", {}, "csv"),
    ("livelink", {}, "livelink.csv"),
    ("livelink", {"fps": 25.0}, "25.livelink.csv"),
    ("gltf", {}, "gltf"),
    ("vrma", {}, "vrma"),
    ("ssml", {}, "ssml"),
    ("rhubarb", {}, "rhubarb.json"),
]


def render(script, name, options) -> bytes:
    stream = io.BytesIO()
    FORMATS[name].writer(script, stream, **options)
    return stream.getvalue()


@pytest.mark.parametrize("which", sorted(SCRIPTS))
@pytest.mark.parametrize(("name", "options", "suffix"), CASES, ids=[c[2] for c in CASES])
def test_edge_script_matches_its_golden_file(which, name, options, suffix):
    script = SCRIPTS[which]()
    if name == "rhubarb" and not script.speech.phonemes:
        pytest.skip("rhubarb needs phonemes (refused, as test_mouth checks)")
    data = render(script, name, options)
    path = GOLDEN / f"{which}.{suffix}"
    if os.environ.get("ASA_REGENERATE_GOLDEN") == "1":
        path.parent.mkdir(exist_ok=True)
        path.write_bytes(data)
    assert path.exists(), f"missing golden file {path}; regenerate (see the module docstring)"
    assert data == path.read_bytes()
    assert render(SCRIPTS[which](), name, options) == data  # same script, same bytes
