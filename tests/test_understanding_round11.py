"""Session 25 (branch parser): round 11's dev batches (tests/data/*_round11_dev.yaml, written
before any change; first run on 0805428: 34/59 phrasings, 11/40 chatter lines taught) and the
outside tester's and round-8 writer's leftovers, as classes: a thing described by its looks, a
name the robot may know asked about, which of two, words for someone else in the room, a thing
heard going off, "a light", repairs with "hang on" / "make that"."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from teachbot.agent.core import Agent
from teachbot.agent.session.driver import TurnDriver
from teachbot.dialogue.understanding import Intent, parse
from teachbot.memory.learners import make_learner
from teachbot.perception.events import InteractionKind, ObjectView

DATA = Path(__file__).parent / "data"
VIEWS = Path(__file__).resolve().parents[1] / "scenarios" / "views"
ROUND11 = yaml.safe_load((DATA / "phrasings_en_round11_dev.yaml").read_text("utf-8"))["phrasings"]
CHATTER11 = yaml.safe_load((DATA / "chatter_en_round11_dev.yaml").read_text("utf-8"))["chatter"]
#: The round 11 dev phrasing still wrong, and why.
LEFT = {"this is a file": "file's commonest senses in WordNet are records: asked back"}

pytestmark = pytest.mark.skipif(
    not Path("/usr/share/wordnet/index.noun").is_file(),
    reason="needs WordNet 3.0 in /usr/share/wordnet (apt install wordnet-base)",
)


@pytest.mark.parametrize("e", ROUND11, ids=[e["text"] for e in ROUND11])
def test_round11_dev_phrasing(e: dict) -> None:
    if e["text"] in LEFT:
        pytest.xfail(LEFT[e["text"]])
    p = parse(e["text"])
    assert (str(p.intent), p.label) == (e["intent"], e["label"])


def test_round11_dev_chatter_is_seldom_taught() -> None:
    """First run 11/40. Left: "that's a real eye opener" (WordNet's first eye-opener is a
    drink), "this is a game changer" (a changer may be a device), "that's the cat's pyjamas"
    (pyjamas are a thing), "that's my bestie lou" (no person noun inside "bestie"), "that's a
    wrap" (a wrap is a garment)."""
    taught = [t for t in CHATTER11["dev"] if str(parse(t).intent) in ("teach", "correct", "verify")]
    assert len(taught) <= 5, taught


def _driver(agent: Agent) -> TurnDriver:
    return TurnDriver(agent)


def _show(driver: TurnDriver, name: str, at: float) -> None:
    driver.show(InteractionKind.SHOW, (ObjectView(str(VIEWS / name)),), at=at)


def test_a_name_asked_about_says_whether_it_is_known() -> None:
    """ "do you know the mug?" and "what is a mug?" said "Show me which one you mean.", "where
    is the mug?" "I see." (the outside tester)."""
    with Agent(memory=make_learner("incremental")) as agent:
        driver = _driver(agent)
        r = driver.hear(driver.utterance("do you know the mug?", start=0.0))
        assert "don't know a mug" in r.text and agent.state == "idle"
        _show(driver, "mug_1.png", at=4.0)
        driver.hear(driver.utterance("this is my mug", start=4.2))
        for i, text in enumerate(("do you know the mug?", "what is a mug?")):
            r = driver.hear(driver.utterance(text, start=40.0 + 5 * i))
            assert "I know the mug" in r.text and r.changes == ()
        r = driver.hear(driver.utterance("where is the mug?", start=60.0))
        assert "I know the mug" in r.text and "look for it" in r.text
        assert agent.memory.labels() == ["mug"]


def test_a_name_asked_about_with_an_object_shown_asks_about_that_object() -> None:
    with Agent(memory=make_learner("incremental")) as agent:
        driver = _driver(agent)
        _show(driver, "mug_1.png", at=0.0)
        driver.hear(driver.utterance("this is my mug", start=0.2))
        _show(driver, "mug_2.png", at=40.0)
        r = driver.hear(driver.utterance("do you know the mug?", start=40.2))
        assert r.answer == "mug" and r.changes == ()


def test_which_of_two_is_answered() -> None:
    """ "is this a mug or a cup?" with the object shown was `other`."""
    p = parse("is this a mug or a cup?")
    assert p.intent is Intent.QUERY and p.label is None
    with Agent(memory=make_learner("incremental")) as agent:
        driver = _driver(agent)
        _show(driver, "mug_1.png", at=0.0)
        driver.hear(driver.utterance("this is my mug", start=0.2))
        _show(driver, "mug_2.png", at=40.0)
        r = driver.hear(driver.utterance("is this a mug or a cup?", start=40.2))
        assert r.answer == "mug" and r.changes == ()


@pytest.mark.parametrize(
    "text", ["no, that's the bus, honey, we have to go", "no that's the bus honey we have to go"]
)
def test_words_for_someone_else_change_nothing(text: str) -> None:
    """After an answer, "no, that's the bus, honey, we have to go" corrected the answer to
    "bus" (the outside tester; harm 1)."""
    assert parse(text).intent is Intent.OTHER
    with Agent(memory=make_learner("incremental")) as agent:
        driver = _driver(agent)
        _show(driver, "mug_1.png", at=0.0)
        driver.hear(driver.utterance("this is my mug", start=0.2))
        _show(driver, "mug_2.png", at=40.0)
        driver.hear(driver.utterance("what is this?", start=40.2))
        r = driver.hear(driver.utterance(text, start=43.0))
        assert r.changes == () and agent.memory.labels() == ["mug"]
        assert not r.text.endswith("?")


def test_honey_said_as_the_name_is_still_the_name() -> None:
    p = parse("this is honey")
    assert (p.intent, p.label) == (Intent.TEACH, "honey")


@pytest.mark.parametrize(
    "text",
    ["that's the oven timer", "oh that's the smoke alarm", "that's just the washing machine"],
)
def test_a_thing_heard_going_off_is_asked_not_learned(text: str) -> None:
    """ "that's the oven timer" with something in view learned "oven timer"; now the robot
    asks, and with nothing shown it says nothing back (the policy: a thing heard going off,
    pointed out with "that's the", is remarked on, not shown)."""
    p = parse(text)
    assert p.intent is Intent.OTHER and p.surprising is not None
    with Agent(memory=make_learner("incremental")) as agent:
        driver = _driver(agent)
        _show(driver, "mug_1.png", at=0.0)
        r = driver.hear(driver.utterance(text, start=0.2))
        assert r.changes == () and r.text.endswith("?")
    with Agent(memory=make_learner("incremental")) as agent:
        driver = _driver(agent)
        r = driver.hear(driver.utterance(text, start=0.2))
        assert r.changes == () and not r.text.endswith("?") and agent.state == "idle"


@pytest.mark.parametrize(
    ("text", "label"),
    [
        ("this is the oven timer", "oven timer"),
        ("that's an alarm clock", "alarm clock"),
        ("that's the kettle", "kettle"),
        ("that's the lid of the pot", "lid of the pot"),
    ],
)
def test_a_device_shown_and_named_is_taught(text: str, label: str) -> None:
    p = parse(text)
    assert (p.intent, p.label) == (Intent.TEACH, label)


@pytest.mark.parametrize(
    ("text", "label"),
    [
        ("this is a pair of pliers", "pair of pliers"),
        ("this is a pair of scissors", "pair of scissors"),
        ("it's a pair of tongs", "pair of tongs"),
    ],
)
def test_a_pair_of_is_part_of_the_name(text: str, label: str) -> None:
    """The one name policy: a measure is part of the name ("a pair of scissors", "a bar of
    soap"), so "a pair of pliers" is learned as "pair of pliers" (round 8's writer expected
    "pliers"; the older sets keep the pair)."""
    p = parse(text)
    assert (p.intent, p.label) == (Intent.TEACH, label)


@pytest.mark.parametrize(
    "text", ["the kids love it on toast", "we love it on toast", "I keep them in the drawer"]
)
def test_what_it_goes_with_is_no_name(text: str) -> None:
    """ "we love it on toast" taught "toast" at 0.91 (the trained parser)."""
    assert parse(text).intent is Intent.OTHER


@pytest.mark.parametrize(
    ("text", "label"),
    [
        ("this is a spoon no hang on it's a fork", "fork"),
        ("it's a cup, no, hold on, a mug", "mug"),
        ("this is a plate, make that a saucer", "saucer"),
    ],
)
def test_hang_on_and_make_that_repair(text: str, label: str) -> None:
    p = parse(text)
    assert (p.intent, p.label, p.repair) == (Intent.TEACH, label, "self")


@pytest.mark.parametrize(
    "text",
    ["it's light", "this one is blue", "this is a good", "what is the time", "what is your name"],
)
def test_no_name_from_an_adjective_alone_or_a_question_of_talk(text: str) -> None:
    p = parse(text)
    assert p.intent not in (Intent.TEACH, Intent.LIST) or p.label is None


def test_the_next_of_a_row_broken_off_asks_for_its_name() -> None:
    """ "and this is" with the next object held up was `other` (the round-8 writer's chat):
    the robot asks "A what?" and the next name is that object's."""
    assert parse("and this is").kind == "unfinished"
    with Agent(memory=make_learner("incremental")) as agent:
        driver = _driver(agent)
        _show(driver, "mug_1.png", at=0.0)
        r = driver.hear(driver.utterance("and this is", start=0.2))
        assert r.changes == () and r.text.endswith("?")
        r = driver.hear(driver.utterance("a mug", start=3.0))
        assert [c.label for c in r.changes] == ["mug"]


@pytest.mark.parametrize(
    ("text", "intent", "label"),
    [
        ("this is one of the boys' marbles", Intent.TEACH, "marble"),  # a plural possessor
        ("is this the blue cup or not", Intent.VERIFY, "blue cup"),
        ("she is called lady fluff", Intent.TEACH, "lady fluff"),  # a toy named as a pet
        ("you know this one?", Intent.QUERY, None),
    ],
)
def test_possessors_or_not_and_pet_names(text: str, intent: Intent, label: str | None) -> None:
    p = parse(text)
    assert (p.intent, p.label) == (intent, label)


@pytest.mark.parametrize("text", ["it's the radio, hush", "i'm all thumbs today"])
def test_a_trained_name_neither_crosses_a_comma_nor_says_who_the_person_is(text: str) -> None:
    """The trained parser took "news shush" across the comma of "it's the news, shush" and
    "ears" from "i'm all ears"."""
    assert parse(text).intent not in (Intent.TEACH, Intent.CORRECT, Intent.VERIFY)
