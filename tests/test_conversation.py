"""The dialogue state machine: its table, its loops, and the memory actions behind them."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from dialogue.conversation import (
    STATES,
    TRANSITIONS,
    Conversation,
    DialogueSettings,
    mermaid_diagram,
    with_article,
)
from dialogue.fusion import Fusion, Mode
from dialogue.replies import Replies, ReplyError
from dialogue.understanding import UtteranceParser, parse
from memory.learners import make_learner
from memory.store import MemoryStore, MemoryStoreError
from perception.events import ObjectView

ROOT = Path(__file__).resolve().parents[1]

APPLE = np.array([1.0, 0.0, 0.0, 0.0])
PEAR = np.array([0.0, 1.0, 0.0, 0.0])
MUG = np.array([0.0, 0.0, 1.0, 0.0])


def view(name: str, x: np.ndarray) -> ObjectView:
    return ObjectView(name, vector=x + 0.01 * np.random.default_rng(len(name)).random(4))


def make(memory: object | None = None, seed: int = 0) -> Conversation:
    parser = UtteranceParser()
    parser.setup()
    replies = Replies(seed=seed)
    replies.setup()
    mem = memory if memory is not None else make_learner("incremental", distance="euclidean")
    return Conversation(mem, replies, parser, DialogueSettings(view_timeout=5.0))  # type: ignore[arg-type]


def say(c: Conversation, text: str, *views: ObjectView, now: float = 0.0):
    p = parse(text)
    modes = {"teach": Mode.TEACH, "correct": Mode.TEACH, "query": Mode.QUERY, "verify": Mode.VERIFY}
    mode = modes.get(str(p.intent), Mode.DIALOGUE)
    if mode is not Mode.DIALOGUE and not views:
        mode = Mode.CLARIFY
    return c.handle(p, Fusion(mode, tuple(views)), now)


def test_table_names_real_guards_and_actions() -> None:
    for trigger, sources, dest, guards, action in TRANSITIONS:
        assert set(sources) <= set(STATES) and (dest is None or dest in STATES), trigger
        assert callable(getattr(Conversation, action)), action
        for guard in guards:
            assert callable(getattr(Conversation, guard.lstrip("!"))), guard


def test_every_state_is_reachable_and_can_return_to_idle() -> None:
    dests = {d for _, _, d, _, _ in TRANSITIONS if d}
    assert dests == set(STATES)
    for state in STATES:
        assert any(state in s and d == "idle" for _, s, d, _, _ in TRANSITIONS), state


def test_docs_diagram_is_drawn_from_the_table() -> None:
    diagram = mermaid_diagram()
    for state in STATES:
        assert f'state "{state}"' in diagram
    doc = (ROOT / "docs" / "dialogue.md").read_text(encoding="utf-8")
    assert diagram in doc, (
        "docs/dialogue.md is stale: run `teachbot diagram --out docs/dialogue.md`"
    )


def test_teach_then_query() -> None:
    c = make()
    d = say(c, "this is an apple", view("a1", APPLE))
    assert d.action == "learn_views" and d.changes[0].label == "apple" and c.state == "idle"
    say(c, "this is a pear", view("p1", PEAR))
    d = say(c, "what is this?", view("a2", APPLE))
    assert d.answer == "apple" and "apple" in d.replies[0].text and c.state == "idle"


def test_teach_waits_for_the_view_then_asks_then_gives_up() -> None:
    c = make()
    d = say(c, "this is a mug", now=0.0)
    assert c.state == "awaiting_view" and not d.replies and not d.changes
    assert c.tick(4.0) is None
    asked = c.tick(5.0)
    assert asked is not None and asked.action == "ask_for_view" and c.state == "awaiting_view"
    gave_up = c.tick(10.5)
    assert gave_up is not None and gave_up.action == "give_up_view" and c.state == "idle"
    assert "mug" not in c.memory.labels()


def test_view_after_the_words_finishes_the_teach() -> None:
    c = make()
    say(c, "this is a mug", now=0.0)
    d = c.resume_with_views([view("m1", MUG)], now=1.0)
    assert d is not None and d.changes[0].label == "mug" and c.state == "idle"


def test_unsure_answer_confirmed_teaches_the_guess() -> None:
    c = make()
    say(c, "this is an apple", view("a1", APPLE))
    say(c, "this is a pear", view("p1", PEAR))
    say(c, "this is a mug", view("m1", MUG))
    between = ObjectView("x", vector=np.array([0.6, 0.5, 0.0, 0.0]))
    d = say(c, "what is this?", between)
    assert c.state == "awaiting_confirmation" and d.answer == "apple"
    d = say(c, "yes")
    assert c.state == "idle" and [ch.label for ch in d.changes] == ["apple"]


def test_unsure_answer_denied_asks_and_the_bare_name_teaches() -> None:
    c = make()
    say(c, "this is an apple", view("a1", APPLE))
    say(c, "this is a pear", view("p1", PEAR))
    between = ObjectView("x", vector=np.array([0.6, 0.5, 0.0, 0.0]))
    say(c, "what is this?", between)
    say(c, "no")
    assert c.state == "awaiting_label"
    d = say(c, "a quince")
    assert d.trigger == "named" and d.changes[0].label == "quince" and c.state == "idle"


def test_unknown_object_asks_for_its_name() -> None:
    learner = make_learner("incremental", distance="euclidean", unknown_threshold=0.5)
    c = make(learner)
    say(c, "this is an apple", view("a1", APPLE))
    d = say(c, "what is this?", view("m1", MUG))
    assert d.answer is None and d.unknown and c.state == "awaiting_label"
    d = say(c, "it's a mug")
    assert d.changes[0].label == "mug" and c.state == "idle"


def test_query_on_an_empty_memory() -> None:
    c = make()
    d = say(c, "what is this?", view("a1", APPLE))
    assert d.answer is None and c.state == "awaiting_label"
    assert d.replies[0].key == "empty_memory"


def test_correction_after_a_new_teach_relabels(tmp_path: Path) -> None:
    c = make()  # a bare learner: no rollback, the new label is renamed
    say(c, "this is an apple", view("p1", PEAR))
    d = say(c, "no, it's a pear")
    assert d.changes[0].op == "relabel" and sorted(c.memory.labels()) == ["pear"]


def test_correction_after_teaching_a_known_label_takes_the_view_back(tmp_path: Path) -> None:
    store = MemoryStore.open(tmp_path / "m.sqlite", params={"distance": "euclidean"})
    c = make(store)
    say(c, "this is an apple", view("a1", APPLE))
    before = store.learner.label_state("apple")
    say(c, "this is an apple", view("p1", PEAR))  # a slip: the pear taught as apple
    d = say(c, "no, it's a pear")
    assert [ch.op for ch in d.changes] == ["rollback", "learn"]
    after = store.learner.label_state("apple")
    assert np.array_equal(before["centroids"], after["centroids"])
    assert sorted(store.labels()) == ["apple", "pear"]
    store.close()


def test_deny_after_teach_takes_it_back_and_asks(tmp_path: Path) -> None:
    store = MemoryStore.open(tmp_path / "m.sqlite", params={"distance": "euclidean"})
    c = make(store)
    say(c, "this is a kettle", view("a1", APPLE))
    d = say(c, "no")
    assert d.changes[0].op == "rollback" and store.labels() == [] and c.state == "awaiting_label"
    d = say(c, "an apple")
    assert store.labels() == ["apple"]
    store.close()


def test_rollback_is_refused_after_another_change(tmp_path: Path) -> None:
    store = MemoryStore.open(tmp_path / "m.sqlite", params={"distance": "euclidean"})
    cp = store.checkpoint("apple")
    store.learn_one(APPLE, "apple")
    store.learn_one(PEAR, "pear")
    with pytest.raises(MemoryStoreError, match="changed in between"):
        store.rollback(cp)
    assert sorted(store.labels()) == ["apple", "pear"]
    store.close()


def test_forget_and_list() -> None:
    c = make()
    say(c, "this is an apple", view("a1", APPLE))
    say(c, "this is a pear", view("p1", PEAR))
    d = say(c, "what do you know?")
    assert "apple and pear" in d.replies[0].text
    d = say(c, "forget the apple")
    assert d.changes[0].op == "forget" and c.memory.labels() == ["pear"]
    d = say(c, "forget the unicorn")
    assert not d.changes and "unicorn" in d.replies[0].text


def test_verify_yes_and_no() -> None:
    c = make()
    say(c, "this is an apple", view("a1", APPLE))
    say(c, "this is a pear", view("p1", PEAR))
    assert say(c, "is this an apple?", view("a2", APPLE)).replies[0].key == "verify_yes"
    d = say(c, "is this an apple?", view("p2", PEAR))
    assert d.replies[0].key == "verify_no" and d.answer == "pear"


def test_replies_are_deterministic_under_a_seed() -> None:
    def session(seed: int) -> list[str]:
        c = make(seed=seed)
        out = []
        for i, (text, x) in enumerate(
            [("this is an apple", APPLE), ("this is a pear", PEAR), ("this is a mug", MUG)] * 3
        ):
            out += [r.text for r in say(c, text, view(f"v{i}", x)).replies]
            out += [r.text for r in say(c, "hello").replies]
        return out

    assert session(1) == session(1)
    assert session(1) != session(2)


def test_reply_file_errors(tmp_path: Path) -> None:
    bad = tmp_path / "r.yaml"
    bad.write_text('answer: ["It\'s {nonsense}."]\n', encoding="utf-8")
    with pytest.raises(ReplyError, match="unknown placeholder"):
        Replies(path=bad).setup()
    bad.write_text("answer: []\n", encoding="utf-8")
    with pytest.raises(ReplyError, match="non-empty list"):
        Replies(path=bad).setup()


def test_articles() -> None:
    assert with_article("apple") == "an apple"
    assert with_article("pear") == "a pear"
    assert with_article("glasses") == "glasses"
