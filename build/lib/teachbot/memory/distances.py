"""Distances between descriptors, and a growable table of vectors searched by k-NN.

Euclidean, cosine and Hellinger are euclidean distances after a fixed map (identity, L2
normalisation, element-wise square root), so the table stores mapped vectors and one
matrix-vector product ranks them all. Chi-square has no such map and is computed directly.
"""

from __future__ import annotations

import copy
import logging
import math
import threading
from collections.abc import Sequence
from typing import Any

import numpy as np

from teachbot.memory.index import ApproximateIndex, faiss_available

logger = logging.getLogger(__name__)

__all__ = [
    "DISTANCES",
    "OPEN_SET_PRIORS",
    "VectorTable",
    "auto_distance",
    "check_distance",
    "convert_distance",
    "embed",
    "open_set_prior",
    "pair_distances",
    "to_distance",
]

DISTANCES = ("euclidean", "cosine", "hellinger", "chi2")

_EPS = 1e-12


def auto_distance(descriptor: str) -> str:
    """The distance that suits a descriptor (``distance: auto``): Hellinger for colour
    histograms, cosine for CNN features, euclidean for the fused vector."""
    return {"hcrgb": "hellinger", "hsv": "hellinger", "cnn": "cosine"}.get(descriptor, "euclidean")


#: The open-set threshold a memory uses before it has measured its own, per distance, for
#: the descriptor ``auto_distance`` pairs with it (hellinger: hcrgb, cosine: cnn, euclidean:
#: fused, relative to the vectors' mean norm, which is 1 for fused). Measured on the iCub
#: robot-camera set: the 95% quantile of the distance from a view to the nearest view of
#: the same object under another condition, times 1.25 (the rule the memory applies to its
#: own records). COIL-100 gives 0.240 / 0.149 / 0.514 and CORe50's whole-scene patches
#: 1.2 / 0.86 / 1.5 (no use: there another object is nearer than the same one). chi2 has
#: none. ``python benchmarks/open_set.py --measure-prior`` reproduces them. The cold-start
#: tests run on COIL-100 views, not on iCub.
OPEN_SET_PRIORS: dict[str, float] = {
    "hellinger": 0.439,
    "cosine": 0.165,
    "euclidean": 0.697,
}


def open_set_prior(distance: str) -> float | None:
    """The measured prior threshold for ``distance`` (see ``OPEN_SET_PRIORS``)."""
    return OPEN_SET_PRIORS.get(check_distance(distance))


def convert_distance(value: float, source: str, target: str) -> float:
    """A distance in ``source`` units restated in ``target`` units, where one is the
    euclidean distance of the other's embedding (cosine 1 - cos <-> the chord sqrt(2 d))."""
    if source == target:
        return value
    if source == "cosine" and target == "euclidean":
        return math.sqrt(2.0 * value)
    if source == "euclidean" and target == "cosine":
        return value * value / 2.0
    if {source, target} <= {"hellinger", "euclidean"}:
        return value  # the Hellinger embedding's euclidean distance is the Hellinger distance
    raise ValueError(f"cannot convert a {source} distance to {target}")


def check_distance(name: str) -> str:
    if name not in DISTANCES:
        raise ValueError(f"unknown distance {name!r}; choose one of {', '.join(DISTANCES)}")
    return name


def embed(x: np.ndarray, distance: str) -> np.ndarray:
    """Map vectors (1-D or rows of a 2-D array) so that euclidean distance ranks them."""
    x = np.asarray(x, dtype=np.float64)
    if distance == "cosine":
        norm = np.linalg.norm(x, axis=-1, keepdims=True)
        return x / np.maximum(norm, _EPS)
    if distance == "hellinger":
        # For L1-normalised histograms, ||sqrt(p) - sqrt(q)|| / sqrt(2) is the Hellinger distance.
        total = np.maximum(np.abs(x).sum(axis=-1, keepdims=True), _EPS)
        return np.sqrt(np.clip(x, 0.0, None) / total) / math.sqrt(2.0)
    return x


def to_distance(squared_embedded: np.ndarray | float, distance: str) -> np.ndarray:
    """Squared euclidean distance between embedded vectors -> the named distance."""
    sq = np.maximum(np.asarray(squared_embedded, dtype=np.float64), 0.0)
    if distance == "cosine":
        return sq / 2.0  # 1 - cos for unit vectors
    return np.sqrt(sq)


def _chi2(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Symmetric chi-square: 0.5 * sum (a-b)^2 / (a+b), rows of a against one b (or pairwise)."""
    num = (a - b) ** 2
    den = np.clip(a, 0.0, None) + np.clip(b, 0.0, None) + _EPS
    return 0.5 * np.sum(num / den, axis=-1)


def pair_distances(points: np.ndarray, distance: str) -> np.ndarray:
    """All pairwise distances between the rows of ``points`` (raw descriptors), n x n."""
    if distance == "chi2":
        return _chi2(points[:, None, :], points[None, :, :])
    e = embed(points, distance)
    sqnorm = np.einsum("ij,ij->i", e, e)
    sq = sqnorm[:, None] + sqnorm[None, :] - 2.0 * (e @ e.T)  # one BLAS call, not n*n*d
    np.fill_diagonal(sq, 0.0)
    return to_distance(sq, distance)


#: Below this many rows a search is one brute-force matrix-vector product.
PRUNE_MIN_ROWS = 4096
#: Width of the projection used for lower bounds in pruned searches.
PRUNE_DIM = 64
#: From this many rows a single-query search asks an approximate index (faiss IVF, see
#: memory.index) for candidates and ranks them exactly; below it, search is exact.
APPROX_MIN_ROWS = 50_000


class VectorTable:
    """Rows of vectors with an owner id each; rows can be added, replaced and removed.

    Storage is one contiguous float32 block that doubles when full; a removed row is
    recycled, and its squared norm is set to +inf so that searches skip it for free.

    Large tables are searched exactly but with pruning: the rows are also kept projected
    onto their top ``PRUNE_DIM`` principal directions. A projection onto orthonormal
    directions never lengthens a vector, so the projected distance is a lower bound of the
    true one; only rows whose bound beats the k-th best true distance found so far are
    compared in full. The directions are refitted each time the table doubles; how good
    they are changes the speed, never the answer.
    """

    def __init__(
        self,
        distance: str,
        dim: int | None = None,
        prune: bool = True,
        approximate_above: int | None = APPROX_MIN_ROWS,
        index_in_background: bool = True,
        index: ApproximateIndex | None = None,
    ) -> None:
        self.distance = check_distance(distance)
        self.prune = prune and distance != "chi2"
        #: rows from which search() uses the approximate index (None: always exact)
        self.approximate_above = None if distance == "chi2" else approximate_above
        #: build the index on a thread (faiss releases the GIL) and search exactly meanwhile:
        #: a build over 200,000 vectors takes a minute or more, no conversation waits that long
        self.index_in_background = index_in_background
        #: the approximate index's settings (built from these when first needed)
        self.index_settings = (index or ApproximateIndex()).unbuilt()
        self._index: ApproximateIndex | None = None
        self._build: tuple[threading.Thread, ApproximateIndex, dict[str, Any]] | None = None
        self._pending: list[tuple[int, np.ndarray | None]] = []  # changes during a build
        self._no_faiss = False
        self._basis: np.ndarray | None = None  # d x PRUNE_DIM, orthonormal columns
        self._proj = np.zeros((0, 0), dtype=np.float32)
        self._projnorm = np.zeros(0, dtype=np.float64)
        self._basis_rows = 0
        self._dim = dim
        self._emb = np.zeros((0, 0), dtype=np.float32)
        self._raw: np.ndarray | None = None  # chi2 needs the raw vectors
        self._sqnorm = np.zeros(0, dtype=np.float64)
        self._owner = np.zeros(0, dtype=np.int64)
        self._free: list[int] = []
        self._size = 0  # rows ever used (high-water mark)
        self.count = 0

    def _ensure(self, dim: int) -> None:
        if self._emb.shape[1] == 0:
            self._dim = dim
            self._emb = np.zeros((16, dim), dtype=np.float32)
            self._sqnorm = np.full(16, np.inf)
            self._owner = np.full(16, -1, dtype=np.int64)
            if self.distance == "chi2":
                self._raw = np.zeros((16, dim), dtype=np.float32)
        if self._size == self._emb.shape[0] and not self._free:
            grow = self._emb.shape[0]
            self._emb = np.vstack([self._emb, np.zeros((grow, dim), dtype=np.float32)])
            self._sqnorm = np.concatenate([self._sqnorm, np.full(grow, np.inf)])
            self._owner = np.concatenate([self._owner, np.full(grow, -1, dtype=np.int64)])
            if self._basis is not None:
                self._proj = np.vstack([self._proj, np.zeros((grow, PRUNE_DIM), np.float32)])
                self._projnorm = np.concatenate([self._projnorm, np.full(grow, np.inf)])
            if self._raw is not None:
                self._raw = np.vstack([self._raw, np.zeros((grow, dim), dtype=np.float32)])

    def add(self, vector: np.ndarray, owner: int) -> int:
        self._ensure(vector.size)
        if self._free:
            row = self._free.pop()
        else:
            row = self._size
            self._size += 1
        self.set(row, vector)
        self._owner[row] = owner
        self.count += 1
        return row

    def set(self, row: int, vector: np.ndarray) -> None:
        e = embed(vector, self.distance).astype(np.float32)
        self._emb[row] = e
        if self._index is not None and self._index.built:
            self._index.upsert(row, e)
        if self._build is not None:
            self._pending.append((row, e))
        self._sqnorm[row] = float(np.dot(e.astype(np.float64), e.astype(np.float64)))
        if self._basis is not None:
            p = e @ self._basis
            self._proj[row] = p
            self._projnorm[row] = float(np.dot(p.astype(np.float64), p.astype(np.float64)))
        if self._raw is not None:
            self._raw[row] = vector

    def distances_to(self, x: np.ndarray, rows: Sequence[int]) -> np.ndarray:
        """Distances from raw ``x`` to the given rows, in the table's own distance."""
        index = np.asarray(rows, dtype=np.int64)
        if self.distance == "chi2":
            if self._raw is None:
                raise RuntimeError("chi2 table without raw vectors")
            return np.asarray(_chi2(self._raw[index].astype(np.float64), x))
        e = embed(x, self.distance).astype(np.float32)
        return np.asarray(to_distance(self._exact(e, index), self.distance))

    def remove(self, row: int) -> None:
        if self._index is not None:
            self._index.discard(row)
        if self._build is not None:
            self._pending.append((row, None))
        self._sqnorm[row] = np.inf
        if self._basis is not None:
            self._projnorm[row] = np.inf
        self._owner[row] = -1
        self._free.append(row)
        self.count -= 1

    def set_owner(self, row: int, owner: int) -> None:
        self._owner[row] = owner

    def search(self, x: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The k nearest rows to ``x``: (rows, owners, distances), nearest first.

        Ties in distance go to the lower row number, so results do not depend on the
        order numpy's partial sort happens to return.
        """
        if self.count == 0:
            empty = np.zeros(0, dtype=np.int64)
            return empty, empty, np.zeros(0)
        k = min(k, self.count)
        if self.distance == "chi2":
            if self._raw is None:
                raise RuntimeError("chi2 table without raw vectors")
            dist = _chi2(self._raw[: self._size].astype(np.float64), x)
            dist[self._owner[: self._size] < 0] = np.inf
            return self._select(np.arange(self._size), dist, k)
        e = embed(x, self.distance).astype(np.float32)
        if self._wants_index():
            index = self._ensure_index()
            if index is not None:
                rows = index.search(e, k)
                if rows.size >= k:
                    return self._select(rows, self._exact(e, rows), k)
        if self._wants_basis():
            self._fit_basis()
        if self._basis is None or self.count < PRUNE_MIN_ROWS:
            return self._select(np.arange(self._size), self._exact(e, slice(0, self._size)), k)
        # pruned: lower bounds for all rows, exact distances for the few that can win
        p = e @ self._basis
        bound = self._projnorm[: self._size] - 2.0 * (self._proj[: self._size] @ p)
        bound += float(np.dot(p.astype(np.float64), p.astype(np.float64)))
        first = np.argpartition(bound, min(bound.size, 8 * k + 56) - 1)[: 8 * k + 56]
        kth = np.partition(self._exact(e, first), k - 1)[k - 1]
        # float32 rounding slack: a bound may exceed its true distance by a hair
        rows = np.flatnonzero(bound <= kth * (1.0 + 1e-4) + 1e-6)
        return self._select(rows, self._exact(e, rows), k)

    def _exact(self, e: np.ndarray, rows: np.ndarray | slice) -> np.ndarray:
        """Squared euclidean distances from embedded ``e`` to the given rows (inf if free)."""
        score = self._sqnorm[rows] - 2.0 * (self._emb[rows] @ e).astype(np.float64)
        return np.asarray(score + float(np.dot(e.astype(np.float64), e.astype(np.float64))))

    def _wants_index(self) -> bool:
        return (
            self.approximate_above is not None
            and self.count >= self.approximate_above
            and not self._no_faiss
        )

    def _ensure_index(self) -> ApproximateIndex | None:
        """The approximate index, (re)built when missing or mostly stale. A build runs on its
        own thread (``index_in_background``); until it is done the old graph answers (its
        stale rows are skipped), or nothing does and the search is exact."""
        self._swap_in_built()
        if self._index is not None and self._index.built and not self._index.needs_rebuild():
            return self._index
        if not faiss_available():
            self._no_faiss = True
            logger.warning(
                "%d vectors: exact search (pip install faiss-cpu==1.15.1 for the approximate "
                "index)",
                self.count,
            )
            return None
        if self._build is None:
            self._start_build()
            if not self.index_in_background:
                self.wait_for_index()
        return self._index if self._index is not None and self._index.built else None

    def _start_build(self) -> None:
        alive = np.flatnonzero(np.isfinite(self._sqnorm[: self._size]))
        vectors = self._emb[alive].copy()  # the thread reads its own copy, never the table
        new = (self._index or self.index_settings).unbuilt()
        outcome: dict[str, Any] = {}

        def build() -> None:
            try:
                new.build(vectors, alive)
            except Exception as exc:  # reported on the table's thread, at the swap
                outcome["error"] = exc

        thread = threading.Thread(target=build, name="teachbot-index", daemon=True)
        self._build, self._pending = (thread, new, outcome), []
        logger.info("building the approximate index over %d vectors", len(alive))
        thread.start()

    def wait_for_index(self) -> None:
        """Wait for a build in progress and put its index in use."""
        if self._build is not None:
            self._build[0].join()
            self._swap_in_built()

    def _swap_in_built(self) -> None:
        """A finished build replaces the index, with the changes made while it ran."""
        if self._build is None or self._build[0].is_alive():
            return
        _, new, outcome = self._build
        self._build = None
        pending, self._pending = self._pending, []
        if "error" in outcome:
            self._no_faiss = True
            logger.warning("approximate index failed (%s): exact search", outcome["error"])
            return
        for row, e in pending:
            if e is None:
                new.discard(row)
            else:
                new.upsert(row, e)
        self._index = new

    def __deepcopy__(self, memo: dict[int, Any]) -> VectorTable:
        """A copy without the index and its build (a copy builds its own when it needs one)."""
        clone = object.__new__(type(self))
        memo[id(self)] = clone
        for key, value in self.__dict__.items():
            if key in ("_index", "_build"):
                value = None
            elif key == "_pending":
                value = []
            else:
                value = copy.deepcopy(value, memo)
            setattr(clone, key, value)
        return clone

    def _wants_basis(self) -> bool:
        if not self.prune or self.count < PRUNE_MIN_ROWS or self._emb.shape[1] <= 2 * PRUNE_DIM:
            return False
        return self._basis is None or self.count >= 2 * self._basis_rows

    def _fit_basis(self) -> None:
        """Top principal directions of (a sample of) the rows, by a randomised range finder."""
        rng = np.random.default_rng(0)
        alive = np.flatnonzero(np.isfinite(self._sqnorm[: self._size]))
        sample = alive if alive.size <= 4096 else np.sort(rng.choice(alive, 4096, replace=False))
        x = self._emb[sample].astype(np.float64)
        x -= x.mean(axis=0)
        omega = rng.normal(size=(x.shape[1], PRUNE_DIM + 16))
        q, _ = np.linalg.qr(x @ omega)
        for _ in range(2):  # power iterations sharpen the leading directions
            q, _ = np.linalg.qr(x @ (x.T @ q))
        _, _, vt = np.linalg.svd(q.T @ x, full_matrices=False)
        self._basis = np.ascontiguousarray(vt[:PRUNE_DIM].T, dtype=np.float32)
        proj = self._emb @ self._basis
        self._proj = np.ascontiguousarray(proj, dtype=np.float32)
        self._projnorm = np.sum(proj.astype(np.float64) ** 2, axis=1)
        self._projnorm[~np.isfinite(self._sqnorm)] = np.inf
        self._basis_rows = self.count

    def _select(
        self, rows: np.ndarray, score: np.ndarray, k: int
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The k best of ``rows`` by ``score`` (ties: lower row), as search() returns them."""
        if k < score.size:
            part = np.argpartition(score, k - 1)[:k]
            # include rows tied with the k-th best so the tie rule below sees them all
            kth = score[part].max()
            part = np.flatnonzero(score <= kth)
        else:
            part = np.arange(score.size)
        order = np.lexsort((rows[part], score[part]))[:k]
        best = part[order]
        dist = score[best] if self.distance == "chi2" else to_distance(score[best], self.distance)
        chosen = rows[best]
        return chosen, self._owner[chosen].copy(), np.asarray(dist, dtype=np.float64)

    def search_many(self, xs: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
        """Batched k-NN for evaluation: (owners, distances), each n x k (k capped by count)."""
        k = min(k, self.count)
        n = len(xs)
        if k == 0:
            return np.zeros((n, 0), dtype=np.int64), np.zeros((n, 0))
        if self.distance == "chi2":
            out_o = np.zeros((n, k), dtype=np.int64)
            out_d = np.zeros((n, k))
            for i, x in enumerate(xs):
                _, owners, dists = self.search(x, k)
                out_o[i], out_d[i] = owners, dists
            return out_o, out_d
        e = embed(xs, self.distance).astype(np.float32)
        score = self._sqnorm[None, : self._size] - 2.0 * (e @ self._emb[: self._size].T)
        score += np.sum(e.astype(np.float64) ** 2, axis=1, keepdims=True)
        # stable sort: equal distances keep row order, the same tie rule as search()
        order = np.argsort(score, axis=1, kind="stable")[:, :k]
        owners = self._owner[order]
        dists = to_distance(np.take_along_axis(score, order, axis=1), self.distance)
        return owners, np.asarray(dists)
