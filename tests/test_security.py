"""Hostile callers of ``teachbot serve`` (issue 27), against the real ``teachbot serve`` process
on loopback: DNS rebinding (a ``Host`` the service does not listen under), header floods and
slow headers, JSON that breaks parsers, text that cannot be encoded, and Wyoming off loopback.

First run on the unchanged code (eade909): the rebinding DELETE forgot the mug (200), a 70 KiB
header was answered 200, a slow-header connection was still open after 12 s, the surrogate
teach answered 500 with the mug learned, the deep and the 5,000-digit JSON answered 500, and
``wyoming --uri tcp://0.0.0.0:0`` started with no warning.
"""

from __future__ import annotations

import contextlib
import json
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from urllib.parse import urlsplit

import pytest

from tests.test_service_helpers import ROOT, needs_service, png, serve_process

needs_service()

import httpx  # noqa: E402

RED = (200, 30, 30)


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    tmp = tmp_path_factory.mktemp("security")
    env = {"TEACHBOT_CACHE_DIR": str(tmp / "cache"), "XDG_DATA_HOME": str(tmp / "data")}
    proc, url = serve_process(tmp / "memory.sqlite", env=env)
    try:
        yield url
    finally:
        proc.terminate()
        proc.wait(30)


def teach_mug(client: httpx.Client) -> None:
    r = client.post("/views", content=png(RED), headers={"content-type": "image/png"})
    assert r.status_code == 200, r.text
    r = client.post("/utterances", json={"text": "this is a mug"})
    assert r.status_code == 200, r.text
    assert "mug" in labels(client)


def labels(client: httpx.Client) -> set[str]:
    return {o["label"] for o in client.get("/objects").json()}


def raw_request(url: str, data: bytes, timeout: float = 10.0) -> bytes:
    """Send ``data`` on a fresh connection; what the server answered before closing."""
    parts = urlsplit(url)
    with socket.create_connection((parts.hostname, parts.port), timeout=timeout) as sock:
        with contextlib.suppress(BrokenPipeError, ConnectionResetError):
            sock.sendall(data)  # the server may close it while we are still sending: refused
        chunks = []
        try:
            while chunk := sock.recv(65536):
                chunks.append(chunk)
                if b"\r\n\r\n" in b"".join(chunks):
                    break
        except (ConnectionResetError, TimeoutError):
            pass
    return b"".join(chunks)


def test_dns_rebinding_another_host_name_is_refused(server: str) -> None:
    from websockets.exceptions import InvalidStatus
    from websockets.sync.client import connect

    port = urlsplit(server).port
    evil = {"host": f"evil.example:{port}", "origin": f"http://evil.example:{port}"}
    with httpx.Client(base_url=server) as client:
        teach_mug(client)
        for method, path in (("DELETE", "/objects/mug"), ("GET", "/objects"), ("GET", "/state")):
            r = client.request(method, path, headers=evil)
            assert r.status_code == 400 and "Host" in r.json()["error"], (path, r.text)
        r = client.post("/utterances", json={"text": "forget the mug"}, headers=evil)
        assert r.status_code == 400
        assert "mug" in labels(client)
        with pytest.raises(InvalidStatus):
            connect(server.replace("http", "ws") + "/events", additional_headers=evil)
        for host in (f"localhost:{port}", f"127.0.0.1:{port}", "localhost"):
            assert client.get("/health", headers={"host": host}).status_code == 200, host
        with connect(server.replace("http", "ws") + "/events"):
            pass  # the own name still opens the event stream


def test_headers_over_64_kib_are_refused(server: str) -> None:
    big = b"x" * (70 * 1024)
    for name in (b"X-Big", b"Authorization"):
        answer = raw_request(server, b"GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n" + name
                             + b": " + big + b"\r\n\r\n")  # fmt: skip
        assert answer.startswith(b"HTTP/1.1 4"), answer[:80]
    # a header streamed far past the limit is cut off while it arrives, not buffered
    parts = urlsplit(server)
    with socket.create_connection((parts.hostname, parts.port), timeout=10) as sock:
        sock.sendall(b"GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: ")
        sent, refused = 0, False
        while sent < 8 * 1024 * 1024:
            try:
                sock.sendall(b"y" * 65536)
            except (BrokenPipeError, ConnectionResetError):
                refused = True
                break
            sent += 65536
        assert refused, "8 MiB of one header were taken in"
        assert sent < 4 * 1024 * 1024  # what the kernel buffers on loopback, not the server
    ok = raw_request(server, b"GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Ok: "
                     + b"z" * 8000 + b"\r\n\r\n")  # fmt: skip
    assert ok.startswith(b"HTTP/1.1 200"), ok[:80]


def test_a_slow_header_connection_is_closed(server: str) -> None:
    from teachbot.agent.service.http import HEADER_TIMEOUT

    parts = urlsplit(server)
    with socket.create_connection((parts.hostname, parts.port), timeout=HEADER_TIMEOUT + 5) as s:
        s.sendall(b"GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n")
        started = time.monotonic()
        for _ in range(int(HEADER_TIMEOUT) + 3):
            try:
                s.sendall(b"X: y\r\n")  # one header a second: never done
            except (BrokenPipeError, ConnectionResetError):
                break
            time.sleep(1.0)
        s.settimeout(3)
        try:
            rest = s.recv(100)
        except ConnectionResetError:
            rest = b""
        assert rest == b"", rest
        assert time.monotonic() - started < HEADER_TIMEOUT + 4


def test_unencodable_text_is_refused_before_anything_changes(server: str) -> None:
    with httpx.Client(base_url=server) as client:
        before = labels(client)
        r = client.post("/views", content=png(RED, seed=3), headers={"content-type": "image/png"})
        assert r.status_code == 200
        for text in ("this is a kettle\\ud800", "this is a \\udcffkettle"):
            body = ('{"text": "' + text + '"}').encode("ascii")
            r = client.post("/utterances", content=body,
                            headers={"content-type": "application/json"})  # fmt: skip
            assert r.status_code == 400 and "error" in r.json(), r.text
        assert labels(client) == before
        teach_mug(client)
        r = client.patch("/objects/mug", content=b'{"label": "cup\\udcff"}',
                         headers={"content-type": "application/json"})  # fmt: skip
        assert r.status_code == 400, r.text
        assert "mug" in labels(client)


def test_json_that_breaks_parsers_is_400(server: str) -> None:
    deep = b"[" * 20_000 + b"]" * 20_000
    nested_text = b'{"text": ' + b"[" * 20_000 + b"]" * 20_000 + b"}"
    digits = b'{"text": ' + b"9" * 5000 + b"}"
    with httpx.Client(base_url=server) as client:
        for body in (deep, nested_text, digits, b'{"label": ' + b"1" * 5000 + b"}"):
            for method, path in (("POST", "/utterances"), ("PATCH", "/objects/mug")):
                r = client.request(method, path, content=body,
                                   headers={"content-type": "application/json"})  # fmt: skip
                assert r.status_code == 400 and "error" in r.json(), (path, r.text[:200])
        assert client.get("/health").status_code == 200


@pytest.mark.parametrize(
    "argv",
    [
        ["wyoming", "--uri", "tcp://0.0.0.0:0"],
        ["wyoming", "--uri", "tcp://[::]:0"],
        ["serve", "--port", "0", "--wyoming", "tcp://0.0.0.0:0"],
        [
            "serve",
            "--host",
            "0.0.0.0",
            "--token",
            "t" * 24,
            "--port",
            "0",
            "--wyoming",
            "tcp://[::]:0",
        ],
    ],
)
def test_wyoming_off_loopback_needs_the_opt_in(
    argv: list[str], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from teachbot.agent.cli import main

    memory = tmp_path / "m.sqlite"
    assert main([*argv, "--memory", str(memory)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "--wyoming-unauthenticated" in err, err
    assert not memory.exists()


def test_wyoming_off_loopback_with_the_opt_in_warns(tmp_path: Path) -> None:
    proc = subprocess.Popen(
        [sys.executable, "-m", "teachbot", "wyoming", "--uri", "tcp://0.0.0.0:0",
         "--wyoming-unauthenticated", "--memory", str(tmp_path / "m.sqlite")],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT,
    )  # fmt: skip
    try:
        assert proc.stdout is not None and proc.stderr is not None
        started = json.loads(proc.stdout.readline())
        assert started["uri"].startswith("tcp://0.0.0.0:")
    finally:
        proc.terminate()
        _, err = proc.communicate(timeout=30)
    assert "no authentication" in err, err


def test_a_wyoming_transcript_with_a_lone_surrogate_is_an_error_event(tmp_path: Path) -> None:
    import asyncio

    from tests.test_wyoming import wyoming_server

    async def scenario(host: str, port: int) -> list[dict]:
        reader, writer = await asyncio.open_connection(host, port)
        answers = []
        for text in ("this is a mug\\ud800", "what do you know?"):
            line = '{"type": "transcript", "data": {"text": "' + text + '"}}\n'
            writer.write(line.encode("ascii"))
            await writer.drain()
            answers.append(json.loads(await asyncio.wait_for(reader.readline(), 30)))
            length = answers[-1].get("data_length") or 0
            if length:
                answers[-1]["data"] = json.loads(await reader.readexactly(length))
        writer.close()
        return answers

    with wyoming_server(tmp_path) as (host, port):
        refused, still = asyncio.run(scenario(host, port))
    assert refused["type"] == "error" and "surrogate" in refused["data"]["text"], refused
    assert still["type"] in ("handled", "not-handled"), still
