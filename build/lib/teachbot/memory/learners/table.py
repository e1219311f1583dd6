"""The shared base of the k-NN learners: one vector table, majority vote, open-set calibration."""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sequence
from typing import Any

import numpy as np

from teachbot.memory.base import (
    ObjectLearner,
    Recognition,
    State,
)
from teachbot.memory.distances import VectorTable, check_distance, convert_distance, open_set_prior

VOTES = ("majority", "weighted", "nearest")
"""How the k nearest stored vectors decide: the paper's majority; votes weighted by
1 / distance (an identical view outweighs any number of near ones); or the label of the
single nearest vector (each label's nearest distance, so view counts never vote)."""

_TINY = 1e-9

#: Open-set records kept per label (distances of its new views to what it held).
_LABEL_WINDOW = 512


def _weights(dists: np.ndarray, vote: str) -> np.ndarray:
    if vote == "majority":
        return np.ones_like(dists)
    return 1.0 / (np.asarray(dists, dtype=np.float64) + _TINY)


def _decide(owners: np.ndarray, dists: np.ndarray, vote: str) -> tuple[int, float, float]:
    """(winner, its share of the weighted votes, its nearest distance); neighbours are
    sorted nearest first, equal scores go to the label whose neighbour is nearest."""
    weights = _weights(dists, vote)
    score: dict[int, float] = {}
    nearest: dict[int, float] = {}
    for owner, dist, weight in zip(owners.tolist(), dists.tolist(), weights.tolist(), strict=True):
        score[owner] = score.get(owner, 0.0) + weight
        nearest.setdefault(owner, dist)
    if vote == "nearest":
        winner = int(owners[0])
    else:  # dict order is nearest-first, so max is stable
        winner = max(score, key=lambda o: (score[o], -nearest[o]))
    return winner, score[winner] / sum(score.values()), nearest[winner]


def _quantile(values: Sequence[float], q: float) -> float:
    """``np.quantile(values, q)`` (linear), without numpy's overhead on a few dozen values:
    a label's threshold is computed on every recognition."""
    ordered = sorted(values)
    h = (len(ordered) - 1) * q
    lo = math.floor(h)
    hi = min(lo + 1, len(ordered) - 1)
    return ordered[lo] + (h - lo) * (ordered[hi] - ordered[lo])


class _OpenSetCalibration:
    """Learns how far a new view of a known object lands from that object's vectors.

    Every learn of an already known label records the distance from the new view to the
    nearest vector the label held just before. The open-set threshold is the ``quantile``
    of the last ``window`` such distances, times ``margin``.

    Before ``min_samples`` records exist the threshold is the ``prior``: a threshold on the
    descriptor's distance scale measured once on other data (``teachbot.memory.distances.
    open_set_prior``), so the memory rejects far views from its first object on. After, the
    measured threshold and the prior are blended, the prior counting as ``prior_weight``
    records. Euclidean priors are relative to the stored vectors' mean norm (``scale``).
    Without a prior, nothing is called unknown until ``min_samples`` records exist.
    """

    def __init__(
        self,
        quantile: float,
        margin: float,
        min_samples: int,
        prior: float | None = None,
        prior_weight: int = 20,
        window: int = 512,
    ) -> None:
        if not 0.0 < quantile <= 1.0:
            raise ValueError(f"unknown_quantile must be in (0, 1], got {quantile}")
        if margin <= 0.0:
            raise ValueError(f"unknown_margin must be positive, got {margin}")
        if prior is not None and not (math.isfinite(prior) and prior > 0.0):
            raise ValueError(f"unknown_prior must be a positive number, got {prior}")
        self.quantile = quantile
        self.margin = margin
        self.min_samples = min_samples
        self.prior = prior
        self.prior_weight = prior_weight
        self.scale = 1.0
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

    def set_scale(self, scale: float) -> None:
        if scale != self.scale:
            self.scale = scale
            self._stale = True

    def label_threshold(self, records: Sequence[float], weight: int = 5) -> float | None:
        """The threshold of one label: its own records' quantile times the margin, blended
        with the shared threshold (which counts as ``weight`` records). Objects differ in how
        much their views vary (a ball looks the same from every side, a cup does not), and a
        view is called new when it is far *for the object it looks most like*."""
        shared = self.threshold()
        if len(records) < 2:
            return shared
        own = _quantile(records, self.quantile) * self.margin
        if shared is None:
            return own if len(records) >= self.min_samples else None
        n = len(records)
        return (weight * shared + n * own) / (weight + n)

    def threshold(self) -> float | None:
        if self._stale:
            self._stale = False
            prior = None if self.prior is None else self.prior * self.scale
            n = len(self.samples)
            if n < self.min_samples:
                self._cached = prior
            else:
                values = np.fromiter(self.samples, float)
                measured = float(np.quantile(values, self.quantile)) * self.margin
                if prior is None:
                    self._cached = measured
                else:
                    w = self.prior_weight
                    self._cached = (w * prior + n * measured) / (w + n)
        return self._cached


class _TableLearner(ObjectLearner):
    """Learners that answer by k-NN over a table of stored vectors (centroids or views).

    ``vote`` picks how the k nearest decide (``VOTES``). ``unknown_prior`` is the open-set
    threshold used before the memory has measured its own ("auto": the one measured for
    ``distance`` on other data, ``teachbot.memory.distances.open_set_prior``; None: no prior).
    """

    def __init__(
        self,
        k: int,
        distance: str,
        unknown_threshold: float | None,
        unknown_quantile: float,
        unknown_margin: float,
        vote: str = "nearest",
        unknown_prior: float | str | None = "auto",
        prior_metric: str | None = None,
    ) -> None:
        super().__init__()
        if k < 1:
            raise ValueError(f"k must be at least 1, got {k}")
        if vote not in VOTES:
            raise ValueError(f"unknown vote {vote!r}; choose one of {', '.join(VOTES)}")
        self.k = k
        self.vote = vote
        self.distance = check_distance(distance)
        #: the distance the prior is stated in (the table's own unless a subclass embeds)
        self._prior_metric = prior_metric or self.distance
        self.unknown_threshold = unknown_threshold
        self.unknown_prior = unknown_prior
        self._calibration = _OpenSetCalibration(
            unknown_quantile,
            unknown_margin,
            5,
            prior=self._resolve_prior(unknown_prior),
        )
        self._norm_sum = 0.0
        self._norm_count = 0
        self._records: dict[str, deque[float]] = {}
        self._table = VectorTable(self.distance)
        self._owner_of: dict[str, int] = {}
        self._label_of: dict[int, str] = {}
        self._next_owner = 0

    def _resolve_prior(self, prior: float | str | None) -> float | None:
        """The prior in the table's own distance."""
        if prior is None:
            return None
        if isinstance(prior, str):
            if prior != "auto":
                raise ValueError(f"unknown_prior must be a number, auto or None, got {prior!r}")
            value = open_set_prior(self._prior_metric)
        else:
            value = float(prior)
        if value is not None and self._prior_metric != self.distance:
            value = convert_distance(value, self._prior_metric, self.distance)
        return value

    def _table_params(self) -> dict[str, Any]:
        return {
            "k": self.k,
            "vote": self.vote,
            "distance": self.distance,
            "unknown_threshold": self.unknown_threshold,
            "unknown_quantile": self._calibration.quantile,
            "unknown_margin": self._calibration.margin,
            "unknown_prior": self.unknown_prior,
        }

    def learn_one(self, x: np.ndarray, label: str) -> None:
        super().learn_one(x, label)
        if self._prior_metric == "euclidean":  # euclidean priors are relative to the norm
            self._norm_sum += float(np.linalg.norm(np.asarray(x, dtype=np.float64)))
            self._norm_count += 1
            self._calibration.set_scale(self._norm_sum / self._norm_count)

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

    def _record(self, label: str, distance: float) -> None:
        """How far a new view of ``label`` landed from what the label held (open set)."""
        if math.isfinite(distance):
            self._calibration.record(distance)
            self._records.setdefault(label, deque(maxlen=_LABEL_WINDOW)).append(distance)

    def _forget_records(self, label: str) -> None:
        self._records.pop(label, None)

    def _move_records(self, old: str, new: str) -> None:
        moving = self._records.pop(old, deque())
        if moving:
            target = self._records.setdefault(new, deque(maxlen=_LABEL_WINDOW))
            target.extend(moving)

    def _records_state(self, label: str) -> np.ndarray:
        return np.array(list(self._records.get(label, ())), dtype=np.float64)

    def _set_records_state(self, label: str, state: State) -> None:
        records = state.get("records")
        self._records.pop(label, None)
        if records is not None and records.size:
            self._records[label] = deque(records.tolist(), maxlen=_LABEL_WINDOW)

    def label_threshold(self, label: str) -> float | None:
        """The open-set threshold for views that look most like ``label``."""
        if self.unknown_threshold is not None:
            return self.unknown_threshold
        return self._calibration.label_threshold(self._records.get(label, ()))

    def _is_empty(self) -> bool:
        return self._table.count == 0

    def threshold(self) -> float | None:
        """The open-set threshold in force, in the table's distance (None: none yet)."""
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
        winner, share, nearest = _decide(owners, dists, self.vote)
        return self._recognition(self._label_of[winner], share, nearest, owners, dists)

    def _recognition(
        self,
        label: str,
        share: float,
        nearest: float,
        owners: np.ndarray,
        dists: np.ndarray,
    ) -> Recognition:
        """The answer with its open-set verdict: ``confidence`` is the label's share of the
        votes times how likely a view this far is of a known object at all."""
        threshold = self.label_threshold(label)
        return Recognition(
            label=label,
            confidence=share * known_likelihood(nearest, threshold),
            distance=nearest,
            unknown=threshold is not None and nearest > threshold,
            threshold=threshold,
            neighbours=self._neighbours(owners, dists),
        )

    def _neighbours(self, owners: np.ndarray, dists: np.ndarray) -> tuple[tuple[str, float], ...]:
        return tuple(
            (self._label_of[o], float(d))
            for o, d in zip(owners.tolist(), dists.tolist(), strict=True)
        )

    def _proba(self, x: np.ndarray) -> dict[str, float]:
        _, owners, dists = self._table.search(x, self.k)
        weights = _weights(dists, self.vote)
        proba: dict[str, float] = {}
        for owner, weight in zip(owners.tolist(), weights.tolist(), strict=True):
            label = self._label_of[owner]
            proba[label] = proba.get(label, 0.0) + weight
        total = sum(proba.values())
        if self.vote == "nearest":  # the answer is the nearest's label: give it the mass
            return {self._label_of[int(owners[0])]: 1.0}
        return {label: p / total for label, p in proba.items()}

    def predict_many(self, xs: np.ndarray) -> list[str | None]:
        xs = np.asarray(xs, dtype=np.float64)
        if self._table.count == 0:
            return [None] * len(xs)
        owners, dists = self._table.search_many(xs, self.k)
        return [
            self._label_of[_decide(o, d, self.vote)[0]] for o, d in zip(owners, dists, strict=True)
        ]

    def _extra_global_state(self) -> State:
        return {
            "calibration": np.array(list(self._calibration.samples), dtype=np.float64),
            "norms": np.array([self._norm_sum, self._norm_count], dtype=np.float64),
        }

    def _set_extra_global_state(self, state: State) -> None:
        self._calibration.reset(state["calibration"].tolist())
        if "norms" in state:  # memories saved before the prior have none
            self._norm_sum, count = (float(v) for v in state["norms"])
            self._norm_count = int(count)
            if self._norm_count:
                self._calibration.set_scale(self._norm_sum / self._norm_count)

    def _merge_extra_global_state(self, state: State) -> None:
        self._calibration.reset([*self._calibration.samples, *state["calibration"].tolist()])
        if "norms" in state:
            self._norm_sum += float(state["norms"][0])
            self._norm_count += int(state["norms"][1])
            if self._norm_count:
                self._calibration.set_scale(self._norm_sum / self._norm_count)


def known_likelihood(distance: float, threshold: float | None) -> float:
    """How likely a view at ``distance`` from its answer is of a known object: 1 at the
    stored view, 1/2 at the open-set threshold, falling steeply beyond it."""
    if threshold is None or not math.isfinite(distance):
        return 1.0 if math.isfinite(distance) else 0.0
    if threshold <= 0.0:
        return 1.0 if distance <= 0.0 else 0.0
    return 1.0 / (1.0 + (distance / threshold) ** 8)
