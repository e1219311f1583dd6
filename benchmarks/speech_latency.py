"""End of speech -> reply, and the real-time factor, engines side by side in one run.

    python benchmarks/speech_latency.py [--voices flite:rms,flite:kal]
                                        [--variants whisper:0.1,whisper@base:0.1,pocketsphinx]

Each teaching phrase (the second phrase set of ``speech_phrases.py``, 40 phrases) is
synthesised, padded with 0.5 s of silence before and 1 s after, and streamed in 0.1 s chunks
through each variant's ``Agent.make_transcriber()`` (endpointing and decoding as sessions
do), the variants taking turns phrase by phrase so that they share the machine's load; each
final utterance goes to ``Agent.hear`` with a view shown just before, on a temporary SQLite
memory. End of speech to reply = the transcriber's latency (the trailing silence, or the
speculative decoding when it took longer, plus any decoding after it) + ``hear()``.
``whisper:0.1`` decodes from 0.1 s into the trailing silence (``speech.speculate_after``),
``whisper:0`` only at its end. RTF = time inside ``feed`` over audio time. Wall-clock: say
what the machine's load was.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from contextlib import ExitStack
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from speech_phrases import HELDOUT, synthesise  # noqa: E402
from speech_replay import engine_model  # noqa: E402

from teachbot.agent.config import TeachbotConfig  # noqa: E402
from teachbot.agent.core import Agent  # noqa: E402
from teachbot.perception.events import Interaction, InteractionKind, ObjectView  # noqa: E402
from teachbot.perception.speech import SAMPLE_RATE, read_audio  # noqa: E402

VIEW = ROOT / "scenarios" / "views" / "apple_1.png"


def variants(spec: str) -> dict[str, TeachbotConfig]:
    """``whisper:0.1`` = the whisper engine decoding from 0.1 s into the trailing silence;
    ``whisper:0.1:1`` the same with beam size 1 (no beam to re-score), ``whisper:0.1:1:none``
    also without the biasing prompt (``speech.bias``), ``whisper:0.1:5:prompt:1`` with a
    partial result every 1 s of speech (``speech.partial_every``); ``whisper@base:0.1`` the
    bundled Whisper base; ``pocketsphinx`` = that engine (grammar pass on); each with the
    config's other defaults."""
    base = TeachbotConfig()
    out = {}
    for item in spec.split(","):
        engine, _, rest = item.partition(":")
        after, _, rest = rest.partition(":")
        beam, _, rest = rest.partition(":")
        bias, _, partial = rest.partition(":")
        engine, model = engine_model(engine)
        speech = replace(base.speech, asr=engine, asr_model=model)
        if partial:
            speech = replace(speech, partial_every=float(partial))
        if after:
            speech = replace(speech, speculate_after=float(after))
        if beam:
            speech = replace(speech, whisper_beam_size=int(beam))
        if bias:
            speech = replace(speech, bias=bias)
        out[item] = replace(base, speech=speech, descriptor=replace(base.descriptor, cache=False))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--voices", default="flite:rms,flite:kal")
    ap.add_argument("--variants", default="whisper:0.1,whisper:0,pocketsphinx")
    args = ap.parse_args()
    configs = variants(args.variants)
    lat: dict[str, list[float]] = {k: [] for k in configs}
    busy: dict[str, float] = dict.fromkeys(configs, 0.0)
    audio_s = 0.0
    with tempfile.TemporaryDirectory() as name, ExitStack() as stack:
        tmp = Path(name)
        agents = {
            k: stack.enter_context(Agent(c, memory_path=tmp / f"memory-{i}.sqlite"))
            for i, (k, c) in enumerate(configs.items())
        }
        transcribers = {k: a.make_transcriber() for k, a in agents.items()}
        clock = 0.0
        for voice in args.voices.split(","):
            for i, (text, _, _) in enumerate(HELDOUT):
                path = tmp / f"{voice}-{i}.wav"
                synthesise(voice, text, path)
                pad = np.zeros(SAMPLE_RATE // 2, np.int16)
                stream = np.concatenate([pad, read_audio(path), pad, pad])
                audio_s += stream.size / SAMPLE_RATE
                for k, agent in agents.items():  # the variants in turn, phrase by phrase
                    show = Interaction(InteractionKind.SHOW, clock + 0.4, (ObjectView(str(VIEW)),))
                    agent.see(show)
                    for j in range(0, stream.size, SAMPLE_RATE // 10):
                        t0 = time.perf_counter()
                        events = list(transcribers[k].feed(stream[j : j + SAMPLE_RATE // 10]))
                        busy[k] += time.perf_counter() - t0
                        for event in (e for e in events if e.final):
                            t1 = time.perf_counter()
                            agent.hear(event.utterance)
                            lat[k].append(event.latency_ms + (time.perf_counter() - t1) * 1e3)
                clock += stream.size / SAMPLE_RATE
        for t in transcribers.values():
            t.close()
    print("| variant | utterances | end of speech to reply ms, median | p95 | RTF |")
    print("|---|---|---|---|---|")
    for k, ms in lat.items():
        print(
            f"| {k} | {len(ms)} | {statistics.median(ms):.0f} | "
            f"{np.percentile(ms, 95):.0f} | {busy[k] / audio_s:.3f} |"
        )


if __name__ == "__main__":
    main()
