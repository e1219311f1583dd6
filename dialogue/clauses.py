"""Utterances of several clauses: which clause carries the utterance, and appositives.

Punctuation (typed, or Whisper's) splits an utterance into clauses
(:meth:`teachbot.dialogue.understanding.UtteranceParser.parse_grammar`); here the clauses'
parses are weighed: a denial or a repair marker before a naming clause ("no no no, that's a
saucepan"; "this is a cup, no wait, a mug"), a first teach before an afterthought ("this is an
apple, a red one"), and a name said on its own right after the named clause ("this is my new
toy, a frog"). Moved out of understanding.py to keep each module short.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

from teachbot.dialogue.names import proper
from teachbot.dialogue.understanding import Intent, Parse

if TYPE_CHECKING:
    from teachbot.dialogue.understanding import UtteranceParser

__all__ = ["appositive", "parse_clauses"]

#: Clauses that take back what came before them, as a denial does ("this is a cup, sorry, a mug").
_REPAIR_MARKERS = frozenset({"sorry", "oops", "wait", "i mean", "i meant", "actually", "or rather"})
#: A clause after a name that says the robot's guess was wrong: the name corrects it.
_YOU_ARE_WRONG = frozenset({"you are wrong", "you are wrong robot", "that is wrong",
                            "you got it wrong", "wrong", "no you are wrong"})  # fmt: skip


def appositive(parser: UtteranceParser, parse: Parse, clauses: list[tuple[str, str]]) -> Parse:
    """ "this is my new toy, a frog", "meet my old pal, Teddy": a name said on its own
    right after the named clause, with "a"/"an" or as a proper name, says what the noun
    before it is; and the clause after a name "you are wrong" makes it a correction.

    A proper name said first stays ("this is Rex, a dog"), as does an afterthought that
    names no new thing ("a candle, a scented one": "scented one" is no name)."""
    text = parse.text
    label = parse.label or parse.surprising or parse.rejected
    if label is None or parse.intent not in (Intent.TEACH, Intent.OTHER) or parse.kind:
        return parse
    said = [f" {parser.normalize(c)} " for c, _ in clauses]
    first = label.split()
    at = next((i for i, c in enumerate(said) if f" {label} " in c), None)
    if at is None and parse.rejected:  # "new friend froggy": the name ran across clauses
        ends = [c.split() for c in said]
        starts = [i for i, c in enumerate(ends)
                  if any(c[-k:] == first[:k] for k in range(1, len(first)))]  # fmt: skip
        at = starts[0] if starts else None
        label = label if at is None else " ".join(w for w in first if f" {w} " in said[at])
    if at is None or at + 1 >= len(clauses) or "?" in clauses[at][1]:
        return parse
    after = said[at + 1].split()
    if parse.intent is Intent.TEACH and " ".join(after) in _YOU_ARE_WRONG:
        return replace(parse, intent=Intent.CORRECT)  # "it's a pear, you're wrong"
    if proper(label, text) or not after:
        return parse
    before = said[at].split()
    if parser.names.is_someone(label.split()[-1]) and any(
        before[i] in ("my", "our", "his", "her", "their")
        and " ".join(before[i + 1 :]).startswith(label)
        for i in range(len(before) - 1)
    ):
        return parse  # "this is my daughter, Emma": the person's name, no object's
    name = parser.parse_name(clauses[at + 1][0])
    if name is None or name == label or name.split()[-1] in ("one", "ones"):
        return parse
    if after[0] not in ("a", "an") and not proper(name, text):
        return parse
    if parser.plausible_name(name, text) is None:
        return parse
    return Parse(text, Intent.TEACH, name, parser._confidence(name))


def parse_clauses(parser: UtteranceParser, clauses: list[tuple[str, str]]) -> Parse | None:
    """The clause that carries the utterance, or None.

    - After the last denial ("no", "wait", "sorry"), the first naming clause wins: a
      correction of the robot when the utterance opens with the denial ("no no no, that's
      a saucepan"; "no, it's a cup, sorry, a mug" corrects to "mug"), else the person's own
      repair ("this is a cup, no wait, a mug" teaches "mug").
    - Otherwise the first teach or correction wins ("this is an apple, a red one"), then
      the last clause that means anything ("see this? it's a cheese grater"); a yes or a no
      only as the first clause ("this is it. no." is no denial: misheard words, perhaps).
    - A clause said as a question never teaches or corrects ("what is this, a pear?")."""
    parts = [parser._parse_one(clause) for clause, _ in clauses]
    naming = [
        i
        for i, part in enumerate(parts)
        if part.intent in (Intent.TEACH, Intent.CORRECT) and "?" not in clauses[i][1]
    ]
    denials = [
        i
        for i, part in enumerate(parts)
        if (part.intent is Intent.DENY and not part.label)
        or parser.normalize(clauses[i][0]) in _REPAIR_MARKERS
    ]
    if denials:
        # "no, pear": a bare name after a denial names the object
        for i in range(denials[0] + 1, len(parts)):
            part = parts[i]
            if i in naming or part.intent is not Intent.OTHER or part.kind or part.surprising:
                continue
            if "?" in clauses[i][1] or i in denials:
                continue
            if tuple(parser.normalize(clauses[i][0]).split()) in parser._openers:
                continue  # "no, robot": a word said to the robot, not a name
            name = parser.parse_name(clauses[i][0])
            if name is not None:
                parts[i] = replace(part, intent=Intent.CORRECT, label=name, kind="bare")
                naming = sorted([*naming, i])
    repaired = [d for d in denials if any(i > d for i in naming)]
    if repaired:
        i = min(i for i in naming if i > repaired[-1])  # after the last denial
        corrects_robot = denials[0] == 0  # the utterance opens by denying the robot
        swap = any(parts[d].kind == "mixed_up" for d in denials)
        return replace(
            parts[i],
            intent=Intent.CORRECT if corrects_robot or swap else Intent.TEACH,
            kind="swap" if swap else parts[i].kind,
        )
    if naming:
        return parts[naming[0]]
    for i in range(len(parts) - 1, -1, -1):
        part = parts[i]
        if part.intent in (Intent.TEACH, Intent.CORRECT):
            continue  # a question's name
        if part.intent in (Intent.CONFIRM, Intent.DENY) and i > 0 and part.kind != "undo":
            continue  # a yes or no comes first ("yes, ..."); after words, it is no answer
        if part.intent is not Intent.OTHER or part.surprising:
            return part
    return None
