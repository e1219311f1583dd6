"""The SQLite memory: persistence, refusals that keep the file intact, crash safety."""

from __future__ import annotations

import json
import os
import random
import shutil
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from teachbot.memory import LabelError, MemoryInputError, MemoryStore, MemoryStoreError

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
    from teachbot.memory import MemoryStore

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


# -- issue 13: creation, reopening, read-only folders, scenario copies, imports ---------------

RACE_CHILD = textwrap.dedent(
    """
    import sys, time
    import numpy as np
    from teachbot.memory import MemoryStore

    path, who, start_at, count = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
    rng = np.random.default_rng(who)
    while time.time() < start_at:
        pass
    with MemoryStore.open(path, params={"cap": None}) as store:
        for i in range(count):
            seq = store.learn_one(rng.random(8), f"p{who} v{i}")
            print(seq, flush=True)
    """
)


def _run_children(
    tmp_path: Path, script: str, argsets: list[list[str]]
) -> list[subprocess.CompletedProcess[str]]:
    code = tmp_path / "child.py"
    code.write_text(script)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    children = [
        subprocess.Popen(
            [sys.executable, str(code), *args],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=env,
        )
        for args in argsets
    ]
    results = []
    for child in children:
        out, err = child.communicate(timeout=120)
        results.append(subprocess.CompletedProcess(child.args, child.returncode, out, err))
    return results


@pytest.mark.parametrize("trial", range(3))
def test_processes_creating_one_memory_at_once_keep_one_schema_and_every_learn(
    tmp_path, trial: int
) -> None:
    path = tmp_path / "race.sqlite"
    start_at = time.time() + 1.5  # every child imported and spinning: they open together
    results = _run_children(
        tmp_path, RACE_CHILD, [[str(path), str(who), str(start_at), "15"] for who in range(3)]
    )
    acknowledged = set()
    for result in results:
        assert result.returncode == 0, result.stderr[-500:]
        acknowledged |= {int(line) for line in result.stdout.split()}
    assert path.is_file()
    with sqlite3.connect(path) as db:
        assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        tables = [r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type='table'")]
        assert sorted(tables) == ["events", "global_state", "labels", "meta", "sqlite_sequence"]
        assert db.execute("SELECT COUNT(*) FROM meta WHERE key='schema_version'").fetchone() == (1,)
    with MemoryStore.open(path) as store:
        assert {e.seq for e in store.events()} == acknowledged
        assert len(acknowledged) == 45
        assert store.stats().n_updates == 45 and store.stats().n_labels == 45


REOPEN_CHILD = textwrap.dedent(
    """
    import sys
    import numpy as np
    from teachbot.memory import MemoryStore

    path, who, count = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    rng = np.random.default_rng(who)
    for i in range(count):
        with MemoryStore.open(path, params={"cap": None}) as store:
            store.learn_one(rng.random(8), f"p{who} v{i}")
    """
)


def test_open_learn_close_in_two_processes_loses_no_update(tmp_path) -> None:
    path = tmp_path / "m.sqlite"
    MemoryStore.open(path, params={"cap": None}).close()
    results = _run_children(tmp_path, REOPEN_CHILD, [[str(path), str(w), "120"] for w in (1, 2)])
    for result in results:
        assert result.returncode == 0, result.stderr[-500:]
    with MemoryStore.open(path) as store:
        stats = store.stats()
        assert len(store.events()) == 240
        assert stats.n_updates == 240  # the counter in the global state: no lost update
        assert stats.stored_vectors == 240 and stats.n_labels == 240


def test_a_commit_between_load_and_write_is_not_lost(tmp_path) -> None:
    """Another process commits right after this one loaded: the next write builds on it."""
    path = tmp_path / "m.sqlite"
    a = MemoryStore.open(path)
    with MemoryStore.open(path) as b:
        b.learn_one(np.ones(4), "cup")
    a.learn_one(np.full(4, 2.0), "ball")
    a.close()
    with MemoryStore.open(path) as store:
        assert store.stats().per_label == {"ball": 1, "cup": 1}
        assert store.stats().n_updates == 2


def test_a_reader_follows_other_processes_commits(tmp_path) -> None:
    path = tmp_path / "m.sqlite"
    with MemoryStore.open(path) as reader:
        assert reader.labels() == []
        with MemoryStore.open(path) as writer:
            writer.learn_one(np.ones(4), "cup")
        assert reader.labels() == ["cup"]
        assert reader.predict_one(np.ones(4)) == "cup"


def test_follow_reports_other_processes_changes_only(tmp_path) -> None:
    """What a service beside ``teachbot memory forget`` is told: the others' changes, once,
    oldest first, never its own."""
    path = tmp_path / "m.sqlite"
    with MemoryStore.open(path) as service:
        assert service.follow() == []
        service.learn_one(np.ones(4), "cup")
        assert service.follow() == []  # its own learn
        with MemoryStore.open(path) as other:
            other.learn_one(np.full(4, 2.0), "ball")
            other.forget("cup")
        seen = service.follow()
        assert [(e.op, e.label) for e in seen] == [("learn", "ball"), ("forget", "cup")]
        assert service.labels() == ["ball"]
        assert service.follow() == []  # told once


def _half_created(path: Path) -> None:
    """What a crash leaves after the file appeared but before the schema committed."""
    db = sqlite3.connect(path, isolation_level=None)
    db.execute("PRAGMA journal_mode=WAL")
    db.execute("BEGIN IMMEDIATE")
    db.execute("CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)")
    db.close()  # never committed


@pytest.mark.parametrize("make", ["touch", "half"])
def test_empty_or_half_created_file_becomes_a_new_memory(tmp_path, make: str) -> None:
    path = tmp_path / "m.sqlite"
    path.touch() if make == "touch" else _half_created(path)
    with MemoryStore.open(path, read_only=True) as store:  # the CLI's read-only pre-check
        assert store.labels() == []
    with MemoryStore.open(path, params={"cap": 3}) as store:
        store.learn_one(np.ones(4), "cup")
    with MemoryStore.open(path) as store:
        assert store.labels() == ["cup"] and store.learner.params()["cap"] == 3
        assert store.integrity_check() == "ok"


def test_cli_learns_into_a_touched_file(tmp_path) -> None:
    from teachbot.agent.cli import main
    from tests.test_cli import write_image

    path = tmp_path / "m.sqlite"
    path.touch()
    image = write_image(tmp_path / "red.png", (220, 30, 30))
    assert main(["memory", "--memory", str(path), "learn", str(image), "--label", "cup"]) == 0
    with MemoryStore.open(path) as store:
        assert store.labels() == ["cup"]


def _run_unprivileged(tmp_path: Path, *argv: str, env: dict[str, str] | None = None) -> Any:
    """The CLI as a process that file permissions bind (root without its override powers)."""
    prefix: list[str] = []
    if os.geteuid() == 0:
        setpriv = shutil.which("setpriv")
        if setpriv is None:
            pytest.skip("running as root and setpriv (util-linux) is absent: cannot drop rights")
        drop = "-dac_override,-dac_read_search"
        prefix = [setpriv, "--bounding-set", drop, "--inh-caps", drop]
    return subprocess.run(
        [*prefix, sys.executable, "-m", "teachbot", *argv],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT), **(env or {})},
        cwd="/",
        check=False,
    )


@pytest.mark.parametrize("wal_left", [False, True])
def test_memory_in_a_read_only_folder_lists_and_recognises(tmp_path, wal_left: bool) -> None:
    from tests.test_cli import write_image

    folder = tmp_path / "ro"
    folder.mkdir()
    path = folder / "m.sqlite"
    image = write_image(tmp_path / "red.png", (220, 30, 30))
    from teachbot.agent.cli import main

    assert main(["memory", "--memory", str(path), "learn", str(image), "--label", "cup"]) == 0
    holder = None
    expected = [{"label": "cup", "vectors": 1}]
    if wal_left:  # a clean close checkpoints; here a robot still holds it: commits in the WAL
        holder = MemoryStore.open(path)
        holder._db.execute("PRAGMA wal_autocheckpoint=0")  # type: ignore[union-attr]
        holder.learn_one(np.full(holder.dim or 0, 0.5), "ball")
        assert Path(f"{path}-wal").stat().st_size > 0
        expected.insert(0, {"label": "ball", "vectors": 1})
    cache = tmp_path / "cache"
    cache.mkdir()
    for p in (folder, path, image, cache):
        p.chmod(0o555 if p.is_dir() else 0o444)
    env = {"TEACHBOT_CACHE_DIR": str(cache / "teachbot"), "HOME": str(cache)}
    try:
        listed = _run_unprivileged(tmp_path, "memory", "--memory", str(path), "list", env=env)
        assert listed.returncode == 0, listed.stderr
        assert [json.loads(line) for line in listed.stdout.splitlines()] == expected
        seen = _run_unprivileged(
            tmp_path, "memory", "--memory", str(path), "recognize", str(image), env=env
        )
        assert seen.returncode == 0, seen.stderr
        assert json.loads(seen.stdout)["best"] == "cup"
        refused = _run_unprivileged(
            tmp_path, "memory", "--memory", str(path), "forget", "cup", env=env
        )
        assert refused.returncode == 2 and "Traceback" not in refused.stderr
    finally:
        for p in (folder, cache):
            p.chmod(0o755)
        if holder is not None:
            holder.close()


def test_scenario_memory_copy_keeps_what_is_still_in_the_wal(tmp_path) -> None:
    from teachbot.agent.harness.scenario import load_scenario, run_scenario

    views = ROOT / "scenarios" / "views"
    path = tmp_path / "start.sqlite"
    from teachbot.agent.config import TeachbotConfig
    from teachbot.agent.core import open_memory
    from teachbot.agent.views import ViewDescriber

    config = TeachbotConfig()
    holder = open_memory(path, config)  # stays open: its commits sit in the WAL
    holder._db.execute("PRAGMA wal_autocheckpoint=0")
    with ViewDescriber.from_config(config, cache=False) as describer:
        for name in ("apple_1.png", "apple_2.png"):
            holder.learn_one(describer.describe_files([str(views / name)])[0], "apple")
    assert Path(f"{path}-wal").stat().st_size > 0
    scenario = tmp_path / "s.yaml"
    scenario.write_text(
        f"name: starts knowing\nmemory: {path}\nturns:\n"
        f"  - say: what is this?\n    interaction: show\n    view: {views / 'apple_3.png'}\n"
        "    expect: {knows: [apple], answer: apple}\n"
    )
    result = run_scenario(load_scenario(scenario))
    holder.close()
    assert result.status == "passed", result.failures


def _forged_export(tmp_path: Path, labels: list[str]) -> Path:
    """An export file whose header names ``labels`` (written by hand, as a bad tool would)."""
    with MemoryStore.open(tmp_path / "src.sqlite") as src:
        for i in range(len(labels)):
            src.learn_one(np.full(4, float(i + 1)), f"object {i}")
        src.export(tmp_path / "good.npz")
    with np.load(tmp_path / "good.npz") as data:
        arrays = {k: data[k] for k in data.files}
    meta = json.loads(str(arrays["meta"]))
    meta["labels"] = labels
    arrays["meta"] = np.array(json.dumps(meta))
    out = tmp_path / "forged.npz"
    np.savez(out, **arrays)
    return out


@pytest.mark.parametrize(
    ("labels", "why"),
    [
        (["", "cup"], "empty"),
        (["x" * 5000], "at most 200"),
        (["mug", "mug", "cup"], "more than once"),
        (["mug", " mug  ", "cup"], "more than once"),
    ],
)
def test_import_validates_labels_like_learn(tmp_path, labels: list[str], why: str) -> None:
    from teachbot.agent.cli import main

    forged = _forged_export(tmp_path, labels)
    with MemoryStore.open(tmp_path / "m.sqlite") as store:
        with pytest.raises(MemoryStoreError, match=why):
            store.import_(forged)
        assert store.labels() == [] and store.events() == []
    target = tmp_path / "new.sqlite"
    assert main(["memory", "--memory", str(target), "import", str(forged)]) == 2
    assert not target.exists()  # a failed import creates no file


def test_failed_cli_import_creates_no_file(tmp_path) -> None:
    from teachbot.agent.cli import main

    with MemoryStore.open(tmp_path / "a.sqlite", descriptor="cnn") as a:
        a.learn_one(np.ones(4), "cup")
        a.export(tmp_path / "a.npz")
    target = tmp_path / "new.sqlite"
    assert main(["memory", "--memory", str(target), "import", str(tmp_path / "a.npz")]) == 2
    assert not target.exists()


@pytest.mark.parametrize("value", [".nan", ".inf"])
def test_non_finite_threshold_from_config_refused(tmp_path, value: str, capsys) -> None:
    from teachbot.agent.cli import main
    from tests.test_cli import write_image

    config = tmp_path / "c.yaml"
    config.write_text(f"memory:\n  unknown_threshold: {value}\n")
    image = write_image(tmp_path / "red.png", (220, 30, 30))
    target = tmp_path / "m.sqlite"
    argv = ["memory", "--memory", str(target), "--config", str(config)]
    assert main([*argv, "learn", str(image), "--label", "cup"]) == 2
    assert "unknown_threshold" in capsys.readouterr().err
    assert not target.exists()
    with pytest.raises(MemoryStoreError, match="finite"):
        MemoryStore.open(tmp_path / "n.sqlite", params={"unknown_threshold": float("nan")})
    assert not (tmp_path / "n.sqlite").exists()
