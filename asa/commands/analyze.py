"""``asa analyze``: show the lexical analysis of a text, as a table or JSON lines."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from asa.lexical import Document

HELP = "show the lexical analysis of a text (tags, new/given, stress, cues) as a table or JSON"

_COLUMNS = (
    ("text", 16),
    ("norm", 14),
    ("tag", 5),
    ("pos", 6),
    ("class", 8),
    ("info", 5),
    ("punct", 11),
    ("position", 12),
    ("stress", 10),
    ("cue", 11),
    ("emph", 4),
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Declare ``TEXT | -f FILE | -`` and ``--json``."""
    from asa.textinput import add_text_arguments

    add_text_arguments(parser, what="the text to analyze")
    parser.add_argument(
        "--json",
        action="store_true",
        help="print one JSON object per token (fields: see the asa.lexical docs)",
    )


def _stress_cell(token) -> str:
    stress = token.stress
    if stress is None:
        return ""
    mark = "" if stress.source == "cmudict" else "~"
    return f"{stress.primary + 1}/{stress.syllables}{mark}"


def _clip(value: str, width: int) -> str:
    value = value.replace("\n", " ").replace("\t", " ")
    return value if len(value) <= width else value[: width - 1] + "…"


def format_table(document: Document) -> str:
    """The analysis as a fixed-width table, one line per token, a header per sentence."""
    header = " ".join(name.ljust(width) for name, width in _COLUMNS).rstrip()
    lines = []
    for number, sentence in enumerate(document.sentences, 1):
        excerpt = _clip(document.text[sentence.start : sentence.end], 90)
        lines.append(f"# sentence {number} [{sentence.start}:{sentence.end}] {excerpt}")
        lines.append(header)
        for token in sentence.tokens:
            word = token.coarse != "punct"
            cells = (
                token.text,
                token.norm if word else "",
                token.tag,
                token.pos,
                token.coarse,
                ("given" if token.given else "new") if word else "",
                token.punct_after or "",
                token.position if word else "",
                _stress_cell(token),
                token.cue or "",
                "yes" if token.emphasis else "",
            )
            lines.append(
                " ".join(
                    _clip(cell, width).ljust(width)
                    for cell, (_, width) in zip(cells, _COLUMNS, strict=True)
                ).rstrip()
            )
        lines.append("")
    lines.append("stress: primary syllable / syllables; ~ = estimated (word not in cmudict)")
    return "\n".join(lines)


def json_lines(document: Document) -> str:
    """The analysis as JSON lines: one object per token, ``sentence`` and ``index`` first."""
    import json

    out = []
    index = 0
    for number, sentence in enumerate(document.sentences):
        for token in sentence.tokens:
            record = {"sentence": number, "index": index, **token.as_record()}
            out.append(json.dumps(record, ensure_ascii=False))
            index += 1
    return "\n".join(out)


def run(args: argparse.Namespace) -> int:
    """Analyze the text and print it."""
    from asa.lexical import analyze
    from asa.textinput import read_text

    document = analyze(read_text(args.text, file=args.file))
    print(json_lines(document) if args.json else format_table(document))
    return 0
