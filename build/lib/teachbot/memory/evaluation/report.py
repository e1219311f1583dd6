"""The paper's evaluation as one report: settings, learners by name, the protocol, a table.

The descriptors come in ready-made (``teachbot.agent.views.ViewDescriber.describe_dataset`` computes
them), so memory stays independent of perception.
"""

from __future__ import annotations

import functools
import logging
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from teachbot.common import TeachbotError
from teachbot.memory.base import ObjectLearner
from teachbot.memory.distances import auto_distance
from teachbot.memory.evaluation.dataset import ManifestDataset
from teachbot.memory.evaluation.protocol import DEFAULT_FRACTIONS, run_protocol
from teachbot.memory.learners import (
    LEARNERS,
    compatible_descriptors,
    input_descriptor,
    learner_params,
    make_learner,
)

__all__ = [
    "EvalError",
    "EvalSettings",
    "evaluate",
    "method_factories",
    "method_inputs",
]

logger = logging.getLogger(__name__)


class EvalError(TeachbotError, ValueError):
    """An evaluation that cannot run as asked."""


@dataclass(frozen=True)
class EvalSettings:
    """What ``teachbot eval`` was asked to do."""

    descriptor: str = "hcrgb"
    """hcrgb | hsv | cnn | fused."""
    methods: tuple[str, ...] = tuple(LEARNERS)
    """Learner names, as in ``memory.LEARNERS``."""
    patches: str = "manual"
    """manual: crop by the manifest's box or mask; full: whole frame; auto: perception's own."""
    cap: int | None = 20
    """Clusters per class of the incremental learners."""
    n: int = 3
    """The paper's schedule period (merge n times, then replace)."""
    k: int = 3
    """Voting neighbours of the k-NN learners."""
    distance: str = "auto"
    """A name from memory.DISTANCES, or auto (by descriptor)."""
    seed: int = 0
    """Shuffles the stream within each group."""
    fractions: tuple[float, ...] = DEFAULT_FRACTIONS
    """Stream fractions at which accuracy is measured."""
    jobs: int = 1
    """Folds run in this many processes (times are then measured under that load)."""
    skip_incompatible: bool = False
    """Leave out (with a note) methods that refuse these settings, instead of failing."""

    @property
    def resolved_distance(self) -> str:
        """``distance``, with ``auto`` resolved by descriptor."""
        return auto_distance(self.descriptor) if self.distance == "auto" else self.distance


def method_factories(settings: EvalSettings) -> dict[str, Callable[[], ObjectLearner]]:
    """A fresh-learner factory per method; bad parameters fail here, before any work."""
    if not settings.methods:
        raise EvalError("no method to evaluate")
    if settings.jobs < 1:
        raise EvalError(f"--jobs must be at least 1, got {settings.jobs}")
    unknown = [m for m in settings.methods if m not in LEARNERS]
    if unknown:
        raise EvalError(
            f"unknown method(s) {', '.join(unknown)}; choose from {', '.join(LEARNERS)}"
        )
    shared = {
        "cap": settings.cap,
        "n": settings.n,
        "k": settings.k,
        "distance": settings.resolved_distance,
        "seed": settings.seed,
    }
    factories: dict[str, Callable[[], ObjectLearner]] = {}
    for name in settings.methods:
        params = learner_params(name, **shared)
        try:
            allowed = compatible_descriptors(name)
            if allowed is not None and settings.descriptor not in allowed:
                raise EvalError(
                    f"{name} is comparable only with --descriptor {' or '.join(allowed)}"
                )
            make_learner(name, **params)
        except ValueError as exc:
            if not settings.skip_incompatible:
                raise
            logger.warning("skipping %s: %s", name, exc)
            continue
        factories[name] = functools.partial(make_learner, name, **params)
    if not factories:
        raise EvalError("no method can run with these settings")
    return factories


def method_inputs(settings: EvalSettings) -> dict[str, str]:
    """Methods that take other vectors than the descriptor's: method -> descriptor name
    (``offline-finetuned`` takes the frozen CNN's feature maps, ``cnn-trunk``)."""
    out = {}
    for name in method_factories(settings):
        wanted = input_descriptor(name)
        if wanted is not None:
            out[name] = wanted
    return out


def evaluate(
    dataset: ManifestDataset,
    settings: EvalSettings,
    features: np.ndarray,
    fallbacks: int = 0,
    feature_seconds: float = 0.0,
    on_fold: Callable[[str], None] | None = None,
    method_features: Mapping[str, np.ndarray] | None = None,
) -> dict[str, Any]:
    """The eval JSON of ``docs/interfaces.md`` for one dataset, descriptor and patch choice;
    ``features`` holds one descriptor row per manifest entry, ``method_features`` the rows
    of the methods that take their own (``method_inputs``)."""
    factories = method_factories(settings)
    method_features = dict(method_features or {})
    missing = sorted(set(method_inputs(settings)) - set(method_features))
    if missing:
        raise EvalError(f"{', '.join(missing)} need their own inputs (method_inputs)")
    for rows in [features, *method_features.values()]:
        if len(rows) != len(dataset.entries):
            raise EvalError(f"{len(rows)} feature rows for {len(dataset.entries)} views")
    started = time.perf_counter()
    labels = [e.label for e in dataset.entries]
    groups = [e.group for e in dataset.entries]
    n_groups = len(set(groups))
    results = run_protocol(
        features,
        labels,
        groups,
        factories,
        settings.fractions,
        settings.seed,
        on_fold=on_fold,
        jobs=settings.jobs,
        method_features=method_features,
    )
    return {
        "dataset": dataset.name,
        "descriptor": settings.descriptor,
        "patches": settings.patches,
        "folds": n_groups,
        "distance": settings.resolved_distance,
        "cap": settings.cap,
        "n": settings.n,
        "k": settings.k,
        "seed": settings.seed,
        "jobs": settings.jobs,
        "n_views": len(labels),
        "n_labels": len(set(labels)),
        "patch_fallbacks": fallbacks,
        "feature_seconds": round(feature_seconds, 2),
        "protocol_seconds": round(time.perf_counter() - started, 2),
        "methods": {name: result.as_dict() for name, result in results.items()},
    }


def format_table(report: dict[str, Any], points: Sequence[str] = ("0.5", "1.0")) -> str:
    """A plain-text table of one eval report (what the CLI prints)."""
    header = [
        "method",
        *[f"acc@{p}" for p in points],
        "vectors",
        "max/class",
        "learn ms",
        "predict ms",
    ]
    rows = [header]
    for name, result in report["methods"].items():
        accuracy = result["accuracy"]
        rows.append(
            [
                name,
                *[f"{accuracy[p]:.3f}" if p in accuracy else "-" for p in points],
                str(result["stored_vectors"]),
                str(result["max_vectors_per_class"]),
                f"{result['learn_ms']:.3f}",
                f"{result['predict_ms']:.3f}",
            ]
        )
    widths = [max(len(r[i]) for r in rows) for i in range(len(header))]
    lines = ["  ".join(cell.ljust(w) for cell, w in zip(r, widths, strict=True)) for r in rows]
    title = (
        f"{report['dataset']}  descriptor={report['descriptor']}  "
        f"patches={report['patches']}  folds={report['folds']}  "
        f"distance={report['distance']}  cap={report['cap']}"
    )
    return "\n".join([title, *lines])
