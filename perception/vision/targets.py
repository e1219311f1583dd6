"""The target object patch for each interaction type.

- point: the object region the pointing ray reaches first, among the candidate regions of the
  frame (``teachbot.perception.vision.candidates``), the person and hands masked out; when the
  region reached
  is much wider than a hand (touching objects merged into one region), it is narrowed to the
  colour-coherent part at the hit point;
- show: the object the hand(s) hold, segmented from the hand landmarks
  (``teachbot.perception.vision.held``);
- speak: the candidate regions on the table (the dialogue takes the only one, or asks).

Every target carries its full-frame mask and box and cuts its own patch for the descriptors.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import cv2
import numpy as np

from teachbot.perception.events import InteractionKind, ObjectView
from teachbot.perception.vision.body import BodyObservation, HandObservation
from teachbot.perception.vision.interaction import FrameInteraction, Ray

__all__ = [
    "Target",
    "extract_target",
    "lift_exposure",
    "person_mask",
    "point_target",
    "show_target",
    "skin_gain",
    "skin_mask",
    "speak_targets",
]

_TORSO = (11, 12, 24, 23)  # shoulders and hips, as a polygon


@dataclass(frozen=True, eq=False)
class Target:
    """One object region in a frame."""

    kind: InteractionKind
    """The interaction that selected it."""
    box: tuple[int, int, int, int]
    """x, y, w, h in frame pixels."""
    mask: np.ndarray
    """H x W bool object mask."""
    score: float
    """How object-like and how well selected, in [0, 1]."""

    def patch(self, frame: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The RGB crop and its mask, ready for a descriptor."""
        x, y, w, h = self.box
        return frame[y : y + h, x : x + w].copy(), self.mask[y : y + h, x : x + w].copy()

    def view(self, frame: np.ndarray, source: str) -> ObjectView:
        image, mask = self.patch(frame)
        x, y, w, h = self.box
        return ObjectView(f"{source}@{x},{y},{w},{h}", image=image, mask=mask, box=self.box)


#: Skin in YCrCb (a broad range; used only near detected hands, and on faces).
SKIN_LOW, SKIN_HIGH = (0, 135, 85), (255, 180, 135)
#: The colour rules' floor: a hand darker than this grey level (0-255, the median over its
#: hull) is judged as if it were this bright (``skin_gain``, ``lift_exposure``). Chosen on the
#: dev clips (01-06, every 10th frame, tracking) darkened x0.5 / as they are: floor 40 gave
#: usable 0.40 / 0.73, 55 gave 0.63 / 0.73, 65 gave 0.66 / 0.73 (clip 03 lost 0.95 -> 0.86);
#: their hands' bone pixels sit at 42-59...
SKIN_MIN_LUMA = 55.0
#: ...brightened at most this much.
SKIN_GAIN_MAX = 4.0


def skin_gain(image: np.ndarray, hand: np.ndarray) -> float:
    """How much brighter ``skin_mask`` must see ``image``, from the hand's pixels (``hand``,
    a bool mask): a hand darker than ``SKIN_MIN_LUMA`` is judged as if it were that bright.
    An exposure change scales Cr - 128 and Cb - 128 with the brightness, so this undoes a
    darker camera or a dimmer room; a hand at or above the floor is judged as it is."""
    if not hand.any():
        return 1.0
    luma = float(np.median(cv2.cvtColor(image, cv2.COLOR_RGB2GRAY)[hand]))
    return float(min(SKIN_GAIN_MAX, max(1.0, SKIN_MIN_LUMA / max(luma, 1.0))))


def lift_exposure(frame: np.ndarray, hands: tuple[HandObservation, ...]) -> np.ndarray:
    """The frame brightened until its hands reach ``SKIN_MIN_LUMA`` (at most
    ``SKIN_GAIN_MAX`` times), or the frame itself when they already do: what the show and
    point rules read colours from. A darker camera shrinks every colour difference with the
    brightness, so both the skin test and the held object's contrast with the scene fail
    together on it (dev clips at half brightness: usable show 0.64 -> 0.00 before this)."""
    if not hands:
        return frame
    pts = np.concatenate([h.landmarks[:, :2] for h in hands])
    x0, y0 = np.clip(pts.min(axis=0), 0, None).astype(int)
    x1, y1 = (pts.max(axis=0) + 1).astype(int)
    crop = frame[y0:y1, x0:x1]  # the hands' box only: the grey conversion is then cheap
    if crop.size == 0:
        return frame
    on = np.zeros(crop.shape[:2], bool)
    for hand in hands:
        moved = replace(hand, landmarks=hand.landmarks - np.array([x0, y0, 0.0]))
        on |= _hand_hull(crop.shape[:2], moved, 0.0)
    gain = skin_gain(np.ascontiguousarray(crop), on)
    return frame if gain == 1.0 else cv2.convertScaleAbs(frame, alpha=gain)


def skin_mask(frame: np.ndarray, gain: float = 1.0) -> np.ndarray:
    """Skin-coloured pixels, judged as if the frame were ``gain`` times brighter.

    Cr and Cb lie 128 plus a share of the brightness, so a darker camera (or a dim room)
    pulls a hand's Cr under the range's floor (dev clips at half brightness: 73% -> 11% of
    the hands' bone pixels still skin); ``skin_gain`` says how much to brighten by."""
    if gain != 1.0:
        frame = cv2.convertScaleAbs(frame, alpha=gain)
    ycrcb = cv2.cvtColor(frame, cv2.COLOR_RGB2YCrCb)
    return cv2.inRange(ycrcb, SKIN_LOW, SKIN_HIGH).astype(bool)


def _hand_hull(shape: tuple[int, int], hand: HandObservation, grow: float) -> np.ndarray:
    """The hand's convex hull pushed ``grow`` hand sizes outward (cheaper than a dilation)."""
    mask = np.zeros(shape, np.uint8)
    hull = cv2.convexHull(hand.landmarks[:, :2].astype(np.float32)).reshape(-1, 2)
    centre = hull.mean(axis=0)
    outward = hull - centre
    lengths = np.linalg.norm(outward, axis=1, keepdims=True)
    hull = hull + outward / np.maximum(lengths, 1e-6) * grow * hand.size
    cv2.fillConvexPoly(mask, hull.astype(np.int32), 1)
    return mask.astype(bool)


def person_mask(frame: np.ndarray, body: BodyObservation, torso: bool = True) -> np.ndarray:
    """Pixels that belong to the person: hands (and the skin next to them), torso and arms."""
    shape = frame.shape[:2]
    mask = np.zeros(shape, bool)
    if body.hands:
        hands = np.zeros(shape, bool)
        for hand in body.hands:
            hands |= _hand_hull(shape, hand, 0.0)
        skin = skin_mask(frame, skin_gain(frame, hands))
        for hand in body.hands:
            near = _hand_hull(shape, hand, 1.0)
            mask |= _hand_hull(shape, hand, 0.25) | (skin & near)
    if torso and body.pose is not None:
        points = [body.pose_point(i) for i in _TORSO]
        if all(p is not None for p in points):
            polygon = np.array(points, np.int32)
            canvas = np.zeros(shape, np.uint8)
            cv2.fillConvexPoly(canvas, cv2.convexHull(polygon), 1)
            mask |= canvas.astype(bool)
        for a, b in ((11, 13), (13, 15), (12, 14), (14, 16)):
            pa, pb = body.pose_point(a), body.pose_point(b)
            if pa is not None and pb is not None:
                canvas = np.zeros(shape, np.uint8)
                width = max(4, int(0.04 * max(shape)))
                cv2.line(canvas, tuple(pa.astype(int)), tuple(pb.astype(int)), 1, width)
                mask |= canvas.astype(bool)
    return mask


def _candidates(frame: np.ndarray, exclude: np.ndarray, limit: int = 8) -> list[Any]:
    from teachbot.perception.vision.candidates import find_candidates

    return find_candidates(frame, exclude=exclude, max_candidates=limit)


def _box_of(
    mask: np.ndarray, within: tuple[int, int, int, int] | None = None
) -> tuple[int, int, int, int]:
    """The bounding box of a mask (searched inside ``within`` when given, for speed)."""
    if within is not None:
        x, y, w, h = within
        ys, xs = np.nonzero(mask[y : y + h, x : x + w])
        if xs.size:
            xs, ys = xs + x, ys + y
        else:
            ys, xs = np.nonzero(mask)
    else:
        ys, xs = np.nonzero(mask)
    x0, y0, x1, y1 = int(xs.min()), int(ys.min()), int(xs.max()), int(ys.max())
    return x0, y0, x1 - x0 + 1, y1 - y0 + 1


def _colour_region(
    frame: np.ndarray,
    within: np.ndarray,
    box: tuple[int, int, int, int],
    seed: tuple[int, int],
    radius: int,
) -> np.ndarray:
    """The part of ``within`` that has the seed's colour and is connected to the seed.

    The colour is the mean Lab over a small disc at the seed; lightness counts half, so that
    one object's lit and shaded faces stay together while a neighbour of another hue does not.
    """
    bx, by, bw, bh = box
    crop = within[by : by + bh, bx : bx + bw]
    sx, sy = seed[0] - bx, seed[1] - by
    lab = cv2.cvtColor(frame[by : by + bh, bx : bx + bw], cv2.COLOR_RGB2Lab).astype(np.float32)
    disc = np.zeros(crop.shape, np.uint8)
    cv2.circle(disc, (sx, sy), max(2, radius), 1, -1)
    pick = disc.astype(bool) & crop
    if not pick.any():
        return within
    reference = lab[pick].mean(axis=0)
    diff = lab - reference
    distance = np.sqrt(0.25 * diff[..., 0] ** 2 + diff[..., 1] ** 2 + diff[..., 2] ** 2)
    similar = ((distance < 18.0) & crop).astype(np.uint8)
    similar = cv2.morphologyEx(similar, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
    count, labels = cv2.connectedComponents(similar)
    if count <= 1:
        return within
    at_seed = labels[sy, sx] if 0 <= sy < bh and 0 <= sx < bw else 0
    if at_seed == 0:  # the seed pixel itself was opened away: the largest part under the disc
        under = labels[pick]
        under = under[under > 0]
        if under.size == 0:
            return within
        at_seed = int(np.bincount(under).argmax())
    out = np.zeros_like(within)
    out[by : by + bh, bx : bx + bw] = labels == at_seed
    return out


def point_target(
    frame: np.ndarray,
    body: BodyObservation,
    ray: Ray,
    hand: HandObservation,
    max_reach: float = 4.0,
) -> Target | None:
    """The candidate region the ray reaches first within ``max_reach`` hand sizes."""
    exclude = person_mask(frame, body)
    size = hand.size
    origin = np.array(ray.origin)
    direction = np.array(ray.direction)
    tolerance = max(6.0, 0.15 * size)
    min_area = (0.3 * size) ** 2
    hits: list[tuple[float, float, int, np.ndarray, tuple[int, int], tuple[int, int, int, int]]]
    hits = []
    for candidate in _candidates(frame, exclude):
        bx, by, bw, bh = candidate.box
        ys, xs = np.nonzero(candidate.mask[by : by + bh, bx : bx + bw])
        if xs.size < min_area:
            continue
        xs, ys = xs + bx, ys + by
        step = max(1, xs.size // 4000)
        pts = np.stack([xs[::step], ys[::step]], axis=1).astype(np.float64) - origin
        along = pts @ direction
        across = np.abs(pts[:, 0] * direction[1] - pts[:, 1] * direction[0])
        hit = (across <= tolerance) & (along >= -0.5 * size) & (along <= max_reach * size)
        if not hit.any():
            continue
        first = int(np.argmin(np.where(hit, along, np.inf)))
        seed = (int(xs[::step][first]), int(ys[::step][first]))
        hits.append(
            (
                float(along[first]),
                float(candidate.score),
                xs.size,
                candidate.mask,
                seed,
                candidate.box,
            )
        )
    if not hits:
        return None
    # The region reached first; among regions reached about as early (nested or touching
    # candidates), the most object-like, then the smallest.
    first_t = min(h[0] for h in hits)
    early = [h for h in hits if h[0] <= first_t + 0.5 * size]
    t_hit, score, _, mask, seed, box = max(early, key=lambda h: (round(h[1], 1), -h[2]))
    inside = origin + direction * (t_hit + 0.25 * size)
    ix, iy = round(float(inside[0])), round(float(inside[1]))
    bx, by, bw, bh = box
    if bx <= ix < bx + bw and by <= iy < by + bh and mask[iy, ix]:
        seed = (ix, iy)
    # Touching objects can come out as one region: keep the colour-coherent part that the
    # ray enters (the whole region when that part is a speck: a highlight, a shadow).
    narrowed = _colour_region(frame, mask, box, seed, int(0.1 * size))
    bx, by, bw, bh = box
    kept, whole = narrowed[by : by + bh, bx : bx + bw].sum(), mask[by : by + bh, bx : bx + bw].sum()
    if kept >= max(min_area, 0.1 * whole):
        mask = narrowed
    closeness = 1.0 - min(1.0, max(0.0, t_hit) / (max_reach * size))
    return Target(InteractionKind.POINT, _box_of(mask, box), mask, 0.5 * score + 0.5 * closeness)


def show_target(
    frame: np.ndarray, body: BodyObservation, hands: tuple[HandObservation, ...]
) -> Target | None:
    """The object the hands hold (``teachbot.perception.vision.held``), both hands together
    first, then each alone."""
    from teachbot.perception.vision.held import held_object
    from teachbot.perception.vision.interaction import hand_groups

    for group in hand_groups(hands):
        held = held_object(frame, body, group)
        if held is not None:
            return Target(InteractionKind.SHOW, held.box, held.mask, held.score)
    return None


def _inside(inner: tuple[int, int, int, int], outer: tuple[int, int, int, int]) -> float:
    """Share of ``inner``'s box area that lies inside ``outer``'s box."""
    ix, iy, iw, ih = inner
    ox, oy, ow, oh = outer
    w = max(0, min(ix + iw, ox + ow) - max(ix, ox))
    h = max(0, min(iy + ih, oy + oh) - max(iy, oy))
    return w * h / max(1, iw * ih)


#: How much better than its parts a region must score to be one object rather than a row.
_WHOLE_OVER_PARTS = 1.1


def _same_object(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> bool:
    """Nested or mostly overlapping boxes: one object found twice."""
    from teachbot.perception.vision.candidates import box_iou

    return _inside(a, b) > 0.7 or _inside(b, a) > 0.7 or box_iou(a, b) > 0.5


def speak_targets(frame: np.ndarray, body: BodyObservation, limit: int = 5) -> list[Target]:
    """The distinct object candidates in view, best first, the person masked out.

    The dialogue takes the only one or asks which, so near-duplicates must not count: a region
    that groups two or more other candidates (a row of touching blocks) without clearly
    outscoring them, a region lying inside
    a better one (a highlight on a ball) or around it (the toy and a box around it, on the
    iCub table), and regions scoring under half the best are dropped.
    """
    exclude = person_mask(frame, body)
    found = _candidates(frame, exclude, 2 * limit)
    if not found:
        return []
    best = max(c.score for c in found)
    strong = [c for c in found if c.score >= 0.5 * best]
    groups = set()
    for i, c in enumerate(strong):
        parts = [o for j, o in enumerate(strong) if j != i and _inside(o.box, c.box) > 0.8]
        # A region holding two or more others is a row of objects, unless it clearly
        # outscores them: then it is one object and they are its parts (a lego brick's studs).
        if len(parts) >= 2 and c.score < _WHOLE_OVER_PARTS * max(o.score for o in parts):
            groups.add(i)
    kept: list[Any] = []
    for i, c in enumerate(strong):
        if i in groups or any(_same_object(c.box, k.box) for k in kept):
            continue
        kept.append(c)
    if not kept:  # everything strong was a group: the best region still is an object
        kept = [max(found, key=lambda c: c.score)]
    return [Target(InteractionKind.SPEAK, c.box, c.mask, c.score) for c in kept[:limit]]


def extract_target(
    frame: np.ndarray,
    body: BodyObservation,
    interaction: FrameInteraction,
    max_reach: float = 4.0,
) -> Target | None:
    """The target of a point or show (None for none, or when nothing is found)."""
    if interaction.kind is InteractionKind.POINT and interaction.ray and interaction.hand:
        return point_target(frame, body, interaction.ray, interaction.hand, max_reach)
    if interaction.kind is InteractionKind.SHOW:
        return show_target(frame, body, interaction.hands or (interaction.hand,))  # type: ignore[arg-type]
    return None
