"""Sessions: one :class:`~agent.core.Agent` driven by a microphone and a camera, live or replayed.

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

from __future__ import annotations

import contextlib
import csv
import json
import os
import queue
import sqlite3
import sys
import threading
import time
import wave
from collections.abc import Callable, Iterable, Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Generic, Protocol, TypeVar, runtime_checkable

import numpy as np

from agent.config import TeachbotConfig, build_section
from agent.core import Agent, TurnResult
from memory.errors import TeachbotError
from perception.events import Interaction
from perception.speech import SAMPLE_RATE

__all__ = [
    "AUDIO_FILE",
    "FRAMES_FILE",
    "LOG_FILE",
    "MEMORY_SNAPSHOT",
    "SESSION_FILE",
    "CameraSource",
    "MicrophoneSource",
    "Recording",
    "ScriptedSource",
    "Session",
    "SessionError",
    "SessionRecorder",
    "SessionSummary",
    "SessionTurn",
    "TimedSource",
    "open_camera",
    "open_microphone",
    "open_recording",
    "recorded_frames",
    "video_frames",
    "wav_chunks",
]

SESSION_FILE = "session.json"
AUDIO_FILE = "audio.wav"
FRAMES_FILE = "frames.csv"
FRAMES_DIR = "frames"
LOG_FILE = "session.jsonl"
MEMORY_SNAPSHOT = "memory_start.sqlite"
RECORDING_VERSION = 1
CHUNK_SECONDS = 0.1

T = TypeVar("T")


class SessionError(TeachbotError, RuntimeError):
    """A session that cannot start: a missing device, a bad recording (the message says what
    to configure)."""


# -- sources ------------------------------------------------------------------------------


@runtime_checkable
class TimedSource(Protocol[T]):
    """A stream of ``(session time, item)`` in time order that never blocks."""

    def start(self) -> None:
        """Open the device or file."""

    def poll(self) -> list[tuple[float, T]]:
        """What has arrived since the last poll, oldest first (may be empty)."""

    def horizon(self) -> float:
        """No item older than this will arrive any more (``inf`` once finished)."""

    def finished(self) -> bool:
        """True when the stream has ended (a file played out, a device closed)."""

    def close(self) -> None: ...


class ScriptedSource(Generic[T]):
    """Plays a sequence of ``(time, item)``: files being replayed, and test doubles.

    Each poll hands over the next ``batch`` items, so a replay runs as fast as the agent can
    go; times must not decrease (a ValueError says where they do)."""

    def __init__(self, items: Iterable[tuple[float, T]], batch: int = 1, name: str = "") -> None:
        if batch < 1:
            raise ValueError(f"batch must be at least 1, got {batch}")
        self.name = name
        self._items: Iterator[tuple[float, T]] = iter(items)
        self._batch = batch
        self._last = -float("inf")
        self._done = False

    def start(self) -> None:
        return None

    def poll(self) -> list[tuple[float, T]]:
        out: list[tuple[float, T]] = []
        while not self._done and len(out) < self._batch:
            try:
                stamp, item = next(self._items)
            except StopIteration:
                self._done = True
                break
            stamp = float(stamp)
            if stamp < self._last:
                raise ValueError(
                    f"{self.name or 'source'}: time goes back from {self._last:.3f} to {stamp:.3f}"
                )
            self._last = stamp
            out.append((stamp, item))
        return out

    def horizon(self) -> float:
        return float("inf") if self._done else self._last

    def finished(self) -> bool:
        return self._done

    def close(self) -> None:
        close = getattr(self._items, "close", None)
        if close is not None:
            close()
        self._done = True


#: A recorded session's audio may be this long (``read_audio`` refuses over 10 min by default).
RECORDING_MAX_SECONDS = 8 * 3600.0
#: How much older than "now" a camera frame not yet polled can be (one read at 30 fps).
CAMERA_READ_LAG = 0.05


def wav_chunks(
    path: str | Path, start: float = 0.0, chunk_seconds: float = CHUNK_SECONDS
) -> Iterator[tuple[float, np.ndarray]]:
    """A WAV file (any rate or channel count, read by ``read_audio``) as timed 16 kHz chunks."""
    from perception.speech import read_audio

    audio = read_audio(path, max_seconds=RECORDING_MAX_SECONDS)
    step = max(1, round(chunk_seconds * SAMPLE_RATE))
    for i in range(0, audio.size, step):
        yield start + i / SAMPLE_RATE, audio[i : i + step]


def video_frames(path: str | Path, start: float = 0.0) -> Iterator[tuple[float, np.ndarray]]:
    """A video file's RGB frames on its own clock (``perception.vision.frames.read_frames``)."""
    from perception.vision.frames import read_frames

    for frame in read_frames(path):
        yield start + frame.time, frame.image


def recorded_frames(folder: str | Path) -> Iterator[tuple[float, np.ndarray]]:
    """The frames of a recorded session: ``frames.csv`` (time,file) and its PNGs."""
    from perception.vision.images import ImageError, load_image

    folder = Path(folder)
    index = folder / FRAMES_FILE
    with index.open(encoding="utf-8", newline="") as handle:
        for number, row in enumerate(csv.DictReader(handle), 2):
            try:
                stamp, name = float(row["time"]), row["file"]
            except (KeyError, TypeError, ValueError):
                raise SessionError(f"{index}:{number}: expected time,file") from None
            try:
                image = load_image(folder / name)
            except ImageError as exc:
                raise SessionError(f"{index}:{number}: {exc}") from None
            yield stamp, image


# -- live devices -------------------------------------------------------------------------

_NO_PORTAUDIO = "PortAudio comes from apt libportaudio2"


def _import_sounddevice() -> Any:
    try:
        import sounddevice
    except (ImportError, OSError) as exc:
        raise SessionError(
            f"no microphone: sounddevice cannot load ({exc}; {_NO_PORTAUDIO}, "
            "pip install sounddevice)"
        ) from None
    return sounddevice


def check_microphone(device: str | int | None) -> Any:
    """The sounddevice input device to use, or SessionError naming what to configure."""
    sd = _import_sounddevice()
    where = "set session.microphone in the config"
    try:
        devices = sd.query_devices()
    except Exception as exc:  # sounddevice raises PortAudioError (an Exception) for no host
        raise SessionError(
            f"no microphone: sounddevice finds no audio device ({exc}; {where}; {_NO_PORTAUDIO})"
        ) from None
    inputs = [d for d in devices if int(d.get("max_input_channels", 0)) > 0]
    if not inputs:
        raise SessionError(
            f"no microphone: sounddevice finds no input device ({where}; {_NO_PORTAUDIO})"
        )
    if device is None:
        try:
            sd.query_devices(kind="input")
        except Exception:
            raise SessionError(
                f"no microphone: there is no default input device ({where} to one of: "
                + ", ".join(str(d["name"]) for d in inputs[:5])
                + ")"
            ) from None
        return None
    try:
        info = sd.query_devices(device, kind="input")
    except Exception:
        raise SessionError(
            f"no microphone {device!r}: not an input device (session.microphone; inputs: "
            + ", ".join(str(d["name"]) for d in inputs[:5])
            + ")"
        ) from None
    return info.get("index", device) if isinstance(info, dict) else device


class MicrophoneSource:
    """``sounddevice.InputStream`` at 16 kHz mono; its callback fills a bounded queue (the
    oldest chunk goes when the loop falls behind, counted in ``dropped``)."""

    def __init__(
        self,
        device: str | int | None = None,
        clock: Callable[[], float] = time.monotonic,
        chunk_seconds: float = CHUNK_SECONDS,
        max_queue: int = 100,
    ) -> None:
        self.device = device
        self.clock = clock
        self.blocksize = int(chunk_seconds * SAMPLE_RATE)
        self.dropped = 0
        self._queue: queue.Queue[tuple[float, np.ndarray]] = queue.Queue(max_queue)
        self._stream: Any = None
        self._origin: float | None = None
        self._samples = 0
        self._last_end = 0.0
        self.rate = SAMPLE_RATE

    def start(self) -> None:
        sd = _import_sounddevice()
        device = check_microphone(self.device)
        error: Exception | None = None
        # 16 kHz where the device (or PortAudio's ALSA plug) converts; else its own rate,
        # resampled here
        native = int(sd.query_devices(device, kind="input")["default_samplerate"] or 0)
        for rate in dict.fromkeys((SAMPLE_RATE, native)):
            if rate <= 0:
                continue
            try:
                self.rate = rate
                self._stream = sd.InputStream(
                    samplerate=rate,
                    channels=1,
                    dtype="int16",
                    blocksize=int(self.blocksize * rate / SAMPLE_RATE),
                    device=device,
                    callback=self._callback,
                )
                self._stream.start()
                return
            except Exception as exc:
                error = exc
        raise SessionError(
            f"no microphone: cannot open input {device!r} ({error}; "
            "set session.microphone in the config)"
        )

    def _callback(self, data: np.ndarray, frames: int, when: Any, status: Any) -> None:
        if self._origin is None:
            self._origin = self.clock() - frames / self.rate
        stamp = self._origin + self._samples / self.rate
        self._samples += frames
        item = (stamp, data[:, 0].copy())
        try:
            self._queue.put_nowait(item)
        except queue.Full:
            with contextlib.suppress(queue.Empty):
                self._queue.get_nowait()
                self.dropped += 1
            with contextlib.suppress(queue.Full):
                self._queue.put_nowait(item)

    def poll(self) -> list[tuple[float, np.ndarray]]:
        out = []
        while True:
            try:
                out.append(self._queue.get_nowait())
            except queue.Empty:
                break
        if out:
            self._last_end = out[-1][0] + out[-1][1].size / self.rate
        if self.rate != SAMPLE_RATE:
            from perception.speech import resample

            out = [(stamp, resample(chunk, self.rate)) for stamp, chunk in out]
        return out

    def horizon(self) -> float:
        # a chunk is at most a block plus the callback's delay late
        return max(self._last_end, self.clock() - 0.3)

    def finished(self) -> bool:
        return False

    def close(self) -> None:
        if self._stream is not None:
            with contextlib.suppress(Exception):
                self._stream.stop()
                self._stream.close()
            self._stream = None


def camera_target(camera: int | str) -> int | str:
    """``session.camera`` as cv2.VideoCapture wants it: 0, ``camera:2``, ``"2"`` -> an index,
    anything else a path (a device node or a video file played as a camera)."""
    if isinstance(camera, int):
        return camera
    text = camera.strip()
    if text.startswith("camera:"):
        text = text.split(":", 1)[1]
        if not text.isdigit():
            raise SessionError(f"session.camera: {camera!r}: a camera is camera:N (N a number)")
    return int(text) if text.isdigit() else text


class CameraSource:
    """cv2.VideoCapture read in a thread that keeps only the latest frame: the session takes
    the newest one when it is ready, so frames are dropped, never queued."""

    def __init__(
        self,
        camera: int | str = 0,
        clock: Callable[[], float] = time.monotonic,
        opened: tuple[Any, float] | None = None,
    ) -> None:
        """``opened``: what :func:`open_camera` returned, when the caller checked the camera
        before starting anything else."""
        self.camera = camera
        self.clock = clock
        self.captured = 0
        self._opened = opened
        self._capture: Any = None
        self._latest: tuple[float, np.ndarray] | None = None
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._ended = False
        self._pace = 0.0

    def start(self) -> None:
        self._capture, self._pace = self._opened or open_camera(self.camera)
        self._opened = None
        self._thread = threading.Thread(target=self._run, name="teachbot-camera", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        import cv2

        while not self._stop.is_set():
            ok, bgr = self._capture.read()
            stamp = self.clock()
            if not ok or bgr is None:
                self._ended = True
                return
            rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
            with self._lock:
                self._latest = (stamp, rgb)
                self.captured += 1
            if self._pace:
                time.sleep(self._pace)  # a video file played as a camera: at its own rate

    def poll(self) -> list[tuple[float, np.ndarray]]:
        with self._lock:
            latest, self._latest = self._latest, None
        return [latest] if latest is not None else []

    def horizon(self) -> float:
        # Frames are stamped when read, so a later frame is at most one read (~33 ms) older
        # than now; a larger margin would hold every utterance back by it.
        return float("inf") if self.finished() else self.clock() - CAMERA_READ_LAG

    def finished(self) -> bool:
        return self._ended and self._latest is None

    def close(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(2.0)
            self._thread = None
        if self._opened is not None:
            self._opened[0].release()
            self._opened = None
        if self._capture is not None:
            self._capture.release()
            self._capture = None


def open_camera(camera: int | str) -> tuple[Any, float]:
    """An opened cv2.VideoCapture and the pause between reads (0 for a device, 1/fps for a
    video file standing in for one), or SessionError naming what to configure."""
    import cv2

    target = camera_target(camera)
    hint = "set session.camera in the config, or run with --no-camera"
    if isinstance(target, int) and sys.platform.startswith("linux"):
        if not Path(f"/dev/video{target}").exists():
            raise SessionError(f"no camera: /dev/video{target} does not exist ({hint})")
    elif isinstance(target, str) and not Path(target).exists():
        raise SessionError(f"no camera: {target} does not exist ({hint})")
    level = cv2.utils.logging.getLogLevel()
    cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_SILENT)
    try:
        capture = cv2.VideoCapture(target)
        opened = capture.isOpened()
    finally:
        cv2.utils.logging.setLogLevel(level)
    if not opened:
        capture.release()
        raise SessionError(f"no camera: OpenCV cannot open camera {camera!r} ({hint})")
    pace = 0.0
    if isinstance(target, str) and not target.startswith("/dev/"):
        fps = capture.get(cv2.CAP_PROP_FPS) or 30.0
        pace = 1.0 / fps
    return capture, pace


def open_microphone(device: str | int | None) -> MicrophoneSource:
    """A microphone source (not started); SessionError at once when there is none."""
    check_microphone(device)
    return MicrophoneSource(device)


# -- recording ----------------------------------------------------------------------------


class SessionRecorder:
    """Writes a session folder that :func:`open_recording` replays."""

    def __init__(self, folder: str | Path) -> None:
        self.folder = Path(folder)
        if self.folder.exists() and not self.folder.is_dir():
            raise SessionError(f"--record {folder}: not a folder")
        if (self.folder / SESSION_FILE).exists():
            raise SessionError(
                f"--record {folder}: already holds a recorded session (pick a new folder)"
            )
        self.folder.mkdir(parents=True, exist_ok=True)
        self.log_path = self.folder / LOG_FILE
        self.meta: dict[str, Any] = {
            "version": RECORDING_VERSION,
            "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
            "wall_time": time.time(),
        }
        self._wav: wave.Wave_write | None = None
        self._frames: Any = None
        self._frames_csv: Any = None
        self._frame_count = 0

    def snapshot_memory(self, memory_path: Path | None) -> None:
        """Copy the memory as the session finds it (before the agent opens it)."""
        self.meta["memory"] = str(memory_path) if memory_path is not None else None
        if memory_path is None or not memory_path.is_file() or memory_path.stat().st_size == 0:
            self.meta["memory_start"] = None
            return
        target = self.folder / MEMORY_SNAPSHOT
        source = sqlite3.connect(f"file:{memory_path}?mode=ro", uri=True)
        try:
            with contextlib.closing(sqlite3.connect(target)) as copy:
                source.backup(copy)
        finally:
            source.close()
        self.meta["memory_start"] = MEMORY_SNAPSHOT

    def start(
        self,
        config: TeachbotConfig,
        config_path: str | None,
        sources: dict[str, str | None],
        fps: float,
    ) -> None:
        self.meta.update(
            config_path=str(Path(config_path).resolve()) if config_path else None,
            config=asdict(config),
            sources=sources,
            fps=fps,
            audio=None,
            audio_start=None,
            frames=None,
        )
        self._write_meta()

    def audio(self, stamp: float, samples: np.ndarray) -> None:
        """What the recogniser is fed, from its first chunk on (the file's time 0)."""
        if self._wav is None:
            self._wav = wave.open(str(self.folder / AUDIO_FILE), "wb")  # noqa: SIM115
            self._wav.setnchannels(1)
            self._wav.setsampwidth(2)
            self._wav.setframerate(SAMPLE_RATE)
            self.meta.update(audio=AUDIO_FILE, audio_start=stamp)
            self._write_meta()
        self._wav.writeframes(np.asarray(samples, "<i2").tobytes())

    def frame(self, stamp: float, image: np.ndarray) -> None:
        """A frame perception saw, as a lossless PNG (replay reproduces its decisions)."""
        import cv2

        if self._frames_csv is None:
            (self.folder / FRAMES_DIR).mkdir(exist_ok=True)
            self._frames = (self.folder / FRAMES_FILE).open("w", encoding="utf-8", newline="")
            self._frames_csv = csv.writer(self._frames)
            self._frames_csv.writerow(["time", "file"])
            self.meta["frames"] = FRAMES_FILE
            self._write_meta()
        self._frame_count += 1
        name = f"{FRAMES_DIR}/{self._frame_count:06d}.png"
        if not cv2.imwrite(str(self.folder / name), cv2.cvtColor(image, cv2.COLOR_RGB2BGR)):
            raise SessionError(f"{self.folder / name}: cannot write the frame")
        self._frames_csv.writerow([repr(float(stamp)), name])
        self._frames.flush()

    def close(self, summary: SessionSummary | None = None) -> None:
        if self._wav is not None:
            self._wav.close()
            self._wav = None
        if self._frames is not None:
            self._frames.close()
            self._frames = None
        if summary is not None:
            self.meta["summary"] = summary.as_dict(turns=False)
        self.meta["ended"] = time.strftime("%Y-%m-%dT%H:%M:%S%z")
        self._write_meta()

    def _write_meta(self) -> None:
        path = self.folder / SESSION_FILE
        tmp = path.with_suffix(".tmp")
        tmp.write_text(json.dumps(self.meta, indent=1, default=str) + "\n", encoding="utf-8")
        os.replace(tmp, path)


_Timed = ScriptedSource[np.ndarray]


@dataclass(frozen=True)
class Recording:
    """A recorded session folder, read back."""

    folder: Path
    """The folder."""
    config: TeachbotConfig
    """The config the session ran with."""
    audio: Path | None
    """``audio.wav``, if the session had a microphone."""
    audio_start: float
    """Session time of the audio's first sample."""
    frames: bool
    """Whether the session recorded frames."""
    memory_start: Path | None
    """The memory as the session found it (None: it started empty)."""
    fps: float
    """The session's frame rate limit (the recorded frames all pass it again)."""
    meta: dict[str, Any]
    """All of ``session.json``."""

    def sources(
        self,
    ) -> tuple[ScriptedSource[np.ndarray] | None, ScriptedSource[np.ndarray] | None]:
        audio = (
            ScriptedSource(wav_chunks(self.audio, self.audio_start), name=str(self.audio))
            if self.audio is not None
            else None
        )
        frames = (
            ScriptedSource(recorded_frames(self.folder), name=str(self.folder / FRAMES_FILE))
            if self.frames
            else None
        )
        return audio, frames


def open_recording(folder: str | Path) -> Recording:
    """Read a folder written by ``--record``; SessionError says what is wrong with it."""
    folder = Path(folder)
    meta_path = folder / SESSION_FILE
    if not folder.is_dir():
        raise SessionError(f"{folder}: no such session folder")
    if not meta_path.is_file():
        raise SessionError(f"{folder}: not a recorded session (no {SESSION_FILE})")
    try:
        meta = json.loads(meta_path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise SessionError(f"{meta_path}: cannot read ({exc})") from None
    if not isinstance(meta, dict) or meta.get("version") != RECORDING_VERSION:
        raise SessionError(f"{meta_path}: not a version {RECORDING_VERSION} session file")
    config = build_section(TeachbotConfig, meta.get("config") or {}, str(meta_path))
    audio = folder / meta["audio"] if meta.get("audio") else None
    if audio is not None and not audio.is_file():
        raise SessionError(f"{folder}: {meta['audio']} is missing")
    frames = bool(meta.get("frames"))
    if frames and not (folder / FRAMES_FILE).is_file():
        raise SessionError(f"{folder}: {FRAMES_FILE} is missing")
    if audio is None and not frames:
        raise SessionError(f"{folder}: the session recorded neither audio nor frames")
    snapshot = folder / meta["memory_start"] if meta.get("memory_start") else None
    if snapshot is not None and not snapshot.is_file():
        raise SessionError(f"{folder}: {meta['memory_start']} is missing")
    return Recording(
        folder,
        config,
        audio,
        float(meta.get("audio_start") or 0.0),
        frames,
        snapshot,
        float(meta.get("fps") or 5.0),
        meta,
    )


# -- the loop -----------------------------------------------------------------------------


@dataclass(frozen=True)
class SessionTurn:
    """One line of a session's output: an utterance heard, or something the robot said."""

    time: float
    """Session time (seconds)."""
    event: str
    """``utterance``, ``interaction`` or ``tick``."""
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
            from perception.speech import TextRecognizer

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
            raise ValueError(f"audio chunks are mono (1-d), got shape {samples.shape}")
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
                continue
            utterance = event.utterance.shifted(self._audio_origin or 0.0)
            t0 = time.perf_counter()
            result = self.agent.hear(utterance)
            latency = event.latency_ms + (time.perf_counter() - t0) * 1e3
            self.summary.utterances += 1
            self._emit(result, utterance.text, latency)
            results.append(result)
        return results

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
        result = self.agent.see_frame(frame, stamp)
        self._emit(result)
        return result

    def see(self, interaction: Interaction) -> TurnResult:
        """A detector's report (the demo's "show"), as if perception had found it."""
        self._advance(interaction.time)
        result = self.agent.see(interaction)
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
        if self._first is None:
            self._first = now
            self._next_tick = now
        self._last = max(self._last, now)
        self.summary.duration = self._last - self._first
        results = []
        while self._next_tick is not None and self._next_tick <= now:
            result = self.agent.tick(self._next_tick)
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
                self.recorder.close(self.summary)
            if self._owns_transcriber and self._transcriber is not None:
                self._transcriber.close()
                self._transcriber = None
        return self.summary
