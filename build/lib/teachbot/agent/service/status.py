"""What the service says about itself: readiness (``GET /ready``) and the recent conversation
(``GET /history``), kept apart from the agent's turns so neither ever queues behind one."""

from __future__ import annotations

import threading
from collections import deque
from collections.abc import Callable
from typing import Any

__all__ = ["History", "readiness"]

#: Turns and memory changes kept for ``GET /history`` (the live view after a reload).
HISTORY = 200


class History:
    """The recent turns and memory changes as the live view shows them, oldest first."""

    def __init__(self, now: Callable[[], float], size: int = HISTORY) -> None:
        self._now = now
        self._entries: deque[dict[str, Any]] = deque(maxlen=size)
        self._lock = threading.Lock()

    def keep(self, message: dict[str, Any]) -> None:
        """Keep a published turn or memory change (perception reports are not conversation)."""
        kind = message.get("type")
        if kind == "turn":
            keys: tuple[str, ...] = ("time", "event", "heard", "reply", "intent", "label", "answer")
            keys += ("state", "interaction")
            entry = {k: message.get(k) for k in keys}
            entry["changes"] = message.get("changes", [])
        elif kind == "memory":
            entry = {k: message.get(k) for k in ("op", "label", "old_label", "origin", "via")}
            entry["time"] = round(self._now(), 3)
        else:
            return
        entry["type"] = kind
        with self._lock:
            self._entries.append(entry)

    def entries(self) -> list[dict[str, Any]]:
        with self._lock:
            return [dict(e) for e in self._entries]


def readiness(
    memory: Any, where: object, pool: Any, asr_loaded: bool | None, asr: str
) -> tuple[bool, dict[str, Any]]:
    """``(ready, checks)``: the memory writable (a fleet memory: its server answered last
    time it was asked, which the follower does every 0.1 s), the perception processes alive,
    the recogniser loaded (``asr_loaded`` None: the service takes text only)."""
    online = bool(getattr(memory, "online", True))
    read_only = bool(getattr(memory, "read_only", False))
    if read_only:
        memory_reason: str | None = "opened read-only"
    elif not online:
        memory_reason = (
            "the shared memory's server is out of reach: learning is refused (503), "
            "recognition goes on from this robot's replica"
        )
    else:
        memory_reason = None
    alive = pool is not None and pool.alive()
    perception_reason = (
        None
        if alive
        else "the perception models are not loaded (serve --preload loads them at start)"
        if pool is None
        else "a perception process has died"
    )
    speech_reason = (
        "the recogniser is not loaded (serve --preload loads it at start)"
        if asr_loaded is False
        else None
    )
    checks: dict[str, dict[str, Any]] = {
        "memory": {
            "ok": memory_reason is None,
            "where": str(getattr(memory, "location", where)),
            "reason": memory_reason,
        },
        "perception": {"ok": alive, "reason": perception_reason},
        "speech": {"ok": speech_reason is None, "asr": asr, "reason": speech_reason},
    }
    return all(c["ok"] for c in checks.values()), checks
