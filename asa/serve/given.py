"""What one connection's speaker has said: the lemmas given (not new) in its next sentence.

A content word is new at its first mention and given after it (:func:`asa.lexical.analyze`).
A stream carries that across its sentences, each analysed alone by a worker, as in one text
spoken whole, with one difference: a connection remembers only the :data:`GIVEN_LIMIT`
lemmas mentioned last (a lemma said again counts as freshly mentioned). A word whose lemma
has not come up among that many others is new again, as it would be to a listener, and
what a long-lived connection keeps and sends to the workers stays bounded.

The memory is a tuple of lemmas, the least recently mentioned first. It depends only on the
texts, in the order they were sent: :func:`remembered` of the memory before a text and the
text's lemmas, whichever way it is computed (one sentence at a time, or several at once).
"""

from __future__ import annotations

from collections.abc import Iterable

__all__ = ["GIVEN_LIMIT", "lemmas_of", "remembered", "text_lemmas"]

#: Distinct lemmas a connection remembers as given: the most recently mentioned ones.
GIVEN_LIMIT = 1000


def lemmas_of(document) -> tuple[str, ...]:
    """The lemmas of a document's content words, each once, in order of first mention.

    Parameters
    ----------
    document : asa.lexical.Document

    Returns
    -------
    tuple of str
        ``Token.norm`` of its content words.
    """
    return tuple(dict.fromkeys(t.norm for t in document.words if t.coarse == "content"))


def text_lemmas(text: str) -> tuple[str, ...]:
    """:func:`lemmas_of` the analysis of ``text``.

    Raises
    ------
    ParameterError
        As :func:`asa.lexical.analyze`.
    """
    from asa.lexical import analyze

    return lemmas_of(analyze(text))


def remembered(
    memory: tuple[str, ...], lemmas: Iterable[str], *, limit: int = GIVEN_LIMIT
) -> tuple[str, ...]:
    """The memory after ``lemmas`` are mentioned, in order.

    Parameters
    ----------
    memory : tuple of str
        Lemmas, least recently mentioned first (at most ``limit``).
    lemmas : iterable of str
        Lemmas mentioned next, in order.
    limit : int
        Lemmas kept, >= 1.

    Returns
    -------
    tuple of str
        Every lemma once, ordered by its last mention; the last ``limit`` of them.
    """
    order = dict.fromkeys(memory)
    for lemma in lemmas:
        order.pop(lemma, None)
        order[lemma] = None
    kept = tuple(order)
    return kept[-limit:] if len(kept) > limit else kept
