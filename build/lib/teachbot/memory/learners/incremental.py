"""The paper's incremental cluster memory (Azagra et al. 2018), with its reorganisation criteria."""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from teachbot.memory.base import (
    LabelError,
    MemoryInputError,
    State,
)
from teachbot.memory.distances import pair_distances
from teachbot.memory.learners.table import _TableLearner

CRITERIA = ("paper", "random", "mindist")
"""The reorganisation criteria of the paper's ablation."""


@dataclass
class _Cluster:
    centroid: np.ndarray
    n_views: int
    positive: int
    negative: int
    row: int = -1


class IncrementalClusterMemory(_TableLearner):
    """The paper's learner (Azagra et al. 2018): per-class clusters with a cap.

    Every view becomes a singleton cluster of its label. Once a label holds ``cap``
    clusters, its updates follow the reorganisation ``criterion``:

    - ``paper``: a schedule that repeats every ``n + 1`` updates of the label. On the first
      ``n``, the new singleton joins the label's clusters, the two clusters furthest apart get
      a negative vote each, and the two closest are merged (count-weighted centroid, positive
      votes summed + 1, the smaller negative count kept), which brings the label back to
      ``cap``. On the ``(n + 1)``-th, the worst-scored cluster is replaced by the new singleton.
    - ``random``: a uniformly chosen cluster (seeded) is replaced by the new singleton.
    - ``mindist``: the closest pair (the new singleton included) is always merged.

    ``cap=None`` keeps every view (that is offline k-NN). Recognition is k-NN over all
    centroids with a majority vote.
    """

    name: ClassVar[str] = "incremental"

    def __init__(
        self,
        cap: int | None = 20,
        n: int = 3,
        k: int = 3,
        distance: str = "euclidean",
        criterion: str = "paper",
        seed: int = 0,
        unknown_threshold: float | None = None,
        unknown_quantile: float = 0.95,
        unknown_margin: float = 1.15,
        vote: str = "nearest",
        unknown_prior: float | str | None = "auto",
        prior_metric: str | None = None,
    ) -> None:
        super().__init__(
            k,
            distance,
            unknown_threshold,
            unknown_quantile,
            unknown_margin,
            vote=vote,
            unknown_prior=unknown_prior,
            prior_metric=prior_metric,
        )
        if cap is not None and cap < 1:
            raise ValueError(f"cap must be at least 1 or None, got {cap}")
        if n < 1:
            raise ValueError(f"n must be at least 1, got {n}")
        if criterion not in CRITERIA:
            raise ValueError(f"unknown criterion {criterion!r}; choose one of {CRITERIA}")
        self.cap = cap
        #: clusters kept per label (the vector bound ``cap`` may count more, see IncrementalLDA)
        self.cluster_cap = cap
        self.n = n
        self.criterion = criterion
        self.seed = seed
        self._rng = np.random.default_rng(seed)
        self._clusters: dict[str, list[_Cluster]] = {}
        self._at_cap_updates: dict[str, int] = {}

    def params(self) -> dict[str, Any]:
        return {
            "cap": self.cluster_cap,
            "n": self.n,
            "criterion": self.criterion,
            "seed": self.seed,
            **self._table_params(),
        }

    # -- learning -------------------------------------------------------------------------

    def _learn(self, x: np.ndarray, label: str) -> None:
        clusters = self._clusters.get(label)
        if clusters:
            self._record(label, self._nearest_of(x, [c.row for c in clusters]))
        else:
            clusters = self._clusters.setdefault(label, [])
            self._at_cap_updates[label] = 0
        owner = self._owner(label)
        new = _Cluster(centroid=x, n_views=1, positive=0, negative=0)
        if self.cluster_cap is None or len(clusters) < self.cluster_cap:
            new.row = self._table.add(x, owner)
            clusters.append(new)
            return
        self._at_cap_updates[label] += 1
        if self.criterion == "random":
            victim = int(self._rng.integers(len(clusters)))
            self._replace(clusters, victim, new)
        elif self.criterion == "mindist":
            self._merge_in(clusters, new, owner, vote=False)
        elif self._at_cap_updates[label] % (self.n + 1) == 0:
            self._replace(clusters, self._worst(clusters), new)
        else:
            self._merge_in(clusters, new, owner, vote=True)

    def _replace(self, clusters: list[_Cluster], index: int, new: _Cluster) -> None:
        new.row = clusters[index].row
        self._table.set(new.row, new.centroid)
        # the newcomer is the youngest: move it to the end of the creation order
        del clusters[index]
        clusters.append(new)

    @staticmethod
    def _worst(clusters: list[_Cluster]) -> int:
        return max(
            range(len(clusters)),
            key=lambda i: (clusters[i].negative, -clusters[i].positive, -i),
        )

    def _merge_in(self, clusters: list[_Cluster], new: _Cluster, owner: int, vote: bool) -> None:
        clusters.append(new)  # new.row == -1: not in the table yet
        dist = pair_distances(np.stack([c.centroid for c in clusters]), self.distance)
        upper = np.triu_indices(len(clusters), k=1)
        values = dist[upper]
        if vote:
            far = int(np.argmax(values))  # first maximum = smallest (i, j)
            clusters[upper[0][far]].negative += 1
            clusters[upper[1][far]].negative += 1
        near = int(np.argmin(values))
        i, j = int(upper[0][near]), int(upper[1][near])
        self._merge_pair(clusters, i, j, owner)

    def _merge_pair(self, clusters: list[_Cluster], i: int, j: int, owner: int) -> None:
        """Merge cluster j into cluster i (i < j); table rows follow."""
        a, b = clusters[i], clusters[j]
        total = a.n_views + b.n_views
        a.centroid = (a.n_views * a.centroid + b.n_views * b.centroid) / total
        a.n_views = total
        a.positive = a.positive + b.positive + 1
        # not summed: a merged cluster is as central as its more central half, and summing
        # made the best-supported cluster the next one to be replaced
        a.negative = min(a.negative, b.negative)
        if a.row < 0:  # i is the newcomer only if j is too, which cannot be: i < j
            raise RuntimeError("merge order broken")
        self._table.set(a.row, a.centroid)
        if b.row >= 0:
            self._table.remove(b.row)
        del clusters[j]
        for c in clusters:  # the newcomer, if it survived as its own cluster
            if c.row < 0:
                c.row = self._table.add(c.centroid, owner)

    # -- forgetting and renaming --------------------------------------------------------

    def _forget(self, label: str) -> None:
        for c in self._clusters.pop(label):
            self._table.remove(c.row)
        self._at_cap_updates.pop(label, None)
        self._forget_records(label)
        self._drop_owner(label)

    def _merge_labels(self, old: str, new: str) -> None:
        """``old`` becomes ``new``; joining a known label merges closest pairs down to the cap."""
        moving = self._clusters.pop(old)
        moving_updates = self._at_cap_updates.pop(old, 0)
        self._move_records(old, new)
        self._drop_owner(old)
        owner = self._owner(new)
        for c in moving:
            self._table.set_owner(c.row, owner)
        target = self._clusters.setdefault(new, [])
        self._at_cap_updates[new] = self._at_cap_updates.get(new, 0) or moving_updates
        target.extend(moving)
        while self.cluster_cap is not None and len(target) > self.cluster_cap:
            dist = pair_distances(np.stack([c.centroid for c in target]), self.distance)
            upper = np.triu_indices(len(target), k=1)
            near = int(np.argmin(dist[upper]))
            self._merge_pair(target, int(upper[0][near]), int(upper[1][near]), owner)

    # -- state --------------------------------------------------------------------------

    def _label_sizes(self) -> dict[str, int]:
        return {label: len(c) for label, c in self._clusters.items()}

    def label_state(self, label: str) -> State:
        clusters = self._clusters.get(label)
        if clusters is None:
            raise LabelError(self._unknown_label_message(label))
        return {
            "centroids": np.stack([c.centroid for c in clusters]),
            "n_views": np.array([c.n_views for c in clusters], dtype=np.int64),
            "positive": np.array([c.positive for c in clusters], dtype=np.int64),
            "negative": np.array([c.negative for c in clusters], dtype=np.int64),
            "at_cap_updates": np.array(self._at_cap_updates.get(label, 0), dtype=np.int64),
            "records": self._records_state(label),
        }

    def set_label_state(self, label: str, state: State) -> None:
        if label in self._clusters:
            self._forget(label)
        centroids = np.asarray(state["centroids"], dtype=np.float64)
        if centroids.ndim != 2 or (self.dim is not None and centroids.shape[1] != self.dim):
            raise MemoryInputError(f"stored state of {label!r} has shape {centroids.shape}")
        owner = self._owner(label)
        clusters = []
        for centroid, n_views, pos, neg in zip(
            centroids, state["n_views"], state["positive"], state["negative"], strict=True
        ):
            c = _Cluster(centroid.copy(), int(n_views), int(pos), int(neg))
            c.row = self._table.add(c.centroid, owner)
            clusters.append(c)
        self._clusters[label] = clusters
        self._at_cap_updates[label] = int(state["at_cap_updates"])
        self._set_records_state(label, state)
        self.dim = centroids.shape[1]

    def _extra_global_state(self) -> State:
        state = super()._extra_global_state()
        state["rng"] = np.array(json.dumps(self._rng.bit_generator.state))
        return state

    def _set_extra_global_state(self, state: State) -> None:
        super()._set_extra_global_state(state)
        self._rng.bit_generator.state = json.loads(str(state["rng"]))
