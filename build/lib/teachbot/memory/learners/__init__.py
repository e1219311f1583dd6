"""The object learners: the paper's incremental cluster memory and the baselines it is
compared with, all behind the same river-shaped API (``teachbot.memory.base.ObjectLearner``).

Tie rules (so that runs are reproducible to the bit):

- Clusters of a label are kept in creation order; "index" below means that order.
- k-NN: neighbours are ranked by distance, equal distances by the lower storage row.
  The label with most votes wins; equal votes go to the label whose neighbour is nearest.
- Closest / furthest pair: the pair (i, j), i < j, with the smallest / largest centroid
  distance; equal distances go to the lexicographically smallest (i, j).
- Worst cluster: most negative votes; then fewest positive votes; then the oldest.
- Score-based learners (SVM, SLDA): equal scores go to the first label in sorted order.
- A merge keeps the place (and age) of the older cluster of the pair; its positive votes are
  the sum + 1, its negative votes the smaller of the two (a sum would make the cluster that
  most views support the next to be replaced).
"""

from __future__ import annotations

import inspect
import os
from dataclasses import dataclass
from typing import Any

from teachbot.memory.base import MemoryInputError, ObjectLearner, read_portable
from teachbot.memory.learners.finetuned import OfflineFinetuned
from teachbot.memory.learners.incremental import CRITERIA, IncrementalClusterMemory
from teachbot.memory.learners.knn import OfflineKNN
from teachbot.memory.learners.lda import IncrementalLDA, StreamingLDA
from teachbot.memory.learners.ncm import NearestClassMean
from teachbot.memory.learners.svm import OfflineSVM

__all__ = [
    "CRITERIA",
    "LEARNERS",
    "IncrementalClusterMemory",
    "IncrementalLDA",
    "NearestClassMean",
    "OfflineFinetuned",
    "OfflineKNN",
    "OfflineSVM",
    "StreamingLDA",
    "compatible_descriptors",
    "input_descriptor",
    "learner_params",
    "load_learner",
    "load_learner_and_meta",
    "make_learner",
]


@dataclass(frozen=True)
class _Entry:
    cls: type[ObjectLearner]
    fixed: dict[str, Any]
    """Constructor arguments the name itself fixes (the ablation's criteria)."""

    def __call__(self, **params: Any) -> ObjectLearner:
        return self.cls(**self.fixed, **params)


#: The one learner registry: every learner by the name the CLI, the config and the eval JSON
#: use. Its constructor's signature is the list of parameters it takes.
LEARNERS: dict[str, _Entry] = {
    "incremental": _Entry(IncrementalClusterMemory, {}),
    "incremental-random": _Entry(IncrementalClusterMemory, {"criterion": "random"}),
    "incremental-mindist": _Entry(IncrementalClusterMemory, {"criterion": "mindist"}),
    "incremental-lda": _Entry(IncrementalLDA, {}),
    "offline-knn": _Entry(OfflineKNN, {}),
    "offline-svm": _Entry(OfflineSVM, {}),
    "ncm": _Entry(NearestClassMean, {}),
    "slda": _Entry(StreamingLDA, {}),
    "offline-finetuned": _Entry(OfflineFinetuned, {}),
}


def input_descriptor(name: str) -> str | None:
    """The descriptor whose vectors learner ``name`` takes instead of the memory's own
    (``offline-finetuned``: the frozen CNN's feature maps), or None."""
    return getattr(_entry(name).cls, "input_descriptor", None)


def compatible_descriptors(name: str) -> tuple[str, ...] | None:
    """The memory descriptors learner ``name`` is comparable with (None: any)."""
    return getattr(_entry(name).cls, "compatible_descriptors", None)


def _entry(name: str) -> _Entry:
    entry = LEARNERS.get(name)
    if entry is None:
        raise MemoryInputError(f"unknown learner {name!r}; choose one of {', '.join(LEARNERS)}")
    return entry


def learner_params(name: str, **settings: Any) -> dict[str, Any]:
    """The subset of shared settings (``cap``, ``n``, ``k``, ``distance``, ``seed``,
    ``unknown_threshold``, ...) that learner ``name`` takes.

    ``None`` is passed on where the parameter admits it (``cap=None``: no cap) and dropped
    elsewhere (the learner's default). The config (``memory:``) and ``teachbot eval`` both build
    learners through this, so a learner's parameters are written once: in its constructor."""
    entry = _entry(name)
    accepted = {
        key: param
        for key, param in inspect.signature(entry.cls.__init__).parameters.items()
        if key not in entry.fixed
    }
    return {
        key: value
        for key, value in settings.items()
        if key in accepted and (value is not None or "None" in str(accepted[key].annotation))
    }


def make_learner(name: str, **params: Any) -> ObjectLearner:
    """Build a learner by name; params are its constructor arguments."""
    entry = _entry(name)
    params = {key: value for key, value in params.items() if key not in entry.fixed}
    try:
        return entry(**params)
    except TypeError as exc:
        raise MemoryInputError(f"bad parameters for learner {name!r}: {exc}") from None


def load_learner(path: str | os.PathLike[str]) -> ObjectLearner:
    """Rebuild a learner saved with ``ObjectLearner.save``."""
    return load_learner_and_meta(path)[0]


def load_learner_and_meta(path: str | os.PathLike[str]) -> tuple[ObjectLearner, dict[str, Any]]:
    """The learner saved with ``ObjectLearner.save``, and the file's meta (with its ``extra``)."""
    meta, global_state, states = read_portable(path)
    learner = make_learner(meta["learner"], **meta["params"])
    learner.set_global_state(global_state)
    for label, state in zip(meta["labels"], states, strict=True):
        learner.set_label_state(label, state)
    return learner, meta
