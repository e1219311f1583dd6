"""The endpointers on real synthesised speech (flite), and the doubt rule's name confidence.

The recogniser here only keeps the audio it was given: these tests are about where the
endpointer cuts, not about words."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from teachbot.perception.events import Word
from teachbot.perception.speech import (
    SAMPLE_RATE,
    StreamingTranscriber,
    Transcript,
    name_confidence,
    read_audio,
)

PHRASES = [
    "this is a stopwatch",
    "what is this",
    "this is my reading lamp",
    "is this a fork",
    "no it is a spoon",
    "yes",
]


class _KeepsAudio:
    """A recogniser that decodes nothing: each utterance's text is its sample count."""

    name = "keeps-audio"

    def setup(self) -> None:
        self.samples = 0

    def start(self) -> None:
        self.samples = 0

    def accept(self, samples: np.ndarray) -> Transcript | None:
        self.samples += samples.size
        return None

    def finish(self) -> Transcript:
        return Transcript(str(self.samples), (), self.name)

    def close(self) -> None:
        pass


def _recording(tmp_path: Path, phrases: list[str], gap: float = 1.2) -> np.ndarray:
    if not shutil.which("flite"):
        pytest.skip("needs flite (apt install flite)")
    parts = [np.zeros(SAMPLE_RATE // 2, np.int16)]
    for i, text in enumerate(phrases):
        out = tmp_path / f"p{i}.wav"
        subprocess.run(["flite", "-voice", "awb", "-t", text, "-o", str(out)], check=True)
        parts += [read_audio(out), np.zeros(int(gap * SAMPLE_RATE), np.int16)]
    return np.concatenate(parts)


def _white(audio: np.ndarray, snr_db: float) -> np.ndarray:
    signal = audio.astype(np.float64)
    voiced = np.abs(signal) > 0.05 * np.abs(signal).max()
    noise = np.random.default_rng(0).normal(0, 1, signal.size)
    noise *= np.sqrt(np.mean(signal[voiced] ** 2) / 10 ** (snr_db / 10))
    return np.clip(signal + noise, -32768, 32767).astype(np.int16)


def _utterances(audio: np.ndarray, endpointer: str) -> int:
    stream = StreamingTranscriber(_KeepsAudio(), trailing_silence=0.25, endpointer=endpointer)
    stream.setup()
    finals = [e for i in range(0, audio.size, 1600) for e in stream.feed(audio[i : i + 1600])]
    finals += list(stream.flush())
    return sum(e.final for e in finals)


@pytest.mark.parametrize("endpointer", ["webrtc", "silero"])
def test_a_long_recording_with_digital_silence_is_cut_at_every_pause(
    tmp_path: Path, endpointer: str
) -> None:
    """Two minutes of TTS phrases with exact-zero pauses: the WebRTC VAD came to call the
    zeros voiced after about a minute and merged neighbours (8 of 64 dev phrases)."""
    phrases = PHRASES * 8
    assert _utterances(_recording(tmp_path, phrases), endpointer) == len(phrases)


def test_silero_ends_utterances_in_white_noise_where_webrtc_does_not(tmp_path: Path) -> None:
    pytest.importorskip("onnxruntime", reason="the Silero VAD runs on onnxruntime")
    noisy = _white(_recording(tmp_path, PHRASES), 10)
    assert _utterances(noisy, "silero") == len(PHRASES)
    assert _utterances(noisy, "webrtc") < len(PHRASES)  # the measured limit it replaces


def test_a_click_is_not_an_utterance() -> None:
    click = np.zeros(SAMPLE_RATE, np.int16)
    click[8000:8160] = 12000  # 10 ms
    assert _utterances(click, "webrtc") == 0


def test_an_unknown_endpointer_is_refused() -> None:
    with pytest.raises(ValueError, match="endpointer"):
        StreamingTranscriber(_KeepsAudio(), endpointer="energy")


def _words(*pairs: tuple[str, float]) -> list[Word]:
    return [Word(w, i * 0.3, i * 0.3 + 0.2, c) for i, (w, c) in enumerate(pairs)]


def test_the_name_decides_not_this() -> None:
    words = _words(("this", 0.2), ("is", 0.99), ("a", 0.9), ("hole", 0.9), ("punch", 0.8))
    assert name_confidence(words, ["hole punch"]) == pytest.approx(0.72)  # 0.9 * 0.8
    assert name_confidence(words, [None]) is None  # no name: the caller judges all words
    assert name_confidence(words, ["stapler"]) is None  # not among the words: the same


def test_a_hyphenated_word_counts_once_and_the_worst_name_wins() -> None:
    words = _words(("a", 0.5), ("ping-pong", 0.9), ("paddle", 0.9), ("not", 1.0), ("cup", 0.4))
    assert name_confidence(words, ["ping pong paddle"]) == pytest.approx(0.81)
    assert name_confidence(words, ["ping pong paddle", "cup"]) == pytest.approx(0.4)
