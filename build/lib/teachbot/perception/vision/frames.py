"""Frames with timestamps from image files, video files or a camera device."""

from __future__ import annotations

import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from teachbot.perception.vision.body import PerceptionError

__all__ = ["IMAGE_SUFFIXES", "VIDEO_SUFFIXES", "Frame", "is_video", "read_frames"]

IMAGE_SUFFIXES = {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".webp", ".ppm", ".pgm"}
VIDEO_SUFFIXES = {".mp4", ".avi", ".mov", ".mkv", ".webm", ".m4v", ".mpg", ".mpeg"}


@dataclass(frozen=True, eq=False)
class Frame:
    """One RGB frame."""

    image: np.ndarray
    """H x W x 3 uint8 RGB."""
    time: float
    """Seconds since the start of the stream (the file's own clock for videos)."""
    index: int
    """Frame number in the stream."""
    source: str
    """The file or device it came from."""


def is_video(source: str | Path) -> bool:
    text = str(source)
    return text.startswith("camera:") or Path(text).suffix.lower() in VIDEO_SUFFIXES


def read_frames(
    source: str | Path, every: int = 1, max_frames: int | None = None
) -> Iterator[Frame]:
    """Frames of an image, a video file or ``camera:N``; every ``every``-th frame.

    Raises PerceptionError for a missing, empty or unreadable file and for a video without a
    single frame.
    """
    if every < 1:
        raise PerceptionError(f"every must be at least 1, got {every}")
    text = str(source)
    if not is_video(text):
        from teachbot.perception.vision.images import ImageError, load_image

        try:
            image = load_image(text)
        except ImageError as exc:
            raise PerceptionError(str(exc)) from None
        yield Frame(image, 0.0, 0, text)
        return
    import cv2

    if text.startswith("camera:"):
        try:
            device = int(text.split(":", 1)[1])
        except ValueError:
            raise PerceptionError(f"{text}: a camera is camera:N (N a device number)") from None
        capture = cv2.VideoCapture(device)
        live = True
    else:
        path = Path(text)
        if not path.is_file():
            raise PerceptionError(f"{text}: no such video file")
        if path.stat().st_size == 0:
            raise PerceptionError(f"{text}: empty file")
        capture = cv2.VideoCapture(str(path))
        live = False
    if not capture.isOpened():
        raise PerceptionError(f"{text}: cannot open the video")
    fps = capture.get(cv2.CAP_PROP_FPS) or 30.0
    start = time.monotonic()
    index = read = 0
    try:
        while max_frames is None or read < max_frames:
            ok, bgr = capture.read()
            if not ok or bgr is None:
                break
            if index % every == 0:
                stamp = time.monotonic() - start if live else index / fps
                yield Frame(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB), stamp, index, text)
                read += 1
            index += 1
    finally:
        capture.release()
    if index == 0:
        raise PerceptionError(f"{text}: the video has no frames (or none that can be decoded)")
