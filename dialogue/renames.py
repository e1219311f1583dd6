"""Renames by name: "call the jar a vase", "the van is called betsy now". The guards and
actions of :class:`~teachbot.dialogue.conversation.Conversation` (a mixin, like
``answering.py``): a rename onto a name already known is asked first, since the two objects
become one for good."""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING, Any

from teachbot.dialogue.records import (
    DialogueMemory,
    LastLearned,
    MemoryChange,
    Output,
    Pending,
    TurnContext,
)
from teachbot.dialogue.understanding import Parse, UtteranceParser
from teachbot.perception.events import ObjectView

__all__ = ["Renames"]

_ARTICLES = frozenset({"a", "an", "the"})


class Renames:
    """Rename a known object by name, asking first when it would join another."""

    memory: DialogueMemory
    parser: UtteranceParser
    _turn: TurnContext
    _out: Output
    _pending: Pending
    _last_learned: LastLearned | None
    _last_rename: tuple[str, str] | None
    _last_answer: tuple[str, tuple[ObjectView, ...]] | None
    _moved_on: bool
    _changed_at: float

    if TYPE_CHECKING:

        def _say(self, key: str, **values: Any) -> None: ...

        def _clear_pending(self) -> None: ...

    def renames_onto_known(self) -> bool:
        """ "call the mug a cup" with a cup known: the two would be one object for good."""
        parse = self._turn.parse
        old, new = (parse.wrong_label, self._turn.name) if parse is not None else (None, None)
        labels = self.memory.labels()
        return old is not None and new is not None and old != new and {old, new} <= set(labels)

    def asked_merge(self) -> bool:
        return self._pending.merge is not None

    def ask_merge(self) -> None:
        parse = self._turn.parse
        if parse is None or parse.wrong_label is None or self._turn.name is None:
            raise RuntimeError("ask_merge without two names")  # guarded by renames_onto_known
        self._pending = Pending(merge=(parse.wrong_label, self._turn.name))
        self._say("ask_merge", old=parse.wrong_label, label=self._turn.name)

    def merge_asked(self) -> None:
        merge = self._pending.merge
        if merge is None:  # guarded by asked_merge
            raise RuntimeError("merge_asked without a merge asked")
        self._rename(*merge, None)
        # two objects made one cannot be taken apart again: "undo" has nothing to take back
        self._last_rename = None
        self._last_learned = None

    def rename_named(self) -> None:
        """A rename by name ("call the jar a vase"): both names said, so no view is needed."""
        parse = self._turn.parse
        old, new = (parse.wrong_label, self._turn.name) if parse is not None else (None, None)
        if old is None or new is None or old not in self.memory.labels():
            self._say("rename_unknown", label=old or "that")
            return
        self._rename(old, new, parse)

    def _rename(self, old: str, new: str, parse: Parse | None) -> None:
        self._clear_pending()
        if new == old:
            self._say("acknowledged")
            return
        self.memory.relabel(old, new)
        self._out.changes.append(MemoryChange("relabel", new, old_label=old))
        self._last_rename = (old, new)
        self._changed_at = self._turn.now
        self._moved_on = False
        if self._last_learned is not None and self._last_learned.label == old:
            self._last_learned = replace(self._last_learned, label=new, checkpoint=None)
        self._last_answer = None
        self._say("renamed", old=old, label=new, a_label=self._proper(new, parse))

    def _proper(self, name: str, parse: Parse | None) -> str | None:
        """ "call the van betsy": a name said without an article that the lexicon does not
        know is a proper name, said so ("Betsy", not "a betsy"); None: give it an article."""
        lexicon = self.parser.lexicon
        words = self.parser.normalize(parse.text).split() if parse is not None else []
        n = len(name.split())
        said_with_article = any(
            words[i + 1 : i + 1 + n] == name.split() for i, w in enumerate(words) if w in _ARTICLES
        )
        if said_with_article or lexicon is None or lexicon.known(name.split()[-1]):
            return None
        return name.title()
