"""The SQLite memory: persistence, refusals that keep the file intact, crash safety."""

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

import numpy as np
import pytest

from memory import LabelError, MemoryInputError, MemoryStore, MemoryStoreError

ROOT = Path(__file__).resolve().parents[1]


def fill(store: MemoryStore, xs: np.ndarray, ys: list[str]) -> None:
    for x, y in zip(xs, ys, strict=True):
        store.learn_one(x, y)


def test_reopened_memory_predicts_the_same(tmp_path, blob_stream) -> None:
    xs, ys = blob_stream
    path = tmp_path / "m.sqlite"
    with MemoryStore.open(path, params={"cap": 5}, descriptor="hcrgb") as store:
        fill(store, xs[:200], ys[:200])
        store.forget("object 3")
        store.relabel("object 4", "mug")
        before = store.learner.predict_many(xs[200:])
        stats = store.stats()
    with MemoryStore.open(path) as again:
        assert again.learner.predict_many(xs[200:]) == before
        assert again.stats() == stats
        assert again.descriptor == "hcrgb" and again.dim == 16
        assert [e.op for e in again.events()][-2:] == ["forget", "relabel"]
        assert again.integrity_check() == "ok"
        with sqlite3.connect(path) as db:
            assert db.execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_mismatches_are_refused(tmp_path, blob_stream) -> None:
    xs, ys = blob_stream
    path = tmp_path / "m.sqlite"
    with MemoryStore.open(path, descriptor="hcrgb") as store:
        fill(store, xs[:10], ys[:10])
    with pytest.raises(MemoryStoreError, match="descriptor 'hcrgb', not 'cnn'"):
        MemoryStore.open(path, descriptor="cnn")
    with pytest.raises(MemoryStoreError, match="length 16, not 1280"):
        MemoryStore.open(path, dim=1280)
    with pytest.raises(MemoryStoreError, match="not 'ncm'"):
        MemoryStore.open(path, learner="ncm")
    with MemoryStore.open(path) as store:
        with pytest.raises(MemoryInputError, match="length 17"):
            store.learn_one(np.ones(17), "mug")
        assert store.stats().n_updates == 10


@pytest.mark.parametrize(
    "content",
    [b"this is not a database at all" * 100, b"SQLite format 3\x00" + b"\xff" * 4000],
)
def test_corrupt_file_refused_and_untouched(tmp_path, content: bytes) -> None:
    path = tmp_path / "m.sqlite"
    path.write_bytes(content)
    with pytest.raises(MemoryStoreError, match=r"not a teachbot memory|damaged"):
        MemoryStore.open(path)
    assert path.read_bytes() == content


def test_foreign_sqlite_refused_and_untouched(tmp_path) -> None:
    path = tmp_path / "other.sqlite"
    with sqlite3.connect(path) as db:
        db.execute("CREATE TABLE songs (title TEXT)")
        db.execute("INSERT INTO songs VALUES ('yesterday')")
    before = path.read_bytes()
    with pytest.raises(MemoryStoreError, match="not a teachbot memory"):
        MemoryStore.open(path)
    assert path.read_bytes() == before


def test_newer_schema_refused(tmp_path) -> None:
    path = tmp_path / "m.sqlite"
    MemoryStore.open(path).close()
    with sqlite3.connect(path) as db:
        db.execute("UPDATE meta SET value = '99' WHERE key = 'schema_version'")
    with pytest.raises(MemoryStoreError, match="schema version 99"):
        MemoryStore.open(path)


def test_read_only_never_creates_or_writes(tmp_path, blob_stream) -> None:
    missing = tmp_path / "nothing.sqlite"
    with MemoryStore.open(missing, read_only=True) as store:
        assert store.labels() == []
        with pytest.raises(MemoryStoreError, match="read-only"):
            store.learn_one(np.ones(3), "x")
    assert not missing.exists()
    xs, ys = blob_stream
    path = tmp_path / "m.sqlite"
    with MemoryStore.open(path) as store:
        fill(store, xs[:20], ys[:20])
    with MemoryStore.open(path, read_only=True) as store:
        assert len(store.labels()) == 8
        with pytest.raises(MemoryStoreError):
            store.forget("object 1")


def test_unknown_labels_and_bad_input_leave_the_file_intact(tmp_path, blob_stream) -> None:
    xs, ys = blob_stream
    path = tmp_path / "m.sqlite"
    with MemoryStore.open(path) as store:
        fill(store, xs[:40], ys[:40])
        with pytest.raises(LabelError):
            store.forget("pear")
        with pytest.raises(LabelError):
            store.relabel("pear", "apple")
        with pytest.raises(MemoryInputError):
            store.learn_one(np.full(16, np.nan), "mug")
        with pytest.raises(MemoryInputError):
            store.learn_one(xs[0], "   ")
        assert store.stats().n_updates == 40
    with MemoryStore.open(path) as store:
        assert store.stats().n_updates == 40 and len(store.events()) == 40


def test_failed_write_rolls_back_memory_too(tmp_path, blob_stream) -> None:
    xs, ys = blob_stream
    path = tmp_path / "m.sqlite"
    with MemoryStore.open(path) as store:
        fill(store, xs[:16], ys[:16])
        before = store.stats()
        # make the next write fail inside the transaction
        store._db.execute(
            "CREATE TRIGGER no_more BEFORE INSERT ON events "  # type: ignore[union-attr]
            "BEGIN SELECT RAISE(ABORT, 'disk says no'); END"
        )
        with pytest.raises(MemoryStoreError, match="disk says no"):
            store.learn_one(xs[16], ys[16])
        assert store.stats() == before  # the learner was reloaded from the file
        with pytest.raises(MemoryStoreError):
            store.forget("object 1")
        assert "object 1" in store.labels()


def test_export_import_round_trip(tmp_path, blob_stream) -> None:
    xs, ys = blob_stream
    with MemoryStore.open(tmp_path / "a.sqlite", descriptor="hsv") as a:
        fill(a, xs[:120], ys[:120])
        a.export(tmp_path / "a.npz")
        expected = a.learner.predict_many(xs[120:])
    with MemoryStore.open(tmp_path / "b.sqlite", descriptor="hsv") as b:
        assert b.import_(tmp_path / "a.npz") == sorted(set(ys))
        assert b.learner.predict_many(xs[120:]) == expected
        with pytest.raises(MemoryStoreError, match="already known"):
            b.import_(tmp_path / "a.npz")
        b.import_(tmp_path / "a.npz", replace=True)
        assert b.learner.predict_many(xs[120:]) == expected
    with MemoryStore.open(tmp_path / "c.sqlite", descriptor="cnn") as c:
        with pytest.raises(MemoryStoreError, match="descriptor 'hsv'"):
            c.import_(tmp_path / "a.npz")
        assert c.labels() == []
    (tmp_path / "junk.npz").write_bytes(b"PK\x03\x04 not really")
    with MemoryStore.open(tmp_path / "b.sqlite") as b, pytest.raises(MemoryInputError):
        b.import_(tmp_path / "junk.npz")


CHILD = textwrap.dedent(
    """
    import sys
    import numpy as np
    from memory import MemoryStore

    path, start = sys.argv[1], int(sys.argv[2])
    rng = np.random.default_rng(start)
    with MemoryStore.open(path, params={"cap": 4}) as store:
        print("ready", flush=True)
        for i in range(start, start + 100000):
            seq = store.learn_one(rng.random(32), f"object {i % 13}")
            sys.stdout.write(f"{seq} {store.stats().n_updates}\\n")
            sys.stdout.flush()
    """
)


@pytest.mark.slow
def test_sigkill_at_random_points_loses_no_committed_update(tmp_path) -> None:
    path = tmp_path / "crash.sqlite"
    script = tmp_path / "child.py"
    script.write_text(CHILD)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    rnd = random.Random(1234)
    reported: set[int] = set()
    last_updates = 0
    start = 0
    for _ in range(25):
        child = subprocess.Popen(
            [sys.executable, str(script), str(path), str(start)],
            stdout=subprocess.PIPE,
            text=True,
            env=env,
        )
        assert child.stdout is not None
        assert child.stdout.readline().strip() == "ready"
        time.sleep(rnd.uniform(0.0, 0.25))
        child.send_signal(signal.SIGKILL)
        output, _ = child.communicate()
        lines = output.split("\n")
        for line in lines[:-1]:  # a last line without its newline was cut by the kill
            seq, updates = (int(v) for v in line.split())
            reported.add(seq)
            last_updates = max(last_updates, updates)
        start += 100000
        with sqlite3.connect(path) as db:
            assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        with MemoryStore.open(path) as store:
            committed = {e.seq for e in store.events()}
            assert reported <= committed, sorted(reported - committed)[:5]
            # the learner's own counter agrees with the audit trail: no half-applied update
            assert store.stats().n_updates == len(committed) >= last_updates
            assert store.stats().max_vectors_per_class <= 4
    assert len(reported) > 100  # the children really did work between the kills


def test_two_open_stores_lose_nothing(tmp_path, blob_stream) -> None:
    """The agent and a CLI command may hold the same file; each write starts from the file."""
    xs, _ys = blob_stream
    path = tmp_path / "m.sqlite"
    a = MemoryStore.open(path)
    b = MemoryStore.open(path)
    a.learn_one(xs[0], "cup")
    b.learn_one(xs[1], "cup")
    b.learn_one(xs[2], "ball")
    a.learn_one(xs[3], "cup")
    a.close()
    b.close()
    with MemoryStore.open(path) as store:
        assert store.stats().per_label == {"ball": 1, "cup": 3}
        assert store.stats().n_updates == len(store.events()) == 4


def test_failed_creation_leaves_no_file(tmp_path) -> None:
    path = tmp_path / "m.sqlite"
    with pytest.raises(ValueError):
        MemoryStore.open(path, learner="incremental-lda", params={"cap": 0})
    with pytest.raises(ValueError):
        MemoryStore.open(path, learner="no-such-learner")
    assert not path.exists()


def test_export_onto_itself_refused(tmp_path, blob_stream) -> None:
    xs, ys = blob_stream
    path = tmp_path / "m.sqlite"
    with MemoryStore.open(path) as store:
        fill(store, xs[:10], ys[:10])
        with pytest.raises(MemoryStoreError, match="memory file itself"):
            store.export(path)
    with MemoryStore.open(path) as store:
        assert store.stats().n_updates == 10


def test_import_checks_settings_and_merges_global_state(tmp_path, blob_stream) -> None:
    xs, ys = blob_stream
    with MemoryStore.open(tmp_path / "a.sqlite", learner="incremental-lda", params={"cap": 6}) as a:
        fill(a, xs[:120], ys[:120])
        a.export(tmp_path / "a.npz")
        expected = a.learner.predict_many(xs[200:])
    with MemoryStore.open(tmp_path / "b.sqlite", learner="incremental-lda", params={"cap": 6}) as b:
        b.import_(tmp_path / "a.npz")  # an empty memory takes the file's covariance too
        assert b.learner.predict_many(xs[200:]) == expected
    with MemoryStore.open(tmp_path / "c.sqlite", params={"cap": 3}) as c:
        fill(c, xs[:10], ["other"] * 10)
        with pytest.raises(MemoryStoreError, match="incremental-lda"):
            c.import_(tmp_path / "a.npz")
        assert c.labels() == ["other"]
    with MemoryStore.open(tmp_path / "d.sqlite", learner="incremental-lda", params={"cap": 3}) as d:
        with pytest.raises(MemoryStoreError, match=r"other settings \(cap\)"):
            d.import_(tmp_path / "a.npz")
        d.import_(tmp_path / "a.npz", replace=True)
        assert d.learner.params()["cap"] == 6
        assert d.learner.predict_many(xs[200:]) == expected
    with MemoryStore.open(tmp_path / "d.sqlite") as d:  # the replaced settings persisted
        assert d.learner.params()["cap"] == 6


@pytest.mark.parametrize("meta", [b"[1, 2]", b'{"format": 1}'])
def test_damaged_export_header(tmp_path, meta: bytes) -> None:
    np.savez(
        tmp_path / "bad.npz", meta=np.array(meta.decode()), **{"global": np.zeros(3, np.uint8)}
    )
    with MemoryStore.open(tmp_path / "m.sqlite") as store, pytest.raises(MemoryInputError):
        store.import_(tmp_path / "bad.npz")
