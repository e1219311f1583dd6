"""Learners with a learned metric: the incremental cluster memory under LDA, and streaming LDA."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any, ClassVar

import numpy as np

from teachbot.memory.base import (
    LabelError,
    Recognition,
    State,
)
from teachbot.memory.distances import check_distance, convert_distance, embed
from teachbot.memory.learners.incremental import IncrementalClusterMemory
from teachbot.memory.learners.scored import _ScoredLearner

CLUSTER_WEIGHTS = ("views", "uniform")
"""How the clusters' part of an object's score weighs its clusters: by the views each
merged, or all alike (a cluster of a rarely seen side counts as much as the common one)."""


class PooledCovariance:
    """A within-class covariance built one view at a time, its rank-one updates batched.

    ``add(delta, weight)`` counts one view whose deviation ``delta`` adds ``weight * delta
    delta^T`` to the scatter; the covariance is the scatter over the views counted. The
    rank-one terms wait in a block of ``block`` rows and join the scatter as one matrix
    product when the block fills or the covariance is read: the same sum, but one pass over
    the d x d matrix per block instead of two per view (1792-d: ~20 ms a view before).
    """

    def __init__(self, block: int = 256) -> None:
        if block < 1:
            raise ValueError(f"block must be at least 1, got {block}")
        self.block = block
        self.n = 0
        self._scatter: np.ndarray | None = None
        self._pending: np.ndarray | None = None
        self._filled = 0

    def add(self, delta: np.ndarray, weight: float) -> None:
        if self._scatter is None:
            self._scatter = np.zeros((delta.size, delta.size))
            self._pending = np.empty((self.block, delta.size))
        if self._pending is None:
            raise RuntimeError("the covariance has a scatter but no pending block")
        self.n += 1
        if weight == 0.0:
            return
        self._pending[self._filled] = delta * math.sqrt(weight)
        self._filled += 1
        if self._filled == self.block:
            self._flush()

    def _flush(self) -> None:
        if self._filled and self._scatter is not None and self._pending is not None:
            rows = self._pending[: self._filled]
            self._scatter += rows.T @ rows
            self._filled = 0

    @property
    def empty(self) -> bool:
        """No view counted yet (no dimension known)."""
        return self._scatter is None

    def matrix(self) -> np.ndarray | None:
        """The covariance (None before the first view; zeros after one)."""
        if self._scatter is None:
            return None
        self._flush()
        return self._scatter / max(1, self.n)

    def set(self, cov: np.ndarray | None, n: int) -> None:
        """Start again from a stored covariance over ``n`` views."""
        self.n = n
        self._filled = 0
        if cov is None or cov.size == 0:
            self._scatter = self._pending = None
            return
        self._scatter = np.asarray(cov, dtype=np.float64) * n
        self._pending = np.empty((self.block, cov.shape[0]))

    def state(self) -> State:
        cov = self.matrix()
        return {
            "cov": np.zeros((0, 0)) if cov is None else cov,
            "n_seen": np.array(self.n, dtype=np.int64),
        }

    def merge(self, state: State) -> None:
        """Pool with another memory's covariance (disjoint objects)."""
        cov, n = _pool_covariances(
            self.matrix(), self.n, np.asarray(state["cov"]), int(state["n_seen"])
        )
        self.set(cov, n)


class IncrementalLDA(IncrementalClusterMemory):
    """Ours: the paper's cluster memory, read through a streaming LDA metric.

    Three things are learnt from the stream, all incrementally:

    - per object, up to ``cap - 1`` clusters kept by a reorganisation ``criterion`` (the
      paper's schedule by default, see ``IncrementalClusterMemory``), plus the object's
      running mean: at most ``cap`` vectors per object;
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
        criterion: str = "paper",
        seed: int = 0,
        shrinkage: float = 1e-4,
        tau: float = 0.25,
        mean_weight: float = 0.5,
        refresh_every: int = 1,
        cluster_weights: str = "views",
        unknown_threshold: float | None = None,
        unknown_quantile: float = 0.95,
        unknown_margin: float = 1.15,
        unknown_prior: float | str | None = "auto",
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
        if cluster_weights not in CLUSTER_WEIGHTS:
            choices = ", ".join(CLUSTER_WEIGHTS)
            raise ValueError(f"cluster_weights must be one of {choices}, got {cluster_weights!r}")
        super().__init__(
            cap=None if cap is None else cap - 1,
            n=n,
            k=k,
            distance="euclidean",
            criterion=criterion,
            seed=seed,
            unknown_threshold=unknown_threshold,
            unknown_quantile=unknown_quantile,
            unknown_margin=unknown_margin,
            unknown_prior=unknown_prior,
            prior_metric=check_distance(distance),
        )
        self.cap = cap
        self.metric = check_distance(distance)
        self.shrinkage = shrinkage
        self.tau = tau
        self.mean_weight = mean_weight
        self.refresh_every = refresh_every
        self.cluster_weights = cluster_weights
        self._class_means: dict[str, tuple[np.ndarray, int]] = {}
        self._cov = PooledCovariance()
        self._whitener: np.ndarray | None = None
        self._since_refresh = 0
        self._packed: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, list[str]] | None = None

    def params(self) -> dict[str, Any]:
        params = super().params()
        for key in ("distance", "vote"):
            del params[key]
        params.update(
            cap=self.cap,
            distance=self.metric,
            shrinkage=self.shrinkage,
            tau=self.tau,
            mean_weight=self.mean_weight,
            refresh_every=self.refresh_every,
            cluster_weights=self.cluster_weights,
        )
        return params

    # -- learning: clusters (parent, in the embedding), class mean and shared covariance --

    def _learn(self, x: np.ndarray, label: str) -> None:
        x = embed(x, self.metric)
        mean, count = self._class_means.get(label, (x, 0))
        delta = x - mean
        # pooled within-class covariance, exactly: the scatter grows by
        # count / (count + 1) * delta delta^T (nothing for a class's first view)
        self._cov.add(delta, count / (count + 1))
        self._class_means[label] = (mean + delta / (count + 1), count + 1)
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
        if self._cov.empty:
            raise RuntimeError("incremental-lda has no covariance yet")
        if self._whitener is None or self._since_refresh >= self.refresh_every:
            cov = self._cov.matrix()
            if cov is None:
                raise RuntimeError("incremental-lda has no covariance yet")
            d = cov.shape[0]
            shrunk = (1.0 - self.shrinkage) * cov + self.shrinkage * np.eye(d)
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
                if self.cluster_weights == "uniform":
                    counts = np.ones_like(counts)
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
        rows = [c.row for c in self._clusters[label]]
        nearest = float(np.min(self._table.distances_to(e, rows)))
        rec = self._recognition(label, float(np.exp(scores[0, best])), nearest, owners, dists)
        # the table holds embedded vectors under euclidean: report in the memory's metric
        return replace(
            rec,
            distance=convert_distance(rec.distance, "euclidean", self._metric_family()),
            threshold=None
            if rec.threshold is None
            else convert_distance(rec.threshold, "euclidean", self._metric_family()),
            neighbours=tuple(
                (name, convert_distance(d, "euclidean", self._metric_family()))
                for name, d in rec.neighbours
            ),
        )

    def threshold(self) -> float | None:
        """In the table's units (euclidean in the embedding); a fixed one is given in the
        memory's metric."""
        if self.unknown_threshold is not None:
            return convert_distance(self.unknown_threshold, self._metric_family(), "euclidean")
        return self._calibration.threshold()

    def _metric_family(self) -> str:
        return "cosine" if self.metric == "cosine" else "euclidean"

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
        state.update(self._cov.state())
        return state

    def _set_extra_global_state(self, state: State) -> None:
        super()._set_extra_global_state(state)
        self._cov.set(np.asarray(state["cov"]), int(state["n_seen"]))
        self._whitener = None
        self._packed = None

    def _merge_extra_global_state(self, state: State) -> None:
        super()._merge_extra_global_state(state)
        self._cov.merge(state)
        self._whitener = None
        self._packed = None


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
        self._cov = PooledCovariance()
        self._precision: np.ndarray | None = None

    def params(self) -> dict[str, Any]:
        return {"shrinkage": self.shrinkage, "distance": self.distance}

    def _learn(self, x: np.ndarray, label: str) -> None:
        x = embed(x, self.distance)
        mean, count = self._means.get(label, (np.zeros_like(x), 0))
        delta = x - mean
        # SLDA's published update: cov <- (seen * cov + seen / (seen + 1) delta delta^T) /
        # (seen + 1), i.e. the scatter grows by seen / (seen + 1) delta delta^T
        seen = self._cov.n
        self._cov.add(delta, seen / (seen + 1))
        self._means[label] = (mean + delta / (count + 1), count + 1)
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
        if self._precision is None:
            cov = self._cov.matrix()
            if cov is None:
                raise RuntimeError("slda has no covariance yet")
            d = cov.shape[0]
            shrunk = (1.0 - self.shrinkage) * cov + self.shrinkage * np.eye(d)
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
        return self._cov.state()

    def _set_extra_global_state(self, state: State) -> None:
        self._cov.set(np.asarray(state["cov"]), int(state["n_seen"]))
        self._precision = None

    def _merge_extra_global_state(self, state: State) -> None:
        self._cov.merge(state)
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
