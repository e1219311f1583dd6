"""What the conversation reads and returns: the memory it needs, its decisions and memory
changes (each owning its wire form), and what it keeps while it waits for the person
(:class:`Pending`, one record)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from teachbot.dialogue.fusion import Fusion
from teachbot.dialogue.machine import State
from teachbot.dialogue.replies import Reply
from teachbot.dialogue.understanding import Parse
from teachbot.memory.base import Recognition
from teachbot.perception.events import ObjectView

__all__ = [
    "Decision",
    "DialogueMemory",
    "LastLearned",
    "MemoryChange",
    "Output",
    "Pending",
    "RevertibleMemory",
    "TurnContext",
    "margin",
    "runner_up",
]


@runtime_checkable
class DialogueMemory(Protocol):
    """What the conversation needs from the object memory."""

    def learn_one(self, x: np.ndarray, label: str) -> Any: ...

    def recognize(self, x: np.ndarray) -> Recognition: ...

    def forget(self, label: str) -> Any: ...

    def relabel(self, old: str, new: str) -> Any: ...

    def labels(self) -> list[str]: ...


@runtime_checkable
class RevertibleMemory(Protocol):
    """A memory that can take back its latest change (the SQLite store can)."""

    def checkpoint(self, label: str) -> Any: ...

    def rollback(self, checkpoint: Any) -> Any: ...


@dataclass(frozen=True)
class MemoryChange:
    """One change the turn made to the object memory."""

    op: str
    """learn | forget | relabel | rollback."""
    label: str
    """The label learned, forgotten, or renamed to."""
    views: tuple[str, ...] = ()
    """The views learned (their sources)."""
    old_label: str | None = None
    """For relabel and rollback: the label before."""

    def to_dict(self) -> dict[str, Any]:
        """The wire form: ``{"op", "label", "old_label", "views": [sources]}``."""
        return {
            "op": self.op,
            "label": self.label,
            "old_label": self.old_label,
            "views": list(self.views),
        }


@dataclass(frozen=True)
class Decision:
    """Everything one turn decided, for the caller, the scenario runner and the log."""

    trigger: str
    """The machine's trigger (``teach``, ``query``, ..., ``timeout``)."""
    state_before: State
    """State before the turn."""
    state: State
    """State after the turn."""
    action: str
    """The action that ran (the table's last column)."""
    replies: tuple[Reply, ...] = ()
    """What the robot says."""
    changes: tuple[MemoryChange, ...] = ()
    """What the memory learned or lost."""
    answer: str | None = None
    """The label the robot gave as its recognition result, if it gave one."""
    confidence: float | None = None
    """The recognition's vote share, when there was a recognition."""
    unknown: bool | None = None
    """Whether the view was judged an unknown object."""

    def to_dict(self) -> dict[str, Any]:
        """The wire form (session log, service, scenario reports): the fields by name, the
        replies and changes in theirs."""
        return {
            "trigger": self.trigger,
            "from": str(self.state_before),
            "to": str(self.state),
            "action": self.action,
            "answer": self.answer,
            "confidence": self.confidence,
            "unknown": self.unknown,
            "replies": [r.to_dict() for r in self.replies],
            "changes": [c.to_dict() for c in self.changes],
        }


@dataclass(frozen=True)
class Pending:
    """What the conversation holds while it waits for the person (empty when idle)."""

    parse: Parse | None = None
    """A teach or question waiting for its object (awaiting_view), or the teach whose object
    may be another side of the one before (the side-or-new question)."""
    heard: float = 1.0
    """How sure the recogniser was of the pending words."""
    views: tuple[ObjectView, ...] = ()
    """Views waiting for their name (a guess to confirm, a name asked for)."""
    guess: str | None = None
    """The name the robot asked about ("Is it an apple?", "Did you say fork?")."""
    asked_back: bool = False
    """The name was asked back ("this is my favourite": is that its name?)."""
    asked_for_view: bool = False
    """The robot already asked again to be shown the object."""
    side_of: str | None = None
    """The object just taught that the views may be another side of ("Is this still the
    apple?"): yes learns them as its side, no as the pending teach's name."""
    known: bool = False
    """The guess is a known object's name (the robot's answer), not a name it heard."""
    merge: tuple[str, str] | None = None
    """A rename onto a name already known, asked first ("I already know a cup. Shall I put
    the mug together with it?"): (old, new)."""
    undo: bool = False
    """The robot asked whether to take the last change back ("Shall I take back the yoyo?")."""
    earlier: Parse | None = None
    """A teach said just before the pending one, its object not shown either ("this is a
    cinnamon jar" - "and this is a red car"): the next view is asked about."""
    since: tuple[ObjectView, ...] = ()
    """What was shown, with words the robot could not act on, after it asked ("What is it?"
    - [another object] "and this is" - "a block"): the person may have moved on to it."""


def margin(rec: Recognition) -> float:
    """Distance to the nearest other object over distance to the answer's nearest view."""
    own = min((d for label, d in rec.neighbours if label == rec.label), default=float("inf"))
    other = min((d for label, d in rec.neighbours if label != rec.label), default=float("inf"))
    if own == 0.0:
        return float("inf")
    return other / own


def runner_up(rec: Recognition) -> str | None:
    """The nearest other known object, when it got votes too (unsure between two)."""
    for label, _ in sorted(rec.neighbours, key=lambda n: n[1]):
        if label != rec.label:
            return label
    return None


@dataclass
class TurnContext:
    parse: Parse | None = None
    fusion: Fusion | None = None
    name: str | None = None
    now: float = 0.0
    heard: float = 1.0


@dataclass
class LastLearned:
    label: str
    views: tuple[ObjectView, ...]
    checkpoint: Any
    was_new: bool
    at: float = 0.0
    """Session time of the teach (a correction long after it is about something else)."""


@dataclass
class Output:
    replies: list[Reply] = field(default_factory=list)
    changes: list[MemoryChange] = field(default_factory=list)
    answer: str | None = None
    confidence: float | None = None
    unknown: bool | None = None
    action: str = ""
