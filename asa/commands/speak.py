"""asa speak: text in, speech and a gesture script out."""

from __future__ import annotations

HELP = "speak a text: write its gesture script (and speech) in any format"


def add_arguments(parser) -> None:
    from asa.commands._options import add_dialect_option, add_gesture_options, add_speech_options
    from asa.commands._outputs import add_format_option
    from asa.textinput import add_text_arguments

    add_text_arguments(parser)
    parser.add_argument(
        "-o",
        "--output",
        action="append",
        metavar="OUT",
        help="script file to write (repeat for several formats); - for stdout, in JSON unless "
        "--format says otherwise (the default when neither -o nor --wav is given)",
    )
    add_format_option(parser, help="output format of a single OUT (default: its extension)")
    parser.add_argument("--wav", metavar="OUT.wav", help="also write the speech audio")
    add_speech_options(parser)
    add_gesture_options(parser)
    add_dialect_option(parser)


def run(args) -> int:
    # One text's speak allocates millions of objects and frees all but about a thousand by
    # reference counting; the cyclic collector's hundred passes over them cost 15-25 ms of
    # the command (a third of that before the speech starts). It is off while the command
    # runs, and as it was after.
    import gc

    collecting = gc.isenabled()
    gc.disable()
    try:
        return _speak(args)
    finally:
        if collecting:
            gc.enable()


def _speak(args) -> int:
    from pathlib import Path

    from asa.commands._options import settings_from_arguments
    from asa.commands._outputs import check_distinct, plan_output, write_outputs
    from asa.errors import ParameterError
    from asa.formats import FORMATS
    from asa.pipeline import speak
    from asa.textinput import read_text

    settings = settings_from_arguments(args)
    destinations = args.output
    if destinations is None:
        destinations = [] if args.wav is not None else ["-"]
    if args.format is not None and len(destinations) > 1:
        raise ParameterError("--format applies to a single -o OUT; name each output by extension")
    # A SmartBody or Greta speech names the WAV written beside it.
    extra = {} if args.wav is None else {"ref": Path(args.wav).name}
    outputs = [
        plan_output(path, format=args.format, settings=settings, extra=extra)
        for path in destinations
    ]
    if args.wav is not None:
        outputs.append(plan_output(args.wav, format="wav", settings=settings))
    check_distinct(outputs)
    text = read_text(args.text, file=args.file)
    # Tracks are rendered only for a format that writes their frames.
    frames = any(FORMATS[output.format].frames for output in outputs)
    script = speak(text, settings, meanwhile=lambda: _load_writers(outputs), frames=frames)
    if script.speech.audio is None and any(o.format == "wav" for o in outputs):
        raise ParameterError(
            f"--wav needs audio, but the {script.speech.backend!r} timing has none; "
            "use --backend espeak or pyttsx3"
        )
    write_outputs(script, outputs)
    return 0


def _load_writers(outputs) -> None:
    # While espeak speaks (asa.pipeline.speak's meanwhile): the writers' modules (lxml for
    # BML...) load then rather than after the speech, when every millisecond is waited for.
    from asa.formats import FORMATS

    for output in outputs:
        resolve = getattr(FORMATS[output.format].writer, "resolve", None)
        if resolve is not None:  # a Deferred: the built-in formats' writers
            resolve()
