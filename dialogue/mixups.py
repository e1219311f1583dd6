"""Mix-ups: "you've got those two the wrong way round". The guard and actions of
:class:`~teachbot.dialogue.conversation.Conversation` (a mixin, like ``answering.py``) that
swap the names of two known objects through the memory's own relabel."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from teachbot.dialogue.records import DialogueMemory, LastLearned, MemoryChange, Output, TurnContext
from teachbot.perception.events import ObjectView

__all__ = ["MixUps"]

#: How many of the latest names taught or answered are kept to find "the other one".
_RECENT = 8


class MixUps:
    """Swap two objects' names when the person says they were mixed up."""

    memory: DialogueMemory
    _turn: TurnContext
    _out: Output
    _last_learned: LastLearned | None
    _last_answer: tuple[str, tuple[ObjectView, ...]] | None
    _recent: list[str]

    if TYPE_CHECKING:

        def _say(self, key: str, **values: Any) -> None: ...

        def _clear_pending(self) -> None: ...

    def _involved(self, label: str) -> None:
        """Note a name just taught or answered: the candidates for "the other one"."""
        if label in self._recent:
            self._recent.remove(label)
        self._recent.append(label)
        del self._recent[:-_RECENT]

    def _said_and_other(self) -> tuple[str, str] | None:
        """(the name the robot last gave or was taught, the latest other known name)."""
        if self._last_answer is not None:
            said = self._last_answer[0]
        elif self._last_learned is not None:
            said = self._last_learned.label
        else:
            return None
        known = self.memory.labels()
        other = next((r for r in reversed(self._recent) if r != said and r in known), None)
        return (said, other) if other is not None and said in known else None

    def mixed_up_pair(self) -> bool:
        """A mix-up said without a name ("you mixed them up") right after an answer or a
        teach, with another object named before it: those are the two."""
        parse = self._turn.parse
        return parse is not None and parse.kind == "mixed_up" and self._said_and_other() is not None

    def swap_pair(self) -> None:
        pair = self._said_and_other()
        assert pair is not None  # guarded by mixed_up_pair
        self._swap(*pair)

    def _swapped(self, said: str, meant: str) -> bool:
        """A mix-up with a name ("you've got those two the wrong way round, this is the
        kettle"): the object the robot called ``said`` is ``meant``, and the one it knows as
        ``meant`` is ``said``. False when it is no swap of two known objects (a plain
        correction then)."""
        parse = self._turn.parse
        if parse is None or parse.kind != "swap" or said == meant:
            return False
        known = self.memory.labels()
        if said not in known or meant not in known:
            return False
        self._swap(said, meant)
        return True

    def _swap(self, said: str, meant: str) -> None:
        """Both objects relabelled through the memory's relabel, by way of a name no one uses
        (a relabel onto a known name joins the two objects); the turn records the three
        relabels, so the session log holds each view under its right name."""
        known = self.memory.labels()
        spare = f"{said} ({meant})"
        while spare in known:
            spare += "'"
        for old, new in ((said, spare), (meant, said), (spare, meant)):
            self.memory.relabel(old, new)
            self._out.changes.append(MemoryChange("relabel", new, old_label=old))
        self._clear_pending()
        self._last_learned = None  # its checkpoint predates the swap: no undo across it
        self._last_answer = None
        self._say("swapped", label=meant, old=said)
