"""Train the parser behind the grammar: ``python -m teachbot.dialogue.train [--out FILE]``.

The training set is built from three sources, all in this repository:

1. the grammar (``dialogue/data/grammar_en.yaml``): random expansions of every hassil
   template, the ``{name}`` and ``{wrong}`` wildcards filled with names drawn from WordNet's
   things (artifacts, food, plants, animals, objects, substances), made-up words and proper
   names;
2. the paraphrase bank (``dialogue/data/paraphrases_en.yaml``), filled the same way, and its
   generated chatter (templates of figures of speech, sounds in the house, people
   introduced by a first name, verdicts on what is no thing, filled from its word lists);
3. the project's own messy conversations: the phrasing and chatter sets of ``tests/data``
   (never the ``heldout`` half of issue 23's sets) and the scenario turns that say their
   intent (``scenarios/``).

Everything is seeded: the same tree gives the same file. scikit-learn fits the intent
classifier (multinomial logistic regression), sklearn-crfsuite the name tagger (a linear-chain
CRF); their weights go to one JSON file that :mod:`teachbot.dialogue.trained` reads without
either library. The classifier's temperature is fitted on the ``dev`` halves of the measured sets.
Takes about a minute on two cores.
"""

from __future__ import annotations

import argparse
import json
import math
import random
import re
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import yaml

from teachbot.dialogue.trained import FORMAT, TAGS, capitals, intent_features, token_features
from teachbot.dialogue.understanding import UtteranceParser

__all__ = ["build_examples", "main", "train"]

ROOT = Path(__file__).resolve().parents[1]
DATA = Path(__file__).resolve().parent / "data"
#: Sets that measure the parser (tests/data files whose names hold one of these): issue 23's
#: dev half calibrates and its held-out half measures, round 6's dev and held-out files
#: measure, as do round 7's, round 8's and round 9's; none is trained on.
MEASURED_SETS = ("issue23", "round6", "round7", "round8", "round9", "round10", "round11")

#: One labelled utterance: normalised words, their BIO tags (None: no slot annotation, used by
#: the classifier only), the class, a question mark, a weight, which words had a capital.
Example = tuple[list[str], list[str] | None, str, bool, float, tuple[bool, ...]]

_DETS = ["a", "the", "my", "", "", "your", "our", "this", "his", "her", "some"]
_ADJECTIVES = ["red", "blue", "green", "old", "new", "little", "big", "small", "yellow",
               "black", "white", "wooden", "plastic", "toy", "broken", "favourite"]  # fmt: skip
# Made-up and first names (none of them a label of the test sets): the tagger learns a proper
# name's place from its frame, not from the name.
_SYLLABLES = ["ba", "ki", "lu", "mo", "za", "pi", "ro", "fu", "ny", "te", "do", "wig", "zle",
              "mix", "ppy", "nto", "lix", "gu", "ve"]  # fmt: skip
_FIRST_NAMES = ["max", "bella", "oscar", "milo", "luna", "pip", "ziggy", "sam", "lucy",
                "charlie", "daisy", "rocky", "coco", "buddy", "lola", "toby", "kiki"]  # fmt: skip
_MEASURES = ["piece", "bar", "pair", "bottle", "box", "bag", "glass", "cup", "jar", "bunch",
             "packet", "slice", "tube", "roll"]  # fmt: skip
_TITLES = ["mr", "mrs", "miss", "captain", "doctor", "sir", "little", "big"]


class Names:
    """Draws object names, old names and proper names."""

    def __init__(self, rng: random.Random, wordnet: Path = Path("/usr/share/wordnet")) -> None:
        self.rng = rng
        self.things = _wordnet_things(wordnet) or ["mug", "cup", "kettle", "apple", "spoon"]

    def proper(self) -> str:
        r = self.rng.random()
        if r < 0.4:
            return self.rng.choice(_FIRST_NAMES)
        word = "".join(self.rng.choice(_SYLLABLES) for _ in range(self.rng.randint(2, 3)))
        return f"{self.rng.choice(_TITLES)} {word}" if r < 0.7 else word

    def thing(self) -> str:
        r = self.rng.random()
        if r < 0.12:
            return self.proper()
        name = self.rng.choice(self.things)
        if r > 0.93:
            return f"{self.rng.choice(_MEASURES)} of {name}"  # "a bar of soap"
        if r > 0.8:
            name = f"{self.rng.choice(_ADJECTIVES)} {name}"
        return name

    def with_det(self, name: str) -> tuple[str, str]:
        det = self.rng.choice(_DETS)
        if det == "a" and name[:1] in "aeiou":
            det = "an"
        return det, name


def _wordnet_things(folder: Path) -> list[str]:
    """Everyday lemmas of WordNet's noun senses in the thing files (05, 06, 13, 17, 20, 27):
    those whose commonest sense is a thing and that the tagged corpus has seen (its
    ``tagsense_cnt`` in ``index.noun``), so that "genus scaphosepalum" does not crowd out
    "kettle"."""
    path, index = folder / "data.noun", folder / "index.noun"
    if not path.is_file() or not index.is_file():
        return []
    files: dict[int, str] = {}
    for line in path.read_text(encoding="utf-8", errors="replace").splitlines():
        if not line.startswith("  "):
            fields = line.split(" ", 2)
            files[int(fields[0])] = fields[1]
    out: set[str] = set()
    for line in index.read_text(encoding="utf-8", errors="replace").splitlines():
        fields = line.split()
        if line.startswith("  ") or not re.fullmatch(r"[a-z]+(_[a-z]+)?", fields[0]):
            continue
        senses = int(fields[2])
        tagged, first = int(fields[-senses - 1]), int(fields[-senses])
        if tagged > 0 and files.get(first) in ("05", "06", "13", "17", "20", "27"):
            out.add(fields[0].replace("_", " "))
    return sorted(out)


# -- filling templates --------------------------------------------------------------------


def _fill(
    segments: list[tuple[str, str]], names: Names, parser: UtteranceParser, dets: bool = True
) -> tuple[list[str], list[str], tuple[bool, ...]]:
    """(words, tags, capitals) of a template: ("text", words) and ("slot",
    name|wrong|bare|pname); a proper name is written with capitals half of the time."""
    words: list[str] = []
    tags: list[str] = []
    caps: list[bool] = []
    for kind, value in segments:
        if kind == "text":
            ws = parser.normalize(value).split()
            words += ws
            tags += ["O"] * len(ws)
            caps += [False] * len(ws)
            continue
        slot = "wrong" if value == "wrong" else "name"
        proper = value == "pname" or names.rng.random() < 0.1
        name = names.proper() if proper else names.thing()
        det = ""
        if dets and value in ("name", "wrong") and " " not in name[:3]:
            det, name = names.with_det(name)
        if det:
            words.append(det)
            tags.append("O")
            caps.append(False)
        ws = parser.normalize(name).split()
        if not ws:
            continue
        words += ws
        tags += [f"B-{slot}"] + [f"I-{slot}"] * (len(ws) - 1)
        written = proper and names.rng.random() < 0.5
        caps += [written] * len(ws)
    return words, tags, tuple(caps)


def _segments(text: str) -> list[tuple[str, str]]:
    """A paraphrase with ``{slot}`` markers as segments."""
    out: list[tuple[str, str]] = []
    for i, piece in enumerate(re.split(r"\{(\w+)\}", text)):
        if i % 2:
            out.append(("slot", piece))
        elif piece.strip():
            out.append(("text", piece))
    return out


def _expand(expr: Any, rules: dict[str, Any], rng: random.Random) -> list[tuple[str, str]]:
    """One random expansion of a hassil expression, as segments."""
    from hassil.expression import (
        Alternative,
        ListReference,
        Permutation,
        RuleReference,
        Sequence,
        TextChunk,
    )

    if isinstance(expr, TextChunk):
        return [("text", expr.text)] if expr.text.strip() else []
    if isinstance(expr, ListReference):
        return [("slot", expr.list_name)]
    if isinstance(expr, RuleReference):
        return _expand(rules[expr.rule_name].expression, rules, rng)
    if isinstance(expr, Alternative):
        return _expand(rng.choice(expr.items), rules, rng)
    if isinstance(expr, Permutation):
        items = list(expr.items)
        rng.shuffle(items)
        return [s for item in items for s in _expand(item, rules, rng)]
    if isinstance(expr, Sequence):
        return [s for item in expr.items for s in _expand(item, rules, rng)]
    return []


def _grammar_examples(
    parser: UtteranceParser, names: Names, rng: random.Random, per_template: int
) -> Iterator[Example]:
    from hassil.parse_expression import parse_sentence

    grammar = parser.grammar
    rules = {k: parse_sentence(v) for k, v in grammar.get("expansion_rules", {}).items()}
    for intent, body in grammar["intents"].items():
        for block in body["data"]:
            kind = (block.get("metadata") or {}).get("kind")
            if kind in ("view", "described"):
                continue  # "here is the back": exact, for the grammar; trained on, a "back
                # scratcher" would read as chatter ("this blue thing is a ...": "toy robot"
                # in "this is a toy robot" was tagged as no name)
            label = {"rename": "rename", "undo": "undo"}.get(kind or "", intent)
            for sentence in block["sentences"]:
                expr = parse_sentence(sentence).expression
                seen: set[str] = set()
                for _ in range(per_template * (3 if "{" in sentence else 1)):
                    # the templates say their own determiners ("[<det>] {name}")
                    words, tags, caps = _fill(_expand(expr, rules, rng), names, parser, False)
                    key = " ".join(words)
                    if words and key not in seen:
                        seen.add(key)
                        yield words, tags, label, intent in ("query", "verify"), 1.0, caps


def _paraphrase_examples(
    parser: UtteranceParser, names: Names, per_template: int
) -> Iterator[Example]:
    bank = yaml.safe_load((DATA / "paraphrases_en.yaml").read_text(encoding="utf-8"))
    for label, sentences in bank["intents"].items():
        question = label in ("query", "verify")
        for text in sentences:
            segs = _segments(text)
            n = per_template if any(k == "slot" for k, _ in segs) else 1
            # a line of a naming class written out whole ("this is a lego robot") teaches
            # the classifier only: its name is not marked for the tagger
            untagged = n == 1 and label in ("teach", "verify", "correct", "forget", "rename")
            for _ in range(n):
                words, tags, caps = _fill(segs, names, parser)
                yield (
                    words,
                    None if untagged else tags,
                    label,
                    question,
                    2.0 if n == 1 else 1.0,
                    caps,
                )
    for text in bank["chatter"]:
        words = parser.normalize(text).split()
        yield words, ["O"] * len(words), "other", False, 2.0, (False,) * len(words)
    generated = bank.get("generated_chatter") or {}
    norm = parser.grammar["normalize"]
    slots = {"character": norm.get("character_words", []),
             "intensifier": norm.get("intensifiers", []), **generated.get("slots", {})}  # fmt: skip
    rng = names.rng
    for template in generated.get("templates", []):
        seen: set[str] = set()
        for _ in range(per_template // 2):
            words = parser.normalize(_fill_chatter(template, slots, rng)).split()
            if words and " ".join(words) not in seen:
                seen.add(" ".join(words))
                # no tags: the tagger still finds a name in "it is a tough cookie" (as in
                # "it is a red cup"); the classifier learns which words make it talk
                yield words, None, "other", False, 0.5, (False,) * len(words)


_OPTIONAL = re.compile(r"\[([^\[\]]*)\]")
_SLOT = re.compile(r"\{(\w+)\}")


def _fill_chatter(template: str, slots: dict[str, list[str]], rng: random.Random) -> str:
    """One random sentence of a generated-chatter template: ``[words]`` said or not,
    ``{slot}`` a random word of the slot's list (slots may hold slots), ``{a}`` "a" or "an"
    for the word after it."""
    text = template
    for _ in range(4):
        text = _OPTIONAL.sub(lambda m: m.group(1) if rng.random() < 0.5 else "", text)
        text = _SLOT.sub(
            lambda m: m.group(0) if m.group(1) == "a" else rng.choice(slots[m.group(1)]), text
        )
        if not _SLOT.search(text.replace("{a}", "")):
            break
    words = text.split()
    out = []
    for i, word in enumerate(words):
        if word == "{a}":
            nxt = words[i + 1] if i + 1 < len(words) else ""
            word = "an" if nxt[:1] in tuple("aeiou") else "a"
        out.append(word)
    return " ".join(out)


def _locate(words: list[str], label: str) -> list[str] | None:
    """BIO tags for a label found in the words (a plural in the text matches its singular)."""
    want = label.split()

    def same(w: str, lw: str) -> bool:
        return w == lw or (len(lw) > 3 and w.startswith(lw[:-1]) and len(w) - len(lw) <= 2)

    for i in range(len(words) - len(want) + 1):
        if all(same(words[i + k], lw) for k, lw in enumerate(want)):
            tags = ["O"] * len(words)
            tags[i] = "B-name"
            for k in range(1, len(want)):
                tags[i + k] = "I-name"
            return tags
    return None


def _class_of(intent: str, kind: str | None) -> str:
    return {"rename": "rename", "undo": "undo"}.get(kind or "", intent)


def _project_examples(parser: UtteranceParser) -> Iterator[Example]:
    """The project's phrasing sets, chatter sets and scenario turns (issue 23's dev half is
    for calibration and its heldout half for measuring: neither is trained on)."""
    tests = ROOT / "tests" / "data"
    for path in sorted(tests.glob("phrasings_en*.yaml")):
        if any(m in path.name for m in MEASURED_SETS):
            continue
        for e in yaml.safe_load(path.read_text(encoding="utf-8"))["phrasings"]:
            yield _labelled(parser, e["text"], e["intent"], e.get("label"), e.get("kind"))
    for path in sorted(tests.glob("chatter_en*.yaml")):
        if any(m in path.name for m in MEASURED_SETS):
            continue
        for text in yaml.safe_load(path.read_text(encoding="utf-8"))["chatter"]:
            yield _labelled(parser, text, "other", None, None)
    for path in sorted((ROOT / "scenarios").rglob("*.yaml")):
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
        for turn in (doc or {}).get("turns", []) if isinstance(doc, dict) else []:
            expect = turn.get("expect") or {}
            if isinstance(turn.get("say"), str) and "intent" in expect:
                yield _labelled(parser, turn["say"], expect["intent"], expect.get("label"), None)


def _labelled(
    parser: UtteranceParser, text: str, intent: str, label: str | None, kind: str | None
) -> Example:
    words = parser.normalize(text).split()
    tags: list[str] | None = ["O"] * len(words)
    if label:
        tags = _locate(words, parser.normalize(label))
    caps = tuple(capitals(words, text))
    return words, tags, _class_of(intent, kind), text.rstrip().endswith("?"), 3.0, caps


def build_examples(seed: int = 0, per_template: int = 6) -> list[Example]:
    """The whole training set, in a fixed order for a seed."""
    rng = random.Random(seed)
    parser = UtteranceParser(lexicon="none", trained="none")
    parser.setup()
    names = Names(rng)
    out = list(_grammar_examples(parser, names, rng, per_template))
    out += _paraphrase_examples(parser, names, per_template * 4)
    out += _project_examples(parser)
    return [e for e in out if e[0]]


# -- training -----------------------------------------------------------------------------


def train(seed: int = 0, per_template: int = 6, c: float = 4.0) -> dict[str, Any]:
    """Fit both models and return the JSON document the parser ships."""
    import sklearn
    import sklearn_crfsuite
    from sklearn.feature_extraction import DictVectorizer
    from sklearn.linear_model import LogisticRegression

    examples = build_examples(seed, per_template)
    tagged = [e for e in examples if e[1] is not None]
    crf = sklearn_crfsuite.CRF(
        algorithm="lbfgs", c1=0.05, c2=0.05, max_iterations=200, all_possible_transitions=True
    )
    crf.fit(
        [[dict.fromkeys(fs, 1.0) for fs in token_features(e[0], e[3], e[5])] for e in tagged],
        [e[1] for e in tagged],
    )
    # The classifier sees the CRF's own tags (as at run time), not the gold ones.
    predicted = crf.predict(
        [
            [dict.fromkeys(fs, 1.0) for fs in token_features(w, q, c)]
            for w, _, _, q, _, c in examples
        ]
    )
    vec = DictVectorizer()
    x = vec.fit_transform(
        [
            dict.fromkeys(intent_features(w, list(tags), q), 1.0)
            for (w, _, _, q, _, _), tags in zip(examples, predicted, strict=True)
        ]
    )
    y = [e[2] for e in examples]
    clf = LogisticRegression(C=c, max_iter=3000, random_state=seed)
    clf.fit(x, y, sample_weight=[e[4] for e in examples])
    names = vec.get_feature_names_out()
    weights = {
        str(names[j]): [round(float(w), 4) for w in clf.coef_[:, j]]
        for j in range(len(names))
        if float(abs(clf.coef_[:, j]).max()) >= 0.005
    }
    state: dict[str, dict[str, float]] = {}
    for (attr, tag), w in crf.state_features_.items():
        if abs(w) >= 0.005:
            state.setdefault(attr, {})[tag] = round(float(w), 4)
    transition: dict[str, dict[str, float]] = {}
    for (a, b), w in crf.transition_features_.items():
        transition.setdefault(a, {})[b] = round(float(w), 4)
    doc: dict[str, Any] = {
        "format": FORMAT,
        "classes": [str(k) for k in clf.classes_],
        "intercept": [round(float(b), 4) for b in clf.intercept_],
        "weights": weights,
        "crf_state": state,
        "crf_transition": transition,
        "temperature": 1.0,
        "info": {
            "examples": len(examples),
            "tagged": len(tagged),
            "seed": seed,
            "per_template": per_template,
            "C": c,
            "scikit-learn": sklearn.__version__,
            "tags": list(TAGS),
        },
    }
    doc["temperature"] = _fit_temperature(doc)
    return doc


def _fit_temperature(doc: dict[str, Any]) -> float:
    """The temperature that minimises the log loss on the dev halves of the measured sets
    (phrasings and chatter of issue 23 and rounds 6 to 9; never a held-out half), where the
    grammar's coverage ends and the classifier's begins."""
    from teachbot.dialogue.trained import TrainedModel

    parser = UtteranceParser(lexicon="none", trained="none")
    parser.setup()
    model = TrainedModel(doc, "training")
    items = []
    for path in sorted((ROOT / "tests" / "data").glob("*_en*.yaml")):
        if not any(m in path.name for m in MEASURED_SETS):
            continue
        doc_ = yaml.safe_load(path.read_text("utf-8"))
        items += [
            (e["text"], _class_of(e["intent"], e.get("kind")))
            for e in doc_.get("phrasings", [])
            if e.get("split") == "dev"
        ]
        chatter = doc_.get("chatter")
        items += [
            (t, "other") for t in (chatter.get("dev", []) if isinstance(chatter, dict) else [])
        ]
    logits = []
    for text, want in items:
        words = parser.normalize(text).split()
        model.temperature = 1.0
        tags = model.tag(words, text.endswith("?"), capitals(words, text))
        probs = model.classify(words, tags, text.endswith("?"))
        logits.append(([math.log(max(p, 1e-12)) for p in probs], model.classes.index(want)))

    def loss(t: float) -> float:
        total = 0.0
        for z, k in logits:
            top = max(z)
            norm = math.log(sum(math.exp((v - top) / t) for v in z))
            total -= (z[k] - top) / t - norm
        return total / len(logits)

    return min((0.5 + 0.1 * i for i in range(36)), key=loss)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=DATA / "trained_en.json")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--per-template", type=int, default=6)
    ap.add_argument("-C", type=float, default=4.0, dest="c")
    args = ap.parse_args(argv)
    doc = train(args.seed, args.per_template, args.c)
    args.out.write_text(json.dumps(doc, separators=(",", ":"), sort_keys=True), "utf-8")
    info = doc["info"]
    print(
        f"{args.out}: {info['examples']} examples ({info['tagged']} tagged), "
        f"{len(doc['weights'])} classifier features, {len(doc['crf_state'])} tagger "
        f"features, temperature {doc['temperature']:.2f}, "
        f"{args.out.stat().st_size / 1e6:.2f} MB",
        file=sys.stderr,
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
