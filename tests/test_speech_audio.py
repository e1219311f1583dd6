"""WAV files with broken headers: each is a one-line AudioError naming the file, never a huge
allocation, a RuntimeError or a traceback (issue 10 item 6)."""

from __future__ import annotations

import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from teachbot.perception.speech import AudioError, read_audio


def wav_bytes(
    rate: int = 16000,
    channels: int = 1,
    bits: int = 16,
    data: bytes = b"\x00\x01" * 800,
    data_size: int | None = None,
    fmt_size: int = 16,
) -> bytes:
    block = channels * bits // 8
    fmt = struct.pack("<HHIIHH", 1, channels, rate, rate * block & 0xFFFFFFFF, block, bits)
    fmt = fmt[:fmt_size] if fmt_size < 16 else fmt
    size = len(data) if data_size is None else data_size
    body = b"WAVE" + b"fmt " + struct.pack("<I", fmt_size) + fmt
    body += b"data" + struct.pack("<I", size) + data
    return b"RIFF" + struct.pack("<I", len(body)) + body


@pytest.mark.parametrize(
    ("name", "content", "message"),
    [
        ("rate0.wav", wav_bytes(rate=0), "bad WAV header"),
        ("rate_absurd.wav", wav_bytes(rate=2_000_000_000), "bad WAV header"),
        ("rate_tiny.wav", wav_bytes(rate=3), "bad WAV header"),
        ("huge_data.wav", wav_bytes(data_size=0xFFFFFFF0), "data chunk of"),
        ("many_channels.wav", wav_bytes(channels=2000, data_size=0xFFFFFFF0), ""),
        ("bits64.wav", wav_bytes(bits=64), "64-bit samples"),
        ("short_fmt.wav", wav_bytes(fmt_size=6), ""),
        ("no_data.wav", wav_bytes(data=b""), "no audio samples"),
        ("truncated.wav", wav_bytes()[:30], ""),
    ],
)
def test_broken_headers_are_one_line_errors(
    tmp_path: Path, name: str, content: bytes, message: str
) -> None:
    path = tmp_path / name
    path.write_bytes(content)
    with pytest.raises(AudioError) as caught:
        read_audio(path)
    text = str(caught.value)
    assert str(path) in text and "\n" not in text and message in text


def test_an_odd_data_length_loses_only_the_torn_last_frame(tmp_path: Path) -> None:
    samples = (np.arange(1601) % 200 * 100).astype("<i2").tobytes()
    path = tmp_path / "odd.wav"
    path.write_bytes(wav_bytes(data=samples[:-1]))  # 3201 bytes: the last sample torn
    audio = read_audio(path)
    assert audio.size == 1600
    stereo = tmp_path / "odd_stereo.wav"
    stereo.write_bytes(wav_bytes(channels=2, data=samples[:-1]))
    assert read_audio(stereo).size == 800


def test_the_cli_says_one_line_for_a_broken_header(tmp_path: Path) -> None:
    path = tmp_path / "huge.wav"
    path.write_bytes(wav_bytes(data_size=0xFFFFFFF0))
    out = subprocess.run(
        [sys.executable, "-m", "teachbot", "transcribe", "--engine", "pocketsphinx", str(path)],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 2
    assert out.stderr.count("\n") == 1 and str(path) in out.stderr
    assert "Traceback" not in out.stderr


def _extensible_wav(path: Path, samples: np.ndarray, rate: int, subformat: int) -> None:
    """A WAVE_FORMAT_EXTENSIBLE file, as sox and most recorders write 24/32-bit PCM."""
    data = samples.astype("<i2").tobytes()
    guid = struct.pack("<H", subformat) + bytes.fromhex("000000001000800000aa00389b71")
    fmt = struct.pack("<HHIIHHHHI", 0xFFFE, 1, rate, rate * 2, 2, 16, 22, 16, 4) + guid
    body = b"WAVE" + b"fmt " + struct.pack("<I", len(fmt)) + fmt
    body += b"data" + struct.pack("<I", len(data)) + data
    path.write_bytes(b"RIFF" + struct.pack("<I", len(body)) + body)


def test_an_extensible_pcm_wav_is_read_and_an_extensible_float_one_refused(tmp_path: Path) -> None:
    tone = (8000 * np.sin(np.arange(16000) / 5.0)).astype(np.int16)
    _extensible_wav(tmp_path / "pcm.wav", tone, 16000, subformat=1)
    assert np.array_equal(read_audio(tmp_path / "pcm.wav"), tone)
    _extensible_wav(tmp_path / "float.wav", tone, 16000, subformat=3)
    with pytest.raises(AudioError, match="not a PCM WAV"):
        read_audio(tmp_path / "float.wav")
