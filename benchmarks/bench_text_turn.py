"""A text turn's reply latency over HTTP, this tree against another checkout, interleaved.

Starts ``teachbot serve`` from this tree and from ``--old`` (a checkout of an earlier commit,
e.g. ``git worktree add /tmp/old 01fe04c``; its CLI is ``python -m teachbot`` or, before the
one import name, ``python -m agent``), each on a fresh memory, then posts the same text turns
to both in turn (old, new, old, new, ...) on one keep-alive client each, so both see the same
machine load. Prints the median and p95 round trip of each and their ratio.

    python benchmarks/bench_text_turn.py --old /tmp/old --turns 400
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx

ROOT = Path(__file__).resolve().parents[1]
TURNS = ["hello", "what do you know?", "thanks", "what is this?", "never mind"]


def start(tree: Path, work: Path) -> tuple[subprocess.Popen[str], str]:
    module = "teachbot" if (tree / "teachbot" / "__main__.py").exists() else "agent"
    env = {**os.environ, "XDG_DATA_HOME": str(work / "data"), "TEACHBOT_CACHE_DIR": str(work)}
    proc = subprocess.Popen(
        [sys.executable, "-m", module, "serve", "--port", "0", "--memory", str(work / "m.sqlite")],
        cwd=tree, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, env=env,
    )  # fmt: skip
    assert proc.stdout is not None
    line = proc.stdout.readline()
    if not line:
        raise SystemExit(f"{tree}: teachbot serve did not start")
    return proc, json.loads(line)["url"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--old", required=True, help="a checkout of the commit to compare with")
    ap.add_argument("--turns", type=int, default=400, help="text turns posted to each server")
    args = ap.parse_args()
    trees = {"old": Path(args.old).resolve(), "new": ROOT}
    with tempfile.TemporaryDirectory() as tmp:
        servers = {}
        for name, tree in trees.items():
            work = Path(tmp) / name
            work.mkdir()
            servers[name] = start(tree, work)
        clients = {
            name: httpx.Client(base_url=url, timeout=30) for name, (_, url) in servers.items()
        }
        ms: dict[str, list[float]] = {name: [] for name in servers}
        try:
            for client in clients.values():  # warm up: the first turns load the grammar
                for text in TURNS:
                    client.post("/utterances", json={"text": text}).raise_for_status()
            for k in range(args.turns):
                for name in ("old", "new") if k % 2 == 0 else ("new", "old"):
                    text = TURNS[k % len(TURNS)]
                    t0 = time.perf_counter()
                    clients[name].post("/utterances", json={"text": text}).raise_for_status()
                    ms[name].append((time.perf_counter() - t0) * 1e3)
        finally:
            for client in clients.values():
                client.close()
            for proc, _ in servers.values():
                proc.send_signal(signal.SIGTERM)
                proc.wait(30)
    print(f"{'server':8} {'turns':>6} {'median ms':>10} {'p95 ms':>8}")
    for name, values in ms.items():
        p95 = statistics.quantiles(values, n=20)[-1]
        print(f"{name:8} {len(values):6d} {statistics.median(values):10.2f} {p95:8.2f}")
    ratio = statistics.median(ms["new"]) / statistics.median(ms["old"])
    print(f"new / old median: {ratio:.3f}")


if __name__ == "__main__":
    main()
