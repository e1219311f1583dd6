"""Pocketsphinx's two passes: the open model, then the dialogue's grammar when it fails."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np

from teachbot.perception.speech.audio import SAMPLE_RATE, AudioError, to_int16
from teachbot.perception.speech.base import Transcript
from teachbot.perception.speech.engines.pocketsphinx import (
    PocketSphinxRecognizer,
    decoder_options,
    segment_words,
)

__all__ = ["GRAMMAR_PASS_CONFIDENCE", "TwoPassRecognizer"]

#: Word confidence given to a second-pass result: a grammar always returns one of its own
#: sentences, so what it heard is a guess the dialogue should confirm before it teaches.
GRAMMAR_PASS_CONFIDENCE = 0.5


class TwoPassRecognizer:
    """Open vocabulary first, the dialogue's grammar second, only when the first fails.

    Pass 1 is the open-vocabulary pocketsphinx model, which keeps new object names ("this is
    a stapler" when stapler is not known). When its text is not a command (``is_command``),
    the utterance's audio is decoded again with a JSGF grammar of the dialogue's own sentences
    whose name slot holds the known names plus word spans of the first pass
    (``grammar_for(first_text)``). Measured on synthesised teaching phrases this beat the open
    model alone and a class-based n-gram with a 20k-word name class, and matched a grammar
    pass on every utterance at a fraction of its latency (README,
    ``benchmarks/speech_phrases.py``). Second-pass words carry
    :data:`GRAMMAR_PASS_CONFIDENCE` so that the dialogue confirms before it teaches.
    """

    name = "pocketsphinx"

    def __init__(
        self,
        first: PocketSphinxRecognizer,
        is_command: Callable[[str], bool],
        grammar_for: Callable[[str], str | None],
        max_seconds: float = 15.0,
        always: bool = False,
    ) -> None:
        """``grammar_for`` returns JSGF text for a first-pass transcript, or None to keep it;
        utterances longer than ``max_seconds`` skip the second pass (they are not commands).
        ``always``: run the grammar pass on every utterance (slower, no better; for comparison)."""
        self.always = always
        self.first = first
        self.is_command = is_command
        self.grammar_for = grammar_for
        self.max_seconds = max_seconds
        self._second: Any = None
        self._audio: list[np.ndarray] = []
        self._samples = 0

    def setup(self) -> None:
        import pocketsphinx

        self.first.setup()
        # No best-path pass: on a grammar this size it takes seconds and changes nothing.
        self._second = pocketsphinx.Decoder(**decoder_options(self.first.model, fast=True))

    def in_dictionary(self, word: str) -> bool:
        """Can the recogniser spell this word (is it in its pronouncing dictionary)?"""
        if self._second is None:
            raise AudioError("TwoPassRecognizer.setup() has not been called")
        return self._second.lookup_word(word) is not None

    def start(self) -> None:
        self._audio, self._samples = [], 0
        self.first.start()

    def accept(self, samples: np.ndarray) -> Transcript | None:
        chunk = to_int16(samples)
        if self._samples < self.max_seconds * SAMPLE_RATE:
            self._audio.append(chunk.copy())
            self._samples += chunk.size
        return self.first.accept(chunk)

    def finish(self) -> Transcript:
        first = self.first.finish()
        if (
            not first.text
            or self._samples >= self.max_seconds * SAMPLE_RATE
            or (self.is_command(first.text) and not self.always)
        ):
            return first
        try:
            grammar = self.grammar_for(first.text)
            if grammar is None:
                return first
            second = self._decode_with(grammar, np.concatenate(self._audio))
        except (AudioError, ValueError):
            return first  # no usable grammar for this utterance: the open model's words stand
        # A grammar search that never reached a final state returns a partial path: keep
        # the first pass unless the second is a whole command.
        if not second.text or not self.is_command(second.text):
            return first
        return replace(second, first_pass=first.text)

    def _decode_with(self, grammar: str, audio: np.ndarray) -> Transcript:
        decoder = self._second
        try:
            decoder.add_jsgf_string("dialogue", grammar)
            decoder.activate_search("dialogue")
        except (RuntimeError, ValueError) as exc:
            raise AudioError(
                f"pocketsphinx: the dialogue grammar fails to compile ({exc})"
            ) from None
        decoder.start_utt()
        decoder.process_raw(audio.tobytes(), False, True)
        decoder.end_utt()
        hyp = decoder.hyp()
        text = hyp.hypstr.strip() if hyp is not None else ""
        return Transcript(text, segment_words(decoder, GRAMMAR_PASS_CONFIDENCE), self.name)

    def close(self) -> None:
        self.first.close()
        self._second = None
