"""The one way in: every front end feeds the agent through a :class:`TurnDriver`.

Chat, scenarios, the HTTP service, Wyoming, replayed logs and the live and replayed sessions
all turn what they receive (typed lines, transcripts, WAVs, camera frames, object views, the
passing of time) into the same calls here, on one clock, and get the same
:class:`~teachbot.agent.core.TurnResult` back. Which words claim which gesture is decided once,
by the dialogue's turn-taker (:mod:`teachbot.dialogue.turns`, docs/dialogue.md): no front end
pairs words with gestures, settles a held gesture or estimates when words were said by
itself.

The clock is the session's: a front end with a real person in front of it (a terminal, the
service) uses :func:`wall_clock`; a scripted one (a scenario, a piped chat, a replayed log)
gives each event its time. Either may stamp an event with the time it happened (``at``), as a
robot stamps a camera frame with its capture time.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

from teachbot.common import TeachbotError
from teachbot.perception.events import Interaction, InteractionKind, ObjectView, Utterance

if TYPE_CHECKING:
    import numpy as np

    from teachbot.agent.core import Agent, TurnResult

__all__ = ["SECONDS_PER_WORD", "DriverError", "TurnDriver", "speech_seconds", "wall_clock"]

#: How long a typed or transcribed line takes to say when its words carry no times.
SECONDS_PER_WORD = 0.3


class DriverError(TeachbotError, ValueError):
    """An event time that cannot be used (not a finite number of session seconds)."""


def event_time(at: Any) -> float:
    """``at`` as session seconds; a DriverError when it is no finite, non-negative number."""
    try:
        value = float(at)
    except (TypeError, ValueError):
        raise DriverError(f"an event time must be a number of seconds, got {at!r}") from None
    if not math.isfinite(value) or value < 0:
        raise DriverError(f"an event time must be finite and not negative, got {at!r}")
    return value


def speech_seconds(text: str) -> float:
    """How long ``text`` took to say, when nothing measured it (the one estimate)."""
    return SECONDS_PER_WORD * max(1, len(text.split()))


def wall_clock() -> Callable[[], float]:
    """Session seconds since now, on the monotonic clock."""
    origin = time.monotonic()
    return lambda: time.monotonic() - origin


class TurnDriver:
    """Feeds one set-up agent: text, utterances, views, frames and time, on one clock.

    ``clock`` gives the session time of an event that carries none; without it the time is
    the script's: the latest time an event was given (``at``), or :meth:`advance`.
    ``listeners`` get every result (a service publishes them, a terminal prints them)."""

    def __init__(self, agent: Agent, clock: Callable[[], float] | None = None) -> None:
        self.agent = agent
        self._clock = clock
        self._script = 0.0
        self.listeners: list[Callable[[TurnResult], None]] = []

    def now(self) -> float:
        """The session time now."""
        return self._clock() if self._clock is not None else self._script

    def advance(self, seconds: float) -> float:
        """A scripted clock moves on by ``seconds`` (nothing is fired: see :meth:`tick`)."""
        self._script = self._time(self._script + seconds)
        return self._script

    def _time(self, at: float | None) -> float:
        if at is None:
            return self.now()
        value = event_time(at)
        self._seen(value)
        return value

    def _seen(self, t: float) -> None:
        """An event's own time (a recogniser's, a detector's): a scripted clock moves to it.
        Not checked: audio that began before the session's clock started has a time below 0."""
        if self._clock is None:
            self._script = max(self._script, t)

    # -- events ---------------------------------------------------------------------------

    def utterance(
        self, text: str, *, start: float | None = None, end: float | None = None
    ) -> Utterance:
        """Words with no times of their own, said from ``start`` or until ``end`` (default:
        until now), over :func:`speech_seconds`."""
        seconds = speech_seconds(text)
        if start is not None:
            first = self._time(start)
            return Utterance(text, first, self._time(first + seconds))
        last = self._time(end)
        return Utterance(text, max(0.0, last - seconds), last)

    def say(self, text: str, at: float | None = None) -> TurnResult:
        """A typed line or an outside recogniser's transcript that has just been said (it
        ended at ``at``, default now)."""
        return self.hear(self.utterance(text, end=at))

    def hear(self, utterance: Utterance) -> TurnResult:
        """An utterance with its own times (a recogniser's, a log's)."""
        self._seen(max(utterance.start, utterance.end))
        return self._emit(self.agent.hear(utterance))

    def show(
        self,
        kind: InteractionKind,
        views: Sequence[ObjectView],
        at: float | None = None,
        speaking: bool = False,
    ) -> TurnResult:
        """An object view a gesture selects (``/show PATH``, ``POST /views``)."""
        return self.see(Interaction(kind, self._time(at), tuple(views)), speaking=speaking)

    def see(
        self, interaction: Interaction, describe: bool = True, speaking: bool = False
    ) -> TurnResult:
        """A detector's report with its own time. ``speaking``: the person is talking (a
        voice-activity detector says so), so the words that follow claim it first."""
        self._seen(interaction.time)
        return self._emit(self.agent.see(interaction, describe=describe, speaking=speaking))

    def frame(
        self,
        image: np.ndarray,
        at: float | None = None,
        source: str = "frame",
        speaking: bool = False,
        stream: str | None = None,
    ) -> TurnResult:
        """A whole camera frame through perception: a still, or the next frame of the camera
        ``stream`` (tracked, with the gesture's persistence: ``Agent.see_frame``)."""
        stamp = self._time(at)
        result = self.agent.see_frame(image, stamp, source, speaking=speaking, stream=stream)
        return self._emit(result)

    def tick(self, at: float | None = None) -> TurnResult | None:
        """Time passes: the timeouts that are due fire and gestures no words can claim any
        more are settled (the robot's loop calls this a few times a second)."""
        result = self.agent.tick(self._time(at))
        return self._emit(result) if result is not None else None

    def pause(self) -> TurnResult | None:
        """The person says nothing for a while (a scripted silent turn, an empty line): a
        scripted clock moves on until no words can claim the gestures waiting for them."""
        turns = self.agent.turns
        if turns.holding and self._clock is None:
            self._script = max(self._script, turns.quiet_at())
        return self.tick()

    def _emit(self, result: TurnResult) -> TurnResult:
        for listener in list(self.listeners):
            listener(result)
        return result
