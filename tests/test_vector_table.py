"""The k-NN table: pruned search must return exactly what brute force returns."""

from __future__ import annotations

import numpy as np
import pytest

import teachbot.memory.distances as distances
from teachbot.memory.distances import VectorTable
from teachbot.memory.index import ApproximateIndex


@pytest.mark.parametrize("distance", ["euclidean", "cosine", "hellinger"])
def test_pruned_search_is_exact(monkeypatch: pytest.MonkeyPatch, distance: str) -> None:
    monkeypatch.setattr(distances, "PRUNE_MIN_ROWS", 300)
    rng = np.random.default_rng(5)
    spectrum = np.arange(1, 257) ** -0.7  # structured data, as real descriptors are
    centres = rng.normal(size=(60, 256)) * spectrum
    pruned, brute = VectorTable(distance), VectorTable(distance, prune=False)
    rows = []
    for i in range(1200):
        x = np.abs(centres[i % 60] + 0.3 * rng.normal(size=256) * spectrum)
        rows.append(pruned.add(x, i % 60))
        brute.add(x, i % 60)
    for row in rows[::7]:  # removals and replacements after the basis was fitted
        pruned.remove(row)
        brute.remove(row)
    for row in rows[1::11]:
        x = np.abs(centres[3] + 0.3 * rng.normal(size=256) * spectrum)
        pruned.set(row, x)
        brute.set(row, x)
    assert pruned._basis is None  # fitted lazily, on the first search
    for _ in range(200):
        q = np.abs(centres[rng.integers(60)] + 0.3 * rng.normal(size=256) * spectrum)
        got, want = pruned.search(q, 3), brute.search(q, 3)
        np.testing.assert_array_equal(got[0], want[0])
        np.testing.assert_array_equal(got[1], want[1])
        np.testing.assert_allclose(got[2], want[2], rtol=1e-5, atol=1e-6)  # float32 sums
    assert pruned._basis is not None


def test_ties_go_to_the_lower_row() -> None:
    table = VectorTable("euclidean")
    for owner in range(5):
        table.add(np.array([1.0, 0.0]), owner)
    rows, owners, _ = table.search(np.array([0.0, 0.0]), 3)
    assert rows.tolist() == [0, 1, 2] and owners.tolist() == [0, 1, 2]
    owners_many, _ = table.search_many(np.array([[0.0, 0.0]]), 3)
    assert owners_many.tolist() == [[0, 1, 2]]


def test_removed_rows_are_never_found_and_recycled() -> None:
    table = VectorTable("cosine")
    a = table.add(np.array([1.0, 0.0]), 1)
    table.add(np.array([0.0, 1.0]), 2)
    table.remove(a)
    _, owners, _ = table.search(np.array([1.0, 0.0]), 5)
    assert owners.tolist() == [2]
    assert table.add(np.array([1.0, 1.0]), 3) == a


@pytest.mark.parametrize(
    "index",
    [
        ApproximateIndex("ivf", pca_dim=64, beam=16, cell_size=20),  # 100 cells, 16 scanned
        ApproximateIndex("hnsw", pca_dim=64, beam=64, candidates=48),
    ],
    ids=["ivf", "hnsw"],
)
def test_approximate_search_agrees_with_exact_and_follows_updates(index: ApproximateIndex) -> None:
    """Above the threshold the faiss index proposes candidates, ranked exactly: the nearest
    row agrees with exact search on (nearly) every query, and removed or replaced rows are
    never returned with their old vectors."""
    pytest.importorskip("faiss", reason="faiss-cpu is not installed")
    rng = np.random.default_rng(8)
    spectrum = np.arange(1, 161) ** -0.7
    centres = rng.normal(size=(100, 160)) * spectrum
    approx = VectorTable("cosine", approximate_above=500, index_in_background=False, index=index)
    exact = VectorTable("cosine", approximate_above=None)
    rows = []
    for i in range(2000):
        x = centres[i % 100] + 0.3 * rng.normal(size=160) * spectrum
        rows.append(approx.add(x, i % 100))
        exact.add(x, i % 100)
    queries = [centres[rng.integers(100)] + 0.3 * rng.normal(size=160) * spectrum for _ in range(5)]
    for q in queries:
        approx.search(q, 3)  # builds the index
    assert approx._index is not None and approx._index.built
    if index.kind == "ivf":  # a part of the cells is scanned, not every row
        assert approx._index._inner.nlist == 100 and approx._index._inner.nprobe == 16
    for row in rows[::5]:  # after the build: removals and replacements
        approx.remove(row)
        exact.remove(row)
    moved = centres[7] + 0.01 * rng.normal(size=160)
    for row in rows[1:100:5]:
        approx.set(row, moved)
        exact.set(row, moved)
    same = 0
    for _ in range(200):
        q = centres[rng.integers(100)] + 0.3 * rng.normal(size=160) * spectrum
        got, want = approx.search(q, 3), exact.search(q, 3)
        assert not set(got[0].tolist()) & set(rows[::5])  # removed rows never come back
        same += got[1][0] == want[1][0]
        np.testing.assert_allclose(got[2], exact.distances_to(q, got[0]), rtol=1e-5, atol=1e-6)
    assert same >= 198
    rows_near, owners_near, _ = approx.search(moved, 5)
    assert set(rows_near.tolist()) <= set(rows[1:100:5]) and set(owners_near.tolist()) <= {
        r % 100 for r in rows[1:100:5]
    }


def test_the_index_is_built_in_the_background_and_follows_changes_made_meanwhile() -> None:
    """The first search past the threshold answers exactly at once and starts the build on a
    thread; rows removed or replaced while it runs are applied to it before it is used; a
    deep copy (a checkpoint of the memory) takes no index or thread along."""
    import copy

    pytest.importorskip("faiss", reason="faiss-cpu is not installed")
    rng = np.random.default_rng(9)
    centres = rng.normal(size=(50, 64))
    table = VectorTable("cosine", approximate_above=500)
    exact = VectorTable("cosine", approximate_above=None)
    rows = []
    for i in range(1500):
        x = centres[i % 50] + 0.2 * rng.normal(size=64)
        rows.append(table.add(x, i % 50))
        exact.add(x, i % 50)
    q = centres[3] + 0.2 * rng.normal(size=64)
    got = table.search(q, 3)
    want = exact.search(q, 3)
    np.testing.assert_array_equal(got[0], want[0])  # exact while the index is built
    assert table._build is not None
    clone = copy.deepcopy(table)
    assert clone._index is None and clone._build is None and clone.count == table.count
    for row in rows[::7]:  # during the build
        table.remove(row)
        exact.remove(row)
    moved = centres[11] + 0.01 * rng.normal(size=64)
    for row in rows[2:200:7]:
        table.set(row, moved)
        exact.set(row, moved)
    table.wait_for_index()
    assert table._index is not None and table._index.built and table._build is None
    near, _, _ = table.search(moved, 5)
    assert set(near.tolist()) <= set(rows[2:200:7])
    for _ in range(50):
        q = centres[rng.integers(50)] + 0.2 * rng.normal(size=64)
        got, want = table.search(q, 3), exact.search(q, 3)
        assert not set(got[0].tolist()) & set(rows[::7])
        assert got[1][0] == want[1][0]


def test_the_cells_are_rebuilt_when_the_rows_have_doubled() -> None:
    """An ivf index sized its cells for the rows it was built on; past twice as many, the
    table builds it anew (else each cell would hold ever more rows and a search would slow)."""
    pytest.importorskip("faiss", reason="faiss-cpu is not installed")
    rng = np.random.default_rng(10)
    table = VectorTable(
        "cosine",
        approximate_above=400,
        index_in_background=False,
        index=ApproximateIndex("ivf", pca_dim=16, cell_size=20),
    )
    for i in range(400):
        table.add(rng.normal(size=32), i % 40)
    table.search(rng.normal(size=32), 3)
    assert table._index is not None and table._index._inner.nlist == 20
    for i in range(401):
        table.add(rng.normal(size=32), i % 40)
    assert table._index.needs_rebuild()
    table.search(rng.normal(size=32), 3)
    assert table._index._inner.nlist == 40 and not table._index.needs_rebuild()


def test_index_settings_are_checked() -> None:
    with pytest.raises(ValueError, match="unknown index kind"):
        ApproximateIndex("lsh")
    with pytest.raises(ValueError, match="positive"):
        ApproximateIndex(beam=0)
