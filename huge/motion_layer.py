"""The continuous motion layer: the small movements a speaker's head makes all the time.

People's heads move almost continuously while they speak (Hadar, Steiner & Rose 1984), not
only in discrete gestures. This layer adds, under the gestures, one seeded stochastic process
per channel (pitch, yaw, roll) with two parameters each: its standard deviation ``sd``
(degrees) and its corner frequency ``corner`` (Hz). It is available in the library and in
:func:`huge.animate.render` (``motion=``), OFF by default: :data:`OFF` has every ``sd`` 0,
and a model file without a ``motion_layer`` section gives :data:`OFF`.

The process
-----------
White noise through three identical first-order low-pass stages (a triple real pole at the
corner frequency): its one-sided power spectral density is

    S(f) = S0 / (1 + (f / corner)^2)^3,        variance = S0 * corner * 3 pi / 16,

flat below ``corner`` and falling 60 dB per decade above it. Three poles rather than one or
two because the process must be smooth: with one pole (Ornstein-Uhlenbeck) the velocity is
white noise, with two the acceleration is, and a track rendered at 1000 fps would show it as
velocity steps between frames; with three the acceleration has a finite standard deviation
``sd (2 pi corner)^2``. It is built on knots every :data:`KNOT_SPACING` seconds (50 per
second, independent of the frame rate) as the AR(3) recursion with the triple pole
``r = exp(-2 pi corner h)`` (each stage discretised exactly), ``x[n] = 3 r x[n-1] -
3 r^2 x[n-2] + r^3 x[n-3] + e[n]``, started in its stationary distribution and run as a
vectorised prefix scan, and read between knots through the uniform cubic B-spline of the
knots, which is C2: velocity and acceleration are continuous at any frame rate. The
spline smooths the knot process a little above a few hertz; the overall scale is set so that
the time-averaged variance of the result is exactly ``sd^2`` (:func:`unit_scale`).

The same seed gives the same motion at every frame rate (frames sample one continuous curve)
and for every rendered length (a knot's value depends only on the draws before it), except
for the fade: the layer rises from 0 over the first :data:`FADE` seconds and falls back to 0
over the last ones along the minimum-jerk step, so a performance still starts and ends at the
neutral pose.

Fitting (what ``huge train`` will use on real motion): :func:`fit_channel` estimates ``S0``
and ``corner`` by a least-squares fit of ``log S(f)`` to the log Welch spectrum of a channel
inside a frequency band (default 0.2 to 6 Hz, above slow posture drift and below tracking
noise), and reports the ``sd`` of the fitted spectrum (not of the raw signal, whose low
frequencies hold posture shifts and gestures).

Expressivity: :meth:`MotionLayer.scaled` multiplies every ``sd`` by the amplitude factor
(expressivity itself; 0 gives exactly no motion) and every ``corner`` by the speed factor
(:func:`huge.animate.speed_factor`; 1 by default).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from huge._checks import finite_number
from huge.errors import ParameterError
from huge.gestures import CHANNELS
from huge.trajectory import minimum_jerk

__all__ = [
    "BEAT2_SCOTT_A",
    "DEFAULT_LAYER",
    "FADE",
    "KNOT_SPACING",
    "MAX_CORNER",
    "OFF",
    "ChannelMotion",
    "MotionLayer",
    "fit_channel",
    "from_document",
    "spectrum",
    "unit_scale",
]

#: Seconds between the knots of the process (50 knots per second).
KNOT_SPACING = 0.02

#: Highest corner frequency in Hz: well below the knots' Nyquist frequency (25 Hz).
MAX_CORNER = 5.0

#: Seconds over which the layer fades in at the start and out at the end (a design choice).
FADE = 0.5

# Spline positions averaged when the variance of the spline output is computed.
_PHASES = (np.arange(256) + 0.5) / 256


@dataclass(frozen=True)
class ChannelMotion:
    """The motion-layer parameters of one channel.

    Parameters
    ----------
    sd : float
        Standard deviation in degrees, >= 0 (0 = still).
    corner : float
        Corner frequency in Hz, ``0 < corner <= MAX_CORNER``.
    """

    sd: float = 0.0
    corner: float = 1.0

    def __post_init__(self) -> None:
        sd = finite_number("motion sd", self.sd)
        corner = finite_number("motion corner", self.corner)
        if sd < 0:
            raise ParameterError(f"motion sd must be >= 0 degrees, got {sd!r}")
        if not 0 < corner <= MAX_CORNER:
            raise ParameterError(f"motion corner must be in (0, {MAX_CORNER:g}] Hz, got {corner!r}")
        object.__setattr__(self, "sd", sd)
        object.__setattr__(self, "corner", corner)


@dataclass(frozen=True)
class MotionLayer:
    """The continuous motion layer: a :class:`ChannelMotion` per channel.

    Parameters
    ----------
    channels : mapping of str to ChannelMotion
        Per channel of :data:`huge.gestures.CHANNELS`; a channel not named stays still.
    fade : float
        Seconds of fade in and fade out, >= 0; default :data:`FADE`.
    """

    channels: Mapping[str, ChannelMotion] = field(default_factory=dict)
    fade: float = FADE

    def __post_init__(self) -> None:
        for name, motion in self.channels.items():
            if name not in CHANNELS:
                raise ParameterError(
                    f"motion layer names an unknown channel {name!r}; known: {', '.join(CHANNELS)}"
                )
            if not isinstance(motion, ChannelMotion):
                raise ParameterError(
                    f"motion layer channel {name!r} must be a ChannelMotion, "
                    f"got {type(motion).__name__}"
                )
        fade = finite_number("motion fade", self.fade)
        if fade < 0:
            raise ParameterError(f"motion fade must be >= 0 s, got {fade!r}")
        object.__setattr__(self, "channels", dict(self.channels))
        object.__setattr__(self, "fade", fade)

    @property
    def enabled(self) -> bool:
        """Whether any channel moves (some ``sd > 0``)."""
        return any(m.sd > 0 for m in self.channels.values())

    def scaled(self, *, amplitude: float = 1.0, speed: float = 1.0) -> MotionLayer:
        """The layer with every ``sd`` times ``amplitude`` and every ``corner`` times ``speed``.

        Parameters
        ----------
        amplitude : float
            >= 0; expressivity (0 = no motion at all).
        speed : float
            > 0; corners are capped at :data:`MAX_CORNER`.

        Returns
        -------
        MotionLayer
        """
        amplitude = finite_number("motion amplitude factor", amplitude)
        speed = finite_number("motion speed factor", speed)
        if amplitude < 0:
            raise ParameterError(f"motion amplitude factor must be >= 0, got {amplitude!r}")
        if speed <= 0:
            raise ParameterError(f"motion speed factor must be > 0, got {speed!r}")
        return MotionLayer(
            channels={
                name: ChannelMotion(m.sd * amplitude, min(m.corner * speed, MAX_CORNER))
                for name, m in self.channels.items()
            },
            fade=self.fade,
        )

    def sample(self, times: ArrayLike, rng: np.random.Generator) -> dict[str, np.ndarray]:
        """The layer at ``times``, degrees per channel.

        Parameters
        ----------
        times : array_like of float, shape (n,)
            Non-decreasing seconds >= 0 (frame times); the fade out ends at the last one.
        rng : numpy.random.Generator
            Source of the noise; it is drawn from only when the layer is :attr:`enabled`, and
            always for all three channels (so one channel's values do not depend on the
            others' parameters).

        Returns
        -------
        dict of str to ndarray, shape (n,)
            One array per channel of :data:`huge.gestures.CHANNELS` (zeros where still).

        Raises
        ------
        ParameterError
            When ``rng`` is not a Generator or ``times`` are negative or not finite.
        """
        t = np.asarray(times, dtype=float).reshape(-1)
        if t.size and not (np.all(np.isfinite(t)) and t.min() >= 0):
            raise ParameterError("motion layer times must be finite seconds >= 0")
        out = {name: np.zeros(t.size) for name in CHANNELS}
        if not self.enabled or t.size == 0:
            return out
        if not isinstance(rng, np.random.Generator):
            raise ParameterError(
                "the motion layer needs a numpy.random.Generator "
                f"(numpy.random.default_rng(seed)), got {type(rng).__name__}"
            )
        n_knots = math.floor(float(t.max()) / KNOT_SPACING) + 4
        # Row k holds knot k's draws for (pitch, yaw, roll): a knot depends on earlier rows only.
        noise = rng.standard_normal((n_knots + _ORDER - 1, len(CHANNELS)))
        moving = [
            (column, name, self.channels[name])
            for column, name in enumerate(CHANNELS)
            if name in self.channels and self.channels[name].sd != 0
        ]
        if not moving:
            return out
        # The channels stacked, one row each: every value is worked out by the same
        # floating-point steps as one channel alone, in a third of the numpy calls. What
        # depends on the frame times alone is made once per set of times.
        corners = [motion.corner for _, _, motion in moving]
        scales = np.array([[motion.sd * unit_scale(motion.corner)] for _, _, motion in moving])
        knots = _knots([noise[:, column] for column, _, _ in moving], corners) * scales
        terms = _frame_terms if t.size <= _CACHED_FRAMES else _frame_terms.__wrapped__
        index, weights, envelope = terms(t.tobytes(), self.fade)
        curves = _spline(knots, index, weights) * envelope
        for row, (_, name, _) in enumerate(moving):
            out[name] = curves[row]
        return out


#: The layer that adds nothing: a model's layer when its file has no section.
OFF = MotionLayer()

#: Measured on the real BEAT2 take ``2_scott_0_1_1`` (``../shared/data/beat2-scott-a.npz``,
#: head relative to the torso = neck then head, 63.5 s at 30 fps) with :func:`fit_channel`
#: and its default band: (sd degrees, corner Hz) per channel (raw sd of the take 4.60 / 7.12 /
#: 3.96 degrees; the fitted sd leaves out slow drift below the band). A spontaneous speaker with his
#: gestures still in (an upper reference, not a newsreader); research-only data, so these
#: labelled numbers are a measurement, not a shipped model. See
#: ``benchmarks/bench_motion_layer.py``.
BEAT2_SCOTT_A: Mapping[str, tuple[float, float]] = {
    "pitch": (3.17, 1.52),
    "yaw": (5.57, 1.03),
    "roll": (2.54, 1.61),
}

#: The layer ``asa speak`` adds under the gestures when the model file has no
#: ``motion_layer`` section (every model trained on annotations alone, the shipped one
#: included): the six figures of :data:`BEAT2_SCOTT_A` as they were measured. With the
#: shipped model's gestures on top, the detrended sds of the result come to 2.8 / 4.1 /
#: 2.2 degrees against the take's 2.6 / 4.3 / 2.1 (``benchmarks/bench_natural_motion.py``),
#: so the figures are used unscaled.
DEFAULT_LAYER = MotionLayer(
    {name: ChannelMotion(sd=sd, corner=corner) for name, (sd, corner) in BEAT2_SCOTT_A.items()}
)


_ORDER = 3


def _pole(corner: float) -> float:
    return math.exp(-2.0 * math.pi * corner * KNOT_SPACING)


# A layer asks for the same few corners on every render: solved once per corner (read-only).
@functools.lru_cache(maxsize=256)
def _cascade(corner: float) -> tuple[np.ndarray, np.ndarray]:
    """The three stages as one state: transition ``A`` and the stationary covariance ``P``.

    Stage outputs ``z = (u1, u2, x)`` with ``u1[n] = r u1[n-1] + e[n]``, ``u2[n] = r u2[n-1]
    + u1[n]``, ``x[n] = r x[n-1] + u2[n]``, i.e. ``z[n] = A z[n-1] + (1, 1, 1) e[n]``; ``P``
    solves ``P = A P A^T + b b^T`` (vectorised: a 9 x 9 linear system).
    """
    r = _pole(corner)
    transition = np.array([[r, 0.0, 0.0], [r, r, 0.0], [r, r, r]])
    drive = np.ones((_ORDER, _ORDER))
    lyapunov = np.eye(_ORDER * _ORDER) - np.kron(transition, transition)
    covariance = np.linalg.solve(lyapunov, drive.reshape(-1)).reshape(_ORDER, _ORDER)
    transition.flags.writeable = False
    covariance.flags.writeable = False
    return transition, covariance


@functools.lru_cache(maxsize=256)
def _cholesky(corner: float) -> np.ndarray:
    # The factor that draws the stages' initial state from their stationary distribution.
    factor = np.linalg.cholesky(_cascade(corner)[1])
    factor.flags.writeable = False
    return factor


def _autocovariance(corner: float, lags: int) -> np.ndarray:
    # Unit-innovation autocovariance of the output x: gamma[k] = (A^k P)[2, 2].
    transition, covariance = _cascade(corner)
    gamma = np.empty(lags)
    moved = covariance
    for k in range(lags):
        gamma[k] = moved[2, 2]
        moved = transition @ moved
    return gamma


def _basis(f: np.ndarray) -> np.ndarray:
    # Uniform cubic B-spline weights of knots i-1, i, i+1, i+2 at fraction f of interval i.
    g = 1.0 - f
    return np.stack(
        [g**3 / 6, (3 * f**3 - 6 * f**2 + 4) / 6, (-3 * f**3 + 3 * f**2 + 3 * f + 1) / 6, f**3 / 6],
        axis=-1,
    )


@functools.lru_cache(maxsize=256)
def unit_scale(corner: float) -> float:
    """Factor that gives the unit-innovation knot process, read through the spline, variance 1.

    Parameters
    ----------
    corner : float
        Corner frequency in Hz.

    Returns
    -------
    float
        ``1 / sqrt(mean over spline positions of b^T Gamma b)``, with ``b`` the four B-spline
        weights and ``Gamma`` the knots' autocovariance.
    """
    gamma = _autocovariance(corner, 4)
    toeplitz = gamma[np.abs(np.subtract.outer(np.arange(4), np.arange(4)))]
    b = _basis(_PHASES)
    variance = float(np.mean(np.einsum("pi,ij,pj->p", b, toeplitz, b)))
    return 1.0 / math.sqrt(variance)


def _knots(noise: list[np.ndarray], corners: list[float]) -> np.ndarray:
    """Knot values of the unit-innovation process of each corner, from its draws.

    ``noise[k]`` holds corner ``k``'s draws (all of one length). The first three draws set
    the stages' state before the first knot, from their stationary distribution; each
    further draw is one knot's innovation. Returns an array of shape
    ``(len(corners), len(noise[0]) - 2)``: per row, the state's output, then one knot per
    innovation.
    """
    poles = np.array([[_pole(corner)] for corner in corners])
    # (stage, row): each row's initial state, drawn as one channel's alone.
    initial = np.stack(
        [_cholesky(c) @ draws[:_ORDER] for draws, c in zip(noise, corners, strict=True)], axis=1
    )
    output = np.stack([draws[_ORDER - 1 :] for draws in noise])
    for stage in range(_ORDER):
        # The stage's state enters as its first output; the scan carries it forward.
        output[:, 0] = initial[stage]
        output = _scan(output, poles)
    return output


def _scan(values: np.ndarray, r) -> np.ndarray:
    # y[n] = r y[n-1] + values[n] with y[-1] = 0 along the last axis (r: a float, or a
    # column of one per row), as a prefix scan in log2(n) vectorised steps (Hillis &
    # Steele): every weight r^d is in (0, 1], so no step loses precision.
    out = values.copy()
    power, step = r, 1
    while step < out.shape[-1]:
        out[..., step:] = out[..., step:] + power * out[..., :-step]
        power = power * power
        step *= 2
    return out


#: Frame times up to this many (a few minutes of speech) have their terms kept for the next
#: render (32 sets at most, some 15 MB); longer ones are worked out each time.
_CACHED_FRAMES = 8192


@functools.lru_cache(maxsize=32)
def _frame_terms(times: bytes, fade: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """What the layer's values at frame times (float64 bytes) need besides the knots: the
    interval of each time, its four B-spline weights (shape (4, n)) and the fade envelope.
    Read-only; a render asks for the same frame times as the one before."""
    t = np.frombuffer(times, dtype=float)
    u = t / KNOT_SPACING
    index = np.floor(u).astype(np.intp)
    weights = np.ascontiguousarray(_basis(u - index).T)
    envelope = _envelope(t, fade)
    for array in (index, weights, envelope):
        array.flags.writeable = False
    return index, weights, envelope


def _spline(knots: np.ndarray, index: np.ndarray, weights: np.ndarray) -> np.ndarray:
    # Knot k sits at time (k - 1) h, so interval i (times [i h, (i + 1) h)) reads knots
    # i..i+3; knots of shape (rows, n_knots) give values of shape (rows, len(index)).
    return (
        weights[0] * knots[:, index]
        + weights[1] * knots[:, index + 1]
        + weights[2] * knots[:, index + 2]
        + weights[3] * knots[:, index + 3]
    )


def _envelope(t: np.ndarray, fade: float) -> np.ndarray:
    if fade == 0:
        return np.ones_like(t)
    end = float(t.max())
    return minimum_jerk(t / fade) * minimum_jerk((end - t) / fade)


def spectrum(frequency: ArrayLike, *, sd: float, corner: float) -> np.ndarray:
    """The layer's one-sided power spectral density, degrees^2 per Hz.

    ``S(f) = S0 / (1 + (f / corner)^2)^3`` with ``S0 = 16 sd^2 / (3 pi corner)``, so that it
    integrates to ``sd^2`` over ``[0, inf)``. (The spline rolls it off a little more above a
    few hertz.)

    Parameters
    ----------
    frequency : array_like of float
        Hz, >= 0.
    sd : float
        Degrees.
    corner : float
        Hz, > 0.

    Returns
    -------
    ndarray of float, shape of ``frequency``
    """
    f = np.asarray(frequency, dtype=float)
    s0 = 16.0 * sd * sd / (3.0 * math.pi * corner)
    return s0 / (1.0 + (f / corner) ** 2) ** _ORDER


def fit_channel(
    angles: ArrayLike, *, fps: float, band: tuple[float, float] = (0.2, 6.0)
) -> ChannelMotion:
    """Fit the layer's two parameters to one channel of real (or generated) motion.

    The Welch spectrum (10 s Hann segments, half overlapping, linear detrend per segment) is
    compared with :func:`spectrum` in log-log inside ``band``: for each corner on a log grid
    from 0.05 to :data:`MAX_CORNER` Hz the best level ``S0`` is the mean log ratio, and the
    corner with the least squared log error wins. The ``sd`` returned is the fitted
    spectrum's (``sqrt(S0 corner 3 pi / 16)``).

    Parameters
    ----------
    angles : array_like of float, shape (n,)
        Degrees per frame, at least 4 s of it.
    fps : float
        Frames per second, > 0.
    band : (float, float)
        Lowest and highest frequency fitted, Hz, ``0 < low < high <= fps / 2``.

    Returns
    -------
    ChannelMotion

    Raises
    ------
    ParameterError
        Too short, not finite, or a bad ``fps`` or ``band``.
    """
    fps = finite_number("fps", fps)
    if fps <= 0:
        raise ParameterError(f"fps must be > 0 frames per second, got {fps!r}")
    x = np.asarray(angles, dtype=float).reshape(-1)
    if not np.all(np.isfinite(x)):
        raise ParameterError("motion to fit holds NaN or infinite angles")
    if x.size < 4 * fps:
        raise ParameterError(f"motion to fit must last at least 4 s, got {x.size / fps:.2f} s")
    low, high = (finite_number("band low", band[0]), finite_number("band high", band[1]))
    if not 0 < low < high <= fps / 2:
        raise ParameterError(
            f"band must satisfy 0 < low < high <= fps/2 = {fps / 2:g} Hz, got ({low!r}, {high!r})"
        )
    from scipy import signal  # Only fitting needs it (and its import pulls in scipy.stats).

    segment = min(x.size, round(10 * fps))
    frequency, power = signal.welch(x, fs=fps, nperseg=segment, detrend="linear")
    inside = (frequency >= low) & (frequency <= high) & (power > 0)
    if np.count_nonzero(inside) < 4:
        raise ParameterError(
            f"the band ({low:g}, {high:g}) Hz holds fewer than 4 spectral points; widen it"
        )
    f, log_power = frequency[inside], np.log(power[inside])
    best: tuple[float, float, float] | None = None
    for corner in np.geomspace(0.05, MAX_CORNER, 400):
        log_shape = -float(_ORDER) * np.log1p((f / corner) ** 2)
        level = float(np.mean(log_power - log_shape))
        error = float(np.sum((log_power - log_shape - level) ** 2))
        if best is None or error < best[0]:
            best = (error, float(corner), level)
    _, corner, level = best
    sd = math.sqrt(math.exp(level) * corner * 3.0 * math.pi / 16.0)
    return ChannelMotion(sd=sd, corner=corner)


def from_document(section: Any, check: Any, *, path: str = "motion_layer") -> MotionLayer:
    """Read a model file's ``motion_layer`` section.

    The section is optional: absent (None) it gives :data:`OFF`. Present, it maps channel
    names to ``{"sd_deg": number >= 0, "corner_hz": number in (0, MAX_CORNER]}``; a channel
    it does not name stays still; a named channel needs both fields.

    Parameters
    ----------
    section : dict or None
        ``document.get("motion_layer")``.
    check : huge.model.serialize.Checker
        Names the file and field in its errors.
    path : str
        The section's field path, for messages.

    Returns
    -------
    MotionLayer

    Raises
    ------
    ModelError
        One line naming the field: not an object, an unknown channel, a field missing,
        not a number, NaN or infinite, negative or out of range.
    """
    if section is None:
        return OFF
    if not isinstance(section, dict):
        raise check.fail(path, f"must be an object, got {type(section).__name__}")
    channels = {}
    for name in section:
        if name not in CHANNELS:
            raise check.fail(f"{path}.{name}", f"unknown channel; known: {', '.join(CHANNELS)}")
        entry = check.get(section, name, path, dict)
        where = f"{path}.{name}"
        sd = check.number(entry, "sd_deg", where, low=0.0)
        corner = check.number(entry, "corner_hz", where, high=MAX_CORNER)
        if corner <= 0:
            raise check.fail(f"{where}.corner_hz", f"must be > 0, got {corner!r}")
        channels[name] = ChannelMotion(sd=sd, corner=corner)
    return MotionLayer(channels=channels)
