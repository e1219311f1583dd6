"""Fault injection on the PostgreSQL memory against a real server (issue 13): SIGKILL of a
writer mid-transaction, 3 robots x 200 learns at once from the creation race, the server
restarted under load. After each: every acknowledged change is on the server, the learner's
counter equals the audit trail, and every replica equals the server after catch-up.

``TEACHBOT_FAULT_TRIALS`` (default 20) sets the number of SIGKILL trials.
"""

from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from teachbot.memory.postgres import PostgresMemory
from tests import postgres_server
from tests.postgres_server import PgServer
from tests.test_faults import acknowledged, finish

pg_server = postgres_server.pg_server
pg_url = postgres_server.pg_url

ROOT = Path(__file__).resolve().parents[1]
TRIALS = int(os.environ.get("TEACHBOT_FAULT_TRIALS", "20"))

#: A robot that learns ``count`` views, printing each acknowledged event; with ``retry`` it
#: waits out an unreachable server and tries the same view again. At the end it prints
#: ``done`` and how many differences its replica has with the server after catch-up.
ROBOT = textwrap.dedent(
    """
    import sys, time
    import numpy as np
    from teachbot.memory.persistence import MemoryUnavailableError
    from teachbot.memory.postgres import PostgresMemory

    url, seed, start_at, count, retry = sys.argv[1:6]
    seed, count, retry = int(seed), int(count), retry == "1"
    rng = np.random.default_rng(seed)
    while time.time() < float(start_at):
        pass
    memory = PostgresMemory.open(url, params={"cap": 4}, connect_timeout=2)
    print("ready", flush=True)
    retries = 0
    for i in range(count):
        view = rng.random(16)
        while True:
            try:
                seq = memory.learn_one(view, f"object {(seed + i) % 7}")
                break
            except MemoryUnavailableError:
                if not retry:
                    raise
                retries += 1
                time.sleep(0.05)
        sys.stdout.write(f"{seq}\\n")
        sys.stdout.flush()
    while True:
        try:
            print("done", len(memory.differences()), retries, flush=True)
            break
        except MemoryUnavailableError:
            time.sleep(0.1)
    """
)


def spawn(script: Path, *args: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, str(script), *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
    )


def check_server(url: str, acked: set[int]) -> int:
    """Every acknowledged change there; counter == audit trail; a fresh replica equal."""
    with PostgresMemory.open(url) as fresh:
        committed = {e.seq for e in fresh.events()}
        assert acked <= committed, sorted(acked - committed)[:5]
        assert fresh.stats().n_updates == len(committed)
        assert fresh.stats().max_vectors_per_class <= 4
        assert fresh.differences() == []
    return len(committed)


@pytest.fixture
def robot_script(tmp_path: Path) -> Path:
    script = tmp_path / "robot.py"
    script.write_text(ROBOT)
    return script


def robot_output(out: str) -> tuple[set[int], int | None, int]:
    """The acknowledged events, the replica's differences at the end (None: it did not get
    there) and how many learns it had to try again."""
    done = [line.split() for line in out.split("\n") if line.startswith("done")]
    if not done:
        return acknowledged(out), None, 0
    return acknowledged(out), int(done[0][1]), int(done[0][2])


@pytest.mark.slow
def test_sigkill_of_a_writer_mid_transaction(pg_url: str, robot_script: Path) -> None:
    rnd = random.Random(7)
    acked: set[int] = set()
    with PostgresMemory.open(pg_url, params={"cap": 4}) as observer:  # another robot, alive
        for trial in range(TRIALS):
            child = spawn(robot_script, pg_url, str(trial), "0", "1000000", "0")
            assert child.stdout is not None
            assert child.stdout.readline().strip() == "ready", child.stderr
            time.sleep(rnd.uniform(0.02, 0.2))
            child.send_signal(signal.SIGKILL)
            out, _ = finish(child)
            acked |= acknowledged(out)
            check_server(pg_url, acked)
            # the lock died with the writer: this robot writes at once, and follows
            observer.learn_one([0.5] * 16, "observer")
            assert observer.differences() == []
    assert len(acked) > TRIALS


@pytest.mark.slow
def test_three_robots_200_learns_from_the_creation_race(pg_url: str, robot_script: Path) -> None:
    start_at = time.time() + 2.0
    robots = [spawn(robot_script, pg_url, str(i), str(start_at), "200", "0") for i in range(3)]
    acked: set[int] = set()
    for robot in robots:
        out, err = robot.communicate(timeout=300)
        assert robot.returncode == 0, err[-800:]
        got, differences, _ = robot_output(out)
        assert differences == 0  # each robot's replica equals the server after catch-up
        acked |= got
    assert len(acked) == 600
    assert check_server(pg_url, acked) == 600


@pytest.mark.slow
def test_server_restarted_under_load(pg_server: PgServer, pg_url: str, robot_script: Path) -> None:
    if pg_server.datadir is None:
        pytest.skip("the server is not ours to restart (set TEACHBOT_PG_DIR)")
    PostgresMemory.open(pg_url, params={"cap": 4}).close()
    robots = [spawn(robot_script, pg_url, str(i), "0", "300", "1") for i in range(2)]
    for robot in robots:  # both opened the memory and are learning
        assert robot.stdout is not None and robot.stdout.readline().strip() == "ready"
    time.sleep(0.3)
    pg_server.stop()  # an immediate stop: the server crashes under them
    time.sleep(0.5)
    pg_server.start()
    acked: set[int] = set()
    retries = 0
    for robot in robots:
        out, err = finish(robot)
        assert robot.returncode == 0, err[-800:]
        got, differences, tried_again = robot_output(out)
        assert differences == 0
        acked |= got
        retries += tried_again
    assert retries > 0  # the restart really came in the middle of the learning
    assert len(acked) == 600  # every view was learned in the end, each acknowledged once
    committed = check_server(pg_url, acked)
    assert 600 <= committed <= 602  # at most one commit per robot whose answer was lost
