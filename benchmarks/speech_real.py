"""Real human speech in ../shared/data/speech through pocketsphinx: LibriVox WER, FSDD digits.

    python benchmarks/speech_real.py [--data ../shared/data/speech]

LibriVox: 5 read sentences, open model, WER ("mr" counted as "mister"). FSDD: every 5th of the
300 test clips (8 kHz, resampled), exact match with a digits JSGF grammar and with the open
model. One recogniser per row, as a session would use it (its first utterance decoded whole).
"""

from __future__ import annotations

import argparse
import csv
import re
import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from perception.speech import PocketSphinxRecognizer, transcribe, word_errors  # noqa: E402

DIGITS = """#JSGF V1.0;
grammar digits;
public <digit> = zero | oh | one | two | three | four | five | six | seven | eight | nine ;
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=str(ROOT.parent / "shared" / "data" / "speech"))
    args = ap.parse_args()
    data = Path(args.data)
    if not data.is_dir():
        sys.exit(f"{data}: no such folder (the real speech lives in ../shared/data/speech)")
    refs = {}
    for line in (data / "librivox" / "transcription").read_text().splitlines():
        m = re.match(r"<s> (.*) </s> \((.*)\)", line.strip())
        if m:
            refs[m.group(2)] = m.group(1)
    recognizer = PocketSphinxRecognizer()
    recognizer.setup()
    errors = words = 0
    rtfs = []
    for key, ref in refs.items():
        result, rtf = transcribe(data / "librivox" / f"{key}.wav", recognizer)
        rtfs.append(rtf)
        errors += word_errors(ref, result.text.replace("mr", "mister"))
        words += len(ref.split())
    print("| speech | measure | result |")
    print("|---|---|---|")
    print(
        f"| LibriVox, {len(refs)} read sentences | WER, open model | {errors / words:.3f} "
        f"(median RTF {statistics.median(rtfs):.2f}) |"
    )
    rows = list(csv.DictReader((data / "fsdd_manifest.csv").open()))[::5]
    exact = {}
    for name, grammar in (("digits grammar", DIGITS), ("open model", None)):
        recognizer = PocketSphinxRecognizer(grammar=grammar)
        recognizer.setup()
        exact[name] = sum(
            transcribe(data / r["path"], recognizer)[0].text == r["text"] for r in rows
        )
    print(
        f"| FSDD, every 5th of 300 digits | exact, digits grammar / open model | "
        f"{exact['digits grammar']}/{len(rows)} / {exact['open model']}/{len(rows)} |"
    )


if __name__ == "__main__":
    main()
