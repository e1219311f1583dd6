"""A link to the fleet's PostgreSQL that drops everything silently (issue 26): real PostgreSQL,
real uvicorn, a real TCP relay that stops forwarding without closing or refusing anything (as a
dead switch does; no root needed). A reconnection attempt then waits out its whole connect
timeout (3 s): no request may wait on it.

Written before the fix; on the unchanged code both tests failed: with the link silent, a
refused learn took 3.0 s (each one made its own connection attempt) and a recognition 3.0 s
(the replica's attempt, once a second, ran on the caller's thread); in the service a refused
teach took 3.0 s, a forget 4.0 s and a thumbnail 3.0 s.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any
from urllib.parse import urlsplit

import numpy as np
import pytest

from tests import postgres_server
from tests.postgres_server import TcpProxy
from tests.test_fleet import BLUE, RED, YELLOW, labels, memory_ok, robot, teach, until, via

pg_server = postgres_server.pg_server
pg_url = postgres_server.pg_url

#: No request may take longer than this once the link is known to be down (the attempts to
#: reconnect take 3 s each, in the background).
QUICK = 1.0
#: The first request after the link went silent finds it out: the statement deadline (3 s).
DETECT = 4.5


def _timed(call: Callable[[], Any]) -> float:
    t0 = time.monotonic()
    call()
    return time.monotonic() - t0


def test_a_silent_link_never_holds_up_the_memory(pg_url: str) -> None:
    from teachbot.memory.persistence import MemoryUnavailableError
    from teachbot.memory.postgres import PostgresMemory

    rng = np.random.default_rng(0)
    proxy = TcpProxy(int(urlsplit(pg_url).port or 5432))
    with PostgresMemory.open(via(pg_url, proxy.port), descriptor="hsv") as memory:
        memory.learn_one(rng.normal(size=8), "cup")
        proxy.blackhole()

        def refused() -> None:
            with pytest.raises(MemoryUnavailableError, match="right now"):
                memory.learn_one(rng.normal(size=8), "ball")

        assert _timed(refused) < DETECT  # the dead connection found out, once
        reads: list[tuple[str, Callable[[], Any]]] = [
            ("predict", lambda: memory.predict_one(rng.normal(size=8))),
            ("follow", memory.follow),
            ("labels", memory.labels),
        ]
        slowest: dict[str, float] = {}
        for calls, seconds in ((reads, 4.0), ([("learn", refused), *reads], 8.0)):
            end = time.monotonic() + seconds  # each spans a reconnection attempt or more
            while time.monotonic() < end:
                for name, call in calls:
                    slowest[name] = max(slowest.get(name, 0.0), _timed(call))
                time.sleep(0.05)
        print("slowest call with the link silent, s:", slowest)
        assert max(slowest.values()) < QUICK, slowest
        assert memory.labels() == ["cup"] and not memory.online

        proxy.restore()
        learned = False

        def retried() -> bool:
            nonlocal learned
            try:
                memory.learn_one(rng.normal(size=8), "ball")
            except MemoryUnavailableError:
                return False
            learned = True
            return True

        until(retried, 8.0)  # back on its own within a reconnection attempt or two
        assert learned and sorted(memory.labels()) == ["ball", "cup"]
    with PostgresMemory.open(pg_url, read_only=True) as server:
        assert sorted(server.labels()) == ["ball", "cup"]  # both acknowledged learns are there


def test_a_silent_link_never_holds_up_the_service(pg_url: str) -> None:
    proxy = TcpProxy(int(urlsplit(pg_url).port or 5432))
    with robot(via(pg_url, proxy.port)) as (_, client):
        assert teach(client, RED, "red cup").status_code == 200
        until(lambda: client.get("/objects/red cup/thumbnail").status_code == 200, 3.0)
        proxy.blackhole()
        t0 = time.monotonic()
        first = teach(client, BLUE, "blue ball")
        assert first.status_code == 503 and time.monotonic() - t0 < 2 * DETECT, first.text
        slowest: dict[str, float] = {}
        statuses: set[int] = set()
        end = time.monotonic() + 8.0
        while time.monotonic() < end:
            for name, call in (
                ("teach", lambda: statuses.add(teach(client, YELLOW, "yellow boat").status_code)),
                ("objects", lambda: client.get("/objects").raise_for_status()),
                ("thumbnail", lambda: client.get("/objects/red cup/thumbnail")),
                ("ready", lambda: client.get("/ready")),
                ("forget", lambda: statuses.add(client.delete("/objects/red cup").status_code)),
            ):
                slowest[name] = max(slowest.get(name, 0.0), _timed(call))
            time.sleep(0.05)
        print("slowest call with the link silent, s:", slowest)
        assert max(slowest.values()) < QUICK, slowest
        assert statuses == {503}
        refused = teach(client, YELLOW, "yellow boat")
        assert refused.headers.get("retry-after") and "out of reach" in refused.json()["error"]
        assert not memory_ok(client) and labels(client) == ["red cup"]
        proxy.restore()
        until(lambda: memory_ok(client), 8.0)
        assert teach(client, BLUE, "blue ball").status_code == 200
        assert labels(client) == ["blue ball", "red cup"]
