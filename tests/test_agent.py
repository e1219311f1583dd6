"""The agent: events in, decisions out, a replayable log, and inputs that must not break it."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from teachbot.agent.config import TeachbotConfig
from teachbot.agent.core import Agent, AgentError
from teachbot.agent.session_log import SessionLogError, read_events, read_log
from teachbot.perception.events import Interaction, InteractionKind, ObjectView, Utterance

VIEWS = Path(__file__).resolve().parents[1] / "scenarios" / "views"
SHOW = InteractionKind.SHOW


def config(tmp_path: Path, **dialogue: object) -> TeachbotConfig:
    base = TeachbotConfig()
    return replace(
        base,
        descriptor=replace(base.descriptor, cache=False),
        dialogue=replace(base.dialogue, **dialogue),  # type: ignore[arg-type]
    )


def shown(t: float, *names: str) -> Interaction:
    return Interaction(SHOW, t, tuple(ObjectView(str(VIEWS / n)) for n in names))


def test_turns_and_persistence(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    with Agent(config(tmp_path), memory_path=memory) as agent:
        agent.see(shown(0.0, "apple_1.png"))
        r = agent.hear(Utterance("this is an apple", 0.1, 1.0))
        assert r.parse is not None and r.parse.label == "apple"
        assert [c.label for c in r.changes] == ["apple"] and "apple" in r.text
        assert set(r.timings_ms) == {"parse", "decide"}
    with Agent(config(tmp_path), memory_path=memory) as agent:
        agent.see(shown(0.0, "apple_2.png"))
        assert agent.hear(Utterance("what is this?", 0.1, 1.0)).answer == "apple"


def test_a_gesture_counts_for_one_utterance_only(tmp_path: Path) -> None:
    with Agent(config(tmp_path), memory_path=tmp_path / "m.sqlite") as agent:
        agent.see(shown(0.0, "apple_1.png"))
        agent.hear(Utterance("this is an apple", 0.1, 1.0))
        r = agent.hear(Utterance("what is this?", 1.5, 2.0))
        assert r.answer is None and agent.state == "awaiting_view"


def test_used_before_setup(tmp_path: Path) -> None:
    with pytest.raises(AgentError, match="setup"):
        Agent(config(tmp_path), memory_path=tmp_path / "m.sqlite").hear(Utterance("hi"))


def test_bad_inputs_keep_the_agent_running(tmp_path: Path) -> None:
    memory = tmp_path / "m.sqlite"
    with Agent(config(tmp_path), memory_path=memory) as agent:
        agent.see(shown(0.0, "apple_1.png"))
        agent.hear(Utterance("this is an apple", 0.1, 1.0))
        for text in ["", "   ", "x" * 10_000, "ℌ𝔢𝔩𝔩𝔬 ☃ 你好 🙂 \u202e\x00", "\n" * 50]:
            r = agent.hear(Utterance(text, 2.0, 2.5))
            assert r.parse is not None and str(r.parse.intent) == "other"
            assert not r.changes
        r = agent.see(shown(3.0, "does_not_exist.png"))
        assert r.errors and "does_not_exist.png" in r.errors[0]
        broken = tmp_path / "broken.png"
        broken.write_bytes(b"not a png")
        r = agent.see(Interaction(SHOW, 3.5, (ObjectView(str(broken)),)))
        assert r.errors
        agent.see(shown(4.0, "apple_2.png"))
        assert agent.hear(Utterance("what is this?", 4.1, 5.0)).answer == "apple"
        assert agent.memory.labels() == ["apple"]


def test_session_log_replays_to_the_same_decisions(tmp_path: Path) -> None:
    log = tmp_path / "session.jsonl"
    script: list[Utterance | Interaction | float] = [
        shown(0.0, "apple_1.png"),
        Utterance("this is an apple", 0.1, 1.0),
        Utterance("this is a pear", 2.0, 3.0),
        shown(3.5, "pear_1.png"),
        shown(6.0, "pear_3.png"),
        Utterance("what is this?", 6.1, 7.0),
        Utterance("yes", 8.0, 8.5),
        Utterance("forget the apple", 9.0, 10.0),
        20.0,
    ]

    def run(agent: Agent, events: list[Utterance | Interaction | float]) -> list[tuple]:
        out = []
        for event in events:
            if isinstance(event, Utterance):
                r = agent.hear(event)
            elif isinstance(event, Interaction):
                r = agent.see(event)
            else:
                r = agent.tick(event)
            if r is not None:
                out.append(
                    [
                        (d.action, d.answer, d.state, [x.text for x in d.replies])
                        for d in r.decisions
                    ]
                )
        return out

    with Agent(config(tmp_path), memory_path=tmp_path / "a.sqlite", log_path=log) as agent:
        first = run(agent, script)
    records = read_log(log)
    assert records[0]["type"] == "session" and records[0]["config"]["dialogue"]["seed"] == 0
    assert {r["type"] for r in records[1:]} <= {"utterance", "interaction", "tick"}
    with Agent(config(tmp_path), memory_path=tmp_path / "b.sqlite") as agent:
        again = run(agent, read_events(log))
    assert [x for x in first if x] == [x for x in again if x]


def test_damaged_log_line_names_its_line(tmp_path: Path) -> None:
    log = tmp_path / "bad.jsonl"
    log.write_text('{"type": "session"}\n{not json\n', encoding="utf-8")
    with pytest.raises(SessionLogError, match=r"bad.jsonl:2"):
        read_log(log)


_WORDS = [
    "this",
    "is",
    "an",
    "apple",
    "pear",
    "what",
    "no",
    "yes",
    "it's",
    "forget",
    "the",
    "um",
    "a",
    "mug",
    "do",
    "you",
    "know",
    "?",
    "not",
    "wrong",
    "these",
    "are",
]


@settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    st.lists(
        st.one_of(
            st.tuples(st.just("say"), st.lists(st.sampled_from(_WORDS), max_size=8)),
            st.tuples(st.just("say_raw"), st.text(max_size=40)),
            st.tuples(
                st.just("see"),
                st.sampled_from(list(InteractionKind)),
                st.lists(st.sampled_from(["apple", "pear", "mug", "nothing"]), max_size=3),
            ),
            st.tuples(st.just("wait"), st.floats(0.0, 30.0)),
        ),
        max_size=25,
    )
)
def test_fuzz_agent_never_crashes(tmp_path: Path, steps: list[tuple]) -> None:
    rng = np.random.default_rng(0)
    vectors = {n: np.abs(rng.normal(size=512)) for n in ["apple", "pear", "mug"]}
    with Agent(config(tmp_path), memory_path=tmp_path / f"f{rng.integers(1e9)}.sqlite") as agent:
        now = 0.0
        for step in steps:
            now += 1.0
            if step[0] == "say":
                agent.hear(Utterance(" ".join(step[1]), now, now + 0.5))
            elif step[0] == "say_raw":
                agent.hear(Utterance(step[1], now, now + 0.5))
            elif step[0] == "see":
                views = tuple(
                    ObjectView(n, vector=vectors[n]) if n in vectors else ObjectView(n)
                    for n in step[2]
                )
                agent.see(Interaction(step[1], now, views))
            else:
                now += step[1]
                agent.tick(now)
            assert agent.state in {
                "idle",
                "awaiting_view",
                "awaiting_confirmation",
                "awaiting_label",
            }
        assert agent.memory.integrity_check() == "ok"
        for label in agent.memory.labels():
            assert label == label.strip() and label and label.split()[0] not in {"a", "the"}


def _heard(text: str, start: float, end: float, conf: float) -> Utterance:
    from teachbot.perception.events import Word

    words = tuple(Word(w, start, end, conf) for w in text.split())
    return Utterance(text, start, end, words, "pocketsphinx")


def test_a_teach_heard_unsure_is_confirmed_before_it_is_learned(tmp_path: Path) -> None:
    with Agent(config(tmp_path), memory_path=tmp_path / "m.sqlite") as agent:
        agent.see(shown(0.0, "apple_1.png"))
        r = agent.hear(_heard("this is an apple", 0.1, 1.0, 0.5))
        assert r.changes == () and agent.state == "awaiting_confirmation"
        assert "apple" in r.text and "?" in r.text
        r = agent.hear(_heard("yes", 2.0, 2.3, 1.0))
        assert [c.label for c in r.changes] == ["apple"] and agent.state == "idle"
        # Heard unsure and wrong: "no" asks for the name, which is then learned.
        agent.see(shown(3.0, "pear_1.png"))
        agent.hear(_heard("this is a bear", 3.1, 4.0, 0.5))
        r = agent.hear(_heard("no", 4.5, 4.8, 1.0))
        assert r.changes == () and agent.state == "awaiting_label"
        r = agent.hear(_heard("it is a pear", 5.0, 5.8, 1.0))
        assert [c.label for c in r.changes] == ["pear"]
        assert sorted(agent.memory.labels()) == ["apple", "pear"]


@pytest.mark.parametrize(
    ("answer", "labels"),
    [
        ("yes it is a pear", ["pear"]),  # was learned as "yes it is a pear"
        ("it's a pear not a bear", ["pear"]),  # was learned as "pear not a bear"
        ("no, pear", ["pear"]),  # was "What is it?" although the name was said
        ("no, i said pear", ["pear"]),
        ("pear", ["pear"]),
        ("bear", ["bear"]),
        ("no, robot", []),
    ],
)
def test_answers_to_did_i_hear_that_right(tmp_path: Path, answer: str, labels: list[str]) -> None:
    """Found by the lead (session 19) answering the robot's doubt as people do."""
    with Agent(config(tmp_path), memory_path=tmp_path / "m.sqlite") as agent:
        agent.see(shown(0.0, "pear_1.png"))
        r = agent.hear(_heard("this is a bear", 0.1, 1.0, 0.5))
        assert r.changes == () and agent.state == "awaiting_confirmation"
        agent.hear(_heard(answer, 2.0, 2.5, 1.0))
        assert sorted(agent.memory.labels()) == labels


@pytest.mark.parametrize(
    ("answer", "labels", "state"),
    [
        ("i don't know", ["apple"], "idle"),
        ("never mind", ["apple"], "idle"),
        ("no idea what it is", ["apple"], "idle"),
        # was learned as a name; now asked back as a yes/no question ("Sorry, was that an
        # eat?"), which a "no" answers (before, the question left the robot awaiting_label
        # and a "yes" to it got "What is it, then?")
        ("something to eat", ["apple"], "awaiting_confirmation"),
        ("i think it's a pear", ["apple", "pear"], "idle"),
        ("call it pear", ["apple", "pear"], "idle"),
    ],
)
def test_answers_to_what_is_it(tmp_path: Path, answer: str, labels: list[str], state: str) -> None:
    """Found by the lead (session 19): a person who cannot name it is let go, and a
    description is not learned as a name."""
    with Agent(config(tmp_path), memory_path=tmp_path / "m.sqlite") as agent:
        agent.see(shown(0.0, "apple_1.png"))
        agent.hear(_heard("this is an apple", 0.1, 1.0, 1.0))
        agent.see(shown(3.0, "pear_1.png"))
        agent.hear(_heard("what is this", 3.1, 3.5, 1.0))
        assert agent.state == "awaiting_label"
        agent.hear(_heard(answer, 5.0, 5.5, 1.0))
        assert sorted(agent.memory.labels()) == labels and agent.state == state


@pytest.mark.parametrize("pardon", ["what?", "sorry?", "pardon?", "say that again"])
def test_what_to_the_robots_question_hears_it_again(tmp_path: Path, pardon: str) -> None:
    """Found by the lead (session 19): "what?" to "Sorry, was that a bear?" got "Show me
    which one you mean."; now the robot asks again and still waits for the answer."""
    with Agent(config(tmp_path), memory_path=tmp_path / "m.sqlite") as agent:
        agent.see(shown(0.0, "pear_1.png"))
        asked = agent.hear(_heard("this is a bear", 0.1, 1.0, 0.5))
        again = agent.hear(_heard(pardon, 2.0, 2.5, 1.0))
        assert again.text == asked.text and agent.state == "awaiting_confirmation"
        agent.hear(_heard("no it's a pear", 3.0, 3.5, 1.0))
        assert agent.memory.labels() == ["pear"]


def test_a_forget_heard_unsure_forgets_nothing(tmp_path: Path) -> None:
    with Agent(config(tmp_path), memory_path=tmp_path / "m.sqlite") as agent:
        agent.see(shown(0.0, "apple_1.png"))
        agent.hear(Utterance("this is an apple", 0.1, 1.0))
        r = agent.hear(_heard("forget the apple", 2.0, 3.0, 0.5))
        assert r.changes == () and agent.memory.labels() == ["apple"]
        r = agent.hear(_heard("forget the apple", 4.0, 5.0, 1.0))
        assert [c.op for c in r.changes] == ["forget"]


def test_frame_candidates_are_described_only_when_a_turn_uses_them(tmp_path: Path) -> None:
    from teachbot.perception.vision.images import load_image

    image = load_image(str(VIEWS / "apple_1.png"))
    speak = InteractionKind.SPEAK
    with Agent(config(tmp_path), memory_path=tmp_path / "m.sqlite") as agent:
        described: list[str] = []
        original = agent.describe_view

        def counting(view: ObjectView) -> ObjectView:
            described.append(view.source)
            return original(view)

        agent.describe_view = counting  # type: ignore[method-assign]
        for t in (0.0, 0.2, 0.4):  # three camera frames, nobody talks about the first two
            agent.see(Interaction(speak, t, (ObjectView(f"frame@{t}", image),)), describe=False)
        assert described == []
        r = agent.hear(Utterance("this is an apple", 0.5, 1.2))
        assert [c.label for c in r.changes] == ["apple"] and described == ["frame@0.4"]


def test_an_unconfirmed_heard_teach_never_labels_the_next_object(tmp_path: Path) -> None:
    with Agent(config(tmp_path), memory_path=tmp_path / "m.sqlite") as agent:
        agent.see(shown(0.0, "apple_1.png"))
        agent.hear(_heard("this is an apple", 0.1, 1.0, 0.5))  # "Did I hear that right?"
        agent.see(shown(2.0, "pear_1.png"))  # the person moves on to another object
        r = agent.hear(Utterance("this is a pear", 2.1, 3.0))
        assert [(c.label, c.views) for c in r.changes] == [("pear", (str(VIEWS / "pear_1.png"),))]
        assert agent.memory.labels() == ["pear"]


def test_a_heard_teach_waiting_for_its_view_is_still_confirmed(tmp_path: Path) -> None:
    with Agent(config(tmp_path), memory_path=tmp_path / "m.sqlite") as agent:
        r = agent.hear(_heard("this is an apple", 0.1, 1.0, 0.5))
        assert agent.state == "awaiting_view"
        r = agent.see(shown(1.5, "apple_1.png"))
        assert r.changes == () and agent.state == "awaiting_view"  # words may still claim it
        r = agent.tick(5.0)  # nobody spoke: it is the apple's, and the heard name is asked
        assert r is not None and r.changes == () and agent.state == "awaiting_confirmation"
        assert agent.memory.labels() == []


def test_a_view_shown_just_before_the_robot_gives_up_is_still_learned(tmp_path: Path) -> None:
    """The view a waiting teach gets is held 3 s for words that may name it; shown just
    before the robot would give up (11 s here), it was lost with the wait."""
    with Agent(config(tmp_path), memory_path=tmp_path / "m.sqlite") as agent:
        agent.hear(Utterance("this is an apple", 0.0, 1.0))
        agent.tick(6.0)  # "I still can't see the apple..."
        agent.see(shown(10.5, "apple_1.png"))
        r = agent.tick(11.0)
        assert r is not None and [c.op for c in r.changes] == ["learn"]
        assert agent.memory.labels() == ["apple"]


def test_doubtful_yes_or_forget_acts_only_when_said_again(tmp_path: Path) -> None:
    with Agent(
        config(tmp_path, sure_at=1.01, sure_margin=1e9), memory_path=tmp_path / "m.sqlite"
    ) as agent:
        agent.see(shown(0.0, "apple_1.png"))
        agent.hear(Utterance("this is an apple", 0.1, 1.0))
        agent.see(shown(1.1, "pear_1.png"))
        agent.hear(Utterance("this is a pear", 1.2, 1.8))
        agent.see(shown(2.0, "apple_2.png"))
        r = agent.hear(Utterance("what is this?", 2.1, 2.6))
        assert agent.state == "awaiting_confirmation"  # "Maybe an apple? Am I right?"
        r = agent.hear(_heard("yes", 3.0, 3.3, 0.5))
        assert r.changes == () and agent.conversation.asked_to_repeat
        r = agent.hear(_heard("yes", 4.0, 4.3, 0.5))
        assert [c.op for c in r.changes] == ["learn"] and not agent.conversation.asked_to_repeat
        r = agent.hear(_heard("forget the apple", 5.0, 6.0, 0.5))
        assert r.changes == () and "apple" in agent.memory.labels()
        r = agent.hear(_heard("forget the apple", 6.5, 7.5, 0.5))
        assert [c.op for c in r.changes] == ["forget"] and agent.memory.labels() == ["pear"]


def test_a_doubtful_repeat_with_another_name_is_asked_back_too(tmp_path: Path) -> None:
    with Agent(config(tmp_path), memory_path=tmp_path / "m.sqlite") as agent:
        agent.see(shown(0.0, "apple_1.png"))
        agent.hear(_heard("this is an apple", 0.1, 1.0, 0.5))
        r = agent.hear(_heard("this is a maple", 2.0, 3.0, 0.5))  # misheard differently
        assert r.changes == () and "maple" in r.text and agent.state == "awaiting_confirmation"
        r = agent.hear(_heard("this is a maple", 4.0, 5.0, 0.5))  # the same again: the guess
        assert [c.label for c in r.changes] == ["maple"]
