"""Perception in worker processes, so the body and hand models never hold the server's GIL.

A frame takes ~70-200 ms of MediaPipe and numpy; in the server's own process that time is
contended by the event loop and the agent's thread, and every text turn waits behind it. Each
worker process owns one :class:`~perception.vision.perceiver.Perceiver` (``spawn``ed: the
models are never forked from a threaded server) and runs at a lower CPU priority
(:data:`PERCEIVER_NICE`): when the cores are short, answers and turns go first and a frame
waits (it is dropped for a newer one anyway); measured in docs/embedding.md.
"""

from __future__ import annotations

import multiprocessing
import os
import threading
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np

from agent.config import PerceptionConfig

__all__ = ["PERCEIVER_NICE", "PerceiverPool"]

#: Added to a perception worker's niceness (``os.nice``) when it starts.
PERCEIVER_NICE = 10

_perceiver: Any = None


def _start(config: PerceptionConfig, parent: int, nice: int) -> None:
    global _perceiver
    from perception.vision.perceiver import Perceiver

    threading.Thread(target=_orphan_watch, args=(parent,), daemon=True).start()
    if nice:
        os.nice(nice)
    _perceiver = Perceiver(
        video=False,
        process_size=config.process_size,
        smooth_window=config.smooth_window,
        max_reach=config.max_reach,
    ).setup()


def _orphan_watch(parent: int) -> None:
    """A server killed with SIGKILL cannot stop its workers: they stop when it is gone."""
    while os.getppid() == parent:
        time.sleep(0.5)
    os._exit(0)


def _warm() -> bool:
    return _perceiver is not None


def _perceive(frame: np.ndarray, now: float, source: str) -> tuple[Any, Any, float]:
    t0 = time.perf_counter()
    perception = _perceiver.process(frame, now)
    event = _perceiver.interaction_event(perception, frame, source)
    return perception, event, (time.perf_counter() - t0) * 1e3


class PerceiverPool:
    """``workers`` perception processes; :meth:`perceive` blocks until one has the frame."""

    def __init__(
        self, config: PerceptionConfig, workers: int = 1, nice: int = PERCEIVER_NICE
    ) -> None:
        self.config = config
        self.workers = workers
        self.nice = nice
        self._pool: ProcessPoolExecutor | None = None

    def setup(self) -> PerceiverPool:
        """Start the processes and wait until each has loaded the models."""
        self._pool = ProcessPoolExecutor(
            self.workers,
            mp_context=multiprocessing.get_context("spawn"),
            initializer=_start,
            initargs=(self.config, os.getpid(), self.nice),
        )
        for ready in [self._pool.submit(_warm) for _ in range(self.workers)]:
            ready.result()
        return self

    def perceive(self, frame: np.ndarray, now: float, source: str) -> tuple[Any, Any, float]:
        """(Perception, the agent's Interaction event, ms of perception)."""
        if self._pool is None:
            raise RuntimeError("PerceiverPool.setup() has not been called")
        return self._pool.submit(_perceive, frame, now, source).result()

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None
