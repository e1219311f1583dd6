"""Why the neural voice's phrases are missed, one cause each: read a ``speech_neural.py`` dump.

    python benchmarks/speech_neural.py --set dev --dump dev.jsonl
    python benchmarks/speech_neural_causes.py dev.jsonl [--show]

Each phrase of each (model, voice, noise) row of the dump gets one cause:

- ``ok``: one utterance, its intent and name right (the recogniser's first parse);
- ``not one utterance``: split, or none (the endpointer's matter);
- ``parse wrong on right text``: the words are the phrase's (after the parser's own
  normalisation) and the parse is not (the parser's matter);
- ``ASR: name``: the phrase's name is not among the heard words (the recogniser misheard
  the object's name); split further by whether the right name is in the beam's alternatives
  (a re-ranking could recover it) or not;
- ``ASR: elsewhere``: the name was heard, a word around it was not ("this is it a cup"), and
  the parse is wrong;
- ``scoring``: heard and parsed right but judged wrong by the benchmark (the name written
  differently: "teacup" for "tea cup"), or a right first parse the doubt rule re-ranked away.

Prints one markdown table (counts per row and in all) and, with ``--show``, each miss.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from teachbot.dialogue.hearing import rehear  # noqa: E402
from teachbot.dialogue.understanding import UtteranceParser  # noqa: E402
from teachbot.perception.events import Utterance  # noqa: E402

CAUSES = [
    "ok",
    "not one utterance",
    "parse wrong on right text",
    "ASR: name, right one in the beam",
    "ASR: name, not in the beam",
    "ASR: elsewhere",
    "scoring",
]


def squash(text: str) -> str:
    return text.replace(" ", "").replace("-", "")


def cause(parser: UtteranceParser, record: dict[str, object]) -> str:
    """The one cause of a dump record (a phrase through one model, voice and noise)."""
    finals = [Utterance.from_dict(u) for u in record["utterances"]]  # type: ignore[attr-defined]
    text, intent, label = str(record["text"]), record["intent"], record["label"]
    if len(finals) != 1:
        return "not one utterance"
    u = finals[0]
    first = parser.parse(u.text)
    heard = rehear(u, first, parser).parse
    if str(first.intent) == intent and first.label == label:
        return "ok" if (str(heard.intent), heard.label) == (intent, label) else "scoring"
    if parser.normalize(u.text) == parser.normalize(text):
        return "parse wrong on right text"
    if label and first.label and squash(first.label) == squash(str(label)):
        return "scoring"
    said = f" {parser.normalize(u.text)} "
    if label and f" {label} " not in said:
        beam = (f" {parser.normalize(a)} " for a in u.alternatives)
        if any(f" {label} " in a for a in beam):
            return "ASR: name, right one in the beam"
        return "ASR: name, not in the beam"
    return "ASR: elsewhere"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dumps", nargs="+", type=Path)
    ap.add_argument("--show", action="store_true", help="print every miss and its cause")
    args = ap.parse_args()
    parser = UtteranceParser()
    parser.setup()
    rows: dict[str, Counter[str]] = {}
    for dump in args.dumps:
        for line in dump.read_text(encoding="utf-8").splitlines():
            r = json.loads(line)
            key = f"{r['model']} | {r['voice']} | {r['noise']}"
            c = cause(parser, r)
            rows.setdefault(key, Counter())[c] += 1
            if args.show and c != "ok":
                heard = [u["text"] for u in r["utterances"]]
                print(f"  {key}: {c}: {r['text']!r} -> {heard}", file=sys.stderr)
    print("| model | voice | noise | phrases | " + " | ".join(CAUSES) + " |")
    print("|---|---|---|---|" + "---|" * len(CAUSES))
    total: Counter[str] = Counter()
    for key, row in rows.items():
        total += row
        n = sum(row.values())
        print(f"| {key} | {n} | " + " | ".join(str(row[c]) for c in CAUSES) + " |")
    n = sum(total.values())
    print(f"| **all** | | | {n} | " + " | ".join(f"**{total[c]}**" for c in CAUSES) + " |")


if __name__ == "__main__":
    main()
