"""CMU PocketSphinx 5: English out of the box (the wheel bundles a US-English model), or a JSGF
grammar. Its fast pass gives no real word confidences (every word 1.0)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from teachbot.perception.events import Word
from teachbot.perception.speech.audio import SAMPLE_RATE, AudioError, to_int16
from teachbot.perception.speech.base import Transcript

__all__ = ["FIRST_UTTERANCE_SECONDS", "PocketSphinxRecognizer", "decoder_options", "segment_words"]

#: A fresh decoder's first utterance is held and decoded in one piece up to this long.
FIRST_UTTERANCE_SECONDS = 15.0


def decoder_options(model: str | None, fast: bool) -> dict[str, Any]:
    options: dict[str, Any] = {"samprate": SAMPLE_RATE, "loglevel": "FATAL"}
    if fast:
        options.update(fwdflat=False, bestpath=False)
    if model is not None:
        options["hmm"] = model
    return options


def segment_words(decoder: Any, conf: float | None = None) -> tuple[Word, ...]:
    """The decoder's last result as words with times; ``conf`` overrides its confidences."""
    frame_rate = int(decoder.config["frate"])
    words = []
    for seg in decoder.seg() or ():
        word = seg.word.split("(")[0]  # "stapler(2)": an alternative pronunciation
        if not word or word.startswith(("<", "[")):
            continue  # silence, fillers and a grammar's null transitions
        confidence = conf if conf is not None else decoder.logmath.exp(seg.prob)
        start, end = seg.start_frame / frame_rate, (seg.end_frame + 1) / frame_rate
        words.append(Word(word, start, end, float(min(1.0, max(0.0, confidence)))))
    return tuple(words)


class PocketSphinxRecognizer:
    """CMU PocketSphinx 5 with its bundled US-English model (or a JSGF grammar)."""

    name = "pocketsphinx"

    def __init__(
        self, grammar: str | None = None, model: str | None = None, fast: bool = True
    ) -> None:
        """``grammar``: JSGF text restricting what can be recognised (e.g. digits).
        ``fast`` skips the second (flat-lexicon) pass and the best-path search: about half
        the time, and the end of an utterance comes sooner."""
        self.grammar = grammar
        self.model = model
        self.fast = fast
        self._decoder: Any = None
        self._fresh = True
        self._first_audio: list[np.ndarray] = []

    def setup(self) -> None:
        import pocketsphinx

        if self.model is not None and not Path(self.model).is_dir():
            raise AudioError(f"speech.asr_model: {self.model}: no such model folder")
        options = decoder_options(self.model, self.fast)
        try:
            self._decoder = pocketsphinx.Decoder(**options)
        except (RuntimeError, ValueError) as exc:
            raise AudioError(f"pocketsphinx cannot start ({exc})") from None
        if self.grammar is not None:
            try:
                self._decoder.add_jsgf_string("grammar", self.grammar)
                self._decoder.activate_search("grammar")
            except (RuntimeError, ValueError) as exc:
                raise AudioError(f"pocketsphinx: bad JSGF grammar ({exc})") from None
        self._fresh = True

    def start(self) -> None:
        if self._fresh:
            self._first_audio = []
            return
        self._decoder.start_utt()

    def accept(self, samples: np.ndarray) -> Transcript | None:
        if self._fresh:
            # Streamed, a fresh decoder's first utterance is decoded with the model's default
            # cepstral mean (40,3,-1,0,...) and often comes out wrong ("the issues of them
            # are in" for "this is a hammer"); in one piece at finish() it gets its own mean,
            # which carries over to the next utterances. So the first has no partial results.
            self._first_audio.append(to_int16(samples).copy())
            if sum(a.size for a in self._first_audio) < FIRST_UTTERANCE_SECONDS * SAMPLE_RATE:
                return None
            # Too long to hold for one piece (noise keeping the endpointer open): stream on.
            self._fresh = False
            self._decoder.start_utt()
            samples, self._first_audio = np.concatenate(self._first_audio), []
        self._decoder.process_raw(to_int16(samples).tobytes(), False, False)
        hyp = self._decoder.hyp()
        if hyp is None or not hyp.hypstr:
            return None
        return Transcript(hyp.hypstr, (), self.name, final=False)

    def finish(self) -> Transcript:
        if self._fresh:
            self._fresh = False
            audio = self._first_audio
            self._first_audio = []
            return self.decode_whole(np.concatenate(audio) if audio else np.zeros(0, np.int16))
        self._decoder.end_utt()
        return self._result()

    def decode_whole(self, samples: np.ndarray) -> Transcript:
        """Decode one utterance in one piece (on a fresh decoder its cepstral mean then comes
        from the utterance itself)."""
        self._decoder.start_utt()
        self._decoder.process_raw(to_int16(samples).tobytes(), False, True)
        self._decoder.end_utt()
        return self._result()

    def _result(self) -> Transcript:
        hyp = self._decoder.hyp()
        text = hyp.hypstr if hyp is not None else ""
        return Transcript(text.strip(), segment_words(self._decoder), self.name)

    def close(self) -> None:
        self._decoder = None
