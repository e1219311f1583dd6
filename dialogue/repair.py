"""Self-repairs, resolved before the name is taken: the repaired clause wins.

People take back what they just said in the same breath: "this is a cup, I mean a glass",
"it's a plate no wait a bowl", "an onion. actually, a shallot", "a ball, or rather a balloon",
"a spoon no hang on it's a fork", "a plate, make that a saucer",
"not a cup, I mean a mug". The marker splits the utterance into what was said (the reparandum)
and what replaces it (the repair, Levelt's terms); the repair is parsed in the frame of what
it replaces: a bare name takes the place of the old name, a clause of its own stands for
itself. Without punctuation (pocketsphinx) the markers still split. An undo ("cancel that",
"scrap that") is no repair of words but of the robot's last change: the grammar's and the
trained parser's `undo` kind.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import replace
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from teachbot.dialogue.understanding import Parse

__all__ = ["MARKERS", "resolve", "split"]

#: What a speaker says between the words taken back and the words that replace them (longest
#: first, so "actually no" is one marker). "well" and "sorry" only between commas or stops:
#: "well done", "I'm sorry" are no repairs.
MARKERS = (
    "actually no",
    "no actually",
    "no wait",
    "wait no",
    "no hang on",
    "no hold on",
    "hang on",
    "hold on",
    "make that",
    "no sorry",
    "sorry no",
    "i mean",
    "i meant",
    "or rather",
    "or actually",
    "rather",
    "actually",
    "sorry",
    "oops",
    "well",
)
_PUNCTUATED_ONLY = frozenset({"well", "sorry", "rather", "oops", "actually", "hang on", "hold on"})
#: Without punctuation (a recogniser's words) "sorry" and "actually" mark a repair only before
#: a new noun phrase or clause: "this is a cup sorry a mug", not "sorry about the mess".
_NEW_NAME = re.compile(r"\s*(a|an|the|it is|its|it's|that is|that's|this is)\s", re.IGNORECASE)
_TRAILING_NO = re.compile(r"[\s,.;:!?]+(?:no|nope|wait)[\s,.;:!?]*$", re.IGNORECASE)
_MARKER = re.compile(
    r"(?P<before>[,.;:!?]\s*|\s+)(?P<marker>" + "|".join(re.escape(m) for m in MARKERS) + r")"
    r"(?P<after>\s*[,.;:!?]|\s+|$)",
    re.IGNORECASE,
)


def split(text: str) -> tuple[str, str, str] | None:
    """(words taken back, marker, repair) at the last marker with words on both sides."""
    found = None
    for m in _MARKER.finditer(text):
        marker = m.group("marker").lower()
        punctuated = m.group("before").strip() != "" or m.group("after").strip() != ""
        if marker in _PUNCTUATED_ONLY and not punctuated and not _NEW_NAME.match(text[m.end() :]):
            continue
        head, tail = text[: m.start()].strip(), text[m.end() :].strip()
        if head and tail.strip(" ,.;:!?"):
            found = (head, marker, tail)
    return found


def resolve(
    text: str,
    parse: Callable[[str], Parse],
    parse_name: Callable[[str], str | None],
) -> Parse | None:
    """The parse of a self-repaired utterance, or None when it repairs no name.

    What is taken back must have named something (a teach, correction or verify with a label,
    or a denial of a wrong name: "not a cup, I mean a mug"); then a repair that is a naming
    clause gives its name ("that's a pen, no wait, it's a pencil"), else a bare name takes the
    old name's place ("this is a cup, I mean a glass" teaches "glass"). The intent stays the
    reparandum's ("is this a cup, I mean a mug?" asks about the mug): a denial of a wrong name
    becomes a correction."""
    from teachbot.dialogue.understanding import Intent

    parts = split(text)
    if parts is None:
        return None
    head, _, tail = parts
    # "a cup, no, hold on, a mug": the denial before the marker is part of the repair
    head = _TRAILING_NO.sub("", head) or head
    before = parse(head)
    named = before.label or before.wrong_label
    if before.intent not in (Intent.TEACH, Intent.CORRECT, Intent.VERIFY, Intent.DENY) or not named:
        return None
    intent = Intent.CORRECT if before.intent is Intent.DENY else before.intent
    after = parse(tail)
    if after.intent in (Intent.TEACH, Intent.CORRECT) and after.label:
        name: str | None = after.label  # a naming clause of its own
    else:
        name = parse_name(tail)  # a bare name in the old name's place
    if name is None or name == named:
        return None
    return replace(
        before, text=text, intent=intent, label=name, kind=None, wrong_label=None, repair="self"
    )
