"""What the robot recognises and how it answers: the recognition guards and the answering
actions of :class:`~teachbot.dialogue.conversation.Conversation` (a mixin: the table names
them, `transitions` calls them on the one model)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import TYPE_CHECKING, Any

import numpy as np

from teachbot.dialogue.config import DialogueConfig
from teachbot.dialogue.records import (
    DialogueMemory,
    LastLearned,
    Output,
    Pending,
    TurnContext,
    margin,
    runner_up,
)
from teachbot.dialogue.understanding import Intent
from teachbot.memory.base import Recognition
from teachbot.memory.distances import open_set_prior, pair_distances
from teachbot.perception.events import ObjectView

__all__ = ["Answering"]


def _same_object(asked: str | None, known: str) -> bool:
    """ "is this the orange mug?" about the mug: a name that is the known name with words
    before it (or the known name is the asked one with words before it) asks about the same
    object (English puts the head noun last)."""
    if asked is None:
        return False
    a, k = asked.split(), known.split()
    short, long = (a, k) if len(a) <= len(k) else (k, a)
    return bool(short) and long[len(long) - len(short) :] == short


class Answering:
    """Recognition guards (sure, unsure, looks like) and the answers they lead to."""

    memory: DialogueMemory
    settings: DialogueConfig
    distance: str
    _turn: TurnContext
    _out: Output
    _pending: Pending
    _recognition: Recognition | None
    _guessing: bool
    _more_for: tuple[str, float, int] | None
    _last_learned: LastLearned | None
    _last_answer: tuple[str, tuple[ObjectView, ...]] | None

    if TYPE_CHECKING:

        @property
        def _views(self) -> tuple[ObjectView, ...]: ...

        def _say(self, key: str, **values: Any) -> None: ...

        def _clear_pending(self) -> None: ...

        def _involved(self, label: str) -> None: ...

    def _recognise(self) -> Recognition:
        if self._recognition is None:
            vector = self._views[-1].vector
            if vector is None:
                raise ValueError(f"view {self._views[-1].source} has no descriptor")
            rec = self.memory.recognize(vector)
            self._guessing = (
                rec.unknown
                and rec.label is not None
                and rec.threshold is not None
                and rec.distance <= self.settings.guess_within * rec.threshold
            )
            if self._guessing:  # near enough to ask about, never to say outright
                rec = replace(rec, unknown=False)
            self._recognition = rec
        return self._recognition

    def recognised_sure(self) -> bool:
        rec = self._recognise()
        return (
            not rec.unknown
            and not self._guessing
            and (
                rec.confidence >= self.settings.sure_at or margin(rec) >= self.settings.sure_margin
            )
        )

    def recognised_unsure(self) -> bool:
        return not self._recognise().unknown and not self.recognised_sure()

    def resembles(self, views: Sequence[ObjectView], label: str | None) -> bool:
        """The views look like the object ``label``: each is recognised as it, not as an
        unknown object (stricter than :meth:`extra_view_fits`, which a memory of one object
        always passes)."""
        if label is None or not views:
            return False
        for view in views:
            if view.vector is None:
                return False
            rec = self.memory.recognize(view.vector)
            if rec.unknown or rec.label != label:
                return False
        return True

    def other_object(
        self, views: Sequence[ObjectView], name: str, near: Sequence[ObjectView]
    ) -> str | None:
        """The object other than ``name`` that the described ``views`` are nearer to than to
        ``near`` (the views the words were said over): one the memory recognises them as, or
        the one whose name the robot is asking about. None: nothing says they are not ``name``.
        """
        guess = self._pending.guess
        pending = self._pending.views if guess is not None and guess != name else ()
        for view in views:
            if view.vector is None:
                return None
            rivals = [v.vector for v in (*near, *pending) if v.vector is not None]
            d = pair_distances(np.stack([view.vector, *rivals]), self.distance)[0, 1:]
            to_near = float(d[: len(near)].min())
            rec = self.memory.recognize(view.vector)
            if rec.label not in (None, name) and not rec.unknown and rec.distance < to_near:
                return rec.label
            if pending and float(d[len(near) :].min()) < to_near:
                return guess
        return None

    def alike(self, views: Sequence[ObjectView], others: Sequence[ObjectView]) -> bool:
        """Some of ``views`` is within the open-set threshold (the memory's, or the prior of
        its distance before it has one) of some of ``others``: they may be one object. True
        when that cannot be told (no descriptors, no threshold)."""
        a = [v.vector for v in views if v.vector is not None]
        b = [v.vector for v in others if v.vector is not None]
        if not a or not b:
            return True
        threshold = self.memory.recognize(a[0]).threshold
        if threshold is None:
            threshold = open_set_prior(self.distance)
        if threshold is None:
            return True
        d = pair_distances(np.stack([*a, *b]), self.distance)[: len(a), len(a) :]
        return float(d.min()) <= threshold

    def extra_view_fits(self) -> bool:
        """A silent extra view may be another side only if its nearest stored view is of the
        object just taught (a new object shown without words is not "another side"; the k-NN
        vote is not asked, as the object just taught has one view against the others' many),
        and near enough to be asked about as a guess (``guess_within`` the open-set
        threshold): with one object known, every view's nearest object is that one."""
        return self._extra_view_within(self.settings.guess_within)

    def extra_view_close(self) -> bool:
        """As :meth:`extra_view_fits`, and within the open-set threshold itself: taken without
        a question (between the two the robot asks "Is this the mug from another side?")."""
        return self._extra_view_within(1.0)

    def _extra_view_within(self, factor: float) -> bool:
        more = self._more_for
        rec = self._recognise()
        nearest, d = min(rec.neighbours, key=lambda n: n[1], default=(rec.label, 0.0))
        near = rec.threshold is None or d <= factor * rec.threshold
        return more is not None and nearest == more[0] and near

    def _record_recognition(self, answer: str | None) -> None:
        rec = self._recognise()
        self._out.answer = answer
        self._out.confidence = rec.confidence
        self._out.unknown = rec.unknown

    def give_answer(self) -> None:
        rec = self._recognise()
        assert rec.label is not None
        self._record_recognition(rec.label)
        self._say("answer", label=rec.label)
        self._last_answer = (rec.label, self._views[-1:])
        self._involved(rec.label)
        self._last_learned = None
        self._clear_pending()

    def give_verdict(self) -> None:
        rec = self._recognise()
        asked = self._turn.name
        assert rec.label is not None
        self._record_recognition(rec.label)
        if _same_object(asked, rec.label):
            self._say("verify_yes", label=rec.label)
        else:
            self._say("verify_no", label=asked, guess=rec.label)
        self._last_answer = (rec.label, self._views[-1:])
        self._involved(rec.label)
        self._last_learned = None
        self._clear_pending()

    def ask_confirm(self) -> None:
        rec = self._recognise()
        assert rec.label is not None
        self._record_recognition(rec.label)
        verifying = self._turn.parse is not None and self._turn.parse.intent is Intent.VERIFY
        self._pending = Pending(guess=rec.label, views=self._views[-1:], known=True)
        other = runner_up(rec)
        if verifying:
            self._say("verify_unsure", guess=rec.label)
        elif other is not None:
            self._say("answer_unsure_two", label=rec.label, guess=other)
        else:
            self._say("answer_unsure", label=rec.label)
        self._last_learned = None

    def ask_label_unknown(self) -> None:
        rec = self._recognise()
        self._record_recognition(None)
        self._pending = Pending(views=self._views[-1:])
        self._say("empty_memory" if rec.label is None else "unknown")
        self._last_learned = None
