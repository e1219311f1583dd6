"""Gallery thumbnails beside the memory file.

The memory keeps descriptors, not pictures; the service keeps one small JPEG per object (the
last view it learned) in a sidecar SQLite file next to it, so the live view can show what the
robot knows. The memory stays the truth: thumbnails of labels it no longer has are dropped. A
picture is not worth an fsync per teach (~4-8 ms on the agent's critical path, measured in
docs/embedding.md): the file is ``synchronous=NORMAL``, kept across a kill of the server, not
necessarily across a power loss.
"""

from __future__ import annotations

import sqlite3
import time
from collections.abc import Iterable
from pathlib import Path

__all__ = ["ThumbnailStore"]


class ThumbnailStore:
    """``label -> JPEG`` in one small SQLite file (used from one thread)."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self._db = sqlite3.connect(self.path, isolation_level=None, timeout=10.0)
        self._db.execute("PRAGMA journal_mode=WAL")
        self._db.execute("PRAGMA synchronous=NORMAL")
        self._db.execute(
            "CREATE TABLE IF NOT EXISTS thumbnails "
            "(label TEXT PRIMARY KEY, jpeg BLOB NOT NULL, updated REAL NOT NULL)"
        )

    @staticmethod
    def path_for(memory_path: Path) -> Path:
        """``memory.sqlite`` -> ``memory.sqlite.thumbnails``."""
        return memory_path.with_name(memory_path.name + ".thumbnails")

    def put(self, label: str, jpeg: bytes) -> None:
        self._db.execute(
            "INSERT OR REPLACE INTO thumbnails VALUES (?, ?, ?)", (label, jpeg, time.time())
        )

    def get(self, label: str) -> bytes | None:
        row = self._db.execute("SELECT jpeg FROM thumbnails WHERE label = ?", (label,)).fetchone()
        return None if row is None else bytes(row[0])

    def delete(self, label: str) -> None:
        self._db.execute("DELETE FROM thumbnails WHERE label = ?", (label,))

    def rename(self, old: str, new: str) -> None:
        """A renamed object keeps its picture (joining a known one: the newer picture)."""
        if self.get(old) is None:
            return
        self._db.execute("DELETE FROM thumbnails WHERE label = ?", (new,))
        self._db.execute("UPDATE thumbnails SET label = ? WHERE label = ?", (new, old))

    def keep_only(self, labels: Iterable[str]) -> None:
        keep = set(labels)
        rows = self._db.execute("SELECT label FROM thumbnails").fetchall()
        gone = [(label,) for (label,) in rows if label not in keep]
        if gone:
            self._db.executemany("DELETE FROM thumbnails WHERE label = ?", gone)

    def close(self) -> None:
        self._db.close()
