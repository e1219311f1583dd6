"""Image and mask loading, object patches and content digests.

Everything downstream (descriptors, caches, memory) sees one image format: HxWx3 uint8 RGB.
The odd files a robot or a dataset hands over (grayscale, alpha, 16-bit, float, broken) are
normalised or rejected here, with an error that names the file.
"""

from __future__ import annotations

import hashlib
import math
import os
import struct
from pathlib import Path

import cv2
import numpy as np

from teachbot.common import TeachbotError

__all__ = [
    "DEFAULT_MAX_PIXELS",
    "ImageError",
    "check_rgb",
    "crop_view",
    "image_digest",
    "load_image",
    "load_mask",
]

#: Larger images are refused before decoding: a decompression bomb must not exhaust memory.
DEFAULT_MAX_PIXELS = 50_000_000

_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
# JPEG start-of-frame markers (carry the size); C4, C8 and CC are other segments.
_JPEG_SOF = frozenset(range(0xC0, 0xD0)) - {0xC4, 0xC8, 0xCC}


class ImageError(TeachbotError, ValueError):
    """An image or mask that cannot be used; the message names the file and the problem."""


def _peek_size(data: bytes) -> tuple[int, int] | None:
    """(width, height) from a PNG or JPEG header, so that huge images fail before decoding."""
    if data.startswith(_PNG_SIGNATURE) and len(data) >= 24 and data[12:16] == b"IHDR":
        width, height = struct.unpack(">II", data[16:24])
        return int(width), int(height)
    if data.startswith(b"\xff\xd8"):
        pos = 2
        while pos + 4 <= len(data):
            if data[pos] != 0xFF:
                return None
            marker = data[pos + 1]
            if marker == 0xFF:  # fill byte
                pos += 1
                continue
            if marker in (0x01, *range(0xD0, 0xD8)):  # standalone markers
                pos += 2
                continue
            (length,) = struct.unpack(">H", data[pos + 2 : pos + 4])
            if marker in _JPEG_SOF and pos + 9 <= len(data):
                height, width = struct.unpack(">HH", data[pos + 5 : pos + 9])
                return int(width), int(height)
            pos += 2 + length
    return None


def _read_bytes(path: str | os.PathLike[str], what: str) -> tuple[Path, np.ndarray]:
    """The file's bytes, with the missing/empty cases told apart for the user."""
    p = Path(path)
    if not p.exists():
        raise ImageError(f"{p}: {what} file not found")
    if not p.is_file():
        raise ImageError(f"{p}: not a regular file")
    try:
        data = np.fromfile(p, dtype=np.uint8)  # cv2.imread fails on non-ASCII paths on some OSes
    except OSError as exc:
        raise ImageError(f"{p}: cannot read {what} file ({exc.strerror or exc})") from exc
    if data.size == 0:
        raise ImageError(f"{p}: empty file (0 bytes)")
    return p, data


def _decode(path: str | os.PathLike[str], max_pixels: int, what: str) -> tuple[Path, np.ndarray]:
    """Decoded pixels as stored (any depth and channel count), size-checked."""
    if max_pixels <= 0:
        raise ValueError(f"max_pixels must be positive, got {max_pixels}")
    p, data = _read_bytes(path, what)
    size = _peek_size(data[:65536].tobytes())
    if size is not None and size[0] * size[1] > max_pixels:
        raise ImageError(
            f"{p}: {what} is too large ({size[0]}x{size[1]} = {size[0] * size[1]} pixels, "
            f"limit {max_pixels})"
        )
    try:
        pixels = _decode_quietly(data)
    except cv2.error as exc:
        raise ImageError(f"{p}: not an image or corrupt ({exc.msg.strip()})") from exc
    if pixels is None:
        raise ImageError(f"{p}: not an image or corrupt (cannot decode)")
    if pixels.size == 0 or pixels.shape[0] == 0 or pixels.shape[1] == 0:
        raise ImageError(f"{p}: zero-size image")
    height, width = pixels.shape[:2]
    if height * width > max_pixels:
        raise ImageError(
            f"{p}: {what} is too large ({width}x{height} = {width * height} pixels, "
            f"limit {max_pixels})"
        )
    return p, pixels


def _to_uint8(pixels: np.ndarray, p: Path) -> np.ndarray:
    """8-bit values: 16-bit scaled by 255/65535, float taken as 0..1 (or 0..255 if larger)."""
    if pixels.dtype == np.uint8:
        return pixels
    if pixels.dtype == np.uint16:
        scaled = (pixels.astype(np.uint32) * 255 + 32767) // 65535
        return scaled.astype(np.uint8)
    if pixels.dtype.kind == "f":
        values = np.nan_to_num(pixels.astype(np.float64), nan=0.0, posinf=0.0, neginf=0.0)
        if values.max(initial=0.0) <= 1.0:
            values = values * 255.0
        return np.clip(np.rint(values), 0, 255).astype(np.uint8)
    raise ImageError(f"{p}: unsupported pixel type {pixels.dtype}")


def load_image(path: str | os.PathLike[str], max_pixels: int = DEFAULT_MAX_PIXELS) -> np.ndarray:
    """The image as HxWx3 uint8 RGB, whatever depth and channel layout the file has.

    EXIF orientation is not applied (IMREAD_UNCHANGED): pixels come as stored.
    """
    p, pixels = _decode(path, max_pixels, "image")
    pixels = _to_uint8(pixels, p)
    channels = 1 if pixels.ndim == 2 else pixels.shape[2]
    if channels == 1:
        return np.ascontiguousarray(
            cv2.cvtColor(pixels.reshape(pixels.shape[:2]), cv2.COLOR_GRAY2RGB)
        )
    if channels == 2:  # gray + alpha
        return np.ascontiguousarray(cv2.cvtColor(pixels[:, :, 0].copy(), cv2.COLOR_GRAY2RGB))
    if channels == 3:
        return np.ascontiguousarray(cv2.cvtColor(pixels, cv2.COLOR_BGR2RGB))
    if channels == 4:
        return np.ascontiguousarray(cv2.cvtColor(pixels, cv2.COLOR_BGRA2RGB))
    raise ImageError(f"{p}: unsupported channel count {channels}")


def load_mask(
    path: str | os.PathLike[str],
    shape: tuple[int, int] | None = None,
    max_pixels: int = DEFAULT_MAX_PIXELS,
) -> np.ndarray:
    """A bool HxW foreground mask (any nonzero colour value), resized to `shape` if given.

    Nearest-neighbour resizing keeps the mask binary. An alpha channel is ignored, like in
    load_image, so that masks saved from image editors read the same as their colours show.
    """
    if shape is not None and (len(shape) != 2 or any(int(s) != s or s <= 0 for s in shape)):
        raise ValueError(f"shape must be two positive ints (height, width), got {shape!r}")
    p, pixels = _decode(path, max_pixels, "mask")
    if pixels.ndim == 3:
        colour = pixels[:, :, :3] if pixels.shape[2] >= 3 else pixels[:, :, :1]
        mask = np.any(colour != 0, axis=2)
    else:
        mask = pixels != 0
    if shape is not None and mask.shape != tuple(shape):
        height, width = int(shape[0]), int(shape[1])
        resized = cv2.resize(
            mask.astype(np.uint8), (width, height), interpolation=cv2.INTER_NEAREST
        )
        mask = resized.astype(bool)
    if not mask.any():
        raise ImageError(f"{p}: empty mask (no foreground pixel)")
    return np.ascontiguousarray(mask)


def _decode_quietly(data: np.ndarray) -> np.ndarray | None:
    """``cv2.imdecode`` without OpenCV's own ``[ERROR:0@...]`` lines on a corrupt file: the
    caller says what is wrong, once, as an :class:`ImageError`."""
    logging = cv2.utils.logging
    level = logging.getLogLevel()
    logging.setLogLevel(logging.LOG_LEVEL_SILENT)
    try:
        return cv2.imdecode(data, cv2.IMREAD_UNCHANGED)
    finally:
        logging.setLogLevel(level)


def check_rgb(image: object, max_pixels: int | None = None) -> np.ndarray:
    """An HxWx3 uint8 RGB array (contiguous), or ValueError naming what is wrong with it.

    The one input format of the descriptors and the candidate finder; anything else is a
    caller bug worth naming. ``max_pixels`` refuses huge arrays before any work on them.
    """
    if not isinstance(image, np.ndarray):
        raise ValueError(f"image must be a numpy array, got {type(image).__name__}")
    if image.ndim != 3 or image.shape[2] != 3:
        raise ValueError(f"image must be HxWx3 RGB, got shape {image.shape}")
    if image.dtype != np.uint8:
        raise ValueError(f"image must be uint8 RGB, got dtype {image.dtype}")
    h, w = image.shape[:2]
    if h == 0 or w == 0:
        raise ValueError(f"image is empty (shape {image.shape})")
    if max_pixels is not None and h * w > max_pixels:
        raise ValueError(f"image too large: {w}x{h} = {h * w} pixels (limit {max_pixels})")
    return np.ascontiguousarray(image)


def _check_image(image: np.ndarray) -> None:
    """Patches are cut from HxW or HxWxC arrays; anything else is a programming error."""
    if not isinstance(image, np.ndarray) or image.ndim not in (2, 3):
        raise ValueError("image must be an HxW or HxWxC numpy array")
    if image.shape[0] == 0 or image.shape[1] == 0:
        raise ValueError(f"image is empty (shape {image.shape})")


def _check_mask(mask: np.ndarray, image: np.ndarray) -> np.ndarray:
    """A bool copy of a mask that covers the image exactly."""
    if not isinstance(mask, np.ndarray) or mask.ndim != 2:
        raise ValueError("mask must be a 2-D numpy array")
    if mask.shape != image.shape[:2]:
        raise ValueError(f"mask shape {mask.shape} does not match image size {image.shape[:2]}")
    return mask.astype(bool)


def crop_view(
    image: np.ndarray,
    box: tuple[int, int, int, int] | None = None,
    mask: np.ndarray | None = None,
    margin: float = 0.0,
) -> tuple[np.ndarray, np.ndarray | None]:
    """The object patch (and its mask): by box (x, y, w, h), else by the mask's bounding box.

    The box is clipped to the image, since detectors and annotations overshoot borders. With
    neither box nor mask the whole image is the patch. Returned arrays are copies.
    """
    _check_image(image)
    if not math.isfinite(margin) or margin < 0:
        raise ValueError(f"margin must be a finite fraction >= 0, got {margin}")
    bmask = _check_mask(mask, image) if mask is not None else None
    height, width = image.shape[:2]

    if box is not None:
        if len(box) != 4:
            raise ValueError(f"box must be (x, y, w, h), got {box!r}")
        x, y, w, h = (float(v) for v in box)
        if not all(math.isfinite(v) for v in (x, y, w, h)):
            raise ValueError(f"box must be finite, got {box!r}")
    elif bmask is not None:
        if not bmask.any():
            raise ImageError("empty mask (no foreground pixel)")
        rows = np.flatnonzero(bmask.any(axis=1))
        cols = np.flatnonzero(bmask.any(axis=0))
        x, y = float(cols[0]), float(rows[0])
        w, h = float(cols[-1] - cols[0] + 1), float(rows[-1] - rows[0] + 1)
    else:
        return image.copy(), None

    dx, dy = margin * max(w, 0.0), margin * max(h, 0.0)
    x0 = max(0, math.floor(x - dx))
    y0 = max(0, math.floor(y - dy))
    x1 = min(width, math.ceil(x + w + dx))
    y1 = min(height, math.ceil(y + h + dy))
    if x1 <= x0 or y1 <= y0:
        raise ImageError(
            f"box {tuple(box or ())} is empty after clipping to the {width}x{height} image"
        )
    patch = image[y0:y1, x0:x1].copy()
    if bmask is None:
        return patch, None
    patch_mask = bmask[y0:y1, x0:x1].copy()
    if not patch_mask.any():
        clipped = (x0, y0, x1 - x0, y1 - y0)
        raise ImageError(f"empty mask: no foreground pixel inside the box {clipped}")
    return patch, patch_mask


def image_digest(image: np.ndarray, mask: np.ndarray | None = None) -> str:
    """A content key for caches: equal pixels (and equal foreground) give equal digests.

    The mask enters as bool, since every consumer reads it as "nonzero is foreground".
    """
    if not isinstance(image, np.ndarray):
        raise ValueError("image must be a numpy array")
    h = hashlib.sha256()
    h.update(f"image:{image.shape}:{image.dtype.str}:".encode())
    h.update(np.ascontiguousarray(image).tobytes())
    if mask is not None:
        if not isinstance(mask, np.ndarray):
            raise ValueError("mask must be a numpy array")
        bmask = np.ascontiguousarray(mask, dtype=bool)
        h.update(f":mask:{bmask.shape}:".encode())
        h.update(np.packbits(bmask, axis=None).tobytes())
    return h.hexdigest()
