"""Names checked before they are learned (issue 24): the lexicon's object prior, the doubt
score of dialogue/hearing.py, re-ranking to a plausible alternative of the beam, and the
one-turn fix "no, fork" through the agent. The utterances here are built by hand (the
dialogue's scripted stand-in for a recogniser); tests/test_whisper_hearing.py runs the real
engine."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from teachbot.agent.config import TeachbotConfig
from teachbot.agent.core import Agent
from teachbot.dialogue.hearing import (
    ALTERNATIVE_CAP,
    MARGIN_CAP,
    NAME_WEIGHTS,
    ROUND6_WEIGHTS,
    ROUND7_WEIGHTS,
    NameWeights,
    beam_margin,
    heard_score,
    name_features,
    name_score,
    plausibility,
    rehear,
)
from teachbot.dialogue.lexicon import DEFAULT_WORDNET, PRIOR_UNKNOWN, WordNetLexicon
from teachbot.dialogue.understanding import UtteranceParser
from teachbot.perception.events import Interaction, InteractionKind, ObjectView, Utterance, Word

VIEWS = Path(__file__).resolve().parents[1] / "scenarios" / "views"
BELOW = TeachbotConfig().dialogue.confirm_name_below

if not (DEFAULT_WORDNET / "index.noun").is_file():
    pytest.skip("needs WordNet (apt install wordnet-base)", allow_module_level=True)


@pytest.fixture(scope="module")
def lexicon() -> WordNetLexicon:
    lex = WordNetLexicon()
    lex.setup()
    return lex


@pytest.fixture(scope="module")
def parser() -> UtteranceParser:
    p = UtteranceParser()
    p.setup()
    return p


def heard(text: str, conf: float = 0.95, *alternatives: str, start: float = 0.0) -> Utterance:
    """What a recogniser would give: every word at ``conf``, the beam's other texts."""
    words = tuple(
        Word(w, start + 0.1 * i, start + 0.1 * i + 0.1, conf) for i, w in enumerate(text.split())
    )
    return Utterance(text, start, start + 1.0, words, "whisper", tuple(alternatives))


def test_the_object_prior_knows_things_from_body_parts_buildings_and_talk(
    lexicon: WordNetLexicon,
) -> None:
    prior = lexicon.object_prior
    for thing in ("fork", "mouse", "pen", "cup", "backpack", "rubber duck", "stapler", "mug"):
        assert prior(thing) >= 0.95, thing
    assert prior("mouth") < 0.4 and prior("head") < 0.4  # body parts
    assert prior("fort") < 0.7  # a building
    assert prior("back act") < 0.5 and prior("rubber dot") < 0.5  # talk, not things
    assert prior("roomba") == PRIOR_UNKNOWN  # not in WordNet: a brand, a toy's name
    assert prior("block 3") == 1.0


def test_an_implausible_name_lowers_the_score_a_plausible_one_does_not(
    lexicon: WordNetLexicon, parser: UtteranceParser
) -> None:
    mouth, fork = heard("this is a mouth"), heard("this is a fork")
    assert heard_score(mouth, parser.parse(mouth.text)) == pytest.approx(0.95)  # no lexicon
    assert heard_score(mouth, parser.parse(mouth.text), lexicon) < BELOW
    assert heard_score(fork, parser.parse(fork.text), lexicon) == pytest.approx(0.95)
    typed = Utterance("this is a mouth")  # typed text is always sure
    assert heard_score(typed, parser.parse(typed.text), lexicon) == 1.0
    assert plausibility(None, lexicon) == 1.0 and plausibility("mouth", None) == 1.0


def test_a_misheard_name_is_re_ranked_to_a_plausible_alternative_and_asked(
    parser: UtteranceParser,
) -> None:
    u = heard("this is a mouth", 0.95, "this is a mouse", "this is the mouth")
    h = rehear(u, parser.parse(u.text), parser)
    assert (h.parse.label, h.reason, h.heard_as) == ("mouse", "alternative", "mouth")
    assert h.score < BELOW and h.score <= ALTERNATIVE_CAP  # asked: "Did I hear that right?"
    # "this is my back act" is talk to the parser; the beam's teach is what was meant
    u = heard("this is my back act", 0.9, "this is my backpack")
    h = rehear(u, parser.parse(u.text), parser)
    assert h.parse.label == "backpack" and h.score < BELOW


def test_a_plausible_name_is_not_re_ranked(parser: UtteranceParser) -> None:
    u = heard("this is a fork", 0.95, "this is a fort", "this is a four")
    h = rehear(u, parser.parse(u.text), parser)
    assert (h.parse.label, h.reason) == ("fork", "heard")
    assert h.score < BELOW  # the beam's next command says "fort": not learned unasked
    # an alternative of another kind of command is no candidate
    u = heard("this is a mouth", 0.95, "what is this")
    assert rehear(u, parser.parse(u.text), parser).parse.label == "mouth"


def test_the_name_score_rises_with_the_confidence_the_prior_and_the_beam_s_agreement(
    parser: UtteranceParser,
) -> None:
    """The fitted score (``NAME_WEIGHTS``) moves the way each piece of evidence says."""

    def score(u: Utterance) -> float:
        f = name_features(u, parser.parse(u.text), parser)
        assert f is not None
        return name_score(f)

    sure = heard("this is a fork", 0.995, "this is the fork")
    assert score(sure) >= BELOW  # heard sure, the beam agrees, a likely thing: learned
    assert score(heard("this is a fork", 0.9, "this is the fork")) < score(sure)
    assert score(heard("this is a fork", 0.995, "this is a fort")) < BELOW  # a rival name
    assert score(heard("this is a mouth", 0.995, "this is the mouth")) < BELOW  # a body part
    assert (
        name_features(Utterance("this is a fork"), parser.parse("this is a fork"), parser) is None
    )
    u = heard("what is this", 0.5)
    assert name_features(u, parser.parse(u.text), parser) is None  # no name: the old rule
    assert rehear(u, parser.parse(u.text), parser).score == pytest.approx(0.5)


def _agent(tmp_path: Path) -> Agent:
    base = TeachbotConfig()
    cfg = replace(base, descriptor=replace(base.descriptor, cache=False))
    return Agent(cfg, memory_path=tmp_path / "m.sqlite")


def _show(t: float) -> Interaction:
    return Interaction(InteractionKind.SHOW, t, (ObjectView(str(VIEWS / "apple_1.png")),))


def _doubted_fort_then(agent: Agent, answer: str) -> list[str]:
    agent.see(_show(0.0))
    r = agent.hear(heard("this is a fort", 0.5, start=0.1))
    assert r.changes == () and agent.state == "awaiting_confirmation"
    assert "fort" in r.text and "?" in r.text
    r = agent.hear(heard(answer, 1.0, start=2.0))
    return [c.label for c in r.changes]


@pytest.mark.parametrize("answer", ["no it's a fork", "no a fork", "no i said fork", "fork"])
def test_no_fork_fixes_a_doubted_name_in_one_turn(tmp_path: Path, answer: str) -> None:
    """The person hears the doubt, says "no, it's a fork", and the robot learns fork."""
    with _agent(tmp_path) as agent:
        assert _doubted_fort_then(agent, answer) == ["fork"] and agent.state == "idle"
        assert agent.memory.labels() == ["fork"]


def test_a_repair_heard_at_0_9_still_takes_one_turn(tmp_path: Path) -> None:
    """The fitted score asks a first teach heard at 0.9; an answer to the robot's own doubt
    is held to the confidence and prior (round 5's rule), so "no, it's a fork" heard as a
    recogniser hears it fixes the name at once instead of asking again."""
    with _agent(tmp_path) as agent:
        agent.see(_show(0.0))
        r = agent.hear(heard("this is a fork", 0.9, start=0.1))
        assert r.changes == () and agent.state == "awaiting_confirmation"
        r = agent.hear(heard("no it's a spoon", 0.9, start=2.0))
        assert [c.label for c in r.changes] == ["spoon"] and agent.state == "idle"


def test_no_fork_without_a_comma_fixes_it_in_one_turn(tmp_path: Path) -> None:
    with _agent(tmp_path) as agent:
        assert _doubted_fort_then(agent, "no fork") == ["fork"]


def test_the_agent_asks_a_confidently_heard_implausible_name(tmp_path: Path) -> None:
    with _agent(tmp_path) as agent:
        agent.see(_show(0.0))
        r = agent.hear(heard("this is a mouth", 0.95, "this is a mouse", start=0.1))
        assert r.changes == () and agent.state == "awaiting_confirmation"
        assert "mouse" in r.text
        r = agent.hear(heard("yes", 1.0, start=2.0))
        assert agent.memory.labels() == ["mouse"]


def scored(text: str, conf: float, score: float, *alternatives: tuple[str, float]) -> Utterance:
    """:func:`heard` with the decoder's log-probabilities (whisper's beam, round 7)."""
    u = heard(text, conf, *(a for a, _ in alternatives))
    return replace(u, score=score, alternative_scores=tuple(s for _, s in alternatives))


def test_a_rival_the_beam_found_far_less_likely_is_learned_a_close_one_asked(
    parser: UtteranceParser,
) -> None:
    """Round 7's score (``ROUND7_WEIGHTS``, measured beside the agent's round-6 one): the
    beam's margin between the kept name and a rival name. "fork" heard at 0.995 with "fort"
    far below it is learned; with "fort" nearly as likely it is asked."""
    wide = scored("this is a fork", 0.995, -1.0, ("this is a fort", -9.0))
    close = scored("this is a fork", 0.995, -1.0, ("this is a fort", -1.2))

    def score(u: Utterance, weights: NameWeights = ROUND7_WEIGHTS) -> float:
        return rehear(u, parser.parse(u.text), parser, weights).score

    assert score(wide) >= BELOW and score(close) < BELOW
    # a rival that only differs in the article is no rival: the margin is to another name
    assert score(scored("this is a fork", 0.995, -1.0, ("this is the fork", -1.1))) >= BELOW
    assert beam_margin(close, [0]) == pytest.approx(0.2)
    assert beam_margin(close, []) == MARGIN_CAP  # no rival
    assert beam_margin(heard("this is a fork", 0.9, "this is a fort"), [0]) == 0.0  # no scores
    # the agent's weights (round 6's) take no margin: both are asked for the rival's name
    assert NAME_WEIGHTS == ROUND6_WEIGHTS and NAME_WEIGHTS.margin == 0.0
    assert score(wide, NAME_WEIGHTS) == pytest.approx(score(close, NAME_WEIGHTS))
    assert score(wide, NAME_WEIGHTS) < BELOW
