"""The dialogue state machine: its table, its loops, and the memory actions behind them."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from teachbot.dialogue.conversation import (
    STATES,
    TRANSITIONS,
    Conversation,
    DialogueSettings,
    mermaid_diagram,
    with_article,
)
from teachbot.dialogue.fusion import Fusion, Mode
from teachbot.dialogue.replies import Replies, ReplyError
from teachbot.dialogue.understanding import UtteranceParser, parse
from teachbot.memory.learners import make_learner
from teachbot.memory.store import MemoryStore, MemoryStoreError
from teachbot.perception.events import ObjectView

ROOT = Path(__file__).resolve().parents[1]

APPLE = np.array([1.0, 0.0, 0.0, 0.0])
PEAR = np.array([0.0, 1.0, 0.0, 0.0])
MUG = np.array([0.0, 0.0, 1.0, 0.0])
PLUM = np.array([0.0, 0.0, 0.0, 1.0])

#: The chatter rule needs WordNet 3.0 (Debian's wordnet-base); without it teachbot runs with
#: ``dialogue.lexicon: auto`` falling back to no lexicon, and these checks cannot hold.
needs_wordnet = pytest.mark.skipif(
    not Path("/usr/share/wordnet/index.noun").is_file(),
    reason="needs WordNet 3.0 in /usr/share/wordnet (apt install wordnet-base)",
)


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
    assert c.state == "awaiting_view" and not d.changes
    assert [r.key for r in d.replies] == ["wait_view"] and "mug" in d.replies[0].text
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
    d = say(c, "no, that's wrong")
    assert d.changes[0].op == "rollback" and store.labels() == [] and c.state == "awaiting_label"
    d = say(c, "an apple")
    assert store.labels() == ["apple"]
    store.close()


def test_a_bare_no_after_another_side_answers_that_question(tmp_path: Path) -> None:
    """ "Got it: kettle. Can you show me another side of it?" - "no, sorry, I have to go":
    the question is answered, the kettle kept (it used to be taken back)."""
    for text in ("no, sorry, I have to go now", "nope"):
        c = make()
        say(c, "this is a kettle", view("a1", APPLE))
        d = say(c, text)
        assert d.action == "stop_asking_sides" and not d.changes, text
        assert c.memory.labels() == ["kettle"]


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


# -- the pending-state rules (docs/dialogue.md, "What a new utterance does to what waits") --


def _learned(d: object) -> list[tuple[str, tuple[str, ...]]]:
    return [(c.label, c.views) for c in d.changes if c.op == "learn"]  # type: ignore[attr-defined]


def test_a_waiting_name_does_not_take_an_object_that_brings_its_own_name() -> None:
    c = make()
    say(c, "this is a strawberry")
    assert c.state == "awaiting_view"
    d = say(c, "this is a green pepper", view("p1", PEAR))
    assert _learned(d) == [("green pepper", ("p1",))] and c.state == "idle"
    assert any("strawberry" in r.text for r in d.replies)  # "I'll leave the strawberry..."
    assert "strawberry" not in c.memory.labels()


def test_a_waiting_name_does_not_swallow_a_question() -> None:
    c = make()
    say(c, "this is a mug", view("m1", MUG), view("m2", MUG))
    say(c, "it's a kettle")
    d = say(c, "what is this?", view("a1", APPLE))
    assert d.trigger == "query" and not d.changes and "kettle" not in c.memory.labels()


def test_an_unanswered_what_is_it_is_not_merged_into_the_next_teach() -> None:
    c = make()
    say(c, "this is an apple", view("a1", APPLE), view("a2", APPLE))
    say(c, "this is a pear", view("p1", PEAR), view("p2", PEAR))
    say(c, "what is this?", view("m1", MUG))
    assert c.state in ("awaiting_label", "awaiting_confirmation")  # m1 waits for its name
    d = say(c, "this is a mug", view("m2", MUG))
    assert _learned(d) == [("mug", ("m2",))]


@needs_wordnet
def test_a_bare_name_answers_what_is_it_with_the_waiting_view() -> None:
    c = make()
    say(c, "this is an apple", view("a1", APPLE), view("a2", APPLE))
    say(c, "this is a pear", view("p1", PEAR), view("p2", PEAR))
    say(c, "what is this?", view("m1", MUG))
    assert _learned(say(c, "hmm let me think")) == []
    assert _learned(say(c, "it's a good question")) == []
    assert _learned(say(c, "a mug")) == [("mug", ("m1",))]


@needs_wordnet
def test_a_question_while_a_guess_waits_is_answered_not_taken_as_a_name() -> None:
    c = make()
    say(c, "this is an apple", view("a1", APPLE), view("a2", APPLE))
    d = say(c, "this is my gift", view("f1", MUG))
    assert c.state == "awaiting_confirmation" and not d.changes
    assert "gift" in d.replies[0].text and "?" in d.replies[0].text
    d = say(c, "what is this?", view("a3", APPLE))
    assert d.answer == "apple" and not d.changes and c.state == "idle"


@needs_wordnet
def test_a_name_asked_back_is_learned_on_yes_and_dropped_on_no() -> None:
    c = make()
    say(c, "this is my gift", view("f1", MUG), view("f2", MUG))
    assert _learned(say(c, "yes")) == [("gift", ("f1", "f2"))]
    say(c, "this is my mystery", view("l1", APPLE), view("l2", APPLE))
    d = say(c, "no")
    assert not d.changes and c.state == "idle" and "mystery" not in c.memory.labels()


@needs_wordnet
def test_chatter_without_an_object_gets_a_reply_and_waits_for_nothing() -> None:
    c = make()
    d = say(c, "it's a beautiful day")
    assert c.state == "idle" and d.replies and not d.changes


def test_after_one_view_it_asks_for_another_side_and_learns_it() -> None:
    c = make()
    d = say(c, "this is a mug", view("m1", MUG), now=0.0)
    assert [r.key for r in d.replies] == ["learned_new", "ask_turn"]
    more = c.more_views([view("m2", MUG)], now=2.0)
    assert more is not None and _learned(more) == [("mug", ("m2",))]
    say(c, "what do you know", now=3.0)  # moving on ends the collecting
    assert c.more_views([view("a1", APPLE)], now=4.0) is None


def test_a_silent_view_of_another_known_object_is_not_taken_as_another_side() -> None:
    c = make()
    say(c, "this is an apple", view("a1", APPLE), view("a2", APPLE))
    say(c, "this is a mug", view("m1", MUG))
    d = c.more_views([view("a3", APPLE)], now=1.0)
    assert d is not None and not d.changes and d.action == "stop_more_views"
    assert c.more_views([view("m2", MUG)], now=2.0) is None  # collecting has stopped


def test_with_one_object_known_a_silent_unlike_view_is_not_its_side() -> None:
    """With one object known, every view's nearest object is that one: a silent view far
    from it (beyond the open-set threshold, 1.5 times) is not taken as its other side."""
    c = make()
    say(c, "this is a mug", view("m1", MUG))
    d = c.more_views([view("a1", APPLE)], now=1.0)
    assert d is not None and not d.changes and c.memory.labels() == ["mug"]


def test_a_silent_view_a_little_beyond_the_threshold_is_asked_about() -> None:
    """Within the open-set threshold of the object just taught a silent view is its side;
    between 1 and 1.5 times it the robot asks ("Is this the mug from another side?"): a
    tomato held up after the mug was added to the mug without a question."""
    for answer, labels, views in (("yes", ["mug"], 2), ("no", ["mug"], 1)):
        c = make()
        say(c, "this is a mug", view("m1", MUG))
        t = c.memory.recognize(MUG).threshold
        near = ObjectView("m2", vector=MUG + np.array([0.5 * t, 0, 0, 0]))
        further = ObjectView("t1", vector=MUG + np.array([0, 1.2 * t, 0, 0]))
        d = c.more_views([near], now=1.0)
        assert d is not None and d.action == "learn_more_views"
        d = c.more_views([further], now=2.0)
        assert d is not None and d.action == "ask_if_side" and not d.changes
        assert c.state == "awaiting_confirmation"
        d = say(c, answer, now=3.0)
        learned = [ch.views for ch in d.changes if ch.op == "learn"]
        assert c.memory.labels() == labels and learned == ([("t1",)] if views == 2 else []), answer


def test_an_answer_shown_with_another_object_names_that_one() -> None:
    """ "What is it?" about one object; the person shows another and names it: the name is
    the new one's, the object asked about is left (both were learned under it)."""
    c = make()
    say(c, "this is an apple", view("a1", APPLE), view("a2", APPLE))
    d = say(c, "what is this?", view("m1", MUG))
    assert c.state == "awaiting_label"
    d = say(c, "a plum", view("u1", PLUM))
    assert [(ch.label, ch.views) for ch in d.changes] == [("plum", ("u1",))]
    assert "dropped_pending" in [r.key for r in d.replies]


def test_a_name_after_another_object_was_shown_while_waiting_names_that_one() -> None:
    """ "What is it?" about a mug; the person shows a plum with words the robot cannot act on
    ("and this is"), then says the name with nothing shown: the name is the plum's (the
    mug's view was learned under it)."""
    c = make()
    say(c, "this is an apple", view("a1", APPLE), view("a2", APPLE))
    say(c, "what is this?", view("m1", MUG))
    assert c.state == "awaiting_label"
    say(c, "oh look at that", view("u1", PLUM), now=1.0)
    d = say(c, "no it's a plum", now=2.0)
    assert [(ch.label, ch.views) for ch in d.changes] == [("plum", ("u1",))]


def test_a_verify_with_a_describing_word_asks_about_the_known_object() -> None:
    """ "is this the orange mug?" about the mug (learned as "mug"): yes, not "I don't think
    so. It looks like a mug to me"."""
    c = make()
    say(c, "this is a mug", view("m1", MUG), view("m2", MUG))
    say(c, "this is an apple", view("a1", APPLE), view("a2", APPLE))
    d = say(c, "is this the orange mug?", view("m3", MUG))
    assert d.action == "give_verdict" and d.replies[0].key == "verify_yes", d.replies
    d = say(c, "is this the green apple?", view("m4", MUG))
    assert d.replies[0].key == "verify_no", d.replies


def test_a_view_like_the_object_just_taught_while_waiting_for_the_next_is_asked() -> None:
    """ "this is a mug" (one view), "and this is a pear" with nothing shown, then the mug's
    other side: "is this still the mug?" - yes: the mug's side, and the pear still waited
    for (it used to be learned as the pear)."""
    c = make()
    say(c, "this is a mug", view("m1", MUG))
    say(c, "and this is a pear", now=1.0)
    assert c.state == "awaiting_view"
    d = c.resume_with_views([view("m2", MUG)], now=1.5)
    assert d is not None and d.action == "ask_side_or_new" and not d.changes
    d = say(c, "yes", now=3.0)
    assert [ch.label for ch in d.changes] == ["mug"] and c.state == "awaiting_view"
    d = c.resume_with_views([view("p1", PEAR)], now=4.0)
    assert d is not None and [(ch.label, ch.views) for ch in d.changes] == [("pear", ("p1",))]


def test_no_side_is_asked_for_after_several_views() -> None:
    c = make()
    d = say(c, "this is a mug", view("m1", MUG), view("m2", MUG))
    assert [r.key for r in d.replies] == ["learned_new"]
    assert c.more_views([view("a1", APPLE)], now=1.0) is None


def test_undo_that_takes_the_last_teach_back() -> None:
    c = make()
    say(c, "this is an apple", view("a1", APPLE), view("a2", APPLE))
    say(c, "this is a lamp", view("p1", PEAR), view("p2", PEAR))
    d = say(c, "undo that")
    assert d.action == "undo_last" and c.state == "idle"
    assert sorted(c.memory.labels()) == ["apple"]
    assert say(c, "undo that").action == "say_nothing_to_undo"


def test_undo_after_a_rename_takes_the_rename_back() -> None:
    """The last change was the rename, not the teach before it: "scratch that" used to
    forget the pear and keep the damson."""
    c = make()
    say(c, "this is a plum", view("u1", PLUM), view("u2", PLUM))
    say(c, "this is a pear", view("p1", PEAR), view("p2", PEAR))
    say(c, "from now on call the plum a damson")
    d = say(c, "scratch that")
    assert d.action == "undo_last"
    assert [(ch.op, ch.label, ch.old_label) for ch in d.changes] == [("relabel", "plum", "damson")]
    assert sorted(c.memory.labels()) == ["pear", "plum"]
    assert say(c, "undo that").action == "say_nothing_to_undo"


def test_call_it_x_instead_renames_the_last_teach() -> None:
    c = make()
    say(c, "this is a mug", view("m1", MUG), view("m2", MUG))
    say(c, "call it a cup instead")
    assert c.memory.labels() == ["cup"]


def test_no_wait_denies_the_last_teach() -> None:
    c = make()
    say(c, "this is a cup", view("m1", MUG), view("m2", MUG))
    d = say(c, "no wait")
    assert c.state == "awaiting_label" and d.trigger == "deny"
    assert _learned(say(c, "a bowl")) == [("bowl", ("m1", "m2"))]


def test_unsure_between_two_known_objects_names_both() -> None:
    c = make()
    say(c, "this is an apple", view("a1", APPLE), view("a2", APPLE))
    say(c, "this is a pear", view("p1", PEAR), view("p2", PEAR))
    # a little nearer the apple (the exact midpoint is as far from both as an unknown object)
    between = ObjectView("x", vector=0.55 * APPLE + 0.45 * PEAR)
    d = say(c, "what is this?", between)
    assert c.state == "awaiting_confirmation"
    text = d.replies[0].text
    assert "apple" in text and "pear" in text, text


def test_small_talk_gets_natural_replies() -> None:
    c = make()
    assert say(c, "great job").replies[0].key == "praise"
    assert say(c, "how are you?").replies[0].key == "how_are_you"
    assert say(c, "thanks, that's all for today").replies[0].key == "goodbye"


def test_a_memory_server_out_of_reach_is_said_plainly_and_changes_nothing() -> None:
    """A fleet memory whose server is unreachable refuses changes whole (memory.postgres);
    the robot says it cannot learn now, keeps answering, and learns nothing half-way."""
    from teachbot.memory.persistence import MemoryUnavailableError

    class Cut:
        def __init__(self) -> None:
            self.inner = make_learner("incremental", distance="euclidean")
            self.online = True

        def learn_one(self, x: np.ndarray, label: str) -> None:
            if not self.online:
                raise MemoryUnavailableError("cannot learn right now: the server is away")
            self.inner.learn_one(x, label)

        def __getattr__(self, name: str) -> object:
            return getattr(self.inner, name)

    memory = Cut()
    c = make(memory)
    say(c, "this is an apple", view("a1", APPLE))
    memory.online = False
    d = say(c, "this is a pear", view("p1", PEAR))
    assert d.action == "memory_unavailable" and d.changes == () and c.state == "idle"
    assert "right now" in d.replies[0].text
    assert memory.labels() == ["apple"]
    d = say(c, "what is this?", view("a2", APPLE))
    assert d.answer == "apple"


def test_a_known_object_is_renamed_by_its_name() -> None:
    c = make()
    say(c, "this is a jar", view("j1", APPLE))
    say(c, "this is a pear", view("p1", PEAR))
    d = say(c, "call the jar a vase")
    assert d.trigger == "rename" and d.action == "rename_named" and c.state == "idle"
    assert [(ch.op, ch.label, ch.old_label) for ch in d.changes] == [("relabel", "vase", "jar")]
    assert sorted(c.memory.labels()) == ["pear", "vase"]
    assert say(c, "what is this?", view("j2", APPLE)).answer == "vase"
    # an unknown old name changes nothing; "call it X" corrects the last answer (j2), as before
    d = say(c, "rename the teapot to kettle")
    assert d.action == "rename_named" and not d.changes and d.replies[0].key == "rename_unknown"
    d = say(c, "call it a plum instead")
    assert d.trigger == "correct" and d.action == "learn_answered_as_label"
    assert [(ch.op, ch.label, ch.views) for ch in d.changes] == [("learn", "plum", ("j2",))]
    assert sorted(c.memory.labels()) == ["pear", "plum", "vase"]


def test_a_doubtful_name_for_the_object_asked_about_is_a_yes_no_question() -> None:
    """ "What is it?" - "it's a fork" (heard unsure) - "Sorry, was that a fork?" - "yes": the
    yes learns the fork (it was "What is it, then?": the robot kept waiting for a name)."""
    for answer, learned, state in (("yes", ["fork"], "idle"), ("no", [], "awaiting_label")):
        c = make()
        assert say(c, "what is this?", view("q1", APPLE)).action == "ask_label_unknown"
        d = c.handle(parse("it is a fork"), Fusion(Mode.DIALOGUE, ()), 1.0, heard=0.2)
        assert d.action == "ask_heard_pending" and c.state == "awaiting_confirmation"
        say(c, answer, now=2.0)
        assert c.memory.labels() == learned and c.state == state, answer


@pytest.mark.parametrize(
    "answer",
    ["no, I can't turn it", "no sorry it doesn't turn", "no, I don't have another one", "nope"],
)
def test_no_i_cannot_to_another_side_keeps_the_object(answer: str) -> None:
    """ "Can you show me another side of it?" - "no, I can't turn it": the tomato was taken
    back (the outside tester: 3 of 4 objects forgotten); "not a tomato" still is."""
    c = make()
    say(c, "this is a tomato", view("t1", APPLE))
    d = say(c, answer, now=1.0)
    assert d.action == "stop_asking_sides" and c.memory.labels() == ["tomato"], answer


def test_not_the_name_after_another_side_still_takes_it_back() -> None:
    c = make()
    say(c, "this is a tomato", view("t1", APPLE))
    assert say(c, "no, it's not a tomato", now=1.0).action == "undo_and_ask_label"


def test_never_mind_to_a_yes_no_question_lets_it_go() -> None:
    """ "Sorry, was that a fork?" - "never mind": the robot stops asking and learns nothing
    (it said "I'm not sure what you mean" and kept waiting for a yes)."""
    c = make()
    say(c, "what is this?", view("q1", APPLE))
    c.handle(parse("it is a fork"), Fusion(Mode.DIALOGUE, ()), 1.0, heard=0.2)
    assert c.state == "awaiting_confirmation"
    d = say(c, "never mind", now=2.0)
    assert d.action == "stop_waiting" and c.state == "idle" and c.memory.labels() == []
    say(c, "yes", now=3.0)
    assert c.memory.labels() == []


def test_undo_after_more_of_a_known_object_says_it_still_knows_it(tmp_path: Path) -> None:
    """ "undo that" after another side of the tomato took the side back but said "no
    tomato" (the tomato was still known)."""
    c = make(MemoryStore.open(tmp_path / "m.sqlite", params={"distance": "euclidean"}))
    say(c, "this is a tomato", view("t1", APPLE))
    say(c, "this is a tomato", view("t2", APPLE), now=1.0)
    d = say(c, "undo that", now=2.0)
    assert d.action == "undo_last" and [r.key for r in d.replies] == ["undone_views"]
    assert c.memory.labels() == ["tomato"]


def test_undo_minutes_later_or_after_a_change_elsewhere_takes_nothing_back() -> None:
    """The outside tester: "undo that" four minutes after a teach, or after the gallery's
    Rename, forgot the object taught (and left the gallery's merge)."""
    c = make()
    say(c, "this is a teapot", view("t1", APPLE))
    d = say(c, "undo that", now=200.0)
    assert d.action == "say_nothing_to_undo" and c.memory.labels() == ["teapot"]
    say(c, "this is a mug", view("m1", MUG), now=210.0)
    c.drop_last_change()  # e.g. PATCH /objects/lamp {"label": "bell"}
    d = say(c, "undo that", now=215.0)
    assert d.action == "say_nothing_to_undo" and sorted(c.memory.labels()) == ["mug", "teapot"]


def test_undo_after_a_forget_says_it_cannot_bring_it_back() -> None:
    """ "forget the fire truck" - "undo that": "There's nothing to undo." was untrue."""
    c = make()
    say(c, "this is a fire truck", view("f1", APPLE))
    say(c, "forget the fire truck", now=1.0)
    d = say(c, "undo that", now=2.0)
    assert d.action == "say_nothing_to_undo"
    assert "can't bring back the fire truck" in d.replies[0].text
    assert c.memory.labels() == []


def test_undo_after_another_object_was_shown_asks_what_to_take_back() -> None:
    """ "and this is a yoyo" (learned), [a tape shown] "um first aid tape this one" (not
    understood), "oh wait undo that": the person may mean the tape, so the robot asks before
    taking the yoyo back (it took it back at once)."""
    for answer, labels in (("no", ["yoyo"]), ("yes", [])):
        c = make()
        say(c, "this is a yoyo", view("y1", APPLE), view("y2", APPLE))
        say(c, "um first aid tape this one", view("t1", MUG), now=1.0)
        d = say(c, "oh wait undo that", now=2.0)
        assert d.action == "ask_undo" and not d.changes and c.state == "awaiting_confirmation"
        assert "yoyo" in d.replies[0].text
        say(c, answer, now=3.0)
        assert c.memory.labels() == labels and c.state == "idle", answer
    c = make()  # right after the teach, or with the same object still shown: at once
    say(c, "this is a yoyo", view("y1", APPLE), view("y2", APPLE))
    say(c, "it's a bit wobbly", view("y3", APPLE), now=1.0)
    assert say(c, "undo that", now=2.0).action == "undo_last" and c.memory.labels() == []


@needs_wordnet
def test_a_rename_to_a_proper_name_is_said_without_an_article() -> None:
    """ "the van is called betsy now": "... the van Betsy", not "a betsy"; a common noun
    keeps its article ("rename van to truck": "a truck")."""
    for text, said, unsaid in (
        ("the van is called betsy now", "Betsy", "a betsy"),
        ("rename van to truck", "a truck", "Truck"),
    ):
        c = make()
        say(c, "this is a van", view("v1", APPLE), view("v2", APPLE))
        reply = say(c, text).replies[0].text
        assert said in reply and unsaid not in reply, reply


def test_a_correction_with_another_object_shown_names_that_one() -> None:
    """ "this is a mug", then a phone shown: "no, it's a phone" learns the phone; the mug
    stays the mug (it was renamed "phone", and the phone not learned)."""
    c = make()
    say(c, "this is a mug", view("m1", MUG), view("m2", MUG))
    d = say(c, "no, it's a phone", view("p1", PEAR), now=10.0)
    assert [(ch.op, ch.label, ch.views) for ch in d.changes] == [("learn", "phone", ("p1",))]
    assert sorted(c.memory.labels()) == ["mug", "phone"]


def test_a_correction_long_after_the_teach_renames_nothing() -> None:
    """ "no, it's a vase" two minutes after "this is a mug", nothing shown: not the mug's
    new name (the robot asks to be shown what is meant)."""
    c = make()
    say(c, "this is a mug", view("m1", MUG), view("m2", MUG))
    d = say(c, "no, it's a vase", now=120.0)
    assert not d.changes and c.memory.labels() == ["mug"]
    c = make()  # within answer_timeout it still corrects the teach
    say(c, "this is a mug", view("m1", MUG), view("m2", MUG))
    d = say(c, "no, it's a vase", now=5.0)
    assert d.action == "relabel_last_learned" and c.memory.labels() == ["vase"]


def test_dont_forget_keeps_the_object() -> None:
    """ "don't forget the vase" forgot the vase (the outside tester, session 5)."""
    c = make()
    say(c, "this is a vase", view("v1", APPLE), view("v2", APPLE))
    d = say(c, "don't forget the vase", now=1.0)
    assert not d.changes and c.memory.labels() == ["vase"]
    assert d.replies[0].key == "negated"


def test_a_yes_that_says_otherwise_is_no_yes() -> None:
    """ "A cup or a mug? I think a cup. Am I right?" - "yes, the other one" learned the cup
    (the outside tester); "yes and no" is asked again; "no it's a cop" (a name the policy
    refuses) after "Is it really called a gift?" left the question open for a later yes."""
    for answer, action in (
        ("yes, the other one", "ask_label"),
        ("yes and no", "say_again"),
        ("yes, no problem", "learn_guess"),
    ):
        c = make()
        say(c, "this is a cup", view("c1", APPLE), view("c2", APPLE))
        say(c, "this is a mug", view("m1", MUG), view("m2", MUG))
        d = say(c, "what is this?", ObjectView("x", vector=0.55 * APPLE + 0.45 * MUG), now=30)
        assert d.action == "ask_confirm", d.replies
        assert say(c, answer, now=31).action == action, answer
    c = make()
    say(c, "this is a gift", view("g1", APPLE))
    assert c.state == "awaiting_confirmation"
    say(c, "no it's a cop", now=2.0)
    say(c, "yes", now=3.0)
    assert c.memory.labels() == []


def test_a_rename_onto_a_known_name_is_asked_first() -> None:
    """ "call the mug a cup" with a cup known joined the two for good, without a word (the
    outside tester): now the robot asks; no keeps both, yes joins them (and undo cannot
    take that apart, so it has nothing to undo)."""
    for answer, labels in (("no", ["cup", "mug"]), ("yes", ["cup"])):
        c = make()
        say(c, "this is a mug", view("m1", MUG), view("m2", MUG))
        say(c, "this is a cup", view("c1", APPLE), view("c2", APPLE), now=30.0)
        d = say(c, "call the mug a cup", now=60.0)
        assert d.action == "ask_merge" and not d.changes and c.state == "awaiting_confirmation"
        say(c, answer, now=61.0)
        assert sorted(c.memory.labels()) == labels and c.state == "idle", answer
    d = say(c, "undo that", now=62.0)
    assert not d.changes and c.memory.labels() == ["cup"]


def test_a_yes_to_a_guess_forgotten_meanwhile_learns_nothing() -> None:
    """ "I think it's a cup. Am I right?", the cup forgotten (the gallery's Forget), then
    "yes": the cup came back holding the asked view (the outside tester)."""
    c = make()
    say(c, "this is a cup", view("c1", APPLE), view("c2", APPLE))
    say(c, "this is a mug", view("m1", MUG), view("m2", MUG))
    d = say(c, "what is this?", ObjectView("x", vector=0.55 * APPLE + 0.45 * MUG), now=30)
    assert d.action == "ask_confirm"
    c.memory.forget("cup")
    d = say(c, "yes", now=31)
    assert not d.changes and c.memory.labels() == ["mug"] and d.replies[0].key == "guess_gone"


def test_a_doubtful_rename_is_said_again_first() -> None:
    c = make()
    say(c, "this is a jar", view("j1", APPLE))
    p = parse("the jar is actually a vase")
    d = c.handle(p, Fusion(Mode.DIALOGUE, ()), 1.0, heard=0.2)
    assert d.action == "ask_repeat" and not d.changes and c.memory.labels() == ["jar"]
    d = c.handle(p, Fusion(Mode.DIALOGUE, ()), 2.0, heard=0.2)
    assert d.action == "rename_named" and c.memory.labels() == ["vase"]
