"""Real servers for the service tests: uvicorn in a thread, ``teachbot serve`` in a process."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]


def needs_service() -> None:
    for name in ("fastapi", "uvicorn", "websockets", "httpx"):
        pytest.importorskip(name, reason=f"needs {name} (pip install -e '.[service,dev]')")


def png(colour: tuple[int, int, int], size: int = 64, seed: int = 0) -> bytes:
    """An object view: a coloured square with a little noise (RGB colour)."""
    rng = np.random.default_rng(seed)
    image = np.zeros((size, size, 3), np.int16)
    image[:] = colour
    image += rng.integers(-12, 13, size=image.shape)
    bgr = np.clip(image, 0, 255).astype(np.uint8)[:, :, ::-1]
    ok, data = cv2.imencode(".png", bgr)
    assert ok
    return data.tobytes()


class ServerThread:
    """A real uvicorn server on a free loopback port, in this process."""

    def __init__(self, memory: Path, token: str | None = None, config: Any = None) -> None:
        import uvicorn

        from teachbot.agent.service.http import create_app, open_socket
        from teachbot.agent.service.shared import SharedAgent

        self.service = SharedAgent(config, memory)
        self.sock = open_socket("127.0.0.1", 0)
        self.url = f"http://127.0.0.1:{self.sock.getsockname()[1]}"
        app = create_app(self.service, token)
        self.server = uvicorn.Server(
            uvicorn.Config(app, log_level="warning", lifespan="on", access_log=False)
        )
        self.thread = threading.Thread(
            target=self.server.run, kwargs={"sockets": [self.sock]}, daemon=True
        )

    def __enter__(self) -> ServerThread:
        self.thread.start()
        deadline = time.monotonic() + 60
        while not self.server.started:
            if not self.thread.is_alive() or time.monotonic() > deadline:
                raise RuntimeError("the test server did not start")
            time.sleep(0.02)
        return self

    def __exit__(self, *exc: object) -> None:
        self.server.should_exit = True
        self.thread.join(30)
        self.sock.close()


@contextmanager
def served(tmp_path: Path, **kwargs: Any) -> Iterator[ServerThread]:
    with ServerThread(tmp_path / "memory.sqlite", **kwargs) as server:
        yield server


def serve_process(
    memory: Path, *extra: str, env: dict[str, str] | None = None
) -> tuple[subprocess.Popen[str], str]:
    """``teachbot serve --port 0`` as a child process, and the URL it printed."""
    environ = {**os.environ, **(env or {})}
    proc = subprocess.Popen(
        [sys.executable, "-m", "teachbot", "serve", "--port", "0", "--memory", str(memory), *extra],
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
        cwd=ROOT,
        env=environ,
    )
    assert proc.stdout is not None
    line = proc.stdout.readline()
    if not line:
        proc.kill()
        raise RuntimeError(f"teachbot serve exited with {proc.wait()} before serving")
    return proc, json.loads(line)["url"]
