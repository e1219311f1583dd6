"""The session's input streams: the :class:`TimedSource` protocol and a scripted source.

The live sources are in perception (``teachbot.perception.speech.microphone``,
``teachbot.perception.vision.camera``); they keep this protocol without importing it.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import Generic, Protocol, TypeVar, runtime_checkable

from teachbot.common import TeachbotError

__all__ = ["ScriptedSource", "SessionError", "TimedSource"]

T = TypeVar("T")


class SessionError(TeachbotError, RuntimeError):
    """A session that cannot start: a missing device, a bad recording (the message says what
    to configure)."""


@runtime_checkable
class TimedSource(Protocol[T]):
    """A stream of ``(session time, item)`` in time order that never blocks."""

    def start(self) -> None:
        """Open the device or file."""

    def poll(self) -> list[tuple[float, T]]:
        """What has arrived since the last poll, oldest first (may be empty)."""

    def horizon(self) -> float:
        """No item older than this will arrive any more (``inf`` once finished)."""

    def finished(self) -> bool:
        """True when the stream has ended (a file played out, a device closed)."""

    def close(self) -> None: ...


class ScriptedSource(Generic[T]):
    """Plays a sequence of ``(time, item)``: files being replayed, and test doubles.

    Each poll hands over the next ``batch`` items, so a replay runs as fast as the agent can
    go; times must not decrease (a ValueError says where they do)."""

    def __init__(self, items: Iterable[tuple[float, T]], batch: int = 1, name: str = "") -> None:
        if batch < 1:
            raise ValueError(f"batch must be at least 1, got {batch}")
        self.name = name
        self._items: Iterator[tuple[float, T]] = iter(items)
        self._batch = batch
        self._last = -float("inf")
        self._done = False

    def start(self) -> None:
        return None

    def poll(self) -> list[tuple[float, T]]:
        out: list[tuple[float, T]] = []
        while not self._done and len(out) < self._batch:
            try:
                stamp, item = next(self._items)
            except StopIteration:
                self._done = True
                break
            stamp = float(stamp)
            if stamp < self._last:
                raise ValueError(
                    f"{self.name or 'source'}: time goes back from {self._last:.3f} to {stamp:.3f}"
                )
            self._last = stamp
            out.append((stamp, item))
        return out

    def horizon(self) -> float:
        return float("inf") if self._done else self._last

    def finished(self) -> bool:
        return self._done

    def close(self) -> None:
        close = getattr(self._items, "close", None)
        if close is not None:
            close()
        self._done = True
