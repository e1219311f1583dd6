"""The k-NN table: pruned search must return exactly what brute force returns."""

from __future__ import annotations

import numpy as np
import pytest

import memory.distances as distances
from memory.distances import VectorTable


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
