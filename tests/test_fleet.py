"""Robots on one fleet memory, as a robot engineer meets them (issue 26): real PostgreSQL, real
uvicorn (in this process and as ``teachbot serve`` processes), a real TCP link that is cut.

Written before the fix; on the unchanged code every test here failed: the fresh robot exited
with "memory database: unable to open database file", B's listing kept A's forgotten object and
had no thumbnail of A's, a refused teach was 200, PATCH/DELETE 400, there was no /ready, and
the robot SIGTERMed in the outage came back knowing none of the objects it had learned.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit, urlunsplit

import pytest

from tests import postgres_server
from tests.postgres_server import TcpProxy
from tests.test_service_helpers import ROOT, ServerThread, needs_service, png

needs_service()

import httpx  # noqa: E402

pg_server = postgres_server.pg_server
pg_url = postgres_server.pg_url

RED, BLUE, YELLOW = (200, 30, 30), (30, 40, 200), (220, 210, 30)


@pytest.fixture(autouse=True)
def _env(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    # a fresh robot: its data folder does not exist yet
    monkeypatch.setenv("TEACHBOT_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "fresh" / "data"))


def teach(client: httpx.Client, colour: tuple[int, int, int], name: str, seed: int = 0) -> Any:
    r = client.post("/views", content=png(colour, seed=seed), headers={"content-type": "image/png"})
    assert r.status_code == 200, r.text
    return client.post("/utterances", json={"text": f"this is a {name}"})


def labels(client: httpx.Client) -> list[str]:
    return sorted(o["label"] for o in client.get("/objects").json())


def until(check: Any, seconds: float = 5.0) -> float:
    """Seconds until ``check()`` is true (fails after ``seconds``)."""
    t0 = time.monotonic()
    while not check():
        if time.monotonic() - t0 > seconds:
            raise AssertionError(f"not within {seconds} s")
        time.sleep(0.02)
    return time.monotonic() - t0


def memory_ok(client: httpx.Client) -> bool:
    """/ready's memory check (these robots load no models: /ready as a whole is 503)."""
    return bool(client.get("/ready").json()["checks"]["memory"]["ok"])


def via(url: str, port: int) -> str:
    parts = urlsplit(url)
    return urlunsplit(parts._replace(netloc=f"{parts.username}@127.0.0.1:{port}"))


@contextmanager
def robot(url: str) -> Iterator[tuple[ServerThread, httpx.Client]]:
    with ServerThread(url) as server, httpx.Client(base_url=server.url, timeout=30) as client:  # type: ignore[arg-type]
        yield server, client


def serve(url: str, *extra: str) -> tuple[subprocess.Popen[str], str]:
    proc = subprocess.Popen(
        [sys.executable, "-m", "teachbot", "serve", "--port", "0", "--memory", url, *extra],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=ROOT,
    )
    assert proc.stdout is not None and proc.stderr is not None
    line = proc.stdout.readline()
    if not line:
        raise AssertionError(f"serve exited {proc.wait()}: {proc.stderr.read()}")
    return proc, json.loads(line)["url"]


def test_a_fresh_robot_starts_on_the_fleet_memory(pg_url: str, tmp_path: Path) -> None:
    proc, url = serve(pg_url)  # preloaded: ready as soon as it prints its start line
    try:
        with httpx.Client(base_url=url, timeout=30) as client:
            ready = client.get("/ready")
            assert ready.status_code == 200, ready.text
            assert all(check["ok"] for check in ready.json()["checks"].values())
            assert teach(client, RED, "red cup").status_code == 200
            assert client.get("/objects/red cup/thumbnail").status_code == 200
    finally:
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(30) == -signal.SIGTERM  # graceful, then re-raised (uvicorn)
    # the Wyoming server starts on it too
    wy = subprocess.Popen(
        [sys.executable, "-m", "teachbot", "wyoming", "--uri", "tcp://127.0.0.1:0",
         "--memory", pg_url],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT,
    )  # fmt: skip
    try:
        assert wy.stdout is not None and wy.stderr is not None
        line = wy.stdout.readline()
        assert line, wy.stderr.read()
        assert json.loads(line)["uri"].startswith("tcp://")
    finally:
        wy.send_signal(signal.SIGTERM)
        wy.wait(30)


def test_every_robot_follows_the_others(pg_url: str) -> None:
    from websockets.sync.client import connect

    with robot(pg_url) as (_, ca), robot(pg_url) as (b, cb):
        events = connect(b.url.replace("http", "ws") + "/events", open_timeout=5)
        with events:
            assert teach(ca, YELLOW, "yellow boat").status_code == 200
            assert until(lambda: labels(cb) == ["yellow boat"], 1.0) < 1.0
            learned = _next_memory(events)
            assert learned["op"] == "learn" and learned["label"] == "yellow boat"
            assert learned["origin"] == "fleet"
            thumb = cb.get("/objects/yellow boat/thumbnail")  # A's picture, from the database
            assert thumb.status_code == 200 and thumb.content[:2] == b"\xff\xd8"
            assert [o["label"] for o in cb.get("/state").json()["objects"]] == ["yellow boat"]

            assert ca.patch("/objects/yellow boat", json={"label": "the boat"}).status_code == 200
            assert labels(ca) == ["boat"]  # "the" taken off, as the dialogue takes names
            until(lambda: labels(cb) == ["boat"], 1.0)
            renamed = _next_memory(events)
            assert (renamed["op"], renamed["old_label"], renamed["label"]) == (
                "rename", "yellow boat", "boat",
            )  # fmt: skip
            until(lambda: cb.get("/objects/boat/thumbnail").status_code == 200, 2.0)

            assert ca.delete("/objects/boat").status_code == 200
            until(lambda: labels(cb) == [], 1.0)
            assert _next_memory(events)["op"] == "forget"
            assert cb.delete("/objects/boat").status_code == 404

            assert teach(ca, BLUE, "blue ball").status_code == 200
            until(lambda: labels(cb) == ["blue ball"], 1.0)
            r = cb.delete("/objects/blue ball")  # B forgets what A learned
            assert r.status_code == 200, r.text
            until(lambda: labels(ca) == [], 1.0)
            assert [m["type"] for m in cb.get("/history").json()].count("memory") >= 4


def _next_memory(ws: Any) -> dict[str, Any]:
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline:
        message = json.loads(ws.recv(timeout=5))
        if message["type"] == "memory":
            return message  # type: ignore[no-any-return]
    raise AssertionError("no memory event")


def test_an_outage_is_visible(pg_server: Any, pg_url: str) -> None:
    proxy = TcpProxy(int(urlsplit(pg_url).port or 5432))
    with robot(via(pg_url, proxy.port)) as (_, client):
        assert teach(client, RED, "red cup").status_code == 200
        assert memory_ok(client)
        proxy.cut()
        until(lambda: not memory_ok(client), 5.0)
        assert client.get("/ready").status_code == 503
        ready = client.get("/ready").json()
        assert not ready["ready"] and "out of reach" in ready["checks"]["memory"]["reason"]
        assert client.get("/health").json() == {"ok": True}  # liveness: the process answers
        refused = teach(client, BLUE, "blue ball")
        assert refused.status_code == 503, refused.text
        body = refused.json()
        assert "out of reach" in body["error"] and body["errors"]
        assert "right now" in body["reply"]  # the robot said so too
        assert client.patch("/objects/red cup", json={"label": "mug"}).status_code == 503
        assert client.delete("/objects/red cup").status_code == 503
        assert labels(client) == ["red cup"]
        proxy.restore()
        until(lambda: memory_ok(client), 10.0)
        assert teach(client, BLUE, "blue ball").status_code == 200
        assert labels(client) == ["blue ball", "red cup"]


def test_a_robot_stopped_in_an_outage_keeps_what_it_knew(pg_url: str, tmp_path: Path) -> None:
    proxy = TcpProxy(int(urlsplit(pg_url).port or 5432))
    url = via(pg_url, proxy.port)
    names = [f"object {n}" for n in range(6)]
    proc, base = serve(url, "--no-preload")
    try:
        with httpx.Client(base_url=base, timeout=30) as client:
            for n, name in enumerate(names):
                assert teach(client, (40 * n, 200 - 30 * n, 90), name, seed=n).status_code == 200
            proxy.cut()
            until(lambda: not memory_ok(client), 5.0)
    finally:
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(30) == -signal.SIGTERM  # graceful, then re-raised (uvicorn)
    again, base = serve(url, "--no-preload")  # restarted while the server is still away
    try:
        with httpx.Client(base_url=base, timeout=30) as client:
            assert labels(client) == sorted(names)
            assert not memory_ok(client)
    finally:
        again.send_signal(signal.SIGTERM)
        again.wait(30)


def test_memory_copy_keeps_each_objects_history(tmp_path: Path, pg_url: str) -> None:
    import numpy as np

    from teachbot.agent.cli import main
    from teachbot.memory import MemoryStore
    from teachbot.memory.postgres import PostgresMemory

    rng = np.random.default_rng(0)
    source = tmp_path / "robot.sqlite"
    with MemoryStore.open(source, descriptor="hsv") as lite:
        for label in ("cup", "cup", "ball", "boat"):
            lite.learn_one(rng.normal(size=8), label)
        lite.forget("ball")
        lite.relabel("boat", "yellow boat")
        before = [(e.op, e.label, e.detail.get("old")) for e in lite.events()]
    assert main(["memory", "copy", str(source), pg_url]) == 0
    with PostgresMemory.open(pg_url) as pg:
        trail = pg.events()
        assert [(e.op, e.label, e.detail.get("old")) for e in trail[:-1]] == before
        assert trail[-1].op == "import"
        assert all(e.detail["copied"]["from"] == str(source) for e in trail[:-1])
        assert [e.op for e in pg.events(label="cup")] == ["learn", "learn"]
        assert sorted(pg.labels()) == ["cup", "yellow boat"]
    back = tmp_path / "back.sqlite"
    assert main(["memory", "copy", pg_url, str(back)]) == 0
    with MemoryStore.open(back, read_only=True) as again:
        ops = [e.op for e in again.events()]
        assert ops == [*[op for op, _, _ in before], "import", "import"]
        assert [e.op for e in again.events(label="yellow boat")] == ["relabel"]


def test_a_robot_that_was_asked_nothing_keeps_what_the_fleet_taught(pg_url: str) -> None:
    proxy = TcpProxy(int(urlsplit(pg_url).port or 5432))
    quiet = via(pg_url, proxy.port)
    b, _ = serve(quiet, "--no-preload")  # B: never asked anything
    try:
        with robot(pg_url) as (_, a):
            assert teach(a, YELLOW, "yellow boat").status_code == 200
            time.sleep(1.0)  # B follows on its own
        proxy.cut()
        time.sleep(0.5)
    finally:
        b.send_signal(signal.SIGTERM)
        assert b.wait(30) == -signal.SIGTERM
    again, url = serve(quiet, "--no-preload")  # restarted in the outage
    try:
        with httpx.Client(base_url=url, timeout=30) as client:
            assert labels(client) == ["yellow boat"]
    finally:
        again.send_signal(signal.SIGTERM)
        again.wait(30)


def test_memory_copy_keeps_the_thumbnails(tmp_path: Path, pg_url: str) -> None:
    """Written before the fix: on the unchanged code the copy's robot had no picture (404)."""
    from teachbot.agent.cli import main

    source, back = tmp_path / "robot.sqlite", tmp_path / "back.sqlite"
    with robot(source) as (_, client):  # type: ignore[arg-type]
        for colour, name in ((RED, "red cup"), (BLUE, "blue ball"), (YELLOW, "yellow boat")):
            assert teach(client, colour, name).status_code == 200
        assert client.delete("/objects/blue ball").status_code == 200
        until(lambda: client.get("/objects/yellow boat/thumbnail").status_code == 200, 3.0)
        pictures = {n: client.get(f"/objects/{n}/thumbnail").content for n in labels(client)}
    assert sorted(pictures) == ["red cup", "yellow boat"]
    assert main(["memory", "copy", str(source), pg_url]) == 0
    with robot(pg_url) as (_, client):
        for name, jpeg in pictures.items():
            got = client.get(f"/objects/{name}/thumbnail")
            assert got.status_code == 200 and got.content == jpeg, name
        assert client.get("/objects/blue ball/thumbnail").status_code == 404
    assert main(["memory", "copy", pg_url, str(back)]) == 0
    with robot(back) as (_, client):  # type: ignore[arg-type]
        for name, jpeg in pictures.items():
            assert client.get(f"/objects/{name}/thumbnail").content == jpeg, name
