"""Head rotation tracks: channels sampled at a fixed frame rate.

This module holds the :class:`Tracks` container; rendering a timeline into tracks lives in
:mod:`huge.animate`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from huge.errors import ParameterError
from huge.gestures import CHANNELS
from huge.limits import check_frames, limit

__all__ = ["Tracks"]


@dataclass(frozen=True)
class Tracks:
    """Channels sampled at ``fps`` frames per second, frame ``i`` at time ``i / fps``.

    Parameters
    ----------
    fps : float
        Frames per second, > 0.
    channels : mapping of str to ndarray, shape (n_frames,)
        Degrees per frame, one array per channel; at least pitch, yaw and roll, all of the
        same length (see :mod:`huge.gestures` for the sign convention).
    """

    fps: float
    channels: Mapping[str, np.ndarray]

    def __post_init__(self) -> None:
        try:
            fps = float(self.fps)
        except (TypeError, ValueError):
            raise ParameterError(
                f"fps must be a positive finite number, got {self.fps!r}"
            ) from None
        if not (np.isfinite(fps) and fps > 0):
            raise ParameterError(f"fps must be a positive finite number, got {self.fps!r}")
        object.__setattr__(self, "fps", fps)
        missing = [name for name in CHANNELS if name not in self.channels]
        if missing:
            raise ParameterError(f"tracks lack channel(s) {', '.join(missing)}")
        # One look at the limit for the longest channel; the first channel over it is named.
        if not max(len(values) for values in self.channels.values()) <= limit("frames"):
            for values in self.channels.values():
                check_frames(len(values))
        arrays = {name: np.asarray(values, dtype=float) for name, values in self.channels.items()}
        lengths = {name: a.shape for name, a in arrays.items()}
        if len(set(lengths.values())) != 1 or any(len(s) != 1 for s in lengths.values()):
            raise ParameterError(f"track channels must be 1-D and of one length, got {lengths}")
        # One check over all channels; the loop finds the channel to name.
        if not np.isfinite(np.concatenate(list(arrays.values()))).all():
            for name, a in arrays.items():
                if not np.all(np.isfinite(a)):
                    raise ParameterError(f"track channel {name!r} holds NaN or infinite values")
        object.__setattr__(self, "channels", arrays)

    @property
    def n_frames(self) -> int:
        """Number of frames."""
        return len(self.channels["pitch"])

    @property
    def times(self) -> np.ndarray:
        """Frame times in seconds, shape (n_frames,)."""
        return np.arange(self.n_frames) / self.fps

    @property
    def pitch(self) -> np.ndarray:
        """Pitch in degrees per frame (positive = nose up)."""
        return self.channels["pitch"]

    @property
    def yaw(self) -> np.ndarray:
        """Yaw in degrees per frame (positive = nose to the speaker's left)."""
        return self.channels["yaw"]

    @property
    def roll(self) -> np.ndarray:
        """Roll in degrees per frame (positive = head tilts to the speaker's left)."""
        return self.channels["roll"]
