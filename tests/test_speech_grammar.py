"""The dialogue grammar as a speech grammar: what it accepts, the names it offers."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import pytest

from teachbot.dialogue.speech_grammar import carrier_words, dialogue_jsgf, name_candidates
from teachbot.dialogue.understanding import UtteranceParser


@pytest.fixture(scope="module")
def decoder() -> Any:
    import pocketsphinx

    return pocketsphinx.Decoder(samprate=16000, loglevel="FATAL", fwdflat=False, bestpath=False)


@pytest.fixture(scope="module")
def grammar() -> dict[str, Any]:
    parser = UtteranceParser()
    parser.setup()
    return parser.grammar


def spelling(decoder: Any) -> Callable[[str], bool]:
    return lambda word: decoder.lookup_word(word) is not None


def accepts(decoder: Any, jsgf: str, text: str) -> bool:
    decoder.add_jsgf_string("test", jsgf)
    return bool(decoder.get_fsg("test").accept(text))


@pytest.mark.parametrize(
    "text",
    [
        "this is a flower pot",
        "look this is my stapler",
        "what is this",
        "is this a stapler",
        "no it is a flower pot",
        "yes",
        "forget the stapler",
        "what do you know",
    ],
)
def test_the_grammar_accepts_the_dialogue_with_the_given_names(
    decoder: Any, grammar: dict[str, Any], text: str
) -> None:
    jsgf = dialogue_jsgf(grammar, ["flower pot", "stapler"], spelling(decoder))
    assert accepts(decoder, jsgf, text)


def test_names_outside_the_slot_list_are_not_accepted(
    decoder: Any, grammar: dict[str, Any]
) -> None:
    jsgf = dialogue_jsgf(grammar, ["stapler"], spelling(decoder))
    assert not accepts(decoder, jsgf, "this is a dinosaur")
    assert not accepts(decoder, jsgf, "the issues a stapler")


def test_unknown_words_are_spelled_out_or_their_template_left_out(decoder: Any) -> None:
    grammar = {
        "normalize": {"contractions": {"dont": "do not"}, "openers": []},
        "expansion_rules": {},
        "intents": {
            "deny": {"data": [{"sentences": ["i dont think so", "zqxw is {name}"]}]},
            "query": {"data": [{"sentences": ["what is this"]}]},
        },
    }
    jsgf = dialogue_jsgf(grammar, ["apple", "qqqzzz"], spelling(decoder))
    assert accepts(decoder, jsgf, "i do not think so")
    assert "zqxw" not in jsgf and "qqqzzz" not in jsgf
    with pytest.raises(ValueError, match="no name"):
        dialogue_jsgf(grammar, ["qqqzzz"], spelling(decoder))


def test_name_candidates_come_from_the_first_pass_and_the_memory(
    decoder: Any, grammar: dict[str, Any]
) -> None:
    carrier = carrier_words(grammar)
    assert {"this", "is", "a", "what", "no"} <= carrier
    names = name_candidates("the issues a flower pot", carrier, spelling(decoder), ["apple"])
    assert {"apple", "flower pot", "flower", "pot", "issues"} <= set(names)
    assert "a flower" not in names and "the issues" not in names  # the grammar adds those
    assert name_candidates("this is a qqqzzz", carrier, spelling(decoder)) == []


def test_known_names_the_dictionary_cannot_spell_are_not_offered(
    decoder: Any, grammar: dict[str, Any]
) -> None:
    names = name_candidates("what is the", carrier_words(grammar), spelling(decoder), ["obj7"])
    assert names == []
