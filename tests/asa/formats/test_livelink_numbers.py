"""Live Link Face takes write every angle in nine bytes: six decimals and a padding zero."""

from __future__ import annotations

import io

import numpy as np
import pytest

from asa.formats import livelink
from asa.formats._common import fixed_text, num, table_bytes


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(1717)


@pytest.mark.parametrize(
    ("radians", "text"),
    [
        (-0.040386, "-0.040386"),
        (0.0403856, "0.0403860"),
        (0.0, "0.0000000"),
        (-0.0, "0.0000000"),
        (-4e-7, "0.0000000"),  # rounds to zero: never "-0"
        (-6e-7, "-0.000001"),
        (1.0, "1.0000000"),
        (-9.9999996, "-10.000000"),
        (12.5, "12.5000000"),
    ],
)
def test_angle_text_is_six_decimals_and_a_zero_unless_negative(radians, text):
    assert livelink.angle_text(radians) == text
    assert float(text) == float(num(radians, 6))  # the precision of six decimals, no more


def _angles(rng) -> list[np.ndarray]:
    ties = np.arange(-200, 200) / 2e6 + 0.25e-6  # next to the rounding of six decimals
    return [
        rng.normal(0.0, 0.3, 5000),
        np.abs(rng.normal(0.0, 0.3, 300)),  # none negative
        -np.abs(rng.normal(0.0, 0.3, 300)),  # none positive
        rng.normal(0.0, 30.0, 3000),  # whole parts of one and two digits
        rng.normal(0.0, 3e6, 200),  # of up to eight
        ties,
        np.array([0.0, -0.0, -4e-7, -5e-7, 5e-7, 1.5e-6, -2.5e-6, 9.9999995, -9.9999995]),
        np.array([1e20, -1e20, 3.0, -2.0]),  # beyond float64's exact integers
        np.array([np.inf, -np.inf, np.nan, -1.0]),
        np.zeros(0),
        np.array([-0.25]),
    ]


def test_angles_at_once_are_angle_text_of_each(rng):
    for values in _angles(rng):
        chars = livelink._angle_chars(values)
        lines = bytes(table_bytes([chars, b"\n"], values.size)).decode().split("\n")[:-1]
        assert lines == [livelink.angle_text(v) for v in values.tolist()]


def test_numbers_of_one_whole_digit_with_six_decimals_are_num_of_each(rng):
    # The take's weights and angles: the layout _common formats with two gathers a number.
    ties = np.round(rng.random(3000), 6) + 5e-7  # next to the rounding of the last decimal
    for values in [
        rng.random(5000),  # 0-1 weights: no sign column
        rng.random(5000) * 10.0 - 0.5,  # signs, and a rounding up to 10 at the top
        rng.normal(0.0, 0.3, 5000),
        ties,
        -ties,
        np.arange(0, 2000) / 2**11,  # exact binary fractions
        np.array([0.0, -0.0, 1.0, 9.9999994, -9.9999994, 0.0000005, 0.0000015, -4e-7]),
    ]:
        assert fixed_text(values, 6).tolist() == [num(v, 6).encode() for v in values.tolist()]


def test_a_head_take_has_rows_of_one_length_and_the_angles_to_six_decimals(script):
    stream = io.BytesIO()
    livelink.write(script, stream, fps=25.0)  # the tracks' own frames: no resampling
    lines = stream.getvalue().decode("ascii").splitlines()
    header, rows = lines[0].split(","), lines[1:]
    assert len({len(row) for row in rows}) == 1  # nine bytes an angle, negative or not
    columns = {name: [row.split(",")[k] for row in rows] for k, name in enumerate(header)}
    for name, channel in livelink.HEAD_COLUMNS:
        radians = np.radians(script.tracks.channels[channel])
        assert columns[name] == [livelink.angle_text(v) for v in radians.tolist()]
        assert np.abs(np.array(columns[name], dtype=float) - radians).max() <= 5e-7
    # What nothing moves is the short zero, angle or weight: a third less text, the same value.
    assert set(columns["LeftEyeRoll"]) == set(columns["JawForward"]) == {"0.0"}
