"""Several engines' vectors, each normalised, concatenated (colour + CNN: 0.97 on COIL-100)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from teachbot.perception.descriptors.base import (
    Descriptor,
    _masks_for,
)


class FusedDescriptor:
    """A weighted concatenation whose squared euclidean distance is the weighted sum of the
    parts' squared distances (Hellinger for histograms), so one metric serves all parts.
    """

    name = "fused"
    kind = "embedding"

    def __init__(self, parts: Sequence[Descriptor], weights: Sequence[float] | None = None) -> None:
        self.parts: tuple[Descriptor, ...] = tuple(parts)
        if not self.parts:
            raise ValueError("FusedDescriptor needs at least one part")
        for part in self.parts:
            if not isinstance(part, Descriptor):
                raise ValueError(f"{part!r} is not a Descriptor")
        raw = [1.0] * len(self.parts) if weights is None else [float(w) for w in weights]
        if len(raw) != len(self.parts):
            raise ValueError(f"got {len(self.parts)} parts but {len(raw)} weights")
        if not all(math.isfinite(w) and w > 0 for w in raw):
            raise ValueError(f"weights must be finite and > 0, got {list(raw)}")
        total = math.fsum(raw)
        self.weights: tuple[float, ...] = tuple(w / total for w in raw)
        self._scales = [math.sqrt(w) for w in self.weights]
        self.dim = sum(part.dim for part in self.parts)

    def setup(self) -> None:
        for part in self.parts:
            part.setup()

    @staticmethod
    def _embed(part: Descriptor, block: np.ndarray) -> np.ndarray:
        """Rows of unit L2 norm: sqrt of a histogram (Hellinger) or the L2-normalised vector."""
        rows = np.asarray(block, dtype=np.float64)
        if rows.ndim != 2 or rows.shape[1] != part.dim or not np.isfinite(rows).all():
            raise ValueError(f"part {part.name!r} returned a bad block of shape {rows.shape}")
        if part.kind == "histogram":
            rows = np.clip(rows, 0.0, None)
            sums = rows.sum(axis=1, keepdims=True)
            if (sums <= 0).any():
                raise ValueError(f"part {part.name!r} returned an all-zero histogram")
            return np.sqrt(rows / sums)
        norms = np.linalg.norm(rows, axis=1, keepdims=True)
        if (norms <= 0).any():
            raise ValueError(f"part {part.name!r} returned a zero vector")
        return rows / norms

    def describe(self, image: np.ndarray, mask: np.ndarray | None = None) -> np.ndarray:
        return self.describe_batch([image], [mask])[0]

    def describe_batch(
        self,
        images: Sequence[np.ndarray],
        masks: Sequence[np.ndarray | None] | None = None,
    ) -> np.ndarray:
        slots = _masks_for(images, masks)
        if not images:
            return np.empty((0, self.dim), dtype=np.float32)
        return self.combine([part.describe_batch(images, slots) for part in self.parts])

    def combine(self, blocks: Sequence[np.ndarray]) -> np.ndarray:
        """The fused rows from each part's own rows (lets a cache reuse the parts' vectors)."""
        if len(blocks) != len(self.parts):
            raise ValueError(f"got {len(blocks)} blocks for {len(self.parts)} parts")
        scaled = [
            self._embed(part, block) * scale
            for part, block, scale in zip(self.parts, blocks, self._scales, strict=True)
        ]
        return np.hstack(scaled).astype(np.float32)

    def config_key(self) -> str:
        inner = "+".join(
            f"{w:.6g}*[{part.config_key()}]"
            for part, w in zip(self.parts, self.weights, strict=True)
        )
        return f"fused:{inner}"

    def __repr__(self) -> str:
        return f"FusedDescriptor(parts={list(self.parts)!r}, weights={list(self.weights)!r})"
