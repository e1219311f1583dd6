"""``teachbot demo`` (the bundled photos, a whole teaching session) for every voice and engine.

    python benchmarks/speech_demo.py [--voices ...] [--engines whisper,whisper@base,pocketsphinx]

Each (voice, engine) is one ``teachbot demo --voice V --json`` with a config naming the engine
(``whisper@base``: ``speech.asr_model: bundled:base``); the table is the demo's own summary:
commands understood, answers right, word error rate, median end of speech to reply, and the
audio's length against the wall time. Prints a markdown table.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

from speech_replay import VOICES, engine_model, speech_yaml  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--voices", default=",".join(VOICES))
    ap.add_argument("--engines", default="whisper,pocketsphinx")
    args = ap.parse_args()
    print(
        "| voice | engine | commands understood | answers right | WER | median end of speech "
        "to reply | audio / wall |"
    )
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as name:
        config = Path(name) / "config.yaml"
        for voice in args.voices.split(","):
            for spec in args.engines.split(","):
                engine, model = engine_model(spec)
                config.write_text(speech_yaml(engine, model), encoding="utf-8")
                command = [sys.executable, "-m", "teachbot", "demo", "--voice", voice]
                out = subprocess.run(  # this checkout's code, not the installed script's
                    [*command, "--json", "--config", str(config)],
                    capture_output=True,
                    text=True,
                    cwd=ROOT,
                )
                if out.returncode != 0:
                    raise SystemExit(f"demo failed: {out.stderr.strip()}")
                summary = json.loads(out.stdout.strip().splitlines()[-1])["summary"]
                understood, said = summary["commands_understood"]
                right, asked = summary["answers_right"]
                print(
                    f"| {voice} | {spec} | {understood}/{said} | {right}/{asked} | "
                    f"{summary['wer']:.0%} | {summary['median_reply_ms']:.0f} ms | "
                    f"{summary['audio_seconds']:.1f} s in {summary['seconds']:.1f} s |",
                    flush=True,
                )


if __name__ == "__main__":
    main()
