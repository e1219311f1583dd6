"""Options of ``incremental-lda`` measured on the paper's protocol, one learning pass per fold.

The mixture's temperature ``tau``, the mean's share ``mean_weight``, the covariance
``shrinkage`` and how the clusters' part weighs its clusters (by view count, or uniformly)
act only at prediction, so every fold learns its stream once per reorganisation
``criterion`` (what is kept when the 20-vector bound is hit) and each prediction option is
read off the same memory. Accuracy per option at 50% / 100% of the stream, averaged over the
leave-one-group-out folds, as ``teachbot eval`` reports it; the default row is marked.

    python benchmarks/lda_options.py --dataset icub --descriptor hcrgb --seed 7   # dev seed
    python benchmarks/lda_options.py --seed 0 --criteria paper --options 0.5,0.75,1e-3,uniform
"""

from __future__ import annotations

import argparse
import itertools
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from open_set import features

from teachbot.memory import make_learner
from teachbot.memory.distances import auto_distance
from teachbot.memory.evaluation.protocol import _checkpoints, _fold_stream
from teachbot.memory.learners.lda import IncrementalLDA

TAUS = (0.1, 0.25, 0.5, 1.0)
MEAN_WEIGHTS = (0.25, 0.5, 0.75)
SHRINKAGES = (1e-4, 1e-3, 1e-2)
CLUSTER_WEIGHTS = ("views", "uniform")
FRACTIONS = (0.5, 1.0)
DEFAULT: tuple[float, float, float, str] = (0.25, 0.5, 1e-4, "views")


def _set_option(
    learner: IncrementalLDA, tau: float, mean_weight: float, shrinkage: float, weights: str
) -> None:
    learner.tau, learner.mean_weight = tau, mean_weight
    if learner.shrinkage != shrinkage:
        learner.shrinkage = shrinkage
        learner._whitener = None
    learner.cluster_weights = weights
    learner._packed = None


Option = tuple[float, float, float, str]


def parse_option(text: str) -> Option:
    """``tau,mean_weight,shrinkage,weights``, e.g. ``0.5,0.75,1e-3,uniform``."""
    tau, mean_weight, shrinkage, weights = text.split(",")
    if weights not in CLUSTER_WEIGHTS:
        raise argparse.ArgumentTypeError(f"cluster weights must be one of {CLUSTER_WEIGHTS}")
    return float(tau), float(mean_weight), float(shrinkage), weights


def measure(
    dataset: str,
    descriptor: str,
    seed: int,
    criteria: list[str],
    options: list[Option] | None = None,
) -> dict[tuple[object, ...], list[float]]:
    """(criterion, tau, mean_weight, shrinkage, weights) -> accuracy at each fraction;
    ``options`` None: the whole grid."""
    xs, labels, groups = features(dataset, descriptor)
    unique_groups = sorted(set(groups.tolist()))
    if options is None:
        options = list(itertools.product(TAUS, MEAN_WEIGHTS, SHRINKAGES, CLUSTER_WEIGHTS))
    elif DEFAULT not in options:
        options = [DEFAULT, *options]
    sums: dict[tuple[object, ...], np.ndarray] = {}
    for fold in range(len(unique_groups)):
        stream = _fold_stream(groups, unique_groups, fold, seed)
        test = np.flatnonzero(groups == unique_groups[fold])
        points = _checkpoints(len(stream), FRACTIONS)
        for criterion in criteria:
            learner = make_learner(
                "incremental-lda", distance=auto_distance(descriptor), criterion=criterion
            )
            if not isinstance(learner, IncrementalLDA):
                raise TypeError("incremental-lda is not an IncrementalLDA")
            column = 0
            for position, index in enumerate(stream, start=1):
                learner.learn_one(xs[index], str(labels[index]))
                if position not in points:
                    continue
                for option in options:
                    _set_option(learner, *option)
                    predicted = learner.predict_many(xs[test])
                    right = float(np.mean(np.asarray(predicted, dtype=object) == labels[test]))
                    key = (criterion, *option)
                    sums.setdefault(key, np.zeros(len(FRACTIONS)))[column] += right
                column += 1
            print(f"fold {fold + 1}/{len(unique_groups)} {criterion}", file=sys.stderr, flush=True)
    return {key: (value / len(unique_groups)).tolist() for key, value in sums.items()}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dataset", default="icub")
    parser.add_argument("--descriptor", default="hcrgb")
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--criteria", nargs="+", default=["paper", "mindist"])
    parser.add_argument("--top", type=int, default=15)
    parser.add_argument(
        "--options",
        nargs="+",
        type=parse_option,
        help="only these (tau,mean_weight,shrinkage,weights) and the default; default: grid",
    )
    args = parser.parse_args()
    results = measure(args.dataset, args.descriptor, args.seed, args.criteria, args.options)
    ranked = sorted(results.items(), key=lambda kv: -(kv[1][0] + kv[1][1]))
    print(f"{args.dataset} / {args.descriptor}, seed {args.seed}: incremental-lda options")
    print("| criterion | tau | mean_weight | shrinkage | cluster weights | acc@0.5 | acc@1.0 |")
    print("|---|---|---|---|---|---|---|")
    shown = ranked[: args.top] + [kv for kv in ranked[args.top :] if kv[0][1:] == DEFAULT]
    for key, (half, full) in shown:
        mark = " (default)" if key[1:] == DEFAULT else ""
        cells = " | ".join(str(v) for v in key)
        print(f"| {cells}{mark} | {half:.3f} | {full:.3f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
