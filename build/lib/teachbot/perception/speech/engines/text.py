"""The ``text`` engine: typed input for scripted use; it refuses audio."""

from __future__ import annotations

import numpy as np

from teachbot.perception.speech.audio import AudioError
from teachbot.perception.speech.base import Transcript

__all__ = ["TextRecognizer"]


class TextRecognizer:
    """The ``text`` engine: typed input only."""

    name = "text"

    def setup(self) -> None:
        return None

    def start(self) -> None:
        return None

    def accept(self, samples: np.ndarray) -> Transcript | None:
        raise AudioError("the text engine takes typed input, not audio (asr: whisper)")

    def finish(self) -> Transcript:
        return Transcript("", (), self.name)

    def close(self) -> None:
        return None
