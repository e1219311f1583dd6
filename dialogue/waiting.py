"""Two names said before either object is shown ("this is a cinnamon jar" - "and this is a
red car" - [a view]): the view is asked about ("Is this the cinnamon jar or the red car?"),
never learned under the later name by default. The guards and actions of
:class:`~teachbot.dialogue.conversation.Conversation` (a mixin, like ``sides.py``)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import TYPE_CHECKING, Any

from teachbot.dialogue.machine import VIEW, State
from teachbot.dialogue.records import Pending, TurnContext
from teachbot.dialogue.understanding import Intent
from teachbot.perception.events import ObjectView

__all__ = ["Waiting"]

_TEACHES = (Intent.TEACH, Intent.CORRECT)


class Waiting:
    """Names waiting for their objects."""

    state: State
    _turn: TurnContext
    _pending: Pending
    _state_before: State

    if TYPE_CHECKING:

        @property
        def _views(self) -> tuple[ObjectView, ...]: ...

        def _say(self, key: str, **values: Any) -> None: ...

        def _learn(self, views: Sequence[ObjectView], label: str) -> tuple[bool, Any]: ...

    def _keep_earlier(self) -> None:
        """On a new teach while waiting for a view: keep the name before it when its object
        was not shown either (two names in a row), drop it otherwise."""
        before, new = self._pending.parse, self._turn.parse
        keep = (
            self._state_before == VIEW
            and before is not None
            and new is not None
            and before.intent in _TEACHES
            and new.intent in _TEACHES
            and before.label is not None
            and before.label != new.label
            and not self._pending.views
        )
        self._pending = replace(self._pending, earlier=before if keep else None)

    def resumes_two_names(self) -> bool:
        """A view for the teach waiting, with another name said just before it waiting too."""
        pending = self._pending
        return (
            self.state == VIEW
            and pending.earlier is not None
            and self._turn.parse is pending.parse
            and bool(self._views)
        )

    def ask_which_name(self) -> None:
        """ "Is this the cinnamon jar or the red car?" """
        earlier, latest = self._pending.earlier, self._pending.parse
        if earlier is None or latest is None:  # guarded by resumes_two_names
            raise RuntimeError("ask_which_name without two names waiting")
        self._pending = replace(self._pending, views=self._views)
        self._say("ask_which_name", label=earlier.label, new=latest.label)

    def asked_which_name(self) -> bool:
        pending = self._pending
        return pending.earlier is not None and pending.parse is not None and bool(pending.views)

    def names_a_choice(self) -> bool:
        pending = self._pending
        if not self.asked_which_name() or pending.earlier is None or pending.parse is None:
            return False
        return self._turn.name in (pending.earlier.label, pending.parse.label)

    def learn_choice_then_wait(self) -> None:
        """The view is the object named; the other name still waits for its own."""
        pending = self._pending
        chosen = self._turn.name
        if pending.earlier is None or pending.parse is None or chosen is None:
            raise RuntimeError("learn_choice_then_wait without a choice")  # names_a_choice
        other = pending.earlier if chosen == pending.parse.label else pending.parse
        self._learn(pending.views, chosen)
        self._pending = Pending(parse=other, heard=pending.heard)
        self._say("learned_then_wait", label=chosen, new=other.label)
