"""The one view describer: object views (images, crops, dataset entries) -> descriptor vectors.

The Agent, the CLI (``teachbot memory learn|recognize``) and the evaluation all describe views
through :class:`ViewDescriber`, made once with its descriptor and its cache, so a view is cut,
masked and cached the same way whichever path it comes by.
"""

from __future__ import annotations

import logging
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from teachbot.agent.config import TeachbotConfig
from teachbot.agent.paths import descriptor_cache_path
from teachbot.common import TeachbotError
from teachbot.perception.events import ObjectView

if TYPE_CHECKING:
    from teachbot.memory.evaluation.dataset import ManifestDataset, ManifestEntry
    from teachbot.perception.descriptors import Descriptor
    from teachbot.perception.descriptors.cache import DescriptorCache

__all__ = ["PATCHES", "PatchError", "ViewDescriber"]

logger = logging.getLogger(__name__)

#: How ``teachbot eval`` cuts a dataset's views: manual (the manifest's box or mask), the whole
#: frame, or perception's own automatic patch.
PATCHES = ("manual", "auto", "full")


class PatchError(TeachbotError, ValueError):
    """An unknown way of cutting views."""


class ViewDescriber:
    """Describes views with one descriptor, through one cache (``None``: no cache).

    ``__init__`` only configures; :meth:`setup` loads the descriptor (a CNN's weights) and
    opens the cache; :meth:`close` closes it.
    """

    def __init__(self, descriptor: str, cache_path: Path | None = None) -> None:
        self.descriptor_name = descriptor
        self.cache_path = cache_path
        self._descriptor: Descriptor | None = None
        self._cache: DescriptorCache | None = None

    @classmethod
    def from_config(cls, config: TeachbotConfig, cache: bool = True) -> ViewDescriber:
        """The config's descriptor, cached in the cache folder unless the config says not."""
        use_cache = cache and config.descriptor.cache
        return cls(config.descriptor.name, descriptor_cache_path() if use_cache else None)

    def setup(self) -> ViewDescriber:
        from teachbot.perception.descriptors import make_descriptor
        from teachbot.perception.descriptors.cache import DescriptorCache, DescriptorCacheError

        if self._descriptor is None:
            self._descriptor = make_descriptor(self.descriptor_name)
            self._descriptor.setup()
        if self.cache_path is not None and self._cache is None:
            try:
                self._cache = DescriptorCache(self.cache_path)
            except DescriptorCacheError as exc:  # a read-only home still recognises
                logger.warning("describing without the descriptor cache: %s", exc)
                self.cache_path = None
        return self

    def close(self) -> None:
        if self._cache is not None:
            self._cache.close()
            self._cache = None

    def __enter__(self) -> ViewDescriber:
        return self.setup()

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def descriptor(self) -> Descriptor:
        if self._descriptor is None:
            raise RuntimeError("ViewDescriber used before setup()")
        return self._descriptor

    # -- describing -------------------------------------------------------------------------

    def describe_batch(
        self, images: Sequence[np.ndarray], masks: Sequence[np.ndarray | None]
    ) -> np.ndarray:
        """An N x dim array, one row per patch (through the cache when there is one)."""
        if self._cache is not None:
            return self._cache.describe_batch(self.descriptor, images, masks)
        return self.descriptor.describe_batch(images, masks)

    def describe(self, image: np.ndarray, mask: np.ndarray | None = None) -> np.ndarray:
        if self._cache is not None:
            return np.asarray(self._cache.describe(self.descriptor, image, mask))
        return np.asarray(self.descriptor.describe(image, mask))

    def describe_view(self, view: ObjectView) -> ObjectView:
        """The view with its descriptor (loading the image from ``view.source`` if needed)."""
        from teachbot.perception.vision.images import crop_view, load_image

        if view.vector is not None:
            return view
        image, mask = view.image, view.mask
        if image is None:
            image = load_image(view.source.split("@", 1)[0])
            if view.box is not None:
                image, mask = crop_view(image, view.box, mask)
        return ObjectView(view.source, None, None, self.describe(image, mask), view.box)

    def describe_files(
        self,
        paths: Sequence[str],
        box: tuple[int, int, int, int] | None = None,
        mask: str | None = None,
    ) -> np.ndarray:
        """One row per image file, each cut by ``box`` and ``mask`` (a mask image file)."""
        from teachbot.perception.vision.images import crop_view, load_image, load_mask

        patches, masks = [], []
        for path in paths:
            image = load_image(path)
            view_mask = load_mask(mask, image.shape[:2]) if mask else None
            if box is not None or view_mask is not None:
                image, view_mask = crop_view(image, box, view_mask)
            patches.append(image)
            masks.append(view_mask)
        return self.describe_batch(patches, masks)

    def describe_dataset(
        self,
        dataset: ManifestDataset,
        patches: str = "manual",
        progress: bool = False,
        chunk: int = 64,
    ) -> tuple[np.ndarray, int]:
        """One row per manifest entry (manifest order), and how many manual patches fell back
        to the whole frame (an empty mask)."""
        from teachbot.perception.vision.images import load_image

        if patches not in PATCHES:
            raise PatchError(f"unknown patches {patches!r}; choose one of {', '.join(PATCHES)}")
        patcher = None
        if patches == "auto":
            from teachbot.perception.vision.autopatch import AutoPatcher

            patch_cache = (
                self.cache_path.parent / "auto_patches.sqlite"
                if self.cache_path is not None
                else None
            )
            patcher = AutoPatcher(patch_cache).setup()
        entries = dataset.entries
        bar = progress_bar(len(entries), f"{dataset.name} {self.descriptor_name}", progress)
        rows: list[np.ndarray] = []
        fallbacks = 0
        try:
            for start in range(0, len(entries), chunk):
                views = [
                    _manual_view(e, patches)
                    if patcher is None
                    else patcher.patch(load_image(e.path))
                    for e in entries[start : start + chunk]
                ]
                fallbacks += sum(v[2] for v in views)
                rows.append(self.describe_batch([v[0] for v in views], [v[1] for v in views]))
                bar(len(views))
        finally:
            if patcher is not None:
                patcher.close()
            bar(0, close=True)
        return np.vstack(rows).astype(np.float64), fallbacks


def _manual_view(entry: ManifestEntry, patches: str) -> tuple[np.ndarray, np.ndarray | None, bool]:
    """(patch, its mask, whether the manual patch fell back to the whole frame)."""
    from teachbot.perception.vision.images import ImageError, crop_view, load_image, load_mask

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


def progress_bar(total: int, label: str, enabled: bool) -> Callable[..., None]:
    """A tqdm bar on stderr, or a no-op."""
    if not enabled:
        return lambda n, close=False: None
    from tqdm import tqdm

    bar: Any = tqdm(total=total, desc=label, file=sys.stderr, leave=False, unit="img")

    def step(n: int, close: bool = False) -> None:
        if n:
            bar.update(n)
        if close:
            bar.close()

    return step
