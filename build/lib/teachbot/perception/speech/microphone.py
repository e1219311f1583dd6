"""Audio sources for a session: the microphone (sounddevice), and a WAV file as timed chunks.

Both give ``(time, 16 kHz mono int16 chunk)`` pairs; the microphone's callback fills a bounded
queue so a slow loop drops the oldest audio instead of blocking the device.
"""

from __future__ import annotations

import contextlib
import queue
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np

from teachbot.common import TeachbotError
from teachbot.perception.speech import SAMPLE_RATE

__all__ = [
    "CHUNK_SECONDS",
    "MicrophoneError",
    "MicrophoneSource",
    "check_microphone",
    "open_microphone",
    "wav_chunks",
]

#: Seconds of audio per chunk.
CHUNK_SECONDS = 0.1
#: A recorded session's audio may be this long (``read_audio`` refuses over 10 min by default).
RECORDING_MAX_SECONDS = 8 * 3600.0


class MicrophoneError(TeachbotError, RuntimeError):
    """No usable microphone (the message names what to install or configure)."""


_NO_PORTAUDIO = "PortAudio comes from apt libportaudio2"


def _import_sounddevice() -> Any:
    try:
        import sounddevice
    except (ImportError, OSError) as exc:
        raise MicrophoneError(
            f"no microphone: sounddevice cannot load ({exc}; {_NO_PORTAUDIO}, "
            "pip install sounddevice)"
        ) from None
    return sounddevice


def check_microphone(device: str | int | None) -> Any:
    """The sounddevice input device to use, or MicrophoneError naming what to configure."""
    sd = _import_sounddevice()
    where = "set session.microphone in the config"
    try:
        devices = sd.query_devices()
    except Exception as exc:  # sounddevice raises PortAudioError (an Exception) for no host
        raise MicrophoneError(
            f"no microphone: sounddevice finds no audio device ({exc}; {where}; {_NO_PORTAUDIO})"
        ) from None
    inputs = [d for d in devices if int(d.get("max_input_channels", 0)) > 0]
    if not inputs:
        raise MicrophoneError(
            f"no microphone: sounddevice finds no input device ({where}; {_NO_PORTAUDIO})"
        )
    if device is None:
        try:
            sd.query_devices(kind="input")
        except Exception:
            raise MicrophoneError(
                f"no microphone: there is no default input device ({where} to one of: "
                + ", ".join(str(d["name"]) for d in inputs[:5])
                + ")"
            ) from None
        return None
    try:
        info = sd.query_devices(device, kind="input")
    except Exception:
        raise MicrophoneError(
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
        raise MicrophoneError(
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
            from teachbot.perception.speech import resample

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


def open_microphone(device: str | int | None) -> MicrophoneSource:
    """A microphone source (not started); MicrophoneError at once when there is none."""
    check_microphone(device)
    return MicrophoneSource(device)


def wav_chunks(
    path: str | Path, start: float = 0.0, chunk_seconds: float = CHUNK_SECONDS
) -> Iterator[tuple[float, np.ndarray]]:
    """A WAV file (any rate or channel count, read by ``read_audio``) as timed 16 kHz chunks."""
    from teachbot.perception.speech import read_audio

    audio = read_audio(path, max_seconds=RECORDING_MAX_SECONDS)
    step = max(1, round(chunk_seconds * SAMPLE_RATE))
    for i in range(0, audio.size, step):
        yield start + i / SAMPLE_RATE, audio[i : i + step]
