"""What a request brings to the service: bodies decoded and checked, the limits they are
checked against, the errors a refused request raises (nothing was changed), and where an
answer's time went (``Server-Timing``). Shared by the HTTP and Wyoming front ends."""

from __future__ import annotations

import contextlib
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from teachbot.common import TeachbotError

__all__ = [
    "MAX_AUDIO_SECONDS",
    "MAX_FRAME_PIXELS",
    "BadRequest",
    "NotFound",
    "ServiceError",
    "Timing",
    "check_text",
    "decode_image",
    "decode_wav",
]

#: Camera frames and object views larger than this are refused before decoding.
MAX_FRAME_PIXELS = 20_000_000
#: One utterance's audio (HTTP WAV body, Wyoming audio stream) may be this long.
MAX_AUDIO_SECONDS = 120.0


class ServiceError(TeachbotError, ValueError):
    """A request the service refuses; nothing was changed. ``status`` is the HTTP status."""

    status = 400


class BadRequest(ServiceError):
    """The body or parameters cannot be used."""


class NotFound(ServiceError):
    """No such object in the memory (or nothing to show yet)."""

    status = 404


@dataclass
class Timing:
    """Where a call's time went on the agent's thread: queued behind other turns, and its own
    turn (the HTTP answer's ``Server-Timing``, so a slow answer says which it was)."""

    wait_ms: float = 0.0
    run_ms: float = 0.0
    perceive_ms: float = 0.0
    """A frame's perception in its worker process (before its turn)."""
    decode_ms: float | None = None
    """A frame's body read and decoded (None: not a frame)."""

    def header(self) -> str:
        """The ``Server-Timing`` value: ``queue;dur=MS, agent;dur=MS``, after a frame's
        ``decode;dur=MS, perceive;dur=MS``."""
        parts = [("queue", self.wait_ms), ("agent", self.run_ms)]
        if self.decode_ms is not None:
            parts[:0] = [("decode", self.decode_ms), ("perceive", self.perceive_ms)]
        return ", ".join(f"{name};dur={ms:.2f}" for name, ms in parts)


def check_text(text: str, what: str = "the text") -> str:
    """``text`` if every character can be encoded; a lone surrogate (``"\\ud800"`` in JSON, a
    Wyoming transcript) is refused before a turn runs: it would be learned, then fail on the
    way out (UTF-8 cannot carry it), and a client that retried would teach twice."""
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as exc:
        raise BadRequest(
            f"{what} is not Unicode text (a lone surrogate at character {exc.start})"
        ) from None
    return text


def decode_image(data: bytes, max_pixels: int = MAX_FRAME_PIXELS) -> np.ndarray:
    """A PNG or JPEG body as RGB, through the one image loader (its size and format checks)."""
    from teachbot.perception.vision.images import ImageError, load_image

    if data.startswith(b"\x89PNG\r\n\x1a\n"):
        suffix = ".png"
    elif data.startswith(b"\xff\xd8"):
        suffix = ".jpg"
    else:
        raise BadRequest("the body is not a PNG or JPEG image")
    with _body_file(data, suffix) as path:
        try:
            return load_image(path, max_pixels=max_pixels)
        except ImageError as exc:
            raise BadRequest(str(exc).replace(str(path), "image body")) from None


def decode_wav(data: bytes, max_seconds: float = MAX_AUDIO_SECONDS) -> np.ndarray:
    """A WAV body as 16 kHz mono int16, through the one audio reader."""
    from teachbot.perception.speech import AudioError, read_audio

    if not (data.startswith(b"RIFF") and data[8:12] == b"WAVE"):
        raise BadRequest("the body is not a WAV file (RIFF/WAVE)")
    with _body_file(data, ".wav") as path:
        try:
            return read_audio(path, max_seconds=max_seconds)
        except AudioError as exc:
            raise BadRequest(str(exc).replace(str(path), "WAV body")) from None


@contextlib.contextmanager
def _body_file(data: bytes, suffix: str) -> Any:
    handle, name = tempfile.mkstemp(prefix="teachbot-body-", suffix=suffix)
    try:
        with os.fdopen(handle, "wb") as out:
            out.write(data)
        yield Path(name)
    finally:
        with contextlib.suppress(OSError):
            os.unlink(name)
