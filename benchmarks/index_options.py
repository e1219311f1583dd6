"""Settings of the approximate index measured on bench_memory.py's synthetic memory, faiss alone.

How the shipped index settings were chosen (docs/memory.md, "How the setting was found"):
the memory's vectors are made as ``bench_memory.py`` makes them (the same seed, so the same
200,000 stored vectors), but the queries come from another random stream, so the benchmark's
own queries stay held out from this choice. For every setting: the share of queries whose
nearest stored vector's object (found among the index's candidates, ranked exactly) is the
exact search's, and the median time of the index search plus that exact re-rank. Also the
object-centroid pre-filter (the exact nearest object means, then their views only): how
often the exact answer's object is among the C nearest means.

    python benchmarks/index_options.py --within-between 0.34 --cells 50 100 --beams 16 24 32 48
    python benchmarks/index_options.py --hnsw 40 200 --hnsw-beams 64 128 256 --centroids 10 50 200
    python benchmarks/index_options.py --cells --factory IVF2000,PQ64x4fs:128:200 --beams 96 128

``--factory SPEC:PCA:CANDIDATES`` measures a faiss ``index_factory`` index the memory does
not ship (4-bit fast-scan product codes, a wider projection), built the same way: PCA to
PCA dims, the index over the projected rows, CANDIDATES re-ranked exactly.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench_memory import CAP, DIM, SPECTRUM_SLOPE, WITHIN_BETWEEN, make_views

from teachbot.memory.index import ApproximateIndex

QUERY_SEED = 12345  # not the benchmark's stream


def make_memory(
    n_objects: int, queries: int, seed: int, within_between: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(stored vectors as float32, their objects, query vectors): bench_memory's fill."""
    rng = np.random.default_rng(seed)
    std = np.sqrt(np.arange(1, DIM + 1, dtype=np.float64) ** SPECTRUM_SLOPE)
    centres = rng.normal(size=(n_objects, DIM)) * std
    centres[:, 0] += 3.0
    owners = np.repeat(np.arange(n_objects), CAP)
    stored = make_views(rng, centres, owners, within_between).astype(np.float32)
    other = np.random.default_rng(QUERY_SEED)
    asked = other.integers(n_objects, size=queries)
    return stored, owners, make_views(other, centres, asked, within_between).astype(np.float32)


def exact_owner(stored: np.ndarray, owners: np.ndarray, queries: np.ndarray) -> np.ndarray:
    """The object of each query's nearest stored vector (the vectors are unit length)."""
    best = np.zeros(len(queries), dtype=np.int64)
    for start in range(0, len(queries), 100):  # 100 x 200,000 scores at a time
        best[start : start + 100] = np.argmax(queries[start : start + 100] @ stored.T, axis=1)
    return owners[best]


def measure_index(
    index: ApproximateIndex,
    beams: list[int],
    stored: np.ndarray,
    owners: np.ndarray,
    queries: np.ndarray,
    truth: np.ndarray,
) -> list[tuple[str, float, int, float, float]]:
    """(index, build s, beam, median ms, same) for each beam on one build."""
    start = time.perf_counter()
    index.build(stored, np.arange(len(stored)))
    build_s = time.perf_counter() - start
    name = index.kind + (
        f" {index.cell_size}/cell" if index.kind == "ivf" else f" efC {index.ef_construction}"
    )
    rows = []
    for beam in beams:
        index.set_search(beam, index.candidates)
        ms, same = time_queries(lambda q: index.search(q, 3), stored, owners, queries, truth)
        rows.append((name, build_s, beam, ms, same))
        print(f"# {name} beam {beam} measured", file=sys.stderr, flush=True)
    return rows


def time_queries(
    search: Callable[[np.ndarray], np.ndarray],
    stored: np.ndarray,
    owners: np.ndarray,
    queries: np.ndarray,
    truth: np.ndarray,
) -> tuple[float, float]:
    """(median ms, share of same answers) of ``search`` (a query -> candidate rows) followed
    by the exact re-rank of its candidates."""
    times, same = [], 0
    for q, want in zip(queries, truth, strict=True):
        start = time.perf_counter()
        found = search(q)
        got = owners[found[np.argmax(stored[found] @ q)]]
        times.append(time.perf_counter() - start)
        same += int(got == want)
    return float(np.median(times)) * 1000.0, same / len(queries)


def measure_factory(
    spec: str,
    beams: list[int],
    stored: np.ndarray,
    owners: np.ndarray,
    queries: np.ndarray,
    truth: np.ndarray,
) -> list[tuple[str, float, int, float, float]]:
    """As ``measure_index``, for ``FACTORY:PCA:CANDIDATES`` (an ivf factory string)."""
    import faiss

    factory, pca_dim, candidates = spec.rsplit(":", 2)
    width, want = int(pca_dim), int(candidates)
    faiss.omp_set_num_threads(1)
    rng = np.random.default_rng(0)
    start = time.perf_counter()
    pca = faiss.PCAMatrix(DIM, width)
    pca.train(stored[rng.choice(len(stored), min(len(stored), 20000), replace=False)])
    index = faiss.index_factory(width, factory)
    ivf = faiss.extract_index_ivf(index)
    ivf.cp.niter, ivf.cp.min_points_per_centroid = 10, 20  # as ApproximateIndex builds
    projected = pca.apply(stored)
    index.train(projected[rng.choice(len(stored), min(len(stored), 25 * ivf.nlist), replace=False)])
    index.add(projected)
    build_s = time.perf_counter() - start

    def search(q: np.ndarray) -> np.ndarray:
        ids = index.search(pca.apply(q[None, :]), want)[1][0]
        return np.asarray(ids[ids >= 0])

    rows = []
    name = f"{factory} pca {width} cand {want}"
    for beam in beams:
        ivf.nprobe = beam
        ms, same = time_queries(search, stored, owners, queries, truth)
        rows.append((name, build_s, beam, ms, same))
        print(f"# {name} beam {beam} measured", file=sys.stderr, flush=True)
    return rows


def centroid_recall(
    stored: np.ndarray, owners: np.ndarray, queries: np.ndarray, truth: np.ndarray, tops: list[int]
) -> list[float]:
    """Share of queries whose exact answer's object is among the C nearest object means."""
    n_objects = int(owners.max()) + 1
    means = stored.reshape(n_objects, CAP, DIM).mean(axis=1)
    score = np.sum(means.astype(np.float64) ** 2, axis=1)[None, :] - 2.0 * (queries @ means.T)
    rank = np.sum(score < score[np.arange(len(queries)), truth][:, None], axis=1)
    return [float(np.mean(rank < c)) for c in tops]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--objects", type=int, default=10000)
    parser.add_argument("--queries", type=int, default=400)
    parser.add_argument("--seed", type=int, default=0, help="the memory's (bench_memory.py's)")
    parser.add_argument("--within-between", type=float, default=WITHIN_BETWEEN)
    parser.add_argument("--cells", type=int, nargs="*", default=[100], help="ivf rows per cell")
    parser.add_argument("--beams", type=int, nargs="*", default=[16, 24, 32, 48, 64, 96])
    parser.add_argument("--hnsw", type=int, nargs="*", default=[], help="efConstruction values")
    parser.add_argument("--hnsw-beams", type=int, nargs="*", default=[64, 128, 256])
    parser.add_argument("--centroids", type=int, nargs="*", default=[])
    parser.add_argument("--factory", nargs="*", default=[], help="FACTORY:PCA:CANDIDATES")
    args = parser.parse_args()
    stored, owners, queries = make_memory(
        args.objects, args.queries, args.seed, args.within_between
    )
    truth = exact_owner(stored, owners, queries)
    print(
        f"{args.objects} objects x {CAP} views, {DIM}-d, within/between {args.within_between}, "
        f"{args.queries} queries from another stream; ms = index search + exact re-rank"
    )
    print("| index | build s | beam | median ms | same answers as exact |")
    print("|---|---|---|---|---|")
    settings = [(ApproximateIndex("ivf", cell_size=c), args.beams) for c in args.cells]
    settings += [(ApproximateIndex("hnsw", ef_construction=e), args.hnsw_beams) for e in args.hnsw]
    for index, beams in settings:
        for name, build_s, beam, ms, same in measure_index(
            index, beams, stored, owners, queries, truth
        ):
            print(f"| {name} | {build_s:.0f} | {beam} | {ms:.3f} | {same:.3f} |", flush=True)
    for spec in args.factory:
        for name, build_s, beam, ms, same in measure_factory(
            spec, args.beams, stored, owners, queries, truth
        ):
            print(f"| {name} | {build_s:.0f} | {beam} | {ms:.3f} | {same:.3f} |", flush=True)
    if args.centroids:
        recall = centroid_recall(stored, owners, queries, truth, args.centroids)
        print("\n| nearest object means kept | exact answer's object among them |")
        print("|---|---|")
        for c, r in zip(args.centroids, recall, strict=True):
            print(f"| {c} | {r:.3f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
