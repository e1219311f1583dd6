"""Perception of one camera stream: body and hands -> interaction type -> target patch.

``Perceiver.process(frame, t)`` runs the tracker, decides the frame's interaction, smooths it
over time (video) and keeps its target. The rule is about the object, not the finger pattern:

- show: a hand (or two hands together) with an object attached, found by a segmentation
  prompted by the landmarks (``teachbot.perception.vision.held``), whatever the fingers do: a
  fist round a bottle, a flat palm under a ball, a thumb along a book. The object is the
  target. A hand with nothing attached (a fist at the hip) shows nothing.
- point: a hand whose index points (the finger rule) and whose ray reaches an object within
  ``max_reach`` hand sizes; a pointing hand whose ray reaches nothing but that holds
  something shows it, and one that does neither is "none" (a loose index finger hanging by
  the side).
- none otherwise.

In a video a point or a show counts only once it has lasted ``persist`` seconds
(``InteractionSmoother``); a still image (``video=False``) is one frame with no time around
it, so it is decided on its own, with no persistence.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from teachbot.perception.events import Interaction, InteractionKind, ObjectView
from teachbot.perception.vision.bars import content_box, shift_body, shift_mask
from teachbot.perception.vision.body import (
    BodyObservation,
    BodyTracker,
    HandObservation,
    MediaPipeBody,
    check_frame,
)
from teachbot.perception.vision.held import HELD_METHODS, Held, find_held, scene_colours
from teachbot.perception.vision.interaction import (
    FrameInteraction,
    InteractionSmoother,
    Ray,
    best_point,
    hand_groups,
)
from teachbot.perception.vision.targets import (
    Target,
    lift_exposure,
    point_target,
    speak_targets,
)

__all__ = ["HOLD", "PERSIST", "Perceiver", "Perception", "draw_overlay"]

#: Seconds a point or a show must last in a video before it counts (docs/perception.md).
PERSIST = 0.2
#: Seconds after a show's last hand detection that the hands' last place still prompts the
#: held object (the hand model loses a hand behind a big object, in motion blur, or at the
#: frame's bottom edge under a tall box; docs/perception.md: 0.3 s -> 1.0 s, dev 0.67 -> 0.73).
HOLD = 1.0
#: A held-over object must look like the last one shown: its mean colour within this Lab
#: distance, its area within this factor (else the object has gone and the segmentation found
#: the scene at the hand's old place). Not its place: a hand that moves fast out of the hand
#: model's sight carries the object away from where it was shown.
HOLD_COLOUR = 20.0
HOLD_AREA = 2.5


@dataclass(frozen=True, eq=False)
class Perception:
    """What one frame showed."""

    time: float
    """The frame's timestamp (s)."""
    index: int
    """Frame number."""
    interaction: InteractionKind
    """point | show | none (after smoothing)."""
    score: float
    """Confidence in the interaction, in [0, 1]."""
    hands: tuple[HandObservation, ...]
    """Every detected hand."""
    target: Target | None
    """The selected object (point, show), or None."""
    ray: Ray | None
    """The pointing ray, for a point."""
    body: BodyObservation
    """The raw tracker output."""
    ms: float
    """Wall time for the whole frame (tracker, rules, target)."""
    reason: str = ""
    """Why this interaction."""
    raw: InteractionKind = InteractionKind.NONE
    """This frame's own interaction, before smoothing and persistence."""

    def as_dict(self) -> dict[str, Any]:
        """The ``teachbot perceive`` JSON line (docs/interfaces.md, plus time, frame, score)."""
        return {
            "frame": self.index,
            "time": round(self.time, 3),
            "interaction": str(self.interaction),
            "score": round(self.score, 3),
            "hands": [
                {"side": h.side, "score": round(h.score, 3), "box": list(h.box)} for h in self.hands
            ],
            "target": None
            if self.target is None
            else {"box": list(self.target.box), "score": round(self.target.score, 3)},
            "ms": round(self.ms, 1),
        }


class Perceiver:
    """One camera stream's perception; ``setup`` loads the models."""

    def __init__(
        self,
        video: bool = False,
        process_size: int = 480,
        smooth_window: float = 0.5,
        max_reach: float = 4.0,
        targets: bool = True,
        tracker: BodyTracker | None = None,
        persist: float = PERSIST,
        held: str = "grabcut",
    ) -> None:
        """``targets=False`` leaves the targets out of the results (the show rule still
        segments the held object: it is what decides a show). ``held`` names the held-object
        segmentation (``grabcut`` or ``watershed``)."""
        if held not in HELD_METHODS:
            raise ValueError(f"held must be one of {', '.join(HELD_METHODS)}, got {held!r}")
        self.video = video
        self.max_reach = max_reach
        self.want_targets = targets
        self.held_method = held
        self.tracker: BodyTracker = tracker or MediaPipeBody(video=video, process_size=process_size)
        self.smoother = InteractionSmoother(smooth_window if video else 0.0, persist)
        self._holding: (
            tuple[float, tuple[HandObservation, ...], _Look, tuple[int, int, int, int]] | None
        ) = None

    def setup(self) -> Perceiver:
        self.tracker.setup()
        return self

    def close(self) -> None:
        self.tracker.close()

    def __enter__(self) -> Perceiver:
        return self.setup()

    def __exit__(self, *exc: object) -> None:
        self.close()

    def process(self, frame: np.ndarray, timestamp: float = 0.0, index: int = 0) -> Perception:
        t0 = time.perf_counter()
        frame = check_frame(frame)
        height, width = frame.shape[:2]
        x0, y0, x1, y1 = content_box(frame)  # letterbox bars off: the picture alone
        picture = frame[y0:y1, x0:x1] if (x1 - x0, y1 - y0) != (width, height) else frame
        body = self.tracker.observe(picture, timestamp)
        raw, target = self.decide(picture, body)
        if self.video:
            raw, target = self._hold_over(picture, body, timestamp, raw, target, (x0, y0, x1, y1))
        smoothed = self.smoother.update(timestamp, raw) if self.video else raw
        if smoothed.kind is not raw.kind or not self.want_targets:
            target = None  # the frame disagrees with its neighbours: no target from it
        if picture is not frame:
            body = shift_body(body, x0, y0, width, height)
            target = None if target is None else _shifted(target, x0, y0, width, height)
            if smoothed.ray is not None:
                ox, oy = smoothed.ray.origin
                smoothed = replace(smoothed, ray=replace(smoothed.ray, origin=(ox + x0, oy + y0)))
        return Perception(
            timestamp,
            index,
            smoothed.kind,
            smoothed.score if self.video else raw.score,
            body.hands,
            target,
            smoothed.ray if smoothed.kind is InteractionKind.POINT else None,
            body,
            (time.perf_counter() - t0) * 1e3,
            smoothed.reason if self.video else raw.reason,
            raw.kind,
        )

    def decide(
        self, frame: np.ndarray, body: BodyObservation
    ) -> tuple[FrameInteraction, Target | None]:
        """One frame's interaction and target, by the rule in the module docstring. Colours
        are read off the frame lifted to the hands' floor brightness (``lift_exposure``)."""
        frame = lift_exposure(frame, body.hands)
        point = best_point(body)
        holders = tuple(h for h in body.hands if point is None or h is not point.hand)
        why = "no hand" if not body.hands else "hands hold nothing"
        scene = scene_colours(frame) if body.hands else None  # once for every hand
        for group in hand_groups(holders):
            found = find_held(frame, body, group, self.held_method, scene)
            if isinstance(found, Held):
                return self._show(group, found)
            why = f"hand holds nothing ({found})"
        if point is not None and point.ray is not None and point.hand is not None:
            target = point_target(frame, body, point.ray, point.hand, self.max_reach)
            if target is not None:
                return point, target
            found = find_held(frame, body, (point.hand,), self.held_method, scene)
            if isinstance(found, Held):  # a thumb and index along a book held up
                return self._show((point.hand,), found)
            why = "index extended, but nothing in reach"
            return FrameInteraction(InteractionKind.NONE, 0.6, reason=why), None
        return FrameInteraction(
            InteractionKind.NONE, 1.0 if not body.hands else 0.7, reason=why
        ), None

    def _hold_over(
        self,
        frame: np.ndarray,
        body: BodyObservation,
        timestamp: float,
        raw: FrameInteraction,
        target: Target | None,
        picture: tuple[int, int, int, int],
    ) -> tuple[FrameInteraction, Target | None]:
        """A video frame where the hand model lost the hands (a hand behind the object, motion
        blur) within ``HOLD`` seconds of the last frame that saw them show: the hands' last
        place prompts the object, which must still look like the one last shown (its colour
        and size, ``HOLD_COLOUR``, ``HOLD_AREA``)."""
        held_hands = body.hands or (self._holding[1] if self._holding is not None else ())
        frame = lift_exposure(frame, held_hands)
        if raw.kind is InteractionKind.SHOW and target is not None:
            self._holding = (timestamp, raw.hands, _Look.of(frame, target.mask), picture)
        elif not body.hands and self._holding is not None:
            since, hands, last, where = self._holding
            if 0.0 <= timestamp - since <= HOLD and where == picture:
                found = find_held(frame, body, hands, self.held_method)
                if isinstance(found, Held) and last.like(_Look.of(frame, found.mask)):
                    show, target = self._show(hands, found)
                    return replace(show, reason="holds an object (hand lost for a moment)"), target
        return raw, target

    @staticmethod
    def _show(hands: tuple[HandObservation, ...], held: Held) -> tuple[FrameInteraction, Target]:
        score = float(np.mean([h.score for h in hands])) * (1.0 if len(hands) > 1 else 0.8)
        reason = "holds an object" + (" with both hands" if len(hands) > 1 else "")
        show = FrameInteraction(InteractionKind.SHOW, score, hands[0], hands=hands, reason=reason)
        return show, Target(InteractionKind.SHOW, held.box, held.mask, held.score)

    def candidates(self, frame: np.ndarray, body: BodyObservation) -> list[Target]:
        """Objects in view for speak-only teaching (no gesture)."""
        return speak_targets(frame, body)

    def interaction_event(
        self, perception: Perception, frame: np.ndarray, source: str
    ) -> Interaction:
        """The agent's event for this frame: the target view for point and show; for none,
        the candidates in view (the dialogue's speak-only rule picks one or asks).

        A point or show whose target this frame did not find (a hand over the object, or a
        frame its stream's smoothing overruled) is that gesture with no view: the person is
        gesturing, so the objects lying in view are not what they mean (the gesture window
        takes the view from a neighbouring frame, or asks), and the search for them is saved."""
        if perception.target is not None:
            views: tuple[ObjectView, ...] = (perception.target.view(frame, source),)
            kind = perception.interaction
        elif perception.interaction in (InteractionKind.POINT, InteractionKind.SHOW):
            views, kind = (), perception.interaction
        else:
            views = tuple(t.view(frame, source) for t in self.candidates(frame, perception.body))
            kind = InteractionKind.SPEAK
        hand = perception.hands[0].side if perception.hands else None
        return Interaction(kind, perception.time, views, hand=hand, score=perception.score)


def _shifted(target: Target, x0: int, y0: int, width: int, height: int) -> Target:
    """A target found in the picture inside letterbox bars, on the whole frame."""
    x, y, w, h = target.box
    mask = shift_mask(target.mask, x0, y0, width, height)
    return replace(target, box=(x + x0, y + y0, w, h), mask=mask)


@dataclass(frozen=True)
class _Look:
    """A shown object's mean colour (Lab) and area: what a held-over one must match."""

    lab: tuple[float, float, float]
    area: int

    @staticmethod
    def of(frame: np.ndarray, mask: np.ndarray) -> _Look:
        import cv2

        m = mask.astype(np.uint8)
        mean = np.array([[cv2.mean(frame, m)[:3]]], np.float32) / 255.0
        lab = cv2.cvtColor(mean, cv2.COLOR_RGB2Lab)[0, 0]
        return _Look((float(lab[0]), float(lab[1]), float(lab[2])), int(cv2.countNonZero(m)))

    def like(self, other: _Look) -> bool:
        ratio = max(1, other.area) / max(1, self.area)
        near = float(np.linalg.norm(np.subtract(self.lab, other.lab))) <= HOLD_COLOUR
        return near and 1.0 / HOLD_AREA <= ratio <= HOLD_AREA


_HAND_EDGES = [
    (0, 1), (1, 2), (2, 3), (3, 4), (0, 5), (5, 6), (6, 7), (7, 8), (5, 9), (9, 10), (10, 11),
    (11, 12), (9, 13), (13, 14), (14, 15), (15, 16), (13, 17), (17, 18), (18, 19), (19, 20),
    (0, 17),
]  # fmt: skip
_POSE_EDGES = [(11, 12), (11, 13), (13, 15), (12, 14), (14, 16), (11, 23), (12, 24), (23, 24)]


def draw_overlay(frame: np.ndarray, perception: Perception) -> np.ndarray:
    """The frame with skeleton, hands, pointing ray and target drawn on it (RGB)."""
    import cv2

    out = frame.copy()
    scale = max(1, round(max(frame.shape[:2]) / 500))
    body = perception.body
    if body.pose is not None:
        for a, b in _POSE_EDGES:
            pa, pb = body.pose_point(a), body.pose_point(b)
            if pa is not None and pb is not None:
                cv2.line(
                    out, tuple(pa.astype(int)), tuple(pb.astype(int)), (255, 200, 0), 2 * scale
                )
    for hand in perception.hands:
        pts = hand.landmarks[:, :2].astype(int)
        for a, b in _HAND_EDGES:
            cv2.line(out, tuple(pts[a]), tuple(pts[b]), (0, 255, 0), scale)
        for p in pts:
            cv2.circle(out, tuple(p), 2 * scale, (0, 160, 0), -1)
    if perception.ray is not None:
        o = np.array(perception.ray.origin)
        d = np.array(perception.ray.direction)
        reach = 4.0 * (perception.hands[0].size if perception.hands else 50.0)
        cv2.arrowedLine(out, tuple(o.astype(int)), tuple((o + reach * d).astype(int)),
                        (255, 0, 255), 2 * scale, tipLength=0.05)  # fmt: skip
    if perception.target is not None:
        x, y, w, h = perception.target.box
        contours, _ = cv2.findContours(
            perception.target.mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE
        )
        cv2.drawContours(out, contours, -1, (255, 255, 0), scale)
        cv2.rectangle(out, (x, y), (x + w, y + h), (255, 0, 0), 2 * scale)
    label = f"{perception.interaction} {perception.score:.2f}"
    cv2.putText(out, label, (10, 30 * scale), cv2.FONT_HERSHEY_SIMPLEX, 0.8 * scale,
                (255, 255, 255), 2 * scale)  # fmt: skip
    return out
