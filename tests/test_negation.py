"""Negated commands change nothing (found by the outside tester, session 5): "don't forget
the vase" forgot the vase; "I wouldn't call it a vase" taught a vase."""

from __future__ import annotations

import pytest

from teachbot.dialogue.negation import negated
from teachbot.dialogue.understanding import Intent, UtteranceParser

NEGATED = [
    "don't forget the vase",
    "please don't forget the mug, ok?",
    "do not delete the phone",
    "I wouldn't call it a vase",
    "never call it a cup",
    "don't rename the mug to cup",
    "you shouldn't rename the mug to cup",
    "no need to forget the cup",
    "don't undo that",
]
KEPT = [
    ("forget the vase", Intent.FORGET, "vase"),
    ("call it a cup", Intent.TEACH, "cup"),
    ("don't worry, this is a cup", Intent.TEACH, "cup"),
    ("never mind, this is a cup", Intent.TEACH, "cup"),
    ("this is not a cup", Intent.DENY, None),
]


@pytest.fixture(scope="module")
def parser() -> UtteranceParser:
    p = UtteranceParser()
    p.setup()
    return p


@pytest.mark.parametrize("text", NEGATED)
def test_a_negated_command_is_talk(parser: UtteranceParser, text: str) -> None:
    parse = parser.parse(text)
    assert parse.intent is Intent.OTHER and parse.kind == "negated" and parse.label is None


@pytest.mark.parametrize(("text", "intent", "label"), KEPT)
def test_other_negations_keep_their_reading(
    parser: UtteranceParser, text: str, intent: Intent, label: str | None
) -> None:
    parse = parser.parse(text)
    assert parse.intent is intent and parse.label == label, parse


def test_no_longer_names_nothing(parser: UtteranceParser) -> None:
    parse = parser.parse("it's no longer a mug")
    assert parse.intent is Intent.OTHER and parse.label is None


def test_the_negation_must_govern_a_command_verb() -> None:
    assert negated(["do", "not", "you", "ever", "forget", "it"])
    assert not negated(["do", "not", "worry", "forget", "it"])  # the verb is not negated
    assert not negated(["this", "is", "not", "a", "cup"])
