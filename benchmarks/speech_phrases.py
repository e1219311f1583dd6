"""Spoken teaching phrases through the real ASR: WER, command acceptance, new-name match.

    python benchmarks/speech_phrases.py [--second-pass grammar,always,none | both]
                                        [--names new|known|both] [--sets dev,held]
                                        [--noise clean,20,10] [--voices ...]

Speech is synthesised by Debian's espeak-ng (en-us) and flite (voices slt, rms, awb, kal), then
mixed with white noise at 20 dB and 10 dB SNR (and clean), resampled to 16 kHz and decoded.
Command acceptance = intent and label both right after `dialogue` parses the transcript;
new-name exact match = the taught name comes out exactly (teach phrases only; the names are
not in any grammar). The recogniser is the one sessions use (``Agent.make_transcriber``):
pocketsphinx's open model, then, with ``--second-pass grammar``, the dialogue grammar when the
first pass is not a command. ``--names known`` puts every label of the phrase set in memory
first (names already taught); ``new`` starts from an empty memory. Two phrase sets: ``dev``
(the first 24, looked at while designing the second pass) and ``held`` (40 more, written
before any tuning and not tuned on). Prints a markdown table; needs espeak-ng and flite.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from teachbot.dialogue.understanding import parse  # noqa: E402
from teachbot.perception.speech import read_audio, transcribe, word_errors  # noqa: E402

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
HELDOUT = [
    ("this is a hammer", "teach", "hammer"),
    ("this is my wallet", "teach", "wallet"),
    ("what is that", "query", None),
    ("this is a candle", "teach", "candle"),
    ("that is a frying pan", "teach", "frying pan"),
    ("this is a toothbrush", "teach", "toothbrush"),
    ("do you know what this is", "query", None),
    ("this is a pair of scissors", "teach", "pair of scissors"),
    ("look this is a spoon", "teach", "spoon"),
    ("it is a lemon", "teach", "lemon"),
    ("no it is a cup", "correct", "cup"),
    ("this is a calculator", "teach", "calculator"),
    ("this is my laptop", "teach", "laptop"),
    ("is this a carrot", "verify", "carrot"),
    ("this is a key", "teach", "key"),
    ("this is called a stapler", "teach", "stapler"),
    ("here is a blue marker", "teach", "blue marker"),
    ("this is a pillow", "teach", "pillow"),
    ("yes that is right", "confirm", None),
    ("this is a lamp", "teach", "lamp"),
    ("this is an orange", "teach", "orange"),
    ("this is a plate", "teach", "plate"),
    ("what do you see", "query", None),
    ("this is a sock", "teach", "sock"),
    ("this is a clock", "teach", "clock"),
    ("this is a knife", "teach", "knife"),
    ("no that is wrong", "deny", None),
    ("this is a notebook", "teach", "notebook"),
    ("this is a glass of water", "teach", "glass of water"),
    ("this is a tomato", "teach", "tomato"),
    ("this is a bowl", "teach", "bowl"),
    ("this is my hat", "teach", "hat"),
    ("this is a camera", "teach", "camera"),
    ("this is a shoe", "teach", "shoe"),
    ("this is a brush", "teach", "brush"),
    ("this is a bottle of milk", "teach", "bottle of milk"),
    ("this is a guitar", "teach", "guitar"),
    ("this is a pineapple", "teach", "pineapple"),
    ("this is an umbrella", "teach", "umbrella"),
    ("this is a wooden box", "teach", "wooden box"),
]
SETS = {"dev": PHRASES, "held": HELDOUT}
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


class _Labels:
    """A memory stand-in that only answers ``labels()`` (all the recogniser asks of it)."""

    def __init__(self, labels: list[str]) -> None:
        self._labels = labels

    def labels(self) -> list[str]:
        return list(self._labels)


def _recogniser(second_pass: str, labels: list[str]) -> Any:
    from teachbot.agent.config import SpeechConfig, TeachbotConfig
    from teachbot.agent.core import Agent

    config = TeachbotConfig(speech=SpeechConfig(second_pass=second_pass))
    agent = Agent(config, memory=_Labels(labels))
    agent.parser.setup()
    return agent.make_transcriber().recognizer


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--second-pass", default="both", help="grammar | always | none | both (none+grammar)"
    )
    ap.add_argument("--names", default="both", choices=("new", "known", "both"))
    ap.add_argument("--sets", default="dev,held")
    ap.add_argument("--noise", default="clean,20,10")
    ap.add_argument("--voices", default=",".join(VOICES))
    args = ap.parse_args()
    for tool in ("espeak-ng", "flite"):
        if not shutil.which(tool):
            sys.exit(f"needs {tool} (apt install espeak-ng flite)")
    passes = ["none", "grammar"] if args.second_pass == "both" else args.second_pass.split(",")
    names = ["new", "known"] if args.names == "both" else [args.names]
    snrs = [None if n == "clean" else float(n) for n in args.noise.split(",")]
    voices = args.voices.split(",")
    print(
        "| set | voice | noise | second pass | names | WER | command acceptance | "
        "new-name exact | 2nd pass used | 2nd pass right | RTF |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    totals: dict[tuple[str, str, str, str], list[float]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for set_name in args.sets.split(","):
            phrases = SETS[set_name]
            labels = sorted({label for _, _, label in phrases if label})
            for voice in voices:
                clips = []
                for i, (text, _, _) in enumerate(phrases):
                    path = Path(tmp) / f"{i}.wav"
                    synthesise(voice, text, path)
                    clips.append(read_audio(path))
                for snr in snrs:
                    rng = np.random.default_rng(0)
                    noisy = [with_noise(clip, snr, rng) for clip in clips]
                    for second_pass in passes:
                        for known in names:
                            if second_pass == "none" and known == "known" and "new" in names:
                                continue  # one pass does not look at the memory
                            recogniser = _recogniser(
                                second_pass, labels if known == "known" else []
                            )
                            row = _score(recogniser, phrases, noisy, tmp)
                            recogniser.close()
                            key = "clean" if snr is None else f"{snr:.0f} dB"
                            totals.setdefault((set_name, key, second_pass, known), []).append(
                                row[1]
                            )
                            print(
                                f"| {set_name} | {voice} | {key} | {second_pass} | {known} | "
                                f"{row[0]:.2f} | {row[1]:.2f} | {row[2]:.2f} | {row[3]} | "
                                f"{row[4]} | {row[5]:.2f} |",
                                flush=True,
                            )
    print()
    print("| set | noise | second pass | names | mean command acceptance over voices |")
    print("|---|---|---|---|---|")
    for (set_name, key, second_pass, known), values in totals.items():
        print(f"| {set_name} | {key} | {second_pass} | {known} | {np.mean(values):.2f} |")


def _score(
    recogniser: Any, phrases: list[tuple[str, str, str | None]], clips: list[np.ndarray], tmp: str
) -> tuple[float, float, float, int, int, float]:
    errors = words = accepted = names = teach = used = used_right = 0
    rtfs = []
    for (text, intent, label), clip in zip(phrases, clips, strict=True):
        path = Path(tmp) / "clip.wav"
        _write(path, clip)
        result, rtf = transcribe(path, recogniser)
        rtfs.append(rtf)
        errors += word_errors(text, result.text)
        words += len(text.split())
        p = parse(result.text)
        right = str(p.intent) == intent and p.label == label
        accepted += right
        if result.first_pass is not None:
            used += 1
            used_right += right
        if intent == "teach":
            teach += 1
            names += p.label == label
    return (
        errors / words,
        accepted / len(phrases),
        names / max(1, teach),
        used,
        used_right,
        float(np.median(rtfs)),
    )


def _write(path: Path, samples: np.ndarray) -> None:
    import wave

    with wave.open(str(path), "wb") as handle:
        handle.setnchannels(1)
        handle.setsampwidth(2)
        handle.setframerate(16000)
        handle.writeframes(samples.astype("<i2").tobytes())


if __name__ == "__main__":
    main()
