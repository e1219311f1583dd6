"""Dialogue latency: parsing one utterance, and one whole turn without the descriptor.

    python benchmarks/bench_dialogue.py [--repeats 5]

Parse: every phrasing of the test sets and the chatter set, each parsed `repeats` times;
the median per utterance, with the WordNet name check (``lexicon: auto``) and without it
(``none``) side by side, and how many chatter lines would teach.
Turn: utterance + object view -> reply through the real Agent (parse, fusion, the
state machine, the memory, the reply, the session log), with the view's HCRGB descriptor
computed beforehand (the descriptor is perception's cost, measured in bench_memory.py and the
perception benchmarks). Memory is the SQLite store, as a robot runs it: synchronous FULL
(fsync per change) and NORMAL side by side. Prints a table of medians.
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
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from teachbot.agent.config import TeachbotConfig  # noqa: E402
from teachbot.agent.core import Agent  # noqa: E402
from teachbot.dialogue.understanding import UtteranceParser  # noqa: E402
from teachbot.perception.events import Interaction, InteractionKind, ObjectView, Utterance  # noqa: E402


def _texts() -> tuple[list[str], list[str]]:
    data_dir = ROOT / "tests" / "data"
    texts = []
    for name in ("phrasings_en.yaml", "phrasings_en_blind.yaml", "phrasings_en_heldout12.yaml"):
        data = yaml.safe_load((data_dir / name).read_text(encoding="utf-8"))
        texts += [e["text"] for e in data["phrasings"]]
    chatter = yaml.safe_load((data_dir / "chatter_en.yaml").read_text(encoding="utf-8"))
    return texts, list(chatter["chatter"])


def bench_parse(repeats: int, lexicon: str = "auto") -> dict[str, float]:
    parser = UtteranceParser(lexicon=lexicon)
    t0 = time.perf_counter()
    parser.setup()
    setup_ms = (time.perf_counter() - t0) * 1e3
    texts, chatter = _texts()
    teaches = sum(
        1 for t in chatter if str(parser.parse(t).intent) in ("teach", "correct", "verify")
    )
    texts += chatter
    per_text = []
    for text in texts:
        times = []
        for _ in range(repeats):
            t = time.perf_counter()
            parser.parse(text)
            times.append((time.perf_counter() - t) * 1e3)
        per_text.append(statistics.median(times))
    per_text.sort()
    return {
        "n": len(texts),
        "chatter": len(chatter),
        "chatter_teaches": teaches,
        "setup_ms": setup_ms,
        "median": statistics.median(per_text),
        "p90": per_text[int(0.9 * len(per_text))],
        "max": per_text[-1],
    }


def bench_turns(synchronous: str, n_objects: int, rounds: int) -> dict[str, float]:
    rng = np.random.default_rng(0)
    prototypes = rng.dirichlet(np.ones(512) * 0.05, size=n_objects)
    config = TeachbotConfig()
    config = replace(
        config,
        memory=replace(config.memory, synchronous=synchronous),
        descriptor=replace(config.descriptor, cache=False),
    )
    teach, query = [], []
    with tempfile.TemporaryDirectory() as tmp:
        agent = Agent(config, memory_path=Path(tmp) / "m.sqlite", log_path=Path(tmp) / "s.jsonl")
        agent.setup()
        now = 0.0
        for r in range(rounds):
            for i in range(n_objects):
                x = np.abs(prototypes[i] + rng.normal(scale=0.002, size=512))
                view = ObjectView(f"object{i}_{r}", vector=x / x.sum())
                for kind, text, sink in (
                    ("teach", f"this is object number {i}", teach),
                    ("query", "what is this?", query),
                ):
                    now += 10.0
                    t = time.perf_counter()
                    agent.see(Interaction(InteractionKind.SHOW, now, (view,)))
                    result = agent.hear(Utterance(text, now + 0.1, now + 1.0))
                    sink.append((time.perf_counter() - t) * 1e3)
                    if kind == "query" and agent.state != "idle":
                        agent.hear(Utterance("yes", now + 2, now + 2.5))
                    del result
        agent.close()
    return {"teach": statistics.median(teach), "query": statistics.median(query)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--objects", type=int, default=50)
    ap.add_argument("--rounds", type=int, default=3)
    args = ap.parse_args()
    print("| parse one utterance | n | setup ms | median ms | p90 ms | max ms | chatter teaching |")
    print("|---|---|---|---|---|---|---|")
    for lexicon in ("auto", "none"):
        p = bench_parse(args.repeats, lexicon)
        print(
            f"| lexicon {lexicon} | {p['n']} | {p['setup_ms']:.0f} | {p['median']:.3f} | "
            f"{p['p90']:.3f} | {p['max']:.3f} | {p['chatter_teaches']}/{p['chatter']} |"
        )
    print()
    print(f"turns: {args.objects} objects x {args.rounds} rounds, 512-d views, session log on")
    print("| memory | teach turn median ms | query turn median ms |")
    print("|---|---|---|")
    for mode in ("FULL", "NORMAL"):
        t = bench_turns(mode, args.objects, args.rounds)
        print(f"| SQLite synchronous={mode} | {t['teach']:.2f} | {t['query']:.2f} |")


if __name__ == "__main__":
    main()
