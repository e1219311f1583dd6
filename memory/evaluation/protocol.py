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
import os
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from teachbot.memory.base import ObjectLearner
from teachbot.memory.evaluation.dataset import DatasetError

__all__ = ["DEFAULT_FRACTIONS", "FoldResult", "MethodResult", "plot_report", "run_protocol"]

DEFAULT_FRACTIONS = tuple(round(0.1 * i, 1) for i in range(1, 11))

#: Where learners that refit in a batch are measured (the points the paper reports).
BATCH_FRACTIONS = ("0.5", "1.0")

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
    fit_seconds: float | None = None
    """For learners that train a model (``fit_seconds``): seconds the last fit took."""

    def as_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "group": self.group,
            "n_train": self.n_train,
            "n_test": self.n_test,
            "accuracy": self.accuracy,
            "stored_vectors": self.stored_vectors,
            "max_vectors_per_class": self.max_vectors_per_class,
        }
        if self.fit_seconds is not None:
            out["fit_seconds"] = round(self.fit_seconds, 2)
        return out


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
            **self._fit_summary(),
        }

    def _fit_summary(self) -> dict[str, float]:
        fits = [f.fit_seconds for f in self.per_fold if f.fit_seconds is not None]
        return {"fit_seconds": round(float(np.median(fits)), 2)} if fits else {}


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


def _fold_stream(groups: np.ndarray, unique_groups: list[str], fold: int, seed: int) -> list[int]:
    rng = np.random.default_rng([seed, fold])
    stream: list[int] = []
    for group in unique_groups:
        if group != unique_groups[fold]:
            stream.extend(rng.permutation(np.flatnonzero(groups == group)).tolist())
    return stream


def _run_fold(
    fold: int,
    features: np.ndarray,
    labels: np.ndarray,
    groups: np.ndarray,
    unique_groups: list[str],
    methods: Mapping[str, Callable[[], ObjectLearner]],
    fractions: Sequence[float],
    seed: int,
    method_features: Mapping[str, np.ndarray] | None = None,
) -> dict[str, tuple[FoldResult, float, float]]:
    """One held-out group, every method: (result, learn ms per view, median predict ms)."""
    held_out = unique_groups[fold]
    stream = _fold_stream(groups, unique_groups, fold, seed)
    test = np.flatnonzero(groups == held_out)
    out: dict[str, tuple[FoldResult, float, float]] = {}
    all_features = features
    for name, factory in methods.items():
        features = (method_features or {}).get(name, all_features)
        learner = factory()
        wanted = fractions
        if getattr(learner, "refits_in_batch", False):
            wanted = [f for f in fractions if _key(f) in BATCH_FRACTIONS] or [max(fractions)]
        checkpoints = _checkpoints(len(stream), wanted)
        accuracy: dict[str, float] = {}
        learn_time = 0.0
        for position, index in enumerate(stream, start=1):
            start = time.perf_counter()
            learner.learn_one(features[index], str(labels[index]))
            learn_time += time.perf_counter() - start
            if position in checkpoints:
                predicted = learner.predict_many(features[test])
                correct = float(
                    np.mean([p == t for p, t in zip(predicted, labels[test], strict=True)])
                )
                for key in checkpoints[position]:
                    accuracy[key] = correct
        timed = []
        for index in test[:_TIMED_PREDICTIONS]:
            start = time.perf_counter()
            learner.predict_one(features[index])
            timed.append(time.perf_counter() - start)
        stats = learner.stats()
        result = FoldResult(
            held_out,
            len(stream),
            len(test),
            accuracy,
            stats.stored_vectors,
            stats.max_vectors_per_class,
            getattr(learner, "fit_seconds", None),
        )
        out[name] = (
            result,
            1000.0 * learn_time / max(1, len(stream)),
            1000.0 * float(np.median(timed)) if timed else 0.0,
        )
    return out


def _one_blas_thread() -> None:
    """Worker processes share the cores: threaded BLAS in each of them would thrash."""
    from threadpoolctl import threadpool_limits

    threadpool_limits(1)


def run_protocol(
    features: np.ndarray,
    labels: Sequence[str],
    groups: Sequence[str],
    methods: Mapping[str, Callable[[], ObjectLearner]],
    fractions: Sequence[float] = DEFAULT_FRACTIONS,
    seed: int = 0,
    on_fold: Callable[[str], None] | None = None,
    jobs: int = 1,
    method_features: Mapping[str, np.ndarray] | None = None,
) -> dict[str, MethodResult]:
    """Run every method over the leave-one-group-out folds; results by method name.

    ``methods`` maps a name to a factory of a fresh learner (picklable when ``jobs > 1``:
    folds then run in that many processes, and the times are measured under that load).
    Learners that refit in a batch (``refits_in_batch``, the SVM) are measured only at the
    paper's points, 50% and 100%. ``on_fold(group)`` is called as each fold finishes.
    ``method_features`` gives some methods their own rows (same views, other vectors).
    """
    features = np.asarray(features, dtype=np.float64)
    labels_arr = np.asarray(labels, dtype=object)
    groups_arr = np.asarray(groups, dtype=object)
    if features.ndim != 2 or len(features) != len(labels_arr) or len(labels_arr) != len(groups_arr):
        raise ValueError("features, labels and groups must have one row per view")
    unique_groups = sorted(set(groups_arr.tolist()))
    if len(unique_groups) < 2:
        raise DatasetError(
            f"leave-one-group-out needs at least two groups; the dataset has {len(unique_groups)}"
        )
    if jobs < 1:
        raise ValueError(f"jobs must be at least 1, got {jobs}")
    _checkpoints(1, fractions)  # bad fractions fail before any work
    extra = {k: np.asarray(v, dtype=np.float64) for k, v in (method_features or {}).items()}
    if any(len(v) != len(labels_arr) for v in extra.values()):
        raise ValueError("method features must have one row per view")
    args = (
        features,
        labels_arr,
        groups_arr,
        unique_groups,
        methods,
        tuple(fractions),
        seed,
        extra,
    )
    per_fold: list[dict[str, tuple[FoldResult, float, float]]] = []
    if jobs == 1:
        for fold in range(len(unique_groups)):
            per_fold.append(_run_fold(fold, *args))
            if on_fold is not None:
                on_fold(unique_groups[fold])
    else:
        from concurrent.futures import ProcessPoolExecutor

        workers = min(jobs, len(unique_groups), os.cpu_count() or 1)
        with ProcessPoolExecutor(max_workers=workers, initializer=_one_blas_thread) as pool:
            futures = [pool.submit(_run_fold, fold, *args) for fold in range(len(unique_groups))]
            for fold, future in enumerate(futures):
                per_fold.append(future.result())
                if on_fold is not None:
                    on_fold(unique_groups[fold])
    results: dict[str, MethodResult] = {}
    for name in methods:
        folds = [fold[name][0] for fold in per_fold]
        keys = folds[0].accuracy.keys()
        results[name] = MethodResult(
            accuracy={k: float(np.mean([f.accuracy[k] for f in folds])) for k in keys},
            per_fold=folds,
            stored_vectors=round(float(np.mean([f.stored_vectors for f in folds]))),
            max_vectors_per_class=max(f.max_vectors_per_class for f in folds),
            learn_ms=float(np.median([fold[name][1] for fold in per_fold])),
            predict_ms=float(np.median([fold[name][2] for fold in per_fold])),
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
