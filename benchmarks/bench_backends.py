"""The SQLite and the PostgreSQL memory side by side, in one run (issue 13's targets).

- learn: one committed learn_one into an object at its cap (20 clusters), median and p95;
- predict: predict_one from the SQLite store and from a PostgreSQL replica (RAM);
- propagation: from one robot's learn_one returning to another robot's labels() showing
  the new object (LISTEN/NOTIFY), median and p95;
- fresh replica: opening a memory of 1,000 objects x 20 views (the whole load), median of 3.

The vectors are 1280-d like the CNN descriptor's (``--dim``). Learns and queries of the two
backends are interleaved, so machine noise hits both alike; quote the ratios.

    python benchmarks/bench_backends.py                       # starts its own server
    python benchmarks/bench_backends.py --url postgresql://postgres@127.0.0.1:5432/postgres
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
import time
import uuid
from pathlib import Path
from urllib.parse import urlsplit, urlunsplit

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from teachbot.memory import IncrementalClusterMemory, MemoryStore
from teachbot.memory.persistence import PersistentMemory
from teachbot.memory.postgres import PostgresMemory

CAP = 20


def percentiles(times: list[float]) -> tuple[float, float]:
    ms = np.asarray(times) * 1000.0
    return float(np.median(ms)), float(np.percentile(ms, 95))


def filled(n_objects: int, dim: int, rng: np.random.Generator) -> IncrementalClusterMemory:
    """A learner holding ``n_objects`` x CAP views (no merges yet), cosine distance."""
    learner = IncrementalClusterMemory(cap=CAP, distance="cosine")
    centres = rng.normal(size=(n_objects, dim))
    for view in range(CAP):
        for obj in range(n_objects):
            x = centres[obj] + 0.7 * rng.normal(size=dim)
            learner.learn_one(x / np.linalg.norm(x), f"object {obj}")
        del view
    return learner


def copy_learner(learner: IncrementalClusterMemory, target: PersistentMemory) -> None:
    """Bulk-load a learner into an empty memory (what ``memory copy`` does)."""
    source = MemoryStore(Path("bench"), None, learner, "incremental", "cnn", True)
    source.copy_into(target)


def database(server: str, name: str) -> str:
    import psycopg

    with psycopg.connect(server, autocommit=True) as conn:
        conn.execute(f'CREATE DATABASE "{name}"')
    return urlunsplit(urlsplit(server)._replace(path=f"/{name}"))


def drop(server: str, name: str) -> None:
    import psycopg

    with psycopg.connect(server, autocommit=True) as conn:
        conn.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--url", default=os.environ.get("TEACHBOT_TEST_PG"))
    parser.add_argument("--objects", type=int, default=100, help="for learn and predict")
    parser.add_argument("--replica-objects", type=int, default=1000)
    parser.add_argument("--dim", type=int, default=1280)
    parser.add_argument("--learns", type=int, default=100)
    parser.add_argument("--queries", type=int, default=300)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    own = None
    if not args.url:
        from tests.postgres_server import _bindir, _start_own

        bindir = _bindir()
        if bindir is None:
            print("no PostgreSQL: pass --url or install postgresql (initdb)", file=sys.stderr)
            return 2
        server, own = _start_own(bindir)
        args.url = server.url
    tag = uuid.uuid4().hex[:8]
    names = [f"bench_{tag}_a", f"bench_{tag}_b", f"bench_{tag}_c"]
    folder = Path(tempfile.mkdtemp(prefix="teachbot-bench-"))
    rows: list[tuple[str, str, str]] = []
    try:
        url = database(args.url, names[0])
        base = filled(args.objects, args.dim, rng)
        lite = MemoryStore.open(folder / "m.sqlite", params={"cap": CAP, "distance": "cosine"})
        pg = PostgresMemory.open(url, params={"cap": CAP, "distance": "cosine"})
        other = PostgresMemory.open(url)
        # the same memory with the server's commit flush off (SQLite's NORMAL trade-off)
        lazy_url = database(args.url, names[2]) + "?options=-csynchronous_commit%3Doff"
        lazy = PostgresMemory.open(lazy_url, params={"cap": CAP, "distance": "cosine"})
        for memory in (lite, pg, lazy):
            copy_learner(base, memory)
        other.sync()
        views = rng.normal(size=(args.learns + args.queries, args.dim))
        backends = (("sqlite", lite), ("postgresql", pg), ("pg, no commit flush", lazy))
        learn_times: dict[str, list[float]] = {name: [] for name, _ in backends}
        new_times: dict[str, list[float]] = {name: [] for name, _ in backends}
        for i, x in enumerate(views[: args.learns]):
            label = f"object {i % args.objects}"
            for name, memory in backends:
                start = time.perf_counter()
                memory.learn_one(x, label)
                learn_times[name].append(time.perf_counter() - start)
                start = time.perf_counter()
                memory.learn_one(x, f"single {i}")  # a new object: one view to write
                new_times[name].append(time.perf_counter() - start)
        lazy.close()
        predict_times: dict[str, list[float]] = {"sqlite": [], "postgresql replica": []}
        for x in views[args.learns :]:
            for name, memory in (("sqlite", lite), ("postgresql replica", other)):
                start = time.perf_counter()
                memory.predict_one(x)
                predict_times[name].append(time.perf_counter() - start)
        delays = []
        for i in range(50):
            pg.learn_one(views[i], f"new {i}")
            start = time.perf_counter()
            while f"new {i}" not in other.learner.labels():
                other.labels()  # a read: drains the notifications, fetches what changed
            delays.append(time.perf_counter() - start)
        assert other.differences() == []
        for name, times in learn_times.items():
            med, p95 = percentiles(times)
            rows.append(("learn, object at its cap", name, f"{med:.2f} / {p95:.2f}"))
        for name, times in new_times.items():
            med, p95 = percentiles(times)
            rows.append(("learn, new object (1 view)", name, f"{med:.2f} / {p95:.2f}"))
        for name, times in predict_times.items():
            med, p95 = percentiles(times)
            rows.append(
                (f"predict ({args.objects} objects x {CAP})", name, f"{med:.2f} / {p95:.2f}")
            )
        med, p95 = percentiles(delays)
        rows.append(("propagation to another robot", "postgresql", f"{med:.2f} / {p95:.2f}"))
        lite.close()
        pg.close()
        other.close()

        big = filled(args.replica_objects, args.dim, rng)
        big_url = database(args.url, names[1])
        with PostgresMemory.open(big_url, params={"cap": CAP, "distance": "cosine"}) as target:
            copy_learner(big, target)
        with MemoryStore.open(folder / "big.sqlite", params={"cap": CAP}) as target:
            copy_learner(big, target)
        loads: dict[str, list[float]] = {"sqlite": [], "postgresql": []}
        for _ in range(3):
            start = time.perf_counter()
            with MemoryStore.open(folder / "big.sqlite") as opened:
                assert opened.stats().stored_vectors == args.replica_objects * CAP
            loads["sqlite"].append(time.perf_counter() - start)
            start = time.perf_counter()
            with PostgresMemory.open(big_url) as opened:
                assert opened.stats().stored_vectors == args.replica_objects * CAP
            loads["postgresql"].append(time.perf_counter() - start)
        what = f"open / fresh replica ({args.replica_objects} x {CAP} views)"
        for name, times in loads.items():
            med, p95 = percentiles(times)
            rows.append((what, name, f"{med:.0f} / {p95:.0f}"))
    finally:
        for name in names:
            try:
                drop(args.url, name)
            except Exception as exc:  # the table is printed even if clean-up fails
                print(f"could not drop {name}: {exc}", file=sys.stderr)
        shutil.rmtree(folder, ignore_errors=True)
        if own is not None:
            server._pg_ctl("-m", "immediate", "stop")
            shutil.rmtree(own, ignore_errors=True)
    print(f"{args.dim}-d vectors, cap {CAP}, cosine; PostgreSQL on localhost; ms, median / p95")
    print(f"{'measure':<42} {'backend':<20} {'ms':>16}")
    for what, backend, value in rows:
        print(f"{what:<42} {backend:<20} {value:>16}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
