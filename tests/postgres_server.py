"""A real PostgreSQL server for the tests (never a mock).

``TEACHBOT_TEST_PG`` names a running server (``.ci/postgres.sh`` starts one and exports it;
with ``TEACHBOT_PG_DIR`` too, the restart test can restart it). Unset, the fixture starts
its own throw-away server with Debian's ``initdb``/``pg_ctl`` (as the ``postgres`` user when
run as root), or skips saying why. Each test gets a fresh database.
"""

from __future__ import annotations

import contextlib
import glob
import os
import shutil
import socket
import subprocess
import tempfile
import uuid
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import urlsplit, urlunsplit

import pytest


@dataclass
class PgServer:
    url: str
    """The maintenance database's URL (``.../postgres``)."""
    datadir: Path | None
    """The cluster folder when these tests control the server (restart), else None."""
    bindir: Path | None

    def url_for(self, database: str) -> str:
        return urlunsplit(urlsplit(self.url)._replace(path=f"/{database}"))

    def _pg_ctl(self, *args: str) -> None:
        if self.datadir is None or self.bindir is None:
            pytest.skip("the server is not ours to restart (set TEACHBOT_PG_DIR)")
        _as_postgres([str(self.bindir / "pg_ctl"), "-D", str(self.datadir), "-w", *args])

    def stop(self) -> None:
        self._pg_ctl("-m", "immediate", "stop")

    def start(self) -> None:
        self._pg_ctl("-l", str(self.datadir.parent / "server.log"), "start")  # type: ignore[union-attr]


def _bindir() -> Path | None:
    for candidate in sorted(glob.glob("/usr/lib/postgresql/*/bin"), reverse=True):
        if Path(candidate, "initdb").is_file():
            return Path(candidate)
    found = shutil.which("initdb")
    return Path(found).parent if found else None


def _as_postgres(argv: list[str]) -> None:
    if os.geteuid() == 0:
        argv = ["runuser", "-u", "postgres", "--", *argv]
    subprocess.run(argv, check=True, capture_output=True, timeout=120)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _start_own(bindir: Path) -> tuple[PgServer, Path]:
    base = Path(tempfile.mkdtemp(prefix="teachbot-pg-"))
    base.chmod(0o755)
    if os.geteuid() == 0:
        shutil.chown(base, "postgres")
    port = _free_port()
    data = base / "data"
    _as_postgres(
        [str(bindir / "initdb"), "-D", str(data), "-A", "trust", "-U", "postgres", "--no-sync"]
    )
    options = f"-p {port} -k {base} -c listen_addresses=127.0.0.1"
    _as_postgres(
        [
            str(bindir / "pg_ctl"),
            *("-D", str(data), "-l", str(base / "server.log"), "-w", "-o", options, "start"),
        ]
    )
    # pg_ctl start without -o later (restart) must keep the port: put it in the config
    with open(data / "postgresql.auto.conf", "a") as conf:
        conf.write(f"port = {port}\nunix_socket_directories = '{base}'\n")
        conf.write("listen_addresses = '127.0.0.1'\n")
    return PgServer(f"postgresql://postgres@127.0.0.1:{port}/postgres", data, bindir), base


@pytest.fixture(scope="session")
def pg_server() -> Iterator[PgServer]:
    psycopg = pytest.importorskip("psycopg", reason="psycopg 3 is not installed")
    url = os.environ.get("TEACHBOT_TEST_PG")
    if url:
        folder = os.environ.get("TEACHBOT_PG_DIR")
        try:
            psycopg.connect(url, connect_timeout=5).close()
        except psycopg.OperationalError as exc:
            pytest.fail(f"TEACHBOT_TEST_PG={url} names no running server: {exc}")
        yield PgServer(url, Path(folder) / "data" if folder else None, _bindir())
        return
    bindir = _bindir()
    if bindir is None:
        pytest.skip(
            "no PostgreSQL server: set TEACHBOT_TEST_PG (see .ci/postgres.sh) or install "
            "Debian's postgresql so that initdb can start one"
        )
    try:
        server, base = _start_own(bindir)
    except (subprocess.CalledProcessError, OSError, KeyError) as exc:
        pytest.skip(f"could not start a PostgreSQL server with {bindir}/initdb: {exc}")
    try:
        yield server
    finally:
        try:
            server._pg_ctl("-m", "immediate", "stop")
        finally:
            shutil.rmtree(base, ignore_errors=True)


@pytest.fixture
def pg_url(pg_server: PgServer) -> Iterator[str]:
    """A fresh, empty database on the test server."""
    import psycopg

    name = f"teachbot_test_{uuid.uuid4().hex[:12]}"
    with psycopg.connect(pg_server.url, autocommit=True) as conn:
        conn.execute(f'CREATE DATABASE "{name}"')
    yield pg_server.url_for(name)
    try:
        with psycopg.connect(pg_server.url, autocommit=True, connect_timeout=10) as conn:
            conn.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')
    except psycopg.OperationalError:
        pass  # the server went away with the test (restart tests clean up themselves)


class TcpProxy:
    """A real TCP relay in front of the server whose link can be cut and restored: a
    network partition for one robot, while the server and the other robots go on.

    :meth:`cut` is a link that fails loudly (connections reset, new ones refused);
    :meth:`blackhole` one that drops everything silently, as a dead switch or a cable pulled
    between two routers does: bytes vanish both ways, open connections stay open, and a new
    connection is taken but never answered (a client waits out its own connect timeout)."""

    def __init__(self, target_port: int) -> None:
        import threading

        self.target_port = target_port
        self._listener = socket.create_server(("127.0.0.1", 0))
        self.port = int(self._listener.getsockname()[1])
        self._open = True
        self._silent = False
        self._sockets: list[socket.socket] = []
        self._held: list[socket.socket] = []  # taken while silent, never answered
        self._lock = threading.Lock()
        threading.Thread(target=self._accept, daemon=True).start()

    def _accept(self) -> None:
        import threading

        while True:
            try:
                client, _ = self._listener.accept()
            except OSError:
                return
            if not self._open:
                client.close()
                continue
            if self._silent:
                with self._lock:
                    self._held.append(client)
                continue
            try:
                upstream = socket.create_connection(("127.0.0.1", self.target_port))
            except OSError:
                client.close()
                continue
            with self._lock:
                self._sockets += [client, upstream]
            for a, b in ((client, upstream), (upstream, client)):
                threading.Thread(target=self._pipe, args=(a, b), daemon=True).start()

    def _pipe(self, source: socket.socket, sink: socket.socket) -> None:
        try:
            while data := source.recv(65536):
                if not self._silent:
                    sink.sendall(data)
        except OSError:
            pass
        finally:
            for s in (source, sink):
                with contextlib.suppress(OSError):
                    s.shutdown(socket.SHUT_RDWR)

    def cut(self) -> None:
        """Drop every open connection and refuse new ones."""
        self._open = False
        with self._lock:
            for s in self._sockets:
                with contextlib.suppress(OSError):
                    s.shutdown(socket.SHUT_RDWR)
                s.close()
            self._sockets.clear()

    def blackhole(self) -> None:
        """Drop every byte from now on, both ways, without closing or refusing anything."""
        self._silent = True

    def restore(self) -> None:
        """Forward again; connections that lost bytes in a blackhole are reset (their
        protocol state is gone), as a router coming back does to a stale TCP stream."""
        if self._silent:
            self._silent = False
            with self._lock:
                for s in self._sockets + self._held:
                    with contextlib.suppress(OSError):
                        s.shutdown(socket.SHUT_RDWR)
                    s.close()
                self._sockets.clear()
                self._held.clear()
        self._open = True

    def url(self, url: str) -> str:
        parts = urlsplit(url)
        return urlunsplit(parts._replace(netloc=f"{parts.username}@127.0.0.1:{self.port}"))

    def close(self) -> None:
        self.cut()
        self._listener.close()
