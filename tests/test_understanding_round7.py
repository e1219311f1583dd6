"""Round 7 (session 23): an outside tester's findings as classes, with the dev set written
before the changes (tests/data/phrasings_en_round7_dev.yaml, first run 11/42), and the rule
that a name with no holdable sense is chatter, not asked back."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from teachbot.dialogue.understanding import parse

DATA = Path(__file__).parent / "data"
ROUND7 = yaml.safe_load((DATA / "phrasings_en_round7_dev.yaml").read_text("utf-8"))["phrasings"]

needs_wordnet = pytest.mark.skipif(
    not Path("/usr/share/wordnet/index.noun").is_file(),
    reason="needs WordNet 3.0 in /usr/share/wordnet (apt install wordnet-base)",
)


@needs_wordnet
@pytest.mark.parametrize("e", ROUND7, ids=[e["text"] for e in ROUND7])
def test_round7_dev_phrasing(e: dict) -> None:
    p = parse(e["text"])
    assert (str(p.intent), p.label) == (e["intent"], e["label"])
    if "kind" in e:
        assert p.kind == e["kind"]


@needs_wordnet
def test_chatter_with_no_holdable_sense_is_seldom_asked_back() -> None:
    """Before session 23, 143 of the 297 chatter lines got "Is it really called ...?" with an
    object shown; after, 43 (the rest have a sense one could hold: "a long story"). Session 24:
    46, of them three taught before ("the tip of the iceberg", "the way the cookie crumbles")."""
    lines = []
    for path in sorted(DATA.glob("chatter_en*.yaml")):
        if any(f"round{n}" in path.name for n in range(8, 100)):
            continue  # written later (the 297 lines of session 23 are counted)
        doc = yaml.safe_load(path.read_text("utf-8"))["chatter"]
        lines += doc if isinstance(doc, list) else [x for v in doc.values() for x in v]
    asked = [t for t in lines if parse(t).surprising is not None]
    assert len(asked) <= 48, asked  # session 25: +2 taught before ("that's the doorbell",
    # "it's easy peasy": a thing heard going off, a verdict)


@needs_wordnet
@pytest.mark.parametrize(
    ("text", "label"),
    [
        ("this is my old phone, a nokia", "nokia"),
        ("here is a little present, a yoyo", "yoyo"),
        ("this is Rex, a dog", "rex"),
        ("that's a lamp, a tall one", "lamp"),
    ],
)
def test_an_appositive_names_the_thing_unless_the_first_name_is_proper(
    text: str, label: str
) -> None:
    assert parse(text).label == label
