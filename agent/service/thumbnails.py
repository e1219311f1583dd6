"""Gallery thumbnails: beside a memory file, or in the fleet's database.

The memory keeps descriptors, not pictures; the service keeps one small JPEG per object (the
last view it learned), so the live view can show what the robot knows. The memory stays the
truth: thumbnails of labels it no longer has are dropped.

- A memory file gets a sidecar SQLite file next to it (its folder made if missing). A picture
  is not worth an fsync per teach (~4-8 ms on the agent's critical path, measured in
  docs/embedding.md): the file is ``synchronous=NORMAL``, kept across a kill of the server,
  not necessarily across a power loss.
- A fleet memory (``postgresql://``) keeps them in its own database, table
  ``teachbot.thumbnails``, so every robot shows every object whichever robot learned it.
  Pictures are written after the change they illustrate commits (never in its transaction: a
  teach does not wait on a JPEG); with the server out of reach a picture is simply not kept
  (the object is, once the server answers, learned without one) and reads answer "none".
  The gallery asks the memory whether its server is reachable before each call, and the
  connection is (re)made on a thread of its own (``pg_connection.Dialer``): over a link that
  drops packets silently no thumbnail request waits out a connect timeout.
"""

from __future__ import annotations

import logging
import sqlite3
import time
from collections.abc import Callable, Iterable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any, Protocol

__all__ = [
    "Gallery",
    "ServerThumbnails",
    "ThumbnailStore",
    "Thumbnails",
    "copy_thumbnails",
    "encode_thumbnail",
    "open_thumbnails",
]

log = logging.getLogger(__name__)

#: A picture whose object the fleet no longer knows is dropped after this long (not at once:
#: another robot's rename moves its picture a moment after the rename commits).
ORPHAN_SECONDS = 30.0
_RETRY_SECONDS = 2.0
#: Seconds a call waits for a reconnection under way (the first connection: the connect
#: timeout, at start-up).
_WAIT = 0.25
#: The longer side of a gallery picture, pixels.
THUMB_SIZE = 160


def encode_thumbnail(patch: Any) -> bytes:
    """An RGB patch as a small JPEG (cv2 imported here: the service's light modules stay so)."""
    import cv2

    h, w = patch.shape[:2]
    scale = min(1.0, THUMB_SIZE / max(h, w))
    small = cv2.resize(patch, (max(1, round(w * scale)), max(1, round(h * scale))))
    ok, jpeg = cv2.imencode(".jpg", cv2.cvtColor(small, cv2.COLOR_RGB2BGR))
    if not ok:  # pragma: no cover - OpenCV always encodes a uint8 RGB patch
        raise RuntimeError("cannot encode a thumbnail")
    return bytes(jpeg.tobytes())


class Thumbnails(Protocol):
    """``label -> JPEG``, used from one thread."""

    def put(self, label: str, jpeg: bytes) -> None: ...

    def get(self, label: str) -> bytes | None: ...

    def delete(self, label: str) -> None: ...

    def rename(self, old: str, new: str) -> None: ...

    def keep_only(self, labels: Iterable[str]) -> None: ...

    def labels(self) -> list[str]: ...

    def close(self) -> None: ...


def open_thumbnails(memory: Path | str, strict: bool = False) -> Thumbnails:
    """The thumbnails of the memory at ``memory`` (a file, or a fleet memory's URL);
    ``strict``: a fleet memory's server errors raise (``memory copy``) instead of being
    logged and answered as "no picture" (the service: a picture is never worth an error)."""
    if isinstance(memory, Path):
        return ThumbnailStore(ThumbnailStore.path_for(memory))
    return ServerThumbnails(memory, strict=strict)


def copy_thumbnails(source: Path | str, target: Path | str, labels: Iterable[str]) -> int:
    """The pictures of ``labels`` from one memory's thumbnails to another's, file or server
    either way (``memory copy``, after the objects are copied); returns how many. A memory
    file with no thumbnails beside it has none to give (no file is made for it)."""
    if isinstance(source, Path) and not ThumbnailStore.path_for(source).is_file():
        return 0
    wanted = list(labels)
    src = open_thumbnails(source, strict=True)
    try:
        found = [label for label in src.labels() if label in set(wanted)]
        if not found:
            return 0
        dst = open_thumbnails(target, strict=True)
        try:
            for label in found:
                jpeg = src.get(label)
                if jpeg is not None:
                    dst.put(label, jpeg)
        finally:
            dst.close()
    finally:
        src.close()
    return len(found)


class Gallery:
    """The service's thumbnails on a thread of their own (the store's connection lives there,
    and JPEG encoding and writes stay off the agent's thread). Until :meth:`open` (a memory
    in RAM only) it keeps nothing."""

    def __init__(self) -> None:
        self._pool = ThreadPoolExecutor(1, thread_name_prefix="teachbot-thumbs")
        self._store: Thumbnails | None = None
        self._reachable: Callable[[], bool] = lambda: True

    def open(
        self, memory: Path | str, labels: list[str], reachable: Callable[[], bool] | None = None
    ) -> None:
        """``reachable``: whether the memory's server answers now (a fleet memory's
        ``online``); while it does not, pictures are neither read nor written."""
        if reachable is not None:
            self._reachable = reachable
        self._pool.submit(self._open, memory, labels).result()

    def _open(self, memory: Path | str, labels: list[str]) -> None:
        self._store = open_thumbnails(memory)  # beside the file, or in the fleet's database
        self._store.keep_only(labels)

    def put(self, label: str, patch: Any) -> None:
        """Queue the picture of what ``label`` was just learned from."""
        if self._store is not None:
            self._pool.submit(self._put, label, patch)

    def _usable(self) -> Thumbnails | None:
        """The store, or None while the memory's server is out of reach (its connection is
        let go: it went down with the memory's)."""
        if self._store is None:
            return None
        if not self._reachable():
            offline = getattr(self._store, "offline", None)
            if callable(offline):
                offline()
            return None
        return self._store

    def _put(self, label: str, patch: Any) -> None:
        if (store := self._usable()) is not None:
            store.put(label, encode_thumbnail(patch))

    def op(self, name: str, *args: Any) -> None:
        """Queue a store call (``delete``, ``rename``, ``keep_only``) after those before."""
        if self._store is not None:
            self._pool.submit(self._op, name, args)

    def _op(self, name: str, args: tuple[Any, ...]) -> None:
        if (store := self._usable()) is not None:
            getattr(store, name)(*args)

    def get(self, label: str) -> bytes | None:
        """The picture, after every write queued before (None: none kept)."""
        return self._pool.submit(self._get, label).result()

    def _get(self, label: str) -> bytes | None:
        store = self._usable()
        return None if store is None else store.get(label)

    def close(self) -> None:
        try:
            self._pool.submit(self._close).result()
        except RuntimeError:  # closed already
            return
        self._pool.shutdown(wait=True)

    def _close(self) -> None:
        if self._store is not None:
            self._store.close()
            self._store = None


class ThumbnailStore:
    """``label -> JPEG`` in one small SQLite file (used from one thread)."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)  # a fresh robot has no data folder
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

    def labels(self) -> list[str]:
        """The labels that have a picture."""
        return [label for (label,) in self._db.execute("SELECT label FROM thumbnails")]

    def keep_only(self, labels: Iterable[str]) -> None:
        keep = set(labels)
        rows = self._db.execute("SELECT label FROM thumbnails").fetchall()
        gone = [(label,) for (label,) in rows if label not in keep]
        if gone:
            self._db.executemany("DELETE FROM thumbnails WHERE label = ?", gone)

    def close(self) -> None:
        self._db.close()


class ServerThumbnails:
    """``label -> JPEG`` in the fleet memory's database (its own connection, one thread)."""

    _TABLE = (
        "CREATE TABLE IF NOT EXISTS teachbot.thumbnails (label text PRIMARY KEY, "
        "jpeg bytea NOT NULL, updated double precision NOT NULL)"
    )

    def __init__(self, url: str, connect_timeout: float = 3.0, strict: bool = False) -> None:
        """``strict``: errors raise (a ``MemoryStoreError``) instead of being logged."""
        from teachbot.memory.pg_connection import Dialer

        self.url = url
        self.connect_timeout = connect_timeout
        self.strict = strict
        self._conn: Any = None
        self._connected_once = False
        self._dialer = Dialer(self._dial, _RETRY_SECONDS)

    def _dial(self) -> Any:
        from teachbot.memory.postgres import PostgresMemory

        conn = PostgresMemory._connect(self.url, self.connect_timeout)
        try:
            conn.execute(self._TABLE)
        except BaseException:
            conn.close()
            raise
        return conn

    def _db(self) -> Any:
        """The connection; when there is none, what a background attempt made (one is
        started at most every few seconds), or None at once while it is under way."""
        if self._conn is not None and not self._conn.closed:
            return self._conn
        wait = _WAIT if self._connected_once else self.connect_timeout + 1.0
        made = self._dialer.take(wait)
        if made is None and self.strict:
            made = TimeoutError(f"no connection within {wait:.0f} s")
        if made is None:
            return None
        if isinstance(made, BaseException):
            if self.strict:
                from teachbot.memory.persistence import MemoryStoreError

                raise MemoryStoreError(f"thumbnails: {made}") from None
            log.warning("thumbnails: %s", str(made).strip().splitlines()[0] if str(made) else made)
            return None
        self._conn, self._connected_once = made, True
        return made

    def offline(self) -> None:
        """Let the connection go (the memory found its server out of reach)."""
        if self._conn is not None:
            try:
                self._conn.close()
            except Exception:  # a broken socket may fail to close; it is gone anyway
                log.debug("closing the thumbnails connection failed", exc_info=True)
            self._conn = None

    def _run(self, query: str, args: tuple[Any, ...] = ()) -> Any:
        conn = self._db()
        if conn is None:
            return None
        try:
            return conn.execute(query, args)
        except Exception as exc:
            if self.strict:
                from teachbot.memory.persistence import MemoryStoreError

                raise MemoryStoreError(f"thumbnails: {exc}") from None
            log.warning("thumbnails: %s", str(exc).strip().splitlines()[0] if str(exc) else exc)
            try:
                conn.close()
            finally:
                self._conn = None
            return None

    def put(self, label: str, jpeg: bytes) -> None:
        self._run(
            "INSERT INTO teachbot.thumbnails VALUES (%s, %b, %s) ON CONFLICT (label) DO UPDATE "
            "SET jpeg = EXCLUDED.jpeg, updated = EXCLUDED.updated",
            (label, jpeg, time.time()),
        )

    def get(self, label: str) -> bytes | None:
        cursor = self._run("SELECT jpeg FROM teachbot.thumbnails WHERE label = %s", (label,))
        row = None if cursor is None else cursor.fetchone()
        return None if row is None else bytes(row[0])

    def delete(self, label: str) -> None:
        self._run("DELETE FROM teachbot.thumbnails WHERE label = %s", (label,))

    def rename(self, old: str, new: str) -> None:
        """A renamed object keeps its picture (joining a known one: the newer picture)."""
        self._run(
            "WITH moved AS (DELETE FROM teachbot.thumbnails WHERE label = %s RETURNING jpeg) "
            "INSERT INTO teachbot.thumbnails SELECT %s, jpeg, %s FROM moved "
            "ON CONFLICT (label) DO UPDATE SET jpeg = EXCLUDED.jpeg, updated = EXCLUDED.updated",
            (old, new, time.time()),
        )

    def labels(self) -> list[str]:
        """The labels that have a picture."""
        cursor = self._run("SELECT label FROM teachbot.thumbnails")
        return [] if cursor is None else [label for (label,) in cursor.fetchall()]

    def keep_only(self, labels: Iterable[str]) -> None:
        """Drop the pictures of objects the fleet no longer knows (the server's labels are
        the truth, not this robot's listing: another robot may have just learned one)."""
        self._run(
            "DELETE FROM teachbot.thumbnails t WHERE t.updated < %s AND NOT EXISTS "
            "(SELECT 1 FROM teachbot.labels l WHERE l.label = t.label)",
            (time.time() - ORPHAN_SECONDS,),
        )

    def close(self) -> None:
        self._dialer.close()
        self.offline()
