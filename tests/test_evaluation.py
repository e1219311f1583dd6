"""The paper's protocol: leave-one-group-out, streamed training groups, accuracy by fraction."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from memory import make_learner
from memory.evaluation.dataset import DatasetError, load_manifest
from memory.evaluation.protocol import run_protocol
from tests.conftest import shared_dataset


def grouped_blobs(n_groups: int = 4, per_group: int = 24) -> tuple[np.ndarray, list, list]:
    rng = np.random.default_rng(3)
    centres = np.abs(rng.normal(scale=3.0, size=(6, 8)))
    xs, ys, gs = [], [], []
    for g in range(n_groups):
        for i in range(per_group):
            c = i % 6
            xs.append(np.abs(centres[c] + rng.normal(scale=0.4, size=8)))
            ys.append(f"o{c}")
            gs.append(f"user{g}")
    return np.array(xs), ys, gs


METHODS = {
    "incremental": functools.partial(make_learner, "incremental", cap=3),
    "offline-svm": functools.partial(make_learner, "offline-svm"),
    "ncm": functools.partial(make_learner, "ncm"),
}


def test_folds_fractions_and_sizes() -> None:
    xs, ys, gs = grouped_blobs()
    results = run_protocol(xs, ys, gs, METHODS, seed=0)
    inc = results["incremental"]
    assert len(inc.per_fold) == 4 and [f.group for f in inc.per_fold] == [
        "user0",
        "user1",
        "user2",
        "user3",
    ]
    assert list(inc.accuracy) == [f"{0.1 * i:.1f}" for i in range(1, 11)]
    assert all(f.n_train == 72 and f.n_test == 24 for f in inc.per_fold)
    assert inc.accuracy["1.0"] > 0.9
    assert inc.max_vectors_per_class == 3 and inc.stored_vectors == 18
    # the SVM refits in a batch: measured at the paper's two points only
    assert list(results["offline-svm"].accuracy) == ["0.5", "1.0"]


def test_unseen_classes_count_as_errors() -> None:
    xs, ys, gs = grouped_blobs()
    # group-sorted stream: after 10% of it only the first few views are known
    results = run_protocol(xs, ys, gs, {"ncm": METHODS["ncm"]}, fractions=(0.02, 1.0))
    assert results["ncm"].accuracy["0.02"] < 0.5 < results["ncm"].accuracy["1.0"]


def test_seeded_and_parallel_runs_agree() -> None:
    xs, ys, gs = grouped_blobs()
    one = run_protocol(xs, ys, gs, METHODS, fractions=(0.3, 1.0), seed=4)
    again = run_protocol(xs, ys, gs, METHODS, fractions=(0.3, 1.0), seed=4, jobs=2)
    for name in METHODS:
        assert one[name].accuracy == again[name].accuracy
        assert [f.accuracy for f in one[name].per_fold] == [
            f.accuracy for f in again[name].per_fold
        ]


def test_bad_protocol_input() -> None:
    xs, ys, gs = grouped_blobs()
    with pytest.raises(ValueError, match="two groups"):
        run_protocol(xs, ys, ["g"] * len(ys), METHODS)
    with pytest.raises(ValueError, match="fractions"):
        run_protocol(xs, ys, gs, METHODS, fractions=(0.0,))
    with pytest.raises(ValueError, match="one row per view"):
        run_protocol(xs[:-1], ys, gs, METHODS)


def test_manifest_errors(tmp_path) -> None:
    with pytest.raises(DatasetError, match=r"no manifest\.csv"):
        load_manifest(tmp_path)
    (tmp_path / "manifest.csv").write_text("path,label\na.png,x\n")
    with pytest.raises(DatasetError, match="missing column"):
        load_manifest(tmp_path)
    (tmp_path / "manifest.csv").write_text("path,label,group\na.png,x,g\nb.png,y,h\n")
    with pytest.raises(DatasetError, match=r"manifest.csv:2: 2 listed file\(s\) missing"):
        load_manifest(tmp_path)
    (tmp_path / "manifest.csv").write_text(
        "path,label,group,box_x,box_y,box_w,box_h\na.png,x,g,1,2,0,4\n"
    )
    with pytest.raises(DatasetError, match="positive"):
        load_manifest(tmp_path, check_files=False)
    (tmp_path / "manifest.csv").write_bytes(b"path,label,group\n\xff\xfe,x,g\n")
    with pytest.raises(DatasetError, match="UTF-8"):
        load_manifest(tmp_path)


@pytest.mark.shared_data
def test_coil100_hcrgb_shape_of_the_paper(tmp_path, monkeypatch) -> None:
    """Real data: COIL-100, leave-one-viewpoint-sector-out, colour histograms."""
    from agent.cli.evaluation import evaluate_dataset
    from agent.views import ViewDescriber
    from memory.evaluation.report import EvalSettings

    dataset = load_manifest(shared_dataset("coil100"))
    settings = EvalSettings(
        descriptor="hcrgb", methods=("incremental", "offline-knn", "ncm"), fractions=(0.5, 1.0)
    )
    report = evaluate_dataset(dataset, settings, ViewDescriber("hcrgb", tmp_path / "cache.sqlite"))
    methods = report["methods"]
    assert report["folds"] == 9 and report["n_labels"] == 99
    assert methods["incremental"]["max_vectors_per_class"] == 20
    assert methods["offline-knn"]["max_vectors_per_class"] > 20
    # the numbers docs/memory.md reports (seed 0), to the third decimal; since issue 15 the
    # k-NN learners answer with the nearest vector's label (vote="nearest"), which is why
    # these rose from the paper's majority vote's 0.966 and 0.977
    assert methods["incremental"]["accuracy"]["1.0"] == pytest.approx(0.979, abs=0.0015)
    assert methods["offline-knn"]["accuracy"]["1.0"] == pytest.approx(0.985, abs=0.0015)
    assert methods["incremental"]["accuracy"]["0.5"] < methods["incremental"]["accuracy"]["1.0"]
