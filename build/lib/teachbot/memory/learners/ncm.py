"""Nearest class mean: one running mean per object."""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from teachbot.memory.base import (
    LabelError,
    State,
)
from teachbot.memory.learners.lda import _pool_means
from teachbot.memory.learners.table import _TableLearner


class NearestClassMean(_TableLearner):
    """Baseline: one running mean per class, answer by the nearest mean."""

    name: ClassVar[str] = "ncm"

    def __init__(
        self,
        distance: str = "euclidean",
        unknown_threshold: float | None = None,
        unknown_quantile: float = 0.95,
        unknown_margin: float = 1.15,
        unknown_prior: float | str | None = "auto",
    ) -> None:
        super().__init__(
            1,
            distance,
            unknown_threshold,
            unknown_quantile,
            unknown_margin,
            vote="nearest",
            unknown_prior=unknown_prior,
        )
        self.cap = 1
        self._means: dict[str, tuple[np.ndarray, int, int]] = {}  # mean, count, row

    def params(self) -> dict[str, Any]:
        params = self._table_params()
        del params["k"], params["vote"]
        return params

    def _learn(self, x: np.ndarray, label: str) -> None:
        entry = self._means.get(label)
        if entry is None:
            self._means[label] = (x, 1, self._table.add(x, self._owner(label)))
            return
        mean, count, row = entry
        self._record(label, self._nearest_of(x, [row]))
        mean = mean + (x - mean) / (count + 1)
        self._table.set(row, mean)
        self._means[label] = (mean, count + 1, row)

    def _forget(self, label: str) -> None:
        _, _, row = self._means.pop(label)
        self._table.remove(row)
        self._forget_records(label)
        self._drop_owner(label)

    def _merge_labels(self, old: str, new: str) -> None:
        mean_o, count_o, row_o = self._means.pop(old)
        self._table.remove(row_o)
        self._move_records(old, new)
        self._drop_owner(old)
        if new in self._means:
            mean_n, count_n, row_n = self._means[new]
            merged, total = _pool_means(mean_o, count_o, mean_n, count_n)
            self._table.set(row_n, merged)
            self._means[new] = (merged, total, row_n)
        else:
            self._means[new] = (mean_o, count_o, self._table.add(mean_o, self._owner(new)))

    def _label_sizes(self) -> dict[str, int]:
        return dict.fromkeys(self._means, 1)

    def label_state(self, label: str) -> State:
        if label not in self._means:
            raise LabelError(self._unknown_label_message(label))
        mean, count, _ = self._means[label]
        return {
            "mean": mean,
            "count": np.array(count, dtype=np.int64),
            "records": self._records_state(label),
        }

    def set_label_state(self, label: str, state: State) -> None:
        if label in self._means:
            self._forget(label)
        mean = np.asarray(state["mean"], dtype=np.float64)
        self._means[label] = (mean, int(state["count"]), self._table.add(mean, self._owner(label)))
        self._set_records_state(label, state)
        self.dim = mean.size
