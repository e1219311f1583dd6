"""Spoken replies: espeak-ng without blocking, and not hearing itself."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from teachbot.agent.voice import EspeakSpeaker, SilentSpeaker, VoiceError, make_speaker
from teachbot.perception.speech import read_audio


def test_silent_speaker_passes_audio_through() -> None:
    speaker = make_speaker("none")
    speaker.setup()
    chunk = np.ones(160, np.int16)
    speaker.say("hello")
    assert not speaker.speaking() and speaker.hearing_gate(chunk) is chunk
    assert isinstance(speaker, SilentSpeaker)


def test_unknown_engine() -> None:
    with pytest.raises(VoiceError, match="unknown tts engine"):
        make_speaker("festival")


def test_missing_espeak_names_the_fix(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(shutil, "which", lambda name: None)
    with pytest.raises(VoiceError, match="apt install espeak-ng"):
        EspeakSpeaker().setup()


def test_espeak_speaks_in_the_background_and_mutes_the_microphone(tmp_path: Path) -> None:
    if not shutil.which("espeak-ng"):
        pytest.skip("needs espeak-ng (apt install espeak-ng)")
    speaker = EspeakSpeaker(output=tmp_path, tail=0.2)
    speaker.setup()
    speaker.say("OK, this is an apple. I will remember it. " * 3)
    chunk = np.full(160, 1000, np.int16)
    assert speaker.speaking()  # say() returned while espeak-ng is still at work
    assert not speaker.hearing_gate(chunk).any()
    speaker.wait()
    wav = tmp_path / "reply_0001.wav"
    assert wav.is_file() and read_audio(wav).size > 16000  # over a second of speech
    speaker.say("   ")  # nothing to say: no new file
    speaker.wait()
    assert not (tmp_path / "reply_0002.wav").exists()
    speaker.close()
