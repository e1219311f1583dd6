"""Issue 23: the trained parser behind the grammar, repairs, and the one name policy."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pytest
import yaml

from teachbot.common import TeachbotError
from teachbot.dialogue.names import proper
from teachbot.dialogue.repair import split
from teachbot.dialogue.train import _class_of
from teachbot.dialogue.trained import ModelError, load_model, model_path
from teachbot.dialogue.understanding import Intent, UtteranceParser, parse
from tests.conftest import passes_scenario

DATA = Path(__file__).parent / "data"
#: Issue 23's conversations (round 8's, in their own folder, are measured by the benchmark:
#: its dev half in tests/test_understanding_round9.py, its held-out half only there; round
#: 10's, written blind, are the lead's held-out numbers).
CONVERSATIONS = sorted(
    p
    for p in (DATA / "conversations_heldout").rglob("*.yaml")
    if not {"round8", "round10"} & set(p.parts)
)

needs_wordnet = pytest.mark.skipif(
    not Path("/usr/share/wordnet/index.noun").is_file(),
    reason="needs WordNet 3.0 in /usr/share/wordnet (apt install wordnet-base)",
)


def _wrong(entries: list[dict]) -> list[str]:
    out = []
    for e in entries:
        p = parse(e["text"])
        if (
            str(p.intent) != e["intent"]
            or p.label != e["label"]
            or ("kind" in e and p.kind != e["kind"])
        ):
            out.append(f"{e['text']!r}: want {e['intent']}/{e['label']}, got {p.intent}/{p.label}")
    return out


@needs_wordnet
@pytest.mark.parametrize(
    ("name", "half", "least"),
    [
        # issue 23's newcomer set, written before any change: first run 31/79 and 37/79
        ("phrasings_en_issue23.yaml", "dev", 0.97),
        ("phrasings_en_issue23.yaml", "heldout", 0.97),  # never tuned on: 77/79
        # a second dev batch written after the first was fixed: first run 31/40
        ("phrasings_en_issue23_dev2.yaml", "dev", 0.95),
    ],
)
def test_newcomer_phrasings(name: str, half: str, least: float) -> None:
    entries = [
        e
        for e in yaml.safe_load((DATA / name).read_text("utf-8"))["phrasings"]
        if e["split"] == half
    ]
    wrong = _wrong(entries)
    assert 1 - len(wrong) / len(entries) >= least, "\n".join(wrong)


@needs_wordnet
@pytest.mark.parametrize(
    ("name", "half", "most"),
    [
        ("chatter_en_issue23.yaml", "dev", 0),
        # two held-out lines still teach (docs/dialogue.md, Understanding): kept as measured
        ("chatter_en_issue23.yaml", "heldout", 2),
        ("chatter_en_issue23_dev2.yaml", "dev", 0),
    ],
)
def test_newcomer_chatter_does_not_teach(name: str, half: str, most: int) -> None:
    lines = yaml.safe_load((DATA / name).read_text("utf-8"))["chatter"][half]
    taught = [(t, parse(t).label) for t in lines if parse(t).intent in _TEACHING]
    assert len(taught) <= most, taught


_TEACHING = (Intent.TEACH, Intent.CORRECT, Intent.VERIFY)


# -- the trained parser ---------------------------------------------------------------------


def test_the_model_ships_with_the_package() -> None:
    path = model_path("en")
    assert path is not None and path.parent.name == "data"
    model = load_model(path)
    assert set(model.classes) >= {str(i) for i in Intent} | {"rename", "undo"}
    assert 0.5 <= model.temperature <= 5.0


@needs_wordnet
def test_the_trained_parser_answers_where_no_template_does() -> None:
    grammar = UtteranceParser(trained="none")
    grammar.setup()
    text = "this thing name is stapler"
    assert grammar.parse(text).intent is Intent.OTHER
    p = parse(text)
    assert (p.intent, p.label, p.source) == (Intent.TEACH, "stapler", "trained")
    assert 0.5 <= p.confidence <= 1.0
    assert parse("this is an apple").source == "grammar"


@needs_wordnet
def test_below_the_floor_nothing_is_acted_on_and_the_readings_are_kept() -> None:
    p = parse("blorp fizzle wug")
    assert p.intent is Intent.OTHER and p.label is None
    assert p.alternatives and all(0.0 <= a[2] <= 1.0 for a in p.alternatives)


@needs_wordnet
def test_the_trained_parser_overrules_a_template_only_on_chatter() -> None:
    p = parse("it's a small world")
    assert p.intent is Intent.OTHER and p.alternatives[0][:2] == ("teach", "small world")
    assert parse("this is a glass of water").label == "glass of water"


def test_the_json_line_keeps_its_shape() -> None:
    assert set(parse("this thing name is stapler").as_dict()) == {
        "text",
        "intent",
        "label",
        "confidence",
    }


def test_a_bad_model_file_is_a_clear_error(tmp_path: Path) -> None:
    bad = tmp_path / "m.json"
    bad.write_text("{not json")
    with pytest.raises(ModelError, match="cannot read"):
        load_model(bad)
    bad.write_text(json.dumps({"format": 99}))
    with pytest.raises(ModelError, match="format"):
        load_model(bad)
    parser = UtteranceParser(trained=bad)
    with pytest.raises(TeachbotError):
        parser.setup()


@pytest.mark.slow
@pytest.mark.skipif(
    importlib.util.find_spec("sklearn_crfsuite") is None,
    reason="training needs sklearn-crfsuite (the dev extra)",
)
def test_training_reproduces_the_shipped_model(tmp_path: Path) -> None:
    from teachbot.dialogue.train import main

    out = tmp_path / "trained_en.json"
    assert main(["--out", str(out)]) == 0
    path = model_path("en")
    assert path is not None
    assert json.loads(out.read_text()) == json.loads(path.read_text())


def test_classes_of_kinds() -> None:
    assert _class_of("correct", "rename") == "rename"
    assert _class_of("deny", "undo") == "undo"
    assert _class_of("teach", "bare") == "teach"


# -- repairs --------------------------------------------------------------------------------


@needs_wordnet
@pytest.mark.parametrize(
    ("text", "intent", "label"),
    [
        ("this is a cup, I mean a glass", "teach", "glass"),
        ("it's a plate no wait a bowl", "teach", "bowl"),
        ("that's a pen, no wait, it's a pencil", "teach", "pencil"),
        ("this is an onion. actually, a shallot", "teach", "shallot"),
        ("it's a ball, or rather a balloon", "teach", "balloon"),
        ("not a cup, I mean a mug", "correct", "mug"),
        ("is this a cup, I mean a mug?", "verify", "mug"),
    ],
)
def test_the_repaired_clause_wins(text: str, intent: str, label: str) -> None:
    p = parse(text)
    assert (str(p.intent), p.label, p.repair) == (intent, label, "self")


@needs_wordnet
@pytest.mark.parametrize(
    ("text", "intent", "label"),
    [
        ("this is actually my mug", "correct", "mug"),  # no commas: "actually" is no marker
        ("well done", "other", None),
        ("this is a kettle, sorry", "teach", "kettle"),  # nothing after the marker
        ("no, I mean it's a saucer", "correct", "saucer"),  # a correction of the robot
        ("the jar is actually a vase", "correct", "vase"),  # a rename, not a repair
    ],
)
def test_no_repair_where_nothing_is_repaired(text: str, intent: str, label: str | None) -> None:
    p = parse(text)
    assert (str(p.intent), p.label) == (intent, label)
    assert p.repair is None


def test_repair_markers_split_at_the_last_one() -> None:
    assert split("a cup, no wait, a mug, I mean a glass") == (
        "a cup, no wait, a mug",
        "i mean",
        "a glass",
    )
    assert split("well done") is None
    assert split("I am sorry") is None


@needs_wordnet
@pytest.mark.parametrize("text", ["cancel that", "scrap that", "take that back"])
def test_an_undo_in_other_words(text: str) -> None:
    p = parse(text)
    assert (p.intent, p.kind) == (Intent.DENY, "undo")


@pytest.mark.parametrize(
    ("text", "label"),
    [
        ("you mixed them up, that's the kettle", "kettle"),
        ("no, it's the other way round, this is the jug", "jug"),
    ],
)
def test_a_mix_up_is_a_swap(text: str, label: str) -> None:
    """The conversation can relabel both objects of a mix-up, not only the answered view."""
    p = parse(text)
    assert (p.intent, p.label, p.kind) == (Intent.CORRECT, label, "swap")
    assert (parse("you mixed them up").intent, parse("you mixed them up").kind) == (
        Intent.DENY,
        "mixed_up",
    )


# -- the one name policy --------------------------------------------------------------------


@needs_wordnet
@pytest.mark.parametrize(
    ("text", "label"),
    [
        # possessors are never part of the name, however said
        ("this is my mum's teapot", "teapot"),
        ("this is the cup of my father", "cup"),
        ("that's Peter's umbrella", "umbrella"),
        # number as said, except one (or some) of several
        ("these are apples", "apples"),
        ("these are my glasses", "glasses"),
        ("it is one of my shoes", "shoe"),
        ("these are two of my marbles", "marble"),
        ("this is one of the scissors", "scissors"),
        # a measure is part of the name
        ("this is a bar of soap", "bar of soap"),
        ("a box of matches", "box of matches"),
        # proper names, whatever else the word means
        ("his name is Rex", "rex"),
        ("meet Captain Fluff", "captain fluff"),
        ("this is Quackers", "quackers"),
        # descriptions after the name
        ("this is a cup for my coffee", "cup"),
    ],
)
def test_one_name_policy(text: str, label: str) -> None:
    p = parse(text)
    assert p.intent is Intent.TEACH and p.label == label


@needs_wordnet
@pytest.mark.parametrize(
    "text",
    [
        "this is my friend Tom",  # a person before a proper name introduces someone
        "that's my neighbour at the window",
        "this is my daughter, Emma",
        "it's nearly ten",
        "it's half past three",
        "this is harder than I thought",
        "it's a piece of cake",  # the idiom, not a measure
    ],
)
def test_people_and_time_talk_are_no_names(text: str) -> None:
    assert parse(text).intent not in _TEACHING


def test_proper_needs_a_capital_past_the_first_word() -> None:
    assert proper("rex", "his name is Rex")
    assert not proper("rex", "his name is rex")
    assert not proper("this", "This is it")


# -- issue 23's conversations ---------------------------------------------------------------


def test_there_are_thirty_conversations() -> None:
    assert len([p for p in CONVERSATIONS if p.parent.name == "heldout"]) == 15
    # 15 written first, and session 22's three mix-up conversations (kind swap)
    assert len([p for p in CONVERSATIONS if p.parent.name == "dev"]) == 18


@pytest.mark.parametrize(
    "path", CONVERSATIONS, ids=[f"{p.parent.name}/{p.stem}" for p in CONVERSATIONS]
)
def test_newcomer_conversation(path: Path) -> None:
    """First run before any change: dev 2/15, heldout 9/15 (the folder's README)."""
    passes_scenario(path)
