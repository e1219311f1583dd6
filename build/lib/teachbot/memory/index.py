"""An approximate nearest-neighbour index for very large memories (faiss IVF or HNSW).

A fleet's shared memory may hold 10,000 objects x 20 vectors; exact search over 200,000
1280-d vectors costs several milliseconds per query even when pruned. Above a size threshold
the vector table asks this index for a few dozen candidate rows and ranks only those exactly,
so every distance it reports is exact and only a true neighbour outside the candidates can be
missed (``benchmarks/bench_memory.py`` measures how often the answer differs).

The index works in a PCA projection of the table's embedded rows (the projection keeps the
directions that rank the candidates, and the exact re-rank repairs the rest). Two kinds:
``ivf`` (the default) cuts the projected rows into ``nlist`` k-means cells stored as 8-bit
codes and scans the ``beam`` cells nearest the query; ``hnsw`` walks a graph with a search
beam of ``beam``. On the benchmark's 10,000 overlapping objects the cells gave more same
answers per millisecond than the graph and build in a third of its time (docs/memory.md).
Rows added or replaced after the build are added to the index; a replaced or removed row's
old entry stays but is ignored, and the index is rebuilt when such stale entries outnumber
the live ones, or (ivf) when the rows have doubled since the build.

The vector table builds the index on a thread of its own and searches exactly until it is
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

__all__ = ["KINDS", "ApproximateIndex", "faiss_available"]

logger = logging.getLogger(__name__)


def faiss_available() -> bool:
    try:
        import faiss  # noqa: F401
    except ImportError:
        return False
    return True


#: the kinds of index; the first is the default
KINDS = ("ivf", "hnsw")


class ApproximateIndex:
    """Candidate rows for a query vector; rows are the vector table's row numbers.

    ``kind``: ``ivf`` (k-means cells, 8-bit codes) or ``hnsw`` (a graph); ``pca_dim``: width
    of the projection the index is built in (no projection when the vectors are not wider);
    ``beam``: cells scanned (ivf) or the graph's search beam (hnsw); ``candidates``: rows a
    query returns for the exact re-rank; ``cell_size`` and ``max_cells``: the ivf cells (one per
    ``cell_size`` rows, at most ``max_cells``); ``m`` and ``ef_construction``: the graph's links
    per node and build beam.
    """

    def __init__(
        self,
        kind: str = "ivf",
        pca_dim: int = 128,
        beam: int = 32,
        candidates: int = 48,
        cell_size: int = 100,
        max_cells: int = 4096,
        m: int = 32,
        ef_construction: int = 40,
        seed: int = 0,
    ) -> None:
        if kind not in KINDS:
            raise ValueError(f"unknown index kind {kind!r} (known: {', '.join(KINDS)})")
        if min(pca_dim, beam, candidates, cell_size, max_cells, m, ef_construction) < 1:
            raise ValueError("index sizes must be positive")
        self.kind = kind
        self.pca_dim = pca_dim
        self.beam = beam
        self.candidates = candidates
        self.cell_size = cell_size
        self.max_cells = max_cells
        self.m = m
        self.ef_construction = ef_construction
        self.seed = seed
        self._index: Any = None
        self._inner: Any = None  # the ivf or hnsw index behind the projection
        self._row_of_id = np.zeros(0, dtype=np.int64)  # -1: a stale entry
        self._id_of_row: dict[int, int] = {}
        self._n_ids = 0
        self._built_rows = 0

    def unbuilt(self) -> ApproximateIndex:
        """A new index with these settings and nothing built yet."""
        return ApproximateIndex(self.kind, self.pca_dim, self.beam, self.candidates,
                                self.cell_size, self.max_cells, self.m, self.ef_construction,
                                self.seed)  # fmt: skip

    @property
    def built(self) -> bool:
        return self._index is not None

    @property
    def stale(self) -> int:
        """Entries in the index that no longer stand for a live row."""
        return self._n_ids - len(self._id_of_row)

    def needs_rebuild(self) -> bool:
        """Mostly stale, or (ivf) twice the rows it was built for: its cells were sized then."""
        live = len(self._id_of_row)
        grown = self.kind == "ivf" and live > 2 * self._built_rows
        return self._index is None or self.stale > live or grown

    def build(self, vectors: np.ndarray, rows: np.ndarray) -> None:
        """(Re)build the index over ``vectors`` (embedded, float32), one per table row."""
        import faiss

        faiss.omp_set_num_threads(1)
        vectors = np.ascontiguousarray(vectors, dtype=np.float32)
        dim = vectors.shape[1]
        width = min(self.pca_dim, dim)
        rng = np.random.default_rng(self.seed)
        inner: Any
        if self.kind == "hnsw":
            inner = faiss.IndexHNSWFlat(width, self.m)
            inner.hnsw.efConstruction = self.ef_construction
            train_rows = 0
        else:
            cells = max(1, min(self.max_cells, len(vectors) // self.cell_size))
            inner = faiss.IndexIVFScalarQuantizer(
                faiss.IndexFlatL2(width), width, cells, faiss.ScalarQuantizer.QT_8bit
            )
            inner.cp.niter = 10  # k-means iterations: more cost build time, not recall
            inner.cp.min_points_per_centroid = 20  # no warning: 25 a cell are enough here
            inner.cp.seed = self.seed
            train_rows = 25 * cells  # k-means on a sample of 25 rows a cell
        index: Any = inner
        if dim > self.pca_dim:
            pca = faiss.PCAMatrix(dim, self.pca_dim)
            pca.train(_sample(vectors, 20000, rng))
            index = faiss.IndexPreTransform(pca, inner)  # trains only what is untrained
        if train_rows:
            index.train(_sample(vectors, train_rows, rng))
        index.add(vectors)
        self._index = index
        self._inner = inner
        self._set_beam()
        self._row_of_id = np.asarray(rows, dtype=np.int64).copy()
        self._id_of_row = {int(r): i for i, r in enumerate(self._row_of_id.tolist())}
        self._n_ids = self._built_rows = len(self._row_of_id)
        logger.info("built an approximate index (%s) over %d vectors", self.kind, self._n_ids)

    def set_search(self, beam: int, candidates: int) -> None:
        """Change the search beam and the re-ranked candidates; what was built is kept."""
        if min(beam, candidates) < 1:
            raise ValueError("index sizes must be positive")
        self.beam, self.candidates = beam, candidates
        self._set_beam()

    def _set_beam(self) -> None:
        if self._inner is None:
            return
        if self.kind == "hnsw":
            self._inner.hnsw.efSearch = self.beam
        else:
            self._inner.nprobe = self.beam

    def upsert(self, row: int, vector: np.ndarray) -> None:
        """The row now holds ``vector`` (added or replaced)."""
        if self._index is None:
            return
        self._index.add(np.ascontiguousarray(vector, dtype=np.float32)[None, :])
        if self._n_ids == len(self._row_of_id):
            grow = max(16, len(self._row_of_id))
            self._row_of_id = np.concatenate([self._row_of_id, np.full(grow, -1, np.int64)])
        self.discard(row)
        self._row_of_id[self._n_ids] = row
        self._id_of_row[row] = self._n_ids
        self._n_ids += 1

    def discard(self, row: int) -> None:
        """The row's entry no longer stands for it (removed, or about to be replaced)."""
        old = self._id_of_row.pop(row, None)
        if old is not None:
            self._row_of_id[old] = -1  # searches skip it

    def search(self, vector: np.ndarray, k: int) -> np.ndarray:
        """Candidate rows (at least ``k`` asked for), live rows only, no order promised."""
        if self._index is None:
            raise RuntimeError("approximate index searched before build()")
        want = max(self.candidates, 4 * k)
        query = np.ascontiguousarray(vector, dtype=np.float32)[None, :]
        _, ids = self._index.search(query, want)
        rows = self._row_of_id[ids[0][ids[0] >= 0]]
        return np.asarray(rows[rows >= 0], dtype=np.int64)


def _sample(vectors: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
    """At most ``n`` of the rows, drawn without replacement, in row order."""
    if len(vectors) <= n:
        return vectors
    return np.ascontiguousarray(vectors[np.sort(rng.choice(len(vectors), n, replace=False))])
