"""``teachbot transcribe``: speech to text, one JSON line per WAV file."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from teachbot.agent.cli.common import UsageError, print_json
from teachbot.agent.config import TeachbotConfig
from teachbot.perception.speech.engines import ASR_ENGINES


def _cmd_transcribe(args: argparse.Namespace, config: TeachbotConfig) -> int:
    from teachbot.agent.paths import whisper_cache_dir
    from teachbot.perception.speech import make_recognizer, transcribe

    engine = args.engine or config.speech.asr
    model = args.model or config.speech.asr_model
    grammar: str | list[str] | None = None
    if args.grammar:
        try:
            text = Path(args.grammar).read_text(encoding="utf-8")
        except OSError as exc:
            raise UsageError(f"{args.grammar}: cannot read the grammar ({exc})") from None
        grammar = (
            [ln.strip() for ln in text.splitlines() if ln.strip()] if engine == "vosk" else text
        )
    options: dict[str, Any] = {}
    if engine == "whisper":
        sc = config.speech
        options = {
            "beam_size": sc.whisper_beam_size,
            "cpu_threads": sc.whisper_threads,
            "compute_type": sc.whisper_compute_type,
            "window": sc.whisper_window,
            "sha256": sc.asr_model_sha256 if args.model is None else None,
            "cache": whisper_cache_dir(),
        }
    recognizer = make_recognizer(engine, model, grammar, **options)
    recognizer.setup()
    try:
        for path in args.files:
            result, rtf = transcribe(path, recognizer)
            print_json(
                {
                    "file": path,
                    "text": result.text,
                    "words": [
                        {
                            "word": w.word,
                            "start": round(w.start, 3),
                            "end": round(w.end, 3),
                            "conf": round(w.conf, 3),
                        }
                        for w in result.words
                    ],
                    "engine": result.engine,
                    "rtf": round(rtf, 4),
                }
            )
    finally:
        recognizer.close()
    return 0


def register(sub: Any) -> None:
    """Add this family's sub-commands."""
    tr = sub.add_parser("transcribe", help="speech to text: one JSON line per WAV file")
    tr.add_argument("files", nargs="+", help="WAV files (any rate and channels)")
    tr.add_argument("--engine", choices=ASR_ENGINES, help="default: config speech.asr")
    tr.add_argument("--model", help="model folder (config speech.asr_model)")
    tr.add_argument("--grammar", help="a JSGF file (pocketsphinx) or one phrase per line (vosk)")
    tr.add_argument("--config", default=argparse.SUPPRESS, help="YAML configuration file")
    tr.set_defaults(handler=_cmd_transcribe)
