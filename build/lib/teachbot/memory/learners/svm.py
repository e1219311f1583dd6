"""The offline SVM baseline, refitted in a batch on every stored view."""

from __future__ import annotations

import warnings
from typing import Any, ClassVar

import numpy as np

from teachbot.memory.distances import check_distance, embed
from teachbot.memory.learners.scored import _StoredViews


class OfflineSVM(_StoredViews):
    """Baseline: an SVM (scikit-learn) refitted on all views kept so far.

    The views are first mapped as the k-NN learners see them (``distance``: square root for
    Hellinger, unit length for cosine), then a linear one-vs-rest SVM (liblinear, default)
    or an RBF-kernel SVM (libsvm, slower to fit and ~100x slower to query with many
    classes) is fitted. Standardising the features instead made liblinear take 150 s per
    fit on COIL-100 histograms (and lose accuracy), so it is not done.
    Its ``predict_proba_one`` is a softmax of the decision values, not a calibrated
    probability; it never answers "unknown".
    """

    name: ClassVar[str] = "offline-svm"
    #: Each prediction after new views is a full refit: evaluate it at few points only.
    refits_in_batch: ClassVar[bool] = True

    def __init__(
        self,
        C: float = 1.0,
        kernel: str = "linear",
        distance: str = "euclidean",
        seed: int = 0,
    ) -> None:
        super().__init__()
        if C <= 0:
            raise ValueError(f"C must be positive, got {C}")
        if kernel not in ("rbf", "linear"):
            raise ValueError(f"kernel must be rbf or linear, got {kernel!r}")
        self.C = C
        self.kernel = kernel
        self.distance = check_distance(distance)
        self.seed = seed
        self._model: Any = None
        self._classes: list[str] = []

    def params(self) -> dict[str, Any]:
        return {"C": self.C, "kernel": self.kernel, "distance": self.distance, "seed": self.seed}

    def _fit(self) -> None:
        from sklearn.svm import SVC, LinearSVC

        xs, ys = self._training_set()
        self._classes = sorted(set(ys))
        if len(self._classes) == 1:
            self._model = None
        else:
            model: Any
            if self.kernel == "linear":
                model = LinearSVC(C=self.C, dual="auto", random_state=self.seed)
            else:
                model = SVC(C=self.C, kernel="rbf", gamma="scale", random_state=self.seed)
            with warnings.catch_warnings():
                # few views per class early in a stream is expected, not a regression problem
                warnings.filterwarnings("ignore", message="The number of unique classes")
                model.fit(embed(xs, self.distance), ys)
            self._model = model
        self._dirty = False

    def _scores_many(self, xs: np.ndarray) -> tuple[np.ndarray, list[str]]:
        if self._dirty:
            self._fit()
        if self._model is None:
            return np.zeros((len(xs), 1)), self._classes
        decision = np.asarray(
            self._model.decision_function(embed(xs, self.distance)), dtype=np.float64
        )
        classes = [str(c) for c in self._model.classes_]
        if decision.ndim == 1:  # two classes: one decision value for classes_[1]
            decision = np.stack([-decision, decision], axis=1)
        return decision, classes
