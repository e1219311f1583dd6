"""How the fleet's memory talks to its server: the connection options that keep a stalled or
vanished server from freezing a robot, and the one function that takes database passwords out
of every text (issue 27). Kept apart from :mod:`teachbot.memory.postgres`, which uses them."""

from __future__ import annotations

import re
from typing import Any

__all__ = ["STATEMENT_SECONDS", "TCP_OPTIONS", "connection_class", "display_url", "redact"]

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
