"""The persistent object memory: a learner whose every change is one SQLite transaction.

The file is the truth. A learn, forget, relabel or import writes the labels it touched,
the learner's global state and one event row in a single transaction (WAL journal,
``synchronous=FULL``), so a crash at any instant leaves either the state before or the
state after. If writing fails, the in-memory learner is reloaded from the file.

Schema (version 1)::

    meta(key PRIMARY KEY, value)         schema_version, learner, params (JSON),
                                         descriptor, dim (-1 until the first view), created
    labels(label PRIMARY KEY, state BLOB, n_vectors, updated)   one learner state per label
    global_state(id = 0, state BLOB)     counters, random state, open-set calibration
    events(seq PRIMARY KEY AUTOINCREMENT, time, op, label, detail)   the audit trail
"""

from __future__ import annotations

import json
import os
import sqlite3
import time
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from memory.base import (
    LabelError,
    LearnerStats,
    MemoryInputError,
    ObjectLearner,
    Recognition,
    check_label,
    check_vector,
    pack_state,
    read_portable,
    unpack_state,
)
from memory.learners import LEARNERS, make_learner

__all__ = [
    "SCHEMA_VERSION",
    "Checkpoint",
    "MemoryEvent",
    "MemoryStore",
    "MemoryStoreError",
    "default_memory_path",
]

SCHEMA_VERSION = 1

_SCHEMA = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE labels (
    label TEXT PRIMARY KEY, state BLOB NOT NULL, n_vectors INTEGER NOT NULL, updated REAL NOT NULL
);
CREATE TABLE global_state (id INTEGER PRIMARY KEY CHECK (id = 0), state BLOB NOT NULL);
CREATE TABLE events (
    seq INTEGER PRIMARY KEY AUTOINCREMENT, time REAL NOT NULL, op TEXT NOT NULL,
    label TEXT, detail TEXT NOT NULL
);
"""


class MemoryStoreError(MemoryInputError):
    """The memory file cannot be used as asked; the file is left as it was."""


@dataclass(frozen=True)
class MemoryEvent:
    """One committed change, as the audit trail keeps it."""

    seq: int
    """Commit number, increasing."""
    time: float
    """Unix time of the commit."""
    op: str
    """learn, forget, relabel or import."""
    label: str | None
    """The label it touched (relabel: the new name)."""
    detail: dict[str, Any]
    """Op-specific facts: vectors kept after a learn, the old name of a relabel, ..."""


@dataclass(frozen=True, eq=False)
class Checkpoint:
    """One label's state before a teach, so the teach can be taken back."""

    label: str
    """The label about to be taught."""
    label_state: dict[str, np.ndarray] | None
    """Its stored state then (None: the label did not exist)."""
    global_state: dict[str, np.ndarray]
    """The learner's shared state then (counts, calibration, covariance)."""
    last_seq: int
    """The newest event then; a rollback is refused if anything but these learns followed."""


def _copy_state(state: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
    return {key: np.array(value, copy=True) for key, value in state.items()}


def default_memory_path() -> Path:
    """``$XDG_DATA_HOME/teachbot/memory.sqlite`` (``~/.local/share`` by default)."""
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "teachbot" / "memory.sqlite"


class MemoryStore:
    """An object learner persisted in one SQLite file; same API as the learner.

    ``MemoryStore.open`` creates the file on first use. ``descriptor`` names what the
    vectors are (``hcrgb``, ``cnn``, ...); opening a file made for another descriptor,
    dimension or learner is refused rather than mixing incomparable vectors.
    """

    def __init__(
        self,
        path: Path,
        connection: sqlite3.Connection | None,
        learner: ObjectLearner,
        learner_name: str,
        descriptor: str | None,
        read_only: bool,
    ) -> None:
        self.path = path
        self._db = connection
        self.learner = learner
        self.learner_name = learner_name
        self.descriptor = descriptor
        self.read_only = read_only
        self._data_version = (
            -1
            if connection is None
            else int(connection.execute("PRAGMA data_version").fetchone()[0])
        )

    # -- opening ------------------------------------------------------------------------

    @classmethod
    def open(
        cls,
        path: str | os.PathLike[str],
        *,
        learner: str | None = None,
        params: dict[str, Any] | None = None,
        descriptor: str | None = None,
        dim: int | None = None,
        read_only: bool = False,
        synchronous: str = "FULL",
    ) -> MemoryStore:
        """Open (or create) the memory at ``path``.

        ``learner`` and ``params`` are used only when the file is created; for an existing
        file a differing ``learner``, ``descriptor`` or ``dim`` is an error. ``read_only``
        never creates or writes: a missing file reads as an empty memory.
        """
        target = Path(path).expanduser()
        if synchronous not in ("FULL", "NORMAL", "EXTRA"):
            raise ValueError(f"synchronous must be FULL, NORMAL or EXTRA, got {synchronous!r}")
        if learner is not None and learner not in LEARNERS:
            raise ValueError(f"unknown learner {learner!r}; choose one of {', '.join(LEARNERS)}")
        if target.is_dir():
            raise MemoryStoreError(f"{target}: is a folder, not a memory file")
        name = learner or "incremental"
        fresh = make_learner(name, **(params or {}))  # bad settings fail before any file exists
        if read_only and not target.exists():
            return cls(target, None, fresh, name, descriptor, True)
        created = not target.exists() or target.stat().st_size == 0
        if not read_only:
            target.parent.mkdir(parents=True, exist_ok=True)
        try:
            if read_only:
                db = sqlite3.connect(f"file:{target}?mode=ro", uri=True, isolation_level=None)
            else:
                db = sqlite3.connect(target, isolation_level=None, timeout=10.0)
            tables = {row[0] for row in db.execute("SELECT name FROM sqlite_master")}
        except sqlite3.DatabaseError as exc:
            raise MemoryStoreError(f"{target}: not a teachbot memory ({exc})") from None
        try:
            if not tables and not read_only:
                cls._create(
                    db, learner or "incremental", params or {}, descriptor, dim, synchronous
                )
            elif "meta" not in tables:
                raise MemoryStoreError(
                    f"{target}: an SQLite file, but not a teachbot memory (no meta table)"
                )
            elif not read_only:
                db.execute("PRAGMA journal_mode=WAL")
                db.execute(f"PRAGMA synchronous={synchronous}")
            store = cls._load(target, db, read_only)
        except MemoryStoreError:
            db.close()
            raise
        except (sqlite3.DatabaseError, KeyError, ValueError, TypeError) as exc:
            db.close()
            if created and not read_only:
                for leftover in (target, Path(f"{target}-wal"), Path(f"{target}-shm")):
                    leftover.unlink(missing_ok=True)
                raise MemoryStoreError(f"{target}: cannot create the memory ({exc})") from None
            raise MemoryStoreError(f"{target}: damaged teachbot memory ({exc})") from None
        if learner is not None and learner != store.learner_name:
            store.close()
            raise MemoryStoreError(
                f"{target}: holds a {store.learner_name!r} memory, not {learner!r}"
            )
        if descriptor is not None and store.descriptor not in (None, descriptor):
            store.close()
            raise MemoryStoreError(
                f"{target}: made with descriptor {store.descriptor!r}, not {descriptor!r}"
            )
        if dim is not None and store.learner.dim not in (None, dim):
            store.close()
            raise MemoryStoreError(
                f"{target}: holds vectors of length {store.learner.dim}, not {dim}"
            )
        return store

    @staticmethod
    def _create(
        db: sqlite3.Connection,
        learner_name: str,
        params: dict[str, Any],
        descriptor: str | None,
        dim: int | None,
        synchronous: str,
    ) -> None:
        learner = make_learner(learner_name, **params)
        if dim is not None:
            learner.dim = dim
        db.execute("PRAGMA journal_mode=WAL")
        db.execute(f"PRAGMA synchronous={synchronous}")
        db.execute("BEGIN IMMEDIATE")
        for statement in _SCHEMA.strip().split(";"):
            if statement.strip():
                db.execute(statement)
        meta = {
            "schema_version": str(SCHEMA_VERSION),
            "learner": learner_name,
            "params": json.dumps(learner.params()),
            "descriptor": descriptor or "",
            "created": str(time.time()),
        }
        db.executemany("INSERT INTO meta VALUES (?, ?)", meta.items())
        db.execute("INSERT INTO global_state VALUES (0, ?)", (pack_state(learner.global_state()),))
        db.execute("COMMIT")

    @classmethod
    def _load(cls, path: Path, db: sqlite3.Connection, read_only: bool) -> MemoryStore:
        meta = dict(db.execute("SELECT key, value FROM meta").fetchall())
        version = int(meta["schema_version"])
        if version != SCHEMA_VERSION:
            raise MemoryStoreError(
                f"{path}: memory schema version {version}; this teachbot reads {SCHEMA_VERSION}"
            )
        learner = make_learner(meta["learner"], **json.loads(meta["params"]))
        (global_blob,) = db.execute("SELECT state FROM global_state WHERE id = 0").fetchone()
        learner.set_global_state(unpack_state(global_blob))
        for label, blob in db.execute("SELECT label, state FROM labels ORDER BY label"):
            learner.set_label_state(label, unpack_state(blob))
        return cls(path, db, learner, meta["learner"], meta["descriptor"] or None, read_only)

    def _reload(self) -> None:
        if self._db is not None:
            fresh = self._load(self.path, self._db, self.read_only)
            self.learner, self.descriptor = fresh.learner, fresh.descriptor

    # -- transactions -------------------------------------------------------------------

    def _writable(self) -> sqlite3.Connection:
        if self._db is None or self.read_only:
            raise MemoryStoreError(f"{self.path}: opened read-only")
        return self._db

    @contextmanager
    def _transaction(self) -> Iterator[sqlite3.Connection]:
        """One write transaction; on failure the learner is reloaded from the file."""
        db = self._writable()
        try:
            db.execute("BEGIN IMMEDIATE")
            version = int(db.execute("PRAGMA data_version").fetchone()[0])
            if version != self._data_version:  # another process committed since we read
                self._reload()
                self._data_version = version
            yield db
            db.execute("COMMIT")
        except BaseException as exc:
            if db.in_transaction:
                db.execute("ROLLBACK")
            self._reload()
            if isinstance(exc, sqlite3.Error):
                raise MemoryStoreError(
                    f"{self.path}: write failed ({exc}); nothing changed"
                ) from None
            raise

    def _write_label(self, db: sqlite3.Connection, label: str) -> None:
        state = self.learner.label_state(label)
        size = self.learner.stats().per_label[label]
        db.execute(
            "INSERT OR REPLACE INTO labels VALUES (?, ?, ?, ?)",
            (label, pack_state(state), size, time.time()),
        )

    def _write_global(self, db: sqlite3.Connection) -> None:
        db.execute(
            "UPDATE global_state SET state = ? WHERE id = 0",
            (pack_state(self.learner.global_state()),),
        )

    @staticmethod
    def _event(db: sqlite3.Connection, op: str, label: str | None, **detail: Any) -> int:
        cursor = db.execute(
            "INSERT INTO events (time, op, label, detail) VALUES (?, ?, ?, ?)",
            (time.time(), op, label, json.dumps(detail)),
        )
        return int(cursor.lastrowid or 0)

    # -- the learner's API, persisted ---------------------------------------------------

    @property
    def dim(self) -> int | None:
        return self.learner.dim

    def learn_one(self, x: np.ndarray, label: str) -> int:
        """Learn one view and commit it; returns the event's sequence number."""
        self._writable()
        vector = check_vector(x, self.learner.dim)
        label = check_label(label)
        with self._transaction() as db:
            self.learner.learn_one(vector, label)
            self._write_label(db, label)
            self._write_global(db)
            seq = self._event(db, "learn", label, n_vectors=self.learner.stats().per_label[label])
        return seq

    def forget(self, label: str) -> int:
        label = check_label(label)
        if label not in self.learner.labels():
            raise LabelError(f"unknown label {label!r} (known: {', '.join(self.labels()[:10])})")
        with self._transaction() as db:
            self.learner.forget(label)
            db.execute("DELETE FROM labels WHERE label = ?", (label,))
            self._write_global(db)
            seq = self._event(db, "forget", label)
        return seq

    def relabel(self, old: str, new: str) -> int:
        old, new = check_label(old), check_label(new)
        if old not in self.learner.labels():
            raise LabelError(f"unknown label {old!r} (known: {', '.join(self.labels()[:10])})")
        with self._transaction() as db:
            self.learner.relabel(old, new)
            if old != new:
                db.execute("DELETE FROM labels WHERE label = ?", (old,))
                self._write_label(db, new)
            self._write_global(db)
            seq = self._event(db, "relabel", new, old=old)
        return seq

    def checkpoint(self, label: str) -> Checkpoint:
        """Remember ``label``'s state now, so that the learns that follow can be taken back
        ("no, it's a pear" right after "this is an apple")."""
        label = check_label(label)
        known = label in self.learner.labels()
        db = self._writable()
        row = db.execute("SELECT MAX(seq) FROM events").fetchone()
        return Checkpoint(
            label=label,
            label_state=_copy_state(self.learner.label_state(label)) if known else None,
            global_state=_copy_state(self.learner.global_state()),
            last_seq=int(row[0] or 0),
        )

    def rollback(self, checkpoint: Checkpoint) -> int:
        """Undo the learns of ``checkpoint.label`` since the checkpoint.

        Refused (MemoryStoreError, nothing changed) if anything else happened to the memory
        since, here or in another process: then the caller learns on top instead.
        """
        with self._transaction() as db:
            later = db.execute(
                "SELECT op, label FROM events WHERE seq > ?", (checkpoint.last_seq,)
            ).fetchall()
            if not later or any(op != "learn" or lab != checkpoint.label for op, lab in later):
                raise MemoryStoreError(
                    f"{self.path}: cannot take back {checkpoint.label!r}: the memory changed "
                    "in between"
                )
            if checkpoint.label_state is None:
                self.learner.forget(checkpoint.label)
                db.execute("DELETE FROM labels WHERE label = ?", (checkpoint.label,))
            else:
                self.learner.set_label_state(checkpoint.label, checkpoint.label_state)
                self._write_label(db, checkpoint.label)
            self.learner.set_global_state(checkpoint.global_state)
            self._write_global(db)
            seq = self._event(db, "rollback", checkpoint.label, undone=len(later))
        return seq

    def predict_one(self, x: np.ndarray) -> str | None:
        return self.learner.predict_one(x)

    def predict_proba_one(self, x: np.ndarray) -> dict[str, float]:
        return self.learner.predict_proba_one(x)

    def recognize(self, x: np.ndarray) -> Recognition:
        return self.learner.recognize(x)

    def labels(self) -> list[str]:
        return self.learner.labels()

    def stats(self) -> LearnerStats:
        return self.learner.stats()

    def events(self, label: str | None = None, limit: int | None = None) -> list[MemoryEvent]:
        """The audit trail, oldest first (the last ``limit`` events)."""
        if self._db is None:
            return []
        query = "SELECT seq, time, op, label, detail FROM events"
        args: list[Any] = []
        if label is not None:
            query += " WHERE label = ? OR json_extract(detail, '$.old') = ?"
            args += [label, label]
        query += " ORDER BY seq DESC"
        if limit is not None:
            query += " LIMIT ?"
            args.append(limit)
        rows = self._db.execute(query, args).fetchall()
        return [MemoryEvent(s, t, o, lab, json.loads(d)) for s, t, o, lab, d in reversed(rows)]

    # -- portable files -----------------------------------------------------------------

    def export(self, path: str | os.PathLike[str]) -> None:
        """Write the whole memory to one portable file (``ObjectLearner.save`` format)."""
        if Path(path).resolve() == self.path.resolve():
            raise MemoryStoreError(f"{path}: that is the memory file itself")
        self.learner.save(path, extra={"descriptor": self.descriptor})

    def import_(self, path: str | os.PathLike[str], replace: bool = False) -> list[str]:
        """Add the objects of an export file; ``replace`` makes this memory the file's.

        Without ``replace`` the file must hold the same learner with the same settings, and
        labels already known here are a conflict: nothing changes. An empty memory takes
        the file's global state (covariance, calibration); a non-empty one merges it.
        With ``replace`` the memory takes the file's learner and settings too.
        """
        meta, global_state, states = read_portable(path)
        descriptor = meta.get("descriptor")
        if descriptor and self.descriptor and descriptor != self.descriptor:
            raise MemoryStoreError(
                f"{path}: made with descriptor {descriptor!r}, this memory uses {self.descriptor!r}"
            )
        file_dim = int(global_state["dim"])
        if (
            not replace
            and file_dim >= 0
            and self.learner.dim is not None
            and file_dim != self.learner.dim
        ):
            raise MemoryStoreError(
                f"{path}: vectors of length {file_dim}, this memory holds {self.learner.dim}"
            )
        labels: Sequence[str] = meta["labels"]
        incoming = make_learner(meta["learner"], **meta["params"])
        if not replace:
            if incoming.name != self.learner.name:
                raise MemoryStoreError(
                    f"{path}: holds a {meta['learner']!r} memory; this one is "
                    f"{self.learner.name!r} (use --replace)"
                )
            mine = self.learner.params()
            differ = sorted(k for k in mine if incoming.params().get(k) != mine[k])
            if differ:
                raise MemoryStoreError(
                    f"{path}: made with other settings ({', '.join(differ)}) (use --replace)"
                )
            conflicts = sorted(set(labels) & set(self.labels()))
            if conflicts:
                raise MemoryStoreError(
                    f"{path}: already known here: {', '.join(conflicts[:10])} (use --replace)"
                )
        with self._transaction() as db:
            if replace or not self.labels():
                if replace:
                    self.learner = incoming
                    self.learner_name = str(meta["learner"])
                    db.execute("DELETE FROM labels")
                    db.execute(
                        "UPDATE meta SET value = ? WHERE key = 'learner'", (self.learner_name,)
                    )
                    db.execute(
                        "UPDATE meta SET value = ? WHERE key = 'params'",
                        (json.dumps(incoming.params()),),
                    )
                self.learner.set_global_state(global_state)
            else:
                self.learner.merge_global_state(global_state)
            for label, state in zip(labels, states, strict=True):
                self.learner.set_label_state(label, state)
                self._write_label(db, label)
            self._write_global(db)
            if descriptor and (replace or not self.descriptor):
                db.execute("UPDATE meta SET value = ? WHERE key = 'descriptor'", (descriptor,))
                self.descriptor = descriptor
            self._event(db, "import", None, file=str(path), labels=list(labels), replace=replace)
        return list(labels)

    def integrity_check(self) -> str:
        if self._db is None:
            return "ok"
        return str(self._db.execute("PRAGMA integrity_check").fetchone()[0])

    def close(self) -> None:
        if self._db is not None:
            self._db.close()
            self._db = None

    def __enter__(self) -> MemoryStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
