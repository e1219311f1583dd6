"""The PostgreSQL memory against a real server: the SQLite memory's semantics and CLI output,
replicas that follow each other, concurrent teaches, a server that goes away, memory copy."""

from __future__ import annotations

import json
import threading
import time
from pathlib import Path
from urllib.parse import urlsplit

import numpy as np
import pytest

from teachbot.memory import MemoryStore, MemoryStoreError, make_learner
from teachbot.memory.persistence import MemoryUnavailableError
from teachbot.memory.postgres import PostgresMemory
from tests import postgres_server
from tests.postgres_server import PgServer, TcpProxy

pg_server = postgres_server.pg_server  # the fixtures: a real server, a fresh database
pg_url = postgres_server.pg_url


def script(memory, xs: np.ndarray, ys: list[str]) -> list[int]:
    """The same changes on any memory: learns up to and past the cap, forget, relabel
    (joining a known object), a taken-back teach, and a refused take-back."""
    seqs = [memory.learn_one(x, y) for x, y in zip(xs[:120], ys[:120], strict=True)]
    seqs.append(memory.forget("object 3"))
    seqs.append(memory.relabel("object 4", "object 5"))
    checkpoint = memory.checkpoint("pear")
    seqs.append(memory.learn_one(xs[121], "pear"))
    seqs.append(memory.rollback(checkpoint))
    checkpoint = memory.checkpoint("object 1")
    seqs.append(memory.learn_one(xs[122], "object 1"))
    seqs.append(memory.learn_one(xs[123], "object 2"))
    with pytest.raises(MemoryStoreError, match="changed in between"):
        memory.rollback(checkpoint)
    return seqs


def test_same_semantics_as_sqlite(tmp_path, pg_url, blob_stream) -> None:
    xs, ys = blob_stream
    params = {"cap": 5}
    with MemoryStore.open(tmp_path / "m.sqlite", params=params, descriptor="hsv") as lite:
        lite_seqs = script(lite, xs, ys)
        lite_events = [(e.seq, e.op, e.label, e.detail) for e in lite.events()]
        lite_answers = lite.learner.predict_many(xs[200:])
        lite_stats = lite.stats()
    with PostgresMemory.open(pg_url, params=params, descriptor="hsv") as pg:
        assert script(pg, xs, ys) == lite_seqs
        assert [(e.seq, e.op, e.label, e.detail) for e in pg.events()] == lite_events
        assert pg.stats() == lite_stats
        assert pg.learner.predict_many(xs[200:]) == lite_answers
        assert pg.events(label="object 4")[-1].op == "relabel"
    with PostgresMemory.open(pg_url) as again:  # a fresh replica loads the same memory
        assert again.stats() == lite_stats and again.descriptor == "hsv"
        assert again.learner.predict_many(xs[200:]) == lite_answers
        assert again.integrity_check() == "ok"
    with pytest.raises(MemoryStoreError, match="descriptor 'hsv', not 'cnn'"):
        PostgresMemory.open(pg_url, descriptor="cnn")
    with pytest.raises(MemoryStoreError, match="not 'ncm'"):
        PostgresMemory.open(pg_url, learner="ncm")


def test_schema_version_and_foreign_schema_refused(pg_url) -> None:
    import psycopg

    PostgresMemory.open(pg_url).close()
    with psycopg.connect(pg_url, autocommit=True) as conn:
        conn.execute("UPDATE teachbot.meta SET value = '99' WHERE key = 'schema_version'")
    with pytest.raises(MemoryStoreError, match="schema version 99"):
        PostgresMemory.open(pg_url)
    with psycopg.connect(pg_url, autocommit=True) as conn:
        conn.execute("DROP SCHEMA teachbot CASCADE")
        conn.execute("CREATE SCHEMA teachbot")
        conn.execute("CREATE TABLE teachbot.songs (title text)")
    with pytest.raises(MemoryStoreError, match="not a teachbot memory"):
        PostgresMemory.open(pg_url)


def test_read_only_creates_nothing(pg_url) -> None:
    import psycopg

    with PostgresMemory.open(pg_url, read_only=True) as store:
        assert store.labels() == [] and store.events() == []
        with pytest.raises(MemoryStoreError, match="read-only"):
            store.learn_one(np.ones(3), "x")
    with psycopg.connect(pg_url) as conn:
        assert conn.execute("SELECT to_regclass('teachbot.meta')").fetchone()[0] is None


def test_another_robot_sees_a_new_object_within_a_second(pg_url) -> None:
    delays = []
    with PostgresMemory.open(pg_url) as a, PostgresMemory.open(pg_url) as b:
        for i in range(10):
            view = np.full(8, float(i + 1))
            a.learn_one(view, f"thing {i}")
            start = time.perf_counter()
            while f"thing {i}" not in b.labels():
                assert time.perf_counter() - start < 1.0, "not seen within a second"
                time.sleep(0.001)
            delays.append(time.perf_counter() - start)
            assert b.predict_one(view) == f"thing {i}"
        a.forget("thing 0")
        a.relabel("thing 1", "thing 2")
        time.sleep(0.05)
        assert "thing 0" not in b.labels() and "thing 1" not in b.labels()
        assert b.stats().per_label["thing 2"] == 2
        assert a.differences() == [] and b.differences() == []
    assert float(np.median(delays)) < 1.0


def test_two_robots_teaching_one_label_end_in_one_order(pg_url) -> None:
    """Both teach "mug" at once, past the cap: the end state is exactly the paper's rules
    applied to the views in the order of their events."""
    rng = np.random.default_rng(5)
    views = {name: rng.random((40, 8)) for name in ("a", "b")}
    done: dict[str, list[tuple[int, np.ndarray]]] = {"a": [], "b": []}
    params = {"cap": 4, "n": 2}
    PostgresMemory.open(pg_url, params=params).close()

    def robot(name: str) -> None:
        with PostgresMemory.open(pg_url) as memory:
            for view in views[name]:
                done[name].append((memory.learn_one(view, "mug"), view))

    threads = [threading.Thread(target=robot, args=(n,)) for n in ("a", "b")]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    order = sorted(done["a"] + done["b"], key=lambda item: item[0])
    replay = make_learner("incremental", **params)
    for _, view in order:
        replay.learn_one(view, "mug")
    with PostgresMemory.open(pg_url) as memory:
        assert [s for s, _ in order] == [e.seq for e in memory.events()]
        state = memory.learner.label_state("mug")
        for key, value in replay.label_state("mug").items():
            np.testing.assert_array_equal(state[key], value)
        assert memory.stats().n_updates == 80
        assert memory.stats().per_label["mug"] == 4


def test_unreachable_server_answers_from_the_replica_and_refuses_to_learn(
    pg_server: PgServer,
    pg_url: str,
) -> None:
    port = urlsplit(pg_url).port
    assert port is not None
    proxy = TcpProxy(port)
    try:
        robot_url = proxy.url(pg_url)
        with PostgresMemory.open(robot_url, connect_timeout=2) as robot:
            robot.learn_one(np.full(8, 1.0), "cup")
            robot.learn_one(np.full(8, 5.0), "ball")
            before = robot.stats()
            proxy.cut()
            assert robot.predict_one(np.full(8, 1.1)) == "cup"  # from the replica
            with pytest.raises(MemoryUnavailableError, match="cannot learn right now"):
                robot.learn_one(np.full(8, 9.0), "plate")
            with pytest.raises(MemoryUnavailableError):
                robot.forget("cup")
            assert robot.stats() == before and not robot.online
            assert robot.predict_one(np.full(8, 4.9)) == "ball"
            with PostgresMemory.open(pg_url) as other:  # the fleet goes on meanwhile
                assert other.labels() == ["ball", "cup"]  # nothing half-written
                other.learn_one(np.full(8, 20.0), "lamp")
            proxy.restore()
            assert _followed(robot, ["ball", "cup", "lamp"])
            robot.learn_one(np.full(8, 9.0), "plate")
            assert robot.differences() == []
    finally:
        proxy.close()


def _followed(robot: PostgresMemory, labels: list[str], seconds: float = 5.0) -> bool:
    """Whether the replica shows ``labels`` within ``seconds``: it tries the server again a
    second after the last failure, in the background (a read never waits on it), and catches
    up on the first read after it connected."""
    deadline = time.monotonic() + seconds
    while sorted(robot.labels()) != labels and time.monotonic() < deadline:
        time.sleep(0.05)
    return sorted(robot.labels()) == labels


def test_unreachable_at_start_is_one_clear_error(pg_server) -> None:
    url = "postgresql://postgres@127.0.0.1:9/none"
    with pytest.raises(MemoryUnavailableError, match="cannot be reached"):
        PostgresMemory.open(url, connect_timeout=1)


def run_cli(capsys, *argv: str) -> tuple[int, list[dict], str]:
    from teachbot.agent.cli import main

    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, [json.loads(line) for line in out.splitlines()], err


def test_cli_output_is_the_same_on_both_backends(tmp_path, pg_url, capsys) -> None:
    from tests.test_cli import write_image

    red = write_image(tmp_path / "red.png", (220, 30, 30))
    green = write_image(tmp_path / "green.png", (30, 200, 40))
    outputs = {}
    for memory in (str(tmp_path / "m.sqlite"), pg_url):
        steps = [
            ["learn", str(red), "--label", "apple"],
            ["learn", str(green), "--label", "pear"],
            ["list"],
            ["recognize", str(red)],
            ["relabel", "pear", "green pear"],
            ["forget", "apple"],
            ["list"],
        ]
        got = []
        for step in steps:
            code, out, err = run_cli(capsys, "memory", "--memory", memory, *step)
            assert code == 0, err
            got.append(out)
        code, show, _ = run_cli(capsys, "memory", "--memory", memory, "show")
        assert show[0]["integrity"] == "ok"
        got.append([{k: v for k, v in show[0].items() if k != "path"}])
        code, out, err = run_cli(capsys, "memory", "--memory", memory, "forget", "nothing")
        assert code == 2 and "unknown label" in err
        outputs[memory] = got
    first, second = outputs.values()
    assert first == second


def test_memory_copy_between_sqlite_and_postgresql(tmp_path, pg_url, blob_stream, capsys) -> None:
    xs, ys = blob_stream
    source = tmp_path / "robot.sqlite"
    with MemoryStore.open(source, params={"cap": 5}, descriptor="hsv") as lite:
        for x, y in zip(xs[:100], ys[:100], strict=True):
            lite.learn_one(x, y)
        expected = lite.learner.predict_many(xs[200:])
        stats = lite.stats()
    code, out, err = run_cli(capsys, "memory", "copy", str(source), pg_url)
    assert code == 0, err
    assert out == [
        {"copied": str(source), "to": pg_url, "labels": 8, "stored_vectors": 40, "thumbnails": 0}
    ]
    with PostgresMemory.open(pg_url) as pg:
        assert pg.learner.predict_many(xs[200:]) == expected
        assert pg.stats() == stats and pg.descriptor == "hsv"
        assert pg.learner.params()["cap"] == 5
    back = tmp_path / "back.sqlite"
    code, out, err = run_cli(capsys, "memory", "copy", pg_url, str(back))
    assert code == 0, err
    with MemoryStore.open(back) as again:
        assert again.learner.predict_many(xs[200:]) == expected and again.stats() == stats
    code, _, err = run_cli(capsys, "memory", "copy", str(source), pg_url)
    assert code == 2 and "already holds objects" in err
    code, _, err = run_cli(capsys, "memory", "copy", str(tmp_path / "none.sqlite"), pg_url)
    assert code == 2 and "no such memory" in err


def test_agents_of_two_robots_share_what_they_learn(pg_url) -> None:
    """One robot's agent is taught in a conversation; another robot's agent answers."""
    from teachbot.agent.config import TeachbotConfig
    from teachbot.agent.core import Agent
    from teachbot.perception.events import Interaction, ObjectView, Utterance

    views = Path(__file__).resolve().parents[1] / "scenarios" / "views"
    one = Agent(TeachbotConfig(), memory_path=pg_url).setup()
    two = Agent(TeachbotConfig(), memory_path=pg_url).setup()
    try:
        assert isinstance(one.memory, PostgresMemory)
        one.see(Interaction("show", 0.0, (ObjectView(str(views / "apple_1.png")),)))
        taught = one.hear(Utterance("this is an apple", 0.1, 1.0))
        assert taught.changes and taught.changes[0].label == "apple"
        start = time.perf_counter()  # the notification travels through the server
        while "apple" not in two.memory.labels() and time.perf_counter() - start < 1.0:
            time.sleep(0.005)
        two.see(Interaction("show", 0.0, (ObjectView(str(views / "apple_2.png")),)))
        asked = two.hear(Utterance("what is this?", 0.1, 1.0))
        assert asked.answer == "apple"
    finally:
        one.close()
        two.close()
    with PostgresMemory.open(pg_url) as memory:
        assert memory.labels() == ["apple"] and memory.descriptor == "hcrgb"


def test_config_memory_path_takes_a_url(tmp_path, pg_url, capsys) -> None:
    from tests.test_cli import write_image

    config = tmp_path / "c.yaml"
    config.write_text(f"memory:\n  path: {pg_url}\n")
    red = write_image(tmp_path / "red.png", (220, 30, 30))
    code, out, err = run_cli(
        capsys, "memory", "--config", str(config), "learn", str(red), "--label", "apple"
    )
    assert code == 0, err
    code, out, err = run_cli(capsys, "memory", "--config", str(config), "show")
    assert code == 0 and out[0]["path"] == pg_url and out[0]["labels"] == 1


def test_a_robot_starts_from_its_replica_file_while_the_server_is_away(
    tmp_path: Path, pg_server: PgServer, pg_url: str
) -> None:
    port = urlsplit(pg_url).port
    assert port is not None
    proxy = TcpProxy(port)
    replica = tmp_path / "replica.npz"
    try:
        robot_url = proxy.url(pg_url)
        with PostgresMemory.open(robot_url, connect_timeout=2, replica=replica) as robot:
            robot.learn_one(np.full(8, 1.0), "cup")
            robot.learn_one(np.full(8, 5.0), "ball")
        assert replica.is_file()
        proxy.cut()
        # the server is away at start: the memory opens from the file, recognition only
        robot = PostgresMemory.open(robot_url, connect_timeout=1, replica=replica)
        try:
            assert not robot.online and robot.labels() == ["ball", "cup"]
            assert robot.predict_one(np.full(8, 4.8)) == "ball"
            with pytest.raises(MemoryUnavailableError, match="cannot learn right now"):
                robot.learn_one(np.full(8, 9.0), "plate")
            with PostgresMemory.open(pg_url) as other:  # the fleet goes on meanwhile
                other.learn_one(np.full(8, 20.0), "lamp")
                other.forget("cup")
            proxy.restore()
            assert _followed(robot, ["ball", "lamp"]) and robot.online
            robot.learn_one(np.full(8, 9.0), "plate")
            assert robot.differences() == []
        finally:
            robot.close()
        # the file followed: another start with the server away knows the plate
        proxy.cut()
        with PostgresMemory.open(robot_url, connect_timeout=1, replica=replica) as again:
            assert again.labels() == ["ball", "lamp", "plate"]
    finally:
        proxy.close()


def test_a_replica_file_of_another_memory_is_refused(
    tmp_path: Path, pg_server: PgServer, pg_url: str
) -> None:
    from teachbot.memory.replica import load_replica, save_replica

    replica = tmp_path / "replica.npz"
    with PostgresMemory.open(pg_url, replica=replica) as memory:
        memory.learn_one(np.full(8, 1.0), "cup")
    with pytest.raises(MemoryStoreError, match="a replica of"):
        load_replica(replica, "postgresql://postgres@127.0.0.1:9/other")
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"not a replica")
    with pytest.raises(MemoryStoreError, match="unreadable replica"):
        load_replica(bad, pg_url)
    # a replica of a memory the server has made anew since (another creation stamp): on
    # reconnection it is reloaded whole, never merged with the old one
    port = urlsplit(pg_url).port
    assert port is not None
    proxy = TcpProxy(port)
    try:
        robot_url = proxy.url(pg_url)
        ghost = make_learner("incremental")
        ghost.learn_one(np.full(8, 7.0), "ghost")
        old = tmp_path / "old.npz"
        save_replica(old, robot_url, "another creation", ghost, "incremental", None, 10**6)
        proxy.cut()
        with PostgresMemory.open(robot_url, connect_timeout=1, replica=old) as robot:
            assert robot.labels() == ["ghost"]
            proxy.restore()
            assert _followed(robot, ["cup"]) and robot.differences() == []
    finally:
        proxy.close()


def test_the_replica_file_follows_the_config(
    tmp_path: Path, pg_url: str, capsys, monkeypatch: pytest.MonkeyPatch
) -> None:
    from tests.test_cli import write_image

    monkeypatch.setenv("TEACHBOT_CACHE_DIR", str(tmp_path / "cache"))
    red = write_image(tmp_path / "red.png", (220, 30, 30))
    code, _, err = run_cli(
        capsys, "memory", "--memory", pg_url, "learn", str(red), "--label", "apple"
    )
    assert code == 0, err
    (auto,) = (tmp_path / "cache" / "replicas").glob("*.npz")  # memory.replica: auto
    config = tmp_path / "c.yaml"
    mine = tmp_path / "robot-replica.npz"
    for value, made in (("none", None), (str(mine), mine)):
        config.write_text(f"memory:\n  path: {pg_url}\n  replica: {value}\n")
        auto.unlink(missing_ok=True)
        code, _, err = run_cli(
            capsys, "memory", "--config", str(config), "learn", str(red), "--label", "pear"
        )
        assert code == 0, err
        assert not auto.exists() and (made is None or made.is_file())
    config.write_text(f"memory:\n  path: {pg_url}\n  replica: ' '\n")
    code, _, err = run_cli(capsys, "memory", "--config", str(config), "list")
    assert code == 2 and "memory.replica" in err
