"""Letterbox and pillarbox bars: the part of a frame that holds the picture.

A 4:3 camera sent in a 16:9 stream (a video call, a screen recorder, a robot's image topic
resized with padding) arrives with flat bars on two sides. The show rule reads the frame's
border as the scene a held object stands out from, and its edges as where a sleeve runs
out of view; a black bar is neither, so the perceiver works on the picture inside the bars
(``content_box``) and maps what it finds back onto the whole frame (``shift_body``,
``shift_mask``).
"""

from __future__ import annotations

from dataclasses import replace

import cv2
import numpy as np

from teachbot.perception.vision.body import BodyObservation

__all__ = [
    "BAR_DARK",
    "BAR_LEVELS",
    "MAX_BAR",
    "MIN_BAR",
    "content_box",
    "shift_body",
    "shift_mask",
]

#: A bar line: its pixels span at most this many grey levels, and it is within this many
#: levels of the outermost line (JPEG noise on a flat bar stays well inside it; a line of a
#: real scene spans more).
BAR_LEVELS = 12
#: ...and a bar is dark (black, as letterboxing pads; a flat wall, a clean synthetic scene's
#: background or an overexposed ceiling is lighter, and is not taken off).
BAR_DARK = 40
#: A side's flat lines count as a bar from this share of the frame's side (a 1-2 px dark
#: border of a cheap sensor is left alone)...
MIN_BAR = 0.02
#: ...and at most this share is taken off each side (a flat wall is not a bar all the way).
MAX_BAR = 0.34


def _leading_bar(lines: np.ndarray) -> int:
    """How many lines from the start are one flat bar (``lines``: N x M grey levels)."""
    spread = lines.max(axis=1).astype(np.int16) - lines.min(axis=1)
    level = lines.mean(axis=1)
    flat = (spread <= BAR_LEVELS) & (np.abs(level - level[0]) <= BAR_LEVELS)
    flat &= level <= BAR_DARK
    n = int(np.argmin(flat)) if not flat.all() else len(flat)
    limit = int(MAX_BAR * len(lines))
    return n if MIN_BAR * len(lines) <= n <= limit else 0


def content_box(frame: np.ndarray) -> tuple[int, int, int, int]:
    """x0, y0, x1, y1 of the picture inside flat bars (the whole frame when there are none)."""
    height, width = frame.shape[:2]
    edges = (frame[0], frame[-1], frame[:, 0], frame[:, -1])
    if not any(int(e.max()) - int(e.min()) <= BAR_LEVELS and e.mean() <= BAR_DARK for e in edges):
        return 0, 0, width, height  # the usual frame: no outermost line is flat and dark
    grey = cv2.cvtColor(frame, cv2.COLOR_RGB2GRAY)
    height, width = grey.shape
    top = _leading_bar(grey)
    bottom = _leading_bar(grey[::-1])
    left = _leading_bar(grey.T)
    right = _leading_bar(grey.T[::-1])
    if height - top - bottom < 16 or width - left - right < 16:
        return 0, 0, width, height
    return left, top, width - right, height - bottom


def shift_body(body: BodyObservation, x0: int, y0: int, width: int, height: int) -> BodyObservation:
    """A body seen in a crop at (x0, y0), in the whole frame's pixels."""
    if not (x0 or y0 or width != body.width or height != body.height):
        return body
    hands = tuple(
        replace(h, landmarks=h.landmarks + np.array([x0, y0, 0.0])) for h in body.hands
    )  # fmt: skip
    pose = None if body.pose is None else body.pose + np.array([x0, y0, 0.0, 0.0])
    return replace(body, width=width, height=height, hands=hands, pose=pose)


def shift_mask(mask: np.ndarray, x0: int, y0: int, width: int, height: int) -> np.ndarray:
    """A crop's mask placed in the whole frame."""
    if mask.shape == (height, width):
        return mask
    full = np.zeros((height, width), bool)
    full[y0 : y0 + mask.shape[0], x0 : x0 + mask.shape[1]] = mask
    return full
