"""Streaming with endpointing: audio chunks in, partial and final utterances out."""

from __future__ import annotations

import logging
import time
from collections.abc import Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from teachbot.perception.events import Utterance
from teachbot.perception.speech.audio import SAMPLE_RATE, to_int16
from teachbot.perception.speech.base import SpeechRecognizer, Transcript

__all__ = ["ENDPOINTERS", "SileroVad", "SpeechEvent", "StreamingTranscriber", "WebRtcVad"]

log = logging.getLogger(__name__)


class WebRtcVad:
    """pocketsphinx's WebRTC-style VAD on 30 ms frames: fast, but steady noise over a pause
    keeps it voiced (at 10 dB SNR it never closes an utterance, docs/speech.md)."""

    def __init__(self, mode: int = 2) -> None:
        import pocketsphinx

        self._vad = pocketsphinx.Vad(mode=mode, sample_rate=SAMPLE_RATE, frame_length=0.03)
        self.frame = int(self._vad.frame_bytes) // 2

    def is_speech(self, frame: np.ndarray) -> bool:
        # Digital silence is no speech: after a minute or two of a TTS recording the VAD's
        # noise model calls exact zeros voiced, merging two phrases 1.2 s apart (measured:
        # 8 of 64 dev phrases merged for flite awb).
        return bool(frame.any()) and bool(self._vad.is_speech(frame.tobytes()))


class SileroVad:
    """The Silero VAD that faster-whisper ships (``silero_vad_v6.onnx`` in its wheel, run by
    onnxruntime; nothing downloads) on 32 ms frames, its LSTM state carried from frame to
    frame. Speech starts at probability ``threshold`` and ends below ``threshold - 0.15``
    (faster-whisper's own hysteresis): a neural model tells speech from steady noise."""

    def __init__(self, threshold: float = 0.5) -> None:
        from faster_whisper.vad import get_vad_model

        self._session = get_vad_model().session
        self.frame = 512
        self.threshold = threshold
        self._state = np.zeros((1, 1, 128), np.float32), np.zeros((1, 1, 128), np.float32)
        self._context = np.zeros(64, np.float32)
        self._voiced = False

    def probability(self, frame: np.ndarray) -> float:
        audio = frame.astype(np.float32) / 32768.0
        h, c = self._state
        out, h, c = self._session.run(
            None, {"input": np.concatenate([self._context, audio])[None], "h": h, "c": c}
        )
        self._state, self._context = (h, c), audio[-64:]
        return float(np.asarray(out).ravel()[0])

    def is_speech(self, frame: np.ndarray) -> bool:
        p = self.probability(frame)
        self._voiced = p >= (self.threshold - 0.15 if self._voiced else self.threshold)
        return self._voiced


#: ``speech.endpointer``'s choices: the voice-activity detector that cuts utterances.
ENDPOINTERS = {"webrtc": WebRtcVad, "silero": SileroVad}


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

    Voice activity comes from ``endpointer`` (:data:`ENDPOINTERS`: pocketsphinx's
    WebRTC-style VAD, or faster-whisper's Silero VAD); an utterance ends after
    ``trailing_silence`` seconds without speech.

    ``speculate_after``: a recogniser that can decode what it has so far (``peek()``, and
    ``discard()`` to end an utterance undecoded: whisper) decodes once this much silence has
    passed, while the rest of the trailing silence is still being waited for; when the
    silence holds, that result is the final one (no decoding left at the end), and when the
    person speaks on, it is thrown away. 0: decode only at the end.

    ``partial_every``: a recogniser without partial results of its own that can decode the
    open utterance (``decode_partial(samples)``: whisper) is asked to, on a worker thread of
    this transcriber, each time the person has spoken this many more seconds; the result comes
    out of a later ``feed`` as a partial event, never holding up the frame loop. None is
    started once the trailing silence has begun, a result for an utterance that has ended is
    dropped, and the final result is decoded as without partials. 0: no partial results.
    """

    def __init__(
        self,
        recognizer: SpeechRecognizer,
        trailing_silence: float = 0.3,
        vad_mode: int = 2,
        min_speech: float = 0.1,
        endpointer: str = "webrtc",
        speculate_after: float = 0.0,
        partial_every: float = 0.0,
    ) -> None:
        if trailing_silence <= 0:
            raise ValueError(f"trailing_silence must be positive, got {trailing_silence}")
        if endpointer not in ENDPOINTERS:
            raise ValueError(f"endpointer must be one of {sorted(ENDPOINTERS)}, got {endpointer!r}")
        if not 0 <= speculate_after < trailing_silence:
            raise ValueError(
                f"speculate_after must be in [0, trailing_silence), got {speculate_after}"
            )
        if partial_every < 0:
            raise ValueError(f"partial_every must be >= 0, got {partial_every}")
        self.endpointer = endpointer
        self.speculate_after = speculate_after
        decode_partial = getattr(recognizer, "decode_partial", None)
        self._decode_partial = decode_partial if partial_every > 0 else None
        self.partial_every = partial_every
        self._worker: ThreadPoolExecutor | None = None
        #: (the utterance number it belongs to, the decoding) of the partial in flight
        self._pending: tuple[int, Future[Transcript]] | None = None
        self._utterance = 0
        self._samples: list[np.ndarray] = []
        self._next_partial = 0.0
        self.recognizer = recognizer
        peek, discard = getattr(recognizer, "peek", None), getattr(recognizer, "discard", None)
        self._peek = peek if speculate_after > 0 and callable(discard) else None
        self._discard = discard if callable(discard) else None
        #: (result, its decoding seconds, silence seconds when it started)
        self._early: tuple[Transcript, float, float] | None = None
        self.trailing_silence = trailing_silence
        self.vad_mode = vad_mode
        self.min_speech = min_speech
        self._vad: WebRtcVad | SileroVad | None = None
        self._frame = 480
        self._buffer = np.zeros(0, np.int16)
        self._clock = 0.0
        self._in_speech = False
        self._speech_start = 0.0
        self._last_voice = 0.0
        self._first_voice = 0.0
        self._pre_roll: list[np.ndarray] = []
        self._last_partial = ""

    def setup(self) -> StreamingTranscriber:
        self.recognizer.setup()
        self._vad = WebRtcVad(self.vad_mode) if self.endpointer == "webrtc" else SileroVad()
        self._frame = self._vad.frame
        return self

    @property
    def in_speech(self) -> bool:
        """The person is talking now (voice activity since the last utterance ended)."""
        return self._in_speech

    def feed(self, samples: np.ndarray) -> Iterator[SpeechEvent]:
        """Feed a chunk (any length); yields the events it completes."""
        vad = self._vad
        if vad is None:
            raise RuntimeError("StreamingTranscriber.setup() has not been called")
        self._buffer = np.concatenate([self._buffer, to_int16(np.asarray(samples))])
        while self._buffer.size >= self._frame:
            frame, self._buffer = self._buffer[: self._frame], self._buffer[self._frame :]
            frame_time = self._clock
            self._clock += self._frame / SAMPLE_RATE
            voiced = vad.is_speech(frame)
            if not self._in_speech:
                self._pre_roll = [*self._pre_roll[-9:], frame]
                if voiced:
                    self._in_speech = True
                    self._last_partial = ""
                    self._speech_start = (
                        frame_time - (len(self._pre_roll) - 1) * self._frame / SAMPLE_RATE
                    )
                    self._last_voice = self._clock
                    self._first_voice = frame_time
                    self.recognizer.start()
                    for earlier in self._pre_roll:
                        self.recognizer.accept(earlier)
                    if self._decode_partial is not None:
                        self._utterance += 1
                        self._samples = list(self._pre_roll)
                        self._next_partial = self.partial_every
                    self._pre_roll = []
                continue
            partial = self.recognizer.accept(frame)
            if self._decode_partial is not None:
                self._samples.append(frame)
                ready = self._partial_ready()
                if ready is not None:
                    partial = ready
            if voiced:
                self._last_voice = self._clock
                self._early = None  # the person speaks on: a speculative result is stale
                if self._decode_partial is not None:
                    self._request_partial()
            elif (
                self._peek is not None
                and self._early is None
                and self._clock - self._last_voice >= self.speculate_after
            ):
                t0 = time.perf_counter()
                early = self._peek()
                self._early = (early, time.perf_counter() - t0, self._clock - self._last_voice)
            if partial is not None and partial.text != self._last_partial:
                self._last_partial = partial.text
                yield SpeechEvent(partial.as_utterance(self._speech_start), final=False)
            if self._clock - self._last_voice >= self.trailing_silence:
                event = self._end()
                if event is not None:
                    yield event

    def _request_partial(self) -> None:
        """Start decoding the open utterance on the worker when the person has spoken
        ``partial_every`` more seconds and no partial is being decoded."""
        decode = self._decode_partial
        spoken = self._clock - self._first_voice
        if decode is None or self._pending is not None or spoken < self._next_partial:
            return
        self._next_partial = spoken + self.partial_every
        if self._worker is None:
            self._worker = ThreadPoolExecutor(1, thread_name_prefix="partial-asr")
        audio = np.concatenate(self._samples)
        self._pending = (self._utterance, self._worker.submit(decode, audio))

    def _partial_ready(self) -> Transcript | None:
        """A finished partial of the open utterance (None: none, or one of an ended one)."""
        if self._pending is None or not self._pending[1].done():
            return None
        number, future = self._pending
        self._pending = None
        if future.exception() is not None:
            log.warning("partial decoding failed: %s", future.exception())
            return None
        if number != self._utterance or not self._in_speech:
            return None
        return future.result()

    def flush(self) -> Iterator[SpeechEvent]:
        """End of stream: finish a pending utterance."""
        if self._in_speech:
            event = self._end()
            if event is not None:
                yield event

    def _end(self) -> SpeechEvent | None:
        self._in_speech = False
        self._samples = []
        early, self._early = self._early, None
        waited = self._clock - self._last_voice  # the trailing silence
        if self._last_voice - self._first_voice < self.min_speech:
            # a click, not words (the pre-roll does not count as speech)
            self._discard() if self._discard is not None else self.recognizer.finish()
            return None
        if early is not None and self._discard is not None:
            self._discard()
            final, decoding, started = early
            # decoded while the silence was waited for: ready when both are done
            latency = max(waited, started + decoding) * 1e3
        else:
            end_of_speech_wall = time.perf_counter()
            final = self.recognizer.finish()
            latency = (time.perf_counter() - end_of_speech_wall + waited) * 1e3
        return SpeechEvent(final.as_utterance(self._speech_start), True, latency)

    def close(self) -> None:
        if self._worker is not None:
            self._worker.shutdown(wait=True)
            self._worker = None
        self.recognizer.close()
