"""The dialogue state machine: one table of states and transitions (the `transitions` library).

The :class:`Conversation` is the machine's model. The agent sets the turn (what was
understood, what fusion decided) and fires one trigger per turn; guards are named methods,
actions are named methods that talk to the object memory and choose replies. The whole
behaviour is the table :data:`TRANSITIONS`; :func:`mermaid_diagram` draws it.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from functools import partial
from typing import Any, Protocol, runtime_checkable

import numpy as np

from teachbot.dialogue.config import DialogueConfig
from teachbot.dialogue.fusion import Fusion, Mode
from teachbot.dialogue.replies import Replies, Reply
from teachbot.dialogue.understanding import Intent, Parse, UtteranceParser
from teachbot.memory.base import Recognition
from teachbot.memory.persistence import MemoryUnavailableError
from teachbot.perception.events import ObjectView

log = logging.getLogger(__name__)

__all__ = [
    "STATES",
    "TRANSITIONS",
    "Conversation",
    "Decision",
    "DialogueConfig",
    "DialogueMemory",
    "DialogueSettings",
    "MemoryChange",
    "mermaid_diagram",
]

STATES = ["idle", "awaiting_view", "awaiting_confirmation", "awaiting_label"]

#: Kinds of `other` (the grammar's metadata) that are triggers of the table under their own
#: name: "this is a ..." (unfinished), "never mind" (dismiss), "sorry?" (pardon).
_OWN_TRIGGER_KINDS = ("unfinished", "dismiss", "pardon")

# One row per transition: trigger, source(s), destination (None: stay), guards, action.
# For one trigger and source the first row whose guards pass is taken. Guards prefixed
# with "!" must be false ("unless" in transitions' terms).
_ANY = STATES
_WAITING = ["awaiting_confirmation", "awaiting_label"]
TRANSITIONS: list[tuple[str, list[str], str | None, list[str], str]] = [
    # "this is X"
    ("teach", _ANY, "awaiting_confirmation", ["misheard_maybe", "has_views"], "ask_heard_right"),
    ("teach", _WAITING, "idle", ["has_views"], "learn_views"),
    ("teach", _WAITING, None, ["misheard_maybe", "!names_the_guess"], "ask_heard_pending"),
    ("teach", _WAITING, "idle", ["has_pending_view"], "learn_pending_as_label"),
    ("teach", _ANY, "idle", ["has_views"], "learn_views"),
    ("teach", _ANY, "awaiting_view", ["several_candidates"], "ask_which"),
    ("teach", _ANY, "awaiting_view", [], "wait_for_view"),
    # "no, it's X"
    ("correct", _ANY, None, ["misheard_maybe", "!repeats_doubt"], "ask_repeat"),
    ("correct", _WAITING, "idle", ["has_pending_view"], "learn_pending_as_label"),
    ("correct", ["awaiting_view"], None, [], "wait_for_view"),
    ("correct", _ANY, "idle", ["has_last_learned"], "relabel_last_learned"),
    ("correct", _ANY, "idle", ["has_last_answer"], "learn_answered_as_label"),
    ("correct", _ANY, "idle", ["has_views"], "learn_views"),
    ("correct", _ANY, "idle", [], "say_nothing_to_correct"),
    # "call the jar a vase": a known object renamed by its name, nothing in view needed
    ("rename", _ANY, None, ["misheard_maybe", "!repeats_doubt"], "ask_repeat"),
    ("rename", _ANY, "idle", [], "rename_named"),
    # "what is this?" / "is this X?"
    ("query", _ANY, "idle", ["has_views", "recognised_sure"], "give_answer"),
    ("query", _ANY, "awaiting_confirmation", ["has_views", "recognised_unsure"], "ask_confirm"),
    ("query", _ANY, "awaiting_label", ["has_views"], "ask_label_unknown"),
    ("query", _ANY, "awaiting_view", ["several_candidates"], "ask_which"),
    ("query", _ANY, "awaiting_view", [], "wait_for_view"),
    ("verify", _ANY, "idle", ["has_views", "recognised_sure"], "give_verdict"),
    ("verify", _ANY, "awaiting_confirmation", ["has_views", "recognised_unsure"], "ask_confirm"),
    ("verify", _ANY, "awaiting_label", ["has_views"], "ask_label_unknown"),
    ("verify", _ANY, "awaiting_view", ["several_candidates"], "ask_which"),
    ("verify", _ANY, "awaiting_view", [], "wait_for_view"),
    # "yes" / "no"
    ("confirm", _ANY, None, ["misheard_maybe", "!repeats_doubt"], "ask_repeat"),
    ("deny", _ANY, None, ["misheard_maybe", "!repeats_doubt"], "ask_repeat"),
    ("deny", ["awaiting_confirmation"], "idle", ["asked_name_back"], "drop_name_asked_back"),
    ("confirm", ["awaiting_confirmation"], "idle", [], "learn_guess"),
    ("confirm", ["awaiting_label"], None, [], "ask_label_again"),
    ("confirm", ["idle", "awaiting_view"], None, [], "acknowledge"),
    ("deny", ["awaiting_confirmation"], "awaiting_label", [], "ask_label"),
    ("deny", ["idle"], "awaiting_label", ["has_last_learned"], "undo_and_ask_label"),
    ("deny", ["idle"], "awaiting_label", ["has_last_answer"], "ask_label_for_answer"),
    ("deny", ["idle", "awaiting_view", "awaiting_label"], "idle", [], "drop_pending"),
    # "this is my favourite" with an object in view: the name is asked back, not learned
    ("surprising", _ANY, "awaiting_confirmation", ["has_views"], "ask_name_back"),
    ("surprising", _ANY, None, [], "chat"),
    # "undo that"
    ("undo", _ANY, None, ["misheard_maybe", "!repeats_doubt"], "ask_repeat"),
    ("undo", _ANY, "idle", ["has_last_learned"], "undo_last"),
    ("undo", _ANY, "idle", [], "say_nothing_to_undo"),
    # more views of the object just taught, shown without words after "another side?"
    ("extra_view", ["idle"], None, ["wants_more_views", "extra_view_fits"], "learn_more_views"),
    ("extra_view", ["idle"], None, ["wants_more_views"], "stop_more_views"),
    # "this is a ..." broken off before the name, with the object in view: ask for it
    ("unfinished", _ANY, "awaiting_label", ["has_views"], "ask_label_unfinished"),
    ("unfinished", _ANY, None, [], "chat"),
    # "never mind", "i don't know": the robot stops waiting for a name or a view
    ("dismiss", ["awaiting_label", "awaiting_view"], "idle", [], "stop_waiting"),
    ("dismiss", _ANY, None, [], "chat"),
    # "sorry?", "what?" while the robot waits for an answer: it asks again
    ("pardon", _WAITING, None, [], "say_again"),
    ("pardon", _ANY, None, [], "chat"),
    # a bare name answering "what is it?"
    ("named", _WAITING, None, ["misheard_maybe", "!repeats_doubt"], "ask_repeat"),
    ("named", _WAITING, "idle", ["has_pending_view"], "learn_pending_as_label"),
    # the person stayed silent
    ("timeout", ["awaiting_view"], None, ["!asked_for_view"], "ask_for_view"),
    ("timeout", ["awaiting_view"], "idle", [], "give_up_view"),
    ("timeout", _WAITING, "idle", [], "forget_pending"),
    # memory housekeeping and chatter
    ("forget", _ANY, None, ["misheard_maybe", "!repeats_doubt"], "ask_repeat_forget"),
    ("forget", _ANY, "idle", [], "forget_label"),
    ("list", _ANY, None, [], "list_labels"),
    ("other", _ANY, None, [], "chat"),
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


#: The conversation's thresholds and timeouts are the dialogue config record's fields (one
#: record for the conversation and the config file's ``dialogue`` section).
DialogueSettings = DialogueConfig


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
    state_before: str
    """State before the turn."""
    state: str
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


#: Extra views taken after "could you turn it a little?" before the robot stops collecting.
MORE_VIEWS = 3


@dataclass
class _Turn:
    parse: Parse | None = None
    fusion: Fusion | None = None
    name: str | None = None
    now: float = 0.0
    heard: float = 1.0


@dataclass
class _LastLearned:
    label: str
    views: tuple[ObjectView, ...]
    checkpoint: Any
    was_new: bool


@dataclass
class _Output:
    replies: list[Reply] = field(default_factory=list)
    changes: list[MemoryChange] = field(default_factory=list)
    answer: str | None = None
    confidence: float | None = None
    unknown: bool | None = None
    action: str = ""


def margin(rec: Recognition) -> float:
    """Distance to the nearest other object over distance to the answer's nearest view."""
    own = min((d for label, d in rec.neighbours if label == rec.label), default=float("inf"))
    other = min((d for label, d in rec.neighbours if label != rec.label), default=float("inf"))
    if own == 0.0:
        return float("inf")
    return other / own


def _runner_up(rec: Recognition) -> str | None:
    """The nearest other known object, when it got votes too (unsure between two)."""
    for label, _ in sorted(rec.neighbours, key=lambda n: n[1]):
        if label != rec.label:
            return label
    return None


def with_article(label: str) -> str:
    """ "an apple", "a pear", "glasses" (a plural takes none)."""
    if label.endswith("s") and not label.endswith("ss"):
        return label
    return ("an " if label[:1] in "aeiou" else "a ") + label


class Conversation:
    """The machine's model: dialogue context, guards and actions."""

    state: str  # set by transitions

    def __init__(
        self,
        memory: DialogueMemory,
        replies: Replies,
        parser: UtteranceParser,
        settings: DialogueSettings | None = None,
    ) -> None:
        from transitions import Machine

        self.memory = memory
        self.parser = parser
        self.replies = replies
        self.settings = settings or DialogueSettings()
        self._turn = _Turn()
        self._out = _Output()
        self._entered_at = 0.0
        self._asked_for_view = False
        self._pending_parse: Parse | None = None
        self._pending_views: tuple[ObjectView, ...] = ()
        self._guess: str | None = None
        self._last_learned: _LastLearned | None = None
        self._last_answer: tuple[str, tuple[ObjectView, ...]] | None = None
        self._recognition: Recognition | None = None
        self._guessing = False
        self._pending_heard = 1.0
        self._doubt: tuple[str, str | None] | None = None
        self._last_replies: tuple[Reply, ...] = ()  # what "pardon?" hears again
        self._asked_back = False
        self._state_before = "idle"
        self._more_for: tuple[str, float, int] | None = None  # label, until, views left
        self.machine = Machine(
            model=self,
            states=STATES,
            initial="idle",
            auto_transitions=False,
            ignore_invalid_triggers=True,
            after_state_change="_entered_state",
        )
        for trigger, sources, dest, guards, action in TRANSITIONS:
            self.machine.add_transition(
                trigger,
                list[Any](sources),
                dest,
                conditions=[g for g in guards if not g.startswith("!")],
                unless=[g[1:] for g in guards if g.startswith("!")],
                after=[action, partial(self._mark_action, action)],
            )

    # -- driving --------------------------------------------------------------------------

    def handle(self, parse: Parse, fusion: Fusion, now: float, heard: float = 1.0) -> Decision:
        """One understood utterance with its fusion decision -> what the robot does.

        ``heard``: the speech recogniser's confidence in the words (1 for typed text)."""
        trigger = str(parse.intent)
        name = parse.label
        if fusion.mode is Mode.TEACH and parse.intent is Intent.CORRECT:
            trigger = "correct"
        if parse.intent is Intent.DENY and parse.kind == "undo":
            trigger = "undo"
        if parse.intent is Intent.CORRECT and parse.kind == "rename":
            trigger = "rename"
        if (
            parse.intent is Intent.QUERY
            and self.state in _WAITING
            and self.parser.normalize(parse.text) == "what"
        ):
            trigger = "pardon"  # "what?" to the robot's own question: say it again
        if parse.intent is Intent.TEACH and parse.kind == "bare" and self.state in _WAITING:
            trigger = "named"  # "a quince" after "what is it?": the answer, not a new teach
        if parse.intent is Intent.OTHER:
            if parse.kind == "praise" and self.state == "awaiting_confirmation":
                trigger = "confirm"  # "well done!" after "am I right?"
            elif parse.surprising is not None:
                trigger, name = "surprising", parse.surprising
            elif parse.kind in _OWN_TRIGGER_KINDS:
                trigger = parse.kind
            elif self.state in _WAITING:
                name = self.parser.parse_name(parse.text)
                if name is not None:
                    trigger = "named"
        if trigger not in ("other", "surprising"):
            self._more_for = None  # the person moved on from the object just taught
        return self._fire(trigger, _Turn(parse, fusion, name, now, heard))

    def more_views(self, views: Sequence[ObjectView], now: float) -> Decision | None:
        """A gesture without words right after a single-view teach: another side of it."""
        if self.state != "idle" or not views or not self.wants_more_views(now):
            return None
        return self._fire("extra_view", _Turn(None, Fusion(Mode.TEACH, tuple(views)), None, now))

    def resume_with_views(self, views: Sequence[ObjectView], now: float) -> Decision | None:
        """A gesture arrived while waiting for one: finish the pending teach or query."""
        if self.state != "awaiting_view" or self._pending_parse is None or not views:
            return None
        parse = self._pending_parse
        mode = {
            Intent.TEACH: Mode.TEACH,
            Intent.CORRECT: Mode.TEACH,
            Intent.QUERY: Mode.QUERY,
            Intent.VERIFY: Mode.VERIFY,
        }[parse.intent]
        fusion = Fusion(mode, tuple(views), reason="gesture after the words")
        trigger = "teach" if mode is Mode.TEACH else str(parse.intent)
        return self._fire(trigger, _Turn(parse, fusion, parse.label, now, self._pending_heard))

    def tick(self, now: float) -> Decision | None:
        """Fire ``timeout`` when the current state has waited too long; never blocks."""
        if self.state == "idle":
            return None
        limit = (
            self.settings.view_timeout
            if self.state == "awaiting_view"
            else self.settings.answer_timeout
        )
        if now - self._entered_at < limit:
            return None
        return self._fire("timeout", _Turn(now=now))

    def reset(self) -> None:
        """Back to idle with no context (a new session, same memory)."""
        self.machine.set_state("idle")
        self._clear_pending()
        self._last_learned = None
        self._last_answer = None

    def _fire(self, trigger: str, turn: _Turn) -> Decision:
        self._turn = turn
        self._out = _Output()
        self._recognition = None
        self._guessing = False
        before = self._state_before = self.state
        try:
            getattr(self, trigger)()
        except MemoryUnavailableError as exc:
            # The fleet's server is out of reach: the memory refused the change whole, so
            # say so plainly and start again from idle (recognition still works).
            log.warning("cannot change the memory: %s", exc)
            self.reset()
            self._out = _Output()
            self._out.action = "memory_unavailable"
            self._say("memory_unavailable")
        out = self._out
        if out.action not in ("ask_repeat", "ask_repeat_forget"):
            self._doubt = None
        if out.action != "say_again":
            self._last_replies = tuple(out.replies)
        return Decision(
            trigger=trigger,
            state_before=before,
            state=self.state,
            action=out.action,
            replies=tuple(out.replies),
            changes=tuple(out.changes),
            answer=out.answer,
            confidence=out.confidence,
            unknown=out.unknown,
        )

    def _mark_action(self, action: str) -> None:
        self._out.action = action

    def _entered_state(self) -> None:
        self._entered_at = self._turn.now

    # -- guards ---------------------------------------------------------------------------

    @property
    def asked_to_repeat(self) -> bool:
        """The last turn asked the person to say their doubtful words again."""
        return self._doubt is not None

    def misheard_maybe(self) -> bool:
        s = self.settings
        below = s.confirm_name_below if self._turn.name else s.confirm_heard_below
        return self._turn.heard < below

    def names_the_guess(self) -> bool:
        return self._guess is not None and self._turn.name == self._guess

    def repeats_doubt(self) -> bool:
        """The same doubtful words again, right after the robot asked to say them again."""
        return self._doubt is not None and self._doubt == self._doubt_key()

    def _doubt_key(self) -> tuple[str, str | None]:
        parse = self._turn.parse
        return (str(parse.intent) if parse is not None else "", self._turn.name)

    @property
    def _views(self) -> tuple[ObjectView, ...]:
        fusion = self._turn.fusion
        return fusion.views if fusion is not None else ()

    def has_views(self) -> bool:
        return bool(self._views)

    def has_pending_view(self) -> bool:
        return bool(self._pending_views) and self._turn.name is not None

    def several_candidates(self) -> bool:
        fusion = self._turn.fusion
        return fusion is not None and fusion.reason == "several candidates"

    def has_last_learned(self) -> bool:
        return self._last_learned is not None

    def has_last_answer(self) -> bool:
        return self._last_answer is not None

    def asked_for_view(self) -> bool:
        return self._asked_for_view

    def asked_name_back(self) -> bool:
        return self._asked_back

    def wants_more_views(self, now: float | None = None) -> bool:
        more = self._more_for
        now = self._turn.now if now is None else now
        return more is not None and now <= more[1] and more[2] > 0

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

    # -- actions: teaching ----------------------------------------------------------------

    def _learn(self, views: Sequence[ObjectView], label: str) -> tuple[bool, Any]:
        """Learn every view under ``label``; returns (label was new, checkpoint)."""
        was_new = label not in self.memory.labels()
        checkpoint = (
            self.memory.checkpoint(label) if isinstance(self.memory, RevertibleMemory) else None
        )
        learned = []
        for view in views:
            if view.vector is None:
                raise ValueError(f"view {view.source} has no descriptor")
            self.memory.learn_one(view.vector, label)
            learned.append(view.source)
        self._out.changes.append(MemoryChange("learn", label, tuple(learned)))
        self._last_learned = _LastLearned(label, tuple(views), checkpoint, was_new)
        self._last_answer = None
        return was_new, checkpoint

    def _say(self, key: str, **values: Any) -> None:
        if "label" in values and values["label"] is not None:
            values["a_label"] = with_article(values["label"])
        if "guess" in values and values["guess"] is not None:
            values["a_guess"] = with_article(values["guess"])
        self._out.replies.append(self.replies.say(key, **values))

    def learn_views(self) -> None:
        label = self._turn.name
        if label is None:  # a correction without a name cannot reach here; be safe
            self._say("other")
            return
        dropped = self._dropped_pending(label)
        was_new, _ = self._learn(self._views, label)
        self._say("learned_new" if was_new else "learned_more", label=label)
        if dropped is not None:
            self._say("dropped_pending", label=dropped)
        self._clear_pending()
        self._ask_for_side(label, len(self._views))

    def _dropped_pending(self, label: str) -> str | None:
        """What the person moved on from: a name still waiting for its object, or an object
        still waiting for its name ("the other one")."""
        pending = self._pending_parse
        before = self._state_before
        if before == "awaiting_view" and pending is not None and pending.label != label:
            return pending.label or "other one"
        if before in _WAITING and self._pending_views:
            guess = self._guess
            return guess if guess is not None and guess != label else "other one"
        return None

    def _ask_for_side(self, label: str, views: int) -> None:
        """After a single view, ask to see it from another side and take what follows."""
        if views == 1:
            self._say("ask_turn", label=label)
            self._more_for = (label, self._turn.now + self.settings.answer_timeout, MORE_VIEWS)
        else:
            self._more_for = None

    def extra_view_fits(self) -> bool:
        """A silent extra view is taken only if its nearest stored view is of the object just
        taught (a new object shown without words is not "another side"; the k-NN vote is not
        asked, as the object just taught has one view against the others' many)."""
        more = self._more_for
        rec = self._recognise()
        nearest = min(rec.neighbours, key=lambda n: n[1], default=(rec.label, 0.0))[0]
        return more is not None and nearest == more[0]

    def stop_more_views(self) -> None:
        self._more_for = None

    def learn_more_views(self) -> None:
        assert self._more_for is not None
        label, until, left = self._more_for
        self._learn(self._views, label)
        self._more_for = (label, until, left - 1)
        self._say("learned_side", label=label)

    def learn_pending_as_label(self) -> None:
        label = self._turn.name
        assert label is not None  # guarded by has_pending_view
        views = self._pending_views + tuple(
            v for v in self._views if not any(v is p for p in self._pending_views)
        )
        self._learn(views, label)
        key = "confirmed_learned" if self._guess == label else "corrected_learned"
        self._say(key, label=label)
        self._clear_pending()
        self._ask_for_side(label, len(views))

    def learn_guess(self) -> None:
        label = self._guess
        if label is None or not self._pending_views:
            self._say("acknowledged")
            self._clear_pending()
            return
        views = self._pending_views
        self._learn(views, label)
        self._say("confirmed_learned", label=label)
        self._clear_pending()
        self._ask_for_side(label, len(views))

    def relabel_last_learned(self) -> None:
        last = self._last_learned
        new = self._turn.name
        assert last is not None and new is not None
        if new == last.label:
            self._say("acknowledged")
            return
        if self._revert(last):
            self._out.changes.append(MemoryChange("rollback", last.label, old_label=last.label))
            self._learn(last.views, new)
        elif last.was_new:
            self.memory.relabel(last.label, new)
            self._out.changes.append(MemoryChange("relabel", new, old_label=last.label))
            self._last_learned = replace(last, label=new, checkpoint=None)
        else:
            self._learn(last.views, new)
        self._say("corrected_relabel", label=new)

    def rename_named(self) -> None:
        """A rename by name ("call the jar a vase"): both names said, so no view is needed."""
        parse = self._turn.parse
        old, new = (parse.wrong_label, self._turn.name) if parse is not None else (None, None)
        if old is None or new is None or old not in self.memory.labels():
            self._say("rename_unknown", label=old or "that")
            return
        self._clear_pending()
        if new == old:
            self._say("acknowledged")
            return
        self.memory.relabel(old, new)
        self._out.changes.append(MemoryChange("relabel", new, old_label=old))
        if self._last_learned is not None and self._last_learned.label == old:
            self._last_learned = replace(self._last_learned, label=new, checkpoint=None)
        self._last_answer = None
        self._say("renamed", old=old, label=new)

    def learn_answered_as_label(self) -> None:
        assert self._last_answer is not None and self._turn.name is not None
        _, views = self._last_answer
        self._learn(views, self._turn.name)
        self._say("corrected_learned", label=self._turn.name)

    def say_nothing_to_correct(self) -> None:
        self._say("nothing_to_correct")

    def _revert(self, last: _LastLearned) -> bool:
        if last.checkpoint is None or not isinstance(self.memory, RevertibleMemory):
            return False
        try:
            self.memory.rollback(last.checkpoint)
        except ValueError:  # another change came in between: keep it, learn on top
            return False
        self._last_learned = None
        return True

    # -- actions: waiting for the object --------------------------------------------------

    def wait_for_view(self) -> None:
        """Remember what was said and say what is missing; the object may still be shown."""
        if self._turn.parse is not None:
            self._pending_parse = self._turn.parse
            self._pending_heard = self._turn.heard
        self._asked_for_view = False
        parse = self._turn.parse
        named = self._turn.name is not None and parse is not None
        if named and parse is not None and parse.intent in (Intent.TEACH, Intent.CORRECT):
            self._say("wait_view", label=self._turn.name)
            return
        self._say("wait_view_query")

    def ask_which(self) -> None:
        if self._turn.parse is not None:
            self._pending_parse = self._turn.parse
            self._pending_heard = self._turn.heard
        self._asked_for_view = True
        self._say("ask_which")

    def ask_for_view(self) -> None:
        self._asked_for_view = True
        pending = self._pending_parse
        if pending is not None and pending.label is not None:
            self._say("ask_for_named_view", label=pending.label)
        else:
            self._say("ask_for_view")

    def give_up_view(self) -> None:
        self._say("gave_up_view")
        self._clear_pending()

    # -- actions: answering ---------------------------------------------------------------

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
        self._last_learned = None
        self._clear_pending()

    def give_verdict(self) -> None:
        rec = self._recognise()
        asked = self._turn.name
        assert rec.label is not None
        self._record_recognition(rec.label)
        if rec.label == asked:
            self._say("verify_yes", label=rec.label)
        else:
            self._say("verify_no", label=asked, guess=rec.label)
        self._last_answer = (rec.label, self._views[-1:])
        self._last_learned = None
        self._clear_pending()

    def ask_confirm(self) -> None:
        rec = self._recognise()
        assert rec.label is not None
        self._record_recognition(rec.label)
        verifying = self._turn.parse is not None and self._turn.parse.intent is Intent.VERIFY
        self._clear_pending()
        self._guess = rec.label
        self._pending_views = self._views[-1:]
        other = _runner_up(rec)
        if verifying:
            self._say("verify_unsure", guess=rec.label)
        elif other is not None:
            self._say("answer_unsure_two", label=rec.label, guess=other)
        else:
            self._say("answer_unsure", label=rec.label)
        self._last_learned = None

    def ask_heard_right(self) -> None:
        """A teach the recogniser was unsure of: the name becomes a guess to confirm."""
        label = self._turn.name
        self._clear_pending()
        self._guess = label
        self._pending_views = self._views
        self._say("heard_unsure", label=label or "that")
        self._last_learned = None

    def ask_name_back(self) -> None:
        """ "this is my favourite": learn nothing yet, ask whether that is its name."""
        self._clear_pending()
        self._guess = self._turn.name
        self._pending_views = self._views
        self._asked_back = True
        self._say("ask_name_back", label=self._turn.name or "that")
        self._last_learned = None

    def undo_last(self) -> None:
        """ "undo that": take the last teach back without asking for a new name."""
        last = self._last_learned
        assert last is not None
        self._clear_pending()
        if self._revert(last):
            self._out.changes.append(MemoryChange("rollback", last.label, old_label=last.label))
        elif last.was_new:
            self.memory.forget(last.label)
            self._out.changes.append(MemoryChange("forget", last.label))
        else:
            self._say("cannot_undo", label=last.label)
            return
        self._last_learned = None
        self._more_for = None
        self._say("undone", label=last.label)

    def say_nothing_to_undo(self) -> None:
        self._clear_pending()
        self._say("nothing_to_undo")

    def ask_heard_pending(self) -> None:
        """Doubtful words naming the waiting object something else: ask that back too."""
        self._guess = self._turn.name
        self._say("heard_unsure", label=self._turn.name or "that")

    def ask_repeat_forget(self) -> None:
        self._doubt = self._doubt_key()
        self._say("forget_unsure", label=self._turn.name or "that")

    def ask_repeat(self) -> None:
        """Doubtful words that would change the memory: say them again to go ahead."""
        self._doubt = self._doubt_key()
        self._say("heard_unsure_again")

    def ask_label_unknown(self) -> None:
        rec = self._recognise()
        self._record_recognition(None)
        self._clear_pending()
        self._pending_views = self._views[-1:]
        self._say("empty_memory" if rec.label is None else "unknown")
        self._last_learned = None

    def ask_label(self) -> None:
        self._guess = None
        self._say("ask_label")

    def ask_label_unfinished(self) -> None:
        """The views wait for the name the person did not finish saying."""
        self._clear_pending()
        self._guess = None
        self._pending_views = self._views
        self._last_learned = None
        self._say("ask_label_unfinished")

    def ask_label_again(self) -> None:
        self._say("ask_label")

    def undo_and_ask_label(self) -> None:
        last = self._last_learned
        assert last is not None
        if self._revert(last):
            self._out.changes.append(MemoryChange("rollback", last.label, old_label=last.label))
        self._last_learned = None
        self._clear_pending()
        self._pending_views = last.views
        self._say("ask_label")

    def ask_label_for_answer(self) -> None:
        assert self._last_answer is not None
        _, views = self._last_answer
        self._last_answer = None
        self._clear_pending()
        self._pending_views = views
        self._say("ask_label")

    def acknowledge(self) -> None:
        self._say("acknowledged")

    def drop_name_asked_back(self) -> None:
        self._say("name_not_taken")
        self._clear_pending()

    def drop_pending(self) -> None:
        self._say("denied_nothing")
        self._clear_pending()

    def say_again(self) -> None:
        if self._last_replies:
            self._out.replies.extend(self._last_replies)
        else:
            self._say("ask_label")

    def stop_waiting(self) -> None:
        self._say("stopped_waiting")
        self._clear_pending()

    def forget_pending(self) -> None:
        self._clear_pending()

    # -- actions: memory housekeeping and chatter -----------------------------------------

    def forget_label(self) -> None:
        label = self._turn.name
        self._clear_pending()
        if label is None or label not in self.memory.labels():
            self._say("forget_unknown", label=label or "that")
            return
        self.memory.forget(label)
        self._out.changes.append(MemoryChange("forget", label))
        self._last_learned = None
        self._last_answer = None
        self._say("forgot", label=label)

    def list_labels(self) -> None:
        labels = sorted(self.memory.labels())
        if not labels:
            self._say("list_empty")
        elif len(labels) == 1:
            self._say("list_one", labels=labels[0], count=1)
        else:
            text = ", ".join(labels[:-1]) + " and " + labels[-1]
            self._say("list_some", labels=text, count=len(labels))

    def chat(self) -> None:
        parse = self._turn.parse
        kind = parse.kind if parse is not None else None
        if kind in ("greeting", "thanks", "goodbye", "praise", "how_are_you", "help"):
            self._say(kind)
        elif self.state == "awaiting_view" or parse is None or parse.surprising is not None:
            self._say("chatter")  # small talk while waiting, or talk shaped like a teach
        else:
            self._say("other")

    def _clear_pending(self) -> None:
        self._asked_back = False
        self._pending_parse = None
        self._pending_heard = 1.0
        self._pending_views = ()
        self._guess = None
        self._asked_for_view = False


def mermaid_diagram(title: str = "teachbot dialogue") -> str:
    """The state diagram drawn by transitions' Mermaid backend from :data:`TRANSITIONS`."""
    from transitions.extensions import GraphMachine

    class _Model:
        pass

    model = _Model()
    machine = GraphMachine(
        model=model,
        states=STATES,
        initial="idle",
        auto_transitions=False,
        graph_engine="mermaid",
        show_conditions=True,
        title=title,
    )
    for trigger, sources, dest, guards, _ in TRANSITIONS:
        machine.add_transition(
            trigger,
            list[Any](sources),
            dest,
            conditions=[g for g in guards if not g.startswith("!")],
            unless=[g[1:] for g in guards if g.startswith("!")],
        )
    return str(model.get_graph().draw(None))  # type: ignore[attr-defined]
