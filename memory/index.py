"""An approximate nearest-neighbour index for very large memories (faiss HNSW).

A fleet's shared memory may hold 10,000 objects x 20 vectors; exact search over 200,000
1280-d vectors costs several milliseconds per query even when pruned. Above a size threshold
the vector table asks this index for a few dozen candidate rows and ranks only those exactly,
so every distance it reports is exact and only a true neighbour outside the candidates can be
missed (``benchmarks/bench_memory.py`` measures how often the answer differs).

The index is a faiss HNSW graph over a PCA projection of the table's embedded rows (HNSW
search cost grows with the dimension; the projection keeps the directions that rank the
candidates, and the exact re-rank repairs the rest). Rows added or replaced after the build
are added to the graph; a replaced or removed row's old entry stays in the graph but is
ignored, and the graph is rebuilt when such stale entries outnumber the live ones.

The vector table builds the graph on a thread of its own and searches exactly until it is
done (faiss releases the GIL while it builds); see ``VectorTable.index_in_background``.

faiss is imported here only, when a table first grows past the threshold
(``pip install faiss-cpu==1.15.1``; without it the table keeps searching exactly). faiss runs
single-threaded here: its OpenMP threads spin at every barrier when other processes share the
cores (measured: a 2,000-vector build took 75 s on two busy cores).
"""

from __future__ import annotations

import logging
from typing import Any

import numpy as np

__all__ = ["ApproximateIndex", "faiss_available"]

logger = logging.getLogger(__name__)


def faiss_available() -> bool:
    try:
        import faiss  # noqa: F401
    except ImportError:
        return False
    return True


class ApproximateIndex:
    """Candidate rows for a query vector; rows are the vector table's row numbers.

    ``pca_dim``: width of the projection the graph is built in (no projection when the
    vectors are not wider); ``m`` and ``ef_search``: HNSW's links per node and search beam;
    ``candidates``: how many rows a query returns for the exact re-rank.
    """

    def __init__(
        self,
        pca_dim: int = 128,
        m: int = 32,
        ef_construction: int = 40,
        ef_search: int = 64,
        candidates: int = 48,
        seed: int = 0,
    ) -> None:
        if min(pca_dim, m, ef_construction, ef_search, candidates) < 1:
            raise ValueError("index sizes must be positive")
        self.pca_dim = pca_dim
        self.m = m
        self.ef_construction = ef_construction
        self.ef_search = ef_search
        self.candidates = candidates
        self.seed = seed
        self._index: Any = None
        self._graph: Any = None
        self._row_of_id = np.zeros(0, dtype=np.int64)
        self._id_of_row: dict[int, int] = {}
        self._n_ids = 0

    def unbuilt(self) -> ApproximateIndex:
        """A new index with these settings and no graph yet."""
        return ApproximateIndex(self.pca_dim, self.m, self.ef_construction, self.ef_search,
                                self.candidates, self.seed)  # fmt: skip

    @property
    def built(self) -> bool:
        return self._index is not None

    @property
    def stale(self) -> int:
        """Entries in the graph that no longer stand for a live row."""
        return self._n_ids - len(self._id_of_row)

    def needs_rebuild(self) -> bool:
        return self._index is None or self.stale > len(self._id_of_row)

    def build(self, vectors: np.ndarray, rows: np.ndarray) -> None:
        """(Re)build the graph over ``vectors`` (embedded, float32), one per table row."""
        import faiss

        faiss.omp_set_num_threads(1)
        vectors = np.ascontiguousarray(vectors, dtype=np.float32)
        dim = vectors.shape[1]
        graph = faiss.IndexHNSWFlat(min(self.pca_dim, dim), self.m)
        graph.hnsw.efConstruction = self.ef_construction
        graph.hnsw.efSearch = self.ef_search
        index: Any = graph
        if dim > self.pca_dim:
            pca = faiss.PCAMatrix(dim, self.pca_dim)
            rng = np.random.default_rng(self.seed)
            sample = vectors
            if len(vectors) > 20000:
                sample = vectors[np.sort(rng.choice(len(vectors), 20000, replace=False))]
            pca.train(np.ascontiguousarray(sample))
            index = faiss.IndexPreTransform(pca, graph)
        index.add(vectors)
        self._index = index
        self._graph = graph
        self._row_of_id = np.asarray(rows, dtype=np.int64).copy()
        self._id_of_row = {int(r): i for i, r in enumerate(self._row_of_id.tolist())}
        self._n_ids = len(self._row_of_id)
        logger.info("built an approximate index over %d vectors", self._n_ids)

    def set_search(self, ef_search: int, candidates: int) -> None:
        """Change the search beam and the re-ranked candidates; the graph is kept."""
        if min(ef_search, candidates) < 1:
            raise ValueError("index sizes must be positive")
        self.ef_search, self.candidates = ef_search, candidates
        if self._graph is not None:
            self._graph.hnsw.efSearch = ef_search

    def upsert(self, row: int, vector: np.ndarray) -> None:
        """The row now holds ``vector`` (added or replaced)."""
        if self._index is None:
            return
        self._index.add(np.ascontiguousarray(vector, dtype=np.float32)[None, :])
        if self._n_ids == len(self._row_of_id):
            grow = max(16, len(self._row_of_id))
            self._row_of_id = np.concatenate([self._row_of_id, np.full(grow, -1, np.int64)])
        self._row_of_id[self._n_ids] = row
        self._id_of_row[row] = self._n_ids
        self._n_ids += 1

    def discard(self, row: int) -> None:
        self._id_of_row.pop(row, None)

    def search(self, vector: np.ndarray, k: int) -> np.ndarray:
        """Candidate rows (at least ``k`` asked for), live rows only, no order promised."""
        if self._index is None:
            raise RuntimeError("approximate index searched before build()")
        want = max(self.candidates, 4 * k)
        query = np.ascontiguousarray(vector, dtype=np.float32)[None, :]
        _, ids = self._index.search(query, want)
        found = ids[0][ids[0] >= 0]
        rows = self._row_of_id[found]
        live = np.fromiter(
            (self._id_of_row.get(int(r), -1) == int(i) for r, i in zip(rows, found, strict=True)),
            dtype=bool,
            count=len(found),
        )
        return np.asarray(rows[live], dtype=np.int64)
