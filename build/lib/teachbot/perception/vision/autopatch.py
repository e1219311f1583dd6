"""Perception's own object patch for a whole frame: what ``teachbot eval --patches auto`` uses.

The frame goes through the full perception stage: a point or show selects its target; with no
gesture (no person, as in iCub's table-top frames) the best speak-only candidate is the patch;
with nothing found, the whole frame (counted as a fallback). Results are cached by image
content, since the models take ~60 ms per frame.
"""

from __future__ import annotations

import json
import sqlite3
from pathlib import Path

import cv2
import numpy as np

from teachbot.perception.vision.images import image_digest
from teachbot.perception.vision.perceiver import Perceiver

__all__ = ["AUTOPATCH_VERSION", "AutoPatcher"]

#: Bump when the method changes, so that cached patches are recomputed.
AUTOPATCH_VERSION = "3"


class AutoPatcher:
    """frame -> (patch, mask, fell back to the whole frame)."""

    def __init__(self, cache_path: str | Path | None = None) -> None:
        self.cache_path = Path(cache_path) if cache_path is not None else None
        self._perceiver: Perceiver | None = None
        self._db: sqlite3.Connection | None = None

    def setup(self) -> AutoPatcher:
        self._perceiver = Perceiver(video=False).setup()
        if self.cache_path is not None:
            self.cache_path.parent.mkdir(parents=True, exist_ok=True)
            self._db = sqlite3.connect(self.cache_path, timeout=30.0, isolation_level=None)
            self._db.execute(
                "CREATE TABLE IF NOT EXISTS patches (digest TEXT, version TEXT, box TEXT, "
                "mask BLOB, PRIMARY KEY (digest, version))"
            )
        return self

    def close(self) -> None:
        if self._perceiver is not None:
            self._perceiver.close()
            self._perceiver = None
        if self._db is not None:
            self._db.close()
            self._db = None

    def __enter__(self) -> AutoPatcher:
        return self.setup()

    def __exit__(self, *exc: object) -> None:
        self.close()

    def region(self, image: np.ndarray) -> tuple[tuple[int, int, int, int], np.ndarray] | None:
        """(box, full-frame mask) of the object perception selects, or None."""
        if self._perceiver is None:
            raise RuntimeError("AutoPatcher.setup() has not been called")
        digest = image_digest(image)
        if self._db is not None:
            row = self._db.execute(
                "SELECT box, mask FROM patches WHERE digest = ? AND version = ?",
                (digest, AUTOPATCH_VERSION),
            ).fetchone()
            if row is not None:
                box = json.loads(row[0])
                if box is None:
                    return None
                mask = cv2.imdecode(np.frombuffer(row[1], np.uint8), cv2.IMREAD_GRAYSCALE)
                if mask is not None:
                    x, y, w, h = (int(v) for v in box)
                    return (x, y, w, h), mask.astype(bool)
        found = self._find(image)
        if self._db is not None:
            blob = b"" if found is None else cv2.imencode(".png", found[1].astype(np.uint8))[1]
            self._db.execute(
                "INSERT OR REPLACE INTO patches VALUES (?, ?, ?, ?)",
                (
                    digest,
                    AUTOPATCH_VERSION,
                    json.dumps(None if found is None else list(found[0])),
                    bytes(blob),
                ),
            )
        return found

    def _find(self, image: np.ndarray) -> tuple[tuple[int, int, int, int], np.ndarray] | None:
        assert self._perceiver is not None
        result = self._perceiver.process(image)
        if result.target is not None:
            return result.target.box, result.target.mask
        candidates = self._perceiver.candidates(image, result.body)
        if not candidates:
            return None
        return candidates[0].box, candidates[0].mask

    def patch(self, image: np.ndarray) -> tuple[np.ndarray, np.ndarray | None, bool]:
        found = self.region(image)
        if found is None:
            return image, None, True
        (x, y, w, h), mask = found
        return image[y : y + h, x : x + w], mask[y : y + h, x : x + w], False
