"""One shared agent for every client of a service, on its own thread.

A robot has one camera, one microphone and one person in front of it: a frame posted by the
camera process and an utterance posted by the speech process must meet in the same gesture
window, so every client talks to the same :class:`~teachbot.agent.core.Agent` (the interfaces' API
has no
session id). The agent, its dialogue state and its SQLite memory live on one worker thread (a
serial executor: the lock, and SQLite's thread affinity kept); perception (MediaPipe, ~100 ms a
frame, in worker processes) and speech recognition run beforehand, so a text turn never waits
behind a frame's body tracking, only behind other agent turns (milliseconds). Whatever need not
be serial stays off that thread: reads (the memory listing, the dialogue state, the live view's
status) come from snapshots it refreshes, gallery thumbnails are encoded and written on a
thread of their own, and the overlay is drawn on the caller's thread. On a fleet memory the
agent's thread also follows the other robots every 0.1 s (``PostgresMemory.follow``: a socket
poll unless something changed), so the listing, the status and ``/events`` show their changes.
"""

from __future__ import annotations

import contextlib
import logging
import math
import re
import threading
import time
from collections import OrderedDict
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path
from typing import Any, TypeVar, cast

import numpy as np

from teachbot.agent.config import TeachbotConfig
from teachbot.agent.core import Agent, TurnResult
from teachbot.agent.service.inputs import (
    MAX_AUDIO_SECONDS,
    BadRequest,
    NotFound,
    ServiceError,
    Timing,
)
from teachbot.agent.service.perceive import PERCEIVER_NICE, FrameGate
from teachbot.agent.service.status import History, readiness
from teachbot.agent.service.thumbnails import Gallery
from teachbot.agent.session.driver import TurnDriver
from teachbot.memory.base import ObjectMemory
from teachbot.perception.events import Interaction, InteractionKind, ObjectView, Utterance

__all__ = ["SharedAgent"]

log = logging.getLogger(__name__)

T = TypeVar("T")

#: Patches kept so that a later teach can show what it learned (a gallery thumbnail).
_RECENT_PATCHES = 256
#: The memory's op names as the service's memory events say them.
_OPS = {"learn": "learn", "forget": "forget", "relabel": "rename", "rollback": "rollback"}
#: A camera stream's name (``POST /frames?stream=NAME``).
_STREAM_NAME = re.compile(r"[A-Za-z0-9_.:-]{1,64}")


class SharedAgent:
    """The service's agent: ``setup()`` opens it on its thread, every call is one turn.

    ``listeners`` get every turn result and perception report as a JSON-ready dict (called on
    the worker thread: they must only hand it over, e.g. ``loop.call_soon_threadsafe``)."""

    def __init__(
        self,
        config: TeachbotConfig | None = None,
        memory_path: str | Path | None = None,
        *,
        perceivers: int = 1,
        perceiver_nice: int = PERCEIVER_NICE,
        tick_interval: float = 0.25,
        follow_interval: float = 0.1,
    ) -> None:
        self.config = config or TeachbotConfig()
        self.memory_path = memory_path
        self.tick_interval = tick_interval
        self.listeners: list[Callable[[dict[str, Any]], None]] = []
        self._agent: Agent | None = None
        self._driver: TurnDriver | None = None  # the one way in, on the agent's thread
        self._worker = ThreadPoolExecutor(1, thread_name_prefix="teachbot-agent")
        # the ThumbnailStore lives on this thread (its SQLite connection, the JPEG encoding)
        self._gallery = Gallery()
        self._asr = ThreadPoolExecutor(1, thread_name_prefix="teachbot-asr")
        # which perception worker takes a frame (started on the first frame)
        self.gate = FrameGate(self.config.perception, perceivers, perceiver_nice)
        self._transcriber: Any = None
        self._asr_fed = 0.0  # seconds of audio the transcriber has had (its clock)
        self._origin = time.monotonic()
        self._count = 0
        self._count_lock = threading.Lock()
        self._patches: OrderedDict[str, np.ndarray] = OrderedDict()
        self._state = "idle"  # the dialogue state after the latest agent call (a snapshot)
        self._latest: tuple[int, np.ndarray, Any] | None = None
        self._latest_view: tuple[int, np.ndarray] | None = None  # from POST /views
        self._report: dict[str, Any] | None = None
        self._listing: list[dict[str, Any]] = []  # GET /objects, refreshed on every change
        self._listing_lock = threading.Lock()
        self._overlay: tuple[int, bytes] | None = None
        self._overlay_lock = threading.Lock()
        self._stop = threading.Event()
        self._ticker: threading.Thread | None = None
        self.follow_interval = follow_interval
        self._following = False  # a fleet memory: other robots' changes are followed
        self._follower: threading.Thread | None = None
        self._history = History(self.now)

    # -- life cycle -----------------------------------------------------------------------

    def setup(self) -> SharedAgent:
        """Open the agent and the memory on the worker thread; start the timeout ticker.
        A second call does nothing (the CLI sets up first, so a bad memory is exit 2)."""
        if self._ticker is not None:
            return self
        self._call(self._setup)
        self._ticker = threading.Thread(target=self._tick_loop, name="teachbot-tick", daemon=True)
        self._ticker.start()
        if self._following:
            self._follower = threading.Thread(
                target=self._follow_loop, name="teachbot-follow", daemon=True
            )
            self._follower.start()
        return self

    def _setup(self) -> None:
        agent = Agent(self.config, memory_path=self.memory_path).setup()
        self._agent = agent
        self._driver = TurnDriver(agent, self.now)
        self._state = agent.state
        listing = self._objects()
        self._following = callable(getattr(agent.memory, "follow", None))
        if agent.memory_path is not None:
            labels = [o["label"] for o in listing]
            memory = agent.memory
            self._gallery.open(
                agent.memory_path, labels, lambda: bool(getattr(memory, "online", True))
            )

    def preload(self, frame: np.ndarray | None = None) -> None:
        """Load the perception models and the recogniser now and run everything a first
        request would run for the first time (``warmup``: the models on ``frame``, a camera
        frame, else a blank one; the target and held-object code on a drawn scene; the body
        decoders; the parser), so the first frame and the first WAV cost about what the
        tenth does (``serve`` does this before it prints that it is ready)."""
        from teachbot.agent.service.warmup import warm_decoders

        pool = self.gate.pool()
        warming = self._asr.submit(self._warm_asr) if self.offers_asr else None
        pool.warm(frame)
        warm_decoders()
        self._call(self._warm_parser)
        if warming is not None:
            warming.result()

    def _warm_parser(self) -> None:
        # the grammar's first match and the repair of a correction build their tables
        for text in ("this is a red cup", "no, it's a stapler", "what is this?"):
            self._require().parser.parse(text)

    def _warm_asr(self) -> None:
        # a second of noise straight through the recogniser (the VAD would keep it from it)
        if self._transcriber is None:
            self._transcriber = self.agent.make_transcriber()
        recognizer = self._transcriber.recognizer
        recognizer.start()
        recognizer.accept(np.random.default_rng(0).normal(0, 300, 16000).astype(np.int16))
        recognizer.finish()

    def close(self) -> None:
        """Stop the ticker, close the agent (its memory is already on disk) and the engines."""
        self._stop.set()
        if self._ticker is not None:
            self._ticker.join(2.0)
            self._ticker = None
        if self._follower is not None:
            self._follower.join(2.0)
            self._follower = None
        with contextlib.suppress(RuntimeError):
            self._call(self._close)
        self._worker.shutdown(wait=True)
        self._gallery.close()  # after the agent's last thumbnail writes
        with contextlib.suppress(RuntimeError):
            self._asr.submit(self._close_asr).result()
        self._asr.shutdown(wait=True)
        self.gate.close()

    def _close(self) -> None:
        if self._agent is not None:
            if self._driver is not None and self._agent.turns.holding:
                # the session ends as chat's does: the gestures held for words are settled
                self._driver.tick(self._agent.turns.quiet_at())
            self._agent.close()
            self._agent = None
            self._driver = None

    def _close_asr(self) -> None:
        if self._transcriber is not None:
            self._transcriber.close()
            self._transcriber = None

    def __enter__(self) -> SharedAgent:
        return self.setup()

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- plumbing -------------------------------------------------------------------------

    def now(self) -> float:
        """Session time: seconds since the service started."""
        return time.monotonic() - self._origin

    def submit(self, fn: Callable[..., T], *args: Any, timing: Timing | None = None) -> Future[T]:
        """Run ``fn`` on the agent's thread (every agent and memory access goes through here);
        ``timing`` gets its wait and its run time added."""
        queued = time.perf_counter()

        def job() -> T:
            start = time.perf_counter()
            try:
                return fn(*args)
            finally:
                if self._agent is not None:
                    self._state = self._agent.state
                if timing is not None:
                    timing.wait_ms += (start - queued) * 1e3
                    timing.run_ms += (time.perf_counter() - start) * 1e3

        return self._worker.submit(job)

    def _call(self, fn: Callable[..., T], *args: Any) -> T:
        return self.submit(fn, *args).result()

    @property
    def agent(self) -> Agent:
        return self._require()

    def _require(self) -> Agent:
        if self._agent is None:
            raise ServiceError("the service's agent is not set up (or is closed)")
        return self._agent

    def _next(self, kind: str) -> str:
        with self._count_lock:
            self._count += 1
            return f"{kind}-{self._count}"

    def _publish(self, message: dict[str, Any]) -> None:
        self._history.keep(message)
        for listener in list(self.listeners):
            try:
                listener(message)
            except Exception:  # a listener's bug must not lose the turn
                log.exception("event listener failed")

    def _finish(self, result: TurnResult, heard: str | None = None) -> dict[str, Any]:
        """On the agent's thread: thumbnails for what was learned, then publish."""
        self._record_changes(result)
        out = {**result.to_dict(self.agent.state), "heard": heard}
        gesture = result.interaction in (InteractionKind.POINT, InteractionKind.SHOW)
        if result.decisions or result.event == "utterance" or gesture:
            self._publish({"type": "turn", **out})
        return out

    def _tick_loop(self) -> None:
        while not self._stop.wait(self.tick_interval):
            try:
                self._call(self._tick)
            except RuntimeError:  # the worker is shutting down
                return

    def _follow_loop(self) -> None:
        while not self._stop.wait(self.follow_interval):
            try:
                self._call(self._follow)
            except RuntimeError:  # the worker is shutting down
                return
            except Exception:  # a bug here must not stop following
                log.exception("following the fleet memory failed")

    def _follow(self) -> None:
        """On the agent's thread: take in what other robots changed in the fleet memory (a
        socket poll when nothing did), then refresh the listing and tell ``/events``."""
        if self._agent is None:
            return
        followed = self._agent.memory.follow()  # type: ignore[attr-defined]
        if not followed:
            return
        self._agent.conversation.drop_last_change()
        listing = self._objects()
        for event in followed:
            old = event.detail.get("old") if event.op == "relabel" else None
            self._publish(
                {
                    "type": "memory",
                    "op": _OPS.get(event.op, event.op),
                    "label": event.label,
                    "old_label": old,
                    "origin": "fleet",
                    "via": "fleet",
                    "seq": event.seq,
                    "objects": listing,
                }
            )

    def _tick(self) -> None:
        if self._driver is None:
            return
        result = self._driver.tick()
        if result is not None:
            self._finish(result)

    # -- turns ----------------------------------------------------------------------------

    def say(self, text: str, at: float | None = None) -> dict[str, Any]:
        """A typed (or externally recognised) utterance that ended at ``at`` (session
        seconds, :meth:`now`'s clock; default: now)."""
        return self.submit_say(text, at=at).result()

    def submit_say(
        self, text: str, timing: Timing | None = None, at: float | None = None
    ) -> Future[dict[str, Any]]:
        """:meth:`say`, answered by a future (an event loop awaits it without a thread)."""
        if not isinstance(text, str) or not text.strip():
            raise BadRequest('"text" must be a non-empty string')
        if len(text) > 2000:
            raise BadRequest(f'"text" is {len(text)} characters; at most 2000')
        at = _event_time(at)
        return self.submit(self._say, text, at, timing=timing)

    def _say(self, text: str, at: float | None) -> dict[str, Any]:
        return self._finish(self._drive().say(text, at), text)

    def _drive(self) -> TurnDriver:
        self._require()
        if self._driver is None:  # pragma: no cover - set with the agent
            raise ServiceError("the service's agent is not set up (or is closed)")
        return self._driver

    def transcribe(self, samples: np.ndarray) -> list[Utterance]:
        """16 kHz mono audio of one utterance -> the utterances the configured ASR heard in it
        (utterance times count from the start of ``samples``)."""
        if samples.size / 16000 > MAX_AUDIO_SECONDS:
            raise BadRequest(f"more than {MAX_AUDIO_SECONDS:.0f} s of audio in one utterance")
        return self._asr.submit(self._transcribe, samples).result()

    @property
    def offers_asr(self) -> bool:
        return self.config.speech.asr != "text"

    def _transcribe(self, samples: np.ndarray) -> list[Utterance]:
        if not self.offers_asr:
            raise BadRequest("speech.asr is 'text': this service takes text, not audio")
        if self._transcriber is None:
            self._transcriber = self.agent.make_transcriber()
        transcriber = self._transcriber
        tail = np.zeros(int(16000 * (transcriber.trailing_silence + 0.1)), np.int16)
        stream = np.concatenate([np.asarray(samples, np.int16), tail])
        step = 1600
        events = [
            e for i in range(0, stream.size, step) for e in transcriber.feed(stream[i : i + step])
        ]
        events += list(transcriber.flush())
        # the transcriber's clock runs on across calls: each call's times start at 0
        offset = self._asr_fed
        self._asr_fed += stream.size / 16000
        return [e.utterance.shifted(-offset) for e in events if e.final]

    def hear_audio(self, samples: np.ndarray, received: float | None = None) -> dict[str, Any]:
        """A WAV utterance through the configured ASR, then as :meth:`say` (each utterance
        the ASR found is one turn; the answer is the last turn with every reply). ``received``:
        the session time its request came in (the audio ended then, not after decoding)."""
        end = self.now() if received is None else received
        start = end - samples.size / 16000
        utterances = [u.shifted(start) for u in self.transcribe(samples)]
        return self._call(self._hear_all, utterances, end)

    def _hear_all(self, utterances: list[Utterance], end: float) -> dict[str, Any]:
        if not utterances:
            result = TurnResult("utterance", end, errors=("no speech heard",))
            return self._finish(result, "")
        outs = [self._finish(self._drive().hear(u), u.text) for u in utterances]
        last = dict(outs[-1])
        last["heard"] = " ".join(o["heard"] for o in outs if o["heard"])
        last["reply"] = " ".join(o["reply"] for o in outs if o["reply"])
        last["changes"] = [c for o in outs for c in o["changes"]]
        return last

    def see_frame(
        self,
        frame: np.ndarray,
        stream: str | None = None,
        timing: Timing | None = None,
        at: float | None = None,
    ) -> dict[str, Any]:
        """A camera frame: perception in a worker process, then the agent's turn.

        Without ``stream`` the frame is a still, detected afresh. With it, the frame is the next
        frame of that camera stream: perceived by the stream's own perceiver in the models'
        tracking mode, with the interaction smoothed over its recent frames (as ``teachbot
        live`` does), so it costs less and one odd frame does not decide the gesture.

        A frame that finds its perceiver busy (any worker, for a still; the stream's own, for a
        stream) is dropped at once, never queued, and answered ``{"dropped": true, ...}``: as
        a camera's frame gate does (MediaPipe's live-stream mode, a robot's camera loop), so a
        perceived frame never waits behind another one, a camera posting faster than perception
        runs has its next frame seen as soon as the perceiver is free, and a stream's frames
        are perceived in order."""
        if stream is not None and not _STREAM_NAME.fullmatch(stream):
            raise BadRequest(
                "stream: 1-64 letters, digits, '.', '_', ':' or '-' (a camera's name), "
                f"not {stream[:80]!r}"
            )
        at = _event_time(at)
        self.gate.pool()  # the first frame waits for the models, and is stamped after them
        # the frame's time: its capture time when the camera gives one, else when it arrived
        # (not when perception got to it)
        now = self.now() if at is None else at
        source = self._next("frame")
        worker = self.gate.claim(stream)
        if worker is None:
            return self._dropped(source)
        try:
            return self._perceive(frame, source, now, worker, stream, timing)
        finally:
            self.gate.release(worker)

    def _dropped(self, source: str) -> dict[str, Any]:
        out = TurnResult("interaction", self.now()).to_dict(self._state)
        out.update(
            dropped=True,
            errors=[f"{source} dropped: perception was busy with an earlier frame"],
        )
        return out

    def _perceive(
        self,
        frame: np.ndarray,
        source: str,
        now: float,
        worker: int,
        stream: str | None,
        timing: Timing | None,
    ) -> dict[str, Any]:
        t0 = time.perf_counter()
        perception, event, ms = self.gate.pool().perceive(frame, now, source, worker, stream)
        if timing is not None:
            timing.perceive_ms += (time.perf_counter() - t0) * 1e3
        args = (frame, perception, event, ms, source, stream)
        return self.submit(self._see_frame, *args, timing=timing).result()

    def _see_frame(
        self,
        frame: np.ndarray,
        perception: Any,
        event: Interaction,
        ms: float,
        source: str,
        stream: str | None,
    ) -> dict[str, Any]:
        self._latest = (int(source.split("-")[1]), frame, perception)
        report: dict[str, Any] = {"type": "perception", "source": source, "stream": stream}
        report.update(perception.as_dict())
        report["ms"] = round(ms, 1)
        report["size"] = [int(frame.shape[1]), int(frame.shape[0])]
        self._report = report
        self._publish(report)
        self._remember(event.views)
        result = self._drive().see(event, describe=event.kind is not InteractionKind.SPEAK)
        out = self._finish(result)
        out["perception"] = {k: v for k, v in report.items() if k != "type"}
        return out

    def see_view(
        self, image: np.ndarray, kind: InteractionKind, at: float | None = None
    ) -> dict[str, Any]:
        """An object view the gesture ``kind`` (show or point) selects, seen at ``at``
        (session seconds; default: now)."""
        return self.submit_view(image, kind, at=at).result()

    def submit_view(
        self,
        image: np.ndarray,
        kind: InteractionKind,
        timing: Timing | None = None,
        at: float | None = None,
    ) -> Future[dict[str, Any]]:
        """:meth:`see_view`, answered by a future."""
        if kind not in (InteractionKind.SHOW, InteractionKind.POINT):
            raise BadRequest(f"interaction must be show or point, got {kind}")
        at = _event_time(at)
        view = ObjectView(self._next("view"), image=image)
        return self.submit(self._see_view, view, kind, at, timing=timing)

    def _see_view(
        self, view: ObjectView, kind: InteractionKind, at: float | None
    ) -> dict[str, Any]:
        self._remember((view,))
        return self._finish(self._drive().show(kind, (view,), at))

    # -- the memory -----------------------------------------------------------------------

    def objects(self) -> list[dict[str, Any]]:
        """``[{"label", "views"}]``: every known object, with the views the memory keeps.

        Answered from the listing the agent's thread refreshes after every change (before that
        change's answer goes out), so a read never queues behind turns and never misses a
        change its client was told about."""
        with self._listing_lock:
            return [dict(o) for o in self._listing]

    def _objects(self) -> list[dict[str, Any]]:
        memory = cast(ObjectMemory, self.agent.memory)  # the store: it has stats()
        per_label = memory.stats().per_label
        listing = [{"label": label, "views": int(n)} for label, n in per_label.items()]
        with self._listing_lock:
            self._listing = listing
        return [dict(o) for o in listing]

    def thumbnail(self, label: str) -> bytes:
        """The object's gallery JPEG: its name checked against the listing, the picture read on
        the thumbnailer's thread (after every write a turn already answered for)."""
        label = _checked(label)
        if label not in {o["label"] for o in self.objects()}:
            raise NotFound(f"unknown object {label!r}")
        jpeg = self._gallery.get(label)
        if jpeg is None:
            raise NotFound(f"no thumbnail for {label!r} (learned before the service kept them)")
        return jpeg

    def forget(self, label: str) -> dict[str, Any]:
        return self.submit_forget(label).result()

    def submit_forget(self, label: str, timing: Timing | None = None) -> Future[dict[str, Any]]:
        """:meth:`forget`, answered by a future."""
        return self.submit(self._forget, label, timing=timing)

    def _forget(self, label: str) -> dict[str, Any]:
        label = self._known(label)
        self.agent.memory.forget(label)
        self.agent.conversation.drop_last_change()
        self._gallery.op("delete", label)
        out = {"forgot": label, "objects": self._objects()}
        self._publish({"type": "memory", "op": "forget", "label": label, "via": "api", **out})
        return out

    def rename(self, old: str, new: str) -> dict[str, Any]:
        return self.submit_rename(old, new).result()

    def submit_rename(
        self, old: str, new: str, timing: Timing | None = None
    ) -> Future[dict[str, Any]]:
        """:meth:`rename`, answered by a future."""
        return self.submit(self._rename, old, new, timing=timing)

    def _rename(self, old: str, new: str) -> dict[str, Any]:
        old = self._known(old)
        # the name as the dialogue takes it from speech ("the red cube" -> "red cube")
        cleaned = self.agent.parser.clean_name(_checked(new))
        if cleaned is None:  # "the", "it", "um": what a person could never call it back by
            raise BadRequest(f"{new!r} is not a name an object can be called")
        new = _checked(cleaned)
        if new == old:
            raise BadRequest(f"{old!r} is already called that")
        self.agent.memory.relabel(old, new)
        self.agent.conversation.drop_last_change()
        self._gallery.op("rename", old, new)
        out = {"renamed": old, "as": new, "objects": self._objects()}
        event = {"type": "memory", "op": "rename", "label": new, "old_label": old, "via": "api"}
        self._publish({**event, **out})
        return out

    def _known(self, label: str) -> str:
        label = _checked(label)
        if label not in self.agent.memory.labels():
            self._objects()  # another robot may have just forgotten it: the listing says so
            raise NotFound(f"unknown object {label!r}")
        return label

    def _remember(self, views: tuple[ObjectView, ...]) -> None:
        for view in views:
            if view.image is not None and view.source.startswith("view-"):
                self._latest_view = (int(view.source.split("-")[1]), view.image)  # live view
            if view.image is not None:
                self._patches[view.source] = view.image
                self._patches.move_to_end(view.source)
        while len(self._patches) > _RECENT_PATCHES:
            self._patches.popitem(last=False)

    def _record_changes(self, result: TurnResult) -> None:
        if not result.changes:
            return
        for change in result.changes:
            if change.op == "learn":
                patch = next(
                    (self._patches[s] for s in reversed(change.views) if s in self._patches), None
                )
                if patch is not None:
                    self._gallery.put(change.label, patch)
            elif change.op == "relabel" and change.old_label is not None:
                self._gallery.op("rename", change.old_label, change.label)
        listing = self._objects()
        self._gallery.op("keep_only", [o["label"] for o in listing])
        for change in result.changes:
            self._publish(
                {
                    "type": "memory",
                    "op": _OPS.get(change.op, change.op),
                    "label": change.label,
                    "old_label": change.old_label,
                    "origin": "here",
                    "via": "turn",
                    "objects": listing,
                }
            )

    def history(self) -> list[dict[str, Any]]:
        """The recent turns and memory changes, oldest first (``GET /history``)."""
        return self._history.entries()

    def ready(self) -> tuple[bool, dict[str, Any]]:
        """Readiness (``GET /ready``), from what is already known (never queued)."""
        agent = self._require()
        pool = self.gate.started
        asr = None if not self.offers_asr else self._transcriber is not None
        return readiness(agent.memory, agent.memory_path, pool, asr, self.config.speech.asr)

    # -- the live view --------------------------------------------------------------------

    def status(self) -> dict[str, Any]:
        """The live view's status, from the snapshots (it never queues behind turns)."""
        self._require()
        latest = self._latest
        return {
            "state": self._state,
            "frame": None if latest is None else f"frame-{latest[0]}",
            "perception": self._report,
            "objects": self.objects(),
            "asr": self.config.speech.asr,
            "now": round(self.now(), 3),  # the session clock event times are given on
        }

    def overlay(self) -> bytes:
        """The latest frame with skeleton, hands, ray and target drawn, as JPEG (drawn on the
        caller's thread: the frame and its perception are never changed once posted)."""
        import cv2

        from teachbot.perception.vision.perceiver import draw_overlay

        latest, view = self._latest, self._latest_view
        if latest is None and view is None:
            raise NotFound("no frame or view has been posted yet")
        if view is not None and (latest is None or view[0] > latest[0]):
            latest = (view[0], view[1], None)  # a view posted to /views: shown as it came
        number, frame, perception = cast(tuple[int, np.ndarray, Any], latest)
        with self._overlay_lock:
            if self._overlay is None or self._overlay[0] != number:
                drawn = frame if perception is None else draw_overlay(frame, perception)
                ok, jpeg = cv2.imencode(".jpg", cv2.cvtColor(drawn, cv2.COLOR_RGB2BGR))
                if not ok:  # pragma: no cover
                    raise RuntimeError("cannot encode the overlay")
                self._overlay = (number, jpeg.tobytes())
            return self._overlay[1]


def _checked(label: str) -> str:
    """The memory's own label check, as a 400."""
    from teachbot.memory.base import MemoryInputError, check_label

    try:
        return check_label(label)
    except MemoryInputError as exc:
        raise BadRequest(str(exc)) from None


def _event_time(at: Any) -> float | None:
    """A request's event time (session seconds) checked, or None; a bad one is a 400."""
    if at is None:
        return None
    if isinstance(at, bool) or not isinstance(at, (int, float)):
        raise BadRequest(f'"time" must be a number of session seconds, got {at!r}')
    value = float(at)
    if not math.isfinite(value) or not 0 <= value <= 1e9:
        raise BadRequest(f'"time" must be finite session seconds (GET /state: now), got {at!r}')
    return value
