"""End of speech -> final result -> reply, and the real-time factor, through a real session path.

    OMP_NUM_THREADS=1 python benchmarks/speech_latency.py [--voices flite:rms,flite:kal]
                                                           [--silences 0.3,0.25,0.2]

Each teaching phrase (the held-out set of ``speech_phrases.py``) is synthesised, padded with
0.5 s of silence before and 1 s after, and streamed in 0.1 s chunks through
``Agent.make_transcriber()`` (VAD endpointing, the open model, the grammar pass when needed);
each final utterance goes to ``Agent.hear`` with a view shown just before, on a temporary
SQLite memory. End of speech to final result is the transcriber's latency (the trailing
silence it waited plus the decoding after it); to reply adds ``hear()``. RTF = decoding time
over audio time (the whole stream, silence included). Medians, split by which pass gave the
result. Run it on a quiet machine: the numbers are wall-clock.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from speech_phrases import HELDOUT, synthesise  # noqa: E402

from agent.config import TeachbotConfig  # noqa: E402
from agent.core import Agent  # noqa: E402
from perception.events import Interaction, InteractionKind, ObjectView  # noqa: E402
from perception.speech import SAMPLE_RATE, read_audio  # noqa: E402

VIEW = ROOT / "scenarios" / "views" / "apple_1.png"


def run(voice: str, silence: float, tmp: Path) -> list[tuple[str, float, float, float]]:
    """(pass, to-final ms, to-reply ms, rtf) per utterance."""
    base = TeachbotConfig()
    config = replace(
        base,
        speech=replace(base.speech, trailing_silence=silence),
        descriptor=replace(base.descriptor, cache=False),
    )
    rows = []
    with Agent(config, memory_path=tmp / f"memory-{voice}-{silence}.sqlite") as agent:
        transcriber = agent.make_transcriber()
        clock = 0.0
        for i, (text, _, _) in enumerate(HELDOUT):
            path = tmp / f"{voice}-{i}.wav"
            if not path.exists():
                synthesise(voice, text, path)
            audio = read_audio(path)
            stream = np.concatenate(
                [np.zeros(SAMPLE_RATE // 2, np.int16), audio, np.zeros(SAMPLE_RATE, np.int16)]
            )
            agent.see(Interaction(InteractionKind.SHOW, clock + 0.4, (ObjectView(str(VIEW)),)))
            busy = 0.0
            for j in range(0, stream.size, SAMPLE_RATE // 10):
                t0 = time.perf_counter()
                events = list(transcriber.feed(stream[j : j + SAMPLE_RATE // 10]))
                busy += time.perf_counter() - t0
                for event in events:
                    if not event.final:
                        continue
                    t1 = time.perf_counter()
                    agent.hear(event.utterance)
                    hear_ms = (time.perf_counter() - t1) * 1e3
                    used = (
                        "grammar"
                        if event.utterance.words
                        and min(w.conf for w in event.utterance.words) < 1.0
                        else "open"
                    )
                    rows.append((used, event.latency_ms, event.latency_ms + hear_ms, 0.0))
            rows.append(("rtf", 0.0, 0.0, busy / (stream.size / SAMPLE_RATE)))
            clock += stream.size / SAMPLE_RATE
        transcriber.close()
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--voices", default="flite:rms,flite:kal")
    ap.add_argument("--silences", default="0.3,0.25,0.2")
    args = ap.parse_args()
    print(
        "| voice | trailing silence s | utterances (open / grammar pass) | "
        "to final result ms, open / grammar | to reply ms, open / grammar | "
        "to reply ms, all | RTF |"
    )
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for voice in args.voices.split(","):
            for silence in (float(s) for s in args.silences.split(",")):
                rows = run(voice, silence, Path(tmp))
                opened = [r for r in rows if r[0] == "open"]
                grammar = [r for r in rows if r[0] == "grammar"]
                rtf = [r[3] for r in rows if r[0] == "rtf"]

                def med(rs: list[tuple[str, float, float, float]], k: int) -> str:
                    return f"{statistics.median(r[k] for r in rs):.0f}" if rs else "-"

                print(
                    f"| {voice} | {silence} | {len(opened)} / {len(grammar)} | "
                    f"{med(opened, 1)} / {med(grammar, 1)} | {med(opened, 2)} / "
                    f"{med(grammar, 2)} | {med(opened + grammar, 2)} | "
                    f"{statistics.median(rtf):.3f} |",
                    flush=True,
                )


if __name__ == "__main__":
    main()
