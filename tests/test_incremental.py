"""The paper's learner, step by step on tiny examples where every number can be checked."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from teachbot.memory import IncrementalClusterMemory, OfflineKNN, load_learner, make_learner
from teachbot.memory.distances import open_set_prior


def v(value: float) -> np.ndarray:
    return np.array([float(value)])


def clusters(memory: IncrementalClusterMemory, label: str) -> list[tuple[float, int, int, int]]:
    state = memory.label_state(label)
    return [
        (float(c[0]), int(n), int(p), int(q))
        for c, n, p, q in zip(
            state["centroids"], state["n_views"], state["positive"], state["negative"], strict=True
        )
    ]


def test_paper_schedule_merge_vote_then_replace() -> None:
    memory = IncrementalClusterMemory(cap=3, n=2, k=1, distance="euclidean")
    for value in (0, 10, 20):
        memory.learn_one(v(value), "cup")
    assert clusters(memory, "cup") == [(0, 1, 0, 0), (10, 1, 0, 0), (20, 1, 0, 0)]
    # update 1 at the cap: furthest pair (0, 20) voted down, closest (10, 11) merged
    memory.learn_one(v(11), "cup")
    assert clusters(memory, "cup") == [(0, 1, 0, 1), (10.5, 2, 1, 0), (20, 1, 0, 1)]
    # update 2: furthest (0, 20) again; closest (0, 1) merged, keeping the smaller
    # negative count (the newcomer's 0)
    memory.learn_one(v(1), "cup")
    assert clusters(memory, "cup") == [(0.5, 2, 1, 0), (10.5, 2, 1, 0), (20, 1, 0, 2)]
    # update 3 = n + 1: the worst cluster (most negative votes) is replaced by the newcomer,
    # which becomes the youngest
    memory.learn_one(v(30), "cup")
    assert clusters(memory, "cup") == [(0.5, 2, 1, 0), (10.5, 2, 1, 0), (30, 1, 0, 0)]
    # and the cycle starts again: update 4 merges
    memory.learn_one(v(29), "cup")
    assert [c[0] for c in clusters(memory, "cup")] == [0.5, 10.5, 29.5]
    assert memory.stats().stored_vectors == 3


def test_worst_ties_go_to_fewer_positive_then_older() -> None:
    memory = IncrementalClusterMemory(cap=3, n=1, k=1)
    for value in (0, 10, 20):
        memory.learn_one(v(value), "cup")
    memory.learn_one(v(9), "cup")  # (0, 20) voted down, (9, 10) merged: [0 n1, 9.5 p1, 20 n1]
    memory.learn_one(v(50), "cup")  # replace: 0 and 20 tie (n1, p0): the older, 0, goes
    assert [c[0] for c in clusters(memory, "cup")] == [9.5, 20, 50]


def test_count_weighted_merge() -> None:
    memory = IncrementalClusterMemory(cap=2, n=5, k=1)
    memory.learn_one(v(0), "a")
    memory.learn_one(v(100), "a")
    memory.learn_one(v(2), "a")  # merge 0 and 2 -> 1 (2 views)
    memory.learn_one(v(4), "a")  # merge 1 (2 views) and 4 (1 view) -> 2 (3 views)
    assert clusters(memory, "a")[0][:2] == (2.0, 3)


def test_schedules_are_per_label() -> None:
    memory = IncrementalClusterMemory(cap=2, n=1, k=1)
    for value in (0, 10):
        memory.learn_one(v(value), "a")
        memory.learn_one(v(value + 100), "b")
    memory.learn_one(v(1), "a")  # a: update 1 -> (0, 10) voted down, (0, 1) merged
    memory.learn_one(v(50), "a")  # a: update 2 -> replace 10 (same votes, fewer positive)
    memory.learn_one(v(101), "b")  # b: update 1 -> merge, not replace
    assert [c[0] for c in clusters(memory, "a")] == [0.5, 50]
    assert [c[1] for c in clusters(memory, "b")] == [2, 1]


def test_mindist_always_merges_the_closest_pair() -> None:
    memory = make_learner("incremental-mindist", cap=2, k=1)
    for value in (0, 10, 9, 30):
        memory.learn_one(v(value), "a")
    assert isinstance(memory, IncrementalClusterMemory)
    # (10, 9) merged to 9.5; then 30 joins: closest pair (0, 9.5) is merged
    assert [round(c[0], 4) for c in clusters(memory, "a")] == [round((0 + 9.5 * 2) / 3, 4), 30]


def test_random_replaces_by_seed() -> None:
    def run(seed: int) -> list[float]:
        memory = make_learner("incremental-random", cap=3, seed=seed, k=1)
        for value in range(20):
            memory.learn_one(v(value), "a")
        assert isinstance(memory, IncrementalClusterMemory)
        return [c[0] for c in clusters(memory, "a")]

    assert run(1) == run(1)
    assert any(run(1) != run(s) for s in range(2, 6))
    assert run(1)[-1] == 19  # the newest view is always kept


def test_uncapped_equals_offline_knn(blob_stream) -> None:
    xs, ys = blob_stream
    uncapped = IncrementalClusterMemory(cap=None, distance="cosine")
    knn = OfflineKNN(distance="cosine")
    for x, y in zip(xs[:200], ys[:200], strict=True):
        uncapped.learn_one(x, y)
        knn.learn_one(x, y)
    assert uncapped.predict_many(xs[200:]) == knn.predict_many(xs[200:])
    assert uncapped.stats().stored_vectors == 200


def test_majority_vote_and_tie_to_nearest() -> None:
    memory = IncrementalClusterMemory(cap=None, k=3, vote="majority", unknown_prior=None)
    for value, label in ((0, "a"), (1, "a"), (2.5, "b"), (10, "c")):
        memory.learn_one(v(value), label)
    rec = memory.recognize(v(2.2))  # neighbours b(0.3), a(1.2), a(2.2): a wins 2 to 1
    assert rec.label == "a" and rec.confidence == pytest.approx(2 / 3)
    assert [n[0] for n in rec.neighbours] == ["b", "a", "a"]
    two = IncrementalClusterMemory(cap=None, k=2, vote="majority")
    for value, label in ((0, "a"), (3, "b")):
        two.learn_one(v(value), label)
    assert two.predict_one(v(1)) == "a"  # one vote each: the nearest decides
    assert two.predict_one(v(2)) == "b"


def test_open_set_threshold_is_calibrated(blob_stream) -> None:
    xs, ys = blob_stream
    memory = IncrementalClusterMemory(cap=10)
    assert memory.threshold() == pytest.approx(open_set_prior("euclidean"))  # the prior
    for x, y in zip(xs[:160], ys[:160], strict=True):
        memory.learn_one(x, y)
    threshold = memory.threshold()
    assert threshold is not None and threshold > 0
    known = [memory.recognize(x).unknown for x in xs[160:]]
    assert np.mean(known) < 0.1  # new views of known objects are known
    far = np.abs(np.random.default_rng(1).normal(scale=3.0, size=(20, 16))) + 20.0
    assert all(memory.recognize(x).unknown for x in far)  # a new object is not


def test_fixed_threshold_wins_over_calibration() -> None:
    memory = IncrementalClusterMemory(unknown_threshold=0.5, k=1)
    memory.learn_one(v(0), "a")
    assert not memory.recognize(v(0.4)).unknown
    assert memory.recognize(v(0.6)).unknown


@pytest.mark.parametrize("distance", ["euclidean", "cosine", "hellinger", "chi2"])
def test_every_distance_recognises(distance: str, blob_stream) -> None:
    xs, ys = blob_stream
    memory = IncrementalClusterMemory(cap=5, distance=distance)
    for x, y in zip(xs[:240], ys[:240], strict=True):
        memory.learn_one(x, y)
    predicted = memory.predict_many(xs[240:])
    assert np.mean([p == y for p, y in zip(predicted, ys[240:], strict=True)]) > 0.9
    assert predicted == [memory.predict_one(x) for x in xs[240:]]


@pytest.mark.parametrize(
    "kwargs",
    [
        {"cap": 0},
        {"n": 0},
        {"k": 0},
        {"criterion": "best"},
        {"distance": "manhattan"},
        {"unknown_quantile": 0.0},
    ],
)
def test_bad_hyper_parameters(kwargs) -> None:
    with pytest.raises(ValueError):
        IncrementalClusterMemory(**kwargs)


def test_make_learner_rejects_unknown_names_and_params() -> None:
    with pytest.raises(ValueError, match="unknown learner"):
        make_learner("deep-magic")
    with pytest.raises(ValueError, match="bad parameters"):
        make_learner("ncm", cap=3)


# -- few examples: the issue-15 cases ---------------------------------------------------------


TABLE_LEARNERS = ["incremental", "incremental-random", "incremental-mindist", "offline-knn"]


@pytest.mark.parametrize("name", [*TABLE_LEARNERS, "incremental-lda", "ncm"])
def test_identical_view_is_not_out_voted_by_view_count(name: str) -> None:
    """Three views of a stapler, one of a duck: the duck's own view is a duck (with k = 3,
    majority voting gave the stapler two of the three votes)."""
    rng = np.random.default_rng(11)
    stapler = np.abs(rng.normal(size=(3, 32))) + np.linspace(0, 1, 32)
    duck = stapler.mean(axis=0) + np.abs(rng.normal(scale=0.3, size=32))
    memory = make_learner(name, distance="hellinger")
    for view in stapler:
        memory.learn_one(view, "stapler")
    memory.learn_one(duck, "duck")
    rec = memory.recognize(duck)
    assert rec.label == "duck" and not rec.unknown
    assert rec.distance == pytest.approx(0.0, abs=1e-3)  # the distance to the duck's view
    assert rec.confidence > 0.5
    if name in TABLE_LEARNERS:  # the paper's majority rule still gets it wrong, as measured
        majority = make_learner(name, distance="hellinger", vote="majority")
        for view in stapler:
            majority.learn_one(view, "stapler")
        majority.learn_one(duck, "duck")
        assert majority.recognize(duck).label == "stapler"


@pytest.mark.parametrize("name", [*TABLE_LEARNERS, "incremental-lda", "ncm"])
def test_one_object_known_far_view_is_unknown(name: str) -> None:
    """Open set from the first object: the distance prior rejects a far view at once."""
    rng = np.random.default_rng(12)
    base = np.zeros(64)
    base[:8] = 1.0
    memory = make_learner(name, distance="hellinger")
    for _ in range(3):
        memory.learn_one(base + 0.05 * np.abs(rng.normal(size=64)), "stapler")
    near = memory.recognize(base + 0.05 * np.abs(rng.normal(size=64)))
    assert near.label == "stapler" and not near.unknown and near.threshold is not None
    far_view = np.zeros(64)
    far_view[40:48] = 1.0
    far = memory.recognize(far_view)
    assert far.unknown and far.distance > far.threshold
    assert far.confidence < 0.05  # a far view is not "probably a stapler"


def test_without_a_prior_nothing_is_rejected_before_five_records() -> None:
    memory = IncrementalClusterMemory(distance="hellinger", unknown_prior=None)
    memory.learn_one(np.ones(8), "stapler")
    assert memory.threshold() is None and not memory.recognize(np.eye(8)[0]).unknown


def test_per_object_thresholds_follow_each_objects_spread() -> None:
    """A ball that looks the same from every side gets a tight threshold, a cup whose views
    vary a loose one; both blend with the shared threshold while records are few."""
    rng = np.random.default_rng(5)
    memory = IncrementalClusterMemory(cap=None, k=1, unknown_prior=None)
    for _ in range(40):
        memory.learn_one(np.array([0.0, 0.0]) + rng.normal(scale=0.01, size=2), "ball")
        memory.learn_one(np.array([10.0, 0.0]) + rng.normal(scale=1.0, size=2), "cup")
    ball, cup = memory.label_threshold("ball"), memory.label_threshold("cup")
    assert ball is not None and cup is not None and ball < cup
    assert memory.recognize(np.array([0.5, 0.0])).unknown  # far, for a ball
    assert not memory.recognize(np.array([10.5, 0.0])).unknown  # near enough, for a cup


@pytest.mark.shared_data
def test_the_robot_does_not_name_a_far_view_with_one_object_known(tmp_path) -> None:
    """Through the agent, on real COIL-100 views (not the prior's iCub): a pear-like fruit
    taught from three views; a frog is "I don't know", another view of the fruit is named."""
    from dataclasses import replace

    from teachbot.agent.config import TeachbotConfig
    from teachbot.agent.core import Agent
    from teachbot.perception.events import Interaction, InteractionKind, ObjectView, Utterance
    from tests.conftest import shared_dataset

    coil = shared_dataset("coil100")
    base = TeachbotConfig()
    config = replace(base, descriptor=replace(base.descriptor, cache=False))

    def show(t: float, *paths: str) -> Interaction:
        views = tuple(ObjectView(str(coil / p)) for p in paths)
        return Interaction(InteractionKind.SHOW, t, views)

    with Agent(config, memory_path=tmp_path / "memory.sqlite") as agent:
        agent.see(show(0.0, "obj002/000.png", "obj002/020.png", "obj002/040.png"))
        taught = agent.hear(Utterance("this is a stapler", 0.1, 1.0))
        assert [c.label for c in taught.changes] == ["stapler"]
        agent.see(show(2.0, "obj028/000.png"))
        far = agent.hear(Utterance("what is this?", 2.1, 3.0))
        assert far.answer is None and "stapler" not in far.text.lower()
    with Agent(config, memory_path=tmp_path / "memory.sqlite") as agent:
        agent.see(show(4.0, "obj002/010.png"))
        near = agent.hear(Utterance("what is this?", 4.1, 5.0))
        assert near.answer == "stapler"


@pytest.mark.shared_data
def test_cli_recognises_the_single_view_object_on_its_own_image(tmp_path, capsys) -> None:
    """The issue's measurement through `teachbot memory`: stapler from 3 views, duck from 1;
    the duck's very image gives duck at distance 0 (main gave stapler, 0.67, 0.65)."""
    import json

    from teachbot.agent.cli import main
    from tests.conftest import shared_dataset

    coil = shared_dataset("coil100")
    memory = str(tmp_path / "memory.sqlite")
    stapler = [str(coil / f"obj002/{a:03d}.png") for a in (0, 20, 40)]
    duck = str(coil / "obj006/000.png")  # obj006 is obj002's nearest neighbour in colour
    assert main(["memory", "--memory", memory, "learn", "--label", "stapler", *stapler]) == 0
    assert main(["memory", "--memory", memory, "learn", "--label", "duck", duck]) == 0
    capsys.readouterr()
    assert main(["memory", "--memory", memory, "recognize", duck]) == 0
    answer = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert answer["label"] == "duck" and answer["distance"] == pytest.approx(0.0, abs=1e-3)
    assert answer["confidence"] > 0.5 and not answer["unknown"]


def test_incremental_lda_cluster_weights_are_checked_and_kept() -> None:
    with pytest.raises(ValueError, match="cluster_weights"):
        make_learner("incremental-lda", cluster_weights="loudest")
    memory = make_learner("incremental-lda", distance="hellinger", cluster_weights="uniform")
    assert memory.params()["cluster_weights"] == "uniform"


def test_incremental_lda_takes_the_reorganisation_criterion() -> None:
    """incremental-lda keeps its clusters by any of the paper's criteria (mindist: merge)."""
    rng = np.random.default_rng(3)
    memory = make_learner("incremental-lda", cap=4, criterion="mindist", distance="hellinger")
    for view in np.abs(rng.normal(size=(9, 16))):
        memory.learn_one(view, "cup")
    assert memory.params()["criterion"] == "mindist"
    assert memory.stats().max_vectors_per_class == 4  # 3 clusters + the mean
    with pytest.raises(ValueError, match="criterion"):
        make_learner("incremental-lda", criterion="best")


@pytest.mark.parametrize("name", ["incremental-lda", "slda"])
def test_lda_covariance_matches_the_per_view_update(name: str, tmp_path: Path) -> None:
    """The batched rank-one updates give what the per-view update gave, across a save and
    load in the middle of a block and across more views than one block holds; for ours
    that is the textbook pooled within-class covariance."""
    from teachbot.memory.learners.lda import PooledCovariance

    rng = np.random.default_rng(5)
    views = rng.normal(size=(600, 6))
    labels = [f"obj{i % 7}" for i in range(600)]
    memory = make_learner(name, distance="euclidean")
    for view, label in zip(views[:300], labels[:300], strict=True):
        memory.learn_one(view, label)
    memory.save(tmp_path / "m.npz")
    memory = load_learner(tmp_path / "m.npz")
    for view, label in zip(views[300:], labels[300:], strict=True):
        memory.learn_one(view, label)
    assert isinstance(memory._cov, PooledCovariance)
    cov = memory._cov.matrix()

    # the update as it was written before the batching, one view at a time
    expected = np.zeros((6, 6))
    means: dict[str, tuple[np.ndarray, int]] = {}
    for seen, (x, label) in enumerate(zip(views, labels, strict=True)):
        start = x if name == "incremental-lda" else np.zeros_like(x)
        mean, count = means.get(label, (start, 0))
        delta = x - mean
        weight = count / (count + 1) if name == "incremental-lda" else seen / (seen + 1)
        expected = (seen * expected + weight * np.outer(delta, delta)) / (seen + 1)
        means[label] = (mean + delta / (count + 1), count + 1)
    np.testing.assert_allclose(cov, expected, rtol=1e-9, atol=1e-12)
    if name == "incremental-lda":
        deviations = views - np.stack([views[np.array(labels) == lab].mean(0) for lab in labels])
        np.testing.assert_allclose(cov, deviations.T @ deviations / len(views), rtol=1e-9)
