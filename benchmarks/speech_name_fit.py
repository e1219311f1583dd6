"""Fit the name score of ``dialogue/hearing.py`` (``NAME_WEIGHTS``) on a dev dump, and show
what each threshold would cost.

    python benchmarks/speech_neural.py --set dev --noise clean,pink10 --dump dev.jsonl
    python benchmarks/speech_name_fit.py dev.jsonl [--model tiny.en] [--C 1.0]

Every recognised turn that names an object (teach, correct, verify, forget) gives
:func:`teachbot.dialogue.hearing.name_features` and whether the name was right. A logistic
regression (scikit-learn, L2, ``C``) is fitted on them; then, for thresholds on its
probability, the wrong teaches and corrections it would let through (false teaches) and the
right names it would ask back. The operating point is the lowest threshold with no false
teach on the dump; the printed ``NameWeights`` move the intercept so that this point is the
dialogue's ``confirm_name_below`` (0.8): paste them into ``dialogue/hearing.py``. Only ever
run it on the dev phrases (``--set dev``): the held-out set is the number reported.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from teachbot.dialogue.config import DialogueConfig  # noqa: E402
from teachbot.dialogue.hearing import (  # noqa: E402
    ROUND6_WEIGHTS,
    ROUND7_WEIGHTS,
    NameWeights,
    heard_score,
    name_features,
    name_score,
)
from teachbot.dialogue.understanding import UtteranceParser  # noqa: E402
from teachbot.perception.events import Utterance  # noqa: E402

FEATURES = ("confidence", "prior", "agree", "rival", "margin")
#: Round 6's four (round 7 adds the beam's margin).
ROUND6 = FEATURES[:4]
BELOW = DialogueConfig().confirm_name_below


def logit(p: float) -> float:
    return math.log(p / (1.0 - p))


def shipped(x: np.ndarray, y: np.ndarray, teach: np.ndarray) -> None:
    """Round 6's and round 7's scores side by side: false teaches and right names asked at
    each threshold (``confirm_name_below``), on the same turns."""
    scores = {
        name: np.array([name_score(dict(zip(FEATURES, row, strict=True)), w) for row in x])
        for name, w in (("round 6", ROUND6_WEIGHTS), ("round 7", ROUND7_WEIGHTS))
    }
    print(f"{len(y)} named turns, {int((~y).sum())} wrong")
    print()
    print("| confirm_name_below | " + " | ".join(
        f"{n}: false teaches / right asked" for n in scores) + " |")  # fmt: skip
    print("|---|---|---|")
    for t in (0.5, 0.6, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95):
        cells = [
            f"{int(((s >= t) & ~y & teach).sum())} / {int(((s < t) & y).sum())} of {int(y.sum())}"
            for s in scores.values()
        ]
        print(f"| {t:.2f} | " + " | ".join(cells) + " |")


def no_false_teach_cost(p: np.ndarray, y: np.ndarray, teach: np.ndarray) -> int:
    """Right names asked at the lowest threshold that lets no wrong teach through."""
    safe = [t for t in np.unique(p) if not ((p >= t) & ~y & teach).any()]
    point = float(min(safe)) if safe else 1.0
    return int(((p < point) & y).sum())


def cross_validated(
    x: np.ndarray, y: np.ndarray, teach: np.ndarray, groups: list[str], c: float
) -> int:
    """:func:`no_false_teach_cost` of out-of-fold scores, the folds split by phrase (every
    style and noise of a phrase in one fold), so features are compared on turns no fit saw."""
    from sklearn.linear_model import LogisticRegression
    from sklearn.model_selection import GroupKFold

    p = np.zeros(len(y))
    for train, test in GroupKFold(5).split(x, y, groups):
        fitted = LogisticRegression(C=c, max_iter=1000).fit(x[train], y[train])
        p[test] = fitted.predict_proba(x[test])[:, 1]
    return no_false_teach_cost(p, y, teach)


def main() -> None:
    from sklearn.linear_model import LogisticRegression

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dumps", nargs="+", type=Path)
    ap.add_argument("--model", default="tiny.en", help="the dump's variant to fit on")
    ap.add_argument("--C", type=float, default=1.0, help="inverse L2 strength")
    ap.add_argument(
        "--shipped",
        action="store_true",
        help="no fitting: round 6's and round 7's weights at each confirm_name_below (any dump)",
    )
    ap.add_argument("--noise", default="", help="only this noise's rows (clean, pink10)")
    ap.add_argument(
        "--features",
        default=",".join(FEATURES),
        help="the features to fit (the others get weight 0; round 6: " + ",".join(ROUND6) + ")",
    )
    args = ap.parse_args()
    parser = UtteranceParser()
    parser.setup()
    xs, ys, teaches, old, groups = [], [], [], [], []
    for dump in args.dumps:
        for line in dump.read_text(encoding="utf-8").splitlines():
            r = json.loads(line)
            if r["model"] != args.model or len(r["utterances"]) != 1:
                continue
            if args.noise and r["noise"] != args.noise:
                continue
            u = Utterance.from_dict(r["utterances"][0])
            parse = parser.parse(u.text)
            f = name_features(u, parse, parser)
            if f is None:
                continue
            xs.append([f[k] for k in FEATURES])
            ys.append(parse.label == r["label"])
            teaches.append(str(parse.intent) in ("teach", "correct"))
            groups.append(r["text"])
            old.append(heard_score(u, parse, parser.lexicon))
    x, y, teach = np.array(xs), np.array(ys), np.array(teaches)
    if args.shipped:
        return shipped(x, y, teach)
    chosen = args.features.split(",")
    columns = [FEATURES.index(k) for k in chosen]
    print("phrase-grouped 5-fold cross-validation (right names asked at no false teach):")
    for name, cols in (
        ("round 6's features", [FEATURES.index(k) for k in ROUND6]),
        ("these features", columns),
    ):
        print(
            f"  {name}: {cross_validated(x[:, cols], y, teach, groups, args.C)} of {int(y.sum())}"
        )
    x = x[:, columns]
    model = LogisticRegression(C=args.C, max_iter=1000).fit(x, y)
    p = model.predict_proba(x)[:, 1]
    print(f"{len(y)} named turns, {int((~y).sum())} wrong ({int((~y & teach).sum())} teaches)")
    print()
    print("| score | asked below | false teaches | wrong, asked | right, asked |")
    print("|---|---|---|---|---|")
    for name, score in (("old (confidence x prior)", np.array(old)), ("fitted", p)):
        for t in (0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95):
            if name.startswith("old") and t != BELOW:
                continue
            false = int(((score >= t) & ~y & teach).sum())
            caught = int(((score < t) & ~y).sum())
            asked = int(((score < t) & y).sum())
            print(f"| {name} | {t:.2f} | {false} | {caught} | {asked} of {int(y.sum())} |")
    safe = [t for t in np.unique(p) if not ((p >= t) & ~y & teach).any()]
    point = float(min(safe)) if safe else 0.99
    w = dict.fromkeys(FEATURES, 0.0) | dict(
        zip(chosen, (float(c) for c in model.coef_[0]), strict=True)
    )
    intercept = float(model.intercept_[0]) - logit(min(point, 0.999)) + logit(BELOW)
    print()
    asked = int(((p < point) & y).sum())
    print(
        f"operating point: p >= {point:.3f} (no false teach on this dump) -> {BELOW}; "
        f"right names asked there: {asked} of {int(y.sum())}"
    )
    weights = NameWeights(round(intercept, 3), **{k: round(v, 3) for k, v in w.items()})
    print(f"NAME_WEIGHTS = {weights!r}")


if __name__ == "__main__":
    main()
