"""The engine registry: every recogniser by the name the config uses (``speech.asr``).

Each engine lives in its own module and imports its library (pocketsphinx, vosk,
faster_whisper) only in ``setup()``, so this registry is light and the config can read its
choices from it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from teachbot.perception.speech.audio import AudioError
from teachbot.perception.speech.base import SpeechRecognizer
from teachbot.perception.speech.engines.pocketsphinx import PocketSphinxRecognizer
from teachbot.perception.speech.engines.text import TextRecognizer
from teachbot.perception.speech.engines.vosk import VoskRecognizer
from teachbot.perception.speech.engines.whisper import WhisperOptions, WhisperRecognizer

__all__ = [
    "ASR_ENGINES",
    "DEFAULT_ENGINE",
    "ENGINES",
    "PocketSphinxRecognizer",
    "TextRecognizer",
    "VoskRecognizer",
    "WhisperOptions",
    "WhisperRecognizer",
    "make_recognizer",
]


def _pocketsphinx(model: str | None, grammar: Any, **options: Any) -> SpeechRecognizer:
    return PocketSphinxRecognizer(grammar=grammar, model=model)


def _vosk(model: str | None, grammar: Any, **options: Any) -> SpeechRecognizer:
    return VoskRecognizer(model, grammar)


def _whisper(model: str | None, grammar: Any, **options: Any) -> SpeechRecognizer:
    if grammar is not None:
        raise AudioError("the whisper engine takes no grammar (it is open-vocabulary)")
    sha256 = options.pop("sha256", None)
    cache = options.pop("cache", None)
    return WhisperRecognizer(model, WhisperOptions(**options), sha256=sha256, cache=cache)


def _text(model: str | None, grammar: Any, **options: Any) -> SpeechRecognizer:
    return TextRecognizer()


#: name -> factory(model, grammar, **engine options); the order is the config's choices.
ENGINES: dict[str, Callable[..., SpeechRecognizer]] = {
    "whisper": _whisper,
    "pocketsphinx": _pocketsphinx,
    "vosk": _vosk,
    "text": _text,
}
ASR_ENGINES = tuple(ENGINES)
DEFAULT_ENGINE = "whisper"


def make_recognizer(
    engine: str, model: str | None = None, grammar: Any = None, **options: Any
) -> SpeechRecognizer:
    """An engine by name (``asr`` in the config); ``options`` go to the whisper engine
    (:class:`WhisperOptions` fields, ``sha256``, and ``cache``: where a bundled model split
    over wheels is assembled)."""
    try:
        factory = ENGINES[engine]
    except KeyError:
        raise AudioError(
            f"unknown asr engine {engine!r}; choose one of {', '.join(ASR_ENGINES)}"
        ) from None
    return factory(model, grammar, **options)
