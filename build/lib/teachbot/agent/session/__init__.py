"""Sessions: one :class:`~teachbot.agent.core.Agent` driven by a microphone and a camera, live or
replayed.

Two timestamped streams come in behind small Protocols (:class:`TimedSource`): audio chunks
(16 kHz mono int16) and RGB frames. :class:`Session` merges them in timestamp order, streams
the audio through the agent's recogniser (``agent.make_transcriber()``) and passes each final
utterance to ``agent.hear``, sends at most ``fps`` frames a second to ``agent.see_frame``
(MediaPipe takes ~90 ms a frame, so the rest are dropped, never queued), ticks the agent every
``tick_interval`` seconds, and speaks the replies through a non-blocking speaker whose
``hearing_gate`` keeps the robot from hearing itself.

Time is session time (seconds). Live sources stamp with ``time.monotonic()`` from the session's
start; file sources with their own clocks. A recorded folder (``--record DIR``) holds everything
:func:`open_recording` needs to replay the session through a fresh agent: ``audio.wav`` (what
the recogniser was fed), ``frames.csv`` plus lossless PNG frames (the frames perception saw),
``session.jsonl`` (the agent's log), ``memory_start.sqlite`` (the memory as the session found
it) and ``session.json`` (start time, sources, config).
"""

from teachbot.agent.session.loop import Session, SessionSummary, SessionTurn
from teachbot.agent.session.recording import (
    AUDIO_FILE,
    FRAMES_FILE,
    LOG_FILE,
    MEMORY_SNAPSHOT,
    SESSION_FILE,
    Recording,
    SessionRecorder,
    open_recording,
    recorded_frames,
)
from teachbot.agent.session.sources import ScriptedSource, SessionError, TimedSource

__all__ = [
    "AUDIO_FILE",
    "FRAMES_FILE",
    "LOG_FILE",
    "MEMORY_SNAPSHOT",
    "SESSION_FILE",
    "Recording",
    "ScriptedSource",
    "Session",
    "SessionError",
    "SessionRecorder",
    "SessionSummary",
    "SessionTurn",
    "TimedSource",
    "open_recording",
    "recorded_frames",
]
