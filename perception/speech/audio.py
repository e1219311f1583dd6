"""Audio files and sample formats: everything inside is 16 kHz mono int16.

WAV headers are checked before anything is allocated: an absurd rate, a data chunk longer than
the file, or an odd data length is a one-line :class:`AudioError` naming the file.
"""

from __future__ import annotations

import io
import struct
import wave
from pathlib import Path

import numpy as np

from teachbot.common import TeachbotError

__all__ = [
    "MAX_FILE_SECONDS",
    "MAX_SAMPLE_RATE",
    "MIN_SAMPLE_RATE",
    "SAMPLE_RATE",
    "AudioError",
    "read_audio",
    "resample",
    "to_int16",
    "write_wav",
]

SAMPLE_RATE = 16_000
#: Longest audio file accepted in one piece (a longer one is an error, not an hour of work).
MAX_FILE_SECONDS = 600.0
#: Sample rates outside this range are a broken header, not audio (telephone 8 kHz .. 384 kHz).
MIN_SAMPLE_RATE = 1_000
MAX_SAMPLE_RATE = 384_000


class AudioError(TeachbotError, ValueError):
    """Audio that cannot be used, or an engine that cannot start; the message says why."""


def to_int16(samples: np.ndarray) -> np.ndarray:
    """int16 as is; float in [-1, 1] scaled; anything else refused."""
    if samples.dtype == np.int16:
        return samples
    if np.issubdtype(samples.dtype, np.floating):
        return (np.clip(samples, -1.0, 1.0) * 32767).astype(np.int16)
    raise AudioError(f"audio samples must be int16 or float, got {samples.dtype}")


#: The largest up or down factor resampled with a polyphase filter (44.1 kHz: 441); an odd
#: header rate with a larger reduced ratio goes through the FFT instead, whose cost does not
#: grow with the ratio (a 16 KB WAV claiming 383,999 Hz took 4-11 s, issue 27's fuzz).
_MAX_POLY_FACTOR = 1000


def resample(samples: np.ndarray, rate: int, target: int = SAMPLE_RATE) -> np.ndarray:
    """Mono int16 at ``rate`` -> mono int16 at ``target`` (scipy's polyphase filter)."""
    if rate == target:
        return samples
    from math import gcd

    from scipy.signal import resample_poly

    g = gcd(rate, target)
    up, down = target // g, rate // g
    if max(up, down) > _MAX_POLY_FACTOR:  # e.g. 383,999 Hz: a filter of millions of taps
        from scipy.signal import resample as resample_fft

        size = max(1, round(len(samples) * target / rate))
        out = resample_fft(samples.astype(np.float32), size)
    else:
        out = resample_poly(samples.astype(np.float32), up, down)
    return np.clip(out, -32768, 32767).astype(np.int16)


#: WAVE_FORMAT_EXTENSIBLE, and the PCM sub-format's first two GUID bytes (sox, Audacity and
#: most recorders write it for 24/32-bit or multichannel PCM; Python 3.11's wave reads only
#: the plain PCM tag, so such a file is read with its tag restated as plain PCM).
_EXTENSIBLE, _PCM = 0xFFFE, 1


def _scan_header(path: Path, size: int) -> tuple[int, int | None]:
    """One walk over the RIFF chunks up to ``data``: (the byte length the ``data`` chunk's
    header claims, 0 when not found; the offset of the ``fmt`` tag when it is an extensible
    PCM one, else None). Every chunk before ``data`` must fit in the file: a ``fmt`` chunk that
    claims 4 GB is a broken header, which wave.py would otherwise fail on with a bare
    RuntimeError."""
    extensible_at = None
    with path.open("rb") as handle:
        head = handle.read(12)
        if len(head) < 12 or head[:4] != b"RIFF" or head[8:12] != b"WAVE":
            return 0, None
        while True:
            chunk = handle.read(8)
            if len(chunk) < 8:
                return 0, extensible_at
            claimed = int.from_bytes(chunk[4:], "little")
            if chunk[:4] == b"data":
                return claimed, extensible_at
            if handle.tell() + claimed > size:
                name = chunk[:4].decode("latin-1")
                raise AudioError(
                    f"{path}: bad WAV header (a {name!r} chunk of {claimed} bytes in a "
                    f"{size}-byte file)"
                )
            if chunk[:4] == b"fmt ":
                fmt = handle.read(min(claimed, 26))
                handle.seek(-len(fmt), 1)
                if (
                    len(fmt) == 26
                    and int.from_bytes(fmt[:2], "little") == _EXTENSIBLE
                    and int.from_bytes(fmt[24:26], "little") == _PCM
                ):
                    extensible_at = handle.tell()
            handle.seek(claimed + (claimed & 1), 1)


def _as_plain_pcm(path: Path, tag_at: int) -> io.BytesIO:
    """The file with its extensible PCM ``fmt`` tag restated as plain PCM (an extensible
    float or compressed file is left as it is, and wave refuses it)."""
    data = bytearray(path.read_bytes())
    data[tag_at : tag_at + 2] = _PCM.to_bytes(2, "little")
    return io.BytesIO(bytes(data))


def read_audio(path: str | Path, max_seconds: float = MAX_FILE_SECONDS) -> np.ndarray:
    """A WAV file as 16 kHz mono int16 (any rate, channel count, 8/16/24/32-bit PCM)."""
    path = Path(path)
    if not path.is_file():
        raise AudioError(f"{path}: no such audio file")
    size = path.stat().st_size
    if size == 0:
        raise AudioError(f"{path}: empty file")
    try:
        claimed, tag_at = _scan_header(path, size)
        source = str(path) if tag_at is None else _as_plain_pcm(path, tag_at)
        with wave.open(source, "rb") as handle:
            channels, width, rate = (
                handle.getnchannels(),
                handle.getsampwidth(),
                handle.getframerate(),
            )
            if not MIN_SAMPLE_RATE <= rate <= MAX_SAMPLE_RATE or channels <= 0:
                raise AudioError(f"{path}: bad WAV header ({rate} Hz, {channels} channels)")
            if width not in (1, 2, 3, 4):
                raise AudioError(f"{path}: {8 * width}-bit samples are not supported")
            if claimed > size:
                raise AudioError(
                    f"{path}: bad WAV header (data chunk of {claimed} bytes in a {size}-byte file)"
                )
            frames = handle.getnframes()
            if frames / rate > max_seconds:
                raise AudioError(
                    f"{path}: {frames / rate:.0f} s of audio; longer than {max_seconds:.0f} s "
                    "(stream it instead)"
                )
            raw = handle.readframes(frames)
    except (wave.Error, EOFError, struct.error, RuntimeError) as exc:  # RuntimeError: wave's chunks
        raise AudioError(f"{path}: not a PCM WAV file ({exc})") from None
    except OSError as exc:
        raise AudioError(f"{path}: cannot read ({exc})") from None
    raw = raw[: len(raw) - len(raw) % (width * channels)]  # a torn last frame
    if width == 1:
        data = (np.frombuffer(raw, np.uint8).astype(np.int16) - 128) << 8
    elif width == 2:
        data = np.frombuffer(raw, "<i2")
    elif width == 3:
        bytes3 = np.frombuffer(raw, np.uint8).reshape(-1, 3)
        data = (bytes3[:, 2].astype(np.int8).astype(np.int32) << 8 | bytes3[:, 1]).astype(np.int16)
    else:
        data = (np.frombuffer(raw, "<i4") >> 16).astype(np.int16)
    if data.size == 0:
        raise AudioError(f"{path}: no audio samples")
    data = data.reshape(-1, channels)
    mono = data.mean(axis=1).astype(np.int16) if channels > 1 else data[:, 0]
    return resample(mono, rate)


def write_wav(path: str | Path, samples: np.ndarray, rate: int = SAMPLE_RATE) -> Path:
    """Mono int16 samples as a 16-bit PCM WAV file."""
    path = Path(path)
    with wave.open(str(path), "wb") as handle:
        handle.setnchannels(1)
        handle.setsampwidth(2)
        handle.setframerate(rate)
        handle.writeframes(to_int16(np.asarray(samples)).astype("<i2").tobytes())
    return path
