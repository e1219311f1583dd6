"""The fleet's shared memory in PostgreSQL, with a local replica on every robot.

``postgresql://USER@HOST:PORT/DB`` names it. The server holds the same tables as the SQLite
file (in a schema ``teachbot``; states as raw arrays, see ``persistence.encode_state``) and
is the truth; each robot keeps the whole learner in RAM
(its replica) and answers every recognition from it, without a round trip.

Writes follow :mod:`teachbot.memory.persistence`: one transaction holding an advisory lock (so the
fleet's changes are applied one after another, in event order: two robots teaching "mug" at
once end exactly as if one taught after the other, the paper's cap and merge rules applied
once per view), in which the replica is first brought up to the newest event, then the
change is applied, written, and announced with ``NOTIFY``. Every label row carries the event
number that last wrote it, so a replica catches up by fetching only the rows newer than its
cursor. Other robots follow on ``LISTEN``: each read first drains the notifications (a local
socket poll), then fetches what changed.

When the server cannot be reached, reads go on from the replica and every change raises
:class:`MemoryUnavailableError` ("cannot learn right now"); nothing is half-written (a
transaction that did not commit is rolled back by the server, and the replica is put back).
On reconnection the replica catches up.
"""

from __future__ import annotations

import json
import logging
import os
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from teachbot.memory.base import MemoryInputError, ObjectLearner
from teachbot.memory.learners import LEARNERS, make_learner
from teachbot.memory.persistence import (
    SCHEMA_VERSION,
    MemoryEvent,
    MemoryStoreError,
    MemoryUnavailableError,
    PersistentMemory,
    check_params,
    decode_state,
    encode_state,
    new_meta,
)
from teachbot.memory.pg_connection import (
    STATEMENT_SECONDS,
    TCP_OPTIONS,
    Dialer,
    abort,
    connection_class,
    display_url,
    last_row,
    redact,
    snapshot,
)
from teachbot.memory.replica import load_replica, save_replica

__all__ = ["CHANNEL", "PostgresMemory", "display_url", "redact"]

log = logging.getLogger(__name__)

#: The NOTIFY channel; the payload is the new event's number.
CHANNEL = "teachbot_memory"
#: pg_advisory_xact_lock key of the memory's write lock ("teachbot" in ASCII).
_LOCK = 0x7465616368626F74
#: Seconds between reconnection attempts while the server is away. Attempts run on a thread
#: of their own (``pg_connection.Dialer``): over a link that drops packets silently one waits
#: out the whole connect timeout, and neither a read nor a change waits on it.
_RETRY_SECONDS = 1.0
#: A change waits for a reconnection attempt until this long after it began (a server that
#: answers connects in milliseconds; behind a silent link the change is refused instead).
_WRITE_WAIT = 0.25
#: One simple query: the transaction, the write lock, then (a statement after the lock, so
#: its snapshot holds every earlier commit) the newest event and this change's number.
_BEGIN = (
    f"BEGIN; SELECT pg_advisory_xact_lock({_LOCK}); "
    "SELECT (SELECT COALESCE(max(seq), 0) FROM teachbot.events), "
    "nextval('teachbot.events_seq_seq')"
)

_SCHEMA = """
CREATE SCHEMA IF NOT EXISTS teachbot;
CREATE TABLE teachbot.meta (key text PRIMARY KEY, value text NOT NULL);
CREATE TABLE teachbot.labels (
    label text PRIMARY KEY, state bytea NOT NULL, n_vectors integer NOT NULL,
    updated double precision NOT NULL, seq bigint NOT NULL
);
ALTER TABLE teachbot.labels ALTER COLUMN state SET STORAGE EXTERNAL;
CREATE INDEX labels_seq ON teachbot.labels (seq);
CREATE TABLE teachbot.global_state (
    id integer PRIMARY KEY CHECK (id = 0), state bytea NOT NULL, seq bigint NOT NULL
);
ALTER TABLE teachbot.global_state ALTER COLUMN state SET STORAGE EXTERNAL;
CREATE TABLE teachbot.events (
    seq bigserial PRIMARY KEY, time double precision NOT NULL, op text NOT NULL,
    label text, detail jsonb NOT NULL
);
"""


class _PgTransaction:
    """The writes of one PostgreSQL transaction (see ``persistence.Transaction``)."""

    def __init__(self, conn: Any, seq: int) -> None:
        self.conn = conn
        self.seq = seq
        """This change's event number, drawn under the lock (label rows carry it)."""
        self._events = 0

    def put_label(self, label: str, state: bytes, n_vectors: int) -> None:
        self.conn.execute(
            "INSERT INTO teachbot.labels VALUES (%s, %b, %s, %s, %s) ON CONFLICT (label) DO "
            "UPDATE SET state = EXCLUDED.state, n_vectors = EXCLUDED.n_vectors, "
            "updated = EXCLUDED.updated, seq = EXCLUDED.seq",
            (label, state, n_vectors, time.time(), self.seq),
        )

    def delete_label(self, label: str) -> None:
        self.conn.execute("DELETE FROM teachbot.labels WHERE label = %s", (label,))

    def delete_all_labels(self) -> None:
        self.conn.execute("DELETE FROM teachbot.labels")

    def put_global(self, state: bytes) -> None:
        self.conn.execute(
            "UPDATE teachbot.global_state SET state = %b, seq = %s WHERE id = 0",
            (state, self.seq),
        )

    def put_meta(self, key: str, value: str) -> None:
        self.conn.execute(
            "INSERT INTO teachbot.meta VALUES (%s, %s) "
            "ON CONFLICT (key) DO UPDATE SET value = EXCLUDED.value",
            (key, value),
        )

    def event(self, op: str, label: str | None, detail: dict[str, Any]) -> int:
        seq = self.seq
        if self._events:  # more than one event in a transaction (a copy's history)
            row = self.conn.execute("SELECT nextval('teachbot.events_seq_seq')").fetchone()
            seq = int(row[0])
        self._events += 1
        self.conn.execute(
            "INSERT INTO teachbot.events VALUES (%s, %s, %s, %s, %s)",
            (seq, time.time(), op, label, json.dumps(detail)),
        )
        self.conn.execute("SELECT pg_notify(%s, %s)", (CHANNEL, str(seq)))
        return seq

    def events_after(self, seq: int) -> list[tuple[int, str, str | None]]:
        rows = self.conn.execute(
            "SELECT seq, op, label FROM teachbot.events WHERE seq > %s ORDER BY seq", (seq,)
        ).fetchall()
        return [(int(s), str(o), lab) for s, o, lab in rows]


def _psycopg() -> Any:
    try:
        import psycopg
    except ImportError as exc:  # pragma: no cover - a dependency of the package
        raise MemoryStoreError(
            "a postgresql:// memory needs psycopg 3: pip install 'psycopg[binary]'"
        ) from exc
    return psycopg


class PostgresMemory(PersistentMemory):
    """The shared memory on a PostgreSQL server, answered from a replica in RAM."""

    _pack = staticmethod(encode_state)

    def __init__(
        self,
        url: str,
        conn: Any,
        learner: ObjectLearner,
        learner_name: str,
        descriptor: str | None,
        read_only: bool,
        cursor: int,
        connect_timeout: float,
    ) -> None:
        super().__init__(learner, learner_name, descriptor, read_only, cursor)
        self.url = url
        self.path = display_url(url)
        self.connect_timeout = connect_timeout
        self._conn: Any = conn
        self._listen: Any = None
        self._closed = False
        self._replica: Path | None = None
        self._created = ""  # the server memory's creation stamp (another memory: reload all)
        self._saved_cursor = -1
        self._followed: list[MemoryEvent] = []  # others' changes caught up, for follow()
        # reconnections, off the callers' threads (started from the file: the first waits)
        self._dialer = Dialer(self._dial, _RETRY_SECONDS, failed=conn is None)
        if conn is not None and not read_only:
            self._start_listening()

    @property
    def location(self) -> str:
        return self.path

    @property
    def online(self) -> bool:
        """Whether the server answered the last time it was asked."""
        return self._conn is not None and not self._conn.closed

    # -- connections --------------------------------------------------------------------

    @classmethod
    def _connect(cls, url: str, timeout: float) -> Any:
        psycopg = _psycopg()
        try:
            given = psycopg.conninfo.conninfo_to_dict(url).get("options") or ""
            return connection_class(psycopg).connect(
                url,
                autocommit=True,
                connect_timeout=max(1, round(timeout)),
                options=f"{given} -c statement_timeout={int(STATEMENT_SECONDS * 1000)}".strip(),
                **TCP_OPTIONS,
            )
        except psycopg.OperationalError as exc:
            reason = (
                redact(str(exc).strip().splitlines()[0]) if str(exc).strip() else type(exc).__name__
            )
            raise MemoryUnavailableError(
                f"{display_url(url)}: the memory server cannot be reached ({reason})"
            ) from None
        except psycopg.Error as exc:
            raise MemoryStoreError(
                f"{display_url(url)}: cannot open the memory ({redact(str(exc))})"
            ) from None

    def _start_listening(self) -> None:
        try:
            self._listen = self._connect(self.url, self.connect_timeout)
            self._listen.execute(f"LISTEN {CHANNEL}")
        except (MemoryUnavailableError, MemoryStoreError):
            self._listen = None

    def _dial(self) -> tuple[Any, Any]:
        """Both connections anew, the listening one already listening (on the Dialer's
        thread: it may take the whole connect timeout)."""
        conn = self._connect(self.url, self.connect_timeout)
        try:
            listen = self._connect(self.url, self.connect_timeout)
            listen.execute(f"LISTEN {CHANNEL}")
        except BaseException:
            conn.close()
            raise
        return conn, listen

    def _drop(self) -> None:
        for conn in (self._conn, self._listen):
            if conn is not None:
                try:
                    conn.close()
                except Exception:  # a broken socket may fail to close; it is gone anyway
                    log.debug("closing a broken connection failed", exc_info=True)
        self._conn = self._listen = None

    def _reconnect(self, wait: float = _WRITE_WAIT, force: bool = True) -> Any:
        """The write connection; if the server went away, the connections a background
        attempt made (one is started if none is under way: always when ``force``d, else at
        most once a :data:`_RETRY_SECONDS`), waiting for it until ``wait`` seconds after it
        began. MemoryUnavailableError while there is none."""
        if self._closed:
            raise MemoryStoreError(f"{self.path}: memory closed")
        if self._conn is None or self._conn.closed:
            self._drop()
            made = self._dialer.take(wait, force)
            if made is None:
                raise MemoryUnavailableError(
                    f"{self.path}: the memory server cannot be reached (still trying to "
                    "connect, in the background)"
                )
            if isinstance(made, BaseException):
                raise made
            self._conn, self._listen = made
            log.info("memory server %s reachable; catching up", self.path)
            with snapshot(self._conn):
                created = _created(self._conn)
                self._catch_up(self._conn, full=bool(self._created) and created != self._created)
                self._created = created
            self.save_replica()
        return self._conn

    def _unavailable(self, exc: Exception) -> MemoryUnavailableError:
        self._drop()
        reason = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        reason = redact(reason).removeprefix(f"{self.path}: ")
        return MemoryUnavailableError(
            f"{self.path}: cannot learn right now: the memory server is unreachable "
            f"({reason}); nothing was changed, and recognition goes on from this robot's replica"
        )

    # -- opening ------------------------------------------------------------------------

    @classmethod
    def open(
        cls,
        url: str,
        *,
        learner: str | None = None,
        params: dict[str, Any] | None = None,
        descriptor: str | None = None,
        dim: int | None = None,
        read_only: bool = False,
        check_learner: bool = True,
        new_descriptor: str | None = None,
        connect_timeout: float = 3.0,
        replica: str | os.PathLike[str] | None = None,
    ) -> PostgresMemory:
        """Open (or create) the shared memory at ``url``; the arguments mean what they mean
        for ``MemoryStore.open``. The whole memory is loaded into the replica.

        ``replica``: a local file that keeps a copy of the replica (:mod:`teachbot.memory.replica`):
        saved when the memory opens, when the server comes back and when it closes; when the
        server cannot be reached at start, the memory opens from it (recognition only until
        the server answers)."""
        if learner is not None and learner not in LEARNERS:
            raise ValueError(f"unknown learner {learner!r}; choose one of {', '.join(LEARNERS)}")
        name = learner or "incremental"
        fresh = make_learner(name, **(params or {}))
        check_params(fresh.params())
        if dim is not None:
            fresh.dim = dim
        psycopg = _psycopg()
        try:
            conn = cls._connect(url, connect_timeout)
        except MemoryUnavailableError as exc:
            if replica is None or not Path(replica).is_file():
                raise
            saved = load_replica(replica, display_url(url))
            log.warning("%s; answering from the replica saved in %s", exc, replica)
            store = cls(
                url, None, saved.learner, saved.learner_name, saved.descriptor, read_only,
                saved.cursor, connect_timeout,
            )  # fmt: skip
            store._replica, store._created = Path(replica), saved.created
            store._saved_cursor = saved.cursor
            return store._checked(learner, check_learner, descriptor, dim)
        try:
            if not read_only:
                cls._initialise(conn, fresh, name, new_descriptor or descriptor)
            loaded = cls._read(conn, url)
            created = _created(conn) if loaded is not None else ""
        except psycopg.OperationalError as exc:
            conn.close()
            raise MemoryUnavailableError(f"{display_url(url)}: {redact(str(exc))}") from None
        except psycopg.Error as exc:
            conn.close()
            raise MemoryStoreError(
                f"{display_url(url)}: not a teachbot memory ({redact(str(exc))})"
            ) from None
        except BaseException:
            conn.close()
            raise
        if loaded is None:  # read-only and nothing created yet: an empty memory
            store = cls(url, conn, fresh, name, new_descriptor or descriptor, True, 0, 0.0)
        else:
            got, got_name, got_descriptor, cursor = loaded
            store = cls(
                url, conn, got, got_name, got_descriptor, read_only, cursor, connect_timeout
            )
            store._created = created
            store._replica = Path(replica) if replica is not None else None
        store._checked(learner, check_learner, descriptor, dim)
        store.save_replica()
        return store

    def _checked(
        self, learner: str | None, check_learner: bool, descriptor: str | None, dim: int | None
    ) -> PostgresMemory:
        """This memory, if it is the one asked for; closed and refused otherwise."""
        try:
            self._check(self.path, learner if check_learner else None, descriptor, dim)
        except BaseException:
            self._replica = None  # not the memory asked for: its file is left as it is
            self.close()
            raise
        return self

    def save_replica(self) -> None:
        """Write the replica to its file, if it has one and something changed since."""
        if self._replica is None or not self._created or self.cursor == self._saved_cursor:
            return
        try:
            save_replica(
                self._replica, self.path, self._created, self.learner, self.learner_name,
                self.descriptor, self.cursor,
            )  # fmt: skip
        except (OSError, MemoryInputError) as exc:  # the server still has it all: say so
            log.warning("%s: cannot save the replica to %s (%s)", self.path, self._replica, exc)
            return
        self._saved_cursor = self.cursor

    @staticmethod
    def _initialise(conn: Any, fresh: ObjectLearner, name: str, descriptor: str | None) -> None:
        """Create the schema once, under the write lock (robots may start together)."""
        with conn.transaction():
            conn.execute("SELECT pg_advisory_xact_lock(%s)", (_LOCK,))
            exists = conn.execute("SELECT to_regclass('teachbot.meta')").fetchone()[0]
            if exists is not None:
                return
            others = conn.execute(
                "SELECT count(*) FROM information_schema.tables WHERE table_schema = 'teachbot'"
            ).fetchone()[0]
            if others:
                raise MemoryStoreError(
                    "the database has a schema 'teachbot' that is not a teachbot memory"
                )
            for statement in _SCHEMA.strip().split(";"):
                if statement.strip():
                    conn.execute(statement)
            for key, value in new_meta(fresh, name, descriptor).items():
                conn.execute("INSERT INTO teachbot.meta VALUES (%s, %s)", (key, value))
            conn.execute(
                "INSERT INTO teachbot.global_state VALUES (0, %b, 0)",
                (encode_state(fresh.global_state()),),
            )

    @classmethod
    def _read(cls, conn: Any, url: str) -> tuple[ObjectLearner, str, str | None, int] | None:
        """The whole memory from one snapshot (None: no memory there yet)."""
        with snapshot(conn):
            return cls._read_rows(conn, url)

    @staticmethod
    def _read_rows(conn: Any, url: str) -> tuple[ObjectLearner, str, str | None, int] | None:
        """The whole memory, inside the caller's transaction."""
        if conn.execute("SELECT to_regclass('teachbot.meta')").fetchone()[0] is None:
            return None
        meta = dict(conn.execute("SELECT key, value FROM teachbot.meta").fetchall())
        try:
            version = int(meta["schema_version"])
            if version != SCHEMA_VERSION:
                raise MemoryStoreError(
                    f"{display_url(url)}: memory schema version {version}; this teachbot "
                    f"reads {SCHEMA_VERSION}"
                )
            learner = make_learner(meta["learner"], **json.loads(meta["params"]))
            (blob,) = conn.execute(
                "SELECT state FROM teachbot.global_state WHERE id = 0", binary=True
            ).fetchone()
            learner.set_global_state(decode_state(bytes(blob)))
            rows = conn.execute("SELECT label, state FROM teachbot.labels", binary=True).fetchall()
            for label, state in rows:
                learner.set_label_state(label, decode_state(bytes(state)))
        except (KeyError, ValueError, TypeError) as exc:
            raise MemoryStoreError(f"{display_url(url)}: damaged teachbot memory ({exc})") from None
        head = conn.execute("SELECT COALESCE(max(seq), 0) FROM teachbot.events").fetchone()
        return learner, str(meta["learner"]), meta["descriptor"] or None, int(head[0])

    # -- following the fleet ------------------------------------------------------------

    def _catch_up(self, conn: Any, full: bool) -> None:
        """Apply every change committed after ``cursor``: the rows written since, the rows
        deleted since, the global state. An import (or ``full``) reloads everything."""
        events = conn.execute(
            "SELECT seq, op, label, detail, time FROM teachbot.events WHERE seq > %s ORDER BY seq",
            (self.cursor,),
        ).fetchall()
        if not events and not full:
            return
        self._note(events)
        if full or any(e[1] == "import" for e in events):
            loaded = self._read_rows(conn, self.url)
            if loaded is not None:
                self.learner, self.learner_name, self.descriptor, self.cursor = loaded
            return
        changed = conn.execute(
            "SELECT label, state FROM teachbot.labels WHERE seq > %s", (self.cursor,), binary=True
        ).fetchall()
        for label, state in changed:
            self.learner.set_label_state(label, decode_state(bytes(state)))
        written = {label for label, _ in changed}
        touched = {e[2] for e in events if e[2] is not None}
        touched |= {e[3]["old"] for e in events if "old" in e[3]}
        maybe_gone = sorted((touched - written) & set(self.learner.labels()))
        if maybe_gone:
            present = {
                row[0]
                for row in conn.execute(
                    "SELECT label FROM teachbot.labels WHERE label = ANY(%s)", (maybe_gone,)
                )
            }
            for label in maybe_gone:
                if label not in present:
                    self.learner.forget(label)
        (blob,) = conn.execute(
            "SELECT state FROM teachbot.global_state WHERE id = 0", binary=True
        ).fetchone()
        self.learner.set_global_state(decode_state(bytes(blob)))
        self.cursor = int(events[-1][0])

    def _note(self, events: list[Any]) -> None:
        """Keep the caught-up events for :meth:`follow` (the newest 1,000: a robot that
        follows reads them within a second)."""
        if any(e[1] == "import" for e in events):  # a copy's history comes with it: one event
            events = [e for e in events if e[1] == "import"]
        for seq, op, label, detail, when in events:
            if int(seq) not in self._mine:
                info = detail if isinstance(detail, dict) else json.loads(detail)
                self._followed.append(MemoryEvent(int(seq), float(when), str(op), label, info))
        del self._followed[:-1000]

    def follow(self) -> list[MemoryEvent]:
        """The changes other robots (or processes) committed that this replica took in since
        the last call, oldest first; first drains the notifications (a local socket poll, no
        round trip unless something changed). Nothing while the server is away."""
        self._refresh()
        found, self._followed = self._followed, []
        return found

    def _refresh(self) -> None:
        """Drain this robot's notifications and fetch what the others changed; with the
        server away, answer from the replica as it is (and try again now and then)."""
        if self._closed or self.read_only:
            return
        psycopg = _psycopg()
        if self._listen is None or self._conn is None or self._conn.closed:
            if self._listen is None:
                self._drop()  # both anew, together, off this thread
            try:
                self._reconnect(wait=0.0, force=False)  # never waits: reads go on meanwhile
            except (MemoryUnavailableError, psycopg.Error):
                self._drop()
                return
        try:
            pg = self._listen.pgconn
            pg.consume_input()
            newest = self.cursor
            while (note := pg.notifies()) is not None:
                if note.extra.isdigit():
                    newest = max(newest, int(note.extra))
            if newest > self.cursor:
                with snapshot(self._conn):
                    self._catch_up(self._conn, full=False)
        except (psycopg.Error, AttributeError) as exc:
            log.warning(
                "memory server %s unreachable; answering from the replica: %s", self.path, exc
            )
            self._drop()

    def sync(self) -> int:
        """Catch up with the server now (robots call reads, which do this themselves);
        returns the cursor. Raises MemoryUnavailableError when the server is away."""
        psycopg = _psycopg()
        try:
            conn = self._reconnect(wait=self._attempt_seconds)
            with snapshot(conn):
                self._catch_up(conn, full=False)
        except psycopg.Error as exc:
            raise self._unavailable(exc) from None
        return self.cursor

    # -- transactions -------------------------------------------------------------------

    @contextmanager
    def _begin(self) -> Iterator[_PgTransaction]:
        """Two round trips: ``BEGIN``, the lock and the newest event in one simple query,
        then the writes and ``COMMIT`` in one pipeline."""
        psycopg = _psycopg()
        if self.read_only:
            raise MemoryStoreError(f"{self.path}: opened read-only")
        try:
            conn = self._reconnect()
        except (psycopg.Error, MemoryUnavailableError) as exc:
            raise self._unavailable(exc) from None
        try:
            head, seq = last_row(conn.execute(_BEGIN))
            if int(head) != self.cursor:
                self._catch_up(conn, full=False)
            with conn.pipeline():
                yield _PgTransaction(conn, int(seq))
                conn.execute("COMMIT")
        except BaseException as exc:
            abort(conn)
            if isinstance(exc, psycopg.OperationalError | psycopg.InterfaceError):
                raise self._unavailable(exc) from None
            if isinstance(exc, psycopg.Error):
                raise MemoryStoreError(
                    f"{self.path}: write failed ({redact(str(exc))}); nothing changed"
                ) from None
            raise

    # -- the rest of the API ------------------------------------------------------------

    def events(self, label: str | None = None, limit: int | None = None) -> list[MemoryEvent]:
        """The audit trail, oldest first (the last ``limit`` events)."""
        psycopg = _psycopg()
        query = "SELECT seq, time, op, label, detail FROM teachbot.events"
        args: list[Any] = []
        if label is not None:
            query += " WHERE label = %s OR detail->>'old' = %s"
            args += [label, label]
        query += " ORDER BY seq DESC"
        if limit is not None:
            query += " LIMIT %s"
            args.append(limit)
        try:
            conn = self._conn if self.read_only else self._reconnect(wait=self._attempt_seconds)
            if conn is None:
                return []
            if conn.execute("SELECT to_regclass('teachbot.events')").fetchone()[0] is None:
                return []
            rows = conn.execute(query, args).fetchall()
        except psycopg.Error as exc:
            raise self._unavailable(exc) from None
        return [
            MemoryEvent(int(s), float(t), o, lab, d if isinstance(d, dict) else json.loads(d))
            for s, t, o, lab, d in reversed(rows)
        ]

    def differences(self) -> list[str]:
        """Where this replica differs from the server after a catch-up (empty: none)."""
        psycopg = _psycopg()
        try:
            conn = self._reconnect(wait=self._attempt_seconds)
            with snapshot(conn):
                self._catch_up(conn, full=False)
                rows = conn.execute(
                    "SELECT label, state FROM teachbot.labels", binary=True
                ).fetchall()
                (blob,) = conn.execute(
                    "SELECT state FROM teachbot.global_state WHERE id = 0", binary=True
                ).fetchone()
        except psycopg.Error as exc:
            raise self._unavailable(exc) from None
        found: list[str] = []
        server = {label: decode_state(bytes(state)) for label, state in rows}
        mine = set(self.learner.labels())
        found += [f"missing here: {label}" for label in sorted(set(server) - mine)]
        found += [f"not on the server: {label}" for label in sorted(mine - set(server))]
        for label in sorted(mine & set(server)):
            if not _same(server[label], self.learner.label_state(label)):
                found.append(f"differs: {label}")
        if not _same(decode_state(bytes(blob)), self.learner.global_state()):
            found.append("global state differs")
        return found

    def integrity_check(self) -> str:
        if self.read_only or self._conn is None:
            return "ok"
        found = self.differences()
        return "ok" if not found else "; ".join(found[:5])

    @property
    def _attempt_seconds(self) -> float:
        """How long one reconnection attempt may take (the calls that ask the server
        something explicitly, ``sync``, ``events``, ``differences``, wait for one)."""
        return 2 * max(1, round(self.connect_timeout)) + 1.0

    def close(self) -> None:
        # Offline too: the replica in RAM never holds a change the server refused, and it
        # may hold changes taken in since the last save (a robot stopped in an outage).
        if not self._closed:
            self.save_replica()
        self._closed = True
        self._dialer.close()
        for conn in (self._conn, self._listen):
            if conn is not None:
                try:
                    conn.close()
                except Exception:
                    log.debug("closing the connection failed", exc_info=True)
        self._conn = self._listen = None

    def __enter__(self) -> PostgresMemory:
        return self


def _created(conn: Any) -> str:
    """The server memory's creation stamp."""
    row = conn.execute("SELECT value FROM teachbot.meta WHERE key = 'created'").fetchone()
    return str(row[0]) if row is not None else ""


def _same(a: dict[str, np.ndarray], b: dict[str, np.ndarray]) -> bool:
    return a.keys() == b.keys() and all(
        np.array_equal(np.asarray(a[k]), np.asarray(b[k])) for k in a
    )
