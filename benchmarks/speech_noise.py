"""The held-out phrases one by one in noise, through each engine's recogniser as sessions
build it (``Agent.make_transcriber``): how robust the recogniser itself is.

    python benchmarks/speech_noise.py [--engines whisper,whisper@base,pocketsphinx] [--voices ...]
        [--noise white20,white10,white5,babble20,babble10,babble5] [--limit N]

Each phrase (``benchmarks/speech_heldout.py``) gets 0.3 s of pause either side and noise
over all of it at the given SNR (``speech_replay.mix``: white Gaussian, or babble from four
LibriVox readers); acceptance = intent and label right. Continuous noisy recordings through
``teachbot replay`` are ``speech_replay.py --noise``: there the endpointer is tested too.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from speech_heldout import HELDOUT_PHRASES  # noqa: E402
from speech_replay import VOICES, engine_model, mix, synthesise  # noqa: E402

from teachbot.agent.config import SpeechConfig, TeachbotConfig  # noqa: E402
from teachbot.agent.core import Agent  # noqa: E402
from teachbot.dialogue.understanding import parse  # noqa: E402
from teachbot.perception.speech import SAMPLE_RATE  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--engines", default="whisper,pocketsphinx")
    ap.add_argument("--voices", default=",".join(VOICES))
    ap.add_argument("--noise", default="clean,white20,white10,white5,babble20,babble10,babble5")
    ap.add_argument("--limit", type=int, default=0, help="the first N phrases only")
    args = ap.parse_args()
    phrases = HELDOUT_PHRASES[: args.limit or None]
    recognisers = {}
    for spec in args.engines.split(","):
        engine, model = engine_model(spec)
        agent = Agent(TeachbotConfig(speech=SpeechConfig(asr=engine, asr_model=model)))
        agent.parser.setup()
        recognisers[spec] = agent.make_transcriber().recognizer
    pad = np.zeros(int(0.3 * SAMPLE_RATE), np.int16)
    print("| engine | noise | " + " | ".join(args.voices.split(",")) + " | mean |")
    print("|---|---|" + "---|" * (len(args.voices.split(",")) + 1))
    with tempfile.TemporaryDirectory() as name:
        clips = {
            voice: [
                np.concatenate([pad, synthesise(voice, t, Path(name) / "p.wav"), pad])
                for t, _, _ in phrases
            ]
            for voice in args.voices.split(",")
        }
        for noise in args.noise.split(","):
            for engine, recogniser in recognisers.items():
                scores = []
                for audio in clips.values():
                    rng = np.random.default_rng(0)
                    right = 0
                    for (_, intent, label), clip in zip(phrases, audio, strict=True):
                        recogniser.start()
                        recogniser.accept(mix(clip, noise, rng))
                        p = parse(recogniser.finish().text)
                        right += str(p.intent) == intent and p.label == label
                    scores.append(right / len(phrases))
                cells = " | ".join(f"{s:.2f}" for s in scores)
                print(f"| {engine} | {noise} | {cells} | {np.mean(scores):.2f} |", flush=True)


if __name__ == "__main__":
    main()
