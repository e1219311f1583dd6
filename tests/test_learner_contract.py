"""One contract, every learner (as river does it): same checks for all of them."""

from __future__ import annotations

import math

import numpy as np
import pytest

from memory import LEARNERS, LabelError, MemoryInputError, load_learner, make_learner

CAPPED = {
    "incremental": 5,
    "incremental-random": 5,
    "incremental-mindist": 5,
    "incremental-lda": 5,
}


def build(name: str):
    if name in CAPPED:
        return make_learner(name, cap=CAPPED[name], seed=3)
    return make_learner(name)


@pytest.fixture(params=sorted(LEARNERS))
def name(request: pytest.FixtureRequest) -> str:
    return str(request.param)


def test_empty_memory_answers_unknown(name: str) -> None:
    learner = build(name)
    x = np.ones(16)
    assert learner.predict_one(x) is None
    assert learner.predict_proba_one(x) == {}
    rec = learner.recognize(x)
    assert rec.unknown and rec.label is None and rec.confidence == 0.0
    assert learner.labels() == [] and learner.stats().stored_vectors == 0


def test_learns_and_recognises(name: str, blob_stream) -> None:
    xs, ys = blob_stream
    learner = build(name)
    for x, y in zip(xs[:240], ys[:240], strict=True):
        learner.learn_one(x, y)
    predicted = learner.predict_many(xs[240:])
    accuracy = np.mean([p == y for p, y in zip(predicted, ys[240:], strict=True)])
    assert accuracy > 0.9
    assert predicted == [learner.predict_one(x) for x in xs[240:]]
    proba = learner.predict_proba_one(xs[241])
    assert math.isclose(sum(proba.values()), 1.0, rel_tol=1e-6)
    assert max(proba, key=proba.__getitem__) == learner.predict_one(xs[241])
    assert learner.labels() == sorted(set(ys))


def test_inputs_not_mutated(name: str, blob_stream) -> None:
    xs, ys = blob_stream
    original = xs.copy()
    learner = build(name)
    for x, y in zip(xs[:100], ys[:100], strict=True):
        learner.learn_one(x, y)
    learner.predict_many(xs[100:120])
    for x in xs[100:110]:
        learner.predict_proba_one(x)
        learner.recognize(x)
    np.testing.assert_array_equal(xs, original)


def test_save_load_round_trip_predicts_the_same(name: str, blob_stream, tmp_path) -> None:
    xs, ys = blob_stream
    learner = build(name)
    for x, y in zip(xs[:200], ys[:200], strict=True):
        learner.learn_one(x, y)
    learner.save(tmp_path / "memory.npz")
    again = load_learner(tmp_path / "memory.npz")
    assert type(again) is type(learner) and again.params() == learner.params()
    assert again.predict_many(xs[200:]) == learner.predict_many(xs[200:])
    assert again.stats() == learner.stats()
    # and both go on learning identically (random state and schedule counters saved too)
    for x, y in zip(xs[200:260], ys[200:260], strict=True):
        learner.learn_one(x, y)
        again.learn_one(x, y)
    assert again.predict_many(xs[260:]) == learner.predict_many(xs[260:])
    for label in learner.labels():
        for key, value in learner.label_state(label).items():
            np.testing.assert_array_equal(value, again.label_state(label)[key])


def test_seeded_runs_are_deterministic(name: str, blob_stream) -> None:
    xs, ys = blob_stream
    runs = []
    for _ in range(2):
        learner = build(name)
        for x, y in zip(xs[:240], ys[:240], strict=True):
            learner.learn_one(x, y)
        runs.append((learner.predict_many(xs[240:]), learner.stats()))
    assert runs[0] == runs[1]


def test_cap_holds(name: str, blob_stream) -> None:
    xs, ys = blob_stream
    learner = build(name)
    for x, y in zip(xs, ys, strict=True):
        learner.learn_one(x, y)
        if learner.cap is not None:
            assert learner.stats().max_vectors_per_class <= learner.cap
    if name in CAPPED:
        assert learner.stats().max_vectors_per_class == CAPPED[name]


@pytest.mark.parametrize(
    "bad",
    [
        np.array([np.nan] * 16),
        np.array([np.inf] * 16),
        np.ones(15),
        np.ones((4, 4)),
        np.ones(0),
        "not a vector",
    ],
)
def test_bad_vectors_rejected_memory_intact(name: str, blob_stream, bad) -> None:
    xs, ys = blob_stream
    learner = build(name)
    for x, y in zip(xs[:50], ys[:50], strict=True):
        learner.learn_one(x, y)
    before = learner.predict_many(xs[50:80])
    stats = learner.stats()
    with pytest.raises(MemoryInputError):
        learner.learn_one(bad, "object 1")
    with pytest.raises(MemoryInputError):
        learner.predict_one(bad)
    assert learner.stats() == stats
    assert learner.predict_many(xs[50:80]) == before


@pytest.mark.parametrize("label", ["", "   ", None, 3])
def test_bad_labels_rejected(name: str, label) -> None:
    learner = build(name)
    with pytest.raises(MemoryInputError):
        learner.learn_one(np.ones(4), label)
    assert learner.labels() == []


def test_forget_and_relabel(name: str, blob_stream) -> None:
    xs, ys = blob_stream
    learner = build(name)
    for x, y in zip(xs[:160], ys[:160], strict=True):
        learner.learn_one(x, y)
    with pytest.raises(LabelError):
        learner.forget("pear")
    with pytest.raises(LabelError):
        learner.relabel("pear", "apple")
    learner.forget("object 0")
    assert "object 0" not in learner.labels()
    assert all(p != "object 0" for p in learner.predict_many(xs[160:]))
    learner.relabel("object 1", "mug")
    assert "object 1" not in learner.labels() and "mug" in learner.labels()
    test_1 = [x for x, y in zip(xs[160:], ys[160:], strict=True) if y == "object 1"]
    assert all(p == "mug" for p in learner.predict_many(np.array(test_1)))
    # joining a known label: both objects' views now answer to one name, cap still holds
    learner.relabel("object 2", "mug")
    assert "object 2" not in learner.labels()
    if learner.cap is not None:
        assert learner.stats().max_vectors_per_class <= learner.cap
    # object 2 is still represented: its views' nearest stored vector (or, for learners
    # without neighbours, their prediction) is now a mug
    test_2 = [x for x, y in zip(xs[160:], ys[160:], strict=True) if y == "object 2"]
    answers = []
    for x in test_2:
        rec = learner.recognize(x)
        answers.append(rec.neighbours[0][0] if rec.neighbours else rec.label)
    assert np.mean([a == "mug" for a in answers]) > 0.8
