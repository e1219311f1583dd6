"""Interaction type per frame (point, show, none) from hand landmarks, smoothed over time.

The rules read finger extension from MediaPipe's metric hand landmarks (free of perspective):
a finger is extended when its tip is much further from the wrist than its middle joint and the
finger is straight, curled when the tip is nearer the wrist than that joint.

- point: the index extended and at least two of the other three fingers curled; the ray runs
  from the index knuckle through the fingertip, bent toward the forearm's direction when the
  pose sees the elbow;
- open hand (three or more fingers extended, e.g. a wave or "I don't know"): not an
  interaction;
- show: a hand that is neither pointing nor open - fingers bent around something - and held
  up (above its elbow when the pose sees it; two such hands together count too);
- none: no hand, or only open or lowered hands. Speak-only teaching is "none" plus speech.

Measured on ../shared/data: 17/17 NICO frames (docs/results.md, benchmarks/bench_perception.py).

``classify_frame`` is this finger-only reading. The ``Perceiver`` decides by the object instead
(a hand with a held object attached is a show whatever its fingers do; docs/perception.md) and
uses the pieces here: ``best_point`` and its ray, ``hand_groups``, and ``InteractionSmoother``
with its persistence.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from teachbot.perception.events import InteractionKind
from teachbot.perception.vision.body import (
    FINGERS,
    INDEX_MCP,
    INDEX_TIP,
    POSE_ELBOW,
    POSE_WRIST,
    WRIST,
    BodyObservation,
    HandObservation,
)

__all__ = [
    "TOGETHER",
    "FingerState",
    "FrameInteraction",
    "InteractionSmoother",
    "Ray",
    "best_point",
    "classify_frame",
    "finger_states",
    "hand_groups",
]

#: Tip-to-wrist over middle-joint-to-wrist distance from which a finger counts as extended...
EXTENDED_RATIO = 1.25
#: ...and below which it counts as curled.
CURLED_RATIO = 1.0
#: Straightness (cosine between the finger's two segments) an extended finger needs.
STRAIGHT_COS = 0.75


@dataclass(frozen=True)
class FingerState:
    """One finger's pose."""

    ratio: float
    """Tip-to-wrist over middle-joint-to-wrist distance (about 1.5 extended, < 1 curled)."""
    straightness: float
    """Cosine between the finger's proximal and distal segments (1 = straight)."""

    @property
    def extended(self) -> bool:
        return self.ratio >= EXTENDED_RATIO and self.straightness >= STRAIGHT_COS

    @property
    def curled(self) -> bool:
        return self.ratio < CURLED_RATIO


@dataclass(frozen=True)
class Ray:
    """A pointing ray in frame pixels."""

    origin: tuple[float, float]
    """The fingertip."""
    direction: tuple[float, float]
    """Unit vector along the finger (blended with the forearm when visible)."""


@dataclass(frozen=True, eq=False)
class FrameInteraction:
    """The interaction seen in one frame."""

    kind: InteractionKind
    """point | show | none."""
    score: float
    """Confidence in [0, 1]."""
    hand: HandObservation | None = None
    """The hand that points or shows."""
    ray: Ray | None = None
    """For point: the pointing ray."""
    hands: tuple[HandObservation, ...] = ()
    """For show: every hand that holds the object (one or two)."""
    reason: str = ""
    """Which rule decided."""


def finger_states(hand: HandObservation) -> dict[str, FingerState]:
    """Extension of index, middle, ring and pinky."""
    points = hand.world if hand.world is not None else hand.landmarks
    states = {}
    for name, (mcp, pip, _, tip) in FINGERS.items():
        proximal = points[pip] - points[mcp]
        distal = points[tip] - points[pip]
        norm = float(np.linalg.norm(proximal) * np.linalg.norm(distal)) or 1e-9
        to_pip = float(np.linalg.norm(points[pip] - points[WRIST])) or 1e-9
        states[name] = FingerState(
            ratio=float(np.linalg.norm(points[tip] - points[WRIST])) / to_pip,
            straightness=float(proximal @ distal) / norm,
        )
    return states


def _pointing(hand: HandObservation, states: dict[str, FingerState]) -> float:
    """How much the hand points, in [0, 1] (0: it does not)."""
    index = states["index"]
    curled = sum(states[f].curled for f in ("middle", "ring", "pinky"))
    if not index.extended or curled < 2:
        return 0.0
    strength = min(1.0, (index.ratio - 1.0) / 0.5) * (0.75 + 0.25 * (curled == 3))
    return float(strength * hand.score)


def _pointing_ray(hand: HandObservation, body: BodyObservation) -> Ray:
    tip = hand.landmarks[INDEX_TIP, :2]
    direction = tip - hand.landmarks[INDEX_MCP, :2]
    direction = direction / (np.linalg.norm(direction) or 1.0)
    forearm = _forearm(hand, body)
    if forearm is not None:  # the arm steadies a short, foreshortened finger
        direction = 0.7 * direction + 0.3 * forearm
        direction = direction / (np.linalg.norm(direction) or 1.0)
    return Ray((float(tip[0]), float(tip[1])), (float(direction[0]), float(direction[1])))


def _forearm(hand: HandObservation, body: BodyObservation) -> np.ndarray | None:
    """Unit elbow-to-wrist vector of the arm whose wrist is at this hand, if visible."""
    best = None
    for side in ("left", "right"):
        elbow, wrist = body.pose_point(POSE_ELBOW[side]), body.pose_point(POSE_WRIST[side])
        if elbow is None or wrist is None:
            continue
        gap = float(np.linalg.norm(wrist - hand.landmarks[WRIST, :2]))
        if gap < 1.5 * hand.size and (best is None or gap < best[0]):
            v = wrist - elbow
            best = (gap, v / (np.linalg.norm(v) or 1.0))
    return None if best is None else best[1]


def _raised(hand: HandObservation, body: BodyObservation) -> bool:
    """Held up: above its elbow when the pose sees the arm, else off the frame's bottom edge."""
    wrist = hand.landmarks[WRIST, :2]
    for side in ("left", "right"):
        elbow, pose_wrist = body.pose_point(POSE_ELBOW[side]), body.pose_point(POSE_WRIST[side])
        if elbow is None or pose_wrist is None:
            continue
        if np.linalg.norm(pose_wrist - wrist) < 1.5 * hand.size:
            return bool(wrist[1] < elbow[1] + 0.5 * hand.size)
    return bool(wrist[1] < 0.95 * body.height)


def classify_frame(body: BodyObservation) -> FrameInteraction:
    """The interaction in one frame (see the module docstring for the rules)."""
    best_point: tuple[float, HandObservation] | None = None
    holding: list[HandObservation] = []
    for hand in body.hands:
        states = finger_states(hand)
        strength = _pointing(hand, states)
        if strength > 0 and (best_point is None or strength > best_point[0]):
            best_point = (strength, hand)
            continue
        if strength > 0:
            continue
        extended = sum(s.extended for s in states.values())
        if extended >= 3:
            continue  # an open hand: waving, shrugging
        if _raised(hand, body):
            holding.append(hand)
    if best_point is not None:
        return _as_point(*best_point, body)
    if holding:
        score = float(np.mean([h.score for h in holding])) * (1.0 if len(holding) > 1 else 0.8)
        return FrameInteraction(
            InteractionKind.SHOW,
            score,
            holding[0],
            hands=tuple(holding),
            reason="bent fingers held up" + (" with both hands" if len(holding) > 1 else ""),
        )
    reason = "no hand" if not body.hands else "open or lowered hands"
    return FrameInteraction(InteractionKind.NONE, 1.0 if not body.hands else 0.7, reason=reason)


def best_point(body: BodyObservation) -> FrameInteraction | None:
    """The most pointing hand as a point with its ray, or None when no hand points."""
    best: tuple[float, HandObservation] | None = None
    for hand in body.hands:
        strength = _pointing(hand, finger_states(hand))
        if strength > 0 and (best is None or strength > best[0]):
            best = (strength, hand)
    return None if best is None else _as_point(*best, body)


def _as_point(strength: float, hand: HandObservation, body: BodyObservation) -> FrameInteraction:
    """A pointing hand as a point, with its ray."""
    return FrameInteraction(
        InteractionKind.POINT,
        strength,
        hand,
        _pointing_ray(hand, body),
        reason="index extended, other fingers curled",
    )


#: Two hands closer than this many hand sizes (wrist to wrist) may hold one object together.
TOGETHER = 6.0


def hand_groups(hands: tuple[HandObservation, ...]) -> list[tuple[HandObservation, ...]]:
    """The ways the hands may hold something: both together first (when near each other),
    then each alone."""
    groups: list[tuple[HandObservation, ...]] = []
    if len(hands) >= 2:
        a, b = hands[0], hands[1]
        gap = float(np.linalg.norm(a.landmarks[WRIST, :2] - b.landmarks[WRIST, :2]))
        if gap < TOGETHER * max(a.size, b.size):
            groups.append((a, b))
    groups.extend((h,) for h in hands)
    return groups


class InteractionSmoother:
    """A score-weighted vote over the last ``window`` seconds of frames, and a gesture must
    persist ``persist`` seconds before it counts.

    One frame of a waving hand, or one missed detection, does not flip the interaction; a
    point or a show starts only once the frames have shown it without a break for
    ``persist`` seconds (a swinging arm passes through a pointing pose for a frame or two),
    so it is reported that much later than its first frame (docs/perception.md measures it).
    """

    def __init__(self, window: float = 0.5, persist: float = 0.0) -> None:
        if window < 0:
            raise ValueError(f"window must not be negative, got {window}")
        if persist < 0:
            raise ValueError(f"persist must not be negative, got {persist}")
        self.window = window
        self.persist = persist
        self._recent: deque[tuple[float, FrameInteraction]] = deque()
        self._run: tuple[InteractionKind, float] | None = None  # the raw kind, since when
        self._current = InteractionKind.NONE

    def update(self, timestamp: float, frame: FrameInteraction) -> FrameInteraction:
        """Add a frame; returns the smoothed interaction (latest hand and ray of that kind)."""
        self._recent.append((timestamp, frame))
        while self._recent and self._recent[0][0] < timestamp - self.window:
            self._recent.popleft()
        if self._run is None or self._run[0] is not frame.kind:
            self._run = (frame.kind, timestamp)
        votes: dict[InteractionKind, float] = {}
        for _, f in self._recent:
            votes[f.kind] = votes.get(f.kind, 0.0) + f.score
        kind = max(votes, key=lambda k: (votes[k], k == frame.kind))
        total = sum(votes.values()) or 1.0
        if kind is not InteractionKind.NONE and kind is not self._current:
            run_kind, since = self._run
            if run_kind is not kind or timestamp - since < self.persist - 1e-9:
                # a new gesture, not yet held long enough: what was before, while it lasts
                held = self._current if votes.get(self._current, 0.0) > 0 else InteractionKind.NONE
                self._current = held
                if held is InteractionKind.NONE:
                    return FrameInteraction(
                        InteractionKind.NONE,
                        1.0 - votes[kind] / total,
                        reason=f"{kind} for {timestamp - since:.2f} s, not yet {self.persist} s",
                    )
                kind = held
        self._current = kind
        share = votes.get(kind, 0.0) / total
        latest = next((f for _, f in reversed(self._recent) if f.kind is kind), frame)
        return FrameInteraction(
            kind, share, latest.hand, latest.ray, latest.hands, f"smoothed: {latest.reason}"
        )

    def reset(self) -> None:
        self._recent.clear()
        self._run = None
        self._current = InteractionKind.NONE
