"""Other sides of an object: after one view, "Could you turn it a little?" and the views
shown silently then; "Is this still the apple?" when a new name comes with a view like the
object just taught. The guards and actions of
:class:`~teachbot.dialogue.conversation.Conversation` (a mixin, like ``answering.py``)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from teachbot.dialogue.config import DialogueConfig
from teachbot.dialogue.machine import IDLE, State
from teachbot.dialogue.records import LastLearned, Pending, TurnContext
from teachbot.dialogue.understanding import UtteranceParser
from teachbot.perception.events import ObjectView

__all__ = ["MORE_VIEWS", "Sides"]

#: Extra views taken after "could you turn it a little?" before the robot stops collecting.
MORE_VIEWS = 3
#: Words that make a "no" deny the name just learned rather than the robot's last question.
_NAME_DENIALS = frozenset({"not", "wrong", "incorrect", "mistake", "called"})
#: Words before a "not" that say what the person cannot or will not do, not what it is.
_CANNOT = frozenset({"can", "could", "do", "does", "did", "will", "would", "have", "has"})


class Sides:
    """Collect an object's other sides, and ask when a view may be one."""

    state: State
    parser: UtteranceParser
    settings: DialogueConfig
    _turn: TurnContext
    _pending: Pending
    _last_learned: LastLearned | None
    _more_for: tuple[str, float, int] | None  # label, until, views left
    _side_asked: bool

    if TYPE_CHECKING:

        @property
        def _views(self) -> tuple[ObjectView, ...]: ...

        def _say(self, key: str, **values: Any) -> None: ...

        def _clear_pending(self) -> None: ...

        def _learn(self, views: Sequence[ObjectView], label: str) -> tuple[bool, Any]: ...

    def side_or_new(self) -> bool:
        """The turn names a new object, but its only views may be another side of the one
        just taught (the turn-taker cannot tell): ask before learning either."""
        fusion = self._turn.fusion
        return (
            fusion is not None and fusion.side_of is not None and fusion.side_of != self._turn.name
        )

    def answers_side_request(self) -> bool:
        """A bare "no" ("nope", "no, I have to go") right after "Can you show me another
        side?" answers that question; only words that deny the name itself ("no, that's
        wrong", "not a frog") take the teach back."""
        last = self._last_learned
        parse = self._turn.parse
        if not self._side_asked or last is None or parse is None:
            return False
        said = self.parser.normalize(parse.text).split()
        # "no, I can't turn it", "it doesn't turn", "I don't have another": the person cannot
        # do what was asked, which denies nothing of the name
        words = {
            w for i, w in enumerate(said) if not (w == "not" and i > 0 and said[i - 1] in _CANNOT)
        }
        return not words & _NAME_DENIALS and not set(last.label.split()) <= words

    def asked_side_or_new(self) -> bool:
        return self._pending.side_of is not None and self._pending.parse is not None

    def wants_views_of(self, now: float) -> str | None:
        """The object just taught from one view whose other sides the robot asked for, while
        it still takes them silently (the turn-taker holds such gestures as its sides)."""
        more = self._more_for
        if self.state == IDLE and more is not None and now <= more[1] and more[2] > 0:
            return more[0]
        return None

    def wants_more_views(self, now: float | None = None) -> bool:
        more = self._more_for
        now = self._turn.now if now is None else now
        return more is not None and now <= more[1] and more[2] > 0

    def _ask_for_side(self, label: str, views: int) -> None:
        """After a single view, ask to see it from another side and take what follows."""
        if views == 1:
            self._say("ask_turn", label=label)
            self._more_for = (label, self._turn.now + self.settings.answer_timeout, MORE_VIEWS)
        else:
            self._more_for = None

    def ask_side_or_new(self) -> None:
        """ "Is this still the apple?": yes, another side of it; no, the new object named."""
        fusion = self._turn.fusion
        side = fusion.side_of if fusion is not None else None
        self._pending = Pending(
            parse=self._turn.parse, heard=self._turn.heard, views=self._views, side_of=side
        )
        self._more_for = None
        self._say("side_or_new", label=side, new=self._turn.name)
        self._last_learned = None

    def names_neither(self) -> bool:
        """A third name after "Is this still the apple?" about a view the person had named
        already: they moved on to the next object (its view is still to come)."""
        pending = self._pending
        said = pending.parse.label if pending.parse is not None else None
        return self._turn.name not in (pending.side_of, said)

    def drop_side_question(self) -> None:
        """Neither the side nor the name said with it is confirmed: nothing is learned, and
        the new name waits for its object."""
        self._pending = Pending(parse=self._turn.parse, heard=self._turn.heard)
        self._say("wait_view", label=self._turn.name)

    def learn_side_then_wait(self) -> None:
        """Yes, another side of the object before: learn it so, and wait for the new one."""
        pending = self._pending
        side = pending.side_of
        if side is None or pending.parse is None:  # guarded by asked_side_or_new
            raise RuntimeError("learn_side_then_wait without a side-or-new question")
        self._learn(pending.views, side)
        self._pending = Pending(parse=pending.parse, heard=pending.heard)
        self._say("side_then_wait", label=side, new=pending.parse.label)

    def learn_pending_as_named(self) -> None:
        """No, not the object before: the views are the new object the words named."""
        pending = self._pending
        name = pending.parse.label if pending.parse is not None else None
        if name is None:  # guarded by asked_side_or_new: the pending teach has a name
            raise RuntimeError("learn_pending_as_named without a name")
        was_new, _ = self._learn(pending.views, name)
        self._say("learned_new" if was_new else "learned_more", label=name)
        self._clear_pending()
        self._ask_for_side(name, len(pending.views))

    def stop_more_views(self) -> None:
        self._more_for = None

    def stop_asking_sides(self) -> None:
        self._more_for = None
        self._say("acknowledged")

    def ask_if_side(self) -> None:
        """A silent view a little further from the object than the open-set threshold: "Is
        this the mug from another side?" (yes learns it so; no: "What is it, then?")."""
        more = self._more_for
        if more is None:  # guarded by wants_more_views
            raise RuntimeError("ask_if_side without an object to collect sides of")
        self._pending = Pending(guess=more[0], views=self._views)
        self._more_for = None
        self._say("ask_if_side", label=more[0])

    def learn_more_views(self) -> None:
        assert self._more_for is not None
        label, until, left = self._more_for
        self._learn(self._views, label)
        self._more_for = (label, until, left - 1)
        self._say("learned_side", label=label)
