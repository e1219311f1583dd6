"""The trained parser behind the grammar: an intent classifier and a name (slot) tagger.

Snips NLU's design: the deterministic templates answer when they match; otherwise a
multinomial logistic regression over word n-grams says the intent, with a probability, and a
linear-chain CRF tags the object name's words (BIO tags for ``name`` and ``wrong``, the old
name of a rename). Both are trained by ``python -m teachbot.dialogue.train`` (scikit-learn and
sklearn-crfsuite, at training time only) and shipped as their weights in one JSON file,
``dialogue/data/trained_<language>.json``: inference here is dictionary look-ups, a softmax and
a Viterbi pass in plain Python, so loading costs milliseconds, a parse well under one, and
nothing is pickled (a pickle would tie the model to one scikit-learn version) or downloaded.

The features are written once, here, and used by both the training and the parser.
"""

from __future__ import annotations

import itertools
import json
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from teachbot.common import TeachbotError

__all__ = [
    "TAGS",
    "ModelError",
    "TrainedGuess",
    "TrainedModel",
    "intent_features",
    "load_model",
    "token_features",
]

#: BIO tags of the slot tagger.
TAGS = ("O", "B-name", "I-name", "B-wrong", "I-wrong")
#: Format of the shipped file; a file of another format is refused, not misread.
FORMAT = 1


class ModelError(TeachbotError, ValueError):
    """A trained-parser file that cannot be used."""


def token_features(words: list[str], question: bool, caps: Sequence[bool] = ()) -> list[list[str]]:
    """The CRF's features of each word: the word, its neighbours, and whether it was written
    with a capital past the sentence's start (a proper name: "call the bear Teddy")."""
    padded = ["<s2>", "<s>", *words, "</s>", "</s2>"]
    out = []
    for i, word in enumerate(words):
        j = i + 2
        p1, p2, n1, n2 = padded[j - 1], padded[j - 2], padded[j + 1], padded[j + 2]
        feats = [
            "b",
            f"w={word}",
            f"p1={p1}",
            f"p2={p2}",
            f"n1={n1}",
            f"n2={n2}",
            f"p2p1={p2}|{p1}",
            f"p1w={p1}|{word}",
            f"wn1={word}|{n1}",
            f"n1n2={n1}|{n2}",
        ]
        if len(word) > 4:  # (a short word's ending is a word: "hat" in "what", "that")
            feats.append(f"s3={word[-3:]}")
        if i == 0:
            feats.append("first")
        if i == len(words) - 1:
            feats.append("last")
        if question:
            feats.append("q")
        if i < len(caps) and caps[i]:
            feats += ["cap", f"capp1={p1}"]
        out.append(feats)
    return out


def intent_features(words: list[str], tags: list[str], question: bool) -> list[str]:
    """The classifier's features: word uni- and bigrams, and n-grams of the utterance with the
    tagged name replaced by a placeholder ("this is NAME"), so that the frame decides, not the
    name; a question mark, the first and the last word."""
    masked: list[str] = []
    for word, tag in zip(words, tags, strict=True):
        slot = tag[2:] if tag != "O" else ""
        if slot:
            if tag.startswith("B-") or not masked or masked[-1] != f"<{slot}>":
                masked.append(f"<{slot}>")
        else:
            masked.append(word)
    feats = [f"u={w}" for w in words]
    feats += [f"b={a}|{b}" for a, b in zip(["<s>", *words], [*words, "</s>"], strict=True)]
    seq = ["<s>", *masked, "</s>"]
    feats += [f"m={w}" for w in masked]
    feats += [f"mb={a}|{b}" for a, b in itertools.pairwise(seq)]
    feats += [f"mt={a}|{b}|{c}" for a, b, c in zip(seq, seq[1:], seq[2:], strict=False)]
    feats.append(f"f={seq[1]}")
    feats.append(f"l={seq[-2]}")
    feats.append(f"n={min(len(words), 8)}")
    if question:
        feats.append("q")
    return feats


@dataclass(frozen=True)
class TrainedGuess:
    """What the trained parser makes of one utterance."""

    intents: tuple[tuple[str, float], ...]
    """(class, calibrated probability), most probable first: the intents plus ``rename`` and
    ``undo`` (a correct of kind rename, a deny of kind undo)."""
    name: str | None
    """The words tagged as the name, joined; None if none."""
    wrong: str | None
    """The words tagged as the old or wrong name."""


class TrainedModel:
    """The shipped weights, and inference over them."""

    def __init__(self, data: dict[str, Any], source: str) -> None:
        try:
            if data.get("format") != FORMAT:
                raise ModelError(f"{source}: format {data.get('format')!r}, want {FORMAT}")
            self.classes: list[str] = list(data["classes"])
            self.intercept: list[float] = [float(x) for x in data["intercept"]]
            self.weights: dict[str, list[float]] = data["weights"]
            self.temperature = float(data.get("temperature", 1.0))
            self.state: dict[str, dict[str, float]] = data["crf_state"]
            self.transition: dict[str, dict[str, float]] = data["crf_transition"]
            self.info: dict[str, Any] = dict(data.get("info", {}))
        except (KeyError, TypeError, ValueError) as exc:
            raise ModelError(f"{source}: not a trained-parser file ({exc})") from None
        if len(self.intercept) != len(self.classes):
            raise ModelError(f"{source}: {len(self.classes)} classes, {len(self.intercept)} biases")

    def tag(self, words: list[str], question: bool, caps: Sequence[bool] = ()) -> list[str]:
        """The most probable BIO tags (Viterbi over the CRF's weights)."""
        if not words:
            return []
        feats = token_features(words, question, caps)
        scores = []
        for fs in feats:
            row = dict.fromkeys(TAGS, 0.0)
            for f in fs:
                for tag, w in self.state.get(f, {}).items():
                    row[tag] += w
            scores.append(row)
        best = [dict(scores[0])]
        back: list[dict[str, str]] = []
        for row in scores[1:]:
            prev = best[-1]
            cur: dict[str, float] = {}
            ptr: dict[str, str] = {}
            for tag in TAGS:
                src = max(TAGS, key=lambda p: prev[p] + self.transition.get(p, {}).get(tag, 0.0))
                cur[tag] = prev[src] + self.transition.get(src, {}).get(tag, 0.0) + row[tag]
                ptr[tag] = src
            best.append(cur)
            back.append(ptr)
        last = max(TAGS, key=lambda t: best[-1][t])
        path = [last]
        for ptr in reversed(back):
            path.append(ptr[path[-1]])
        return path[::-1]

    def classify(self, words: list[str], tags: list[str], question: bool) -> list[float]:
        """Calibrated class probabilities (softmax of the logits over the temperature)."""
        logits = list(self.intercept)
        for f in intent_features(words, tags, question):
            w = self.weights.get(f)
            if w is not None:
                for k, x in enumerate(w):
                    logits[k] += x
        top = max(logits)
        exps = [math.exp((x - top) / self.temperature) for x in logits]
        total = sum(exps)
        return [e / total for e in exps]

    def guess(self, words: list[str], question: bool, caps: Sequence[bool] = ()) -> TrainedGuess:
        """Intent probabilities and the tagged names of a normalised utterance."""
        tags = _split_at_capitals(self.tag(words, question, caps), caps)
        probs = self.classify(words, tags, question)
        ranked = sorted(zip(self.classes, probs, strict=True), key=lambda cp: -cp[1])
        return TrainedGuess(tuple(ranked), _span(words, tags, "name"), _span(words, tags, "wrong"))


def capitals(words: list[str], text: str) -> list[bool]:
    """Which normalised words the raw text wrote with a capital past its first word ("I"
    aside)."""
    raw = re.findall(r"[\w'-]+", text)
    capital = {w.lower() for w in raw[1:] if w[:1].isupper() and w != "I"}
    return [w in capital for w in words]


def _split_at_capitals(tags: list[str], caps: Sequence[bool]) -> list[str]:
    """A name span whose words turn capitalised part way ("the bear Teddy") is two names: the
    old one, then the proper name it gets ("call the bear Teddy"), when no old name is tagged
    already. A capital letter starts a proper name; the tagger alone cannot see where."""
    if not caps or any(t.endswith("-wrong") for t in tags):
        return tags
    start = next((i for i, t in enumerate(tags) if t == "B-name"), None)
    if start is None:
        return tags
    end = start + 1
    while end < len(tags) and tags[end] == "I-name":
        end += 1
    turn = next((i for i in range(start + 1, end) if caps[i] and not caps[i - 1]), None)
    if turn is None or any(caps[start:turn]):
        return tags
    out = list(tags)
    out[start:turn] = ["B-wrong"] + ["I-wrong"] * (turn - start - 1)
    out[turn] = "B-name"
    return out


def _span(words: list[str], tags: list[str], slot: str) -> str | None:
    """The first run of words tagged with ``slot``."""
    out: list[str] = []
    for word, tag in zip(words, tags, strict=True):
        if tag in (f"B-{slot}", f"I-{slot}") and not (out and tag.startswith("B-")):
            out.append(word)
        elif out:
            break
    return " ".join(out) or None


def model_path(language: str) -> Path | None:
    """The bundled model's file, or None when this language has none."""
    path = resources.files("teachbot.dialogue").joinpath("data", f"trained_{language}.json")
    return Path(str(path)) if path.is_file() else None


def load_model(path: str | Path) -> TrainedModel:
    """Read a trained-parser file; ModelError names the file on any problem."""
    source = str(path)
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise ModelError(f"{source}: cannot read the trained parser ({exc})") from None
    if not isinstance(data, dict):
        raise ModelError(f"{source}: not a trained-parser file")
    return TrainedModel(data, source)
