"""Spoken replies: text-to-speech that never blocks the robot's loop, and a gate that keeps
the robot from hearing itself.

``tts: espeak`` speaks through Debian's ``espeak-ng`` in a child process (to the sound card,
or into one WAV file per reply when ``output`` is a folder: for recorded sessions and for
machines without a sound card); ``tts: none`` stays silent. While a reply is being spoken, and
for ``tail`` seconds after, :meth:`Speaker.hearing_gate` zeroes the microphone audio so the
recogniser does not take the robot's own words for the person's.
"""

from __future__ import annotations

import shutil
import subprocess
import time
from pathlib import Path
from typing import Protocol, runtime_checkable

import numpy as np

from teachbot.common import TeachbotError

__all__ = ["TTS_ENGINES", "EspeakSpeaker", "SilentSpeaker", "Speaker", "VoiceError", "make_speaker"]

TTS_ENGINES = ("espeak", "none")


class VoiceError(TeachbotError, RuntimeError):
    """A speech engine that cannot start (the message says what to install or configure)."""


@runtime_checkable
class Speaker(Protocol):
    """Says replies without blocking."""

    def setup(self) -> None: ...

    def say(self, text: str) -> None: ...

    def speaking(self) -> bool: ...

    def hearing_gate(self, samples: np.ndarray) -> np.ndarray: ...

    def close(self) -> None: ...


class SilentSpeaker:
    """``tts: none``."""

    def setup(self) -> None:
        return None

    def say(self, text: str) -> None:
        return None

    def speaking(self) -> bool:
        return False

    def hearing_gate(self, samples: np.ndarray) -> np.ndarray:
        return samples

    def close(self) -> None:
        return None


class EspeakSpeaker:
    """``tts: espeak``: one espeak-ng child process per reply; a new reply cuts the old one."""

    def __init__(
        self,
        voice: str = "en-us",
        words_per_minute: int = 160,
        output: str | Path | None = None,
        tail: float = 0.3,
    ) -> None:
        self.voice = voice
        self.words_per_minute = words_per_minute
        self.output = Path(output) if output is not None else None
        self.tail = tail
        self._process: subprocess.Popen[bytes] | None = None
        self._quiet_after = 0.0
        self._count = 0

    def setup(self) -> None:
        if shutil.which("espeak-ng") is None:
            raise VoiceError(
                "tts: espeak needs espeak-ng (apt install espeak-ng), or set tts: none"
            )
        if self.output is not None:
            self.output.mkdir(parents=True, exist_ok=True)

    def say(self, text: str) -> None:
        text = " ".join(text.split())
        if not text:
            return
        self._stop()
        command = ["espeak-ng", "-v", self.voice, "-s", str(self.words_per_minute)]
        if self.output is not None:
            self._count += 1
            command += ["-w", str(self.output / f"reply_{self._count:04d}.wav")]
        self._process = subprocess.Popen(
            [*command, "--", text], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
        )
        self._quiet_after = float("inf")

    def speaking(self) -> bool:
        if self._process is not None and self._process.poll() is not None:
            self._process = None
            self._quiet_after = time.monotonic() + self.tail
        return self._process is not None or time.monotonic() < self._quiet_after

    def hearing_gate(self, samples: np.ndarray) -> np.ndarray:
        """The microphone chunk, or silence of the same length while the robot speaks."""
        return np.zeros_like(samples) if self.speaking() else samples

    def wait(self, timeout: float = 10.0) -> None:
        """Block until the current reply is spoken (tests, and the end of a session)."""
        if self._process is not None:
            try:
                self._process.wait(timeout)
            except subprocess.TimeoutExpired:
                self._stop()

    def _stop(self) -> None:
        if self._process is not None and self._process.poll() is None:
            self._process.terminate()
            self._process.wait(2.0)
        self._process = None

    def close(self) -> None:
        self._stop()


def make_speaker(name: str, voice: str = "en-us", output: str | Path | None = None) -> Speaker:
    """A speaker by name (``tts`` in the config)."""
    if name == "espeak":
        return EspeakSpeaker(voice, output=output)
    if name == "none":
        return SilentSpeaker()
    raise VoiceError(f"unknown tts engine {name!r}; choose one of {', '.join(TTS_ENGINES)}")
