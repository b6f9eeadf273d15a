"""Penn Treebank part-of-speech tags from the averaged-perceptron model.

The model (weights, tag dictionary, classes) is NLTK's English averaged perceptron, shipped
as a sparse weight matrix (:class:`~asa.lexical.resources.TaggerModel`); this module computes
the same features and makes the same greedy left-to-right decision as
``nltk.tag.perceptron.PerceptronTagger.tag``, without importing NLTK (whose import alone takes
most of a second).

A word's score is the sum of its 14 feature rows, added row after row in NLTK's feature order,
so every sum, and therefore every tie between tags, comes out bit-identical.
"""

from __future__ import annotations

from collections.abc import Sequence

from asa.lexical.resources import tagger_model

__all__ = ["tag_words"]

_START = ("-START-", "-START2-")
_END = ("-END-", "-END2-")


def _normalize(word: str) -> str:
    if "-" in word and word[0] != "-":
        return "!HYPHEN"
    if word.isdigit() and len(word) == 4:
        return "!YEAR"
    if word and word[0].isdigit():
        return "!DIGITS"
    return word.lower()


def _features(word, prev, prev2, context, c):
    here = context[c]
    before = context[c - 1]
    after = context[c + 1]
    return (
        "bias",
        "i suffix " + word[-3:],
        "i pref1 " + word[0],
        "i-1 tag " + prev,
        "i-2 tag " + prev2,
        "i tag+i-2 tag " + prev + " " + prev2,
        "i word " + here,
        "i-1 tag+i word " + prev + " " + here,
        "i-1 word " + before,
        "i-1 suffix " + before[-3:],
        "i-2 word " + context[c - 2],
        "i+1 word " + after,
        "i+1 suffix " + after[-3:],
        "i+2 word " + context[c + 2],
    )


def tag_words(words: Sequence[str]) -> list[str]:
    """Tag one sentence.

    Parameters
    ----------
    words : sequence of str
        The sentence's tokens in Penn Treebank form (``n't``, ````` ``, ``''``, ``-LRB-``,
        ``--``...), non-empty strings.

    Returns
    -------
    list of str
        One Penn Treebank tag per word.
    """
    import numpy as np  # not at the top: `asa speak` starts speaking before numpy loads

    model = tagger_model()
    tagdict = model.tagdict
    row_of = model.index.get
    weight_rows = model.rows
    tags = model.tags
    add_rows = np.add.reduce
    context = [*_START, *map(_normalize, words), *_END]
    prev, prev2 = _START
    out = []
    for i, word in enumerate(words):
        tag = tagdict.get(word)
        if not tag:
            rows = [row_of(f, 0) for f in _features(word, prev, prev2, context, i + 2)]
            # Reducing over rows (not the contiguous axis, along which numpy would sum
            # pairwise) adds row after row: NLTK's order, hence its sums, bit for bit
            # (tests/asa/lexical/test_tagger.py checks numpy still does so).
            tag = tags[add_rows(weight_rows(rows), axis=0).argmax()]
        out.append(tag)
        prev2 = prev
        prev = tag
    return out
