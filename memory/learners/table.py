"""The shared base of the k-NN learners: one vector table, majority vote, open-set calibration."""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sequence
from typing import Any

import numpy as np

from memory.base import (
    ObjectLearner,
    Recognition,
    State,
)
from memory.distances import VectorTable, check_distance


def _majority(owners: np.ndarray, dists: np.ndarray) -> tuple[int, int, float]:
    """(winner, its votes, its nearest distance) over neighbours sorted nearest first."""
    votes: dict[int, int] = {}
    nearest: dict[int, float] = {}
    for owner, dist in zip(owners.tolist(), dists.tolist(), strict=True):
        votes[owner] = votes.get(owner, 0) + 1
        nearest.setdefault(owner, dist)
    # most votes, then the nearest neighbour; dict order is nearest-first so max is stable
    winner = max(votes, key=lambda o: (votes[o], -nearest[o]))
    return winner, votes[winner], nearest[winner]


class _OpenSetCalibration:
    """Learns how far a new view of a known object lands from that object's vectors.

    Every learn of an already known label records the distance from the new view to the
    nearest vector the label held just before. The open-set threshold is the ``quantile``
    of the last ``window`` such distances, times ``margin``; with fewer than
    ``min_samples`` records there is no threshold and nothing is called unknown.
    """

    def __init__(self, quantile: float, margin: float, min_samples: int, window: int = 512) -> None:
        if not 0.0 < quantile <= 1.0:
            raise ValueError(f"unknown_quantile must be in (0, 1], got {quantile}")
        if margin <= 0.0:
            raise ValueError(f"unknown_margin must be positive, got {margin}")
        self.quantile = quantile
        self.margin = margin
        self.min_samples = min_samples
        self.samples: deque[float] = deque(maxlen=window)
        self._cached: float | None = None
        self._stale = True

    def record(self, distance: float) -> None:
        if math.isfinite(distance):
            self.samples.append(distance)
            self._stale = True

    def reset(self, samples: Sequence[float]) -> None:
        self.samples.clear()
        self.samples.extend(samples)
        self._stale = True

    def threshold(self) -> float | None:
        if self._stale:
            self._stale = False
            self._cached = None
            if len(self.samples) >= self.min_samples:
                values = np.fromiter(self.samples, float)
                self._cached = float(np.quantile(values, self.quantile)) * self.margin
        return self._cached


class _TableLearner(ObjectLearner):
    """Learners that answer by k-NN over a table of stored vectors (centroids or views)."""

    def __init__(
        self,
        k: int,
        distance: str,
        unknown_threshold: float | None,
        unknown_quantile: float,
        unknown_margin: float,
    ) -> None:
        super().__init__()
        if k < 1:
            raise ValueError(f"k must be at least 1, got {k}")
        self.k = k
        self.distance = check_distance(distance)
        self.unknown_threshold = unknown_threshold
        self._calibration = _OpenSetCalibration(unknown_quantile, unknown_margin, 5)
        self._table = VectorTable(self.distance)
        self._owner_of: dict[str, int] = {}
        self._label_of: dict[int, str] = {}
        self._next_owner = 0

    def _table_params(self) -> dict[str, Any]:
        return {
            "k": self.k,
            "distance": self.distance,
            "unknown_threshold": self.unknown_threshold,
            "unknown_quantile": self._calibration.quantile,
            "unknown_margin": self._calibration.margin,
        }

    def _owner(self, label: str) -> int:
        owner = self._owner_of.get(label)
        if owner is None:
            owner = self._next_owner
            self._next_owner += 1
            self._owner_of[label] = owner
            self._label_of[owner] = label
        return owner

    def _drop_owner(self, label: str) -> None:
        owner = self._owner_of.pop(label)
        del self._label_of[owner]

    def _is_empty(self) -> bool:
        return self._table.count == 0

    def threshold(self) -> float | None:
        if self.unknown_threshold is not None:
            return self.unknown_threshold
        return self._calibration.threshold()

    def _nearest_of(self, x: np.ndarray, rows: Sequence[int]) -> float:
        """Distance from ``x`` to the nearest of the given table rows (inf if none)."""
        if len(rows) == 0:
            return math.inf
        return float(np.min(self._table.distances_to(x, rows)))

    def _recognize(self, x: np.ndarray) -> Recognition:
        _, owners, dists = self._table.search(x, self.k)
        winner, votes, nearest = _majority(owners, dists)
        threshold = self.threshold()
        return Recognition(
            label=self._label_of[winner],
            confidence=votes / len(owners),
            distance=nearest,
            unknown=threshold is not None and float(dists[0]) > threshold,
            threshold=threshold,
            neighbours=self._neighbours(owners, dists),
        )

    def _neighbours(self, owners: np.ndarray, dists: np.ndarray) -> tuple[tuple[str, float], ...]:
        return tuple(
            (self._label_of[o], float(d))
            for o, d in zip(owners.tolist(), dists.tolist(), strict=True)
        )

    def _proba(self, x: np.ndarray) -> dict[str, float]:
        _, owners, _ = self._table.search(x, self.k)
        proba: dict[str, float] = {}
        for owner in owners.tolist():
            label = self._label_of[owner]
            proba[label] = proba.get(label, 0.0) + 1.0 / len(owners)
        return proba

    def predict_many(self, xs: np.ndarray) -> list[str | None]:
        xs = np.asarray(xs, dtype=np.float64)
        if self._table.count == 0:
            return [None] * len(xs)
        owners, dists = self._table.search_many(xs, self.k)
        return [self._label_of[_majority(o, d)[0]] for o, d in zip(owners, dists, strict=True)]

    def _extra_global_state(self) -> State:
        return {"calibration": np.array(list(self._calibration.samples), dtype=np.float64)}

    def _set_extra_global_state(self, state: State) -> None:
        self._calibration.reset(state["calibration"].tolist())

    def _merge_extra_global_state(self, state: State) -> None:
        self._calibration.reset([*self._calibration.samples, *state["calibration"].tolist()])
