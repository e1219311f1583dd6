"""perception.vision.images: every odd file becomes RGB uint8 or a clear ImageError; patches
cut right."""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import cv2
import numpy as np
import pytest

from teachbot.perception.vision.images import (
    ImageError,
    crop_view,
    image_digest,
    load_image,
    load_mask,
)


def _write(path: Path, pixels: np.ndarray) -> Path:
    if not cv2.imwrite(str(path), pixels):
        raise RuntimeError(f"cv2 could not write {path}")
    return path


def _rgb_pattern(height: int = 6, width: int = 8) -> np.ndarray:
    """Distinct values per pixel and channel, so any channel swap or flip shows."""
    rng = np.random.default_rng(7)
    return rng.integers(0, 256, size=(height, width, 3), dtype=np.uint8)


# --- load_image ----------------------------------------------------------------------------


def test_colour_png_comes_back_rgb(tmp_path: Path) -> None:
    rgb = _rgb_pattern()
    path = _write(tmp_path / "colour.png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    image = load_image(path)
    assert image.dtype == np.uint8
    assert image.shape == (6, 8, 3)
    np.testing.assert_array_equal(image, rgb)


def test_pure_red_is_red(tmp_path: Path) -> None:
    bgr = np.zeros((3, 3, 3), np.uint8)
    bgr[..., 2] = 255  # red in OpenCV's BGR order
    image = load_image(_write(tmp_path / "red.png", bgr))
    assert image[0, 0].tolist() == [255, 0, 0]


def test_missing_file(tmp_path: Path) -> None:
    path = tmp_path / "nowhere.png"
    with pytest.raises(ImageError, match="not found") as info:
        load_image(path)
    assert "nowhere.png" in str(info.value)


def test_directory_is_not_an_image(tmp_path: Path) -> None:
    with pytest.raises(ImageError, match="not a regular file"):
        load_image(tmp_path)


def test_empty_file(tmp_path: Path) -> None:
    path = tmp_path / "empty.png"
    path.write_bytes(b"")
    with pytest.raises(ImageError, match="empty file") as info:
        load_image(path)
    assert "empty.png" in str(info.value)


def test_text_file_named_png(tmp_path: Path) -> None:
    path = tmp_path / "notes.png"
    path.write_text("this is not a picture\n")
    with pytest.raises(ImageError, match="not an image or corrupt") as info:
        load_image(path)
    assert "notes.png" in str(info.value)


def test_truncated_png_is_corrupt(tmp_path: Path) -> None:
    good = _write(tmp_path / "good.png", _rgb_pattern(40, 40))
    cut = tmp_path / "cut.png"
    cut.write_bytes(good.read_bytes()[:60])
    with pytest.raises(ImageError, match=r"cut\.png"):
        load_image(cut)


def _png_chunk(kind: bytes, payload: bytes) -> bytes:
    return (
        struct.pack(">I", len(payload))
        + kind
        + payload
        + struct.pack(">I", zlib.crc32(kind + payload) & 0xFFFFFFFF)
    )


def test_zero_size_png_is_refused(tmp_path: Path) -> None:
    header = struct.pack(">IIBBBBB", 0, 5, 8, 2, 0, 0, 0)  # width 0, 8-bit RGB
    data = (
        b"\x89PNG\r\n\x1a\n"
        + _png_chunk(b"IHDR", header)
        + _png_chunk(b"IDAT", zlib.compress(b""))
        + _png_chunk(b"IEND", b"")
    )
    path = tmp_path / "zero.png"
    path.write_bytes(data)
    with pytest.raises(ImageError, match=r"zero\.png"):
        load_image(path)


def test_grayscale_png(tmp_path: Path) -> None:
    gray = np.arange(24, dtype=np.uint8).reshape(4, 6) * 10
    image = load_image(_write(tmp_path / "gray.png", gray))
    assert image.shape == (4, 6, 3)
    for channel in range(3):
        np.testing.assert_array_equal(image[..., channel], gray)


def test_16bit_png_is_scaled_not_truncated(tmp_path: Path) -> None:
    values = np.array([[0, 257, 128 * 257, 65535], [255, 256, 32767, 65280]], dtype=np.uint16)
    image = load_image(_write(tmp_path / "deep.png", values))
    assert image.dtype == np.uint8
    expected = np.rint(values.astype(np.float64) * 255 / 65535).astype(np.uint8)
    np.testing.assert_array_equal(image[..., 0], expected)
    assert image[0].tolist() == [[0, 0, 0], [1, 1, 1], [128, 128, 128], [255, 255, 255]]


def test_16bit_colour_png(tmp_path: Path) -> None:
    rgb = _rgb_pattern().astype(np.uint16) * 257  # v * 257 maps back to exactly v
    image = load_image(_write(tmp_path / "deep_colour.png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)))
    np.testing.assert_array_equal(image, (rgb // 257).astype(np.uint8))


def test_rgba_png_drops_alpha(tmp_path: Path) -> None:
    rgb = _rgb_pattern()
    alpha = np.zeros(rgb.shape[:2], np.uint8)
    alpha[:, :4] = 255
    bgra = np.dstack([cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), alpha])
    image = load_image(_write(tmp_path / "alpha.png", bgra))
    assert image.shape == (6, 8, 3)
    np.testing.assert_array_equal(image, rgb)  # colour kept where transparent too


def test_float_tiff(tmp_path: Path) -> None:
    rgb = np.array([[[0.0, 0.5, 1.0], [1.0, 0.25, 0.0]]], dtype=np.float32)
    image = load_image(_write(tmp_path / "float.tiff", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)))
    assert image.dtype == np.uint8
    assert image.tolist() == [[[0, 128, 255], [255, 64, 0]]]


def test_odd_path(tmp_path: Path) -> None:
    folder = tmp_path / "vues de l'objet ü"
    folder.mkdir()
    rgb = _rgb_pattern()
    path = folder / "tasse #1 (café).png"
    ok, encoded = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    assert ok
    path.write_bytes(encoded.tobytes())
    np.testing.assert_array_equal(load_image(str(path)), rgb)


@pytest.mark.parametrize("suffix", [".png", ".jpg", ".bmp"])
def test_max_pixels_guard(tmp_path: Path, suffix: str) -> None:
    path = _write(tmp_path / f"big{suffix}", np.full((100, 120, 3), 90, np.uint8))
    assert load_image(path, max_pixels=12_000).shape == (100, 120, 3)
    with pytest.raises(ImageError, match="too large") as info:
        load_image(path, max_pixels=11_999)
    assert f"big{suffix}" in str(info.value)
    assert "120x100" in str(info.value)


def test_max_pixels_must_be_positive(tmp_path: Path) -> None:
    path = _write(tmp_path / "a.png", _rgb_pattern())
    with pytest.raises(ValueError, match="max_pixels"):
        load_image(path, max_pixels=0)


# --- load_mask -----------------------------------------------------------------------------


def test_mask_nonzero_is_foreground(tmp_path: Path) -> None:
    values = np.array([[0, 1, 255], [0, 0, 7]], np.uint8)
    mask = load_mask(_write(tmp_path / "m.png", values))
    assert mask.dtype == np.bool_
    assert mask.tolist() == [[False, True, True], [False, False, True]]


def test_colour_mask(tmp_path: Path) -> None:
    values = np.zeros((3, 3, 3), np.uint8)
    values[1, 1] = (0, 0, 9)
    mask = load_mask(_write(tmp_path / "m.png", values))
    assert mask.sum() == 1
    assert mask[1, 1]


def test_mask_resized_nearest(tmp_path: Path) -> None:
    values = np.zeros((4, 4), np.uint8)
    values[:2, :2] = 255
    mask = load_mask(_write(tmp_path / "m.png", values), shape=(8, 12))
    assert mask.shape == (8, 12)
    assert mask.dtype == np.bool_
    expected = np.zeros((8, 12), bool)
    expected[:4, :6] = True
    np.testing.assert_array_equal(mask, expected)


def test_empty_mask(tmp_path: Path) -> None:
    path = _write(tmp_path / "blank.png", np.zeros((5, 5), np.uint8))
    with pytest.raises(ImageError, match="empty mask") as info:
        load_mask(path)
    assert "blank.png" in str(info.value)


def test_mask_bad_shape_argument(tmp_path: Path) -> None:
    path = _write(tmp_path / "m.png", np.full((5, 5), 255, np.uint8))
    with pytest.raises(ValueError, match="shape"):
        load_mask(path, shape=(0, 5))


def test_mask_missing_file(tmp_path: Path) -> None:
    with pytest.raises(ImageError, match="mask file not found"):
        load_mask(tmp_path / "none.png")


# --- crop_view ------------------------------------------------------------------------------


@pytest.fixture
def scene() -> np.ndarray:
    return np.arange(20 * 30 * 3, dtype=np.int64).reshape(20, 30, 3).astype(np.uint16)


def test_crop_by_box(scene: np.ndarray) -> None:
    patch, patch_mask = crop_view(scene, (5, 4, 10, 6))
    assert patch_mask is None
    np.testing.assert_array_equal(patch, scene[4:10, 5:15])
    patch[...] = 0  # a copy: the caller's image is untouched
    assert scene[4, 5, 0] != 0


def test_crop_by_mask_bounding_box(scene: np.ndarray) -> None:
    mask = np.zeros(scene.shape[:2], bool)
    mask[3, 7] = mask[8, 12] = mask[5, 9] = True
    patch, patch_mask = crop_view(scene, mask=mask)
    np.testing.assert_array_equal(patch, scene[3:9, 7:13])
    assert patch_mask is not None
    np.testing.assert_array_equal(patch_mask, mask[3:9, 7:13])
    assert patch_mask.sum() == 3


def test_crop_box_with_mask(scene: np.ndarray) -> None:
    mask = np.zeros(scene.shape[:2], np.uint8)
    mask[5:7, 6:8] = 255
    patch, patch_mask = crop_view(scene, (4, 4, 6, 6), mask)
    np.testing.assert_array_equal(patch, scene[4:10, 4:10])
    assert patch_mask is not None
    assert patch_mask.dtype == np.bool_
    np.testing.assert_array_equal(patch_mask, mask[4:10, 4:10] > 0)


def test_crop_box_partly_outside_is_clipped(scene: np.ndarray) -> None:
    patch, _ = crop_view(scene, (-5, 15, 10, 10))
    np.testing.assert_array_equal(patch, scene[15:20, 0:5])


def test_crop_box_outside_image(scene: np.ndarray) -> None:
    with pytest.raises(ImageError, match="empty after clipping"):
        crop_view(scene, (40, 5, 10, 10))
    with pytest.raises(ImageError, match="empty after clipping"):
        crop_view(scene, (5, 5, 0, 10))


def test_crop_margin(scene: np.ndarray) -> None:
    patch, _ = crop_view(scene, (10, 8, 10, 4), margin=0.5)  # 5 px left/right, 2 px up/down
    np.testing.assert_array_equal(patch, scene[6:14, 5:25])
    patch, _ = crop_view(scene, (2, 2, 10, 10), margin=1.0)  # clipped at the image border
    np.testing.assert_array_equal(patch, scene[0:20, 0:22])


def test_crop_margin_on_mask_box(scene: np.ndarray) -> None:
    mask = np.zeros(scene.shape[:2], bool)
    mask[8:12, 10:20] = True
    patch, patch_mask = crop_view(scene, mask=mask, margin=0.2)  # 2 px x, 0.8 -> 1 px y
    np.testing.assert_array_equal(patch, scene[7:13, 8:22])
    assert patch_mask is not None
    assert patch_mask.sum() == mask.sum()


def test_crop_bad_margin(scene: np.ndarray) -> None:
    with pytest.raises(ValueError, match="margin"):
        crop_view(scene, (1, 1, 3, 3), margin=-0.1)


def test_crop_mask_shape_mismatch(scene: np.ndarray) -> None:
    with pytest.raises(ValueError, match="does not match"):
        crop_view(scene, mask=np.ones((20, 29), bool))
    with pytest.raises(ValueError, match="does not match"):
        crop_view(scene, (0, 0, 5, 5), np.ones((30, 20), bool))


def test_crop_mask_empty_within_box(scene: np.ndarray) -> None:
    mask = np.zeros(scene.shape[:2], bool)
    mask[15:, 25:] = True
    with pytest.raises(ImageError, match="inside the box"):
        crop_view(scene, (0, 0, 10, 10), mask)


def test_crop_empty_mask_without_box(scene: np.ndarray) -> None:
    with pytest.raises(ImageError, match="empty mask"):
        crop_view(scene, mask=np.zeros(scene.shape[:2], bool))


def test_crop_without_box_or_mask_is_whole_image(scene: np.ndarray) -> None:
    patch, patch_mask = crop_view(scene)
    assert patch_mask is None
    np.testing.assert_array_equal(patch, scene)


# --- image_digest ---------------------------------------------------------------------------


def test_digest_tracks_content_shape_dtype_and_mask() -> None:
    image = _rgb_pattern()
    base = image_digest(image)
    assert len(base) == 64
    assert image_digest(image.copy()) == base
    changed = image.copy()
    changed[0, 0, 0] ^= 1
    assert image_digest(changed) != base
    assert image_digest(image.reshape(8, 6, 3)) != base  # same bytes, other shape
    assert image_digest(image.view(np.int8)) != base  # same bytes, other dtype
    assert image_digest(np.asfortranarray(image)) == base  # memory layout does not matter

    mask = np.zeros(image.shape[:2], bool)
    mask[1:3, 2:5] = True
    with_mask = image_digest(image, mask)
    assert with_mask != base
    assert image_digest(image, mask.astype(np.uint8) * 255) == with_mask  # nonzero = foreground
    other = mask.copy()
    other[0, 0] = True
    assert image_digest(image, other) != with_mask
    assert image_digest(image, np.ones(image.shape[:2], bool)) != base
