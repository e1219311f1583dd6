"""Issue 23, round 6: newcomer phrasings and chatter written before session 22's changes, and
the classes its dev batch found (people however described, words WordNet never counted,
a measure said alone, talk framed as a question or about the robot, unpunctuated repairs,
mix-ups)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from teachbot.dialogue.understanding import Intent, parse

DATA = Path(__file__).parent / "data"
_TEACHING = (Intent.TEACH, Intent.CORRECT, Intent.VERIFY)
#: Round 6's held-out numbers as measured after session 22 (bench_understanding.py).
HELDOUT_PHRASINGS = 97
HELDOUT_CHATTER = 3

needs_wordnet = pytest.mark.skipif(
    not Path("/usr/share/wordnet/index.noun").is_file(),
    reason="needs WordNet 3.0 in /usr/share/wordnet (apt install wordnet-base)",
)


def _right(e: dict) -> bool:
    p = parse(e["text"])
    return (
        str(p.intent) == e["intent"]
        and p.label == e["label"]
        and ("kind" not in e or p.kind == e["kind"])
    )


@needs_wordnet
@pytest.mark.parametrize(
    ("name", "least"),
    [
        # first run 65/80 (header); 80/80 after session 22
        ("phrasings_en_round6_dev.yaml", 80),
        ("phrasings_en_round6_dev2.yaml", 39),  # first run 36/40 ('coins' is asked back)
        # held out, never tuned on: first run 88/102 (kept as measured after session 22)
        ("phrasings_en_round6.yaml", HELDOUT_PHRASINGS),
    ],
)
def test_round6_phrasings(name: str, least: int) -> None:
    entries = yaml.safe_load((DATA / name).read_text("utf-8"))["phrasings"]
    right = sum(_right(e) for e in entries)
    assert right >= least, f"{right}/{len(entries)}"


@needs_wordnet
@pytest.mark.parametrize(
    ("name", "half", "most"),
    [
        ("chatter_en_round6_dev.yaml", "dev", 0),  # first run 3/46
        # first run 7/54; idioms WordNet does not have still teach ("tough cookie")
        ("chatter_en_round6_dev2.yaml", "dev", 4),
        # held out, never tuned on: first run 3/47 (docs/dialogue.md): kept as measured
        ("chatter_en_round6.yaml", "heldout", HELDOUT_CHATTER),
    ],
)
def test_round6_chatter_does_not_teach(name: str, half: str, most: int) -> None:
    lines = yaml.safe_load((DATA / name).read_text("utf-8"))["chatter"][half]
    taught = sum(parse(t).intent in _TEACHING for t in lines)
    assert taught <= most, f"{taught}/{len(lines)} taught"


@needs_wordnet
@pytest.mark.parametrize(
    "text",
    [
        "that's the postman's van driver at the door",
        "this is the delivery man",
        "that's my old friend over there",
        "here comes the cleaning lady",
        "this is my mother",  # a person noun with a thing sense, said with a possessive
        "that's the nurse",
    ],
)
def test_a_person_however_described_is_not_taught(text: str) -> None:
    assert parse(text).intent not in _TEACHING


@needs_wordnet
@pytest.mark.parametrize(
    ("text", "label"),
    [
        ("this is a gingerbread man", "gingerbread man"),  # a WordNet entry of its own: a thing
        ("this is a toy soldier", "toy soldier"),
        ("this is a potato peeler", "potato peeler"),  # no tagged person use of 'peeler'
        ("this is a whistle", "whistle"),  # no tagged use: the thing among its senses counts
        ("a piece of cake", "piece of cake"),  # said alone: the cake, not the idiom
        ("and a slice of bread", "slice of bread"),
        ("this is a rake", "rake"),  # a person first in WordNet, a thing with an article
        ("this is a boxer", "boxer"),
    ],
)
def test_likely_readings_are_taught(text: str, label: str) -> None:
    p = parse(text)
    assert (p.intent, p.label) == (Intent.TEACH, label)


@needs_wordnet
@pytest.mark.parametrize(
    "text",
    [
        "that's a piece of cake",
        "it was a piece of cake",
        "this is a beautiful day",  # counted senses still rule: day is time
    ],
)
def test_idioms_and_counted_abstract_words_stay_talk(text: str) -> None:
    assert parse(text).intent not in _TEACHING


@needs_wordnet
@pytest.mark.parametrize(
    "text",
    [
        "you are a clever little robot",
        "you're such a good helper",
        "mum where did you put my reading glasses",
        "who took the scissors",
    ],
)
def test_talk_about_the_robot_or_to_others_is_not_taught(text: str) -> None:
    assert parse(text).intent not in _TEACHING


def test_a_repair_without_punctuation() -> None:
    assert parse("this is a cup sorry a mug").label == "mug"
    assert parse("it's a jar actually a vase").label == "vase"
    assert parse("this is a cup sorry about the mess").label != "mess"


@pytest.mark.parametrize(
    ("text", "intent", "kind"),
    [
        ("yes good job", Intent.CONFIRM, None),
        ("good job", Intent.OTHER, "praise"),
        ("you've got them the wrong way round", Intent.DENY, "mixed_up"),
        ("you mixed those two up", Intent.DENY, "mixed_up"),
    ],
)
def test_answers(text: str, intent: Intent, kind: str | None) -> None:
    p = parse(text)
    assert (p.intent, p.kind) == (intent, kind)


def test_a_mix_up_with_those_two_is_a_swap() -> None:
    p = parse("you mixed those two up, that one is the mug")
    assert (p.intent, p.label, p.kind) == (Intent.CORRECT, "mug", "swap")


def test_this_is_call_a() -> None:
    assert parse("this is call a kettle").label == "kettle"


# -- the swap in the conversation (synthetic views; the real ones: conversations 16 and 17) --


def _conversation(memory: object | None = None):
    import numpy as np

    from teachbot.dialogue.conversation import Conversation, DialogueSettings
    from teachbot.dialogue.fusion import Fusion, Mode
    from teachbot.dialogue.replies import Replies
    from teachbot.dialogue.understanding import UtteranceParser
    from teachbot.memory.learners import make_learner
    from teachbot.perception.events import ObjectView

    parser = UtteranceParser()
    parser.setup()
    replies = Replies(seed=0)
    replies.setup()
    mem = memory if memory is not None else make_learner("incremental", distance="euclidean")
    c = Conversation(mem, replies, parser, DialogueSettings(view_timeout=5.0))  # type: ignore[arg-type]
    modes = {"teach": Mode.TEACH, "correct": Mode.TEACH, "query": Mode.QUERY}

    def say(text: str, *views: ObjectView):
        p = parser.parse(text)
        mode = modes.get(str(p.intent), Mode.DIALOGUE)
        if mode is not Mode.DIALOGUE and not views:
            mode = Mode.CLARIFY
        return c.handle(p, Fusion(mode, tuple(views)), 0.0)

    def view(name: str, i: int) -> ObjectView:
        x = np.zeros(4)
        x[i] = 1.0
        return ObjectView(name, vector=x)

    return c, say, view


@needs_wordnet
def test_a_swap_after_an_answer_relabels_both_objects() -> None:
    c, say, view = _conversation()
    say("this is the mug", view("kettle_1", 0))  # the person names them the wrong way round
    say("this is the kettle", view("mug_1", 1))
    assert say("what is this?", view("kettle_2", 0)).answer == "mug"
    d = say("you've got those two the wrong way round, this is the kettle")
    assert [(ch.op, ch.old_label, ch.label) for ch in d.changes] == [
        ("relabel", "mug", "mug (kettle)"),
        ("relabel", "kettle", "mug"),
        ("relabel", "mug (kettle)", "kettle"),
    ]
    assert "wrong way round" in d.replies[0].text or "mixed them up" in d.replies[0].text
    assert sorted(c.memory.labels()) == ["kettle", "mug"]
    assert say("what is this?", view("kettle_3", 0)).answer == "kettle"
    assert say("and this?", view("mug_2", 1)).answer == "mug"


@needs_wordnet
def test_a_swap_naming_an_unknown_object_is_a_plain_correction() -> None:
    _, say, view = _conversation()
    say("this is the mug", view("cup_1", 0))
    say("this is the kettle", view("kettle_1", 1))
    assert say("what is this?", view("cup_2", 0)).answer == "mug"
    d = say("you mixed them up, that's the cup")
    assert [ch.op for ch in d.changes] == ["learn"] and d.changes[0].label == "cup"


@needs_wordnet
@pytest.mark.parametrize("text", ["you mixed them up", "you've got those two the wrong way round"])
def test_a_mix_up_without_a_name_swaps_the_answer_and_the_other_object(text: str) -> None:
    c, say, view = _conversation()
    say("this is the mug", view("kettle_1", 0))
    say("this is the kettle", view("mug_1", 1))
    assert say("what is this?", view("kettle_2", 0)).answer == "mug"
    d = say(text)
    assert d.action == "swap_pair" and c.state == "idle"
    assert [ch.op for ch in d.changes] == ["relabel"] * 3
    assert say("what is this?", view("kettle_3", 0)).answer == "kettle"
    assert say("and this?", view("mug_2", 1)).answer == "mug"


@needs_wordnet
def test_a_mix_up_with_one_object_asks() -> None:
    c, say, view = _conversation()
    say("this is the mug", view("mug_1", 0))
    assert say("what is this?", view("mug_2", 0)).answer == "mug"
    d = say("you mixed them up")
    assert d.changes == () and c.state == "awaiting_label"


@needs_wordnet
@pytest.mark.parametrize(
    "text", ["my name is Tom", "my name's Tom", "hi, my name is anna", "call me Bob"]
)
def test_the_person_saying_who_they_are_teaches_nothing(text: str) -> None:
    p = parse(text)
    assert (p.intent, p.kind) == (Intent.OTHER, "greeting")


@needs_wordnet
@pytest.mark.parametrize(
    ("text", "label"), [("her name's Lady Grey", "lady grey"), ("his name's Biscuit", "biscuit")]
)
def test_name_s_is_name_is(text: str, label: str) -> None:
    p = parse(text)
    assert (p.intent, p.label, p.kind) == (Intent.TEACH, label, None)
