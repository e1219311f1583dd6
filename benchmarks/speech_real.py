"""Real human speech in ../shared/data/speech through every English engine: LibriVox WER,
FSDD digits.

    python benchmarks/speech_real.py [--data ../shared/data/speech] [--engines ...]

LibriVox: 5 read sentences, open model, WER ("mr" counted as "mister", whisper's digits and
punctuation normalised). FSDD: every 5th of the 300 test clips (8 kHz, resampled), exact
match with the open model (and, for pocketsphinx, a digits JSGF grammar). One recogniser per
engine, as a session would use it. ``whisper`` is the default (8 s encoder window),
``whisper-30s`` the same model with Whisper's own 30 s window, ``whisper@base`` the bundled
Whisper base (``speech.asr_model: bundled:base``), ``whisper-budget6`` the default with round
7's token budget (6 tokens a second instead of 3).
"""

from __future__ import annotations

import argparse
import csv
import re
import statistics
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from speech_replay import engine_model  # noqa: E402

from teachbot.agent.paths import whisper_cache_dir  # noqa: E402
from teachbot.perception.speech import (  # noqa: E402
    PocketSphinxRecognizer,
    WhisperOptions,
    WhisperRecognizer,
    transcribe,
    word_errors,
)

DIGITS = """#JSGF V1.0;
grammar digits;
public <digit> = zero | oh | one | two | three | four | five | six | seven | eight | nine ;
"""
NUMBERS = ["zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine"]


def normal(text: str) -> str:
    words = re.findall(r"[a-z0-9']+", text.lower())
    return " ".join(
        "mister" if w == "mr" else NUMBERS[int(w)] if w.isdigit() and len(w) == 1 else w
        for w in words
    )


def engine(name: str, grammar: str | None = None) -> Any:
    if name == "pocketsphinx":
        recognizer: Any = PocketSphinxRecognizer(grammar=grammar)
    elif name == "whisper":
        recognizer = WhisperRecognizer()
    elif name.startswith("whisper@"):
        recognizer = WhisperRecognizer(engine_model(name)[1], cache=whisper_cache_dir())
    elif name == "whisper-30s":
        recognizer = WhisperRecognizer(options=WhisperOptions(window=0.0))
    elif name == "whisper-budget6":  # round 7's token budget (6 a second, not 3)
        recognizer = WhisperRecognizer(options=WhisperOptions(tokens_per_second=6.0))
    else:
        raise SystemExit(f"unknown engine {name}")
    recognizer.setup()
    return recognizer


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=str(ROOT.parent / "shared" / "data" / "speech"))
    ap.add_argument("--engines", default="whisper,whisper-30s,pocketsphinx")
    args = ap.parse_args()
    data = Path(args.data)
    if not data.is_dir():
        data = Path("/work/shared/data/speech")
    if not data.is_dir():
        sys.exit(f"{args.data}: no such folder (the real speech lives in ../shared/data/speech)")
    refs = {}
    for line in (data / "librivox" / "transcription").read_text().splitlines():
        m = re.match(r"<s> (.*) </s> \((.*)\)", line.strip())
        if m:
            refs[m.group(2)] = m.group(1)
    rows = list(csv.DictReader((data / "fsdd_manifest.csv").open()))[::5]
    print("| engine | LibriVox WER (5 sentences) | RTF median | FSDD open model | FSDD grammar |")
    print("|---|---|---|---|---|")
    for name in args.engines.split(","):
        recognizer = engine(name)
        errors = words = 0
        rtfs = []
        for key, ref in refs.items():
            result, rtf = transcribe(data / "librivox" / f"{key}.wav", recognizer)
            rtfs.append(rtf)
            errors += word_errors(normal(ref), normal(result.text))
            words += len(ref.split())
        fsdd = sum(
            normal(transcribe(data / r["path"], recognizer)[0].text) == r["text"] for r in rows
        )
        grammar = "-"
        if name == "pocketsphinx":
            digits = engine(name, DIGITS)
            hits = sum(transcribe(data / r["path"], digits)[0].text == r["text"] for r in rows)
            grammar = f"{hits}/{len(rows)}"
        print(
            f"| {name} | {errors / words:.3f} | {statistics.median(rtfs):.2f} | "
            f"{fsdd}/{len(rows)} | {grammar} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
