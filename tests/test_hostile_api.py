"""The Python API's edges (issue 27, items 9 and 10): teachbot's own errors, plain words for
what went wrong, nothing half-done, nothing printed by the libraries underneath."""

from __future__ import annotations

import io
import sqlite3
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from teachbot.common import TeachbotError

ROOT = Path(__file__).resolve().parents[1]
VIEWS = ROOT / "scenarios" / "views"


@pytest.mark.parametrize("label", ["mug\udcff", "\u200b\u200b", "cup\x07", "\ufeffpen"])
def test_a_label_that_cannot_read_back_as_it_looks_is_refused_and_nothing_changes(
    tmp_path: Path, label: str
) -> None:
    from teachbot.memory.base import MemoryInputError
    from teachbot.memory.store import MemoryStore

    with MemoryStore.open(tmp_path / "m.sqlite") as store:
        store.learn_one(np.ones(4), "red mug")
        with pytest.raises(MemoryInputError):
            store.learn_one(np.ones(4), label)
        assert store.labels() == ["red mug"] and [e.op for e in store.events()] == ["learn"]


def test_a_frame_of_the_wrong_shape_is_an_input_error(tmp_path: Path) -> None:
    from teachbot.agent.core import Agent
    from teachbot.memory.learners import make_learner

    with Agent(memory=make_learner("incremental")) as agent:
        for frame in (np.zeros((48, 64), np.uint8), np.zeros((48, 64, 3), np.float32), "x"):
            with pytest.raises(TeachbotError, match="frame"):
                agent.see_frame(frame, 0.0)  # type: ignore[arg-type]


def test_a_corrupt_image_is_one_error_and_opencv_prints_nothing(tmp_path: Path) -> None:
    truncated = tmp_path / "cut.png"
    truncated.write_bytes((VIEWS / "apple_1.png").read_bytes()[:300])
    code = (
        "from teachbot.perception.vision.images import ImageError, load_image\n"
        f"try:\n    load_image({str(truncated)!r})\nexcept ImageError as e:\n    print(e)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120
    )
    assert "not an image or corrupt" in done.stdout
    assert done.stderr == "", done.stderr  # OpenCV's own "[ WARN:0@...]" line is gone


def test_a_read_only_or_full_memory_says_so(tmp_path: Path) -> None:
    from teachbot.memory.store import _open_failure

    path = tmp_path / "ro.sqlite"
    sqlite3.connect(path).execute("CREATE TABLE t (x)").connection.close()
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    with pytest.raises(sqlite3.OperationalError) as caught:
        db.execute("INSERT INTO t VALUES (1)")
    db.close()
    message = _open_failure(path, caught.value)
    assert "read-only" in message and "not a teachbot memory" not in message
    full = sqlite3.OperationalError("database or disk is full")
    assert "disk is full" in _open_failure(path, full)


def test_chat_on_a_memory_that_refuses_changes_says_why_and_goes_on(tmp_path: Path) -> None:
    from teachbot.agent.cli.chat import run_chat
    from teachbot.agent.core import Agent
    from teachbot.agent.session.driver import TurnDriver
    from teachbot.memory.store import MemoryStore

    path = tmp_path / "m.sqlite"
    with MemoryStore.open(path, new_descriptor="hcrgb") as store:
        store.learn_one(np.ones(96), "cup")  # the memory exists, with one object
    lines = f"/show {VIEWS / 'apple_1.png'}\nthis is an apple\nwhat do you know?\n"
    out, err = io.StringIO(), io.StringIO()
    with (
        MemoryStore.open(path, read_only=True) as store,
        Agent(memory=store) as agent,
    ):
        assert run_chat(TurnDriver(agent), io.StringIO(lines), out, err) == 3
    said = out.getvalue()
    assert "I can't change my memory" in said and "read-only" in said
    assert "I know one object: cup." in said  # the session went on after the refusal
    with MemoryStore.open(path, read_only=True) as store:
        assert store.labels() == ["cup"]
