"""learn_one / predict_one latency of the incremental memory as the number of objects grows.

Each object holds 20 clusters of 1280-d vectors (the cap, as after a long teaching life).
The vectors are synthetic but shaped like real EfficientNet-Lite0 features: measured on
iCub patches, the variance of the j-th principal direction falls as j^-1.37 and the
within-class variance is 0.74 of the between-class variance; both are reproduced here,
then the vectors are L2-normalised and compared by cosine distance, as the CNN descriptor is.

Three searches are measured side by side in one run, on one filled memory and the same
queries (the memory is filled once; only the search switches): the
approximate index (faiss candidates ranked exactly, what the memory uses from
``teachbot.memory.distances.APPROX_MIN_ROWS`` vectors on), exact pruned search and brute force. The
ratio is the number to trust on a noisy machine; 'same' is the share of queries whose answer
(the recognised label) is the one brute force gives. The first approximate query after the
fill builds the index; its time is reported as 'build s', outside the query timings.
``--beams`` adds settings of the shipped index (same build), ``--variants`` other kinds of
index, each built once on the same memory. ``--within-between`` sets how far apart the
synthetic objects are (the default 0.74 was measured on iCub, 0.34 on COIL-100).

    python benchmarks/bench_memory.py                  # 10, 100, 1000, 10000 objects
    python benchmarks/bench_memory.py --objects 10 100 --queries 100
    python benchmarks/bench_memory.py --objects 10000 --no-brute --beams 128:128 256:256
    python benchmarks/bench_memory.py --objects 10000 --no-brute --variants hnsw:64:48 hnsw:128:64
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from teachbot.memory import IncrementalClusterMemory, MemoryStore
from teachbot.memory.distances import VectorTable
from teachbot.memory.index import ApproximateIndex

DIM = 1280
CAP = 20
SPECTRUM_SLOPE = -1.37  # variance of principal direction j ~ j^slope (iCub, EfficientNet-Lite0)
WITHIN_BETWEEN = 0.74  # within-class / between-class variance (iCub, EfficientNet-Lite0)
WITHIN_BETWEEN_COIL = 0.34  # the same on COIL-100's 99 objects (better separated)


def make_views(
    rng: np.random.Generator,
    centres: np.ndarray,
    labels: np.ndarray,
    within_between: float = WITHIN_BETWEEN,
) -> np.ndarray:
    std = np.sqrt(np.arange(1, DIM + 1, dtype=np.float64) ** SPECTRUM_SLOPE)
    noise = rng.normal(size=(len(labels), DIM)) * std * np.sqrt(within_between)
    views = centres[labels] + noise
    return views / np.linalg.norm(views, axis=1, keepdims=True)


def percentiles(samples: list[float]) -> tuple[float, float]:
    ms = np.array(samples) * 1000.0
    return float(np.median(ms)), float(np.percentile(ms, 95))


@dataclass(frozen=True)
class Row:
    """One line of the table."""

    objects: int
    vectors: int | None
    search: str
    learn: tuple[float, float]
    predict: tuple[float, float]
    accuracy: float
    same: float = float("nan")
    build_s: float = float("nan")


SEARCHES = ("brute", "pruned", "approximate")


#: one approximate setting: the index's settings, or None for the memory's own index and
#: (beam, candidates) applied to it
Variant = tuple[ApproximateIndex | None, tuple[int, int] | None]


def parse_variant(text: str) -> ApproximateIndex:
    """KIND:BEAM:CANDIDATES, e.g. hnsw:64:48 or ivf:96:64 (the other settings shipped)."""
    kind, beam, candidates = text.split(":")
    return ApproximateIndex(kind, beam=int(beam), candidates=int(candidates))


def variant_name(index: ApproximateIndex) -> str:
    return f"{index.kind} {index.beam}:{index.candidates}"


def _set_search(table: VectorTable, search: str) -> None:
    table.prune = search == "pruned"
    table.approximate_above = 1 if search == "approximate" else None
    table.index_in_background = False  # the first query waits for the build, timed apart


def measure(
    n_objects: int,
    queries: int,
    seed: int,
    brute: bool = True,
    beams: tuple[tuple[int, int], ...] = (),
    pca_dim: int | None = None,
    variants: tuple[ApproximateIndex, ...] = (),
    within_between: float = WITHIN_BETWEEN,
) -> list[Row]:
    """The rows for one memory size; ``beams`` are further (beam, candidates) settings of
    the shipped approximate index, measured on the same build after the default one;
    ``variants`` other indexes, each built on the same memory; without ``brute`` the exact
    reference is the pruned search (the same answers, measured faster); ``pca_dim`` replaces
    the index's projection width (default: the shipped one)."""
    rng = np.random.default_rng(seed)
    std = np.sqrt(np.arange(1, DIM + 1, dtype=np.float64) ** SPECTRUM_SLOPE)
    centres = rng.normal(size=(n_objects, DIM)) * std
    centres[:, 0] += 3.0  # real pooled features share a large common component
    fill_labels = np.repeat(np.arange(n_objects), CAP)
    fill = make_views(rng, centres, fill_labels, within_between)
    query_labels = rng.integers(n_objects, size=queries)
    query_views = make_views(rng, centres, query_labels, within_between)
    learn_labels = rng.integers(n_objects, size=queries)
    learn_views = make_views(rng, centres, learn_labels, within_between)
    names = [f"object {i}" for i in range(n_objects)]

    memory = IncrementalClusterMemory(cap=CAP, distance="cosine")
    fill_start = time.perf_counter()
    for x, label in zip(fill, fill_labels, strict=True):
        memory.learn_one(x, names[label])
    print(
        f"# {n_objects} objects filled in {time.perf_counter() - fill_start:.0f} s",
        file=sys.stderr,
        flush=True,
    )
    table = memory._table  # speed knobs only: the exact searches answer identically
    shipped = table.index_settings
    if pca_dim is not None:  # built at the first approximate query, with these settings
        shipped.pca_dim = pca_dim
    vectors = memory.stats().stored_vectors
    measured: dict[str, tuple[list[float], list[str | None], float]] = {}
    settings: list[tuple[str, Variant]] = [(s, (None, None)) for s in SEARCHES[:-1]]
    settings = [s for s in settings if brute or s[0] != "brute"]
    settings += [("approximate", (index, None)) for index in variants]
    settings += [("approximate", (None, None))] + [("approximate", (None, b)) for b in beams]
    for search, (index, beam) in settings:  # one memory, every search, the same queries
        _set_search(table, search)
        if search == "approximate" and beam is None:  # an index built anew on this memory
            table._index, table.index_settings = None, index or shipped
        if beam is not None and table._index is not None:
            table._index.set_search(*beam)
        start = time.perf_counter()
        memory.predict_one(query_views[0])  # fits the pruning basis / builds the index
        built = search == "approximate" and beam is None
        build_s = time.perf_counter() - start if built else float("nan")
        predict_times, answers = [], []
        for x in query_views:
            start = time.perf_counter()
            answers.append(memory.predict_one(x))
            predict_times.append(time.perf_counter() - start)
        if index is not None:
            name = variant_name(index)
        elif beam is not None:
            name = f"{shipped.kind} {beam[0]}:{beam[1]}"
        else:
            name = search if search != "approximate" else f"approx {variant_name(shipped)}"
        measured[name] = (predict_times, answers, build_s)
        print(f"# {name} measured", file=sys.stderr, flush=True)
    # learning never searches the whole table (brute and pruned learn alike); with the
    # index each new vector also joins the graph. Half the learns each, after every query.
    learn_of: dict[str, tuple[float, float]] = {}
    for search, half in (
        ("pruned", slice(0, queries // 2)),
        ("approximate", slice(queries // 2, None)),
    ):
        _set_search(table, search)
        learn_times = []
        for x, label in zip(learn_views[half], learn_labels[half], strict=True):
            start = time.perf_counter()
            memory.learn_one(x, names[label])  # at the cap: merge / vote / replace
            learn_times.append(time.perf_counter() - start)
        learn_of[search if search == "pruned" else f"approx {variant_name(shipped)}"] = percentiles(
            learn_times
        )
    del memory, table
    brute_answers = measured["brute" if brute else "pruned"][1]
    rows: list[Row] = []
    for search, (predict_times, answers, build_s) in measured.items():
        hits = [a == names[t] for a, t in zip(answers, query_labels, strict=True)]
        same = [a == b for a, b in zip(answers, brute_answers, strict=True)]
        rows.append(
            Row(
                n_objects,
                vectors,
                search,
                learn_of.get(search, (float("nan"), float("nan"))),
                percentiles(predict_times),
                float(np.mean(hits)),
                float(np.mean(same)),
                build_s,
            )
        )
    if n_objects <= 1000:
        with tempfile.TemporaryDirectory() as folder:
            store = MemoryStore.open(
                Path(folder) / "m.sqlite", params={"cap": CAP, "distance": "cosine"}
            )
            for x, label in zip(fill[: 20 * min(n_objects, 100)], fill_labels, strict=False):
                store.learner.learn_one(x, names[label])  # fill in memory, then persist per learn
            commit_times = []
            for x, label in zip(learn_views[:100], learn_labels[:100], strict=True):
                if label >= min(n_objects, 100):
                    continue
                start = time.perf_counter()
                store.learn_one(x, names[label])
                commit_times.append(time.perf_counter() - start)
            store.close()
        if commit_times:
            nan = float("nan")
            rows.append(
                Row(n_objects, None, "store commit", percentiles(commit_times), (nan, nan), nan)
            )
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--objects", type=int, nargs="+", default=[10, 100, 1000, 10000])
    parser.add_argument("--queries", type=int, default=300)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--no-brute", action="store_true", help="the pruned exact search is the reference"
    )
    parser.add_argument(
        "--beams",
        nargs="*",
        default=[],
        help="more settings of the shipped index on the same build, as BEAM:CANDIDATES",
    )
    parser.add_argument(
        "--variants",
        nargs="*",
        default=[],
        help="other indexes, each built on the same memory, as KIND:BEAM:CANDIDATES",
    )
    parser.add_argument("--pca", type=int, help="the index's projection width (default 128)")
    parser.add_argument(
        "--within-between",
        type=float,
        default=WITHIN_BETWEEN,
        help=f"objects' spread (default {WITHIN_BETWEEN}, iCub; {WITHIN_BETWEEN_COIL}: COIL-100)",
    )
    args = parser.parse_args()
    beams = tuple((int(b.split(":")[0]), int(b.split(":")[1])) for b in args.beams)
    variants = tuple(parse_variant(v) for v in args.variants)
    reference = "pruned" if args.no_brute else "brute"
    header = (
        f"{'objects':>8} {'vectors':>8} {'search':>18} {'learn med':>10} {'learn p95':>10} "
        f"{'pred med':>9} {'pred p95':>9} {'pred x':>7} {'acc':>5} {'same':>5} {'build s':>8}"
    )
    print(
        f"incremental memory, cap {CAP}, {DIM}-d, cosine, within/between "
        f"{args.within_between}; times in ms; "
        f"'pred x' = {reference}/this; 'same' = answers equal to {reference}'s"
    )
    print(header)
    for n in args.objects:
        rows = measure(
            n,
            args.queries,
            args.seed,
            not args.no_brute,
            beams,
            args.pca,
            variants,
            args.within_between,
        )
        ref = next(r for r in rows if r.search == reference)
        for row in rows:
            speedup = ref.predict[0] / row.predict[0] if row.search != reference else float("nan")
            vectors = "-" if row.vectors is None else str(row.vectors)
            print(
                f"{row.objects:>8} {vectors:>8} {row.search:>18} {row.learn[0]:>10.3f} "
                f"{row.learn[1]:>10.3f} {row.predict[0]:>9.3f} {row.predict[1]:>9.3f} "
                f"{speedup:>7.1f} {row.accuracy:>5.2f} {row.same:>5.3f} {row.build_s:>8.1f}",
                flush=True,
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
