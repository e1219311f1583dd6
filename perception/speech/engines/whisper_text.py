"""Whisper's text as the dialogue's words, and the checks that cut text the decoder made up
(a span said twice in a row, words after the audio's end, more words than the audio holds):
the whisper engine's own, on its short-window path (``engines/whisper.py``; docs/speech.md,
"No made-up text")."""

from __future__ import annotations

import logging
import re
from typing import Any

from teachbot.perception.events import Word

__all__ = ["MAX_WORDS_PER_SECOND"]

log = logging.getLogger(__name__)

#: Letters, digits, inner apostrophes and hyphens: Whisper's words without their punctuation.
_TOKEN = re.compile(r"[\w][\w'\-]*")


def _words(text: str, start: float, end: float, probability: float) -> list[Word]:
    """One Whisper word (with its spaces and punctuation) as lower-case dialogue words."""
    return [
        Word(token, start, end, probability)
        for token in _TOKEN.findall(text.lower().replace("\u2019", "'"))
    ]


def _plain(text: str) -> str:
    """A hypothesis's text as the dialogue's words (lower case, no punctuation)."""
    return " ".join(_TOKEN.findall(text.lower().replace("\u2019", "'")))


#: Words a second of speech can hold at most: a fast talker says about 3-4 English words a
#: second (6-7 syllables); more is text the decoder made up.
MAX_WORDS_PER_SECOND = 6.0


def _within(words: list[Word], seconds: float) -> list[Word]:
    """The words the audio can hold: a word the alignment puts after the audio's end is
    made up (decoders go on into the silence they were padded with), and text longer than
    ``MAX_WORDS_PER_SECOND`` allows for the whole utterance is not trusted at all (nothing
    is returned, so the person is asked to say it again rather than heard wrong)."""
    inside = [w for w in words if w.start < seconds]
    if len(inside) > 1 + MAX_WORDS_PER_SECOND * seconds:
        log.info("whisper: %d words in %.2f s of audio: dropped as made up", len(inside), seconds)
        return []
    return inside


def _once(tokenizer: Any, tokens: list[int]) -> list[int]:
    """Tokens of an utterance the decoder said more than once ("yes yes yes ...", "this is a
    cup this is a", "... toothbrush this is the tooth": the token budget may end the last
    time inside a word) cut back to the first time: a short encoder window lets decoding
    loop, and one endpointed utterance is one command."""
    pieces, piece_tokens = tokenizer.split_to_word_tokens([*tokens, tokenizer.eot])
    flat: list[tuple[int, str]] = [
        (i, token)
        for i, piece in enumerate(pieces[:-1])
        for token in _TOKEN.findall(piece.lower().replace("\u2019", "'"))
    ]
    words = [w for _, w in flat]
    for period in range(1, len(words)):
        n = len(words)
        if all(words[i] == words[i % period] for i in range(n - 1)) and words[
            (n - 1) % period
        ].startswith(words[-1]):
            last_piece = flat[period - 1][0]
            return [t for group in piece_tokens[: last_piece + 1] for t in group]
    kept = set(_unrepeated(words))
    if len(kept) == len(words):
        return tokens
    pieces_kept = [
        i
        for i in range(len(pieces) - 1)
        if all(k in kept for k, (p, _) in enumerate(flat) if p == i)
    ]
    return [t for i in pieces_kept for t in piece_tokens[i]]


#: A span of at least this many words said twice in a row inside one utterance is the
#: decoder looping ("what this is my coffee cup this is my coffee cup"), not the person.
_MIN_REPEAT = 2


def _unrepeated(words: list[str]) -> list[int]:
    """The indices of ``words`` left once every span of ``_MIN_REPEAT`` or more words said
    again right after itself is cut back to once, a trailing start of such a repeat (the
    token budget ended it) is dropped, and a word said three or more times in a row is kept
    once ("yes yes yes"). "no no it's a cup" keeps its two words."""
    keep = [
        i
        for i, w in enumerate(words)
        if i == 0 or words[i - 1] != w or _run(words, i) < 3  # the first of a run of 3+
    ]
    while True:
        cut = _repeat([words[i] for i in keep])
        if cut is None:
            return keep
        del keep[cut[0] : cut[1]]


def _run(words: list[str], i: int) -> int:
    """How many times ``words[i]`` is said in a row around ``i``."""
    lo = i
    while lo > 0 and words[lo - 1] == words[i]:
        lo -= 1
    hi = i
    while hi + 1 < len(words) and words[hi + 1] == words[i]:
        hi += 1
    return hi - lo + 1


def _repeat(seq: list[str]) -> tuple[int, int] | None:
    """The (start, end) of the first repeated copy in ``seq``: a span said twice in a row, or
    a trailing restart of the span before it; None when there is none (longest spans first)."""
    n = len(seq)
    for k in range(n // 2, _MIN_REPEAT - 1, -1):
        for i in range(n - 2 * k + 1):
            if seq[i : i + k] == seq[i + k : i + 2 * k]:
                return i + k, i + 2 * k
    for k in range(n - _MIN_REPEAT, _MIN_REPEAT, -1):
        for i in range(n - k - _MIN_REPEAT + 1):
            tail = seq[i + k :]
            if _MIN_REPEAT <= len(tail) < k and seq[i : i + len(tail)] == tail:
                return i + k, n
    return None
