"""Colour histograms: HCRGB (the paper's best on MHRI) and HSV, with an optional mask."""

from __future__ import annotations

from collections.abc import Sequence

import cv2
import numpy as np

from teachbot.perception.descriptors.base import (
    _check_int,
    _check_mask,
    _check_rgb,
    _masks_for,
)


class _HistogramDescriptor:
    """Shared machinery of the joint colour histograms (cheap: no model to load)."""

    name: str = ""
    kind: str = "histogram"
    dim: int = 0
    _bins: list[int]
    _ranges: list[float]

    def setup(self) -> None:
        """Nothing to load; exists so every engine is set up the same way."""
        return None

    def _pixels(self, image: np.ndarray) -> np.ndarray:
        return image

    def describe(self, image: np.ndarray, mask: np.ndarray | None = None) -> np.ndarray:
        """The L1-normalised joint histogram of the (masked) pixels."""
        img = _check_rgb(image)
        m = _check_mask(mask, img)
        hist = cv2.calcHist([self._pixels(img)], [0, 1, 2], m, self._bins, self._ranges)
        counts = hist.reshape(-1).astype(np.float64)
        total = counts.sum()
        if total <= 0:  # unreachable with a checked mask; kept so a zero never divides
            raise ValueError("no pixel to count")
        return (counts / total).astype(np.float32)

    def describe_batch(
        self,
        images: Sequence[np.ndarray],
        masks: Sequence[np.ndarray | None] | None = None,
    ) -> np.ndarray:
        """Stacked describe(): histograms gain nothing from batching."""
        slots = _masks_for(images, masks)
        out = np.empty((len(images), self.dim), dtype=np.float32)
        for i, (image, mask) in enumerate(zip(images, slots, strict=True)):
            out[i] = self.describe(image, mask)
        return out


class HCRGBDescriptor(_HistogramDescriptor):
    """Joint RGB histogram: the colour descriptor of the seed paper (HC-RGB)."""

    name = "hcrgb"

    def __init__(self, bins: int = 8) -> None:
        self.bins = _check_int("bins", bins, 1, 64)
        self.dim = self.bins**3
        self._bins = [self.bins] * 3
        self._ranges = [0.0, 256.0] * 3

    def config_key(self) -> str:
        return f"hcrgb:bins={self.bins}"

    def __repr__(self) -> str:
        return f"HCRGBDescriptor(bins={self.bins})"


class HSVDescriptor(_HistogramDescriptor):
    """Joint HSV histogram: hue separates colours more robustly to shading than RGB does."""

    name = "hsv"

    def __init__(self, h_bins: int = 16, s_bins: int = 4, v_bins: int = 4) -> None:
        self.h_bins = _check_int("h_bins", h_bins, 1, 180)
        self.s_bins = _check_int("s_bins", s_bins, 1, 256)
        self.v_bins = _check_int("v_bins", v_bins, 1, 256)
        self.dim = self.h_bins * self.s_bins * self.v_bins
        if self.dim > 2**20:
            raise ValueError(f"h_bins * s_bins * v_bins = {self.dim} is too many bins")
        self._bins = [self.h_bins, self.s_bins, self.v_bins]
        self._ranges = [0.0, 180.0, 0.0, 256.0, 0.0, 256.0]  # OpenCV's 8-bit hue is 0..179

    def _pixels(self, image: np.ndarray) -> np.ndarray:
        return cv2.cvtColor(image, cv2.COLOR_RGB2HSV)

    def config_key(self) -> str:
        return f"hsv:h={self.h_bins},s={self.s_bins},v={self.v_bins}"

    def __repr__(self) -> str:
        return f"HSVDescriptor(h_bins={self.h_bins}, s_bins={self.s_bins}, v_bins={self.v_bins})"
