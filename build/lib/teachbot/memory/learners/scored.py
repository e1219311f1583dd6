"""The shared base of learners that score every label (SVM, SLDA) instead of voting."""

from __future__ import annotations

import math

import numpy as np

from teachbot.memory.base import (
    LabelError,
    ObjectLearner,
    Recognition,
    State,
)


class _ScoredLearner(ObjectLearner):
    """Learners that answer from one score per class (``_scores_many``), not distances.

    Probabilities are a softmax of the scores; equal scores go to the first label in
    sorted order, the same in ``predict_one`` and ``predict_many``. Never "unknown".
    """

    def _scores_many(self, xs: np.ndarray) -> tuple[np.ndarray, list[str]]:
        raise NotImplementedError

    @staticmethod
    def _softmax(row: np.ndarray) -> np.ndarray:
        weights = np.exp(row - row.max())
        return np.asarray(weights / weights.sum())

    def _recognize(self, x: np.ndarray) -> Recognition:
        scores, classes = self._scores_many(x[None, :])
        best = int(np.argmax(scores[0]))
        proba = self._softmax(scores[0])
        return Recognition(classes[best], float(proba[best]), math.nan, False, None)

    def _proba(self, x: np.ndarray) -> dict[str, float]:
        scores, classes = self._scores_many(x[None, :])
        proba = self._softmax(scores[0])
        return {label: float(p) for label, p in zip(classes, proba, strict=True)}

    def predict_many(self, xs: np.ndarray) -> list[str | None]:
        if self._is_empty():
            return [None] * len(xs)
        scores, classes = self._scores_many(np.asarray(xs, dtype=np.float64))
        return [classes[i] for i in np.argmax(scores, axis=1)]


class _StoredViews(_ScoredLearner):
    """Learners that keep every view and fit a model over all of them when asked."""

    def __init__(self) -> None:
        super().__init__()
        self._views: dict[str, list[np.ndarray]] = {}
        self._dirty = True

    def _learn(self, x: np.ndarray, label: str) -> None:
        self._views.setdefault(label, []).append(x)
        self._dirty = True

    def _forget(self, label: str) -> None:
        del self._views[label]
        self._dirty = True

    def _merge_labels(self, old: str, new: str) -> None:
        self._views.setdefault(new, []).extend(self._views.pop(old))
        self._dirty = True

    def _label_sizes(self) -> dict[str, int]:
        return {label: len(v) for label, v in self._views.items()}

    def label_state(self, label: str) -> State:
        if label not in self._views:
            raise LabelError(self._unknown_label_message(label))
        return {"views": np.stack(self._views[label])}

    def set_label_state(self, label: str, state: State) -> None:
        views = np.asarray(state["views"], dtype=np.float64)
        self._views[label] = list(views)
        self.dim = views.shape[1]
        self._dirty = True

    def _training_set(self) -> tuple[np.ndarray, list[str]]:
        labels = sorted(self._views)
        xs = np.vstack([np.stack(self._views[label]) for label in labels])
        ys = [label for label in labels for _ in self._views[label]]
        return xs, ys
