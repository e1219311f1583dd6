"""Frame sources for a session: a camera device (or a video file played as one), a video file.

The camera is read in a thread that keeps only the latest frame, so a slow loop drops frames
instead of queueing them.
"""

from __future__ import annotations

import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np

from teachbot.common import TeachbotError

__all__ = [
    "CAMERA_READ_LAG",
    "CameraError",
    "CameraSource",
    "camera_target",
    "open_camera",
    "video_frames",
]

#: How much older than "now" a camera frame not yet polled can be (one read at 30 fps).
CAMERA_READ_LAG = 0.05


class CameraError(TeachbotError, RuntimeError):
    """No usable camera (the message names what to configure)."""


def camera_target(camera: int | str) -> int | str:
    """``session.camera`` as cv2.VideoCapture wants it: 0, ``camera:2``, ``"2"`` -> an index,
    anything else a path (a device node or a video file played as a camera)."""
    if isinstance(camera, int):
        return camera
    text = camera.strip()
    if text.startswith("camera:"):
        text = text.split(":", 1)[1]
        if not text.isdigit():
            raise CameraError(f"session.camera: {camera!r}: a camera is camera:N (N a number)")
    return int(text) if text.isdigit() else text


class CameraSource:
    """cv2.VideoCapture read in a thread that keeps only the latest frame: the session takes
    the newest one when it is ready, so frames are dropped, never queued."""

    def __init__(
        self,
        camera: int | str = 0,
        clock: Callable[[], float] = time.monotonic,
        opened: tuple[Any, float] | None = None,
    ) -> None:
        """``opened``: what :func:`open_camera` returned, when the caller checked the camera
        before starting anything else."""
        self.camera = camera
        self.clock = clock
        self.captured = 0
        self._opened = opened
        self._capture: Any = None
        self._latest: tuple[float, np.ndarray] | None = None
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._ended = False
        self._pace = 0.0

    def start(self) -> None:
        self._capture, self._pace = self._opened or open_camera(self.camera)
        self._opened = None
        self._thread = threading.Thread(target=self._run, name="teachbot-camera", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        import cv2

        while not self._stop.is_set():
            ok, bgr = self._capture.read()
            stamp = self.clock()
            if not ok or bgr is None:
                self._ended = True
                return
            rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
            with self._lock:
                self._latest = (stamp, rgb)
                self.captured += 1
            if self._pace:
                time.sleep(self._pace)  # a video file played as a camera: at its own rate

    def poll(self) -> list[tuple[float, np.ndarray]]:
        with self._lock:
            latest, self._latest = self._latest, None
        return [latest] if latest is not None else []

    def horizon(self) -> float:
        # Frames are stamped when read, so a later frame is at most one read (~33 ms) older
        # than now; a larger margin would hold every utterance back by it.
        return float("inf") if self.finished() else self.clock() - CAMERA_READ_LAG

    def finished(self) -> bool:
        return self._ended and self._latest is None

    def close(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(2.0)
            self._thread = None
        if self._opened is not None:
            self._opened[0].release()
            self._opened = None
        if self._capture is not None:
            self._capture.release()
            self._capture = None


def open_camera(camera: int | str) -> tuple[Any, float]:
    """An opened cv2.VideoCapture and the pause between reads (0 for a device, 1/fps for a
    video file standing in for one), or CameraError naming what to configure."""
    import cv2

    target = camera_target(camera)
    hint = "set session.camera in the config, or run with --no-camera"
    if isinstance(target, int) and sys.platform.startswith("linux"):
        if not Path(f"/dev/video{target}").exists():
            raise CameraError(f"no camera: /dev/video{target} does not exist ({hint})")
    elif isinstance(target, str) and not Path(target).exists():
        raise CameraError(f"no camera: {target} does not exist ({hint})")
    level = cv2.utils.logging.getLogLevel()
    cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_SILENT)
    try:
        capture = cv2.VideoCapture(target)
        opened = capture.isOpened()
    finally:
        cv2.utils.logging.setLogLevel(level)
    if not opened:
        capture.release()
        raise CameraError(f"no camera: OpenCV cannot open camera {camera!r} ({hint})")
    pace = 0.0
    if isinstance(target, str) and not target.startswith("/dev/"):
        fps = capture.get(cv2.CAP_PROP_FPS) or 30.0
        pace = 1.0 / fps
    return capture, pace


def video_frames(path: str | Path, start: float = 0.0) -> Iterator[tuple[float, np.ndarray]]:
    """A video file's RGB frames on its own clock
    (``teachbot.perception.vision.frames.read_frames``)."""
    from teachbot.perception.vision.frames import read_frames

    for frame in read_frames(path):
        yield start + frame.time, frame.image
