"""The session loop: two timestamped streams merged in time order through one Agent.

The package docstring (:mod:`teachbot.agent.session`) tells the whole story: sources, speech,
frames at
most ``fps`` a second, ticks, spoken replies behind the hearing gate, and recordings.
"""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from teachbot.agent.core import Agent, TurnResult
from teachbot.agent.session.driver import TurnDriver, event_time
from teachbot.agent.session.recording import SessionRecorder
from teachbot.agent.session.sources import SessionError, TimedSource
from teachbot.perception.events import Interaction
from teachbot.perception.speech import SAMPLE_RATE
from teachbot.perception.speech.microphone import MicrophoneSource

__all__ = ["Session", "SessionSummary", "SessionTurn"]


@dataclass(frozen=True)
class SessionTurn:
    """One line of a session's output: an utterance heard, or something the robot said."""

    time: float
    """Session time (seconds)."""
    event: str
    """``utterance``, ``interaction``, ``tick``, or ``partial`` (the words so far of an
    utterance still being spoken: shown, not heard)."""
    heard: str | None
    """The recognised text (utterances only)."""
    intent: str | None
    """What it was understood as."""
    label: str | None
    """The object name in it, if any."""
    reply: str
    """What the robot said ("" for nothing)."""
    answer: str | None
    """The recognition result the robot gave, if any."""
    state: str | None
    """The conversation's state afterwards."""
    latency_ms: float | None = None
    """End of speech to reply: the recogniser's latency plus ``hear()`` (utterances only)."""
    errors: tuple[str, ...] = ()
    """Bad input met on the way."""

    def as_dict(self) -> dict[str, Any]:
        out = asdict(self)
        out["time"] = round(self.time, 3)
        out["errors"] = list(self.errors)
        if self.latency_ms is not None:
            out["latency_ms"] = round(self.latency_ms, 1)
        return out

    def line(self) -> str:
        if self.event == "partial":
            return f'{self.time:8.2f}  (hearing) "{self.heard} ..."'
        said = f'heard "{self.heard}"' if self.heard is not None else f"({self.event})"
        intent = f" [{self.intent}{': ' + self.label if self.label else ''}]" if self.intent else ""
        reply = f" -> {self.reply}" if self.reply else " -> (no reply)"
        return f"{self.time:8.2f}  {said}{intent}{reply}"


@dataclass
class SessionSummary:
    """How a session went."""

    duration: float = 0.0
    """Session seconds from the first to the last item."""
    utterances: int = 0
    """Final utterances passed to the agent."""
    audio_seconds: float = 0.0
    """Audio fed to the recogniser (including silence filled into gaps)."""
    frames_seen: int = 0
    """Frames the sources delivered."""
    frames_processed: int = 0
    """Frames perception ran on (at most fps a second)."""
    frames_dropped: int = 0
    """Frames skipped by the fps limit."""
    audio_dropped: int = 0
    """Microphone chunks lost because the loop fell behind (filled with silence)."""
    interrupted: bool = False
    """Ctrl-C ended it."""
    turns: list[SessionTurn] = field(default_factory=list)
    """Every output line."""
    results: list[TurnResult] = field(default_factory=list)
    """Every TurnResult with a decision (utterances, replies, memory changes)."""

    def as_dict(self, turns: bool = True) -> dict[str, Any]:
        out: dict[str, Any] = {
            k: v for k, v in asdict(self).items() if k not in ("turns", "results")
        }
        out["duration"] = round(self.duration, 3)
        out["audio_seconds"] = round(self.audio_seconds, 3)
        if turns:
            out["turns"] = [t.as_dict() for t in self.turns]
        return out


class Session:
    """Drives one set-up Agent from an audio and a frame source (either may be None)."""

    def __init__(
        self,
        agent: Agent,
        audio: TimedSource[np.ndarray] | None = None,
        frames: TimedSource[np.ndarray] | None = None,
        *,
        speaker: Any = None,
        fps: float = 5.0,
        tick_interval: float = 0.1,
        gate_audio: bool = True,
        recorder: SessionRecorder | None = None,
        on_turn: Callable[[SessionTurn], None] | None = None,
        transcriber: Any = None,
        idle_sleep: float = 0.01,
        lookahead: float = 0.5,
    ) -> None:
        """``gate_audio`` passes the audio through ``speaker.hearing_gate`` (live: the robot
        must not hear itself; a replay's recorded audio is already gated). ``transcriber``
        defaults to ``agent.make_transcriber()``."""
        if fps <= 0:
            raise ValueError(f"fps must be positive, got {fps}")
        if tick_interval <= 0:
            raise ValueError(f"tick_interval must be positive, got {tick_interval}")
        self.agent = agent
        self.driver = TurnDriver(agent)  # the one way in; the sources' stamps are its clock
        self.audio = audio
        self.frames = frames
        self.speaker = speaker
        self.fps = fps
        self.tick_interval = tick_interval
        self.gate_audio = gate_audio
        self.recorder = recorder
        self.on_turn = on_turn
        self.idle_sleep = idle_sleep
        self.lookahead = lookahead
        self.summary = SessionSummary()
        self._transcriber = transcriber
        self._owns_transcriber = transcriber is None
        self._audio_origin: float | None = None
        self._audio_fed = 0
        self._last_frame = -float("inf")
        self._next_tick: float | None = None
        self._first: float | None = None
        self._last = 0.0
        self._stop = threading.Event()

    # -- the step API (the demo and the tests use it directly) --------------------------

    @property
    def transcriber(self) -> Any:
        if self._transcriber is None:
            from teachbot.perception.speech import TextRecognizer

            self._transcriber = self.agent.make_transcriber()
            if isinstance(self._transcriber.recognizer, TextRecognizer):
                raise SessionError(
                    "speech.asr: text takes typed input; a session with audio needs "
                    "pocketsphinx or vosk"
                )
        return self._transcriber

    def feed_audio(self, stamp: float, chunk: np.ndarray) -> list[TurnResult]:
        """One audio chunk at session time ``stamp``; returns what its final utterances did."""
        self._advance(stamp)
        samples = np.asarray(chunk)
        if samples.ndim != 1:
            raise SessionError(f"audio chunks are mono (1-d), got shape {samples.shape}")
        if self.gate_audio and self.speaker is not None:
            samples = self.speaker.hearing_gate(samples)
        if self._audio_origin is None:
            self._audio_origin = stamp
        results: list[TurnResult] = []
        gap = stamp - (self._audio_origin + self._audio_fed / SAMPLE_RATE)
        while gap > 0.01:  # lost chunks (a stalled loop, a paused file): silence in their place
            n = int(min(gap, 1.0) * SAMPLE_RATE)
            if n <= 0:
                break
            results += self._transcribe(np.zeros(n, np.int16))
            gap -= n / SAMPLE_RATE
        results += self._transcribe(samples)
        return results

    def _transcribe(self, samples: np.ndarray) -> list[TurnResult]:
        if self.recorder is not None:
            self.recorder.audio(self._audio_origin or 0.0, samples)
        self._audio_fed += samples.size
        self.summary.audio_seconds = self._audio_fed / SAMPLE_RATE
        return self._hear_all(self.transcriber.feed(samples))

    def _hear_all(self, events: Iterable[Any]) -> list[TurnResult]:
        results = []
        for event in events:
            if not event.final:
                self._partial(event.utterance.shifted(self._audio_origin or 0.0))
                continue
            utterance = event.utterance.shifted(self._audio_origin or 0.0)
            t0 = time.perf_counter()
            result = self.driver.hear(utterance)
            latency = event.latency_ms + (time.perf_counter() - t0) * 1e3
            self.summary.utterances += 1
            self._emit(result, utterance.text, latency)
            results.append(result)
        return results

    def _partial(self, utterance: Any) -> None:
        """The words so far of an utterance still being spoken (``speech.partial_every``):
        shown through ``on_turn`` as a ``partial`` turn; the agent hears only the final one,
        so it is not in the summary's turns."""
        if self.on_turn is not None and utterance.text:
            self.on_turn(
                SessionTurn(utterance.end, "partial", utterance.text, None, None, "", None, None)
            )

    def feed_frame(self, stamp: float, frame: np.ndarray) -> TurnResult | None:
        """One camera frame; None when the fps limit drops it."""
        self._advance(stamp)
        self.summary.frames_seen += 1
        if stamp - self._last_frame < 1.0 / self.fps - 1e-6:
            self.summary.frames_dropped += 1
            return None
        self._last_frame = stamp
        self.summary.frames_processed += 1
        if self.recorder is not None:
            self.recorder.frame(stamp, frame)
        # A gesture made while the person talks waits for the words that go with it (the
        # dialogue's pending rules): the transcriber is fed in timestamp order, so its voice
        # activity is the person's at this frame's time.
        speaking = bool(getattr(self._transcriber, "in_speech", False))
        # The frames are one camera's stream: tracked, and a gesture must persist (seconds of
        # the frames' own time) before it counts, as in ``teachbot perceive VIDEO``.
        stream = getattr(self.frames, "name", "") or "camera"
        result = self.driver.frame(frame, stamp, speaking=speaking, stream=stream)
        self._emit(result)
        return result

    def see(self, interaction: Interaction) -> TurnResult:
        """A detector's report (the demo's "show"), as if perception had found it."""
        self._advance(interaction.time)
        result = self.driver.see(interaction)
        self._emit(result)
        return result

    def tick(self, now: float) -> list[TurnResult]:
        """Let session time pass up to ``now`` (timeouts fire on a ``tick_interval`` grid)."""
        return self._advance(now)

    def finish(self) -> list[TurnResult]:
        """End of the streams: the utterance still being spoken is finished and heard."""
        if self._transcriber is None:
            return []
        return self._hear_all(self.transcriber.flush())

    def stop(self) -> None:
        """Ask :meth:`run` to end after the current step (from another thread)."""
        self._stop.set()

    def _advance(self, now: float) -> list[TurnResult]:
        # checked before anything is kept: a bad stamp once stored made every later call fail
        now = event_time(now)
        if self._first is None:
            self._first = now
            self._next_tick = now
        self._last = max(self._last, now)
        self.summary.duration = self._last - self._first
        results = []
        while self._next_tick is not None and self._next_tick <= now:
            result = self.driver.tick(self._next_tick)
            self._next_tick += self.tick_interval
            if result is not None:
                self._emit(result)
                results.append(result)
        return results

    def _emit(
        self, result: TurnResult, heard: str | None = None, latency: float | None = None
    ) -> None:
        if result.decisions:
            self.summary.results.append(result)
        text = result.text
        if text and self.speaker is not None:
            self.speaker.say(text)
        if result.event != "utterance" and not text:
            return
        parse = result.parse
        turn = SessionTurn(
            result.time,
            result.event,
            heard,
            str(parse.intent) if parse is not None else None,
            parse.label if parse is not None else None,
            text,
            result.answer,
            result.state,
            latency,
            result.errors,
        )
        self.summary.turns.append(turn)
        if self.on_turn is not None:
            self.on_turn(turn)

    # -- the loop ---------------------------------------------------------------------

    def run(self) -> SessionSummary:
        """Until every source has ended, :meth:`stop` or Ctrl-C; the memory is already on disk
        (the agent writes every change), so an interrupted session loses nothing learned."""
        sources: list[TimedSource[np.ndarray]] = [
            s for s in (self.audio, self.frames) if s is not None
        ]
        if not sources:
            raise SessionError("a session needs audio, frames or both")
        if self.audio is not None:
            _ = self.transcriber  # fail before any device starts
        kinds = ["audio" if s is self.audio else "frames" for s in sources]
        buffers: list[list[tuple[float, np.ndarray]]] = [[] for _ in sources]
        started: list[TimedSource[np.ndarray]] = []
        try:
            for source in sources:
                source.start()
                started.append(source)
            while not self._stop.is_set():
                safe = min(s.horizon() for s in sources)
                for source, buffer in zip(sources, buffers, strict=True):
                    # a file is read only up to a little past the slowest stream, so no
                    # buffer grows without bound; a device is always drained
                    if not source.finished() and source.horizon() <= safe + self.lookahead:
                        buffer.extend(source.poll())
                safe = min(s.horizon() for s in sources)
                worked = self._drain(kinds, buffers, safe)
                if all(s.finished() for s in sources) and not any(buffers):
                    break
                if not worked:
                    if np.isfinite(safe):
                        self._advance(safe)
                    time.sleep(self.idle_sleep)
        except KeyboardInterrupt:
            self.summary.interrupted = True
            return self._close(started, flush=False)
        except BaseException:
            self._close(started, flush=False)
            raise
        return self._close(started, flush=True)

    def _drain(
        self, kinds: list[str], buffers: list[list[tuple[float, np.ndarray]]], safe: float
    ) -> bool:
        """Process every buffered item up to ``safe`` in time order (audio first on ties)."""
        worked = False
        while True:
            best: tuple[float, int] | None = None
            for index, buffer in enumerate(buffers):
                if buffer and buffer[0][0] <= safe and (best is None or buffer[0][0] < best[0]):
                    best = (buffer[0][0], index)
            if best is None:
                return worked
            stamp, item = buffers[best[1]].pop(0)
            if kinds[best[1]] == "audio":
                self.feed_audio(stamp, item)
            else:
                self.feed_frame(stamp, item)
            worked = True

    def _close(self, started: list[TimedSource[np.ndarray]], flush: bool) -> SessionSummary:
        for source in started:
            with contextlib.suppress(Exception):
                source.close()
        try:
            if flush:
                self.finish()
                self._advance(self._last)
        finally:
            if isinstance(self.audio, MicrophoneSource):
                self.summary.audio_dropped = self.audio.dropped
            if self.recorder is not None:
                self.recorder.close(self.summary.as_dict(turns=False))
            if self._owns_transcriber and self._transcriber is not None:
                self._transcriber.close()
                self._transcriber = None
        return self.summary
