"""The messages the sensing stages produce: what was said, and what the person did.

They are plain dataclasses (numpy arrays inside, no engines), so the dialogue, the scenario
runner and the tests can build them without a camera, a microphone or a model.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from enum import StrEnum
from typing import Any

import numpy as np

__all__ = ["Interaction", "InteractionKind", "ObjectView", "Utterance", "Word"]


@dataclass(frozen=True)
class Word:
    """One recognised word with its time in the session (seconds)."""

    word: str
    """The word as the recogniser spelled it."""
    start: float
    """Start time."""
    end: float
    """End time."""
    conf: float = 1.0
    """The recogniser's confidence in [0, 1] (1 for typed text)."""

    def to_dict(self) -> dict[str, Any]:
        """The wire form (session log, service, replay): ``{"word", "start", "end", "conf"}``."""
        return {"word": self.word, "start": self.start, "end": self.end, "conf": self.conf}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Word:
        """The inverse of :meth:`to_dict` (KeyError, TypeError or ValueError when malformed)."""
        return cls(
            str(data["word"]),
            float(data["start"]),
            float(data["end"]),
            float(data.get("conf", 1.0)),
        )


@dataclass(frozen=True)
class Utterance:
    """One thing the person said."""

    text: str
    """The whole transcript."""
    start: float = 0.0
    """When speech started (session seconds)."""
    end: float = 0.0
    """When speech ended (session seconds)."""
    words: tuple[Word, ...] = ()
    """Per-word times and confidences, when the recogniser gives them."""
    source: str = "text"
    """Which engine produced it (``text``, ``pocketsphinx``, ``vosk``)."""
    alternatives: tuple[str, ...] = ()
    """Other transcripts the recogniser considered (its beam), best first, when it gives them."""
    score: float | None = None
    """The recogniser's log-probability of :attr:`text` (whisper: the beam's), when it gives one."""
    alternative_scores: tuple[float, ...] = ()
    """The same for each of :attr:`alternatives` (empty when it gives none)."""

    def to_dict(self) -> dict[str, Any]:
        """The wire form: ``{"text", "start", "end", "source", "words": [...]}`` (and
        ``alternatives``, ``score`` and ``alternative_scores`` when there are any)."""
        out: dict[str, Any] = {
            "text": self.text,
            "start": self.start,
            "end": self.end,
            "source": self.source,
            "words": [w.to_dict() for w in self.words],
        }
        if self.alternatives:
            out["alternatives"] = list(self.alternatives)
        if self.score is not None:
            out["score"] = self.score
        if self.alternative_scores:
            out["alternative_scores"] = list(self.alternative_scores)
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Utterance:
        """The inverse of :meth:`to_dict` (KeyError, TypeError or ValueError when malformed)."""
        return cls(
            str(data["text"]),
            float(data["start"]),
            float(data["end"]),
            tuple(Word.from_dict(w) for w in data.get("words", [])),
            str(data.get("source", "text")),
            tuple(str(a) for a in data.get("alternatives", [])),
            None if data.get("score") is None else float(data["score"]),
            tuple(float(s) for s in data.get("alternative_scores", [])),
        )

    def shifted(self, offset: float) -> Utterance:
        """The same utterance with every time moved by ``offset`` (recogniser time, which
        counts from the first sample it was fed, -> session time)."""
        words = tuple(replace(w, start=w.start + offset, end=w.end + offset) for w in self.words)
        return replace(self, start=self.start + offset, end=self.end + offset, words=words)


class InteractionKind(StrEnum):
    """The paper's interaction types, plus "nothing seen"."""

    POINT = "point"
    SHOW = "show"
    SPEAK = "speak"
    NONE = "none"


@dataclass(frozen=True, eq=False)
class ObjectView:
    """One patch of one object, as a gesture or the scene offers it."""

    source: str
    """Where it came from (an image path, or ``frame@x,y,w,h``): for logs and replies."""
    image: np.ndarray | None = None
    """The RGB patch (H x W x 3, uint8), when it has not been described yet."""
    mask: np.ndarray | None = None
    """Optional object mask for the patch."""
    vector: np.ndarray | None = None
    """Its descriptor, once computed (the agent fills it in)."""
    box: tuple[int, int, int, int] | None = None
    """The patch's box in the frame it was cut from (x, y, w, h)."""

    def with_vector(self, vector: np.ndarray) -> ObjectView:
        return ObjectView(self.source, None, None, vector, self.box)

    def to_dict(self) -> dict[str, Any]:
        """The wire form: where the view came from (``{"source", "box"}``), not its pixels."""
        return {"source": self.source, "box": list(self.box) if self.box is not None else None}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> ObjectView:
        """A view to be read again from its source (KeyError, TypeError or ValueError)."""
        box = data.get("box")
        if box is not None:
            x, y, w, h = (int(v) for v in box)
            return cls(str(data["source"]), box=(x, y, w, h))
        return cls(str(data["source"]))


@dataclass(frozen=True, eq=False)
class Interaction:
    """What a detector reports about the person at one moment.

    For ``point`` and ``show`` the views are the target the gesture selects (possibly several
    frames of it); for ``speak`` and ``none`` they are the candidate objects in view.
    """

    kind: InteractionKind
    """point | show | speak | none."""
    time: float = 0.0
    """When it was seen (session seconds)."""
    views: tuple[ObjectView, ...] = ()
    """The target views, or the candidates in view (see above)."""
    hand: str | None = None
    """``left`` or ``right`` when the detector knows."""
    score: float = 1.0
    """The detector's confidence in the kind."""
    extra: dict[str, object] = field(default_factory=dict)
    """Detector-specific details for the session log."""

    @property
    def is_gesture(self) -> bool:
        """True for the interactions that select an object by themselves."""
        return self.kind in (InteractionKind.POINT, InteractionKind.SHOW)

    def to_dict(self) -> dict[str, Any]:
        """The wire form: ``{"kind", "time", "hand", "score", "views": [...]}``."""
        return {
            "kind": str(self.kind),
            "time": self.time,
            "hand": self.hand,
            "score": self.score,
            "views": [v.to_dict() for v in self.views],
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Interaction:
        """The inverse of :meth:`to_dict`, views by source (KeyError, TypeError, ValueError)."""
        hand = data.get("hand")
        return cls(
            InteractionKind(data["kind"]),
            float(data["time"]),
            tuple(ObjectView.from_dict(v) for v in data.get("views", [])),
            hand=str(hand) if hand is not None else None,
            score=float(data.get("score", 1.0)),
        )
