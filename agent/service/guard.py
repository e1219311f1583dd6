"""Who may call the service, checked before routing and before the token: the ``Host`` a
request carries (DNS rebinding), the ``Origin`` of a page that would change something, and
the size of the request line and headers."""

from __future__ import annotations

import contextlib
import ipaddress
import socket

from starlette.datastructures import Headers
from starlette.responses import JSONResponse
from starlette.types import ASGIApp, Receive, Scope, Send

__all__ = ["MAX_HEADERS", "Hosts", "allowed_hosts", "is_loopback", "same_origin"]

#: The request line and headers may be this large; more is 431 (h11 cuts them off at this
#: size while they arrive).
MAX_HEADERS = 64 * 1024


def is_loopback(host: str) -> bool:
    """True for ``localhost`` and loopback addresses (127.0.0.0/8, ::1)."""
    if host.strip().lower() == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


class Hosts:
    """The ``Host`` names a request may carry: the names the service listens under. A web page
    on another name (``evil.example``, resolved to 127.0.0.1 by its owner: DNS rebinding)
    carries its own name, and is refused before anything else."""

    def __init__(self, names: set[str], any_address: bool) -> None:
        self.names = frozenset(n.lower() for n in names)
        self.any_address = any_address
        """Listening on every address (0.0.0.0, ::): any IP literal is the machine itself
        (no page can make a browser send an IP literal it did not connect to)."""

    def allows(self, header: str | None) -> bool:
        if header is None:  # HTTP/1.0 without Host: not a browser
            return True
        name = _host_name(header)
        if name in self.names:
            return True
        if self.any_address:
            with contextlib.suppress(ValueError):
                ipaddress.ip_address(name)
                return True
        return False


def _host_name(header: str) -> str:
    """``Host`` without its port, lower case, brackets and a trailing dot removed."""
    text = header.strip().lower()
    if text.startswith("["):
        text = text[1 : text.find("]")] if "]" in text else text[1:]
    elif text.count(":") == 1:
        text = text.split(":")[0]
    return text.rstrip(".")


def allowed_hosts(host: str) -> Hosts:
    """The :class:`Hosts` of a service listening on ``host``: loopback answers to
    ``localhost`` and every loopback address; one address to itself (and the machine's
    names); a wildcard (``0.0.0.0``, ``::``) to any address and the machine's names."""
    bare = host.strip("[]").lower()
    names = {bare}
    if is_loopback(bare):
        return Hosts({"localhost", "127.0.0.1", "::1", bare}, any_address=False)
    wildcard = bare in ("0.0.0.0", "::", "")
    names |= {"localhost", socket.gethostname(), socket.getfqdn()}
    names |= {f"{n}.local" for n in list(names) if n and "." not in n}
    return Hosts(names, any_address=wildcard)


def same_origin(headers: Headers) -> bool:
    """A browser names the page that sends a request in ``Origin``: another site's page must
    not teach the robot or read its events (programs send no Origin and pass)."""
    origin = headers.get("origin")
    if origin is None:
        return True
    from urllib.parse import urlparse

    return urlparse(origin).netloc == headers.get("host", "")


def _header_bytes(scope: Scope) -> int:
    """The request line and headers' size as sent (give or take the separators)."""
    size = len(scope.get("raw_path") or b"") + len(scope.get("query_string") or b"") + 16
    return size + sum(len(k) + len(v) + 4 for k, v in scope.get("headers", ()))


class Guard:
    """Before routing and before the token: headers over :data:`MAX_HEADERS` (431), a ``Host``
    the service does not listen under (400, HTTP and WebSocket: DNS rebinding), and a page of
    another origin posting, patching or deleting (403). Plain ASGI: Starlette's
    ``@app.middleware("http")`` runs every request through task groups and memory streams, a
    cost measured on every answer under load (docs/embedding.md)."""

    def __init__(self, app: ASGIApp, hosts: Hosts) -> None:
        self.app = app
        self.hosts = hosts

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        headers = Headers(scope=scope)
        refused: tuple[int, str] | None = None
        if _header_bytes(scope) > MAX_HEADERS:
            refused = 431, f"request headers over {MAX_HEADERS // 1024} KiB"
        elif not self.hosts.allows(headers.get("host")):
            refused = 400, "unknown Host: this service answers only to the names it listens on"
        elif (
            scope["type"] == "http"
            and scope["method"] not in ("GET", "HEAD", "OPTIONS")
            and not same_origin(headers)
        ):
            refused = 403, "cross-origin request refused (the live view is same-origin)"
        if refused is None:
            await self.app(scope, receive, send)
        elif scope["type"] == "websocket":
            await send({"type": "websocket.close", "code": 1008, "reason": refused[1]})
        else:
            await JSONResponse({"error": refused[1]}, status_code=refused[0])(scope, receive, send)
