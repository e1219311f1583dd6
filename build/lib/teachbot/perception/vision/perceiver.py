"""Perception of one camera stream: body and hands -> interaction type -> target patch.

``Perceiver.process(frame, t)`` runs the tracker, classifies the frame, smooths it over time
(video) and cuts out the target. A point whose ray reaches no object within reach is not an
interaction ("none"): a hand hanging by the side with a loose index finger looks like a point
to the finger rule, but it points at nothing.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from teachbot.perception.events import Interaction, InteractionKind, ObjectView
from teachbot.perception.vision.body import (
    BodyObservation,
    BodyTracker,
    HandObservation,
    MediaPipeBody,
)
from teachbot.perception.vision.interaction import (
    FrameInteraction,
    InteractionSmoother,
    Ray,
    classify_frame,
)
from teachbot.perception.vision.targets import Target, extract_target, speak_targets

__all__ = ["Perceiver", "Perception", "draw_overlay"]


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
    ) -> None:
        self.video = video
        self.max_reach = max_reach
        self.want_targets = targets
        self.tracker: BodyTracker = tracker or MediaPipeBody(video=video, process_size=process_size)
        self.smoother = InteractionSmoother(smooth_window if video else 0.0)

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
        body = self.tracker.observe(frame, timestamp)
        raw = classify_frame(body)
        target: Target | None = None
        if self.want_targets and raw.kind is not InteractionKind.NONE:
            target = extract_target(frame, body, raw, self.max_reach)
            if raw.kind is InteractionKind.POINT and target is None:
                raw = FrameInteraction(
                    InteractionKind.NONE, 0.6, reason="index extended, but nothing in reach"
                )
        smoothed = self.smoother.update(timestamp, raw) if self.video else raw
        if smoothed.kind is not raw.kind:
            target = None  # the frame disagrees with its neighbours: no target from it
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
            raw.reason,
        )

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
