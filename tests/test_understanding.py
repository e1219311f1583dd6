"""The utterance parser: intents, the open-vocabulary name, and inputs that must not break it."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from teachbot.dialogue.understanding import (
    MAX_UTTERANCE_CHARS,
    NAMED_INTENTS,
    GrammarError,
    Intent,
    UtteranceParser,
    parse,
)

DATA = Path(__file__).parent / "data"

#: The chatter rule needs WordNet 3.0 (Debian's wordnet-base); without it teachbot runs with
#: ``dialogue.lexicon: auto`` falling back to no lexicon, and these checks cannot hold.
needs_wordnet = pytest.mark.skipif(
    not Path("/usr/share/wordnet/index.noun").is_file(),
    reason="needs WordNet 3.0 in /usr/share/wordnet (apt install wordnet-base)",
)


def _acceptance(name: str) -> tuple[float, list[str]]:
    entries = yaml.safe_load((DATA / name).read_text(encoding="utf-8"))["phrasings"]
    wrong = []
    for e in entries:
        p = parse(e["text"])
        if str(p.intent) != e["intent"] or p.label != e["label"]:
            wrong.append(
                f"{e['text']!r}: want {e['intent']}/{e['label']}, got {p.intent}/{p.label}"
            )
    return 1 - len(wrong) / len(entries), wrong


@pytest.mark.parametrize(
    ("name", "least"),
    [
        # 225 phrasings written by a helper who never saw the grammar; the grammar was then
        # tuned on them (first run before tuning: 0.956): mostly a regression guard.
        ("phrasings_en.yaml", 0.98),
        # 173 phrasings by another helper who saw neither the grammar nor the other set;
        # measured once before any change for it: 0.960 (166/173).
        ("phrasings_en_blind.yaml", 0.93),
        # 60 messy phrasings written before the issue-12 grammar changes: 0.683 before them.
        ("phrasings_en_heldout12.yaml", 0.98),
        # 125 phrasings in three batches (the file's header has each batch's first number;
        # only the last, 39/42, was held out). Misses left: "say hi to the garden gnome"
        # (WordNet files gnome under communication: asked back), "you think this is a kettle?".
        ("phrasings_en_lead17.yaml", 0.98),
        # batch D (46 phrasings, session 18): 42/46 before the changes they led to; batch E
        # (30 in the way Whisper writes them): 30/30 on first run.
        ("phrasings_en_lead18.yaml", 0.97),
        # batch F (44 phrasings, session 19): 39/44 before the changes they led to; 44/44
        # since the partitive singular (session 20).
        ("phrasings_en_lead19.yaml", 0.97),
        # batch G (18 phrasings, session 20: "one of my socks"): 4/18 before, 17/18 after.
        ("phrasings_en_lead20.yaml", 0.94),
    ],
)
def test_acceptance_on_a_phrasing_set(name: str, least: float) -> None:
    accuracy, wrong = _acceptance(name)
    assert accuracy >= least, "\n".join(wrong)


@pytest.mark.parametrize(
    ("text", "intent", "label"),
    [
        ("this is an apple", "teach", "apple"),
        ("This is an Apple!", "teach", "apple"),
        ("this is my red mug", "teach", "red mug"),
        ("this is the remote control", "teach", "remote control"),
        ("these are my glasses", "teach", "glasses"),
        ("um, this is an uh pencil", "teach", "pencil"),
        ("ok so this is a water bottle", "teach", "water bottle"),
        ("look, this thing here is a stapler", "teach", "stapler"),
        ("please remember that this is a kettle", "teach", "kettle"),
        ("this one is called a tennis ball", "teach", "tennis ball"),
        ("I'm holding a toy car", "teach", "toy car"),
        ("what is this?", "query", None),
        ("what's this?", "query", None),
        ("WHAT IS THIS", "query", None),
        ("is this an apple?", "verify", "apple"),
        ("no, it's a pear", "correct", "pear"),
        ("it's not a cup, it's a glass", "correct", "glass"),
        ("yes", "confirm", None),
        ("that's right", "confirm", None),
        ("no", "deny", None),
        ("wrong", "deny", None),
        ("forget the apple", "forget", "apple"),
        ("what do you know?", "list", None),
        ("hello", "other", None),
        ("thanks", "other", None),
    ],
)
def test_examples_from_the_issue(text: str, intent: str, label: str | None) -> None:
    p = parse(text)
    assert (str(p.intent), p.label) == (intent, label)


@pytest.mark.parametrize(
    "text",
    [
        "the weather is nice today",
        "this is great",
        "this is so cool",
        "it's raining",
        "that's interesting",
        "this is taking forever",
        "it is what it is",
        "it's cold in here",
    ],
)
def test_chatter_never_teaches(text: str) -> None:
    assert parse(text).intent is Intent.OTHER


def test_parse_json_shape() -> None:
    d = parse("this is my red mug").as_dict()
    assert d == {
        "text": "this is my red mug",
        "intent": "teach",
        "label": "red mug",
        "confidence": d["confidence"],
    }
    assert 0.0 < d["confidence"] <= 1.0


def test_bare_answer_names() -> None:
    parser = UtteranceParser()
    parser.setup()
    assert parser.parse_name("a pear") == "pear"
    assert parser.parse_name("it's called a garlic press") == "garlic press"
    assert parser.parse_name("great") is None
    # a clause is no name: "would be a teapot" was once learned from "that would be a teapot"
    assert parser.parse_name("that would be a teapot") == "teapot"
    assert parser.parse_name("would be nice") is None
    assert parser.parse_name("should be fine") is None


@pytest.mark.parametrize(
    "text",
    # non-answers to "what is it?" (session 18: the first five were taken as names)
    ["umm well", "same as before", "sorry what", "huh", "dunno", "let me think", "no idea",
     "i don't know", "not sure", "give me a second", "whatever", "hang on a sec"],
)  # fmt: skip
def test_a_non_answer_is_no_name(text: str) -> None:
    parser = UtteranceParser()
    parser.setup()
    assert parser.parse_name(text) is None
    assert parser.parse_name("") is None


def test_parse_before_setup_is_an_error() -> None:
    with pytest.raises(RuntimeError, match="setup"):
        UtteranceParser().parse("this is an apple")


def test_unknown_language_is_a_clear_error() -> None:
    with pytest.raises(GrammarError, match="no grammar for language 'xx'"):
        UtteranceParser("xx").setup()


def test_grammar_file_errors(tmp_path: Path) -> None:
    bad = tmp_path / "g.yaml"
    bad.write_text("language: en\nnormalize: [\n", encoding="utf-8")
    with pytest.raises(GrammarError, match="not valid YAML"):
        UtteranceParser(grammar=bad).setup()
    bad.write_text("language: en\nnormalize: {fillers: [um, no]}\nintents: {}\n", encoding="utf-8")
    with pytest.raises(GrammarError, match="quote it"):
        UtteranceParser(grammar=bad).setup()
    bad.write_text(
        "language: en\nnormalize: {}\nintents: {greet: {data: [{sentences: [hi]}]}}\n",
        encoding="utf-8",
    )
    with pytest.raises(GrammarError, match="unknown intents"):
        UtteranceParser(grammar=bad).setup()
    with pytest.raises(GrammarError, match="cannot read"):
        UtteranceParser(grammar=tmp_path / "missing.yaml").setup()


@pytest.mark.parametrize("text", ["", "   ", "\n\t", "x" * 10_000, "🙂" * 50, "\u202e\u0000"])
def test_odd_inputs_are_other(text: str) -> None:
    p = parse(text)
    assert p.intent is Intent.OTHER and p.label is None


def test_overlong_text_is_not_matched() -> None:
    text = "this is an apple " + "and more " * (MAX_UTTERANCE_CHARS // 8)
    assert parse(text).intent is Intent.OTHER


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=200))
def test_fuzz_parse_never_raises(text: str) -> None:
    p = parse(text)
    assert p.intent in set(Intent)
    assert 0.0 <= p.confidence <= 1.0
    if p.intent not in NAMED_INTENTS:
        assert p.label is None
    else:
        assert p.label and p.label == p.label.strip()


@settings(max_examples=200, deadline=None)
@given(
    st.lists(
        st.sampled_from(
            [
                "this",
                "is",
                "a",
                "an",
                "the",
                "my",
                "no",
                "yes",
                "what",
                "not",
                "it's",
                "um",
                "forget",
                "apple",
                "red",
                "mug",
                "these",
                "are",
                "that's",
                "right",
                ",",
                "?",
            ]
        ),
        max_size=12,
    )
)
def test_fuzz_grammar_words(words: list[str]) -> None:
    p = parse(" ".join(words))
    if p.label is not None:
        assert p.label.split()[0] not in {"a", "an", "the", "my", "um"}


@needs_wordnet
def test_chatter_shaped_like_teaching_never_teaches() -> None:
    # 46 lines written before the lexicon existed; measured before it: 41 of them taught.
    lines = yaml.safe_load((DATA / "chatter_en.yaml").read_text(encoding="utf-8"))["chatter"]
    assert len(lines) >= 40
    teaches = [t for t in lines if parse(t).intent in NAMED_INTENTS and parse(t).label]
    assert teaches == []


@pytest.mark.parametrize(
    ("text", "label"),
    [
        ("this is another view of the cup", "cup"),
        ("here is the back of the cup", "cup"),
        ("this is the other side of the mug", "mug"),
        ("that is my cup as well", "cup"),
        ("it is the same cup", "cup"),
        ("another cup", "cup"),
        ("this is a side table", "side table"),
        ("this is a back scratcher", "back scratcher"),
    ],
)
def test_more_views_of_an_object_name_the_object(text: str, label: str) -> None:
    """Found by the lead (session 19) trying how people show a known object again: "view of
    the cup" and "cup as well" were learned as names."""
    assert parse(text).label == label


@pytest.mark.parametrize(
    ("text", "label"),
    [
        ("this is a cup for my coffee", "cup"),
        ("this is a cup with a handle", "cup"),
        ("that is the cup you saw before", "cup"),
        ("this is a cup but it is broken", "cup"),
        ("this is a cup that i bought yesterday", "cup"),
        ("this is a glass of water", "glass of water"),
        ("this is a cup or maybe a mug", None),
        ("this is kind of like a bowl", None),
    ],
)
def test_a_description_after_the_name_is_not_the_name(text: str, label: str | None) -> None:
    """Found by the lead (session 19): "cup for my coffee" and "like a bowl" were learned as
    names; a hedge ("or maybe", "like") means the person is not sure, so nothing is taught."""
    p = parse(text)
    assert p.label == label and (label is not None or p.intent not in NAMED_INTENTS)


@pytest.mark.parametrize(
    "text", ["this is a good robot", "you are such a clever robot", "that is a good boy"]
)
def test_praise_of_the_robot_is_not_a_teach(text: str) -> None:
    p = parse(text)
    assert not (p.intent in NAMED_INTENTS and p.label) and p.kind == "praise"
    assert parse("this is a toy robot").label == "toy robot"


@needs_wordnet
@pytest.mark.parametrize("text", ["this is my kitchen", "this is the living room", "a bathroom"])
def test_a_room_is_asked_back(text: str) -> None:
    p = parse(text)
    assert p.label is None and p.surprising is not None


@needs_wordnet
@pytest.mark.parametrize(
    ("text", "label"),
    [("this is a toy house", "toy house"), ("this is a dollhouse", "dollhouse"),
     ("this is the door", "door"), ("this is a tent", "tent"), ("this is a temple", "temple"),
     ("this is my house", "house")],
)  # fmt: skip
def test_things_named_like_places_are_still_taught(text: str, label: str) -> None:
    assert parse(text).label == label


@pytest.mark.parametrize(
    ("text", "intent", "label"),
    [
        ("look at this, a pencil sharpener", "teach", "pencil sharpener"),
        ("see this? it's a cheese grater", "teach", "cheese grater"),
        ("what is this, a pear?", "query", None),  # a question never teaches
        ("this is a cup, no wait, a mug", "teach", "mug"),  # the person's own repair
        ("this is a cup. no, a mug", "teach", "mug"),
        ("no, it's a cup, sorry, a mug", "correct", "mug"),
        ("this is it. no.", "other", None),
        ("the weather is nice today. yes.", "other", None),
        ("this is an apple, a red one", "teach", "apple"),
        ("this is an apple, you know, the fruit", "teach", "apple"),
        ("no no no, that is a saucepan", "correct", "saucepan"),
        ("well, hello, there", "other", None),
        ("this is the best day ever", "other", None),
        ("that's a lot of stuff", "other", None),
    ],
)
def test_clauses_are_tried_when_the_whole_matches_nothing(
    text: str, intent: str, label: str | None
) -> None:
    p = parse(text)
    assert (str(p.intent), p.label) == (intent, label)
    assert p.text == text


@needs_wordnet
@pytest.mark.parametrize(
    ("text", "intent", "label"),
    [
        ("no wait", "deny", None),
        ("wait, no", "deny", None),
        ("what is this please", "query", None),
        ("what do you know please", "list", None),
        ("I want you to learn this, it's a saucer", "teach", "saucer"),
        ("this is also my mug", "teach", "mug"),
        ("call it a cup instead", "correct", "cup"),
        ("this is my favourite", "other", None),
        ("it's a beautiful day", "other", None),
        ("this is a stapler", "teach", "stapler"),
        ("this is my lego", "teach", "lego"),
        ("this is block 3", "teach", "block 3"),
    ],
)
def test_issue_12_parse_gaps(text: str, intent: str, label: str | None) -> None:
    p = parse(text)
    assert (str(p.intent), p.label) == (intent, label)


@needs_wordnet
def test_a_surprising_name_is_kept_for_asking_back() -> None:
    assert parse("this is my gift").surprising == "gift"
    assert parse("this is a mug").surprising is None


@needs_wordnet
def test_a_name_with_no_sense_one_could_hold_is_chatter_not_asked() -> None:
    """Issue 23 (the outside tester): "Is it really called a shame?" with a toy in view. A
    name whose WordNet noun senses include nothing one can hold (a feeling, a time, an act)
    is chatter; one with some such sense, or unknown to WordNet, may be asked back."""
    for text in ("what a shame", "this is a shame", "it's a beautiful day", "this is my favourite",
                 "that's my neighbour at the window"):  # fmt: skip
        p = parse(text)
        assert p.surprising is None and p.label is None, text
    for text, name in (("this is a ticket", "ticket"), ("that's a relief", "relief")):
        assert parse(text).surprising == name


def test_the_lexicon_can_be_switched_off() -> None:
    p = UtteranceParser(lexicon="none")
    p.setup()
    assert p.parse("this is my favourite").label == "favourite"
    assert p.parse("this is one of my socks").label == "socks"  # no singular without it


@needs_wordnet
def test_one_of_several_is_named_in_the_singular() -> None:
    from teachbot.dialogue.lexicon import WordNetLexicon

    lexicon = WordNetLexicon()
    lexicon.setup()
    pairs = {"socks": "sock", "knives": "knife", "boxes": "box", "batteries": "battery",
             "brushes": "brush", "sock": "sock", "glass": "glass", "bus": "bus",
             "scissors": "scissors", "pants": "pants", "glasses": "glasses",
             "zorbles": "zorbles"}  # fmt: skip
    assert {w: lexicon.singular(w) for w in pairs} == pairs
    # only a partitive makes the singular: "these are my socks" names the pair
    assert parse("these are my socks").label == "socks"
    assert parse("this is one of my socks").label == "sock"
    assert parse("it's one of the many spoons").label == "spoon"
    assert parse("this is one of those things").label is None
    assert parse("this is another of my socks").label == "sock"
    assert parse("it's a cup of course").label == "cup"


@pytest.mark.parametrize(
    ("text", "old", "new"),
    [
        ("call the jar a vase", "jar", "vase"),
        ("rename the jar to vase", "jar", "vase"),
        ("the jar is actually a vase", "jar", "vase"),
        ("my mug should be called cuppy", "mug", "cuppy"),
        ("please change the name of the red block to brick", "red block", "brick"),
    ],
)
def test_renames_name_the_old_and_the_new(text: str, old: str, new: str) -> None:
    p = parse(text)
    assert (p.intent, p.kind, p.wrong_label, p.label) == (Intent.CORRECT, "rename", old, new)


@pytest.mark.parametrize(
    "text", ["call it a vase instead", "no, it's a vase", "this is actually a vase"]
)
def test_corrections_of_this_object_are_no_renames(text: str) -> None:
    p = parse(text)
    assert p.intent is Intent.CORRECT and p.kind is None and p.label == "vase"
