"""Fault injection on the SQLite memory: SIGKILL at random points while learning and while
creating, and several processes writing one memory at once (issue 13).

Bounded for CI: each SIGKILL loop runs ``TEACHBOT_FAULT_TRIALS`` trials (default 20);
``TEACHBOT_FAULT_TRIALS=100 pytest tests/test_faults.py`` is the issue's full count. After
every trial: ``PRAGMA integrity_check`` is ok, every change a child acknowledged (printed
after its commit returned) is in the file, and the learner's counter agrees with the audit
trail (no half-applied change).
"""

from __future__ import annotations

import os
import random
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from teachbot.memory import MemoryStore

ROOT = Path(__file__).resolve().parents[1]
CLI = [sys.executable, "-m", "teachbot", "memory"]
TRIALS = int(os.environ.get("TEACHBOT_FAULT_TRIALS", "20"))

#: A child that opens (maybe creates) the memory when told to, then learns until killed,
#: printing each acknowledged event number. argv: memory, seed, wait-for-go (0/1), learns.
LEARNER = textwrap.dedent(
    """
    import sys
    import numpy as np
    from teachbot.memory.store import MemoryStore

    path, seed, wait, count = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1", int(sys.argv[4])
    rng = np.random.default_rng(seed)
    print("ready", flush=True)
    if wait:
        sys.stdin.readline()
    with MemoryStore.open(path, params={"cap": 4}) as store:
        for i in range(count):
            seq = store.learn_one(rng.random(16), f"object {(seed + i) % 7}")
            sys.stdout.write(f"{seq}\\n")
            sys.stdout.flush()
    """
)


def spawn(script: Path, *args: str, stdin: bool = False) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, str(script), *args],
        stdin=subprocess.PIPE if stdin else None,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
    )


def finish(child: subprocess.Popen[str]) -> tuple[str, str]:
    """The child's whole output once it ended. Read through the same file objects as the
    ``ready`` line (communicate() would skip what their buffers already hold)."""
    assert child.stdout is not None and child.stderr is not None
    out = child.stdout.read()
    err = child.stderr.read()
    child.wait(timeout=300)
    return out, err


def acknowledged(output: str) -> set[int]:
    """The event numbers a child printed in full (a line cut by the kill does not count)."""
    lines = output.split("\n")
    return {int(line) for line in lines[:-1] if line.strip().isdigit()}


def check_memory(path: Path, acked: set[int]) -> int:
    """Integrity, every acknowledged change, and counter == audit trail; returns #events."""
    with sqlite3.connect(path) as db:
        assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    with MemoryStore.open(path) as store:
        committed = {e.seq for e in store.events()}
        assert acked <= committed, sorted(acked - committed)[:5]
        assert store.stats().n_updates == len(committed)
        assert store.stats().max_vectors_per_class <= 4
        assert store.integrity_check() == "ok"
    return len(committed)


@pytest.fixture
def learner_script(tmp_path: Path) -> Path:
    script = tmp_path / "learner.py"
    script.write_text(LEARNER)
    return script


@pytest.mark.slow
def test_sigkill_during_steady_learning(tmp_path: Path, learner_script: Path) -> None:
    path = tmp_path / "steady.sqlite"
    rnd = random.Random(13)
    acked: set[int] = set()
    for trial in range(TRIALS):
        child = spawn(learner_script, str(path), str(trial), "0", "1000000")
        assert child.stdout is not None
        assert child.stdout.readline().strip() == "ready"
        time.sleep(rnd.uniform(0.02, 0.3))
        child.send_signal(signal.SIGKILL)
        out, _ = finish(child)
        acked |= acknowledged(out)
        check_memory(path, acked)
    assert len(acked) > TRIALS  # the children really learned between the kills


@pytest.mark.slow
def test_sigkill_during_creation(tmp_path: Path, learner_script: Path) -> None:
    """Killed while the file is being created: the next writer always gets a working memory
    (the old store refused a 0- or 4096-byte leftover for good)."""
    rnd = random.Random(31)
    outcomes = {"no file": 0, "empty or half-created": 0, "created": 0}
    for trial in range(TRIALS):
        path = tmp_path / f"new{trial}.sqlite"
        child = spawn(learner_script, str(path), str(trial), "1", "3", stdin=True)
        assert child.stdout is not None and child.stdin is not None
        assert child.stdout.readline().strip() == "ready"
        child.stdin.write("go\n")
        child.stdin.flush()
        time.sleep(rnd.uniform(0.0, 0.008))
        child.send_signal(signal.SIGKILL)
        out, _ = finish(child)
        acked = acknowledged(out)
        if not path.exists():
            outcomes["no file"] += 1
        else:
            with sqlite3.connect(f"file:{path}?mode=ro", uri=True) as db:
                try:
                    has_meta = bool(
                        db.execute("SELECT 1 FROM sqlite_master WHERE name = 'meta'").fetchall()
                    )
                except sqlite3.DatabaseError:
                    has_meta = False
            outcomes["created" if has_meta else "empty or half-created"] += 1
            with MemoryStore.open(path, read_only=True) as reader:  # the CLI's pre-check
                reader.labels()
        # the next writer: a fresh process would do the same as this one
        with MemoryStore.open(path, params={"cap": 4}) as store:
            store.learn_one([0.5] * 16, "after the crash")
        assert len(acked) + 1 <= check_memory(path, acked) <= 3 + 1
    print(outcomes)


CREATE_RACE = textwrap.dedent(
    """
    import sys, time
    import numpy as np
    from teachbot.memory.store import MemoryStore

    path, seed, start_at, count = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), int(
        sys.argv[4]
    )
    rng = np.random.default_rng(seed)
    while time.time() < start_at:
        pass
    with MemoryStore.open(path, params={"cap": 4}) as store:
        for i in range(count):
            seq = store.learn_one(rng.random(16), f"object {i % 5}")
            sys.stdout.write(f"{seq}\\n")
            sys.stdout.flush()
    """
)


@pytest.mark.slow
def test_three_processes_200_learns_from_the_creation_race(tmp_path: Path) -> None:
    script = tmp_path / "race.py"
    script.write_text(CREATE_RACE)
    path = tmp_path / "shared.sqlite"
    start_at = time.time() + 2.0
    children = [spawn(script, str(path), str(i), str(start_at), "200") for i in range(3)]
    acked: set[int] = set()
    for child in children:
        out, err = child.communicate(timeout=300)
        assert child.returncode == 0, err[-800:]
        acked |= acknowledged(out)
    assert len(acked) == 600
    assert check_memory(path, acked) == 600
    with MemoryStore.open(path) as store:
        assert store.stats().n_updates == 600


@pytest.mark.slow
def test_cli_processes_creating_one_memory(tmp_path: Path) -> None:
    """The issue's reproduction: two `teachbot memory learn` at once on a missing file."""
    from tests.test_cli import write_image

    image = write_image(tmp_path / "a.png", (200, 40, 40))
    for trial in range(3):
        path = tmp_path / f"r{trial}.sqlite"
        children = [
            subprocess.Popen(
                [*CLI, "--memory", str(path), "learn", str(image), "--label", label],
                stdout=subprocess.PIPE,
                stderr=subprocess.PIPE,
                text=True,
                env={**os.environ, "PYTHONPATH": str(ROOT)},
            )
            for label in ("A", "B")
        ]
        for child in children:
            _, err = child.communicate(timeout=120)
            assert child.returncode == 0, err
        with MemoryStore.open(path) as store:
            assert store.labels() == ["A", "B"]
            assert store.integrity_check() == "ok"
