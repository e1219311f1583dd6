"""Fusion rules, one by one: intent + interactions + timing -> mode."""

from __future__ import annotations

import numpy as np
import pytest

from teachbot.dialogue.fusion import GestureWindow, Mode, fuse
from teachbot.dialogue.understanding import Intent
from teachbot.perception.events import Interaction, InteractionKind, ObjectView

P, S, SPEAK = InteractionKind.POINT, InteractionKind.SHOW, InteractionKind.SPEAK


def view(name: str) -> ObjectView:
    return ObjectView(name, vector=np.ones(4))


def at(kind: InteractionKind, t: float, *names: str) -> Interaction:
    return Interaction(kind, t, tuple(view(n) for n in names))


W = GestureWindow(before=3.0, after=2.0)


@pytest.mark.parametrize(
    ("intent", "mode"),
    [
        (Intent.TEACH, Mode.TEACH),
        (Intent.CORRECT, Mode.TEACH),
        (Intent.QUERY, Mode.QUERY),
        (Intent.VERIFY, Mode.VERIFY),
    ],
)
def test_gesture_in_window_selects_the_object(intent: Intent, mode: Mode) -> None:
    f = fuse(intent, [at(S, 9.0, "a")], 10.0, 11.0, W)
    assert f.mode is mode and [v.source for v in f.views] == ["a"] and f.interaction is S


@pytest.mark.parametrize(
    "intent", [Intent.CONFIRM, Intent.DENY, Intent.FORGET, Intent.LIST, Intent.OTHER]
)
def test_intents_without_object_are_dialogue(intent: Intent) -> None:
    assert fuse(intent, [at(S, 10.0, "a")], 10.0, 11.0, W).mode is Mode.DIALOGUE


@pytest.mark.parametrize(("t", "inside"), [(6.9, False), (7.0, True), (13.0, True), (13.1, False)])
def test_window_edges(t: float, inside: bool) -> None:
    f = fuse(Intent.TEACH, [at(P, t, "a")], 10.0, 11.0, W)
    assert (f.mode is Mode.TEACH) == inside
    if not inside:
        assert f.mode is Mode.CLARIFY and f.reason == "no object"


def test_every_gesture_view_in_the_window_teaches() -> None:
    events = [at(S, 8.0, "a1", "a2"), at(S, 10.5, "a3"), at(S, 1.0, "old")]
    f = fuse(Intent.TEACH, events, 10.0, 11.0, W)
    assert [v.source for v in f.views] == ["a1", "a2", "a3"]


def test_latest_gesture_kind_wins() -> None:
    f = fuse(Intent.QUERY, [at(S, 8.0, "a"), at(P, 10.5, "b")], 10.0, 11.0, W)
    assert f.interaction is P and f.views[-1].source == "b"


def test_speak_only_with_one_candidate_uses_it() -> None:
    f = fuse(Intent.TEACH, [at(SPEAK, 10.0, "only")], 10.0, 11.0, W)
    assert f.mode is Mode.TEACH and f.reason == "single candidate" and f.interaction is SPEAK


def test_speak_only_with_several_candidates_asks() -> None:
    f = fuse(Intent.TEACH, [at(SPEAK, 10.0, "a", "b")], 10.0, 11.0, W)
    assert f.mode is Mode.CLARIFY and f.reason == "several candidates" and not f.views


def test_a_gesture_beats_the_scene() -> None:
    f = fuse(Intent.TEACH, [at(SPEAK, 10.0, "a", "b"), at(P, 10.2, "b")], 10.0, 11.0, W)
    assert f.mode is Mode.TEACH and [v.source for v in f.views] == ["b"]


def test_gesture_without_a_target_does_not_count() -> None:
    assert fuse(Intent.TEACH, [at(P, 10.0)], 10.0, 11.0, W).mode is Mode.CLARIFY


def test_negative_window_is_refused() -> None:
    with pytest.raises(ValueError, match="negative"):
        GestureWindow(before=-1.0)
