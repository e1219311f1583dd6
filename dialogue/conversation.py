"""The dialogue state machine's model: guards and actions behind the one table.

The table, the states and the choice of trigger are data in :mod:`teachbot.dialogue.machine`;
the turn-taker (:mod:`teachbot.dialogue.turns`) pairs words with gestures and fires one trigger
per turn here. Guards are named methods; actions are named methods that talk to the object
memory and choose replies; what waits for the person is one :class:`Pending` record.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import replace
from functools import partial
from typing import Any

from teachbot.dialogue.answering import Answering
from teachbot.dialogue.config import DialogueConfig
from teachbot.dialogue.fusion import Fusion, Mode
from teachbot.dialogue.machine import (
    _WAITING,
    IDLE,
    STATES,
    TRANSITIONS,
    State,
    choose_trigger,
    mermaid_diagram,
)
from teachbot.dialogue.mixups import MixUps
from teachbot.dialogue.records import (
    Decision,
    DialogueMemory,
    LastLearned,
    MemoryChange,
    Output,
    Pending,
    RevertibleMemory,
    TurnContext,
)
from teachbot.dialogue.renames import Renames
from teachbot.dialogue.replies import Replies, Reply, with_article
from teachbot.dialogue.sides import Sides
from teachbot.dialogue.understanding import Intent, Parse, UtteranceParser
from teachbot.dialogue.waiting import Waiting
from teachbot.memory.base import MemoryInputError, Recognition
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
    "State",
    "mermaid_diagram",
    "with_article",
]

#: The conversation's thresholds and timeouts are the dialogue config record's fields (one
#: record for the conversation and the config file's ``dialogue`` section).

DialogueSettings = DialogueConfig
#: Seconds after a teach or rename that "undo that" still takes it back (a person says it
#: right after; minutes later it is about something else, docs/dialogue.md).
UNDO_WITHIN = 120.0


class Conversation(Answering, MixUps, Renames, Sides, Waiting):
    """The machine's model: dialogue context, guards and actions."""

    state: State  # set by transitions

    def __init__(
        self,
        memory: DialogueMemory,
        replies: Replies,
        parser: UtteranceParser,
        settings: DialogueSettings | None = None,
        distance: str = "euclidean",
    ) -> None:
        """``distance``: the memory's metric (``teachbot.memory.distances``), used to tell
        which of several objects shown in one teach a view is nearest."""
        from transitions import Machine

        self.memory = memory
        self.distance = distance
        self.parser = parser
        self.replies = replies
        self.settings = settings or DialogueSettings()
        self._turn = TurnContext()
        self._pending = Pending()
        self._out = Output()
        self._entered_at = 0.0
        self._last_learned: LastLearned | None = None
        self._last_rename: tuple[str, str] | None = None  # (old, new): what "undo" takes back
        self._last_forgot: str | None = None  # "undo" cannot bring it back: the robot says so
        self._changed_at = 0.0  # session time of the last teach or rename (for "undo")
        self._last_answer: tuple[str, tuple[ObjectView, ...]] | None = None
        self._recent: list[str] = []  # names lately taught or answered (mix-ups)
        self._recognition: Recognition | None = None
        self._guessing = False
        self._doubt: tuple[str, str | None] | None = None
        self._last_replies: tuple[Reply, ...] = ()  # what "pardon?" hears again
        self._state_before: State = IDLE
        self._more_for: tuple[str, float, int] | None = None  # label, until, views left
        self._side_asked = False
        self._moved_on = False  # another object shown, words not acted on, since the change
        self.machine = Machine(
            model=self,
            states=State,
            initial=IDLE,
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
        trigger, name = choose_trigger(parse, fusion, self.state, self.parser)
        self._side_asked = self.wants_more_views(now)  # "another side?" was the last question
        if trigger not in ("other", "surprising"):
            self._more_for = None  # the person moved on from the object just taught
        return self._fire(trigger, TurnContext(parse, fusion, name, now, heard))

    def more_views(self, views: Sequence[ObjectView], now: float) -> Decision | None:
        """A gesture without words right after a single-view teach: another side of it."""
        if self.state != "idle" or not views or not self.wants_more_views(now):
            return None
        return self._fire(
            "extra_view", TurnContext(None, Fusion(Mode.TEACH, tuple(views)), None, now)
        )

    def resume_with_views(self, views: Sequence[ObjectView], now: float) -> Decision | None:
        """A gesture arrived while waiting for one: finish the pending teach or query."""
        if self.state != "awaiting_view" or self._pending.parse is None or not views:
            return None
        parse = self._pending.parse
        mode = {
            Intent.TEACH: Mode.TEACH,
            Intent.CORRECT: Mode.TEACH,
            Intent.QUERY: Mode.QUERY,
            Intent.VERIFY: Mode.VERIFY,
        }[parse.intent]
        # "and this is a deodorant" while the lotion was being turned: a view that looks like
        # the object just taught may be its other side, so the robot asks
        last = self._last_learned
        side = (
            last.label
            if mode is Mode.TEACH
            and last is not None
            and last.label != parse.label
            and self.resembles(views, last.label)
            else None
        )
        fusion = Fusion(mode, tuple(views), reason="gesture after the words", side_of=side)
        trigger = "teach" if mode is Mode.TEACH else str(parse.intent)
        return self._fire(
            trigger, TurnContext(parse, fusion, parse.label, now, self._pending.heard)
        )

    def tick(self, now: float) -> Decision | None:
        """Fire ``timeout`` when the current state has waited too long; never blocks."""
        if not self.times_out(now):
            return None
        return self._fire("timeout", TurnContext(now=now))

    def times_out(self, now: float) -> bool:
        """Whether :meth:`tick` at ``now`` fires ``timeout``."""
        if self.state == "idle":
            return False
        view = self.state == "awaiting_view"
        limit = self.settings.view_timeout if view else self.settings.answer_timeout
        return now - self._entered_at >= limit

    def reset(self) -> None:
        """Back to idle with no context (a new session, same memory)."""
        self.machine.set_state(IDLE)
        self._clear_pending()
        self._last_learned = None
        self._last_answer = None
        self._recent.clear()

    def _fire(self, trigger: str, turn: TurnContext) -> Decision:
        self._turn = turn
        self._out = Output()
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
            self._out = Output()
            self._out.action = "memory_unavailable"
            self._say("memory_unavailable")
        except MemoryInputError as exc:
            # The memory refused the change (opened read-only, a full disk, a name it cannot
            # store): nothing was changed; say why and start again from idle.
            log.warning("the memory refused a change: %s", exc)
            self.reset()
            self._out = Output()
            self._out.action = "memory_refused"
            self._say("memory_refused", problem=str(exc))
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
        return self._pending.guess is not None and self._turn.name == self._pending.guess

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
        return bool(self._pending.views) and self._turn.name is not None

    def several_candidates(self) -> bool:
        fusion = self._turn.fusion
        return fusion is not None and fusion.reason == "several candidates"

    def has_last_learned(self) -> bool:
        return self._last_learned is not None

    def has_last_change(self) -> bool:
        """A teach or a rename "undo" can take back (the last change made, not long ago)."""
        if self._turn.now - self._changed_at > UNDO_WITHIN:
            return False
        return self._last_rename is not None or self._last_learned is not None

    def drop_last_change(self) -> None:
        """Nothing before is a change "undo that" or "no, it's a pear" may act on: after a
        forget, or a change made outside the conversation (the gallery's Rename or Forget,
        another robot; undo had taken back an older teach and left the gallery's merge)."""
        self._last_learned = None
        self._last_rename = None
        self._last_answer = None

    def moved_on(self) -> bool:
        """Since the last change, another object was shown with words the robot could not
        act on ("um first aid tape this one"): "undo that" may mean that one, so ask."""
        return self._moved_on

    def asked_undo(self) -> bool:
        return self._pending.undo

    def has_last_answer(self) -> bool:
        return self._last_answer is not None

    def corrects_last_learned(self) -> bool:
        """ "no, it's a phone" is about the object just taught: said within
        ``answer_timeout`` of the teach, with nothing shown or that object shown (another
        object shown is named, not the last one renamed)."""
        last = self._last_learned
        if last is None or self._turn.now - last.at > self.settings.answer_timeout:
            return False
        return not self._views or self.alike(self._views, last.views)

    def corrects_last_answer(self) -> bool:
        """ "no, it's a cup" about the object just answered, as for a teach."""
        answer = self._last_answer
        if answer is None:
            return False
        return not self._views or self.alike(self._views, answer[1])

    def asked_for_view(self) -> bool:
        return self._pending.asked_for_view

    def asked_name_back(self) -> bool:
        return self._pending.asked_back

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
        self._involved(label)
        self._last_learned = LastLearned(label, tuple(views), checkpoint, was_new, self._turn.now)
        self._changed_at = self._turn.now
        self._last_rename = None
        self._moved_on = False
        self._last_answer = None
        return was_new, checkpoint

    def _say(self, key: str, **values: Any) -> None:
        if values.get("label") is not None and values.get("a_label") is None:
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
        pending = self._pending.parse
        before = self._state_before
        if before == "awaiting_view" and pending is not None and pending.label != label:
            return pending.label or "other one"
        if before in _WAITING and self._pending.views:
            guess = self._pending.guess
            return guess if guess is not None and guess != label else "other one"
        return None

    def learn_pending_as_label(self) -> None:
        label = self._turn.name
        assert label is not None  # guarded by has_pending_view
        pending = self._pending.views
        shown = tuple(v for v in self._views if not any(v is p for p in pending))
        shown = shown or self._pending.since
        if shown and not self.alike(shown, pending):
            # the answer came with another object: the name is that one's, the one the
            # robot asked about is left ("What is this?" ... [shows a new one] "a stapler")
            was_new, _ = self._learn(shown, label)
            self._say("learned_new" if was_new else "learned_more", label=label)
            self._say("dropped_pending", label="other one")
            self._clear_pending()
            self._ask_for_side(label, len(shown))
            return
        views = pending + shown
        self._learn(views, label)
        key = "confirmed_learned" if self._pending.guess == label else "corrected_learned"
        self._say(key, label=label)
        self._clear_pending()
        self._ask_for_side(label, len(views))

    def learn_guess(self) -> None:
        label = self._pending.guess
        if label is None or not self._pending.views:
            self._say("acknowledged")
            self._clear_pending()
            return
        if self._pending.known and label not in self.memory.labels():
            # forgotten meanwhile (the gallery's Forget, another robot): no yes brings it back
            self._clear_pending()
            self._say("guess_gone", label=label)
            return
        views = self._pending.views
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
        if self._swapped(last.label, new):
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

    def learn_answered_as_label(self) -> None:
        assert self._last_answer is not None and self._turn.name is not None
        answered, views = self._last_answer
        if self._swapped(answered, self._turn.name):
            return
        self._learn(views, self._turn.name)
        self._say("corrected_learned", label=self._turn.name)

    def say_nothing_to_correct(self) -> None:
        self._say("nothing_to_correct")

    def _revert(self, last: LastLearned) -> bool:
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
        self._keep_earlier()
        if self._turn.parse is not None:
            self._pending = replace(self._pending, parse=self._turn.parse, heard=self._turn.heard)
        self._pending = replace(self._pending, asked_for_view=False)
        parse = self._turn.parse
        named = self._turn.name is not None and parse is not None
        if named and parse is not None and parse.intent in (Intent.TEACH, Intent.CORRECT):
            self._say("wait_view", label=self._turn.name)
            return
        self._say("wait_view_query")

    def ask_which(self) -> None:
        if self._turn.parse is not None:
            self._pending = replace(self._pending, parse=self._turn.parse, heard=self._turn.heard)
        self._pending = replace(self._pending, asked_for_view=True)
        self._say("ask_which")

    def ask_for_view(self) -> None:
        self._pending = replace(self._pending, asked_for_view=True)
        pending = self._pending.parse
        if pending is not None and pending.label is not None:
            self._say("ask_for_named_view", label=pending.label)
        else:
            self._say("ask_for_view")

    def give_up_view(self) -> None:
        self._say("gave_up_view")
        self._clear_pending()

    # -- actions: answering ---------------------------------------------------------------

    def ask_heard_right(self) -> None:
        """A teach the recogniser was unsure of: the name becomes a guess to confirm."""
        label = self._turn.name
        self._pending = Pending(guess=label, views=self._views)
        self._say("heard_unsure", label=label or "that")
        self._last_learned = None

    def ask_name_back(self) -> None:
        """ "this is my favourite": learn nothing yet, ask whether that is its name."""
        self._pending = Pending(guess=self._turn.name, views=self._views, asked_back=True)
        self._say("ask_name_back", label=self._turn.name or "that")
        self._last_learned = None

    def undo_last(self) -> None:
        """ "undo that": take the last change back (a rename, or a teach, without asking for
        a new name)."""
        self._clear_pending()
        self._moved_on = False
        if self._last_rename is not None:
            old, new = self._last_rename
            self._last_rename = None
            if new in self.memory.labels() and old not in self.memory.labels():
                self.memory.relabel(new, old)
                self._out.changes.append(MemoryChange("relabel", old, old_label=new))
                self._last_learned = None  # one step back, as for a teach
                self._say("undone_rename", old=new, label=old)
            else:
                self._say("cannot_undo", label=new)
            return
        last = self._last_learned
        if last is None:  # guarded by has_last_change
            raise RuntimeError("undo_last with nothing to undo")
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
        kept = last.label in self.memory.labels()  # a side taken back: the object stays
        self._say("undone_views" if kept else "undone", label=last.label)

    def ask_undo(self) -> None:
        """ "Shall I take back the yoyo?": yes undoes it, no keeps it."""
        last = self._last_rename[1] if self._last_rename is not None else None
        label = last or (self._last_learned.label if self._last_learned is not None else "that")
        self._pending = Pending(undo=True)
        self._say("ask_undo", label=label)

    def keep_last(self) -> None:
        self._moved_on = False
        self._clear_pending()
        self._say("kept_last")

    def say_nothing_to_undo(self) -> None:
        self._clear_pending()
        if self._last_forgot is not None:
            self._say("cannot_undo_forget", label=self._last_forgot)
            return
        self._say("nothing_to_undo")

    def ask_heard_pending(self) -> None:
        """Doubtful words naming the waiting object something else: ask that back too, as a
        yes/no question of its own (yes learns it, no asks for the name)."""
        name = self._turn.name
        self._pending = replace(self._pending, guess=name, asked_back=False, side_of=None)
        self._say("heard_unsure", label=self._turn.name or "that")

    def ask_repeat_forget(self) -> None:
        self._doubt = self._doubt_key()
        self._say("forget_unsure", label=self._turn.name or "that")

    def ask_repeat(self) -> None:
        """Doubtful words that would change the memory: say them again to go ahead."""
        self._doubt = self._doubt_key()
        self._say("heard_unsure_again")

    def ask_label(self) -> None:
        self._pending = replace(self._pending, guess=None)
        self._say("ask_label")

    def ask_label_unfinished(self) -> None:
        """The views wait for the name the person did not finish saying."""
        self._pending = Pending(guess=None, views=self._views)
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
        self._pending = Pending(views=last.views)
        self._say("ask_label")

    def ask_label_for_answer(self) -> None:
        assert self._last_answer is not None
        _, views = self._last_answer
        self._last_answer = None
        self._pending = Pending(views=views)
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
        self.drop_last_change()
        self._last_forgot = label
        self._say("forgot", label=label)

    def list_labels(self) -> None:
        labels = sorted(self.memory.labels())
        asked = self._turn.parse.label if self._turn.parse is not None else None
        if asked is not None:  # "do you know the mug?", "where is the mug?"
            where = self._turn.parse is not None and self._turn.parse.kind == "where"
            lexicon = self.parser.lexicon
            words = asked.split()
            singular = " ".join([*words[:-1], lexicon.singular(words[-1])]) if lexicon else asked
            found = next((label for label in labels if label in (asked, singular)), None)
            known = "known" if found is not None else "unknown"
            self._say(f"list_{known}_where" if where else f"list_{known}", label=found or asked)
        elif not labels:
            self._say("list_empty")
        elif len(labels) == 1:
            self._say("list_one", labels=labels[0], count=1)
        else:
            text = ", ".join(labels[:-1]) + " and " + labels[-1]
            self._say("list_some", labels=text, count=len(labels))

    def chat(self) -> None:
        parse = self._turn.parse
        if self.state in (State.AWAITING_CONFIRMATION, State.AWAITING_LABEL) and self._views:
            self._pending = replace(self._pending, since=self._views)
        last = self._last_learned
        if self._views and last is not None and not self.alike(self._views, last.views):
            self._moved_on = True
        kind = parse.kind if parse is not None else None
        if kind in ("greeting", "thanks", "goodbye", "praise", "how_are_you", "help", "negated"):
            self._say(kind)
        elif (
            self.state == "awaiting_view"
            or parse is None
            or parse.surprising is not None
            or kind == "aside"  # "..., honey, we have to go": not for the robot
        ):
            self._say("chatter")  # small talk while waiting, or talk shaped like a teach
        else:
            self._say("other")

    def _clear_pending(self) -> None:
        self._pending = Pending()
