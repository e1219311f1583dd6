"""The object learners: the paper's incremental cluster memory and the baselines it is
compared with, all behind the same river-shaped API (``memory.base.ObjectLearner``).

Tie rules (so that runs are reproducible to the bit):

- Clusters of a label are kept in creation order; "index" below means that order.
- k-NN: neighbours are ranked by distance, equal distances by the lower storage row.
  The label with most votes wins; equal votes go to the label whose neighbour is nearest.
- Closest / furthest pair: the pair (i, j), i < j, with the smallest / largest centroid
  distance; equal distances go to the lexicographically smallest (i, j).
- Worst cluster: most negative votes; then fewest positive votes; then the oldest.
- Score-based learners (SVM, SLDA): equal scores go to the first label in sorted order.
- A merge keeps the place (and age) of the older cluster of the pair; its positive votes are
  the sum + 1, its negative votes the smaller of the two (a sum would make the cluster that
  most views support the next to be replaced).
"""

from __future__ import annotations

import json
import math
import warnings
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from memory.base import (
    LabelError,
    MemoryInputError,
    ObjectLearner,
    Recognition,
    State,
)
from memory.distances import VectorTable, check_distance, embed, pair_distances

__all__ = [
    "CRITERIA",
    "LEARNERS",
    "IncrementalClusterMemory",
    "IncrementalLDA",
    "NearestClassMean",
    "OfflineKNN",
    "OfflineSVM",
    "StreamingLDA",
    "make_learner",
]

CRITERIA = ("paper", "random", "mindist")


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
        unknown_margin: float = 1.25,
    ) -> None:
        super().__init__(k, distance, unknown_threshold, unknown_quantile, unknown_margin)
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
            self._calibration.record(self._nearest_of(x, [c.row for c in clusters]))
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
        self._drop_owner(label)

    def _merge_labels(self, old: str, new: str) -> None:
        """``old`` becomes ``new``; joining a known label merges closest pairs down to the cap."""
        moving = self._clusters.pop(old)
        moving_updates = self._at_cap_updates.pop(old, 0)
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
        self.dim = centroids.shape[1]

    def _extra_global_state(self) -> State:
        state = super()._extra_global_state()
        state["rng"] = np.array(json.dumps(self._rng.bit_generator.state))
        return state

    def _set_extra_global_state(self, state: State) -> None:
        super()._set_extra_global_state(state)
        self._rng.bit_generator.state = json.loads(str(state["rng"]))


class IncrementalLDA(IncrementalClusterMemory):
    """Ours: the paper's cluster memory, read through a streaming LDA metric.

    Three things are learnt from the stream, all incrementally:

    - per object, up to ``cap - 1`` clusters kept by the paper's schedule (criterion
      ``paper``), plus the object's running mean: at most ``cap`` vectors per object;
    - one within-class covariance shared by all objects, updated exactly per view (SLDA's
      published update adds a new class's first view uncentred and weighs by the global
      count; here each view adds count/(count+1) of its deviation from its class mean),
      shrunk by ``shrinkage``. ``forget`` drops an object's mean and clusters but its
      scatter stays in the shared covariance.

    An object's score is a two-part mixture in the whitened space (Mahalanobis distance
    d under the shared covariance): half its mass on the object's mean, half spread over
    its clusters by their view counts, each component ``exp(-d^2 / (2 * tau))``. The mean
    part is LDA, which generalises across conditions; the cluster part keeps the
    multi-modal views (the back and the front of a cup) that one mean blurs. Vectors are
    compared in the descriptor's metric embedding (``distance``: square root for Hellinger,
    unit length for cosine); chi-square has none and is refused.

    The whitening is recomputed (an eigendecomposition, about 1 s at 1280-d) when a
    prediction follows at least ``refresh_every`` new views; in between, the slightly
    stale metric is used.
    """

    name: ClassVar[str] = "incremental-lda"

    def __init__(
        self,
        cap: int | None = 20,
        n: int = 3,
        k: int = 3,
        distance: str = "euclidean",
        seed: int = 0,
        shrinkage: float = 1e-4,
        tau: float = 0.25,
        mean_weight: float = 0.5,
        refresh_every: int = 1,
        unknown_threshold: float | None = None,
        unknown_quantile: float = 0.95,
        unknown_margin: float = 1.25,
    ) -> None:
        if distance == "chi2":
            raise ValueError("incremental-lda needs a distance with a euclidean embedding")
        if cap is not None and cap < 2:
            raise ValueError(f"incremental-lda keeps a mean and clusters: cap >= 2, got {cap}")
        if not 0.0 <= shrinkage < 1.0:
            raise ValueError(f"shrinkage must be in [0, 1), got {shrinkage}")
        if tau <= 0.0:
            raise ValueError(f"tau must be positive, got {tau}")
        if not 0.0 < mean_weight < 1.0:
            raise ValueError(f"mean_weight must be in (0, 1), got {mean_weight}")
        if refresh_every < 1:
            raise ValueError(f"refresh_every must be at least 1, got {refresh_every}")
        super().__init__(
            cap=None if cap is None else cap - 1,
            n=n,
            k=k,
            distance="euclidean",
            criterion="paper",
            seed=seed,
            unknown_threshold=unknown_threshold,
            unknown_quantile=unknown_quantile,
            unknown_margin=unknown_margin,
        )
        self.cap = cap
        self.metric = check_distance(distance)
        self.shrinkage = shrinkage
        self.tau = tau
        self.mean_weight = mean_weight
        self.refresh_every = refresh_every
        self._class_means: dict[str, tuple[np.ndarray, int]] = {}
        self._cov: np.ndarray | None = None
        self._n_seen = 0
        self._whitener: np.ndarray | None = None
        self._since_refresh = 0
        self._packed: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, list[str]] | None = None

    def params(self) -> dict[str, Any]:
        params = super().params()
        for key in ("criterion", "distance"):
            del params[key]
        params.update(
            cap=self.cap,
            distance=self.metric,
            shrinkage=self.shrinkage,
            tau=self.tau,
            mean_weight=self.mean_weight,
            refresh_every=self.refresh_every,
        )
        return params

    # -- learning: clusters (parent, in the embedding), class mean and shared covariance --

    def _learn(self, x: np.ndarray, label: str) -> None:
        x = embed(x, self.metric)
        if self._cov is None:
            self._cov = np.zeros((x.size, x.size))
        mean, count = self._class_means.get(label, (x, 0))
        delta = x - mean
        seen = self._n_seen
        # pooled within-class covariance, exactly: the scatter grows by
        # count / (count + 1) * delta delta^T (nothing for a class's first view)
        self._cov *= seen / (seen + 1)
        self._cov += np.multiply.outer(delta * (count / ((count + 1) * (seen + 1))), delta)
        self._class_means[label] = (mean + delta / (count + 1), count + 1)
        self._n_seen += 1
        self._since_refresh += 1
        self._packed = None
        super()._learn(x, label)

    def _forget(self, label: str) -> None:
        super()._forget(label)
        del self._class_means[label]
        self._packed = None

    def _merge_labels(self, old: str, new: str) -> None:
        super()._merge_labels(old, new)
        mean_o, count_o = self._class_means.pop(old)
        if new in self._class_means:
            self._class_means[new] = _pool_means(mean_o, count_o, *self._class_means[new])
        else:
            self._class_means[new] = (mean_o, count_o)
        self._packed = None

    def _label_sizes(self) -> dict[str, int]:
        return {label: size + 1 for label, size in super()._label_sizes().items()}

    # -- prediction ------------------------------------------------------------------------

    def _pack(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, list[str]]:
        """Whitened centroids and means, with each centroid's owner and log weight."""
        if self._cov is None:
            raise RuntimeError("incremental-lda has no covariance yet")
        if self._whitener is None or self._since_refresh >= self.refresh_every:
            d = self._cov.shape[0]
            shrunk = (1.0 - self.shrinkage) * self._cov + self.shrinkage * np.eye(d)
            values, vectors = np.linalg.eigh(shrunk)
            self._whitener = vectors / np.sqrt(np.maximum(values, 1e-12))
            self._since_refresh = 0
            self._packed = None
        if self._packed is None:
            labels = sorted(self._clusters)
            centroids: list[np.ndarray] = []
            owners: list[int] = []
            log_weights: list[float] = []
            for index, label in enumerate(labels):
                clusters = self._clusters[label]
                counts = np.array([c.n_views for c in clusters], dtype=np.float64)
                centroids.extend(c.centroid for c in clusters)
                owners.extend([index] * len(clusters))
                log_weights.extend(np.log(counts / counts.sum()))
            means = np.stack([self._class_means[label][0] for label in labels])
            self._packed = (
                np.stack(centroids) @ self._whitener,
                np.asarray(owners, dtype=np.int64),
                np.asarray(log_weights),
                means @ self._whitener,
                labels,
            )
        return self._packed

    def _log_posteriors(self, xs: np.ndarray) -> tuple[np.ndarray, list[str]]:
        centroids, owners, log_weights, means, labels = self._pack()
        if self._whitener is None:
            raise RuntimeError("incremental-lda has no whitening yet")
        q = embed(xs, self.metric) @ self._whitener
        qq = np.einsum("ij,ij->i", q, q)[:, None]
        cc = np.einsum("ij,ij->i", centroids, centroids)[None, :]
        d2_clusters = qq + cc - 2 * q @ centroids.T
        d2_means = qq + np.einsum("ij,ij->i", means, means)[None, :] - 2 * q @ means.T
        component = log_weights[None, :] - d2_clusters / (2 * self.tau)
        # log-sum-exp of each object's clusters, vectorised over objects with ufunc.at
        peak = np.full((len(q), len(labels)), -np.inf)
        np.maximum.at(peak.T, owners, component.T)
        summed = np.zeros_like(peak)
        np.add.at(summed.T, owners, np.exp(component - peak[:, owners]).T)
        cluster_part = peak + np.log(summed)
        scores = np.logaddexp(
            math.log(self.mean_weight) - d2_means / (2 * self.tau),
            math.log(1.0 - self.mean_weight) + cluster_part,
        )
        scores -= scores.max(axis=1, keepdims=True)
        scores -= np.log(np.exp(scores).sum(axis=1, keepdims=True))
        return scores, labels

    def predict_many(self, xs: np.ndarray) -> list[str | None]:
        xs = np.asarray(xs, dtype=np.float64)
        if self._is_empty():
            return [None] * len(xs)
        scores, labels = self._log_posteriors(xs)
        return [labels[i] for i in np.argmax(scores, axis=1)]

    def _recognize(self, x: np.ndarray) -> Recognition:
        scores, labels = self._log_posteriors(x[None, :])
        best = int(np.argmax(scores[0]))
        label = labels[best]
        e = embed(x, self.metric)
        _, owners, dists = self._table.search(e, self.k)
        threshold = self.threshold()
        rows = [c.row for c in self._clusters[label]]
        return Recognition(
            label=label,
            confidence=float(np.exp(scores[0, best])),
            distance=float(np.min(self._table.distances_to(e, rows))),
            unknown=threshold is not None and float(dists[0]) > threshold,
            threshold=threshold,
            neighbours=self._neighbours(owners, dists),
        )

    def _proba(self, x: np.ndarray) -> dict[str, float]:
        scores, labels = self._log_posteriors(x[None, :])
        return {label: float(np.exp(s)) for label, s in zip(labels, scores[0], strict=True)}

    # -- state -------------------------------------------------------------------------------

    def label_state(self, label: str) -> State:
        state = super().label_state(label)
        mean, count = self._class_means[label]
        state["mean"] = mean
        state["mean_count"] = np.array(count, dtype=np.int64)
        return state

    def set_label_state(self, label: str, state: State) -> None:
        super().set_label_state(label, state)
        self._class_means[label] = (
            np.asarray(state["mean"], dtype=np.float64),
            int(state["mean_count"]),
        )
        self._packed = None

    def _extra_global_state(self) -> State:
        state = super()._extra_global_state()
        state["cov"] = np.zeros((0, 0)) if self._cov is None else self._cov
        state["n_seen"] = np.array(self._n_seen, dtype=np.int64)
        return state

    def _set_extra_global_state(self, state: State) -> None:
        super()._set_extra_global_state(state)
        cov = np.asarray(state["cov"], dtype=np.float64)
        self._cov = None if cov.size == 0 else cov.copy()
        self._n_seen = int(state["n_seen"])
        self._whitener = None
        self._packed = None

    def _merge_extra_global_state(self, state: State) -> None:
        super()._merge_extra_global_state(state)
        self._cov, self._n_seen = _pool_covariances(
            self._cov, self._n_seen, np.asarray(state["cov"]), int(state["n_seen"])
        )
        self._whitener = None
        self._packed = None


class OfflineKNN(IncrementalClusterMemory):
    """Baseline: keep every view and answer by k-NN over all of them."""

    name: ClassVar[str] = "offline-knn"

    def __init__(
        self,
        k: int = 3,
        distance: str = "euclidean",
        unknown_threshold: float | None = None,
        unknown_quantile: float = 0.95,
        unknown_margin: float = 1.25,
    ) -> None:
        super().__init__(
            cap=None,
            k=k,
            distance=distance,
            unknown_threshold=unknown_threshold,
            unknown_quantile=unknown_quantile,
            unknown_margin=unknown_margin,
        )

    def params(self) -> dict[str, Any]:
        return self._table_params()


class NearestClassMean(_TableLearner):
    """Baseline: one running mean per class, answer by the nearest mean."""

    name: ClassVar[str] = "ncm"

    def __init__(
        self,
        distance: str = "euclidean",
        unknown_threshold: float | None = None,
        unknown_quantile: float = 0.95,
        unknown_margin: float = 1.25,
    ) -> None:
        super().__init__(1, distance, unknown_threshold, unknown_quantile, unknown_margin)
        self.cap = 1
        self._means: dict[str, tuple[np.ndarray, int, int]] = {}  # mean, count, row

    def params(self) -> dict[str, Any]:
        params = self._table_params()
        del params["k"]
        return params

    def _learn(self, x: np.ndarray, label: str) -> None:
        entry = self._means.get(label)
        if entry is None:
            self._means[label] = (x, 1, self._table.add(x, self._owner(label)))
            return
        mean, count, row = entry
        self._calibration.record(self._nearest_of(x, [row]))
        mean = mean + (x - mean) / (count + 1)
        self._table.set(row, mean)
        self._means[label] = (mean, count + 1, row)

    def _forget(self, label: str) -> None:
        _, _, row = self._means.pop(label)
        self._table.remove(row)
        self._drop_owner(label)

    def _merge_labels(self, old: str, new: str) -> None:
        mean_o, count_o, row_o = self._means.pop(old)
        self._table.remove(row_o)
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
        return {"mean": mean, "count": np.array(count, dtype=np.int64)}

    def set_label_state(self, label: str, state: State) -> None:
        if label in self._means:
            self._forget(label)
        mean = np.asarray(state["mean"], dtype=np.float64)
        self._means[label] = (mean, int(state["count"]), self._table.add(mean, self._owner(label)))
        self.dim = mean.size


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


class StreamingLDA(_ScoredLearner):
    """Baseline: streaming linear discriminant analysis (Hayes & Kanan, CVPR-W 2020).

    One running mean per class and one shared covariance, updated per view; prediction is
    the linear rule of LDA with the shrunk precision matrix. Views are first mapped by
    ``distance``'s embedding, as the k-NN learners see them (square root of histograms for
    Hellinger: on COIL-100 colour histograms that is 0.975 against 0.904 on raw ones).
    Never answers "unknown".
    """

    name: ClassVar[str] = "slda"

    def __init__(self, shrinkage: float = 1e-4, distance: str = "euclidean") -> None:
        super().__init__()
        if not 0.0 <= shrinkage < 1.0:
            raise ValueError(f"shrinkage must be in [0, 1), got {shrinkage}")
        self.shrinkage = shrinkage
        self.distance = check_distance(distance)
        self.cap = 1
        self._means: dict[str, tuple[np.ndarray, int]] = {}
        self._cov: np.ndarray | None = None
        self._n_seen = 0
        self._precision: np.ndarray | None = None

    def params(self) -> dict[str, Any]:
        return {"shrinkage": self.shrinkage, "distance": self.distance}

    def _learn(self, x: np.ndarray, label: str) -> None:
        x = embed(x, self.distance)
        if self._cov is None:
            self._cov = np.zeros((x.size, x.size))
        mean, count = self._means.get(label, (np.zeros_like(x), 0))
        delta = x - mean
        seen = self._n_seen
        # cov <- (seen * cov + seen / (seen + 1) * delta delta^T) / (seen + 1), in place
        self._cov *= seen / (seen + 1)
        self._cov += np.multiply.outer(delta * (seen / (seen + 1) ** 2), delta)
        self._means[label] = (mean + delta / (count + 1), count + 1)
        self._n_seen += 1
        self._precision = None

    def _forget(self, label: str) -> None:
        del self._means[label]

    def _merge_labels(self, old: str, new: str) -> None:
        mean_o, count_o = self._means.pop(old)
        if new in self._means:
            self._means[new] = _pool_means(mean_o, count_o, *self._means[new])
        else:
            self._means[new] = (mean_o, count_o)

    def _label_sizes(self) -> dict[str, int]:
        return dict.fromkeys(self._means, 1)

    def _scores_many(self, xs: np.ndarray) -> tuple[np.ndarray, list[str]]:
        if self._cov is None:
            raise RuntimeError("slda has no covariance yet")
        if self._precision is None:
            d = self._cov.shape[0]
            shrunk = (1.0 - self.shrinkage) * self._cov + self.shrinkage * np.eye(d)
            self._precision = np.linalg.pinv(shrunk, hermitian=True)
        classes = sorted(self._means)
        means = np.stack([self._means[c][0] for c in classes], axis=1)  # d x C
        weights = self._precision @ means
        bias = 0.5 * np.sum(means * weights, axis=0)
        return embed(xs, self.distance) @ weights - bias, classes

    def label_state(self, label: str) -> State:
        if label not in self._means:
            raise LabelError(self._unknown_label_message(label))
        mean, count = self._means[label]
        return {"mean": mean, "count": np.array(count, dtype=np.int64)}

    def set_label_state(self, label: str, state: State) -> None:
        mean = np.asarray(state["mean"], dtype=np.float64)
        self._means[label] = (mean, int(state["count"]))
        self.dim = mean.size
        self._precision = None

    def _extra_global_state(self) -> State:
        cov = np.zeros((0, 0)) if self._cov is None else self._cov
        return {"cov": cov, "n_seen": np.array(self._n_seen, dtype=np.int64)}

    def _set_extra_global_state(self, state: State) -> None:
        cov = np.asarray(state["cov"], dtype=np.float64)
        self._cov = None if cov.size == 0 else cov
        self._n_seen = int(state["n_seen"])
        self._precision = None

    def _merge_extra_global_state(self, state: State) -> None:
        self._cov, self._n_seen = _pool_covariances(
            self._cov, self._n_seen, np.asarray(state["cov"]), int(state["n_seen"])
        )
        self._precision = None


def _pool_means(
    mean_a: np.ndarray, count_a: int, mean_b: np.ndarray, count_b: int
) -> tuple[np.ndarray, int]:
    """The mean (and count) of two objects' views joined under one label."""
    total = count_a + count_b
    return (mean_a * count_a + mean_b * count_b) / total, total


def _pool_covariances(
    mine: np.ndarray | None, n_mine: int, theirs: np.ndarray, n_theirs: int
) -> tuple[np.ndarray | None, int]:
    """Within-class covariances of two memories with disjoint objects, pooled."""
    if theirs.size == 0 or n_theirs == 0:
        return mine, n_mine
    if mine is None or n_mine == 0:
        return theirs.astype(np.float64).copy(), n_theirs
    total = n_mine + n_theirs
    return (n_mine * mine + n_theirs * theirs) / total, total


def _incremental_random(**kwargs: Any) -> IncrementalClusterMemory:
    return IncrementalClusterMemory(criterion="random", **kwargs)


def _incremental_mindist(**kwargs: Any) -> IncrementalClusterMemory:
    return IncrementalClusterMemory(criterion="mindist", **kwargs)


#: Every learner by the name the CLI, the config and the eval JSON use.
LEARNERS: dict[str, Any] = {
    "incremental": IncrementalClusterMemory,
    "incremental-random": _incremental_random,
    "incremental-mindist": _incremental_mindist,
    "incremental-lda": IncrementalLDA,
    "offline-knn": OfflineKNN,
    "offline-svm": OfflineSVM,
    "ncm": NearestClassMean,
    "slda": StreamingLDA,
}


def make_learner(name: str, **params: Any) -> ObjectLearner:
    """Build a learner by name; params are its constructor arguments."""
    factory = LEARNERS.get(name)
    if factory is None:
        raise ValueError(f"unknown learner {name!r}; choose one of {', '.join(LEARNERS)}")
    if name in ("incremental-random", "incremental-mindist"):
        params = {key: value for key, value in params.items() if key != "criterion"}
    try:
        learner: ObjectLearner = factory(**params)
    except TypeError as exc:
        raise ValueError(f"bad parameters for learner {name!r}: {exc}") from None
    return learner
