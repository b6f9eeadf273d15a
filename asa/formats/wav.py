"""WAV: the speech audio as 16-bit mono PCM (the writer is :mod:`asa.speech.wav`'s)."""

from __future__ import annotations

import dataclasses
from typing import IO, Any

import numpy as np

from asa.formats._common import check_options
from asa.script import Script
from asa.speech.wav import write_wav_stream

__all__ = ["write"]


def write(script: Script, stream: IO[bytes], **options: Any) -> None:
    """Write the speech audio (no options).

    Raises
    ------
    FormatError
        The script has no audio (a timing-only backend such as ``estimate``, or a script
        read from a file), or its samples are not mono 16-bit PCM.
    """
    check_options("wav", options, {})
    speech = script.speech
    if isinstance(speech.audio, np.ndarray) and speech.audio.flags.writeable:
        # The samples go out as a read-only view: a stream that keeps what it is given
        # (asa.commands._outputs.RenderedOutput) keeps them uncopied.
        samples = speech.audio.view()
        samples.flags.writeable = False
        speech = dataclasses.replace(speech, audio=samples)
    write_wav_stream(speech, stream)
