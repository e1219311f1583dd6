"""The recogniser Protocol, its result, and the whole-file helper every engine shares."""

from __future__ import annotations

import math
import re
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol, runtime_checkable

import numpy as np

from teachbot.perception.events import Utterance, Word
from teachbot.perception.speech.audio import SAMPLE_RATE, read_audio

__all__ = ["SpeechRecognizer", "Transcript", "name_confidence", "transcribe", "word_errors"]

#: A word's letters and digits: "ping-pong" is "ping" "pong", "that's" is "that" "s".
_PIECE = re.compile(r"[^\W_]+")


@dataclass(frozen=True)
class Transcript:
    """One recognition result."""

    text: str
    """The words, space-separated (empty for silence)."""
    words: tuple[Word, ...]
    """Per-word start/end (seconds from the start of the audio) and confidence."""
    engine: str
    """Which engine produced it."""
    final: bool = True
    """False for a partial result while the person is still speaking."""
    first_pass: str | None = None
    """When a second (grammar) pass replaced the result: what the open first pass heard."""
    alternatives: tuple[str, ...] = ()
    """The other transcripts the engine considered (whisper: its beam), best first; the
    dialogue weighs a name against them (``dialogue/hearing.py``)."""
    score: float | None = None
    """The kept transcript's log-probability under the engine's decoder (whisper: the beam's
    sum over its tokens, prompt included as context), None when the engine gives none."""
    alternative_scores: tuple[float, ...] = ()
    """The same for each of :attr:`alternatives`, in their order (empty when the engine gives
    none): the margin between the kept text and a rival tells how close the beam was."""

    def as_utterance(self, offset: float = 0.0) -> Utterance:
        words = tuple(Word(w.word, w.start + offset, w.end + offset, w.conf) for w in self.words)
        start = words[0].start if words else offset
        end = words[-1].end if words else offset
        return Utterance(
            self.text,
            start,
            end,
            words,
            self.engine,
            self.alternatives,
            self.score,
            self.alternative_scores,
        )


@runtime_checkable
class SpeechRecognizer(Protocol):
    """A streaming recogniser of 16 kHz mono int16 audio."""

    name: str

    def setup(self) -> None: ...

    def start(self) -> None:
        """Begin an utterance."""

    def accept(self, samples: np.ndarray) -> Transcript | None:
        """Feed audio; returns a partial result when the engine has one."""

    def finish(self) -> Transcript:
        """End the utterance; the final result."""

    def close(self) -> None: ...


def word_errors(reference: str, hypothesis: str) -> int:
    """Word-level edit distance (substitutions + insertions + deletions): WER's numerator."""
    ref, hyp = reference.split(), hypothesis.split()
    row = list(range(len(hyp) + 1))
    for i in range(1, len(ref) + 1):
        diagonal, row[0] = row[0], i
        for j in range(1, len(hyp) + 1):
            best = min(row[j] + 1, row[j - 1] + 1, diagonal + (ref[i - 1] != hyp[j - 1]))
            diagonal, row[j] = row[j], best
    return row[len(hyp)]


def name_confidence(words: Sequence[Word], names: Sequence[str | None]) -> float | None:
    """How sure the recogniser was of the words that change memory: the probability of each
    name in ``names`` (the name taught or corrected, the wrong one) as the product of its
    words' confidences, found as a run in the utterance (the last such run); the lowest of
    those. None when no name is given or one is not found among the words (the caller
    judges the whole utterance then). A doubtful "this" does not make a clear name doubtful;
    a two-word name heard at 0.9 and 0.85 is 0.77 sure (measured on the dev phrases, a
    product asks back fewer right names than the lowest word for as few wrong ones)."""
    pieces = [(piece, k) for k, w in enumerate(words) for piece in _PIECE.findall(w.word.lower())]
    spelled = [_PIECE.findall(n.lower()) for n in names if n]
    if not spelled:
        return None
    sure = 1.0
    for name in spelled:
        n = len(name)
        runs = [i for i in range(len(pieces) - n + 1) if [p for p, _ in pieces[i : i + n]] == name]
        if not name or not runs:
            return None
        # a word in pieces ("ping-pong") counts once: its pieces share its confidence
        spoken = {k for _, k in pieces[runs[-1] : runs[-1] + n]}
        sure = min(sure, math.prod(words[k].conf for k in spoken))
    return sure


def transcribe(
    path: str | Path, recognizer: SpeechRecognizer, chunk_seconds: float = 0.1
) -> tuple[Transcript, float]:
    """A whole file through the streaming API; returns (final transcript, real-time factor)."""
    audio = read_audio(path)
    t0 = time.perf_counter()
    recognizer.start()
    step = int(chunk_seconds * SAMPLE_RATE)
    for i in range(0, audio.size, step):
        recognizer.accept(audio[i : i + step])
    result = recognizer.finish()
    elapsed = time.perf_counter() - t0
    return result, elapsed / (audio.size / SAMPLE_RATE)
