"""Spoken teaching phrases through the real ASR: WER, command acceptance, new-name match.

    python benchmarks/speech_phrases.py [--engine pocketsphinx] [--phrases 24]

Speech is synthesised by Debian's espeak-ng (en-us) and flite (voices slt, rms, awb, kal), then
mixed with white noise at 20 dB and 10 dB SNR (and clean), resampled to 16 kHz and decoded.
Command acceptance = intent and label both right after `dialogue` parses the transcript;
new-name exact match = the taught name comes out exactly (teach phrases only; the names are
not in any grammar). Prints a markdown table; needs espeak-ng and flite.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from dialogue.understanding import parse  # noqa: E402
from perception.speech import make_recognizer, read_audio, transcribe, word_errors  # noqa: E402

PHRASES = [
    ("this is an apple", "teach", "apple"),
    ("what is this", "query", None),
    ("this is my coffee mug", "teach", "coffee mug"),
    ("is this a banana", "verify", "banana"),
    ("no it is a pear", "correct", "pear"),
    ("yes", "confirm", None),
    ("this is a stapler", "teach", "stapler"),
    ("forget the apple", "forget", "apple"),
    ("what do you know", "list", None),
    ("this is a water bottle", "teach", "water bottle"),
    ("these are my glasses", "teach", "glasses"),
    ("this is a remote control", "teach", "remote control"),
    ("what am i holding", "query", None),
    ("no", "deny", None),
    ("this is a toy car", "teach", "toy car"),
    ("this is a pencil", "teach", "pencil"),
    ("i am holding a book", "teach", "book"),
    ("this is a telephone", "teach", "telephone"),
    ("is this my phone", "verify", "phone"),
    ("this one is called a tennis ball", "teach", "tennis ball"),
    ("this is a flower pot", "teach", "flower pot"),
    ("that is right", "confirm", None),
    ("this is a screwdriver", "teach", "screwdriver"),
    ("this is a teddy bear", "teach", "teddy bear"),
]
VOICES = ["espeak-ng:en-us", "flite:slt", "flite:rms", "flite:awb", "flite:kal"]


def synthesise(voice: str, text: str, out: Path) -> None:
    engine, name = voice.split(":")
    if engine == "flite":
        subprocess.run(["flite", "-voice", name, "-t", text, "-o", str(out)], check=True)
    else:
        subprocess.run(["espeak-ng", "-v", name, "-w", str(out), text], check=True)


def with_noise(audio: np.ndarray, snr_db: float | None, rng: np.random.Generator) -> np.ndarray:
    if snr_db is None:
        return audio
    signal = audio.astype(np.float64)
    power = np.mean(signal[np.abs(signal) > 0.05 * np.abs(signal).max()] ** 2)
    noise = rng.normal(0, np.sqrt(power / 10 ** (snr_db / 10)), signal.size)
    return np.clip(signal + noise, -32768, 32767).astype(np.int16)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--engine", default="pocketsphinx")
    ap.add_argument("--model")
    ap.add_argument("--phrases", type=int, default=len(PHRASES))
    args = ap.parse_args()
    for tool in ("espeak-ng", "flite"):
        if not shutil.which(tool):
            sys.exit(f"needs {tool} (apt install espeak-ng flite)")
    recognizer = make_recognizer(args.engine, args.model)
    recognizer.setup()
    rng = np.random.default_rng(0)
    phrases = PHRASES[: args.phrases]
    print(f"engine {args.engine}, {len(phrases)} phrases per voice and condition")
    print("| voice | noise | WER | command acceptance | new-name exact | RTF |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for voice in VOICES:
            clips = []
            for i, (text, _, _) in enumerate(phrases):
                path = Path(tmp) / f"{i}.wav"
                synthesise(voice, text, path)
                clips.append(read_audio(path))
            for snr in (None, 20.0, 10.0):
                errors = words = accepted = names = teach = 0
                rtfs = []
                for (text, intent, label), clip in zip(phrases, clips, strict=True):
                    noisy = Path(tmp) / "noisy.wav"
                    _write(noisy, with_noise(clip, snr, rng))
                    result, rtf = transcribe(noisy, recognizer)
                    rtfs.append(rtf)
                    errors += word_errors(text, result.text)
                    words += len(text.split())
                    p = parse(result.text)
                    accepted += str(p.intent) == intent and p.label == label
                    if intent == "teach":
                        teach += 1
                        names += p.label == label
                row = (errors / words, accepted / len(phrases), names / max(1, teach))
                key = "clean" if snr is None else f"{snr:.0f} dB"
                print(
                    f"| {voice} | {key} | {row[0]:.2f} | {row[1]:.2f} | {row[2]:.2f} | "
                    f"{np.median(rtfs):.2f} |"
                )
    recognizer.close()


def _write(path: Path, samples: np.ndarray) -> None:
    import wave

    with wave.open(str(path), "wb") as handle:
        handle.setnchannels(1)
        handle.setsampwidth(2)
        handle.setframerate(16000)
        handle.writeframes(samples.astype("<i2").tobytes())


if __name__ == "__main__":
    main()
