"""Streaming with endpointing: audio chunks in, partial and final utterances out."""

from __future__ import annotations

import time
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from perception.events import Utterance
from perception.speech.audio import SAMPLE_RATE, to_int16
from perception.speech.base import SpeechRecognizer

__all__ = ["SpeechEvent", "StreamingTranscriber"]


@dataclass(frozen=True)
class SpeechEvent:
    """What the stream produced for one chunk."""

    utterance: Utterance
    """The words so far (partial) or the whole utterance (final)."""
    final: bool
    """True once the trailing silence has passed."""
    latency_ms: float = 0.0
    """For a final result: from the end of speech (the last voiced frame) to this result."""


class StreamingTranscriber:
    """Audio chunks in; partial and final utterances out.

    Voice activity comes from pocketsphinx's WebRTC-style VAD on 10-30 ms frames; an
    utterance ends after ``trailing_silence`` seconds without speech.
    """

    def __init__(
        self,
        recognizer: SpeechRecognizer,
        trailing_silence: float = 0.3,
        vad_mode: int = 2,
        min_speech: float = 0.1,
    ) -> None:
        if trailing_silence <= 0:
            raise ValueError(f"trailing_silence must be positive, got {trailing_silence}")
        self.recognizer = recognizer
        self.trailing_silence = trailing_silence
        self.vad_mode = vad_mode
        self.min_speech = min_speech
        self._vad: Any = None
        self._frame = 480
        self._buffer = np.zeros(0, np.int16)
        self._clock = 0.0
        self._in_speech = False
        self._speech_start = 0.0
        self._last_voice = 0.0
        self._pre_roll: list[np.ndarray] = []
        self._last_partial = ""

    def setup(self) -> StreamingTranscriber:
        import pocketsphinx

        self.recognizer.setup()
        self._vad = pocketsphinx.Vad(mode=self.vad_mode, sample_rate=SAMPLE_RATE, frame_length=0.03)
        self._frame = int(self._vad.frame_bytes) // 2
        return self

    @property
    def in_speech(self) -> bool:
        """The person is talking now (voice activity since the last utterance ended)."""
        return self._in_speech

    def feed(self, samples: np.ndarray) -> Iterator[SpeechEvent]:
        """Feed a chunk (any length); yields the events it completes."""
        self._buffer = np.concatenate([self._buffer, to_int16(np.asarray(samples))])
        while self._buffer.size >= self._frame:
            frame, self._buffer = self._buffer[: self._frame], self._buffer[self._frame :]
            frame_time = self._clock
            self._clock += self._frame / SAMPLE_RATE
            voiced = bool(self._vad.is_speech(frame.tobytes()))
            if not self._in_speech:
                self._pre_roll = [*self._pre_roll[-9:], frame]
                if voiced:
                    self._in_speech = True
                    self._last_partial = ""
                    self._speech_start = (
                        frame_time - (len(self._pre_roll) - 1) * self._frame / SAMPLE_RATE
                    )
                    self._last_voice = self._clock
                    self.recognizer.start()
                    for earlier in self._pre_roll:
                        self.recognizer.accept(earlier)
                    self._pre_roll = []
                continue
            partial = self.recognizer.accept(frame)
            if voiced:
                self._last_voice = self._clock
            if partial is not None and partial.text != self._last_partial:
                self._last_partial = partial.text
                yield SpeechEvent(partial.as_utterance(self._speech_start), final=False)
            if self._clock - self._last_voice >= self.trailing_silence:
                event = self._end()
                if event is not None:
                    yield event

    def flush(self) -> Iterator[SpeechEvent]:
        """End of stream: finish a pending utterance."""
        if self._in_speech:
            event = self._end()
            if event is not None:
                yield event

    def _end(self) -> SpeechEvent | None:
        self._in_speech = False
        end_of_speech_wall = time.perf_counter()
        final = self.recognizer.finish()
        latency = (time.perf_counter() - end_of_speech_wall) * 1e3
        latency += (self._clock - self._last_voice) * 1e3  # the trailing silence waited
        if self._last_voice - self._speech_start < self.min_speech and not final.text:
            return None
        return SpeechEvent(final.as_utterance(self._speech_start), True, latency)

    def close(self) -> None:
        self.recognizer.close()
