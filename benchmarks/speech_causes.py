"""Why phrases fail, and which doubt rule asks back the wrong names: read a replay dump.

    python benchmarks/speech_replay.py --set dev --dump dev.json
    python benchmarks/speech_causes.py dev.json [--rules utterance,name] [--show]

For every phrase of every recording in the dump (``speech_replay.py --dump``), one cause:

- ``ok``: one utterance, intent and name right;
- ``merged``: its utterance also covers the phrase before or after (the endpointer did not
  close between them); ``split``: heard as more than one utterance; ``missed``: no utterance;
- ``text right, parse wrong``: the words are the phrase's (after the dialogue's own
  normalisation), the parse is not (a dialogue matter, not hearing);
- ``name wrong`` / ``intent wrong``: the recogniser's words differ where it matters.

Then, for the teaches and corrections heard with a name, each doubt rule at each threshold:
false teaches (wrong name, not doubted), wrong names asked back, right names asked back.
``utterance``: the lowest word of the utterance (the old rule); ``name``: the name's
probability, its words' confidences multiplied (:func:`teachbot.perception.speech.name_confidence`,
the agent's rule).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from speech_replay import how_sure  # noqa: E402

from teachbot.dialogue.understanding import UtteranceParser  # noqa: E402

CAUSES = [
    "ok",
    "merged",
    "split",
    "missed",
    "text right, parse wrong",
    "name wrong",
    "intent wrong",
]
THRESHOLDS = [0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95]


def assign(run: dict[str, Any]) -> list[list[dict[str, Any]]]:
    """Each phrase's utterance records (an utterance goes to the first phrase it overlaps)."""
    spans = run["spans"]
    heard: list[list[dict[str, Any]]] = [[] for _ in spans]
    for rec in run["utterances"]:
        u = rec["utterance"]
        hits = [i for i, (a, b) in enumerate(spans) if u["start"] < b + 0.3 and u["end"] > a - 0.3]
        for i in hits[:1]:
            heard[i].append({**rec, "covers": len(hits)})
    return heard


def cause(parser: UtteranceParser, phrase: list[Any], recs: list[dict[str, Any]]) -> str:
    text, intent, label = phrase
    if not recs:
        return "missed"
    if len(recs) > 1:
        return "split"
    rec = recs[0]
    if rec["covers"] > 1:
        return "merged"
    parse = rec.get("parse") or {}
    if parse.get("intent") == intent and parse.get("label") == label:
        return "ok"
    if parser.normalize(rec["utterance"]["text"]) == parser.normalize(text):
        return "text right, parse wrong"
    return "name wrong" if parse.get("intent") == intent else "intent wrong"


def confidences(rec: dict[str, Any]) -> dict[str, float]:
    return {
        "utterance": min((w["conf"] for w in rec["utterance"]["words"]), default=1.0),
        "name": how_sure(rec),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dumps", nargs="+", type=Path)
    ap.add_argument("--rules", default="utterance,name")
    ap.add_argument("--show", action="store_true", help="every failing phrase and its words")
    args = ap.parse_args()
    parser = UtteranceParser()
    parser.setup()
    counts: dict[str, Counter[str]] = {}
    teaches: list[tuple[bool, dict[str, float]]] = []
    for dump in args.dumps:
        for run in json.loads(dump.read_text(encoding="utf-8")):
            voice = run["voice"] + ("" if run["noise"] == "clean" else f" {run['noise']}")
            heard = assign(run)
            row = counts.setdefault(voice, Counter())
            for phrase, recs in zip(run["phrases"], heard, strict=True):
                c = cause(parser, phrase, recs)
                row[c] += 1
                if args.show and c != "ok":
                    got = [
                        (r["utterance"]["text"], (r.get("parse") or {}).get("label")) for r in recs
                    ]
                    print(f"  {voice}: {c}: {phrase[0]!r} -> {got}", file=sys.stderr)
                if len(recs) == 1 and recs[0]["covers"] == 1:
                    parse = recs[0].get("parse") or {}
                    if parse.get("intent") in ("teach", "correct") and parse.get("label"):
                        teaches.append((parse.get("label") == phrase[2], confidences(recs[0])))
    print("| voice | " + " | ".join(CAUSES) + " |")
    print("|---|" + "---|" * len(CAUSES))
    total: Counter[str] = Counter()
    for voice, row in counts.items():
        total += row
        print(f"| {voice} | " + " | ".join(str(row[c]) for c in CAUSES) + " |")
    print("| **all** | " + " | ".join(f"**{total[c]}**" for c in CAUSES) + " |")
    print()
    right = sum(ok for ok, _ in teaches)
    print(f"teaches/corrections heard with a name: {len(teaches)} ({right} right)")
    print()
    print("| rule | asked back below | false teaches | wrong, asked back | right, asked back |")
    print("|---|---|---|---|---|")
    for rule in args.rules.split(","):
        for t in THRESHOLDS:
            false = sum(not ok and c[rule] >= t for ok, c in teaches)
            caught = sum(not ok and c[rule] < t for ok, c in teaches)
            needless = sum(ok and c[rule] < t for ok, c in teaches)
            print(f"| {rule} | {t:.2f} | {false} | {caught} | {needless} |")


if __name__ == "__main__":
    main()
