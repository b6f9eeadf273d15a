"""The writers' face output, checked against each format's documented layout."""

from __future__ import annotations

import io
import json
import math
import struct
from dataclasses import replace

import numpy as np
import pytest

from asa.formats import FORMATS, fap, livelink
from huge.animate import render
from huge.gestures import Gesture, Timeline

FACE_GESTURES = (
    Gesture("blink", "both", start=0.40, duration=0.20, amplitude=1.0, delta=-0.04),
    Gesture("brow-raise", "both", start=1.00, duration=0.50, amplitude=0.8, delta=-0.05),
    Gesture("frown", "both", start=1.80, duration=0.50, amplitude=0.5),
    Gesture("gaze", "up-left", start=0.20, duration=1.20, amplitude=10.0),
)


@pytest.fixture
def face_script(script):
    timeline = Timeline(
        (*script.timeline.gestures, *FACE_GESTURES),
        duration=script.timeline.duration,
        meta=script.timeline.meta,
    )
    return replace(script, timeline=timeline, tracks=render(timeline, fps=25.0))


def _write(script, name, **options) -> bytes:
    stream = io.BytesIO()
    FORMATS[name].writer(script, stream, **options)
    return stream.getvalue()


def _frame(tracks, t):
    return round(t * tracks.fps)


def test_fap_mask_sets_exactly_the_faps_written_and_uses_their_fapus(face_script):
    lines = _write(face_script, "fap").decode("ascii").splitlines()
    mask = [int(v) for v in lines[1].split()]
    assert len(mask) == fap.FAP_COUNT
    used = [n for n in range(1, 69) if mask[n - 1]]
    assert used == [19, 20, 21, 22, 23, 24, 25, 26, 31, 32, 33, 34, 35, 36, 48, 49, 50]
    tracks = face_script.tracks
    for line_mask, line_values in zip(lines[1::2], lines[2::2], strict=True):
        assert line_mask == lines[1]
        assert len(line_values.split()) == 1 + len(used)
    # The blink's peak frame: lids in IRISD (1024 = one iris diameter between them).
    k = _frame(tracks, FACE_GESTURES[0].peak)
    values = dict(zip(used, map(int, lines[2 + 2 * k].split()[1:]), strict=True))
    closure = tracks.channels["blink"][k]
    assert values[19] == values[20] == round(1024 * fap.UPPER_LID_SHARE * closure)
    assert values[21] == values[22] == round(1024 * (1 - fap.UPPER_LID_SHARE) * closure)
    assert values[19] + values[21] == pytest.approx(1024 * closure, abs=1)
    # Gaze up-left: eyeball yaw positive left, pitch positive down, in 1e-5 rad.
    yaw, pitch = tracks.channels["gaze_yaw"][k], tracks.channels["gaze_pitch"][k]
    assert yaw > 0 and pitch > 0
    assert values[23] == values[24] == round(math.radians(yaw) * 1e5)
    assert values[25] == values[26] == round(-math.radians(pitch) * 1e5)
    # Brow raise: inner brows up by BROW_ENS in ENS.
    k = _frame(tracks, FACE_GESTURES[1].peak)
    values = dict(zip(used, map(int, lines[2 + 2 * k].split()[1:]), strict=True))
    raise_ens = fap.BROW_ENS["inner"][0] * tracks.channels["brow_raise"][k]
    assert values[31] == values[32] == round(raise_ens) and values[31] > 0
    # Frown: brows down (negative) more at the inner end than the outer.
    k = _frame(tracks, FACE_GESTURES[2].peak)
    values = dict(zip(used, map(int, lines[2 + 2 * k].split()[1:]), strict=True))
    assert values[31] < values[35] < 0


def test_fap_without_face_keeps_the_head_only_mask(script):
    mask = [int(v) for v in _write(script, "fap").decode().splitlines()[1].split()]
    assert [n for n in range(1, 69) if mask[n - 1]] == [48, 49, 50]


def test_livelink_face_columns_in_the_apps_order(face_script):
    lines = _write(face_script, "livelink").decode("ascii").splitlines()
    header = lines[0].split(",")
    assert tuple(header) == livelink.HEADER  # the app's column order, unchanged
    rows = [dict(zip(header, line.split(","), strict=True)) for line in lines[1:]]
    # The 25 fps tracks resampled at 60 fps: the blink comes close to closed, never past it.
    peak = max(rows, key=lambda r: float(r["EyeBlinkLeft"]))
    assert 0.85 < float(peak["EyeBlinkLeft"]) == float(peak["EyeBlinkRight"]) <= 1.0
    brow = max(rows, key=lambda r: float(r["BrowInnerUp"]))
    assert float(brow["BrowInnerUp"]) == pytest.approx(0.8, abs=0.01)
    assert brow["BrowOuterUpLeft"] == brow["BrowOuterUpRight"] == brow["BrowInnerUp"]
    frown = max(rows, key=lambda r: float(r["BrowDownLeft"]))
    assert float(frown["BrowDownRight"]) == pytest.approx(0.5, abs=0.01)
    gaze = max(rows, key=lambda r: float(r["LeftEyeYaw"]))
    assert float(gaze["LeftEyeYaw"]) == pytest.approx(math.radians(10 / math.sqrt(2)), abs=1e-4)
    assert (
        gaze["RightEyeYaw"] == gaze["LeftEyeYaw"] and gaze["LeftEyeRoll"] == "0.0"
    )  # an angle that never moves: the short zero
    assert float(gaze["LeftEyePitch"]) > 0
    # Shapes the face does not drive stay 0.
    assert all(r["JawOpen"] == "0.0" and r["EyeLookUpLeft"] == "0.0" for r in rows)


def test_csv_has_every_face_channel_after_the_head(face_script):
    lines = _write(face_script, "csv").decode().splitlines()
    assert lines[0] == "time,pitch,yaw,roll,brow_raise,frown,blink,gaze_yaw,gaze_pitch"
    assert all(len(line.split(",")) == 9 for line in lines[1:])


def test_json_and_huge_xml_round_trip_the_face(face_script):
    for name in ("json", "huge"):
        first = _write(face_script, name)
        back = FORMATS[name].reader(first, source=f"x.{name}")
        assert {g.kind for g in back.timeline} >= {"blink", "brow-raise", "frown", "gaze"}
        assert _write(back, name) == first
    channels = json.loads(_write(face_script, "json"))["tracks"]["channels"]
    assert {"brow_raise", "frown", "blink", "gaze_yaw", "gaze_pitch"} <= set(channels)


@pytest.mark.parametrize("dialect", ["bml", "smartbody", "greta"])
def test_bml_face_behaviours_read_back_exactly(face_script, dialect):
    first = _write(face_script, "bml", dialect=dialect)
    text = first.decode()
    if dialect == "smartbody":
        for au in ("1", "2", "4", "45"):
            assert f'type="facs" au="{au}"' in text
        assert 'direction="UPLEFT"' in text
    else:
        # BML 1.0's core lexemes; Greta's face library names (looked up as faceexp=NAME).
        names = ("raise_brows", "lower_brows", "AU45") if dialect == "greta" else None
        for lexeme in names or ("RAISE_BROWS", "LOWER_BROWS", "CLOSE_EYES"):
            assert f'lexeme="{lexeme}"' in text
        assert 'offsetDirection="UPLEFT"' in text and 'influence="EYES"' in text
    back = FORMATS["bml"].reader(first, source="x.bml")
    assert _write(back, "bml", dialect=dialect) == first
    assert sorted(g.kind for g in back.timeline) == sorted(g.kind for g in face_script.timeline)


def _vrma_channel(script, node_of, width: int) -> tuple[dict, int, dict, np.ndarray]:
    """Write ``script`` as VRMA; its glTF JSON, the node ``node_of(VRMC_vrm_animation)``
    names, that node's animation channel and the channel's output values (rows of ``width``)."""
    data = _write(script, "vrma")
    length = struct.unpack("<I", data[12:16])[0]
    gltf = json.loads(data[20 : 20 + length])
    node = node_of(gltf["extensions"]["VRMC_vrm_animation"])
    channel = next(c for c in gltf["animations"][0]["channels"] if c["target"]["node"] == node)
    accessor = gltf["accessors"][gltf["animations"][0]["samplers"][channel["sampler"]]["output"]]
    view = gltf["bufferViews"][accessor["bufferView"]]
    start = 20 + length + 8 + view["byteOffset"]
    values = np.frombuffer(data[start : start + view["byteLength"]], dtype="<f4")
    return gltf, node, channel, values.reshape(-1, width)


def test_vrma_drives_the_blink_expression(face_script):
    gltf, node, channel, weights = _vrma_channel(
        face_script, lambda vrm: vrm["expressions"]["preset"]["blink"]["node"], 3
    )
    assert gltf["nodes"][node]["name"] == "Expression_blink"
    assert channel["target"]["path"] == "translation"
    blink = face_script.tracks.channels["blink"]
    assert np.array_equal(weights[: len(blink), 0], blink.astype("<f4"))
    assert weights[:, 0].max() > 0.9
    assert np.all(weights[:, 1:] == 0.0) and weights[:, 0].min() >= 0.0


def test_vrma_lookat_turns_the_gaze_as_the_tracks_say(face_script):
    from asa.formats.vrma import gaze_quaternions

    gltf, node, channel, q = _vrma_channel(face_script, lambda vrm: vrm["lookAt"]["node"], 4)
    assert gltf["nodes"][node]["name"] == "LookAt"
    assert channel["target"]["path"] == "rotation"
    tracks = face_script.tracks
    k = _frame(tracks, 0.8)  # inside the up-left aversion
    yaw, pitch = tracks.channels["gaze_yaw"][k], tracks.channels["gaze_pitch"][k]
    np.testing.assert_allclose(q[k], gaze_quaternions([yaw], [pitch])[0], atol=1e-6)
    # Rotating +Z by it points up (+Y) and to the speaker's left (+X) by those angles.
    x, y, z, w = (float(v) for v in q[k])
    forward = np.array([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])
    assert math.degrees(math.atan2(forward[0], forward[2])) == pytest.approx(yaw, abs=1e-3)
    assert math.degrees(math.asin(forward[1])) == pytest.approx(pitch, abs=1e-3)
    assert np.allclose(q[0], [0, 0, 0, 1])  # at the listener before the aversion
