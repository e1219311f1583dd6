"""A recorded session: the writer (``teachbot live --record DIR``) and the reader (``replay``).

The folder holds everything a replay needs: ``audio.wav`` (what the recogniser was fed),
``frames.csv`` plus lossless PNG frames (what perception saw), ``session.jsonl`` (the agent's
log), ``memory_start.sqlite`` (the memory as the session found it) and ``session.json``.
"""

from __future__ import annotations

import contextlib
import csv
import json
import os
import sqlite3
import time
import wave
from collections.abc import Iterator
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from teachbot.agent.config import TeachbotConfig, build_section
from teachbot.agent.session.sources import ScriptedSource, SessionError
from teachbot.perception.speech import SAMPLE_RATE
from teachbot.perception.speech.microphone import wav_chunks

__all__ = [
    "AUDIO_FILE",
    "FRAMES_FILE",
    "LOG_FILE",
    "MEMORY_SNAPSHOT",
    "SESSION_FILE",
    "Recording",
    "SessionRecorder",
    "open_recording",
    "recorded_frames",
]

SESSION_FILE = "session.json"
AUDIO_FILE = "audio.wav"
FRAMES_FILE = "frames.csv"
FRAMES_DIR = "frames"
LOG_FILE = "session.jsonl"
MEMORY_SNAPSHOT = "memory_start.sqlite"
RECORDING_VERSION = 1
CHUNK_SECONDS = 0.1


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
        from teachbot.memory.pg_connection import redact  # a server URL's password stays out

        self.meta["memory"] = redact(str(memory_path)) if memory_path is not None else None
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

    def close(self, summary: dict[str, Any] | None = None) -> None:
        if self._wav is not None:
            self._wav.close()
            self._wav = None
        if self._frames is not None:
            self._frames.close()
            self._frames = None
        if summary is not None:
            self.meta["summary"] = summary  # SessionSummary.as_dict(turns=False)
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


def recorded_frames(folder: str | Path) -> Iterator[tuple[float, np.ndarray]]:
    """The frames of a recorded session: ``frames.csv`` (time,file) and its PNGs."""
    from teachbot.perception.vision.images import ImageError, load_image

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
