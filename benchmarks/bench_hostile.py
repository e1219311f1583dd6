"""Hostile callers and hostile input, the long form (issue 27); loopback only, bounded.

    python benchmarks/bench_hostile.py flood   # header floods: uvicorn's defaults vs serve()'s
    python benchmarks/bench_hostile.py fuzz    # 400+ CLI cases, 2,000 WAVs, 1,000 images,
                                               # 5,000 texts

``flood`` starts the same app twice, each in its own process: with the uvicorn config that
``teachbot serve`` used before issue 27 (uvicorn's defaults: httptools, no header cap, no
header deadline) and with :func:`teachbot.agent.service.http.server_config` (h11 with a
64 KiB header buffer, a 10 s header deadline). Against each: 600 connections that send one
header line a second for ``--seconds``, while ``/health`` is asked every 50 ms (p50, p95, max,
failures; how many slow connections the server still holds at the end), then one connection
streaming a single header of up to ``--big-mib`` MiB (bytes taken before the server closes it,
the server's RSS growth). ``fuzz`` prints the outcome counts of each suite of
``tests/hostile.py``: the targets are 0 foreign exceptions, 0 tracebacks, 0 hangs.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def _child(mode: str, memory: str) -> None:
    """Serve the app on a free loopback port with ``mode``'s uvicorn config; print the port."""
    import uvicorn

    from teachbot.agent.service.http import allowed_hosts, create_app, open_socket, server_config
    from teachbot.agent.service.shared import SharedAgent

    service = SharedAgent(None, Path(memory))
    sock = open_socket("127.0.0.1", 0)
    app = create_app(service, hosts=allowed_hosts("127.0.0.1"))
    if mode == "before":
        config = uvicorn.Config(app, log_level="warning", lifespan="on", access_log=False)
    else:
        config = server_config(app)
    server = uvicorn.Server(config)
    original = server.startup

    async def startup(sockets: object = None) -> None:
        await original(sockets=sockets)
        print(json.dumps({"port": sock.getsockname()[1]}), flush=True)

    server.startup = startup  # type: ignore[method-assign]
    server.run(sockets=[sock])


def _rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


async def _health(port: int) -> float | None:
    started = time.perf_counter()
    try:
        reader, writer = await asyncio.wait_for(asyncio.open_connection("127.0.0.1", port), 5)
        writer.write(b"GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n")
        data = await asyncio.wait_for(reader.read(), 5)
        writer.close()
    except (TimeoutError, OSError):
        return None
    return (time.perf_counter() - started) * 1e3 if data.startswith(b"HTTP/1.1 200") else None


async def _slow(port: int, seconds: float, open_at_end: list[int]) -> None:
    try:
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
    except OSError:
        return
    writer.write(b"GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n")
    deadline = time.monotonic() + seconds
    try:
        while time.monotonic() < deadline:
            await asyncio.sleep(1.0)
            writer.write(b"X-Slow: 1\r\n")
            await writer.drain()
            if reader.at_eof():
                return
        open_at_end.append(0 if reader.at_eof() else 1)
    except OSError:
        return
    finally:
        writer.close()


async def _flood(port: int, connections: int, seconds: float) -> dict[str, float]:
    open_at_end: list[int] = []
    slow = [asyncio.create_task(_slow(port, seconds, open_at_end)) for _ in range(connections)]
    await asyncio.sleep(1.0)  # every slow connection is open
    times: list[float] = []
    failures = 0
    end = time.monotonic() + seconds - 2
    while time.monotonic() < end:
        took = await _health(port)
        if took is None:
            failures += 1
        else:
            times.append(took)
        await asyncio.sleep(0.05)
    await asyncio.gather(*slow)
    q = statistics.quantiles(times, n=20) if len(times) > 1 else [float("nan")] * 19
    return {
        "p50": statistics.median(times) if times else float("nan"),
        "p95": q[18],
        "max": max(times, default=float("nan")),
        "failures": failures,
        "asked": len(times) + failures,
        "still_open": sum(open_at_end),
    }


async def _big_header(port: int, limit_mib: int) -> int:
    """Bytes of one header the server took before closing the connection."""
    reader, writer = await asyncio.open_connection("127.0.0.1", port)
    writer.write(b"GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: ")
    sent, chunk = 0, b"y" * 65536
    try:
        while sent < limit_mib * 1024 * 1024:
            writer.write(chunk)
            await asyncio.wait_for(writer.drain(), 5)
            sent += len(chunk)
            if reader.at_eof():
                break
        writer.write(b"\r\n\r\n")
        await asyncio.wait_for(writer.drain(), 5)
        await asyncio.wait_for(reader.read(100), 5)
    except (TimeoutError, OSError):
        pass
    finally:
        writer.close()
    return sent


def _turns(port: int, count: int) -> tuple[float, float]:
    """p50 and p95 ms of ``count`` text turns on one keep-alive connection (the parse cost
    of h11 against httptools on the service's common request)."""
    import httpx

    times = []
    with httpx.Client(base_url=f"http://127.0.0.1:{port}") as client:
        for i in range(count):
            started = time.perf_counter()
            client.post("/utterances", json={"text": "hello" if i % 2 else "what is this?"})
            times.append((time.perf_counter() - started) * 1e3)
    return statistics.median(times), statistics.quantiles(times, n=20)[18]


def _one(mode: str, args: argparse.Namespace, tmp: str) -> dict[str, float]:
    env = {**os.environ, "TEACHBOT_CACHE_DIR": f"{tmp}/cache", "XDG_DATA_HOME": tmp}
    proc = subprocess.Popen(
        [sys.executable, __file__, "_child", mode, f"{tmp}/{mode}.sqlite"],
        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd=ROOT, env=env,
    )  # fmt: skip
    try:
        assert proc.stdout is not None
        port = json.loads(proc.stdout.readline())["port"]
        turns = _turns(port, args.turns)
        quiet = asyncio.run(_flood(port, 0, 6))
        loaded = asyncio.run(_flood(port, args.connections, args.seconds))
        rss0 = _rss_mb(proc.pid)
        sent = asyncio.run(_big_header(port, args.big_mib))
        rss1 = _rss_mb(proc.pid)
        after = asyncio.run(_health(port))
    finally:
        proc.terminate()
        proc.wait(30)
    return {
        "quiet_p50": quiet["p50"], "quiet_p95": quiet["p95"], "p50": loaded["p50"],
        "p95": loaded["p95"], "max": loaded["max"], "failed": loaded["failures"],
        "asked": loaded["asked"], "still_open": loaded["still_open"], "mib": sent / 2**20,
        "rss": rss1 - rss0, "after": float(after is not None),
        "turn_p50": turns[0], "turn_p95": turns[1],
    }  # fmt: skip


def flood(args: argparse.Namespace) -> None:
    """``--rounds`` alternating runs of each config (before, after, before, ...); medians."""
    runs: dict[str, list[dict[str, float]]] = {"before": [], "after": []}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.rounds):
            for mode in runs:
                runs[mode].append(_one(mode, args, tmp))
    load = os.getloadavg()[0]
    print(
        f"\n{args.connections} slow-header connections for {args.seconds:.0f} s, /health every "
        f"50 ms; medians of {args.rounds} alternating runs; load average {load:.1f}"
    )
    print(
        "| uvicorn config | text turn p50 / p95 ms | quiet p50 / p95 ms | flood p50 / p95 / "
        "max ms | failed | slow conns still open | one header: MiB taken | RSS growth MB | "
        "/health after |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for mode, rows in runs.items():
        m = {key: statistics.median(r[key] for r in rows) for key in rows[0]}
        name = "before (defaults, httptools)" if mode == "before" else "after (server_config, h11)"
        print(
            f"| {name} | {m['turn_p50']:.1f} / {m['turn_p95']:.1f} "
            f"| {m['quiet_p50']:.1f} / {m['quiet_p95']:.1f} | {m['p50']:.1f} / "
            f"{m['p95']:.1f} / {m['max']:.0f} | {m['failed']:.0f}/{m['asked']:.0f} | "
            f"{m['still_open']:.0f} | {m['mib']:.2f} | {m['rss']:.0f} | "
            f"{sum(r['after'] for r in rows):.0f}/{len(rows)} ok |"
        )


def fuzz(args: argparse.Namespace) -> None:
    import cv2
    import numpy as np

    from teachbot.agent.cli import main
    from tests import hostile

    with tempfile.TemporaryDirectory() as name:
        tmp = Path(name)
        os.environ.update(hostile.env_for(tmp))
        image = tmp / "view.png"
        cv2.imwrite(str(image), np.full((32, 32, 3), 120, np.uint8))
        memory = tmp / "memory.sqlite"
        main(["memory", "--memory", str(memory), "learn", "--label", "mug", str(image)])
        results = []
        started = time.perf_counter()
        cases = hostile.cli_cases(tmp / "files", memory, image)
        outcome, _ = hostile.run_cli(cases, memory)
        results.append(
            ("CLI command lines (in-process main)", outcome, time.perf_counter() - started)
        )
        for label, run in (
            ("WAV files (read_audio)", lambda: hostile.run_wavs(tmp, args.wavs, args.seed)),
            ("images (decode_image)", lambda: hostile.run_images(args.images, args.seed)),
            ("texts (Agent.hear)",
             lambda: hostile.run_texts(tmp / "t.sqlite", args.texts, args.seed)),
        ):  # fmt: skip
            started = time.perf_counter()
            results.append((label, run(), time.perf_counter() - started))
    print(
        "\n| suite | cases | accepted | refused (own error) | foreign / traceback / hang "
        "| slowest ms | s |"
    )
    print("|---|---|---|---|---|---|---|")
    for label, outcome, seconds in results:
        print(outcome.row(label) + f" {seconds:.0f} |")
    for label, outcome, _ in results:
        for finding in outcome.foreign[:10]:
            print(f"  {label}: {finding}")


def main() -> None:
    if len(sys.argv) > 1 and sys.argv[1] == "_child":
        _child(sys.argv[2], sys.argv[3])
        return
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="part", required=True)
    fl = sub.add_parser("flood")
    fl.add_argument("--connections", type=int, default=600)
    fl.add_argument("--seconds", type=float, default=20.0)
    fl.add_argument("--big-mib", type=int, default=64)
    fl.add_argument("--rounds", type=int, default=3)
    fl.add_argument("--turns", type=int, default=300, help="keep-alive text turns first")
    fz = sub.add_parser("fuzz")
    fz.add_argument("--wavs", type=int, default=2000)
    fz.add_argument("--images", type=int, default=1000)
    fz.add_argument("--texts", type=int, default=5000)
    fz.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    flood(args) if args.part == "flood" else fuzz(args)


if __name__ == "__main__":
    main()
