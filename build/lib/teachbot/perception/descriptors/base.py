"""What every descriptor engine is: the Protocol, and the input and output checks they share."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Protocol, runtime_checkable

import numpy as np

DESCRIPTOR_NAMES: tuple[str, ...] = ("hcrgb", "hsv", "cnn", "fused")
"""The engines by the name a config file or the CLI uses."""


@runtime_checkable
class Descriptor(Protocol):
    """What the memory needs from a descriptor engine.

    `kind` is "histogram" (non-negative, L1-normalised: compare with Hellinger/chi2) or
    "embedding" (L2-normalised: compare with euclidean/cosine).
    """

    name: str
    kind: str
    dim: int

    def setup(self) -> None:
        """Load models; idempotent, so callers may call it before every use."""
        ...

    def describe(self, image: np.ndarray, mask: np.ndarray | None = None) -> np.ndarray:
        """A finite float32 vector of length dim for one RGB uint8 patch."""
        ...

    def describe_batch(
        self,
        images: Sequence[np.ndarray],
        masks: Sequence[np.ndarray | None] | None = None,
    ) -> np.ndarray:
        """An N x dim float32 array; batching is where a CNN gets its speed."""
        ...

    def config_key(self) -> str:
        """Name and every parameter that changes the output (a cache key part)."""
        ...


def validate_vector(x: Any, dim: int | None = None) -> np.ndarray:
    """A float32 1-D copy of x; a vector that would poison distances is refused here."""
    try:
        arr = np.asarray(x)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"vector is not a numeric array: {exc}") from exc
    if arr.dtype.kind not in "biuf":
        raise ValueError(f"vector must be numeric, got dtype {arr.dtype}")
    if arr.ndim != 1:
        raise ValueError(f"vector must be 1-D, got shape {arr.shape}")
    if arr.shape[0] == 0:
        raise ValueError("vector is empty")
    if dim is not None and arr.shape[0] != dim:
        raise ValueError(f"vector has length {arr.shape[0]}, expected {dim}")
    with np.errstate(over="ignore", invalid="ignore"):
        out = arr.astype(np.float32)  # a copy: callers may keep and mutate theirs
    if not np.isfinite(out).all():
        n_nan = int(np.isnan(out).sum())
        n_inf = int(np.isinf(out).sum())
        raise ValueError(
            f"vector has {n_nan} NaN and {n_inf} infinite value(s) "
            "(inf includes values beyond the float32 range)"
        )
    return out


def _check_rgb(image: np.ndarray) -> np.ndarray:
    """The descriptors' one input format (see perception.vision.images.check_rgb)."""
    from teachbot.perception.vision.images import check_rgb

    return check_rgb(image)


def _check_mask(mask: np.ndarray | None, image: np.ndarray) -> np.ndarray | None:
    """A uint8 0/1 mask (what cv2 wants) that covers the image and has foreground."""
    if mask is None:
        return None
    if not isinstance(mask, np.ndarray) or mask.ndim != 2:
        raise ValueError("mask must be a 2-D numpy array")
    if mask.shape != image.shape[:2]:
        raise ValueError(f"mask shape {mask.shape} does not match image size {image.shape[:2]}")
    m = np.ascontiguousarray(mask != 0, dtype=np.uint8)
    if not m.any():
        raise ValueError("empty mask (no foreground pixel)")
    return m


def _masks_for(
    images: Sequence[np.ndarray], masks: Sequence[np.ndarray | None] | None
) -> list[np.ndarray | None]:
    """One mask slot per image, so engines can zip them."""
    if masks is None:
        return [None] * len(images)
    if len(masks) != len(images):
        raise ValueError(f"got {len(images)} images but {len(masks)} masks")
    return list(masks)


def _check_int(name: str, value: int, low: int, high: int | None = None) -> int:
    """Parameters that size arrays must be real ints in range, not floats that truncate."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise ValueError(f"{name} must be an int, got {value!r}")
    if value < low or (high is not None and value > high):
        bound = f"between {low} and {high}" if high is not None else f">= {low}"
        raise ValueError(f"{name} must be {bound}, got {value}")
    return int(value)
