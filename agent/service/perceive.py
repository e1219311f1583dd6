"""Perception in worker processes, so the body and hand models never hold the server's GIL.

A frame takes ~70-200 ms of MediaPipe and numpy; in the server's own process that time is
contended by the event loop and the agent's thread, and every text turn waits behind it. Each
worker process owns its perceivers (``spawn``ed: the models are never forked from a threaded
server) and runs at a lower CPU priority (:data:`PERCEIVER_NICE`): when the cores are short,
answers and turns go first and a frame takes longer (measured in docs/embedding.md).

A worker has one perceiver for still frames (each detected afresh) and one per named camera
stream (``POST /frames?stream=NAME``): the models' tracking mode and the interaction
smoothing, as ``teachbot live`` and ``teachbot perceive VIDEO`` use them. A stream's frames
must reach the same worker in order, so each worker is its own one-process pool and the
caller says which one (:meth:`PerceiverPool.perceive`).
"""

from __future__ import annotations

import multiprocessing
import os
import threading
import time
from collections import OrderedDict
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np

from teachbot.agent.config import PerceptionConfig

__all__ = ["MAX_STREAMS", "PERCEIVER_NICE", "FrameGate", "PerceiverPool"]

#: Added to a perception worker's niceness (``os.nice``) when it starts.
PERCEIVER_NICE = 10
#: Camera streams one worker keeps tracking; the least recently seen beyond this starts afresh.
MAX_STREAMS = 2

_config: PerceptionConfig | None = None
_perceiver: Any = None  # still frames
_streams: OrderedDict[str, Any] = OrderedDict()  # stream name -> its tracking Perceiver


def _make(video: bool) -> Any:
    from teachbot.perception.vision.perceiver import Perceiver

    if _config is None:
        raise RuntimeError("the perception worker has not started")
    return Perceiver(video=video, **_config.perceiver_options()).setup()


def _start(config: PerceptionConfig, parent: int, nice: int) -> None:
    global _config, _perceiver
    threading.Thread(target=_orphan_watch, args=(parent,), daemon=True).start()
    if nice:
        os.nice(nice)
    _config = config
    _perceiver = _make(video=False)


def _orphan_watch(parent: int) -> None:
    """A server killed with SIGKILL cannot stop its workers: they stop when it is gone."""
    while os.getppid() == parent:
        time.sleep(0.5)
    os._exit(0)


def _started() -> bool:
    return _perceiver is not None


def _warm(frame: np.ndarray | None) -> list[Any]:
    from teachbot.agent.service.warmup import warm_perceiver

    if _perceiver is None:
        raise RuntimeError("the perception worker has not started")
    return warm_perceiver(_perceiver, frame)


def _stream(name: str) -> Any:
    perceiver = _streams.pop(name, None)
    if perceiver is None:
        perceiver = _make(video=True)
        while len(_streams) >= MAX_STREAMS:
            _streams.popitem(last=False)[1].close()
    _streams[name] = perceiver  # the most recently seen last
    return perceiver


def _perceive(
    frame: np.ndarray, now: float, source: str, stream: str | None
) -> tuple[Any, Any, float]:
    t0 = time.perf_counter()
    perceiver = _perceiver if stream is None else _stream(stream)
    perception = perceiver.process(frame, now)
    event = perceiver.interaction_event(perception, frame, source)
    return perception, event, (time.perf_counter() - t0) * 1e3


class PerceiverPool:
    """``workers`` perception processes; :meth:`perceive` blocks until its worker has the frame."""

    def __init__(
        self, config: PerceptionConfig, workers: int = 1, nice: int = PERCEIVER_NICE
    ) -> None:
        self.config = config
        self.workers = workers
        self.nice = nice
        self._pools: list[ProcessPoolExecutor] = []

    def setup(self) -> PerceiverPool:
        """Start the processes and wait until each has loaded the models."""
        context = multiprocessing.get_context("spawn")
        self._pools = [
            ProcessPoolExecutor(
                1,
                mp_context=context,
                initializer=_start,
                initargs=(self.config, os.getpid(), self.nice),
            )
            for _ in range(self.workers)
        ]
        for ready in [pool.submit(_started) for pool in self._pools]:
            ready.result()
        return self

    def warm(self, frame: np.ndarray | None = None) -> None:
        """Run every worker's models on ``frame`` (blank if None) and its decision code on a
        drawn scene (``warmup.warm_perceiver``), all workers at once; their answers are
        unpickled here as a frame's are."""
        if not self._pools:
            raise RuntimeError("PerceiverPool.setup() has not been called")
        for done in [pool.submit(_warm, frame) for pool in self._pools]:
            done.result()

    def perceive(
        self, frame: np.ndarray, now: float, source: str, worker: int = 0, stream: str | None = None
    ) -> tuple[Any, Any, float]:
        """(Perception, the agent's Interaction event, ms of perception) from worker
        ``worker``; ``stream`` names the camera stream the frame is the next frame of."""
        if not self._pools:
            raise RuntimeError("PerceiverPool.setup() has not been called")
        return self._pools[worker].submit(_perceive, frame, now, source, stream).result()

    def alive(self) -> bool:
        """Whether every perception process is running (``GET /ready``)."""
        if not self._pools:
            return False
        for pool in self._pools:
            processes = getattr(pool, "_processes", None) or {}
            if getattr(pool, "_broken", False) or not processes:
                return False
            if not all(p.is_alive() for p in processes.values()):
                return False
        return True

    def close(self) -> None:
        for pool in self._pools:
            pool.shutdown(wait=True, cancel_futures=True)
        self._pools = []


class FrameGate:
    """Which perception worker takes a frame, or none: a frame that finds its worker busy is
    dropped at once, never queued (a camera's frame gate, MediaPipe's live-stream mode), so a
    perceived frame never waits behind another and a stream's frames are perceived in order.

    A still takes any free worker; a camera stream keeps its own (its tracker lives there), the
    least loaded when first seen, and a worker keeps :data:`MAX_STREAMS` streams (the least
    recently seen beyond that starts afresh). The pool starts on first use."""

    def __init__(self, config: PerceptionConfig, perceivers: int = 1, nice: int = PERCEIVER_NICE):
        if perceivers < 1:
            raise ValueError(f"perceivers must be at least 1, got {perceivers}")
        if not 0 <= nice <= 19:
            raise ValueError(f"perceiver_nice must be 0..19, got {nice}")
        self.config = config
        self.perceivers = perceivers
        self.nice = nice
        self.dropped = 0
        self._pool: PerceiverPool | None = None
        self._pool_lock = threading.Lock()
        self._slots = threading.Lock()
        self._busy = [False] * perceivers  # each worker has one frame at a time
        self._stream_workers: OrderedDict[str, int] = OrderedDict()

    def pool(self) -> PerceiverPool:
        """The worker processes (started, with their models, on the first call)."""
        with self._pool_lock:
            if self._pool is None:
                self._pool = PerceiverPool(self.config, self.perceivers, self.nice).setup()
            return self._pool

    @property
    def started(self) -> PerceiverPool | None:
        """The pool if it has started (readiness reads it without starting it)."""
        with self._pool_lock:
            return self._pool

    def claim(self, stream: str | None) -> int | None:
        """A worker for this frame, marked busy, or None (the frame is dropped)."""
        with self._slots:
            worker = self.free_worker(stream)
            if worker is None:
                self.dropped += 1
                return None
            self._busy[worker] = True
            return worker

    def release(self, worker: int) -> None:
        with self._slots:
            self._busy[worker] = False

    def free_worker(self, stream: str | None) -> int | None:
        """A worker free for this frame (any, for a still; the stream's own, for a stream),
        or None; a new stream is given its worker here."""
        if stream is None:
            return next((i for i, busy in enumerate(self._busy) if not busy), None)
        worker = self._stream_workers.get(stream)
        if worker is None:
            load = [0] * self.perceivers
            for assigned in self._stream_workers.values():
                load[assigned] += 1
            worker = load.index(min(load))
            if len(self._stream_workers) >= self.perceivers * MAX_STREAMS:
                self._stream_workers.popitem(last=False)
        self._stream_workers[stream] = worker
        self._stream_workers.move_to_end(stream)
        return None if self._busy[worker] else worker

    def close(self) -> None:
        with self._pool_lock:
            if self._pool is not None:
                self._pool.close()
                self._pool = None
