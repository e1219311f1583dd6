"""The dialogue's machine as data: its states, the one table of transitions (the `transitions`
library runs it on :class:`~teachbot.dialogue.conversation.Conversation`), the choice of the
trigger a parse fires, and the diagram drawn from the table (docs/dialogue.md)."""

from __future__ import annotations

from enum import StrEnum
from typing import TYPE_CHECKING

from teachbot.dialogue.fusion import Fusion, Mode
from teachbot.dialogue.understanding import Intent, Parse

if TYPE_CHECKING:
    from teachbot.dialogue.understanding import UtteranceParser

__all__ = ["STATES", "TRANSITIONS", "State", "choose_trigger", "mermaid_diagram"]


class State(StrEnum):
    """Where the conversation is (a str, so ``state == "idle"`` reads as before)."""

    IDLE = "idle"
    AWAITING_VIEW = "awaiting_view"
    """A teach or question waits for the object to be shown."""
    AWAITING_CONFIRMATION = "awaiting_confirmation"
    """The robot asked a yes/no question (its guess, a name it may have misheard, ...)."""
    AWAITING_LABEL = "awaiting_label"
    """The robot asked for the name of what it was shown."""


IDLE, VIEW, CONFIRMATION, LABEL = State
#: The states in their table order (tests and the diagram iterate them).
STATES: list[State] = list(State)

#: Kinds of `other` (the grammar's metadata) that are triggers of the table under their own
#: name: "this is a ..." (unfinished), "never mind" (dismiss), "sorry?" (pardon).
_OWN_TRIGGER_KINDS = ("unfinished", "dismiss", "pardon")
#: A denial that starts an answer to the robot's question ("no fork": no, it's a fork).
_NO = ("no", "nope", "nah")
#: Pronouns: a name with one inside is a clause ("grandpa brought it back").
_PRONOUNS = frozenset({"it", "me", "him", "her", "them", "us", "i", "we", "they", "he", "she"})
#: Words that make an acknowledgement a yes ("yes, no problem"; "no problem" alone is none).
_YES = ("yes", "yeah", "yep", "yup", "ok", "okay", "sure", "right", "correct")

# One row per transition: trigger, source(s), destination (None: stay), guards, action.
# For one trigger and source the first row whose guards pass is taken. Guards prefixed
# with "!" must be false ("unless" in transitions' terms).
_ANY = list(State)
_WAITING = [CONFIRMATION, LABEL]
TRANSITIONS: list[tuple[str, list[State], State | None, list[str], str]] = [
    # "this is X"
    ("teach", _ANY, CONFIRMATION, ["misheard_maybe", "has_views"], "ask_heard_right"),
    ("teach", _WAITING, IDLE, ["has_views"], "learn_views"),
    ("teach", [CONFIRMATION], VIEW, ["names_a_choice"], "learn_choice_then_wait"),
    ("teach", [CONFIRMATION], VIEW, ["asked_side_or_new", "names_neither"], "drop_side_question"),
    ("teach", _WAITING, CONFIRMATION, ["misheard_maybe", "!names_the_guess"], "ask_heard_pending"),
    ("teach", _WAITING, IDLE, ["has_pending_view"], "learn_pending_as_label"),
    ("teach", [VIEW], CONFIRMATION, ["resumes_two_names"], "ask_which_name"),
    ("teach", [IDLE, VIEW], CONFIRMATION, ["has_views", "side_or_new"], "ask_side_or_new"),
    ("teach", _ANY, IDLE, ["has_views"], "learn_views"),
    ("teach", _ANY, VIEW, ["several_candidates"], "ask_which"),
    ("teach", _ANY, VIEW, [], "wait_for_view"),
    # "no, it's X"
    ("correct", _ANY, None, ["misheard_maybe", "!repeats_doubt"], "ask_repeat"),
    ("correct", _WAITING, IDLE, ["has_pending_view"], "learn_pending_as_label"),
    ("correct", [VIEW], None, [], "wait_for_view"),
    ("correct", _ANY, IDLE, ["corrects_last_learned"], "relabel_last_learned"),
    ("correct", _ANY, IDLE, ["corrects_last_answer"], "learn_answered_as_label"),
    ("correct", _ANY, IDLE, ["has_views"], "learn_views"),
    ("correct", _ANY, IDLE, [], "say_nothing_to_correct"),
    # "call the jar a vase": a known object renamed by its name, nothing in view needed
    ("rename", _ANY, None, ["misheard_maybe", "!repeats_doubt"], "ask_repeat"),
    ("rename", _ANY, CONFIRMATION, ["renames_onto_known"], "ask_merge"),
    ("rename", _ANY, IDLE, [], "rename_named"),
    # "what is this?" / "is this X?"
    ("query", _ANY, IDLE, ["has_views", "recognised_sure"], "give_answer"),
    ("query", _ANY, CONFIRMATION, ["has_views", "recognised_unsure"], "ask_confirm"),
    ("query", _ANY, LABEL, ["has_views"], "ask_label_unknown"),
    ("query", _ANY, VIEW, ["several_candidates"], "ask_which"),
    ("query", _ANY, VIEW, [], "wait_for_view"),
    ("verify", _ANY, IDLE, ["has_views", "recognised_sure"], "give_verdict"),
    ("verify", _ANY, CONFIRMATION, ["has_views", "recognised_unsure"], "ask_confirm"),
    ("verify", _ANY, LABEL, ["has_views"], "ask_label_unknown"),
    ("verify", _ANY, VIEW, ["several_candidates"], "ask_which"),
    ("verify", _ANY, VIEW, [], "wait_for_view"),
    # "yes" / "no"
    ("confirm", _ANY, None, ["misheard_maybe", "!repeats_doubt"], "ask_repeat"),
    ("deny", _ANY, None, ["misheard_maybe", "!repeats_doubt"], "ask_repeat"),
    ("deny", [CONFIRMATION], IDLE, ["asked_name_back"], "drop_name_asked_back"),
    ("confirm", [CONFIRMATION], IDLE, ["asked_undo"], "undo_last"),
    ("confirm", [CONFIRMATION], IDLE, ["asked_merge"], "merge_asked"),
    ("deny", [CONFIRMATION], IDLE, ["asked_merge"], "keep_last"),
    ("deny", [CONFIRMATION], IDLE, ["asked_undo"], "keep_last"),
    ("confirm", [CONFIRMATION], VIEW, ["asked_side_or_new"], "learn_side_then_wait"),
    ("deny", [CONFIRMATION], IDLE, ["asked_side_or_new"], "learn_pending_as_named"),
    ("confirm", [CONFIRMATION], None, ["asked_which_name"], "say_again"),
    ("confirm", [CONFIRMATION], IDLE, [], "learn_guess"),
    ("confirm", [LABEL], None, [], "ask_label_again"),
    ("confirm", [IDLE, VIEW], None, [], "acknowledge"),
    ("deny", [CONFIRMATION], LABEL, [], "ask_label"),
    ("deny", [IDLE], IDLE, ["mixed_up_pair"], "swap_pair"),  # "you mixed them up"
    ("deny", [IDLE], IDLE, ["answers_side_request"], "stop_asking_sides"),  # no more sides
    ("deny", [IDLE], LABEL, ["corrects_last_learned"], "undo_and_ask_label"),
    ("deny", [IDLE], LABEL, ["corrects_last_answer"], "ask_label_for_answer"),
    ("deny", [IDLE, VIEW, LABEL], IDLE, [], "drop_pending"),
    # "this is my favourite" with an object in view: the name is asked back, not learned
    ("surprising", _ANY, CONFIRMATION, ["has_views"], "ask_name_back"),
    ("surprising", _ANY, None, [], "chat"),
    # "undo that"
    ("undo", _ANY, None, ["misheard_maybe", "!repeats_doubt"], "ask_repeat"),
    ("undo", _ANY, CONFIRMATION, ["has_last_change", "moved_on"], "ask_undo"),
    ("undo", _ANY, IDLE, ["has_last_change"], "undo_last"),
    ("undo", _ANY, IDLE, [], "say_nothing_to_undo"),
    # more views of the object just taught, shown without words after "another side?"
    ("extra_view", [IDLE], None, ["wants_more_views", "extra_view_close"], "learn_more_views"),
    ("extra_view", [IDLE], CONFIRMATION, ["wants_more_views", "extra_view_fits"], "ask_if_side"),
    ("extra_view", [IDLE], None, ["wants_more_views"], "stop_more_views"),
    # "this is a ..." broken off before the name, with the object in view: ask for it
    ("unfinished", _ANY, LABEL, ["has_views"], "ask_label_unfinished"),
    ("unfinished", _ANY, None, [], "chat"),
    # "never mind", "i don't know": the robot stops waiting for a name or a view
    ("dismiss", [LABEL, VIEW, CONFIRMATION], IDLE, [], "stop_waiting"),
    ("dismiss", _ANY, None, [], "chat"),
    # "sorry?", "what?" while the robot waits for an answer: it asks again
    ("pardon", _WAITING, None, [], "say_again"),
    ("pardon", _ANY, None, [], "chat"),
    # a bare name answering "what is it?"
    ("named", _WAITING, None, ["misheard_maybe", "!repeats_doubt"], "ask_repeat"),
    ("named", [CONFIRMATION], VIEW, ["names_a_choice"], "learn_choice_then_wait"),
    ("named", _WAITING, IDLE, ["has_pending_view"], "learn_pending_as_label"),
    # the person stayed silent
    ("timeout", [VIEW], None, ["!asked_for_view"], "ask_for_view"),
    ("timeout", [VIEW], IDLE, [], "give_up_view"),
    ("timeout", _WAITING, IDLE, [], "forget_pending"),
    # memory housekeeping and chatter
    ("forget", _ANY, None, ["misheard_maybe", "!repeats_doubt"], "ask_repeat_forget"),
    ("forget", _ANY, IDLE, [], "forget_label"),
    ("list", _ANY, None, [], "list_labels"),
    ("other", _ANY, None, [], "chat"),
]


def choose_trigger(
    parse: Parse, fusion: Fusion, state: State, parser: UtteranceParser
) -> tuple[str, str | None]:
    """(trigger, name) for one understood utterance in ``state``: the intent, read in the
    context of what the robot is waiting for ("what?" to its own question is a pardon, a bare
    name answers "what is it?", praise answers "am I right?")."""
    trigger = str(parse.intent)
    name = parse.label
    waiting = state in _WAITING
    if fusion.mode is Mode.TEACH and parse.intent is Intent.CORRECT:
        trigger = "correct"
    if parse.intent is Intent.DENY and parse.kind == "undo":
        trigger = "undo"
    if parse.intent is Intent.CORRECT and parse.kind == "rename":
        trigger = "rename"
    if parse.intent is Intent.QUERY and waiting and parser.normalize(parse.text) == "what":
        trigger = "pardon"  # "what?" to the robot's own question: say it again
    if parse.intent is Intent.TEACH and parse.kind == "bare" and waiting:
        trigger = "named"  # "a quince" after "what is it?": the answer, not a new teach
    if parse.intent is Intent.OTHER:
        if parse.kind == "praise" and state == CONFIRMATION:
            trigger = "confirm"  # "well done!" after "am I right?"
        elif parse.surprising is not None:
            trigger, name = "surprising", parse.surprising
        elif parse.kind in _OWN_TRIGGER_KINDS:
            trigger = parse.kind
        elif waiting and parse.kind != "aside":  # "..., honey, ...": words for someone else
            named = parser.parse_name(parse.text)
            if named is not None and _said_first(parser, parse.text, named):
                trigger, name = "named", named
    ack = parse.intent is Intent.CONFIRM and parse.kind == "ack" and state == CONFIRMATION
    if ack and parser.normalize(parse.text).split()[:1] not in [[w] for w in _YES]:
        trigger = "other"  # "no problem" to "Is it a cup?": no yes, the robot still asks
    # (a denial the grammar knows, "no, robot", "no wait", stays a denial)
    guessed = parse.intent is Intent.OTHER or (
        parse.intent is Intent.DENY and parse.source == "trained"
    )
    if waiting and guessed and parse.label is None and parse.kind != "aside":
        head, _, rest = parser.normalize(parse.text).partition(" ")
        named = parser.parse_name(rest) if head in _NO and rest else None
        if named is not None:  # "no fork" (no comma, as a recogniser gives it): no, a fork
            trigger, name = "correct", named
        elif head in _NO and state == CONFIRMATION:
            trigger = "deny"  # "no it's a cop" (no name taken): still a no to the question
    if parse.intent is Intent.CONFIRM and state == CONFIRMATION:
        words = parser.normalize(parse.text).split()
        if "other" in words:
            trigger = "deny"  # "yes, the other one" to "A cup or a mug?": not the guess
        elif any(
            w in _NO and words[i + 1 : i + 2] not in (["problem"], ["worries"])
            for i, w in enumerate(words)
            if i > 0
        ):
            trigger = "pardon"  # "yes and no" ("yes, no problem" is a yes): it asks again
    return trigger, name


def _said_first(parser: UtteranceParser, text: str, name: str) -> bool:
    """Whether the name is what an answer starts with, after openers, an answer's prefix
    ("it's called"), determiners and possessors: "a kettle I think", "it's my kettle"; a
    whole sentence ("well I bought it at the market") names no object by a word in it."""
    words = parser.strip_openers(parser.normalize(text)).split()
    for prefix in parser.answer_prefixes:
        if len(words) > len(prefix) and tuple(words[: len(prefix)]) == prefix:
            words = words[len(prefix) :]
            break
    changed = True
    while changed and words:
        changed = False
        for det in sorted(parser.names.determiners, key=len, reverse=True):
            if len(words) > len(det) and tuple(words[: len(det)]) == det:
                words, changed = words[len(det) :], True
                break
        if len(words) > 1 and words[0].endswith("'s"):
            words, changed = words[1:], True
    said = name.split()
    if len(said) > 3 or any(w in _PRONOUNS for w in said):
        return False  # "grandpa brought it back (from india)": a clause, not a name
    first = said[0]
    return bool(words) and (words[0] == first or words[0].startswith(first[:-1] or first))


def mermaid_diagram(title: str = "teachbot dialogue") -> str:
    """The state diagram drawn by transitions' Mermaid backend from :data:`TRANSITIONS`."""
    from transitions.extensions import GraphMachine

    class _Model:
        pass

    model = _Model()
    machine = GraphMachine(
        model=model,
        states=[str(state) for state in State],  # the diagram names states by their value
        initial=str(IDLE),
        auto_transitions=False,
        graph_engine="mermaid",
        show_conditions=True,
        title=title,
    )
    for trigger, sources, dest, guards, _ in TRANSITIONS:
        machine.add_transition(
            trigger,
            [str(source) for source in sources],
            str(dest) if dest is not None else None,
            conditions=[g for g in guards if not g.startswith("!")],
            unless=[g[1:] for g in guards if g.startswith("!")],
        )
    return str(model.get_graph().draw(None))  # type: ignore[attr-defined]
