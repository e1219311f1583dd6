"""The paper's protocol: leave-one-group-out, streamed training groups, accuracy by fraction."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from teachbot.common import TeachbotError
from teachbot.memory import make_learner
from teachbot.memory.evaluation.dataset import DatasetError, load_manifest
from teachbot.memory.evaluation.protocol import run_protocol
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
    # a TeachbotError, so `teachbot eval` says it in one line (exit 2), not a traceback
    with pytest.raises(TeachbotError, match="two groups"):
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
    from teachbot.agent.cli.evaluation import evaluate_dataset
    from teachbot.agent.views import ViewDescriber
    from teachbot.memory.evaluation.report import EvalSettings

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


def test_methods_can_take_their_own_rows_of_the_same_views() -> None:
    """The hook offline-finetuned uses: one method reads other vectors of the same views."""
    xs, ys, gs = grouped_blobs()
    noise = np.abs(np.random.default_rng(0).normal(size=xs.shape))  # carries no label
    methods = {"ncm": METHODS["ncm"], "ncm-noise": METHODS["ncm"]}
    results = run_protocol(
        xs, ys, gs, methods, fractions=(1.0,), method_features={"ncm-noise": noise}
    )
    assert results["ncm"].accuracy["1.0"] > 0.9 > 0.5 > results["ncm-noise"].accuracy["1.0"]


def test_finetuned_is_refused_with_another_descriptor() -> None:
    from teachbot.memory.evaluation.report import (
        EvalError,
        EvalSettings,
        method_factories,
        method_inputs,
    )

    with pytest.raises(EvalError, match="descriptor cnn"):
        method_factories(EvalSettings(descriptor="hcrgb", methods=("offline-finetuned",)))
    settings = EvalSettings(descriptor="cnn", methods=("ncm", "offline-finetuned"))
    assert method_inputs(settings) == {"offline-finetuned": "cnn-trunk"}
    skipping = EvalSettings(descriptor="hcrgb", methods=("ncm", "offline-finetuned"))
    assert list(method_factories(EvalSettings(**{**skipping.__dict__, "skip_incompatible": True})))


@pytest.mark.cnn
def test_finetuned_head_learns_feature_maps() -> None:
    """The fine-tuned baseline trains EfficientNet-Lite0's head on the frozen part's maps of
    real views (the scenario objects: two views taught, the third asked)."""
    pytest.importorskip("torch", reason="the fine-tuned baseline needs torch")
    pytest.importorskip("efficientnet_lite_pytorch", reason="needs the EfficientNet-Lite0 code")
    from pathlib import Path

    from teachbot.agent.views import ViewDescriber

    folder = Path(__file__).resolve().parents[1] / "scenarios" / "views"
    names = sorted({p.stem.rsplit("_", 1)[0] for p in folder.glob("*_1.png")})
    with ViewDescriber("cnn-trunk") as describer:
        maps = {
            n: describer.describe_files([str(folder / f"{n}_{i}.png") for i in (1, 2, 3)])
            for n in names
        }
    learner = make_learner("offline-finetuned", epochs=20, max_seconds=60.0)
    for name in names:
        for row in maps[name][:2]:
            learner.learn_one(row, name)
    predicted = learner.predict_many(np.stack([maps[n][2] for n in names]))
    assert np.mean([p == n for p, n in zip(predicted, names, strict=True)]) >= 0.75
    assert learner.fit_seconds is not None and learner.fit_seconds <= 60.0 + 30.0
    with pytest.raises(ValueError, match="feature maps"):
        bad = make_learner("offline-finetuned")
        bad.learn_one(np.ones(100), "a")
        bad.learn_one(np.ones(100), "b")
        bad.predict_many(np.ones((1, 100)))
