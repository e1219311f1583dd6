"""The object a hand holds: a segmentation prompted by the hand landmarks.

A person showing an object holds it in or next to the hand; what the fingers do varies (a fist
round a bottle, a flat palm under a ball, a thumb along a book), so the show rule asks this
module whether a hand has an object attached, and the show target is that object.

How (``held_object``): a region of interest around the hand(s), cut by OpenCV's GrabCut (or
watershed, ``method="watershed"``) on a small copy of it, with seeds from the landmarks:

- background for sure: the hand itself (its skeleton drawn thick and the palm), skin-coloured
  pixels near it, the face (pose landmarks), the ROI's edge where it is not the frame's edge;
- probably object: the grasp, i.e. the pixels the fingers close round (the hand's hull less
  the hand) and, with two hands, the span between them, plus the pixels of a colour unlike
  the ROI's border that touch the grasp;
- the rest probably background.

The cut's parts that touch the hand are the object. It is rejected when it is not an object
a hand holds: nearly the whole ROI (the scene), on the frame's edge far from the hand (a
sleeve at the top edge), mostly skin (a face, an arm), or a speck. Measured against the
painted GestureIMT objects: docs/perception.md, ``benchmarks/perception_held.py``.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from teachbot.perception.vision.body import BodyObservation, HandObservation
from teachbot.perception.vision.candidates import border_colours, colour_distance, weighted_lab
from teachbot.perception.vision.targets import skin_gain, skin_mask

__all__ = ["HELD_METHODS", "Held", "find_held", "held_object"]

HELD_METHODS = ("grabcut", "watershed")

#: The ROI reaches this many hand sizes beyond the hands (a book, a ball bigger than a hand).
ROI_REACH = 3.0
#: ...and this many when the object runs out of that ROI.
WIDE_REACH = 6.0
#: Longest side of the copy the cut works on (pixels): speed over detail.
WORK_SIDE = 64
#: Longest side of the copy the scene's colours are learnt from.
SCENE_SIDE = 64
#: GrabCut iterations.
GC_ITER = 2
#: A part within this many hand sizes of a landmark is attached to the hand.
ATTACH = 0.35
#: Erosions (work-copy pixels) of the span between two hands before it is sure object.
SPAN_ERODE = 3
#: Rejections: object area over the ROI's (the scene), skin share, least area in hand sizes².
MAX_ROI_SHARE = 0.8
MAX_SKIN = 0.5
MIN_AREA = 0.15
#: Least colour distance (weighted Lab) from the scene for a pixel to seed the object.
DISTINCT_LEVEL = 14.0
#: Share of a frame-edge side the object may cover when the hand is not at that edge.
MAX_EDGE_RUN = 0.35

_PALM = (0, 1, 5, 9, 13, 17)
_BONES = (
    (0, 1), (1, 2), (2, 3), (3, 4), (0, 5), (5, 6), (6, 7), (7, 8), (5, 9), (9, 10), (10, 11),
    (11, 12), (9, 13), (13, 14), (14, 15), (15, 16), (13, 17), (17, 18), (18, 19), (19, 20),
    (0, 17),
)  # fmt: skip
_FACE = tuple(range(11))  # pose landmarks: nose, eyes, ears, mouth


@dataclass(frozen=True, eq=False)
class Held:
    """A held object's region in the frame."""

    mask: np.ndarray
    """H x W bool."""
    box: tuple[int, int, int, int]
    """x, y, w, h."""
    score: float
    """Colour contrast with its surroundings, in [0, 1]."""
    why: str = ""
    """Why it was kept (or, for a rejected one, why not)."""


def _face_polygon(body: BodyObservation) -> np.ndarray | None:
    """The face's hull from the pose (nose, eyes, ears, mouth), grown to cover chin and hair."""
    points = [body.pose_point(i) for i in _FACE]
    seen = np.array([p for p in points if p is not None], np.float32)
    if len(seen) < 4:
        return None
    centre = seen.mean(axis=0)
    spread = max(8.0, float(np.linalg.norm(seen - centre, axis=1).max()))
    hull = cv2.convexHull(seen).reshape(-1, 2)
    out = hull - centre
    out = out / np.maximum(np.linalg.norm(out, axis=1, keepdims=True), 1e-6)
    return (hull + out * 0.8 * spread + np.array([0.0, 0.5 * spread])).astype(np.float32)


def _roi(
    hands: tuple[HandObservation, ...], shape: tuple[int, int], reach_sizes: float
) -> tuple[int, int, int, int, float]:
    """x0, y0, x1, y1 and the scale to the work copy."""
    pts = np.concatenate([h.landmarks[:, :2] for h in hands])
    reach = reach_sizes * max(h.size for h in hands)
    x0, y0 = np.maximum(pts.min(axis=0) - reach, 0).astype(int)
    x1 = int(min(shape[1], pts[:, 0].max() + reach))
    y1 = int(min(shape[0], pts[:, 1].max() + reach))
    scale = min(1.0, WORK_SIDE / max(1, x1 - x0, y1 - y0))
    return int(x0), int(y0), x1, y1, scale


def _seeds(
    rgb: np.ndarray,
    hands: tuple[HandObservation, ...],
    body: BodyObservation,
    roi: tuple[int, int, int, int, float],
    scene: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Work-copy image, GrabCut label map (GC_*), the hand-attachment zone, the pixels of
    the scene's colours (watershed's background marker), and the skin."""
    x0, y0, x1, y1, scale = roi
    crop = rgb[y0:y1, x0:x1]
    h, w = max(4, round((y1 - y0) * scale)), max(4, round((x1 - x0) * scale))
    small = cv2.resize(crop, (w, h), interpolation=cv2.INTER_AREA)
    offset = np.array([x0, y0], np.float64)
    labels = np.full((h, w), cv2.GC_PR_BGD, np.uint8)
    hand_px = np.zeros((h, w), np.uint8)
    grasp = np.zeros((h, w), np.uint8)
    attach = np.zeros((h, w), np.uint8)
    for hand in hands:
        pts = (hand.landmarks[:, :2] - offset) * scale
        size = hand.size * scale
        thick = max(1, round(0.18 * size))
        for a, b in _BONES:
            cv2.line(hand_px, tuple(pts[a].astype(int)), tuple(pts[b].astype(int)), 1, thick)
        cv2.fillConvexPoly(hand_px, cv2.convexHull(pts[list(_PALM)].astype(np.int32)), 1)
        cv2.fillConvexPoly(grasp, cv2.convexHull(pts.astype(np.int32)), 1)
        for p in pts:
            cv2.circle(attach, tuple(p.astype(int)), max(1, round(ATTACH * size)), 1, -1)
    if len(hands) == 2:  # the span between two hands holding one thing
        both = np.concatenate([(hd.landmarks[:, :2] - offset) * scale for hd in hands])
        cv2.fillConvexPoly(grasp, cv2.convexHull(both.astype(np.int32)), 1)
    skin = skin_mask(small, skin_gain(small, hand_px > 0))
    near = cv2.dilate(attach, np.ones((3, 3), np.uint8), iterations=2) > 0
    hand_area = hand_px > 0
    # The hand's own pixels are background where they are skin; where they are not, the object
    # is in front of the hand (a disc held by its rim, a box over the palm).
    background = skin & hand_area
    face = _face_polygon(body)
    if face is not None:  # the face's skin; an object held in front of the face is not cut
        canvas = np.zeros((h, w), np.uint8)
        cv2.fillConvexPoly(canvas, ((face - offset) * scale).astype(np.int32), 1)
        background |= canvas.astype(bool) & skin
    # Colours unlike the frame's border (the scene behind) that touch the hand are the object's.
    distinct = colour_distance(weighted_lab(small), scene)
    zone = ((attach > 0) | (grasp > 0)) & ~background
    level = max(DISTINCT_LEVEL, 0.5 * float(distinct[zone].max())) if zone.any() else 1e9
    _, parts = cv2.connectedComponents(((distinct > level) & ~background).astype(np.uint8))
    touching = np.unique(parts[zone])
    touching = touching[touching > 0]
    if len(hands) == 2:
        labels[(grasp > 0) & ~background] = cv2.GC_PR_FGD
        # The middle of the span between two hands holding one thing is the thing, whatever
        # its colour: a white box before a white ceiling would otherwise be taken for it.
        off_hand = (grasp > 0) & ~(cv2.dilate(hand_px, np.ones((3, 3), np.uint8), iterations=2) > 0)
        kernel = np.ones((3, 3), np.uint8)
        span = cv2.erode(off_hand.astype(np.uint8), kernel, iterations=SPAN_ERODE) > 0
        labels[span & ~skin & ~background] = cv2.GC_FGD
    else:
        labels[(grasp > 0) & ~hand_area & ~background] = cv2.GC_PR_FGD
    labels[np.isin(parts, touching)] = cv2.GC_PR_FGD
    labels[skin & near & ~background] = cv2.GC_PR_BGD
    labels[background] = cv2.GC_BGD
    height, width = rgb.shape[:2]
    if y0 > 0:
        labels[0] = cv2.GC_BGD
    if y1 < height:
        labels[-1] = cv2.GC_BGD
    if x0 > 0:
        labels[:, 0] = cv2.GC_BGD
    if x1 < width:
        labels[:, -1] = cv2.GC_BGD
    scene_like = (distinct < 0.5 * DISTINCT_LEVEL) & (labels == cv2.GC_PR_BGD)
    return small, labels, attach.astype(bool), scene_like, skin


def scene_colours(frame: np.ndarray) -> np.ndarray:
    """The colours of the frame's border (weighted Lab clusters, on a 64 px copy): the scene
    a held object stands out from. The ROI's own border would not do: a big object held close
    crosses it, and its colour would count as scene."""
    height, width = frame.shape[:2]
    scale = min(1.0, SCENE_SIDE / max(height, width))
    small = cv2.resize(frame, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
    lab = weighted_lab(small)
    return border_colours(lab, np.zeros(lab.shape[:2], bool))


def _cut_grabcut(small: np.ndarray, labels: np.ndarray) -> np.ndarray | None:
    gc = labels.copy()
    fg = (gc == cv2.GC_PR_FGD) | (gc == cv2.GC_FGD)
    if fg.sum() < 4 or (gc == cv2.GC_BGD).sum() < 4:
        return None
    bgd, fgd = np.zeros((1, 65), np.float64), np.zeros((1, 65), np.float64)
    try:
        cv2.grabCut(
            small[..., ::-1].copy(), gc, (0, 0, 0, 0), bgd, fgd, GC_ITER, cv2.GC_INIT_WITH_MASK
        )
    except cv2.error:
        return None  # flat colour statistics
    return (gc == cv2.GC_FGD) | (gc == cv2.GC_PR_FGD)


def _cut_watershed(
    small: np.ndarray, labels: np.ndarray, scene_like: np.ndarray
) -> np.ndarray | None:
    markers = np.zeros(labels.shape, np.int32)
    markers[scene_like] = 1
    sure_fg = cv2.erode(((labels == cv2.GC_PR_FGD) * 1).astype(np.uint8), np.ones((3, 3)))
    if not sure_fg.any():
        return None
    markers[labels == cv2.GC_BGD] = 1
    markers[sure_fg > 0] = 2
    blurred = cv2.GaussianBlur(small, (3, 3), 0)[..., ::-1].copy()
    cv2.watershed(blurred, markers)
    return markers == 2


def held_object(
    frame: np.ndarray,
    body: BodyObservation,
    hands: tuple[HandObservation, ...],
    method: str = "grabcut",
    scene: np.ndarray | None = None,
) -> Held | None:
    """The object the hand(s) hold, or None (see the module docstring). ``scene`` is the
    frame's :func:`scene_colours`, when the caller already has them."""
    found = find_held(frame, body, hands, method, scene)
    return found if isinstance(found, Held) else None


def find_held(
    frame: np.ndarray,
    body: BodyObservation,
    hands: tuple[HandObservation, ...],
    method: str = "grabcut",
    scene: np.ndarray | None = None,
) -> Held | str:
    """As :func:`held_object`, but a rejection says why (for the perceiver's reason)."""
    if method not in HELD_METHODS:
        raise ValueError(f"method must be one of {', '.join(HELD_METHODS)}, got {method!r}")
    if not hands:
        return "no hand"
    height, width = frame.shape[:2]
    if scene is None:
        scene = scene_colours(frame)
    for reach in (ROI_REACH, WIDE_REACH):
        roi = _roi(hands, (height, width), reach)
        x0, y0, x1, y1, scale = roi
        if x1 - x0 < 8 or y1 - y0 < 8:
            return "hand at the frame's edge"
        small, labels, attach, scene_like, skin = _seeds(frame, hands, body, roi, scene)
        if method == "grabcut":
            cut = _cut_grabcut(small, labels)
        else:
            cut = _cut_watershed(small, labels, scene_like)
        if cut is None:
            return "nothing to cut"
        cut = cv2.morphologyEx(cut.astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
        _, parts = cv2.connectedComponents(cut)
        touching = np.unique(parts[attach & (cut > 0)])
        touching = touching[touching > 0]
        if not len(touching):
            return "nothing attached to the hand"
        obj = np.isin(parts, touching)
        if not _cut_by_roi(obj, roi, (height, width)):
            break  # else: a big object held close runs out of the ROI: once more, wider
    size = max(h.size for h in hands) * scale
    area = float(obj.sum())
    if area < MIN_AREA * size * size:
        return "a speck"
    if area > MAX_ROI_SHARE * obj.size:
        return "the whole scene"
    if float(skin[obj].mean()) > MAX_SKIN:
        return "skin"
    if _on_far_edge(obj, roi, (height, width), hands):
        return "along the frame's edge"
    rest = ~obj & (labels != cv2.GC_BGD)
    lab = cv2.cvtColor(small, cv2.COLOR_RGB2Lab).astype(np.float32)
    contrast = float(np.linalg.norm(lab[obj].mean(0) - lab[rest].mean(0))) if rest.any() else 0.0
    full = np.zeros((height, width), bool)
    full[y0:y1, x0:x1] = (
        cv2.resize(obj.astype(np.uint8), (x1 - x0, y1 - y0), interpolation=cv2.INTER_NEAREST) > 0
    )
    ys, xs = np.nonzero(full[y0:y1, x0:x1])
    if not xs.size:
        return "a speck"
    box = (int(xs.min() + x0), int(ys.min() + y0), int(np.ptp(xs) + 1), int(np.ptp(ys) + 1))
    return Held(full, box, float(1.0 - np.exp(-contrast / 25.0)), "attached to the hand")


def _cut_by_roi(
    obj: np.ndarray, roi: tuple[int, int, int, int, float], shape: tuple[int, int]
) -> bool:
    """The region runs into the ROI's edge (where that is not the frame's) along a tenth of it."""
    x0, y0, x1, y1, _ = roi
    band = 2
    sides = (
        (y0 > 0, obj[:band].any(axis=0)),
        (y1 < shape[0], obj[-band:].any(axis=0)),
        (x0 > 0, obj[:, :band].any(axis=1)),
        (x1 < shape[1], obj[:, -band:].any(axis=1)),
    )
    return any(inner and run.mean() > 0.1 for inner, run in sides)


def _on_far_edge(
    obj: np.ndarray,
    roi: tuple[int, int, int, int, float],
    shape: tuple[int, int],
    hands: tuple[HandObservation, ...],
) -> bool:
    """The region runs along a frame edge that no hand is near: a sleeve, a wall, a table."""
    x0, y0, x1, y1, _ = roi
    height, width = shape
    pts = np.concatenate([h.landmarks[:, :2] for h in hands])
    near = 0.6 * max(h.size for h in hands)
    edges = (
        (y0 == 0, obj[0], pts[:, 1].min() < near),
        (y1 == height, obj[-1], pts[:, 1].max() > height - near),
        (x0 == 0, obj[:, 0], pts[:, 0].min() < near),
        (x1 == width, obj[:, -1], pts[:, 0].max() > width - near),
    )
    for at_frame_edge, run, hand_there in edges:
        if at_frame_edge and not hand_there and run.mean() > MAX_EDGE_RUN:
            return True
    return False
