"""Taking turns: which words claim which gesture, written once for every front end.

The agent hands every utterance (with its parse and how sure the recogniser was) and every
detector report here, with their session times; :class:`TurnTaker` pairs them and fires the
conversation. The rule (docs/dialogue.md draws it on a timeline):

1. An utterance claims the gestures inside its window ``[start - before, end + after]`` that
   no earlier utterance claimed. Every utterance closes the floor: the gestures in its window
   are spent by it, used or not, so a teach the robot did not understand never hands its
   views to the next teach.
2. A gesture while the robot waits to be shown something finishes that teach or question
   when no words claim it: words starting within ``before`` seconds of it (or while the
   person is speaking, longer) that name another object or ask about it take it, and the
   wait is dropped ("this is a kettle" - [a lamp] - "this is a lamp": the lamp); other
   words, another gesture, or nobody speaking leave it to the wait.
3. A gesture made silently right after a one-view teach of X (the robot asked for another
   side) is held as a candidate side of X. Words naming X or asking about it claim it; words
   that need no object make it X's side if it looks like X (else they spend it), and so does
   the claim horizon passing with no words if X is its nearest object. Words naming a new
   object Y take only Y's own later gestures, and when it is Y's only view the robot asks
   ("Is this still the X?") instead of guessing.
4. Words naming an object take the views of one object: when gestures of several objects fall in
   one teach's window (the mug put down, the apple picked up, "and this is an apple"), the
   gesture nearest the words decides, and a view nearer another object than to it (one the
   memory knows, or the one whose name the robot is asking about) or unlike it (beyond the
   open-set threshold) is not taught under the name.
5. A gesture no utterance claimed expires when it leaves every later utterance's window; it is
   never attached to a later teach it was not shown with.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

from teachbot.dialogue.conversation import Conversation
from teachbot.dialogue.fusion import Fusion, GestureWindow, Mode, fuse
from teachbot.dialogue.hearing import NAME_WEIGHTS, rehear
from teachbot.dialogue.machine import CONFIRMATION, IDLE, LABEL, VIEW
from teachbot.dialogue.records import Decision
from teachbot.dialogue.understanding import Intent, Parse
from teachbot.perception.events import Interaction, ObjectView, Utterance

log = logging.getLogger(__name__)

__all__ = ["CLAIM_HORIZON_SPEAKING", "Describe", "TurnOutcome", "TurnTaker"]

#: Views -> (the views with descriptors, one message per view that could not be described).
Describe = Callable[[Sequence[ObjectView]], tuple[tuple[ObjectView, ...], tuple[str, ...]]]

#: Seconds a gesture made while the person was speaking waits for their words (the window
#: before an utterance's start plus a long utterance).
CLAIM_HORIZON_SPEAKING = 10.0
#: Reports older than this (seconds, beyond the window) are dropped.
_KEEP = 30.0
_OBJECT_INTENTS = (Intent.TEACH, Intent.CORRECT, Intent.QUERY, Intent.VERIFY)
#: Intents that change memory: a trained reading of them below the doubt line is asked.
_CHANGES = (Intent.TEACH, Intent.CORRECT, Intent.FORGET)
#: A trained parser's reading this likely (of words it did not take) is asked about.
_ASK_FROM = 0.3
#: Words beside an object name that still make it a bare name ("oh, banana!").
_BARE_EXTRA = 2


@dataclass(frozen=True)
class TurnOutcome:
    """What one event did in the dialogue."""

    decisions: tuple[Decision, ...] = ()
    """The machine's steps, in order (a timeout, a settled gesture, then the turn itself)."""
    fusion: Fusion | None = None
    """What the utterance's words and gestures were taken to mean (utterances only)."""
    errors: tuple[str, ...] = ()
    """Views that could not be described (a missing file); the dialogue goes on."""
    parse: Parse | None = None
    """What the words were taken to mean (re-ranked to a more plausible name the recogniser
    also heard, when there was one: ``dialogue.hearing.rehear``)."""


@dataclass
class _Held:
    """A gesture waiting for words that may claim it."""

    gesture: Interaction
    side_of: str | None
    """The object just taught that it may be another side of."""
    speaking: bool
    """Made while the person spoke: their words get the first claim."""
    waited: bool = False
    """Made while the robot waited to be shown something (rule 2): words starting within
    the window's ``before`` may still claim it."""


@dataclass
class _Steps:
    decisions: list[Decision] = field(default_factory=list)
    errors: list[str] = field(default_factory=list)

    def add(self, decision: Decision | None) -> None:
        if decision is not None:
            self.decisions.append(decision)


class TurnTaker:
    """Pairs words with gestures over time and hands each turn to the conversation."""

    def __init__(
        self, conversation: Conversation, window: GestureWindow, describe: Describe
    ) -> None:
        self.conversation = conversation
        self.window = window
        self._describe = describe
        self._interactions: list[Interaction] = []
        self._held: list[_Held] = []

    @property
    def holding(self) -> bool:
        """A gesture waits for words that may claim it."""
        return bool(self._held)

    @property
    def horizon(self) -> float:
        """Seconds a silent gesture waits for words: after it, no utterance can claim it."""
        return self.window.before + self.window.after

    # -- events ---------------------------------------------------------------------------

    def hear(self, utterance: Utterance, parse: Parse) -> TurnOutcome:
        """One utterance: pair it with the gestures around it, and take the turn."""
        c = self.conversation
        steps = _Steps()
        self._expire(utterance.start, steps)
        self._timeouts(utterance.start, steps)
        for held in [h for h in self._held if not self._claims(utterance, h.gesture)]:
            self._settle(held, utterance.start, steps)
        # How sure the robot is of the words (their confidences, the name's plausibility; a
        # more plausible name from the recogniser's beam is taken, but only to be asked).
        # an answer to the robot's own question ("no, it's a fork"; "What is it?" - "a fork")
        # is held to round 5's rule (confidence x prior): the repair takes one turn
        repair = c.state == LABEL or (c.state == CONFIRMATION and parse.intent is Intent.CORRECT)
        heard = rehear(utterance, parse, c.parser, None if repair else NAME_WEIGHTS)
        parse, score = heard.parse, heard.score
        likely = self._likely_reading(parse, utterance)
        if likely is not None:
            # a trained reading of words no template took is a guess, always asked ("Sorry,
            # was that a ...?"); a bare name is as sure as the words were heard
            score = score if likely.source != "trained" else 0.0
            parse = likely
        if parse.source == "trained" and parse.intent in _CHANGES:
            # a reading no template made changes memory only if the person confirms it when
            # the trained parser is unsure (below dialogue.confirm_name_below: "Was that ...?")
            score = min(score, parse.confidence)
        if parse.intent is Intent.LIST and parse.label and self._shown(utterance):
            # "do you know the mug?" with an object held up asks about that object
            parse = replace(parse, intent=Intent.VERIFY, kind=None)
        # Talk shaped like a teach ("this is my favourite", "this is a ...") looks for the
        # object a teach would, so the robot can ask back about it or ask for its name.
        shaped = parse.surprising is not None or parse.kind == "unfinished"
        intent = Intent.TEACH if shaped else parse.intent
        waiting = c.state in (LABEL, CONFIRMATION)
        answers = waiting and parse.kind != "aside"  # "..., honey, ...": for someone else
        if intent is Intent.OTHER and answers and c.parser.parse_name(parse.text) is not None:
            intent = Intent.TEACH  # a bare name answering the robot: what is shown with it
        name = parse.label if intent is Intent.TEACH and not shaped else None
        if intent not in _OBJECT_INTENTS:  # words that need no object: the wait has it first
            for held in [h for h in self._held if h.waited and self._claims(utterance, h.gesture)]:
                self._settle(held, utterance.start, steps)
        sides = [
            h for h in self._held if h.side_of is not None and self._claims(utterance, h.gesture)
        ]
        side_of = None
        handed = False  # the words handed over a side ("here you go"): that is their reply
        if sides and intent not in _OBJECT_INTENTS:
            for held in sides:  # "there you go" while turning it: the side asked for, if it
                # looks like it; chatter over something else spends it (rule 1)
                if c.resembles(self._views(held.gesture.views, steps), held.side_of):
                    before = len(steps.decisions)
                    self._settle(held, utterance.start, steps)
                    handed = handed or any(d.changes for d in steps.decisions[before:])
        elif sides and name is not None and any(h.side_of != name for h in sides):
            side_of = self._sort_sides(utterance, sides, steps)
        now = max(utterance.end, utterance.start)
        fusion = fuse(intent, self._interactions, utterance.start, utterance.end, self.window)
        if side_of is not None:
            fusion = replace(fusion, side_of=side_of)
        elif name is not None and fusion.mode is Mode.TEACH:
            fusion = self._one_object(fusion, name, utterance, steps)
        fusion = self._described(fusion, steps)
        if not (handed and intent is Intent.OTHER):  # not "Thanks. I'm not sure what you mean."
            steps.add(c.handle(parse, fusion, now, score))
        self._close_floor(utterance, fusion, now, steps)
        return TurnOutcome(tuple(steps.decisions), fusion, tuple(steps.errors), parse)

    def see(self, interaction: Interaction, speaking: bool = False) -> TurnOutcome:
        """One detector report (its views described or left to be described when used).

        ``speaking``: the person is talking (voice activity): the words that follow get the
        first claim on this gesture; what they leave is used when they have been heard."""
        c = self.conversation
        steps = _Steps()
        self._expire(interaction.time, steps)
        self._timeouts(interaction.time, steps)
        keep = interaction.time - self.window.before - _KEEP
        self._interactions = [i for i in self._interactions if i.time >= keep]
        self._interactions.append(interaction)
        gesture = interaction.is_gesture and bool(interaction.views)
        if gesture:  # another gesture: the one held before was what the robot waited for
            for held in [h for h in self._held if h.waited]:
                self._settle(held, interaction.time, steps)
        side = c.wants_views_of(interaction.time) if gesture else None
        if gesture and (speaking or side is not None):
            self._held.append(_Held(interaction, side, speaking))
        elif gesture and c.state == VIEW:
            self._held.append(_Held(interaction, None, speaking, waited=True))
        elif c.state == VIEW:
            views = self._views(_selected_views(interaction), steps)
            if views:
                resumed = c.resume_with_views(views, interaction.time)
                if resumed is not None:
                    steps.add(resumed)
                    self._drop(interaction)
        return TurnOutcome(tuple(steps.decisions), errors=tuple(steps.errors))

    def tick(self, now: float) -> TurnOutcome:
        """Let time pass: timeouts that are due, and gestures no words can claim any more."""
        steps = _Steps()
        self._expire(now, steps)
        self._timeouts(now, steps)
        return TurnOutcome(tuple(steps.decisions), errors=tuple(steps.errors))

    def quiet_at(self) -> float:
        """When no words can claim any of the gestures held now (they are settled then)."""
        return max((self._until(h) for h in self._held), default=0.0)

    def reset(self) -> None:
        """Forget the gestures (a new person, a new session)."""
        self._interactions.clear()
        self._held.clear()

    # -- the rule's pieces ----------------------------------------------------------------

    def _shown(self, utterance: Utterance) -> bool:
        """Whether an object is pointed at or held up with these words."""
        return any(i.is_gesture and i.views for i in self._inside(utterance))

    def _likely_reading(self, parse: Parse, utterance: Utterance) -> Parse | None:
        """Words nobody understood for sure, with an object shown: their likely reading, to be
        asked about instead of "I'm not sure what you mean": an object's bare name
        ("banana"), or the trained parser's most likely reading if it teaches a name. None:
        no such reading. With nothing shown the words stay chatter and no question is asked;
        a name the lexicon judged no object's ("this yellow thing...": ``surprising``) is
        asked back as it is, never taken as a reading."""
        if (
            parse.intent is not Intent.OTHER
            or parse.rejected
            or parse.surprising is not None
            or self.conversation.state != IDLE  # an answer to the robot's question is its own
        ):
            return None
        if not self._shown(utterance):
            return None
        bare = self.conversation.parser.parse_name(parse.text)  # "banana!" over a banana
        if bare is not None and len(parse.text.split()) <= len(bare.split()) + _BARE_EXTRA:
            return replace(parse, intent=Intent.TEACH, label=bare, source="grammar")
        if not parse.alternatives:
            return None
        intent, label, p = parse.alternatives[0]
        if intent != Intent.TEACH or not label or p < _ASK_FROM:
            return None
        return replace(parse, intent=Intent.TEACH, label=label, confidence=p)

    def _claims(self, utterance: Utterance, gesture: Interaction) -> bool:
        return self.window.contains(gesture.time, utterance.start, utterance.end)

    def _inside(self, utterance: Utterance) -> list[Interaction]:
        return [i for i in self._interactions if self._claims(utterance, i)]

    def _close_floor(self, utterance: Utterance, fusion: Fusion, now: float, steps: _Steps) -> None:
        """Rule 1: the gestures in the utterance's window are spent; while the robot now waits
        to be shown something, those the words did not use are what it waits for."""
        used = fusion.views
        unused: list[Interaction] = []
        for i in self._inside(utterance):
            if any(v is u for v in i.views for u in used):
                self._drop(i)
            elif i.is_gesture and i.views:
                unused.append(i)
        # scene reports the turn used (a single candidate) are spent too
        self._interactions = [
            i for i in self._interactions if not any(v is u for v in i.views for u in used)
        ]
        if unused and self.conversation.state == VIEW:
            views = self._views([v for i in unused for v in i.views], steps)
            resumed = self.conversation.resume_with_views(views, now) if views else None
            steps.add(resumed)
        for i in unused:
            self._drop(i)

    def _sort_sides(self, utterance: Utterance, sides: list[_Held], steps: _Steps) -> str | None:
        """Words name a new object while gestures wait as sides of the one before (rule 3):
        a view that looks like the old object is its side, the others are the new one's; when
        every view in the window looks like the old object, the robot cannot tell: the name
        of the old object is returned, and the robot asks."""
        c = self.conversation
        old = [h for h in sides if c.resembles(self._views(h.gesture.views, steps), h.side_of)]
        for held in sides:
            if held not in old:
                self._held = [h for h in self._held if h is not held]  # the new object's
        others = [
            i
            for i in self._inside(utterance)
            if i.is_gesture and i.views and not any(h.gesture is i for h in old)
        ]
        if old and not others:
            return old[-1].side_of
        for held in old:
            self._settle(held, utterance.start, steps)
        return None

    def _one_object(self, fusion: Fusion, name: str, utterance: Utterance, steps: _Steps) -> Fusion:
        """One object per teach (rule 4): of the gestures in a teach's window, those whose
        views are nearer another object than to the gesture nearest the words are not the
        object named (they are spent, untaught)."""
        gestures = sorted(
            (i for i in self._inside(utterance) if i.is_gesture and i.views), key=lambda i: i.time
        )
        if len(gestures) < 2:
            return fusion
        c = self.conversation
        described = [self._views(g.views, steps) for g in gestures]
        if any(len(d) != len(g.views) for d, g in zip(described, gestures, strict=True)):
            return fusion  # a view that cannot be described: leave the choice to the turn
        words = (utterance.start, max(utterance.start, utterance.end))
        nearest = min(
            range(len(gestures)), key=lambda k: (_gap(gestures[k].time, words), -gestures[k].time)
        )
        anchor = described[nearest]
        views: list[ObjectView] = []
        for k, group in enumerate(described):
            other = None if k == nearest else c.other_object(group, name, anchor)
            if other is None and k != nearest and not c.alike(group, anchor):
                other = "another object"  # unlike the nearest: a second object, unknown yet
            if other is None:
                views.extend(group)
            else:
                log.info("a view of %s is not taught as %s", other, name)
        return replace(fusion, views=tuple(views))

    def _timeouts(self, now: float, steps: _Steps) -> None:
        """The conversation's timeouts that are due; a view held for the wait goes to it
        first (shown just before the robot would have given up on it)."""
        if self.conversation.times_out(now):
            for held in [h for h in self._held if h.waited]:
                self._settle(held, now, steps)
        steps.add(self.conversation.tick(now))

    def _expire(self, now: float, steps: _Steps) -> None:
        for held in sorted(self._held, key=self._until):
            if now >= self._until(held):
                self._settle(held, self._until(held), steps)

    def _until(self, held: _Held) -> float:
        if held.speaking:
            return held.gesture.time + CLAIM_HORIZON_SPEAKING
        if held.waited:  # no words starting later can claim it
            return held.gesture.time + self.window.before
        return held.gesture.time + self.horizon

    def _settle(self, held: _Held, now: float, steps: _Steps) -> None:
        """A held gesture no words claimed: what the robot waited for, or the side asked for."""
        self._held = [h for h in self._held if h is not held]
        gesture = held.gesture
        if not any(i is gesture for i in self._interactions):
            return
        c = self.conversation
        views = self._views(_selected_views(gesture), steps)
        if not views:
            return
        decision = None
        if c.state == VIEW:
            decision = c.resume_with_views(views, now)
        elif c.state == IDLE and held.side_of is not None:
            decision = c.more_views(views, now)
        steps.add(decision)
        # a view that does not look like the object before stays for words that name it
        if decision is not None and (decision.changes or decision.action != "stop_more_views"):
            self._drop(gesture)

    def _drop(self, interaction: Interaction) -> None:
        self._interactions = [i for i in self._interactions if i is not interaction]
        self._held = [h for h in self._held if h.gesture is not interaction]

    def _views(self, views: Sequence[ObjectView], steps: _Steps) -> tuple[ObjectView, ...]:
        if all(v.vector is not None for v in views):
            return tuple(views)
        described, errors = self._describe(views)
        steps.errors.extend(errors)
        return described

    def _described(self, fusion: Fusion, steps: _Steps) -> Fusion:
        """The fusion with its views described (those a frame left undescribed)."""
        if all(v.vector is not None for v in fusion.views):
            return fusion
        return replace(fusion, views=self._views(fusion.views, steps))


def _gap(t: float, span: tuple[float, float]) -> float:
    """Seconds from ``t`` to the span (0 inside it)."""
    return max(span[0] - t, t - span[1], 0.0)


def _selected_views(interaction: Interaction) -> Sequence[ObjectView]:
    if interaction.is_gesture:
        return interaction.views
    return interaction.views if len(interaction.views) == 1 else ()
