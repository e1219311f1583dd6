"""Offline k-NN: every view kept, no cap (the paper's offline baseline)."""

from __future__ import annotations

from typing import Any, ClassVar

from teachbot.memory.learners.incremental import IncrementalClusterMemory


class OfflineKNN(IncrementalClusterMemory):
    """Baseline: keep every view and answer by k-NN over all of them."""

    name: ClassVar[str] = "offline-knn"

    def __init__(
        self,
        k: int = 3,
        distance: str = "euclidean",
        unknown_threshold: float | None = None,
        unknown_quantile: float = 0.95,
        unknown_margin: float = 1.15,
        vote: str = "nearest",
        unknown_prior: float | str | None = "auto",
    ) -> None:
        super().__init__(
            cap=None,
            k=k,
            distance=distance,
            unknown_threshold=unknown_threshold,
            unknown_quantile=unknown_quantile,
            unknown_margin=unknown_margin,
            vote=vote,
            unknown_prior=unknown_prior,
        )

    def params(self) -> dict[str, Any]:
        return self._table_params()
