"""Two robots on one PostgreSQL (issue 26): how fast B follows A, and what an outage leaves.

    TEACHBOT_TEST_PG=postgresql://... TEACHBOT_PG_DIR=... \\
        python benchmarks/bench_fleet.py [--changes 100] [--outage] [--code DIR]

(``source .ci/postgres.sh; teachbot_pg_start`` gives both variables.) Two ``teachbot serve``
processes (A and B, ``--no-preload``: nothing here needs the models) on a fresh database.

Following: A makes ``--changes`` changes one after another (teach X, rename X to Y, forget
Y, ...); from the moment A's answer arrives, the time until B's ``GET /objects`` shows the
change (polled every 10 ms) and until B's ``/events`` WebSocket carries it; p50, p95 and the
worst, per op. A change B has not shown after 5 s counts as missed (the unchanged code
follows nothing: ``--code DIR`` runs the servers from another checkout, e.g. ``git archive``
of the commit before).

``--outage``: A teaches in a loop; mid-way the PostgreSQL server is stopped (``pg_ctl stop -m
immediate``: a crash), A goes on teaching (its refusals counted by status), A is SIGTERMed in
the outage, the server is started again, A restarted; then every acknowledged (200) teach must
be on A and on B, exactly once in the server's audit trail.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
import uuid
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit, urlunsplit

import httpx
import psycopg

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.test_service_helpers import png  # noqa: E402


def serve(code: Path, url: str, env: dict[str, str]) -> tuple[subprocess.Popen[str], str]:
    proc = subprocess.Popen(
        [sys.executable, "-m", "teachbot", "serve", "--port", "0", "--memory", url,
         *(["--no-preload"] if (code / "agent" / "service" / "status.py").exists() else [])],
        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd=code, env=env,
    )  # fmt: skip
    assert proc.stdout is not None
    line = proc.stdout.readline()
    if not line:
        raise SystemExit(f"serve exited {proc.wait()}")
    return proc, json.loads(line)["url"]


def stop(proc: subprocess.Popen[str]) -> None:
    proc.send_signal(signal.SIGTERM)
    proc.wait(60)


def teach(client: httpx.Client, name: str, seed: int) -> int:
    colour = (seed * 37 % 255, seed * 91 % 255, seed * 53 % 255)
    r = client.post("/views", content=png(colour, seed=seed), headers={"content-type": "image/png"})
    if r.status_code != 200:
        return r.status_code
    return client.post("/utterances", json={"text": f"this is a {name}"}).status_code


def pct(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def follow(code: Path, url: str, env: dict[str, str], changes: int) -> None:
    from websockets.sync.client import connect

    a, url_a = serve(code, url, env)
    b, url_b = serve(code, url, env)
    seen: dict[tuple[str, str], float] = {}

    def listen(ws: Any) -> None:
        try:
            while True:
                m = json.loads(ws.recv())
                if m.get("type") == "memory" and m.get("op") in ("learn", "rename", "forget"):
                    seen.setdefault((m["op"], m["label"]), time.perf_counter())
        except Exception:
            return

    ws = contextlib.ExitStack().enter_context(
        connect(url_b.replace("http", "ws") + "/events", open_timeout=10)
    )
    threading.Thread(target=listen, args=(ws,), daemon=True).start()
    lat: dict[str, list[float]] = {"learn": [], "rename": [], "forget": []}
    ev: dict[str, list[float]] = {"learn": [], "rename": [], "forget": []}
    missed = 0
    try:
        with httpx.Client(base_url=url_a, timeout=30) as ca, httpx.Client(base_url=url_b) as cb:
            for i in range(changes):
                n = i // 3
                op = ("learn", "rename", "forget")[i % 3]
                x, y = f"thing {n}", f"renamed {n}"
                if op == "learn":
                    ok = teach(ca, x, n) == 200
                    label, want = x, lambda ls, x=x: x in ls
                elif op == "rename":
                    ok = ca.patch(f"/objects/{x}", json={"label": y}).status_code == 200
                    label, want = y, lambda ls, x=x, y=y: y in ls and x not in ls
                else:
                    ok = ca.delete(f"/objects/{y}").status_code == 200
                    label, want = y, lambda ls, y=y: y not in ls
                t0 = time.perf_counter()
                if not ok:
                    raise SystemExit(f"A refused change {i} ({op})")
                while not want({o["label"] for o in cb.get("/objects").json()}):
                    if time.perf_counter() - t0 > 5:
                        missed += 1
                        break
                    time.sleep(0.01)
                else:
                    lat[op].append(time.perf_counter() - t0)
                while (op, label) not in seen and time.perf_counter() - t0 < 5:
                    time.sleep(0.005)
                if (op, label) in seen:
                    ev[op].append(seen[(op, label)] - t0)
    finally:
        ws.close()
        stop(a)
        stop(b)
    print(f"code: {code}\n")
    print("| op | n | B's /objects p50 ms | p95 ms | max ms | B's /events p50 ms | p95 ms |")
    print("|---|---|---|---|---|---|---|")
    every = [v for vs in lat.values() for v in vs]
    events = [v for vs in ev.values() for v in vs]
    for name, vs in [*lat.items(), ("all", every)]:
        es = ev.get(name, events)
        if vs:
            print(f"| {name} | {len(vs)} | {statistics.median(vs) * 1e3:.0f} | "
                  f"{pct(vs, 0.95) * 1e3:.0f} | {max(vs) * 1e3:.0f} | "
                  f"{statistics.median(es) * 1e3 if es else float('nan'):.0f} | "
                  f"{pct(es, 0.95) * 1e3 if es else float('nan'):.0f} |")  # fmt: skip
    print(f"\nmissed (not on B's /objects within 5 s): {missed} of {changes}; "
          f"on B's /events: {len(events)} of {changes}")  # fmt: skip


def outage(code: Path, url: str, env: dict[str, str], pg_dir: Path) -> None:
    bindir = next(Path(p) for p in sorted(Path("/usr/lib/postgresql").glob("*/bin")))
    run_as = ["runuser", "-u", "postgres", "--"] if os.geteuid() == 0 else []

    def pg_ctl(*args: str) -> None:
        subprocess.run([*run_as, str(bindir / "pg_ctl"), "-D", str(pg_dir / "data"), "-w",
                        *args], check=True, capture_output=True)  # fmt: skip

    a, url_a = serve(code, url, env)
    b, url_b = serve(code, url, env)
    acked: list[str] = []
    codes: dict[int, int] = {}
    with httpx.Client(base_url=url_a, timeout=30) as ca:
        for n in range(40):
            if n == 15:
                pg_ctl("-m", "immediate", "stop")
                t_down = time.monotonic()
            name = f"crate {n}"
            code_ = teach(ca, name, n)
            codes[code_] = codes.get(code_, 0) + 1
            if code_ == 200:
                acked.append(name)
    stop(a)  # SIGTERM in the outage
    down = time.monotonic() - t_down
    pg_ctl("-l", str(pg_dir / "server.log"), "start")
    a, url_a = serve(code, url, env)
    time.sleep(1.5)
    try:
        with httpx.Client(base_url=url_a) as ca, httpx.Client(base_url=url_b) as cb:
            on_a = {o["label"] for o in ca.get("/objects").json()}
            deadline = time.monotonic() + 10
            while True:
                on_b = {o["label"] for o in cb.get("/objects").json()}
                if set(acked) <= on_b or time.monotonic() > deadline:
                    break
                time.sleep(0.1)
    finally:
        stop(a)
        stop(b)
    with psycopg.connect(url) as conn:
        rows = conn.execute(
            "SELECT label, count(*) FROM teachbot.events WHERE op = 'learn' GROUP BY label"
        ).fetchall()
    counts = dict(rows)
    print(f"\noutage: 40 teaches on A, the server crashed before the 16th ({down:.1f} s down, A "
          "SIGTERMed in it), both restarted")  # fmt: skip
    print(f"answers: {dict(sorted(codes.items()))}; acknowledged {len(acked)}")
    print(f"acknowledged missing on A: {len(set(acked) - on_a)}, on B: {len(set(acked) - on_b)}")
    print(
        f"doubled in the audit trail: {sum(1 for c in counts.values() if c > 1)}; "
        f"learned but never acknowledged: {sorted(set(counts) - set(acked))}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--changes", type=int, default=100)
    parser.add_argument("--outage", action="store_true")
    parser.add_argument("--code", type=Path, default=ROOT)
    args = parser.parse_args()
    base = os.environ.get("TEACHBOT_TEST_PG")
    if not base:
        raise SystemExit("set TEACHBOT_TEST_PG (source .ci/postgres.sh; teachbot_pg_start)")
    name = f"bench_fleet_{uuid.uuid4().hex[:8]}"
    with psycopg.connect(base, autocommit=True) as conn:
        conn.execute(f'CREATE DATABASE "{name}"')
    url = urlunsplit(urlsplit(base)._replace(path=f"/{name}"))
    home = Path(tempfile.mkdtemp(prefix="bench-fleet-"))
    (home / "data" / "teachbot").mkdir(parents=True)  # the unchanged code needs it made
    env = {**os.environ, "XDG_DATA_HOME": str(home / "data"), "TEACHBOT_CACHE_DIR": str(home)}
    follow(args.code.resolve(), url, env, args.changes)
    if args.outage:
        pg_dir = os.environ.get("TEACHBOT_PG_DIR")
        if not pg_dir:
            raise SystemExit("--outage needs TEACHBOT_PG_DIR (the server's folder, to stop it)")
        with psycopg.connect(base, autocommit=True) as conn:
            conn.execute(f'DROP DATABASE "{name}" WITH (FORCE)')
            conn.execute(f'CREATE DATABASE "{name}"')
        outage(args.code.resolve(), url, env, Path(pg_dir))


if __name__ == "__main__":
    main()
