"""How the fleet's memory talks to its server: the connection options that keep a stalled or
vanished server from freezing a robot, the reconnection attempts that run beside the requests
instead of in their way (issue 26), and the one function that takes database passwords out of
every text (issue 27). Kept apart from :mod:`teachbot.memory.postgres`, which uses them."""

from __future__ import annotations

import contextlib
import logging
import re
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

__all__ = [
    "STATEMENT_SECONDS",
    "TCP_OPTIONS",
    "Dialer",
    "abort",
    "connection_class",
    "display_url",
    "last_row",
    "redact",
    "snapshot",
]

log = logging.getLogger(__name__)

#: Seconds one exchange with the server may take: the server's ``statement_timeout`` (a slow
#: query) and the client's own deadline on every wait (a frozen server enforces nothing: a
#: SIGSTOPped or hung host still ACKs TCP, so neither it nor keepalives would end the wait).
STATEMENT_SECONDS = 3.0
#: TCP keepalives and a send timeout, so a vanished peer (cable, host gone) is noticed in
#: seconds on idle and busy connections alike, not after the kernel's two hours.
TCP_OPTIONS = {
    "keepalives": 1,
    "keepalives_idle": 5,
    "keepalives_interval": 2,
    "keepalives_count": 2,
    "tcp_user_timeout": int(STATEMENT_SECONDS * 1000),
}

#: A password in a server URL's user part (``user:secret@``), or as a ``password=`` /
#: ``sslpassword=`` query parameter or libpq keyword, wherever it stands in a text.
_SECRET = re.compile(
    r"(?P<user>postgres(?:ql)?://[^:/?#@\s\"']*):[^\s\"']*@"
    r"|(?P<key>\b(?:ssl)?password\s*=\s*)(?:'(?:[^'\\]|\\.)*'|[^\s&#;,'\"]*)",
    re.IGNORECASE,
)


def redact(text: str) -> str:
    """``text`` with every database password taken out: ``user:secret@`` -> ``user@``,
    ``password=secret`` -> ``password=***``. The one function every URL, error and log line
    that may name a server memory goes through (docs/embedding.md: secrets appear nowhere)."""
    return _SECRET.sub(
        lambda m: f"{m['user']}@" if m["user"] is not None else f"{m['key']}***", text
    )


def display_url(url: str) -> str:
    """The URL without its password, for messages and ``memory show``."""
    return redact(url)


_DEADLINED: Any = None


def connection_class(psycopg: Any) -> Any:
    """psycopg's Connection whose every wait ends after :data:`STATEMENT_SECONDS` with an
    OperationalError (``_WaitTimeout``), which the store treats as the server being away."""
    global _DEADLINED
    if _DEADLINED is None:

        class DeadlinedConnection(psycopg.Connection):
            def wait(self, gen: Any, interval: float = 0.1, timeout: float | None = None) -> Any:
                return super().wait(
                    gen, interval, STATEMENT_SECONDS if timeout is None else timeout
                )

        _DEADLINED = DeadlinedConnection
    return _DEADLINED


class Dialer:
    """Connection attempts on a thread of their own, one at a time, so that no caller waits
    on one: over a link that drops packets silently an attempt waits out its whole connect
    timeout (3 s), and a robot's requests must not (issue 26). ``connect`` makes whatever the
    caller needs (a connection, or a pair of them) and may raise; :meth:`take` hands over
    what the last attempt made, or starts one."""

    def __init__(self, connect: Callable[[], Any], retry: float, failed: bool = False) -> None:
        """``retry``: seconds after a failed attempt before :meth:`take` starts another
        unless ``force``d. ``failed``: count as having just failed (the first attempt waits)."""
        self._connect = connect
        self.retry = retry
        self._lock = threading.Lock()
        self._thread: threading.Thread | None = None
        self._result: Any = None  # what the finished attempt made, or the error it raised
        self._done = threading.Event()
        self._failed_at = time.monotonic() if failed else -float("inf")
        self._started = -float("inf")  # when the attempt under way (or the last one) began
        self._closed = False

    def take(self, wait: float = 0.0, force: bool = False) -> Any:
        """What the last attempt made (handed over once), or the error it raised, or None
        while none has finished. Starts an attempt when none is running and either ``force``
        or ``retry`` seconds have passed since the last failure; waits for it until ``wait``
        seconds after it started (an attempt that has not connected by then is one that waits
        out its timeout: the caller goes on at once)."""
        with self._lock:
            if self._closed:
                return None
            due = force or time.monotonic() >= self._failed_at + self.retry
            if self._thread is None and not self._done.is_set() and due:
                self._thread = threading.Thread(
                    target=self._attempt, name="teachbot-pg-connect", daemon=True
                )
                self._started = time.monotonic()
                self._thread.start()
            remaining = self._started + wait - time.monotonic()
        if remaining > 0:
            self._done.wait(remaining)
        with self._lock:
            if not self._done.is_set():
                return None
            result, self._result = self._result, None
            self._done.clear()
            if isinstance(result, BaseException):
                self._failed_at = time.monotonic()
            return result

    @property
    def trying(self) -> bool:
        """An attempt is under way."""
        with self._lock:
            return self._thread is not None

    def _attempt(self) -> None:
        try:
            result: Any = self._connect()
        except BaseException as exc:  # handed to the caller of take()
            result = exc
        with self._lock:
            self._thread = None
            if self._closed:  # nobody will take it
                _close_all(result)
                return
            self._result = result
            self._done.set()

    def close(self) -> None:
        """No more attempts; one under way closes what it makes."""
        with self._lock:
            self._closed = True
            result, self._result = self._result, None
            self._done.clear()
        _close_all(result)


def _close_all(made: Any) -> None:
    for conn in made if isinstance(made, tuple) else (made,):
        close = getattr(conn, "close", None)
        if callable(close):
            with contextlib.suppress(Exception):  # a broken socket may fail to close
                close()


def last_row(cursor: Any) -> Any:
    """The first row of the last result of a multi-statement query."""
    row = None
    for result in cursor.results():
        if result.description is not None:
            row = result.fetchone()
    return row


def abort(conn: Any) -> None:
    """End a failed transaction if the connection still stands (the server ends it
    itself when the connection is gone)."""
    from psycopg import pq

    if conn.closed or conn.broken:
        return
    try:
        if conn.info.transaction_status != pq.TransactionStatus.IDLE:
            conn.execute("ROLLBACK")
    except Exception:
        log.debug("rollback after a failed change failed", exc_info=True)


@contextmanager
def snapshot(conn: Any) -> Iterator[None]:
    """A read-only transaction that sees one snapshot for all its statements."""
    with conn.transaction():
        conn.execute("SET TRANSACTION ISOLATION LEVEL REPEATABLE READ READ ONLY")
        yield
