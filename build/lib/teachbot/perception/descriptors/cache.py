"""The descriptor cache: vectors keyed by engine configuration and image content, in SQLite."""

from __future__ import annotations

import contextlib
import os
import sqlite3
from collections.abc import Iterator, Sequence
from pathlib import Path
from types import TracebackType
from typing import Any

import numpy as np

from teachbot.common import TeachbotError
from teachbot.perception.descriptors.base import Descriptor, _masks_for, validate_vector
from teachbot.perception.descriptors.fused import FusedDescriptor
from teachbot.perception.vision.images import image_digest

_CACHE_FORMAT = "teachbot-descriptor-cache"
_CACHE_VERSION = "1"


class DescriptorCacheError(TeachbotError, RuntimeError):
    """The cache file cannot be used (corrupt, foreign, unwritable); the message names it."""


class DescriptorCache:
    """Vectors keyed by (descriptor.config_key(), image_digest(image, mask)) in SQLite.

    Describing a dataset with the CNN takes minutes; the cache makes reruns (benchmarks,
    parameter sweeps) take seconds. Meant for one process at a time.
    """

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        self._conn: sqlite3.Connection | None = None
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise DescriptorCacheError(
                f"{self.path}: cannot create the cache folder ({exc})"
            ) from exc
        try:
            with self._errors("cannot open"):
                self._conn = sqlite3.connect(self.path, timeout=30.0, isolation_level=None)
                self._init_schema(self._conn)
        except BaseException:
            self.close()
            raise

    @contextlib.contextmanager
    def _errors(self, doing: str) -> Iterator[None]:
        """sqlite3 errors re-raised with the file's path, which sqlite3 never mentions."""
        try:
            yield
        except sqlite3.Error as exc:
            raise DescriptorCacheError(
                f"{self.path}: {doing} the descriptor cache ({exc}); "
                "if the file is corrupt or not a teachbot cache, delete it or choose another path"
            ) from exc

    def _init_schema(self, conn: sqlite3.Connection) -> None:
        tables = {
            row[0] for row in conn.execute("SELECT name FROM sqlite_master WHERE type = 'table'")
        }
        if tables and "teachbot_meta" not in tables:
            raise DescriptorCacheError(
                f"{self.path}: an SQLite file but not a teachbot descriptor cache "
                f"(tables: {', '.join(sorted(tables))}); refusing to touch it"
            )
        if tables:
            meta = dict(conn.execute("SELECT key, value FROM teachbot_meta").fetchall())
            if meta.get("format") != _CACHE_FORMAT or meta.get("version") != _CACHE_VERSION:
                raise DescriptorCacheError(
                    f"{self.path}: unknown descriptor cache format {meta.get('format')!r} "
                    f"version {meta.get('version')!r} (expected {_CACHE_FORMAT} "
                    f"{_CACHE_VERSION})"
                )
        conn.execute("PRAGMA journal_mode=WAL")
        conn.execute("PRAGMA synchronous=NORMAL")
        if not tables:
            conn.execute("BEGIN IMMEDIATE")
            try:
                conn.execute(
                    "CREATE TABLE IF NOT EXISTS teachbot_meta "
                    "(key TEXT PRIMARY KEY, value TEXT NOT NULL)"
                )
                conn.executemany(
                    "INSERT OR REPLACE INTO teachbot_meta VALUES (?, ?)",
                    [("format", _CACHE_FORMAT), ("version", _CACHE_VERSION)],
                )
                conn.execute(
                    "CREATE TABLE IF NOT EXISTS vectors (config TEXT NOT NULL, "
                    "digest TEXT NOT NULL, dim INTEGER NOT NULL, data BLOB NOT NULL, "
                    "PRIMARY KEY (config, digest)) WITHOUT ROWID"
                )
            except BaseException:
                conn.execute("ROLLBACK")
                raise
            conn.execute("COMMIT")

    def _connection(self) -> sqlite3.Connection:
        if self._conn is None:
            raise DescriptorCacheError(f"{self.path}: the descriptor cache is closed")
        return self._conn

    def get(self, key_desc: str, digest: str) -> np.ndarray | None:
        """The stored vector, or None on a miss."""
        conn = self._connection()
        with self._errors("cannot read"):
            row = conn.execute(
                "SELECT dim, data FROM vectors WHERE config = ? AND digest = ?", (key_desc, digest)
            ).fetchone()
        if row is None:
            return None
        dim, data = int(row[0]), bytes(row[1])
        if dim <= 0 or len(data) != 4 * dim:
            raise DescriptorCacheError(
                f"{self.path}: corrupt entry for {key_desc} / {digest[:12]}: "
                f"{len(data)} bytes for dim {dim}"
            )
        return np.frombuffer(data, dtype="<f4").astype(np.float32)

    def _rows(self, key_desc: str, digest: str, vector: Any) -> tuple[str, str, int, bytes]:
        v = validate_vector(vector)
        return key_desc, digest, int(v.shape[0]), v.astype("<f4").tobytes()

    def put(self, key_desc: str, digest: str, vector: np.ndarray) -> None:
        """Store (or replace) one vector."""
        row = self._rows(key_desc, digest, vector)
        conn = self._connection()
        with self._errors("cannot write"):
            conn.execute("INSERT OR REPLACE INTO vectors VALUES (?, ?, ?, ?)", row)

    def describe(
        self, descriptor: Descriptor, image: np.ndarray, mask: np.ndarray | None = None
    ) -> np.ndarray:
        """descriptor.describe(image, mask), computed only if not cached."""
        return self.describe_batch(descriptor, [image], [mask])[0]

    def describe_batch(
        self,
        descriptor: Descriptor,
        images: Sequence[np.ndarray],
        masks: Sequence[np.ndarray | None] | None = None,
    ) -> np.ndarray:
        """N x dim vectors; only the misses go through descriptor.describe_batch (once each).

        A fused descriptor is cached part by part, so it reuses the vectors its parts
        already have here.
        """
        slots = _masks_for(images, masks)
        if isinstance(descriptor, FusedDescriptor):
            return descriptor.combine(
                [self.describe_batch(part, images, slots) for part in descriptor.parts]
            )
        key = descriptor.config_key()
        dim = descriptor.dim
        out = np.empty((len(images), dim), dtype=np.float32)
        missing: dict[str, list[int]] = {}
        for i, (image, mask) in enumerate(zip(images, slots, strict=True)):
            digest = image_digest(image, mask)
            if digest in missing:
                missing[digest].append(i)
                continue
            hit = self.get(key, digest)
            if hit is not None and hit.shape == (dim,):
                out[i] = hit
            else:  # a miss, or an entry of another length: recompute and overwrite
                missing[digest] = [i]
        if not missing:
            return out
        firsts = [indices[0] for indices in missing.values()]
        computed = np.asarray(
            descriptor.describe_batch([images[i] for i in firsts], [slots[i] for i in firsts])
        )
        if computed.shape != (len(firsts), dim):
            raise ValueError(
                f"{descriptor.name}.describe_batch returned shape {computed.shape}, "
                f"expected {(len(firsts), dim)}"
            )
        rows = [self._rows(key, digest, vec) for digest, vec in zip(missing, computed, strict=True)]
        conn = self._connection()
        with self._errors("cannot write"):
            conn.execute("BEGIN IMMEDIATE")
            try:
                conn.executemany("INSERT OR REPLACE INTO vectors VALUES (?, ?, ?, ?)", rows)
            except BaseException:
                conn.execute("ROLLBACK")
                raise
            conn.execute("COMMIT")
        for indices, vec in zip(missing.values(), computed, strict=True):
            out[indices] = vec
        return out

    def __len__(self) -> int:
        conn = self._connection()
        with self._errors("cannot read"):
            return int(conn.execute("SELECT COUNT(*) FROM vectors").fetchone()[0])

    def close(self) -> None:
        """Idempotent, so both a with-block and an explicit close are safe."""
        if self._conn is not None:
            conn, self._conn = self._conn, None
            with contextlib.suppress(sqlite3.Error):
                conn.close()

    def __enter__(self) -> DescriptorCache:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"DescriptorCache({str(self.path)!r})"
