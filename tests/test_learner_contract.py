"""One contract, every learner (as river does it): memory.contract's checks for all of them."""

from __future__ import annotations

import functools

import pytest

from teachbot.memory import LEARNERS, make_learner
from teachbot.memory.contract import CHECKS, ContractError, check_learner
from teachbot.memory.learners import input_descriptor

CAPPED = {
    "incremental": 5,
    "incremental-random": 5,
    "incremental-mindist": 5,
    "incremental-lda": 5,
}

#: Learners that take the memory's descriptor vectors (offline-finetuned takes CNN maps and
#: has its own test in test_incremental.py).
VECTOR_LEARNERS = sorted(name for name in LEARNERS if input_descriptor(name) is None)


def factory(name: str) -> functools.partial:
    if name in CAPPED:
        return functools.partial(make_learner, name, cap=CAPPED[name], seed=3)
    return functools.partial(make_learner, name)


@pytest.mark.parametrize("check", CHECKS, ids=lambda c: c.__name__)
@pytest.mark.parametrize("name", VECTOR_LEARNERS)
def test_contract(name: str, check) -> None:
    check(factory(name))


def test_capped_learners_fill_their_cap() -> None:
    from teachbot.memory.contract import blob_stream

    xs, ys = blob_stream()
    for name, cap in CAPPED.items():
        learner = factory(name)()
        for x, y in zip(xs, ys, strict=True):
            learner.learn_one(x, y)
        assert learner.stats().max_vectors_per_class == cap


def test_a_broken_learner_fails_the_contract() -> None:
    """The contract can fail: a learner that forgets nothing is caught."""

    class NoForget(type(make_learner("ncm"))):  # type: ignore[misc]
        def _forget(self, label: str) -> None:
            return None

    with pytest.raises(ContractError):
        check_learner(NoForget)
