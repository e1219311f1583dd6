"""``teachbot eval``: descriptors of a manifest dataset, then the paper's protocol.

This is where perception (images, patches, descriptors) meets memory (learners, protocol);
both stay independent of each other.
"""

from __future__ import annotations

import functools
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from memory.base import ObjectLearner
from memory.errors import TeachbotError
from memory.evaluation.dataset import ManifestDataset, ManifestEntry
from memory.evaluation.protocol import DEFAULT_FRACTIONS, run_protocol
from memory.learners import LEARNERS, make_learner

__all__ = [
    "PATCHES",
    "EvalError",
    "EvalSettings",
    "auto_distance",
    "dataset_features",
    "evaluate",
    "method_factories",
]

PATCHES = ("manual", "auto", "full")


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


def auto_distance(descriptor: str) -> str:
    """Hellinger for histograms, cosine for CNN features, euclidean for the fused vector."""
    return {"hcrgb": "hellinger", "hsv": "hellinger", "cnn": "cosine"}.get(descriptor, "euclidean")


def method_factories(settings: EvalSettings) -> dict[str, Callable[[], ObjectLearner]]:
    distance = (
        auto_distance(settings.descriptor) if settings.distance == "auto" else settings.distance
    )
    if not settings.methods:
        raise EvalError("no method to evaluate")
    if settings.jobs < 1:
        raise EvalError(f"--jobs must be at least 1, got {settings.jobs}")
    unknown = [m for m in settings.methods if m not in LEARNERS]
    if unknown:
        raise EvalError(
            f"unknown method(s) {', '.join(unknown)}; choose from {', '.join(LEARNERS)}"
        )

    def params(name: str) -> dict[str, Any]:
        if name.startswith("incremental"):
            return {
                "cap": settings.cap,
                "n": settings.n,
                "k": settings.k,
                "distance": distance,
                "seed": settings.seed,
            }
        if name == "offline-knn":
            return {"k": settings.k, "distance": distance}
        if name in ("ncm", "slda"):
            return {"distance": distance}
        if name == "offline-svm":
            return {"distance": distance, "seed": settings.seed}
        return {}

    factories: dict[str, Callable[[], ObjectLearner]] = {}
    for name in settings.methods:
        try:
            make_learner(name, **params(name))  # bad parameters fail before any work
        except ValueError as exc:
            if not settings.skip_incompatible:
                raise
            sys.stderr.write(f"teachbot: note: skipping {name}: {exc}\n")
            continue
        factories[name] = functools.partial(make_learner, name, **params(name))
    if not factories:
        raise EvalError("no method can run with these settings")
    return factories


def _view(entry: ManifestEntry, patches: str) -> tuple[np.ndarray, np.ndarray | None, bool]:
    """(patch, its mask, whether the manual patch fell back to the whole frame)."""
    from perception.vision.images import ImageError, crop_view, load_image, load_mask

    image = load_image(entry.path)
    if patches == "full":
        return image, None, False
    try:
        mask = load_mask(entry.mask, image.shape[:2]) if entry.mask is not None else None
    except ImageError as exc:
        if "empty mask" not in str(exc):
            raise
        mask = None  # e.g. CORe50's noisy depth masks: some frames have no foreground
        if entry.box is None:
            return image, None, True
    if entry.box is None and mask is None:
        return image, None, False  # the dataset's images are already patches (COIL-100)
    patch, patch_mask = crop_view(image, entry.box, mask)
    return patch, patch_mask, False


def dataset_features(
    dataset: ManifestDataset,
    descriptor_name: str,
    patches: str = "manual",
    cache_path: Path | None = None,
    progress: bool = False,
    chunk: int = 64,
) -> tuple[np.ndarray, int]:
    """One descriptor per manifest entry (rows in manifest order), cached by image content,
    and how many manual patches fell back to the whole frame (an empty mask)."""
    from perception.descriptors import DescriptorCache, make_descriptor
    from perception.vision.images import load_image

    if patches not in PATCHES:
        raise EvalError(f"unknown patches {patches!r}; choose one of {', '.join(PATCHES)}")
    patcher = None
    if patches == "auto":
        from perception.vision.autopatch import AutoPatcher

        cache_dir = cache_path.parent if cache_path is not None else None
        patcher = AutoPatcher(cache_dir / "auto_patches.sqlite" if cache_dir else None).setup()
    descriptor = make_descriptor(descriptor_name)
    descriptor.setup()
    entries = dataset.entries
    bar = _progress(len(entries), f"{dataset.name} {descriptor_name}", progress)
    rows: list[np.ndarray] = []
    fallbacks = 0
    cache = DescriptorCache(cache_path) if cache_path is not None else None
    try:
        for start in range(0, len(entries), chunk):
            views = [
                _view(e, patches) if patcher is None else patcher.patch(load_image(e.path))
                for e in entries[start : start + chunk]
            ]
            images = [v[0] for v in views]
            masks = [v[1] for v in views]
            fallbacks += sum(v[2] for v in views)
            if cache is not None:
                rows.append(cache.describe_batch(descriptor, images, masks))
            else:
                rows.append(descriptor.describe_batch(images, masks))
            bar(len(views))
    finally:
        if cache is not None:
            cache.close()
        if patcher is not None:
            patcher.close()
        bar(0, close=True)
    return np.vstack(rows).astype(np.float64), fallbacks


def _progress(total: int, label: str, enabled: bool) -> Callable[..., None]:
    """A tqdm bar on stderr, or a no-op."""
    if not enabled:
        return lambda n, close=False: None
    from tqdm import tqdm

    bar = tqdm(total=total, desc=label, file=sys.stderr, leave=False, unit="img")

    def step(n: int, close: bool = False) -> None:
        if n:
            bar.update(n)
        if close:
            bar.close()

    return step


def evaluate(
    dataset: ManifestDataset,
    settings: EvalSettings,
    cache_path: Path | None = None,
    progress: bool = False,
    features: np.ndarray | None = None,
) -> dict[str, Any]:
    """The eval JSON of DESIGN.md for one dataset, descriptor and patch choice."""
    factories = method_factories(settings)
    started = time.perf_counter()
    fallbacks = 0
    if features is None:
        features, fallbacks = dataset_features(
            dataset, settings.descriptor, settings.patches, cache_path, progress
        )
    feature_s = time.perf_counter() - started
    labels = [e.label for e in dataset.entries]
    groups = [e.group for e in dataset.entries]
    n_groups = len(set(groups))
    step = _progress(n_groups, "folds", progress)
    results = run_protocol(
        features,
        labels,
        groups,
        factories,
        settings.fractions,
        settings.seed,
        on_fold=lambda group: step(1),
        jobs=settings.jobs,
    )
    step(0, close=True)
    return {
        "dataset": dataset.name,
        "descriptor": settings.descriptor,
        "patches": settings.patches,
        "folds": n_groups,
        "distance": (
            auto_distance(settings.descriptor) if settings.distance == "auto" else settings.distance
        ),
        "cap": settings.cap,
        "n": settings.n,
        "k": settings.k,
        "seed": settings.seed,
        "jobs": settings.jobs,
        "n_views": len(labels),
        "n_labels": len(set(labels)),
        "patch_fallbacks": fallbacks,
        "feature_seconds": round(feature_s, 2),
        "protocol_seconds": round(time.perf_counter() - started - feature_s, 2),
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
