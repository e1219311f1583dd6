"""Session 24 (branch parser3): chatter that was still taught, as classes, and the known
gaps. The dev batches were written before any change (tests/data/*_round9_dev.yaml, first run
on 9102977: 45/53 phrasings, 14/48 chatter lines taught); round 8's dev halves (written blind
by someone else, tests/data/*round8*) are checked here too; their held-out halves only in
benchmarks/bench_understanding.py."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from teachbot.dialogue.fusion import Fusion, Mode
from teachbot.dialogue.machine import State, choose_trigger
from teachbot.dialogue.understanding import _default_parser, parse
from tests.conftest import passes_scenario

DATA = Path(__file__).parent / "data"
ROUND9 = yaml.safe_load((DATA / "phrasings_en_round9_dev.yaml").read_text("utf-8"))["phrasings"]
CHATTER9 = yaml.safe_load((DATA / "chatter_en_round9_dev.yaml").read_text("utf-8"))["chatter"]
ROUND8 = [
    e
    for e in yaml.safe_load((DATA / "phrasings_en_round8.yaml").read_text("utf-8"))["phrasings"]
    if e["split"] == "dev"
]
CHATTER8 = yaml.safe_load((DATA / "chatter_en_round8.yaml").read_text("utf-8"))["chatter"]["dev"]
CONVERSATIONS8 = sorted((DATA / "conversations_heldout" / "round8" / "dev").glob("*.yaml"))
#: The round 9 dev phrasing still wrong, and why (a policy question, not a parser slip).
LEFT = {"this is a golden ring": "ring's commonest sense in WordNet is a sound: asked back"}

pytestmark = pytest.mark.skipif(
    not Path("/usr/share/wordnet/index.noun").is_file(),
    reason="needs WordNet 3.0 in /usr/share/wordnet (apt install wordnet-base)",
)


def _taught(text: str) -> bool:
    return str(parse(text).intent) in ("teach", "correct", "verify")


@pytest.mark.parametrize("e", ROUND9, ids=[e["text"] for e in ROUND9])
def test_round9_dev_phrasing(e: dict) -> None:
    if e["text"] in LEFT:
        pytest.xfail(LEFT[e["text"]])
    p = parse(e["text"])
    assert (str(p.intent), p.label) == (e["intent"], e["label"])
    if "kind" in e:
        assert p.kind == e["kind"]


def test_round9_dev_chatter_is_seldom_taught() -> None:
    """First run 14/48; the five left: "that's a real eye opener" (WordNet's first eye-opener
    is a drink), "it's the bee's knees" (a possessor, then a body part), "that's my bestie lou"
    (a person noun WordNet lacks, with no person noun inside it), "that's the oven timer" and
    "oh that's the smoke alarm" (a device named with "that's the": the frame of a teach)."""
    taught = [t for t in CHATTER9["dev"] if _taught(t)]
    assert len(taught) <= 5, taught


def test_round8_dev_halves() -> None:
    """Round 8's dev halves (first run on 9102977: 69/76 phrasings, 5/50 chatter taught). Left:
    "this is a pair of pliers" (the older sets keep a measure: "pair of scissors") and "let's
    call the piggy bank oinky instead" (the tagger does not split the two names)."""
    right = [
        e
        for e in ROUND8
        if (lambda p: (str(p.intent), p.label) == (e["intent"], e["label"]))(parse(e["text"]))
    ]
    assert len(right) >= 74
    assert [t for t in CHATTER8 if _taught(t)] == []


@pytest.mark.parametrize("path", CONVERSATIONS8, ids=[p.stem for p in CONVERSATIONS8])
def test_round8_dev_conversation(path: Path) -> None:
    passes_scenario(path)


@pytest.mark.parametrize(
    "text",
    [
        # a word of character before a noun with a person sense; an intensifier before a noun
        # that is not first of all a thing
        "it's a tough nut",
        "what a crafty cookie",
        "it's a smart cookie",
        "she's one tough cookie",
        "that's a total game changer",
        "it's a real page turner",
        # a name ending in an -ing with no thing sense is an event
        "that's the dishwasher beeping",
        "that's the dog barking again",
        # he or she is the subject: said of a person
        "he's a real gem",
        "he's a hard nut",
        # a never-counted name after a person noun
        "that's my workmate jenny",
    ],
)
def test_chatter_classes_are_not_taught(text: str) -> None:
    assert not _taught(text), parse(text)


@pytest.mark.parametrize(
    ("text", "intent", "label", "kind"),
    [
        ("uh huh", "confirm", None, None),
        ("no, forget that last one", "deny", None, "undo"),
        ("no forget the last thing I told you", "deny", None, "undo"),
        ("aren't those my gloves", "verify", "gloves", None),
        ("is that not the lamp", "verify", "lamp", None),
        ("almost, it's a mug", "correct", "mug", None),
        ("you got them backwards", "deny", None, "mixed_up"),
        ("my son calls it mr wobbles", "teach", "mr wobbles", None),
        ("her name is Holly", "teach", "holly", None),
        ("this is one of my wine glasses", "teach", "wine glass", None),
        ("this is a sharp knife", "teach", "sharp knife", None),
        ("this is a lucky cat", "teach", "lucky cat", None),
        ("that is the cup you saw before", "teach", "cup", None),
    ],
)
def test_known_gaps_are_closed(text: str, intent: str, label: str | None, kind: str | None) -> None:
    p = parse(text)
    assert (str(p.intent), p.label, p.kind) == (intent, label, kind)


def _trigger(text: str, state: State) -> tuple[str, str | None]:
    parser = _default_parser("en")
    return choose_trigger(parser.parse(text), Fusion(mode=Mode.DIALOGUE), state, parser)


def test_a_whole_sentence_is_no_name_while_the_robot_waits_for_one() -> None:
    """Before, any sentence the parser did not understand gave a name of some word in it."""
    assert _trigger("grandpa brought it back from india", State.AWAITING_LABEL)[0] != "named"
    assert _trigger("a kettle I think", State.AWAITING_LABEL) == ("named", "kettle")


def test_no_problem_is_no_yes_to_a_question() -> None:
    assert _trigger("no problem", State.AWAITING_CONFIRMATION)[0] == "other"
    assert _trigger("yes, no problem", State.AWAITING_CONFIRMATION)[0] == "confirm"
    assert _trigger("no worries", State.IDLE)[0] == "confirm"
