"""The fleet's memory with hostile conditions (issue 27), against a real PostgreSQL server: the
server frozen (SIGSTOP of every server process, as a hung host) and passwords in URLs.

First run on the unchanged code (eade909): with the server stopped, the first ``learn_one``
blocked until the server came back (that run had no timer to resume it and was killed after
200 s; 29,978 ms of a 30 s stall in the issue), and a URL's ``?password=`` came out whole in
``memory show``'s ``path`` and in ``serve``'s start line.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from teachbot.memory.persistence import MemoryUnavailableError
from teachbot.memory.postgres import PostgresMemory
from tests import postgres_server
from tests.postgres_server import PgServer
from tests.test_postgres_faults import check_server

pg_server = postgres_server.pg_server
pg_url = postgres_server.pg_url

ROOT = Path(__file__).resolve().parents[1]
STALL = float(os.environ.get("TEACHBOT_STALL_SECONDS", "12"))


def server_pids(server: PgServer) -> list[int]:
    """The postmaster and every process it started (backends, writers, the checkpointer)."""
    if server.datadir is None:
        pytest.skip("the server is not ours to stop (set TEACHBOT_PG_DIR)")
    head = int((server.datadir / "postmaster.pid").read_text().split()[0])
    pids = [head]
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == head:
                pids.append(int(entry.name))
    return pids


def test_a_frozen_server_never_freezes_the_robot(pg_server: PgServer, pg_url: str) -> None:
    rng = np.random.default_rng(0)
    acked: set[int] = set()
    with PostgresMemory.open(pg_url, params={"cap": 4}) as robot:
        for i in range(3):
            acked.add(robot.learn_one(rng.random(16), f"object {i}"))
        probe = rng.random(16)
        pids = server_pids(pg_server)

        def resume() -> None:
            for pid in pids:
                with contextlib.suppress(ProcessLookupError):
                    os.kill(pid, signal.SIGCONT)

        for pid in pids:
            os.kill(pid, signal.SIGSTOP)
        thaw = threading.Timer(STALL, resume)  # the server comes back even if a call hangs
        thaw.start()
        thawed = time.monotonic() + STALL
        worst, learned, refused, answered = 0.0, 0, 0, 0
        try:
            end = time.monotonic() + STALL - 1
            while time.monotonic() < end:
                started = time.monotonic()
                try:
                    acked.add(robot.learn_one(rng.random(16), "object 0"))
                    learned += time.monotonic() < thawed  # not one that waited for the thaw
                except MemoryUnavailableError as exc:
                    assert "nothing was changed" in str(exc)
                    refused += 1
                worst = max(worst, time.monotonic() - started)
                for _ in range(5):  # the robot keeps answering from its replica
                    started = time.monotonic()
                    assert robot.predict_one(probe) is not None
                    answered += 1
                    worst = max(worst, time.monotonic() - started)
        finally:
            thaw.cancel()
            resume()
        print(f"stall: worst call {worst:.2f} s, {refused} learns refused, {answered} answers")
        assert worst < 5.0, f"one call took {worst:.1f} s during the stall"
        assert refused >= 1 and learned == 0
        assert answered >= 10
        deadline = time.monotonic() + 20
        while True:  # the server is back: learning works again
            try:
                acked.add(robot.learn_one(rng.random(16), "object 1"))
                break
            except MemoryUnavailableError:
                assert time.monotonic() < deadline, "the robot never learned again"
                time.sleep(0.5)
    check_server(pg_url, acked)


def test_passwords_never_appear(
    pg_url: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from teachbot.agent.cli import main

    secret_url = pg_url.replace("postgresql://postgres@", "postgresql://postgres:hunter2@")
    query_url = pg_url + "?password=hunter2"
    for url in (secret_url, query_url):
        assert main(["memory", "--memory", url, "show"]) == 0
        out = capsys.readouterr()
        assert "hunter2" not in out.out + out.err
        assert json.loads(out.out)["path"].startswith("postgresql://postgres@")
    for bad in (
        "postgresql://postgres:hunter2@127.0.0.1:1/db",
        "postgresql://postgres:hunter2@[::1/db",
        "postgresql://postgres@127.0.0.1:1/db?password=hunter2&bogus=1",
    ):
        assert main(["memory", "--memory", bad, "list"]) == 2
        err = capsys.readouterr().err
        assert "hunter2" not in err and len(err.strip().splitlines()) == 1, err
    (tmp_path / "data" / "teachbot").mkdir(parents=True)
    env = {
        **os.environ,
        "TEACHBOT_CACHE_DIR": str(tmp_path / "cache"),
        "XDG_DATA_HOME": str(tmp_path / "data"),
    }
    proc = subprocess.Popen(
        [sys.executable, "-m", "teachbot", "serve", "--port", "0", "--memory", query_url],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT, env=env,
    )  # fmt: skip
    try:
        assert proc.stdout is not None
        line = proc.stdout.readline()
    finally:
        proc.terminate()
        _, err = proc.communicate(timeout=30)
    assert line and "hunter2" not in line + err, line + err
    assert json.loads(line)["memory"].endswith("password=***")


def test_the_session_log_holds_no_password(tmp_path: Path) -> None:
    from teachbot.agent.config import MemoryConfig, TeachbotConfig
    from teachbot.agent.session_log import SessionLog

    url = "postgresql://robot:hunter2@fleet.example:5432/memory?sslpassword=hunter2"
    log = SessionLog(tmp_path / "session.jsonl")
    log.write_header(TeachbotConfig(memory=MemoryConfig(path=url)), url)  # type: ignore[arg-type]
    log.close()
    text = (tmp_path / "session.jsonl").read_text(encoding="utf-8")
    assert "hunter2" not in text and "robot@fleet.example:5432" in text
