"""Multimodal fusion: what the words mean together with what the person did.

A pure function, so the rules can be tested one by one: the intent of the utterance, the
interactions the detectors reported and their timing decide whether this turn teaches,
queries, verifies or has to ask for the object first.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from enum import StrEnum

from teachbot.dialogue.understanding import Intent
from teachbot.perception.events import Interaction, InteractionKind, ObjectView

__all__ = ["Fusion", "GestureWindow", "Mode", "fuse", "gestures_in_window"]


class Mode(StrEnum):
    """What the turn does with the object memory."""

    TEACH = "teach"
    QUERY = "query"
    VERIFY = "verify"
    CLARIFY = "clarify"
    """The intent needs an object but none (or more than one, unselected) is in play."""
    DIALOGUE = "dialogue"
    """The intent needs no object (confirm, deny, forget, list, other)."""


@dataclass(frozen=True)
class GestureWindow:
    """Gestures count for an utterance if they fall in [start - before, end + after]."""

    before: float = 3.0
    """Seconds before the first word."""
    after: float = 2.0
    """Seconds after the last word."""

    def __post_init__(self) -> None:
        if self.before < 0 or self.after < 0:
            raise ValueError(f"gesture window must not be negative, got {self}")

    def contains(self, t: float, start: float, end: float) -> bool:
        return start - self.before <= t <= end + self.after


@dataclass(frozen=True)
class Fusion:
    """The decision for one utterance."""

    mode: Mode
    """teach | query | verify | clarify | dialogue."""
    views: tuple[ObjectView, ...] = ()
    """The object views the turn acts on (all of them teach; a query uses the last)."""
    interaction: InteractionKind = InteractionKind.NONE
    """Which interaction supplied the views."""
    reason: str = ""
    """Why: ``gesture``, ``single candidate``, ``no object``, ``several candidates``, ..."""
    side_of: str | None = None
    """The object just taught that these views may be another side of: the turn-taker could
    not tell whether they are that or the object the words name (the robot asks)."""


_OBJECT_MODES = {
    Intent.TEACH: Mode.TEACH,
    Intent.CORRECT: Mode.TEACH,
    Intent.QUERY: Mode.QUERY,
    Intent.VERIFY: Mode.VERIFY,
}


def gestures_in_window(
    interactions: Sequence[Interaction], start: float, end: float, window: GestureWindow
) -> list[Interaction]:
    """The reports inside the window, in time order."""
    inside = [i for i in interactions if window.contains(i.time, start, end)]
    return sorted(inside, key=lambda i: i.time)


def fuse(
    intent: Intent,
    interactions: Sequence[Interaction],
    start: float,
    end: float,
    window: GestureWindow | None = None,
) -> Fusion:
    """Decide the turn's mode from the intent, the reported interactions and their times.

    Rules, in order:

    1. An intent that needs no object is ``dialogue``, whatever the hands do.
    2. Point and show reports inside the window select the object: every view of them is
       used (a teach learns them all), the latest report's kind is the interaction.
    3. Without a gesture (speak-only), the latest scene report in the window decides: exactly
       one candidate in view is the object; several are ``clarify`` (ask to point or show).
    4. Nothing in view: ``clarify`` (wait for a gesture, then ask).
    """
    window = window or GestureWindow()
    mode = _OBJECT_MODES.get(intent)
    if mode is None:
        return Fusion(Mode.DIALOGUE, reason="intent needs no object")
    inside = gestures_in_window(interactions, start, end, window)
    gestures = [i for i in inside if i.is_gesture and i.views]
    if gestures:
        views: list[ObjectView] = []
        for gesture in gestures:
            views.extend(v for v in gesture.views if not any(v is seen for seen in views))
        return Fusion(mode, tuple(views), gestures[-1].kind, "gesture")
    scenes = [i for i in inside if not i.is_gesture]
    if scenes:
        latest = scenes[-1]
        if len(latest.views) == 1:
            return Fusion(mode, latest.views, InteractionKind.SPEAK, "single candidate")
        if len(latest.views) > 1:
            return Fusion(Mode.CLARIFY, (), InteractionKind.SPEAK, "several candidates")
    return Fusion(Mode.CLARIFY, (), InteractionKind.NONE, "no object")
