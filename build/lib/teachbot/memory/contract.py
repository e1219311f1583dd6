"""The learner contract, shipped with the library (as river's ``check_estimator``): every
object learner, ours or a user's, must pass ``check_learner``.

    from teachbot.memory.contract import check_learner
    check_learner(lambda: make_learner("incremental", cap=5))

Each check builds fresh learners from the factory and raises ``ContractError`` naming what
broke. The views are 8 objects as gaussian blobs (non-negative, so histogram distances
apply), interleaved, 40 views each.
"""

from __future__ import annotations

import functools
import math
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np

from teachbot.common import TeachbotError
from teachbot.memory.base import LabelError, MemoryInputError, ObjectLearner

__all__ = ["CHECKS", "ContractError", "blob_stream", "check_learner"]

Factory = Callable[[], ObjectLearner]


class ContractError(TeachbotError, AssertionError):
    """A learner broke the contract; the message says which check and how."""


def _expect(condition: bool, message: str) -> None:
    if not condition:
        raise ContractError(message)


def blob_stream(dim: int = 16, seed: int = 7) -> tuple[np.ndarray, list[str]]:
    """Views of 8 objects as gaussian blobs, interleaved, 40 views per object."""
    rng = np.random.default_rng(seed)
    centres = rng.normal(scale=3.0, size=(8, dim))
    xs, ys = [], []
    for i in range(320):
        c = i % 8
        xs.append(np.abs(centres[c] + rng.normal(scale=0.5, size=dim)))
        ys.append(f"object {c}")
    return np.array(xs), ys


def _trained(factory: Factory, xs: np.ndarray, ys: list[str], n: int) -> ObjectLearner:
    learner = factory()
    for x, y in zip(xs[:n], ys[:n], strict=True):
        learner.learn_one(x, y)
    return learner


def check_empty_memory_answers_unknown(factory: Factory) -> None:
    learner = factory()
    x = np.ones(16)
    _expect(learner.predict_one(x) is None, "an empty memory must predict None")
    _expect(learner.predict_proba_one(x) == {}, "an empty memory has no probabilities")
    rec = learner.recognize(x)
    _expect(rec.unknown and rec.label is None and rec.confidence == 0.0, "empty: unknown")
    _expect(learner.labels() == [] and learner.stats().stored_vectors == 0, "empty: no labels")


def check_learns_and_recognises(factory: Factory) -> None:
    xs, ys = blob_stream()
    learner = _trained(factory, xs, ys, 240)
    predicted = learner.predict_many(xs[240:])
    accuracy = np.mean([p == y for p, y in zip(predicted, ys[240:], strict=True)])
    _expect(bool(accuracy > 0.9), f"accuracy on separable blobs {accuracy:.2f} <= 0.9")
    _expect(
        predicted == [learner.predict_one(x) for x in xs[240:]],
        "predict_many and predict_one disagree",
    )
    proba = learner.predict_proba_one(xs[241])
    _expect(math.isclose(sum(proba.values()), 1.0, rel_tol=1e-6), "probabilities sum to 1")
    _expect(max(proba, key=proba.__getitem__) == learner.predict_one(xs[241]), "proba argmax")
    _expect(learner.labels() == sorted(set(ys)), "labels() lists every label, sorted")


def check_identical_view_recognised(factory: Factory) -> None:
    """Few examples: an object taught from one view is recognised on that very view, even
    when another object has more views near it."""
    xs, _ = blob_stream()
    learner = factory()
    for x in xs[0:24:8]:  # three views of object 0
        learner.learn_one(x, "stapler")
    duck = xs[0] * 0.7 + xs[1] * 0.3
    learner.learn_one(duck, "duck")
    rec = learner.recognize(duck)
    _expect(rec.label == "duck", f"the duck's own view answered {rec.label!r}")


def check_inputs_not_mutated(factory: Factory) -> None:
    xs, ys = blob_stream()
    original = xs.copy()
    learner = _trained(factory, xs, ys, 100)
    learner.predict_many(xs[100:120])
    for x in xs[100:110]:
        learner.predict_proba_one(x)
        learner.recognize(x)
    _expect(bool(np.array_equal(xs, original)), "the caller's vectors were modified")


def check_save_load_round_trip(factory: Factory) -> None:
    from teachbot.memory.learners import load_learner

    xs, ys = blob_stream()
    learner = _trained(factory, xs, ys, 200)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "memory.npz"
        learner.save(path)
        again = load_learner(path)
    _expect(type(again) is type(learner) and again.params() == learner.params(), "params")
    _expect(again.predict_many(xs[200:]) == learner.predict_many(xs[200:]), "reloaded answers")
    _expect(again.stats() == learner.stats(), "reloaded stats")
    for x, y in zip(xs[200:260], ys[200:260], strict=True):
        learner.learn_one(x, y)
        again.learn_one(x, y)
    _expect(again.predict_many(xs[260:]) == learner.predict_many(xs[260:]), "learning on")
    for label in learner.labels():
        for key, value in learner.label_state(label).items():
            _expect(
                bool(np.array_equal(value, again.label_state(label)[key])),
                f"state {key!r} of {label!r} differs after reload",
            )


def check_seeded_runs_deterministic(factory: Factory) -> None:
    xs, ys = blob_stream()
    runs = []
    for _ in range(2):
        learner = _trained(factory, xs, ys, 240)
        runs.append((learner.predict_many(xs[240:]), learner.stats()))
    _expect(runs[0] == runs[1], "two runs on the same stream differ")


def check_cap_holds(factory: Factory) -> None:
    xs, ys = blob_stream()
    learner = factory()
    for x, y in zip(xs, ys, strict=True):
        learner.learn_one(x, y)
        if learner.cap is not None:
            _expect(learner.stats().max_vectors_per_class <= learner.cap, "cap exceeded")


def _bad_vectors() -> Iterator[object]:
    yield np.array([np.nan] * 16)
    yield np.array([np.inf] * 16)
    yield np.ones(15)
    yield np.ones((4, 4))
    yield np.ones(0)
    yield "not a vector"


def check_bad_vectors_rejected(factory: Factory) -> None:
    xs, ys = blob_stream()
    learner = _trained(factory, xs, ys, 50)
    before = learner.predict_many(xs[50:80])
    stats = learner.stats()
    for bad in _bad_vectors():
        vector: Any = bad
        for call in (
            functools.partial(learner.learn_one, vector, "object 1"),
            functools.partial(learner.predict_one, vector),
        ):
            try:
                call()
            except MemoryInputError:
                pass
            else:
                raise ContractError(f"bad vector {bad!r:.40} was accepted")
    _expect(learner.stats() == stats, "a rejected vector changed the memory")
    _expect(learner.predict_many(xs[50:80]) == before, "a rejected vector changed answers")


def check_bad_labels_rejected(factory: Factory) -> None:
    for label in ("", "   ", None, 3):
        learner = factory()
        try:
            learner.learn_one(np.ones(4), label)  # type: ignore[arg-type]
        except MemoryInputError:
            pass
        else:
            raise ContractError(f"bad label {label!r} was accepted")
        _expect(learner.labels() == [], "a rejected label was learned")


def check_forget_and_relabel(factory: Factory) -> None:
    xs, ys = blob_stream()
    learner = _trained(factory, xs, ys, 160)
    for call in (lambda: learner.forget("pear"), lambda: learner.relabel("pear", "apple")):
        try:
            call()
        except LabelError:
            pass
        else:
            raise ContractError("an unknown label was forgotten or renamed")
    learner.forget("object 0")
    _expect("object 0" not in learner.labels(), "forgotten label still listed")
    _expect(all(p != "object 0" for p in learner.predict_many(xs[160:])), "forgotten answers")
    learner.relabel("object 1", "mug")
    _expect("object 1" not in learner.labels() and "mug" in learner.labels(), "relabel")
    test_1 = [x for x, y in zip(xs[160:], ys[160:], strict=True) if y == "object 1"]
    _expect(all(p == "mug" for p in learner.predict_many(np.array(test_1))), "renamed answers")
    learner.relabel("object 2", "mug")
    _expect("object 2" not in learner.labels(), "joined label still listed")
    if learner.cap is not None:
        _expect(learner.stats().max_vectors_per_class <= learner.cap, "cap after a join")
    test_2 = [x for x, y in zip(xs[160:], ys[160:], strict=True) if y == "object 2"]
    answers = []
    for x in test_2:
        rec = learner.recognize(x)
        answers.append(rec.neighbours[0][0] if rec.neighbours else rec.label)
    _expect(bool(np.mean([a == "mug" for a in answers]) > 0.8), "joined object no longer a mug")


CHECKS: tuple[Callable[[Factory], None], ...] = (
    check_empty_memory_answers_unknown,
    check_learns_and_recognises,
    check_identical_view_recognised,
    check_inputs_not_mutated,
    check_save_load_round_trip,
    check_seeded_runs_deterministic,
    check_cap_holds,
    check_bad_vectors_rejected,
    check_bad_labels_rejected,
    check_forget_and_relabel,
)


def check_learner(factory: Factory) -> None:
    """Run every check of the contract on learners built by ``factory``."""
    for check in CHECKS:
        check(factory)
