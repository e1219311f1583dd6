"""The paper's evaluation protocol on precomputed descriptors.

Leave-one-group-out: each group (user, session, viewpoint sector) is held out once; the
other groups are streamed one after another, in sorted order, each shuffled by the seed.
Every learner sees the same stream; accuracy on the held-out group is measured after
every fraction of the stream (the paper reports 50% and 100%). Test views of a class not
yet streamed count as errors.

Offline learners (``offline-knn``, ``offline-svm``) are trained in a batch on the stream so
far at each checkpoint, which is what learn_one followed by a prediction does for them.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from memory.base import ObjectLearner

__all__ = ["DEFAULT_FRACTIONS", "FoldResult", "MethodResult", "plot_report", "run_protocol"]

DEFAULT_FRACTIONS = tuple(round(0.1 * i, 1) for i in range(1, 11))

#: How many held-out views per fold are timed one by one for ``predict_ms``.
_TIMED_PREDICTIONS = 50


@dataclass(frozen=True)
class FoldResult:
    """One held-out group."""

    group: str
    """The held-out group."""
    n_train: int
    """Length of the training stream."""
    n_test: int
    """Views of the held-out group."""
    accuracy: dict[str, float]
    """Accuracy on the held-out group after each fraction of the stream ("0.5": 0.31)."""
    stored_vectors: int
    """Vectors the learner kept at the end of the stream."""
    max_vectors_per_class: int
    """The most vectors one class kept at the end of the stream."""

    def as_dict(self) -> dict[str, Any]:
        return {
            "group": self.group,
            "n_train": self.n_train,
            "n_test": self.n_test,
            "accuracy": self.accuracy,
            "stored_vectors": self.stored_vectors,
            "max_vectors_per_class": self.max_vectors_per_class,
        }


@dataclass(frozen=True)
class MethodResult:
    """One learner over all folds, as the eval JSON reports it."""

    accuracy: dict[str, float]
    """Mean over folds of the accuracy after each fraction of the stream."""
    per_fold: list[FoldResult] = field(default_factory=list)
    """Each fold's numbers."""
    stored_vectors: int = 0
    """Vectors kept at the end of the stream, mean over folds, rounded."""
    max_vectors_per_class: int = 0
    """The most vectors one class kept, over all folds."""
    learn_ms: float = 0.0
    """Median over folds of the mean learn_one time per view."""
    predict_ms: float = 0.0
    """Median time of one predict_one call (timed on held-out views at the end)."""

    def as_dict(self) -> dict[str, Any]:
        return {
            "accuracy": self.accuracy,
            "per_fold": [f.as_dict() for f in self.per_fold],
            "stored_vectors": self.stored_vectors,
            "max_vectors_per_class": self.max_vectors_per_class,
            "learn_ms": round(self.learn_ms, 4),
            "predict_ms": round(self.predict_ms, 4),
        }


def _key(fraction: float) -> str:
    return f"{fraction:.1f}" if round(fraction, 1) == fraction else f"{fraction:g}"


def _checkpoints(n: int, fractions: Sequence[float]) -> dict[int, list[str]]:
    """Stream position (views learnt) -> fraction keys measured there."""
    points: dict[int, list[str]] = {}
    for fraction in fractions:
        if not 0.0 < fraction <= 1.0:
            raise ValueError(f"stream fractions must be in (0, 1], got {fraction}")
        position = max(1, math.ceil(fraction * n - 1e-9))
        points.setdefault(position, []).append(_key(fraction))
    return points


def run_protocol(
    features: np.ndarray,
    labels: Sequence[str],
    groups: Sequence[str],
    methods: Mapping[str, Callable[[], ObjectLearner]],
    fractions: Sequence[float] = DEFAULT_FRACTIONS,
    seed: int = 0,
    on_step: Callable[[str, str], None] | None = None,
) -> dict[str, MethodResult]:
    """Run every method over the leave-one-group-out folds; results by method name.

    ``methods`` maps a name to a factory of a fresh learner. ``on_step(method, group)`` is
    called after each method finishes a fold (for a progress bar).
    """
    features = np.asarray(features, dtype=np.float64)
    labels_arr = np.asarray(labels, dtype=object)
    groups_arr = np.asarray(groups, dtype=object)
    if features.ndim != 2 or len(features) != len(labels_arr) or len(labels_arr) != len(groups_arr):
        raise ValueError("features, labels and groups must have one row per view")
    unique_groups = sorted(set(groups_arr.tolist()))
    if len(unique_groups) < 2:
        raise ValueError("leave-one-group-out needs at least two groups")
    folds: dict[str, list[FoldResult]] = {name: [] for name in methods}
    learn_ms: dict[str, list[float]] = {name: [] for name in methods}
    predict_ms: dict[str, list[float]] = {name: [] for name in methods}
    for fold_index, held_out in enumerate(unique_groups):
        rng = np.random.default_rng([seed, fold_index])
        stream: list[int] = []
        for group in unique_groups:
            if group != held_out:
                members = np.flatnonzero(groups_arr == group)
                stream.extend(rng.permutation(members).tolist())
        test = np.flatnonzero(groups_arr == held_out)
        checkpoints = _checkpoints(len(stream), fractions)
        for name, factory in methods.items():
            learner = factory()
            accuracy: dict[str, float] = {}
            learn_time = 0.0
            for position, index in enumerate(stream, start=1):
                start = time.perf_counter()
                learner.learn_one(features[index], str(labels_arr[index]))
                learn_time += time.perf_counter() - start
                if position in checkpoints:
                    predicted = learner.predict_many(features[test])
                    correct = np.mean(
                        [p == t for p, t in zip(predicted, labels_arr[test], strict=True)]
                    )
                    for key in checkpoints[position]:
                        accuracy[key] = float(correct)
            timed = []
            for index in test[:_TIMED_PREDICTIONS]:
                start = time.perf_counter()
                learner.predict_one(features[index])
                timed.append(time.perf_counter() - start)
            stats = learner.stats()
            folds[name].append(
                FoldResult(
                    held_out,
                    len(stream),
                    len(test),
                    accuracy,
                    stats.stored_vectors,
                    stats.max_vectors_per_class,
                )
            )
            learn_ms[name].append(1000.0 * learn_time / max(1, len(stream)))
            predict_ms[name].append(1000.0 * float(np.median(timed)) if timed else 0.0)
            if on_step is not None:
                on_step(name, held_out)
    results: dict[str, MethodResult] = {}
    for name, per_fold in folds.items():
        keys = per_fold[0].accuracy.keys()
        results[name] = MethodResult(
            accuracy={k: float(np.mean([f.accuracy[k] for f in per_fold])) for k in keys},
            per_fold=per_fold,
            stored_vectors=round(float(np.mean([f.stored_vectors for f in per_fold]))),
            max_vectors_per_class=max(f.max_vectors_per_class for f in per_fold),
            learn_ms=float(np.median(learn_ms[name])),
            predict_ms=float(np.median(predict_ms[name])),
        )
    return results


def plot_report(report: Mapping[str, Any], path: str) -> None:
    """Accuracy against stream fraction, one line per method (an eval JSON as input)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    for name, result in report["methods"].items():
        points = sorted((float(k), v) for k, v in result["accuracy"].items())
        ax.plot([p[0] for p in points], [p[1] for p in points], marker="o", label=name)
    ax.set_xlabel("fraction of the training stream")
    ax.set_ylabel("accuracy on the held-out group")
    ax.set_title(
        f"{report['dataset']} / {report['descriptor']} / {report['patches']} patches, "
        f"{report['folds']} folds"
    )
    ax.set_ylim(0.0, 1.0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
