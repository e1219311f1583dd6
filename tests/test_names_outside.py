"""Names from the outside tester's words (session 5): what was learned, unasked, as a name.

"this is literally a plate" learned "literally a plate", "this is a block lol" "block lol",
"this is still a cup" "still", "this is calling cup" "calling cup", "this is Tom's" "tom's",
"a phone and a charger" one object, "this is the one from the kitchen" "from the kitchen".
"""

from __future__ import annotations

import pytest

from teachbot.dialogue.understanding import Intent, UtteranceParser

TAUGHT = [
    ("this is literally a plate", "plate"),
    ("this is only a napkin", "napkin"),
    ("this is definitely a cup", "cup"),
    ("this is kinda a cup", "cup"),
    ("this is still a cup", "cup"),
    ("this is a block lol", "block"),
    ("this is a cup haha", "cup"),
    ("this is a cup btw", "cup"),
    ("this is calling cup", "cup"),
    ("it is called as telephone", "telephone"),
    ("this is salt and pepper", "salt and pepper"),
    ("this is an orange", "orange"),  # a colour word whose commonest noun sense is a thing
    ("this is a key", "key"),
    # a numbered name is never vetoed as chatter (the generated chatter of session 24 had
    # the trained parser veto "this is a object 0", and a fleet test failed)
    ("this is a object 0", "object 0"),
    # a word broken off before the name (the sixth session's tester: "ba banana" learned)
    ("this is a ba- banana", "banana"),
    ("this is a can of t- tea", "can of tea"),
    ("this is a sp- fork", "fork"),
    ("this is my t-shirt", "t-shirt"),  # a compound keeps its hyphen
    ("this is a thing 2", "thing 2"),
    # a thing described by its looks: the description is no name (it was asked back as "blue")
    ("ok um this blue thing is a wall hook", "wall hook"),
    ("the big black one is a speaker", "speaker"),
    # a word that is also an adjective, said after "a": a noun ("this is a light" was other)
    ("this is a light", "light"),
]
NOT_TAUGHT = [
    "this one is blue",  # a colour said of it (learned "blue")
    "it is red",
    "this is Tom's",
    "it's Tom's",
    "a phone and a charger",
    "this is the one from the kitchen",
    "it is 5 o'clock",
    "it's 20 degrees",
]


@pytest.fixture(scope="module")
def parser() -> UtteranceParser:
    p = UtteranceParser()
    p.setup()
    return p


@pytest.mark.parametrize(("text", "label"), TAUGHT)
def test_the_name_is_the_object_s(parser: UtteranceParser, text: str, label: str) -> None:
    parse = parser.parse(text)
    assert parse.intent is Intent.TEACH and parse.label == label, parse


@pytest.mark.parametrize("text", NOT_TAUGHT)
def test_no_name_is_taken(parser: UtteranceParser, text: str) -> None:
    parse = parser.parse(text)
    assert parse.intent is not Intent.TEACH or parse.label is None, parse
