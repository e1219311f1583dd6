"""Ask instead of guess (issue 23, item 3): a reading only the trained parser made changes the
memory after the person confirms it, when that parser is unsure; words nobody understood get a
question about their likely reading when something is shown, and none when nothing is."""

from __future__ import annotations

from pathlib import Path

import pytest

from teachbot.agent.core import Agent
from teachbot.agent.session.driver import TurnDriver
from teachbot.memory.learners import make_learner
from teachbot.perception.events import InteractionKind, ObjectView

VIEWS = Path(__file__).resolve().parents[1] / "scenarios" / "views"


def _driver(agent: Agent, shown: bool) -> TurnDriver:
    driver = TurnDriver(agent)
    if shown:
        view = ObjectView(str(VIEWS / "mug_1.png"))
        driver.show(InteractionKind.SHOW, (view,), at=0.0)
    return driver


@pytest.mark.parametrize(
    ("text", "name"),
    [
        ("would you memorise that as my lucky coin", "lucky coin"),
        ("please you remember this one, spoon", "spoon"),
    ],
)
def test_an_unsure_reading_is_asked_and_learned_on_yes(text: str, name: str) -> None:
    with Agent(memory=make_learner("incremental")) as agent:
        driver = _driver(agent, shown=True)
        asked = driver.hear(driver.utterance(text, start=0.3))
        assert asked.changes == () and agent.state == "awaiting_confirmation"
        assert name in asked.text and asked.text.endswith("?")
        yes = driver.hear(driver.utterance("yes", start=4.0))
        assert [c.label for c in yes.changes] == [name] and agent.memory.labels() == [name]


def test_an_unsure_reading_is_dropped_on_no() -> None:
    with Agent(memory=make_learner("incremental")) as agent:
        driver = _driver(agent, shown=True)
        driver.hear(driver.utterance("would you memorise that as my lucky coin", start=0.3))
        driver.hear(driver.utterance("no", start=4.0))
        assert agent.memory.labels() == []


def test_words_nobody_understood_ask_nothing_with_nothing_shown() -> None:
    with Agent(memory=make_learner("incremental")) as agent:
        driver = _driver(agent, shown=False)
        r = driver.hear(driver.utterance("would you memorise that as my lucky coin", start=0.3))
        assert r.changes == () and agent.state == "idle" and not r.text.endswith("?")


def test_a_name_the_lexicon_refused_is_never_learned() -> None:
    """The trained tagger once took the colour of "this yellow thing is called a banana" as
    the name and the robot asked back; the grammar now reads "this N is called X" (session
    23) and learns the banana, never "yellow"."""
    with Agent(memory=make_learner("incremental")) as agent:
        driver = _driver(agent, shown=True)
        r = driver.hear(
            driver.utterance("ok robot, this yellow thing is called a banana", start=0.3)
        )
        assert [c.label for c in r.changes] == ["banana"]
        assert agent.memory.labels() == ["banana"]


def test_a_bare_object_name_over_a_shown_object_is_a_teach() -> None:
    with Agent(memory=make_learner("incremental")) as agent:
        driver = _driver(agent, shown=True)
        r = driver.hear(driver.utterance("banana!", start=0.3))
        assert [c.label for c in r.changes] == ["banana"]


def test_a_bare_word_that_is_no_object_or_with_nothing_shown_teaches_nothing() -> None:
    for text, shown in (("banana", False), ("perfect", True), ("hello", True)):
        with Agent(memory=make_learner("incremental")) as agent:
            driver = _driver(agent, shown=shown)
            assert driver.hear(driver.utterance(text, start=0.3)).changes == (), text
            assert agent.memory.labels() == []


def test_here_you_go_over_the_side_asked_for_gets_one_reply() -> None:
    """Words that hand over the side the robot asked for get its thanks, not also "I'm not
    sure what you mean"."""
    with Agent(memory=make_learner("incremental", distance="hellinger")) as agent:
        driver = _driver(agent, shown=True)
        driver.hear(driver.utterance("this is a mug", start=0.3))
        driver.show(InteractionKind.SHOW, (ObjectView(str(VIEWS / "mug_2.png")),), at=3.0)
        r = driver.hear(driver.utterance("here you go", start=3.5))
        assert [c.label for c in r.changes] == ["mug"]
        assert "not sure" not in r.text and r.text
