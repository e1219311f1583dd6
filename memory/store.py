"""The persistent object memory in one SQLite file: every change is one transaction.

The file is the truth. A learn, forget, relabel or import writes the labels it touched,
the learner's global state and one event row in a single transaction (WAL journal,
``synchronous=FULL``), so a crash at any instant leaves either the state before or the
state after. The write rules are :mod:`teachbot.memory.persistence`'s, shared with PostgreSQL.

Creating a file is race-free: the schema is written inside ``BEGIN IMMEDIATE`` only when
the file holds no table, so of two processes creating one memory at once exactly one writes
the schema and neither ever deletes a file. An empty (0-byte) or half-created file (a crash
before the schema committed) is initialised by the next writer; a file with foreign tables
or bytes is refused and left untouched.

Schema (version 1)::

    meta(key PRIMARY KEY, value)         schema_version, learner, params (JSON),
                                         descriptor, dim (-1 until the first view), created
    labels(label PRIMARY KEY, state BLOB, n_vectors, updated)   one learner state per label
    global_state(id = 0, state BLOB)     counters, random state, open-set calibration
    events(seq PRIMARY KEY AUTOINCREMENT, time, op, label, detail)   the audit trail
"""

from __future__ import annotations

import json
import logging
import os
import sqlite3
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any
from urllib.parse import quote

from teachbot.memory.base import ObjectLearner, pack_state, unpack_state
from teachbot.memory.learners import LEARNERS, make_learner
from teachbot.memory.persistence import (
    SCHEMA_VERSION,
    Checkpoint,
    MemoryEvent,
    MemoryStoreError,
    MemoryUnavailableError,
    PersistentMemory,
    check_params,
    default_memory_path,
    new_meta,
)

__all__ = [
    "SCHEMA_VERSION",
    "Checkpoint",
    "MemoryEvent",
    "MemoryStore",
    "MemoryStoreError",
    "MemoryUnavailableError",
    "copy_memory_file",
    "default_memory_path",
    "is_database_file",
]

#: The first bytes of every SQLite database (a teachbot memory file is one).
_SQLITE_HEADER = b"SQLite format 3\x00"
#: The files SQLite keeps beside a database while it is open.
_SIDE_FILES = ("-wal", "-shm", "-journal")


def is_database_file(path: str | os.PathLike[str]) -> bool:
    """Whether ``path`` is an SQLite database or one of its side files: an output file (a
    session log, a report, an export) given there by a slip of the hand would destroy a
    memory, so the commands refuse it."""
    target = Path(path)
    for suffix in _SIDE_FILES:
        if target.name.endswith(suffix) and len(target.name) > len(suffix):
            target = target.with_name(target.name[: -len(suffix)])
            break
    try:
        with target.open("rb") as handle:
            return handle.read(len(_SQLITE_HEADER)) == _SQLITE_HEADER
    except OSError:  # absent, a folder, unreadable: nothing of a memory to lose
        return False


log = logging.getLogger(__name__)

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

#: How long a writer waits for another one's lock (creation, WAL switch, a commit).
_BUSY_SECONDS = 30.0


class _SqliteTransaction:
    """The writes of one SQLite transaction (see ``persistence.Transaction``)."""

    def __init__(self, db: sqlite3.Connection) -> None:
        self.db = db

    def put_label(self, label: str, state: bytes, n_vectors: int) -> None:
        self.db.execute(
            "INSERT OR REPLACE INTO labels VALUES (?, ?, ?, ?)",
            (label, state, n_vectors, time.time()),
        )

    def delete_label(self, label: str) -> None:
        self.db.execute("DELETE FROM labels WHERE label = ?", (label,))

    def delete_all_labels(self) -> None:
        self.db.execute("DELETE FROM labels")

    def put_global(self, state: bytes) -> None:
        self.db.execute("UPDATE global_state SET state = ? WHERE id = 0", (state,))

    def put_meta(self, key: str, value: str) -> None:
        self.db.execute("INSERT OR REPLACE INTO meta VALUES (?, ?)", (key, value))

    def event(self, op: str, label: str | None, detail: dict[str, Any]) -> int:
        cursor = self.db.execute(
            "INSERT INTO events (time, op, label, detail) VALUES (?, ?, ?, ?)",
            (time.time(), op, label, json.dumps(detail)),
        )
        return int(cursor.lastrowid or 0)

    def events_after(self, seq: int) -> list[tuple[int, str, str | None]]:
        rows = self.db.execute(
            "SELECT seq, op, label FROM events WHERE seq > ? ORDER BY seq", (seq,)
        ).fetchall()
        return [(int(s), str(o), lab) for s, o, lab in rows]


def _head(db: sqlite3.Connection) -> int:
    return int(db.execute("SELECT COALESCE(MAX(seq), 0) FROM events").fetchone()[0])


def _retry_busy(db: sqlite3.Connection, statement: str) -> None:
    """Run a statement that needs the file to itself for a moment (the WAL switch)."""
    deadline = time.monotonic() + _BUSY_SECONDS
    while True:
        try:
            db.execute(statement)
            return
        except sqlite3.OperationalError as exc:
            if "locked" not in str(exc) or time.monotonic() > deadline:
                raise
            time.sleep(0.01)


def _connect_read_only(target: Path) -> sqlite3.Connection:
    """A read-only connection, also to a file in a folder this process cannot write.

    SQLite needs the ``-shm`` file beside a WAL database; where it cannot make one, a file
    whose WAL is empty or absent holds every committed change and is opened immutable."""
    uri = f"file:{quote(str(target.absolute()))}"
    db = sqlite3.connect(f"{uri}?mode=ro", uri=True, isolation_level=None)
    try:
        db.execute("SELECT name FROM sqlite_master").fetchall()
        return db
    except sqlite3.OperationalError as exc:
        db.close()
        wal = Path(f"{target}-wal")
        if wal.exists() and wal.stat().st_size > 0:
            raise MemoryStoreError(
                f"{target}: cannot read the memory ({exc}); its folder is not writable and "
                "committed changes are still in the -wal file: open it once where it is writable"
            ) from None
    return sqlite3.connect(f"{uri}?immutable=1", uri=True, isolation_level=None)


class MemoryStore(PersistentMemory):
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
        cursor: int = 0,
    ) -> None:
        super().__init__(learner, learner_name, descriptor, read_only, cursor)
        self.path = path
        self._db = connection
        self._data_version = self._version()
        self._seen = cursor  # the newest event :meth:`follow` has reported (or the open read)

    @property
    def location(self) -> str:
        return str(self.path)

    def _version(self) -> int:
        if self._db is None:
            return -1
        return int(self._db.execute("PRAGMA data_version").fetchone()[0])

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
        check_learner: bool = True,
        new_descriptor: str | None = None,
    ) -> MemoryStore:
        """Open (or create) the memory at ``path``.

        ``learner`` and ``params`` are used only when the file is created; for an existing
        file a differing ``learner`` (unless ``check_learner`` is false), ``descriptor`` or
        ``dim`` is an error (``new_descriptor``, if given, names a new file's descriptor
        without checking an old one's). ``read_only`` never creates or writes: a missing or
        empty file reads as an empty memory.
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
        check_params(fresh.params())
        if dim is not None:
            fresh.dim = dim
        made_for = new_descriptor or descriptor
        if read_only:
            store = cls._open_read_only(target, fresh, name, made_for)
        else:
            store = cls._open_writable(target, fresh, name, made_for, synchronous)
        try:
            store._check(store.path, learner if check_learner else None, descriptor, dim)
        except BaseException:
            store.close()
            raise
        return store

    @classmethod
    def _open_read_only(
        cls, target: Path, fresh: ObjectLearner, name: str, descriptor: str | None
    ) -> MemoryStore:
        if not target.exists() or target.stat().st_size == 0:
            return cls(target, None, fresh, name, descriptor, True)
        try:
            db = _connect_read_only(target)
            tables = {row[0] for row in db.execute("SELECT name FROM sqlite_master")}
        except sqlite3.DatabaseError as exc:
            journal = Path(f"{target}-journal")
            if journal.exists() and journal.stat().st_size > 0:
                # a crash while the file was being created (teachbot memories use WAL, so a
                # hot rollback journal means the schema never committed): the next writer
                # rolls it back and initialises the file
                return cls(target, None, fresh, name, descriptor, True)
            raise MemoryStoreError(f"{target}: not a teachbot memory ({exc})") from None
        if not tables:  # half-created: the next writer initialises it
            db.close()
            return cls(target, None, fresh, name, descriptor, True)
        return cls._load(target, db, tables, read_only=True)

    @classmethod
    def _open_writable(
        cls,
        target: Path,
        fresh: ObjectLearner,
        name: str,
        descriptor: str | None,
        synchronous: str,
    ) -> MemoryStore:
        try:
            target.parent.mkdir(parents=True, exist_ok=True)
            db = sqlite3.connect(target, isolation_level=None, timeout=_BUSY_SECONDS)
        except (OSError, sqlite3.Error) as exc:
            raise MemoryStoreError(f"{target}: cannot open the memory ({exc})") from None
        try:
            tables = cls._tables(db)
            if tables and "meta" not in tables:  # foreign: refused before anything is written
                return cls._load(target, db, tables, read_only=False)
            # WAL first, so that even the schema's commit is atomic for readers (a crash
            # mid-commit leaves frames without a commit mark, which every reader ignores)
            _retry_busy(db, "PRAGMA journal_mode=WAL")
            db.execute(f"PRAGMA synchronous={synchronous}")
            tables = cls._initialise(db, fresh, name, descriptor)
            return cls._load(target, db, tables, read_only=False)
        except MemoryStoreError:
            db.close()
            raise
        except sqlite3.DatabaseError as exc:
            db.close()
            raise MemoryStoreError(_open_failure(target, exc)) from None

    @staticmethod
    def _tables(db: sqlite3.Connection) -> set[str]:
        """The file's tables, read under the write lock (a hot journal is rolled back)."""
        db.execute("BEGIN IMMEDIATE")
        try:
            return {row[0] for row in db.execute("SELECT name FROM sqlite_master")}
        finally:
            if db.in_transaction:
                db.execute("ROLLBACK")

    @staticmethod
    def _initialise(
        db: sqlite3.Connection, fresh: ObjectLearner, name: str, descriptor: str | None
    ) -> set[str]:
        """Write the schema if the file holds no table yet, under the write lock: of any
        number of processes creating the memory at once exactly one writes it."""
        db.execute("BEGIN IMMEDIATE")
        try:
            tables = {row[0] for row in db.execute("SELECT name FROM sqlite_master")}
            if not tables:
                for statement in _SCHEMA.strip().split(";"):
                    if statement.strip():
                        db.execute(statement)
                meta = new_meta(fresh, name, descriptor)
                db.executemany("INSERT INTO meta VALUES (?, ?)", meta.items())
                db.execute(
                    "INSERT INTO global_state VALUES (0, ?)", (pack_state(fresh.global_state()),)
                )
                tables = {"meta", "labels", "global_state", "events"}
            db.execute("COMMIT")
        except BaseException:
            if db.in_transaction:
                db.execute("ROLLBACK")
            raise
        return tables

    @staticmethod
    def _read(path: Path, db: sqlite3.Connection) -> tuple[ObjectLearner, str, str | None, int]:
        """Learner, its name, descriptor and the newest event, all from one snapshot."""
        own = not db.in_transaction
        if own:
            db.execute("BEGIN")
        try:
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
            cursor = _head(db)
        except MemoryStoreError:
            raise
        except (sqlite3.DatabaseError, KeyError, ValueError, TypeError) as exc:
            raise MemoryStoreError(f"{path}: damaged teachbot memory ({exc})") from None
        finally:
            if own and db.in_transaction:
                db.execute("COMMIT")
        return learner, str(meta["learner"]), meta["descriptor"] or None, cursor

    @classmethod
    def _load(
        cls, path: Path, db: sqlite3.Connection, tables: set[str], read_only: bool
    ) -> MemoryStore:
        if "meta" not in tables:
            db.close()
            raise MemoryStoreError(
                f"{path}: an SQLite file, but not a teachbot memory (no meta table)"
            )
        try:
            learner, name, descriptor, cursor = cls._read(path, db)
        except BaseException:
            db.close()
            raise
        return cls(path, db, learner, name, descriptor, read_only, cursor)

    def _reload(self) -> None:
        if self._db is not None:
            self.learner, self.learner_name, self.descriptor, self.cursor = self._read(
                self.path, self._db
            )

    # -- transactions -------------------------------------------------------------------

    def _refresh(self) -> None:
        """Reload when another process committed since (a cheap check per read)."""
        if self._db is None or self._db.in_transaction:
            return
        version = self._version()
        if version != self._data_version:
            self._reload()
            self._data_version = version

    def follow(self) -> list[MemoryEvent]:
        """The changes other processes committed to this file since the last call, oldest
        first, with the learner reloaded (one ``PRAGMA data_version`` when nothing changed):
        a service sees a ``teachbot memory forget`` run beside it."""
        if self._db is None or self._db.in_transaction:
            return []
        self._refresh()
        if self.cursor <= self._seen:
            return []
        rows = self._db.execute(
            "SELECT seq, time, op, label, detail FROM events WHERE seq > ? ORDER BY seq",
            (self._seen,),
        ).fetchall()
        self._seen = self.cursor
        return [
            MemoryEvent(s, t, o, lab, json.loads(d))
            for s, t, o, lab, d in rows
            if s not in self._mine and s <= self.cursor
        ]

    @contextmanager
    def _begin(self) -> Iterator[_SqliteTransaction]:
        """``BEGIN IMMEDIATE``, then the learner is reloaded if any commit landed since
        it was read (the newest event number, read under the write lock, says so)."""
        db = self._db
        if db is None or self.read_only:
            raise MemoryStoreError(f"{self.path}: opened read-only")
        reloaded = False
        try:
            db.execute("BEGIN IMMEDIATE")
            if _head(db) != self.cursor:
                self._reload()
                reloaded = True
            yield _SqliteTransaction(db)
            db.execute("COMMIT")
        except BaseException as exc:
            if db.in_transaction:
                db.execute("ROLLBACK")
            if isinstance(exc, sqlite3.Error):
                raise MemoryStoreError(
                    f"{self.path}: write failed ({exc}); nothing changed"
                ) from None
            raise
        finally:
            if reloaded:  # our own commits leave data_version as it is
                self._data_version = self._version()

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

    def export(self, path: str | os.PathLike[str]) -> None:
        if Path(path).resolve() == self.path.resolve():
            raise MemoryStoreError(f"{path}: that is the memory file itself")
        super().export(path)

    def backup(self, path: str | os.PathLike[str]) -> None:
        """A consistent copy of the whole file (main file and WAL) with SQLite's backup API."""
        if self._db is None:
            raise MemoryStoreError(f"{self.path}: an empty memory has nothing to copy")
        with sqlite3.connect(path) as target:
            self._db.backup(target)
        target.close()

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


def copy_memory_file(source: str | os.PathLike[str], target: str | os.PathLike[str]) -> None:
    """Copy a memory file with everything committed, including what is still in its WAL
    (a plain file copy would miss that); the source is only read."""
    src = Path(source)
    try:
        db = _connect_read_only(src)
    except sqlite3.DatabaseError as exc:
        raise MemoryStoreError(f"{src}: not a teachbot memory ({exc})") from None
    try:
        with sqlite3.connect(target) as out:
            db.backup(out)
        out.close()
    except sqlite3.DatabaseError as exc:
        raise MemoryStoreError(f"{src}: cannot copy the memory ({exc})") from None
    finally:
        db.close()


def _open_failure(target: Path, exc: sqlite3.DatabaseError) -> str:
    """What went wrong opening a memory to write, in words: a read-only file or folder and a
    full disk are not "not a teachbot memory"."""
    text = str(exc)
    if "readonly" in text or "read-only" in text:
        return (
            f"{target}: cannot write the memory: the file or its folder is read-only "
            "(teachbot memory list reads it; give a writable --memory to teach)"
        )
    if "disk is full" in text or "disk I/O" in text:
        return f"{target}: cannot write the memory: the disk is full or failing ({text})"
    return f"{target}: not a teachbot memory ({text})"
