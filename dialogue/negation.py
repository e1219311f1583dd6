"""Negated commands change nothing: "don't forget the vase", "I wouldn't call it a vase",
"never call it a cup", "you shouldn't rename the mug", "it's no longer a mug".

The templates and the trained parser read the command inside such words (a forget, a teach,
a rename) and miss the negation around it; this step, after them, turns a memory-changing
reading whose command verb is negated into talk of kind ``negated`` (the robot says "OK, I
won't."). "it's not a mug" stays what the grammar makes of it (a denial): the negation there
is of the name, not of a command verb.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from teachbot.dialogue.understanding import Parse

__all__ = ["COMMAND_VERBS", "NEGATORS", "negated", "unless_negated"]

#: Words that negate the command after them (normalised: "don't" is "do not").
NEGATORS = (
    "do not", "does not", "did not", "never", "would not", "wouldn't", "should not",
    "shouldn't", "must not", "mustn't", "will not", "won't", "no need to", "rather not",
    "please not", "not to", "stop",
)  # fmt: skip
#: The verbs of each memory-changing reading; negated, the reading is talk ("don't forget
#: the vase"). A negated "remember" is no negated forget: "I don't want you to remember the
#: lamp" is the forget the grammar reads.
_FORGET_VERBS = frozenset({"forget", "delete", "remove", "erase", "wipe", "drop", "bin"})
_TEACH_VERBS = frozenset({
    "call", "rename", "name", "learn", "remember", "save", "store", "change",
})  # fmt: skip
_UNDO_VERBS = frozenset({"undo", "cancel"})
COMMAND_VERBS = _FORGET_VERBS | _TEACH_VERBS | _UNDO_VERBS
#: Words between a negator and its verb ("don't you ever forget", "never really call").
_BETWEEN = frozenset({
    "you", "ever", "please", "really", "even", "just", "need", "have", "to", "want", "go",
})  # fmt: skip
_NEGATORS = tuple(tuple(n.split()) for n in NEGATORS)


def negated(words: list[str], verbs: frozenset[str] = COMMAND_VERBS) -> bool:
    """One of ``verbs`` negated in these (normalised) words."""
    for i in range(len(words)):
        for neg in _NEGATORS:
            if tuple(words[i : i + len(neg)]) != neg:
                continue
            j = i + len(neg)
            while j < len(words) and words[j] in _BETWEEN:
                j += 1
            if j < len(words) and words[j] in verbs:
                return True
    return False


def unless_negated(parse: Parse, words: list[str]) -> Parse:
    """``parse``, or talk (kind ``negated``) when it would change the memory and its command
    is negated."""
    from teachbot.dialogue.understanding import Intent

    if parse.intent is Intent.DENY and parse.kind == "undo":
        verbs = _UNDO_VERBS  # "don't learn that" is itself the undo; "don't undo that" is not
    elif parse.intent is Intent.FORGET:
        verbs = _FORGET_VERBS
    elif parse.intent in (Intent.TEACH, Intent.CORRECT):
        verbs = _TEACH_VERBS
        if any(words[i : i + 2] == ["no", "longer"] for i in range(len(words))):
            # "it's no longer a mug": no name said for it, and nothing to say "I won't" to
            return replace(parse, intent=Intent.OTHER, label=None, wrong_label=None, kind=None)
    else:
        return parse
    if not negated(words, verbs):
        return parse
    return replace(
        parse, intent=Intent.OTHER, label=None, kind="negated", wrong_label=None, surprising=None
    )
