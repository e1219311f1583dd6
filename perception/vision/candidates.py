"""Candidate object regions in a robot camera frame, from classical segmentation only.

No detection or segmentation weights can be had on the robot, so the target-detection stage
(Azagra et al.: Mask R-CNN plus superpixels) needs a classical stand-in. Objects that people
teach sit on a table or in a hand and differ in colour from the surround: a colour model of the
frame border (the table, the wall) makes a per-pixel "distinctness" map, SLIC superpixels
smooth it, and connected regions at a few thresholds become candidates, scored by contrast, size
and border contact. `refine_region` cuts one object out around a rough box (where a pointing ray
lands, what a hand holds) with GrabCut seeded from the same map. Everything runs at a reduced
working resolution (about 200 px on the long side) and is scaled back to the frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from teachbot.perception.vision.images import check_rgb

__all__ = [
    "MAX_PIXELS",
    "Candidate",
    "border_colours",
    "border_distinctness",
    "box_iou",
    "colour_distance",
    "find_candidates",
    "refine_region",
    "weighted_lab",
]

#: Frames above this many pixels are refused (a robot camera frame is ~0.3-2 Mpx).
MAX_PIXELS = 50_000_000
#: Long side of the internal working image, in pixels.
_WORK_SIDE = 200
#: Frames smaller than this on either side hold no findable object: empty result.
_MIN_SIDE = 8
#: Lab weights: lightness counts less than colour (shading, vignetting, shadows).
_L_WEIGHT = 0.5
#: Distinctness levels (weighted Lab distance to the border colour model) that cut regions.
_LEVELS = (14.0, 22.0, 32.0)
#: Chroma jump (Lab a, b over two pixels) that separates touching objects of two colours.
_SPLIT_JUMP = 20.0
#: GrabCut: ROI long side (px), iterations; how many top candidates it refines, and how much
#: the refined box must agree (IoU) with the region's to replace it.
_GC_SIDE = 80
_GC_ITER = 2
_REFINE_TOP = 3
_REFINE_AGREE = 0.7
#: refine_region returns None below this object/surround colour contrast score.
_REFINE_MIN_SCORE = 0.15


@dataclass(frozen=True)
class Candidate:
    """One object-like region: its box and full-frame mask, and how object-like it looks."""

    box: tuple[int, int, int, int]  # x, y, w, h in frame pixels
    mask: np.ndarray  # H x W bool, full-frame object mask
    score: float  # higher = more object-like, in [0, 1]


# --- input checks ---------------------------------------------------------------------------


def _check_image(image: object) -> np.ndarray:
    return check_rgb(image, MAX_PIXELS)


def _check_exclude(exclude: object, shape: tuple[int, int]) -> np.ndarray | None:
    if exclude is None:
        return None
    if not isinstance(exclude, np.ndarray):
        raise ValueError(f"exclude must be a numpy array or None, got {type(exclude).__name__}")
    if exclude.shape != shape:
        raise ValueError(f"exclude must have the image's shape {shape}, got {exclude.shape}")
    if exclude.dtype != np.bool_ and not np.issubdtype(exclude.dtype, np.integer):
        raise ValueError(f"exclude must be a bool (or integer 0/1) mask, got dtype {exclude.dtype}")
    return exclude.astype(bool, copy=False)


def _check_box(box: object, shape: tuple[int, int]) -> tuple[int, int, int, int]:
    try:
        x, y, w, h = (int(v) for v in box)  # type: ignore[attr-defined]
    except (TypeError, ValueError) as exc:
        raise ValueError(f"seed_box must be four integers (x, y, w, h), got {box!r}") from exc
    if w <= 0 or h <= 0:
        raise ValueError(f"seed_box must have positive width and height, got {box!r}")
    height, width = shape
    if x >= width or y >= height or x + w <= 0 or y + h <= 0:
        raise ValueError(f"seed_box {box!r} lies outside the {width}x{height} image")
    return x, y, w, h


# --- the distinctness map -------------------------------------------------------------------


@dataclass
class _Work:
    """The frame at working resolution, and the maps computed from it."""

    scale: float  # working pixels per frame pixel
    lab: np.ndarray  # h x w x 3 float32, L weighted
    excluded: np.ndarray  # h x w bool
    distinct: np.ndarray  # h x w float32, per-superpixel distance to the background model
    labels: np.ndarray  # h x w int32 superpixel labels


def _to_work(image: np.ndarray, exclude: np.ndarray | None) -> _Work:
    h, w = image.shape[:2]
    scale = min(1.0, _WORK_SIDE / max(h, w))
    wh, ww = max(1, round(h * scale)), max(1, round(w * scale))
    small = cv2.resize(image, (ww, wh), interpolation=cv2.INTER_AREA) if scale < 1 else image
    small = cv2.GaussianBlur(small, (3, 3), 0)
    lab = weighted_lab(small)
    if exclude is None:
        excluded = np.zeros((wh, ww), bool)
    else:
        ex = cv2.resize(exclude.astype(np.uint8) * 255, (ww, wh), interpolation=cv2.INTER_AREA)
        excluded = ex > 0
    distinct_px = border_distinctness(lab, excluded)
    labels = _superpixels(small)
    distinct = _mean_per_label(distinct_px, labels)
    distinct[excluded] = 0.0
    return _Work(scale, lab, excluded, distinct, labels)


def weighted_lab(rgb: np.ndarray) -> np.ndarray:
    """Float Lab (L 0-100, a/b about -100..100) with L scaled by _L_WEIGHT."""
    lab = np.asarray(cv2.cvtColor(rgb.astype(np.float32) / 255.0, cv2.COLOR_RGB2Lab), np.float32)
    lab[..., 0] *= _L_WEIGHT
    return lab


def border_distinctness(lab: np.ndarray, excluded: np.ndarray) -> np.ndarray:
    """Per pixel: weighted Lab distance to the nearest colour cluster of the frame border."""
    return colour_distance(lab, border_colours(lab, excluded))


def border_colours(lab: np.ndarray, excluded: np.ndarray) -> np.ndarray:
    """The colour clusters (k-means, k <= 5, weighted Lab) of an image's border strip, the
    excluded pixels left out: the scene's colours, as an object is seldom on every edge."""
    h, w = excluded.shape
    strip = max(2, round(0.05 * min(h, w)))
    border = np.zeros((h, w), bool)
    border[:strip], border[-strip:], border[:, :strip], border[:, -strip:] = True, True, True, True
    border &= ~excluded
    samples = lab[border]
    if len(samples) < 8:  # the border is all excluded: fall back to the whole non-excluded frame
        samples = lab[~excluded] if (~excluded).any() else lab.reshape(-1, 3)
    rng = np.random.default_rng(0)
    if len(samples) > 600:
        samples = samples[rng.choice(len(samples), 600, replace=False)]
    k = min(5, len(samples))
    crit = (cv2.TERM_CRITERIA_EPS | cv2.TERM_CRITERIA_MAX_ITER, 10, 0.5)
    cv2.setRNGSeed(0)
    data = np.ascontiguousarray(samples, np.float32)
    best = np.zeros((len(data), 1), np.int32)
    _, assign, centres = cv2.kmeans(data, k, best, crit, 1, cv2.KMEANS_PP_CENTERS)
    # Drop tiny clusters (a corner of an object poking into the border), keep the rest.
    counts = np.bincount(assign.ravel(), minlength=k)
    return np.asarray(centres[counts >= max(3, 0.04 * len(samples))], np.float32)


def colour_distance(lab: np.ndarray, centres: np.ndarray) -> np.ndarray:
    """Per pixel: weighted Lab distance to the nearest of ``centres``."""
    h, w = lab.shape[:2]
    flat = lab.reshape(-1, 3)
    # |p - c|^2 = |p|^2 - 2 p.c + |c|^2, nearest centre per pixel
    d2 = (flat * flat).sum(1)[:, None] - 2.0 * flat @ centres.T + (centres * centres).sum(1)[None]
    dist = np.sqrt(np.maximum(d2.min(1), 0.0))
    return dist.reshape(h, w).astype(np.float32)


def _superpixels(small_rgb: np.ndarray) -> np.ndarray:
    h, w = small_rgb.shape[:2]
    size = max(4, round(max(h, w) / 40))
    if min(h, w) < 2 * size:
        return np.arange(h * w, dtype=np.int32).reshape(h, w)
    lab8 = cv2.cvtColor(small_rgb, cv2.COLOR_RGB2Lab)
    slic = cv2.ximgproc.createSuperpixelSLIC(lab8, cv2.ximgproc.SLICO, size)
    slic.iterate(4)
    return slic.getLabels().astype(np.int32)


def _mean_per_label(values: np.ndarray, labels: np.ndarray) -> np.ndarray:
    flat = labels.ravel()
    n = int(flat.max()) + 1
    sums = np.bincount(flat, weights=values.ravel(), minlength=n)
    counts = np.maximum(np.bincount(flat, minlength=n), 1)
    return (sums / counts)[labels].astype(np.float32)


# --- regions -> candidates ------------------------------------------------------------------


@dataclass
class _Region:
    mask: np.ndarray  # working-resolution bool
    box: tuple[int, int, int, int]  # working-resolution box
    score: float


def _region_score(mask: np.ndarray, distinct: np.ndarray, box: tuple[int, int, int, int]) -> float:
    h, w = mask.shape
    x, y, bw, bh = box
    area = float(mask.sum())
    frac = area / (h * w)
    inside = float(distinct[mask].mean())
    # Contrast against a ring just outside: a piece of an object has object around it.
    r = max(2, round(0.25 * np.sqrt(area)))
    x0, y0 = max(0, x - r), max(0, y - r)
    x1, y1 = min(w, x + bw + r), min(h, y + bh + r)
    sub = mask[y0:y1, x0:x1].astype(np.uint8)
    ring = cv2.dilate(sub, np.ones((2 * r + 1, 2 * r + 1), np.uint8)).astype(bool) & ~sub.astype(
        bool
    )
    outside = float(distinct[y0:y1, x0:x1][ring].mean()) if ring.any() else 0.0
    contrast = inside - outside
    s_contrast = 1.0 - np.exp(-max(0.0, contrast) / 25.0)
    # Size prior: teachable objects cover ~0.2%-30% of a frame.
    if frac < 0.0015:
        s_size = frac / 0.0015
    elif frac > 0.3:
        s_size = max(0.0, 1.0 - (frac - 0.3) / 0.4)
    else:
        s_size = 1.0
    # Border contact: a region touching the frame edge is more likely background (or cut off).
    touches = (x == 0) + (y == 0) + (x + bw >= w) + (y + bh >= h)
    s_border = (0.75, 0.5, 0.25, 0.1, 0.05)[int(touches)]
    if touches:
        s_border = 1.0 - (1.0 - s_border) * 0.6  # a held-up object does touch the edge
    # Compactness: objects fill their box; table streaks and edges do not.
    fill = area / max(1, bw * bh)
    s_fill = min(1.0, 0.4 + fill)
    aspect = max(bw, bh) / max(1, min(bw, bh))
    s_aspect = 1.0 if aspect <= 4 else 4.0 / aspect
    return float(np.clip(s_contrast * s_size * s_border * s_fill * s_aspect, 0.0, 1.0))


def _colour_cuts(lab: np.ndarray, jump: float) -> np.ndarray:
    """Pixels where the chroma (a, b) changes by more than `jump` across two pixels."""
    ab = lab[..., 1:]
    cut = np.zeros(lab.shape[:2], bool)
    cut[:, 1:-1] |= np.sqrt(((ab[:, 2:] - ab[:, :-2]) ** 2).sum(-1)) > jump
    cut[1:-1] |= np.sqrt(((ab[2:] - ab[:-2]) ** 2).sum(-1)) > jump
    return cut


def _regions(work: _Work) -> list[_Region]:
    h, w = work.distinct.shape
    min_area = max(4, round(0.0004 * h * w))
    out: list[_Region] = []
    peak = float(work.distinct.max())
    levels = [lv for lv in _LEVELS if lv < peak]
    if peak > _LEVELS[0]:
        levels.append(0.5 * peak if 0.5 * peak > _LEVELS[0] else _LEVELS[0])
    # Touching objects of different colours (blocks side by side) merge in the distinctness
    # map: the same foreground, cut where neighbouring superpixels change colour, splits them.
    cut = _colour_cuts(work.lab, _SPLIT_JUMP)
    grow = np.ones((3, 3), np.uint8)
    for level in sorted(set(levels)):
        fg = work.distinct > level
        for split in (False, True):
            src = (fg & ~cut) if split else fg
            n, lab, stats, _ = cv2.connectedComponentsWithStats(
                src.astype(np.uint8), connectivity=4
            )
            if split and n <= 2:
                continue
            for i in range(1, n):
                x, y, bw, bh, area = (int(v) for v in stats[i])
                if area < min_area:
                    continue
                mask = lab == i
                if split:  # give back the cut line
                    mask = cv2.dilate(mask.astype(np.uint8), grow).astype(bool) & fg
                    ys, xs = np.nonzero(mask)
                    x, y = int(xs.min()), int(ys.min())
                    bw, bh = int(xs.max()) - x + 1, int(ys.max()) - y + 1
                box = (x, y, bw, bh)
                out.append(_Region(mask, box, _region_score(mask, work.distinct, box)))
    return out


def box_iou(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> float:
    """Intersection over union of two (x, y, w, h) boxes."""
    ax, ay, aw, ah = a
    bx, by, bw, bh = b
    iw = max(0, min(ax + aw, bx + bw) - max(ax, bx))
    ih = max(0, min(ay + ah, by + bh) - max(ay, by))
    inter = iw * ih
    union = aw * ah + bw * bh - inter
    return inter / union if union > 0 else 0.0


def _nms(regions: list[_Region], limit: int, iou: float = 0.6) -> list[_Region]:
    kept: list[_Region] = []
    for r in sorted(regions, key=lambda r: -r.score):
        if all(box_iou(r.box, k.box) < iou for k in kept):
            kept.append(r)
            if len(kept) >= limit:
                break
    return kept


def _mask_box(mask: np.ndarray) -> tuple[int, int, int, int] | None:
    if not mask.any():
        return None
    x, y, w, h = cv2.boundingRect(mask.astype(np.uint8))
    return int(x), int(y), int(w), int(h)


def _upscale(mask: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    h, w = shape
    if mask.shape == (h, w):
        return mask
    return cv2.resize(mask.astype(np.uint8), (w, h), interpolation=cv2.INTER_NEAREST) > 0


def _grabcut(
    image: np.ndarray,
    box: tuple[int, int, int, int],
    exclude: np.ndarray | None,
    seed: np.ndarray | None = None,
    grow: float = 0.5,
) -> tuple[np.ndarray, float] | None:
    """GrabCut around `box` (frame pixels): the full-frame object mask and its colour contrast.

    The ROI is the box grown by `grow` times its size each way; its outer edge is background
    (unless it is the frame edge: objects held up are cut by it), the `seed` mask (frame-sized)
    or else the box plus the locally distinct pixels touching it probably foreground, excluded
    pixels background. The ROI is processed at <= _GC_SIDE px.
    """
    H, W = image.shape[:2]
    x, y, w, h = box
    mx, my = max(4, round(grow * w)), max(4, round(grow * h))
    rx0, ry0 = max(0, x - mx), max(0, y - my)
    rx1, ry1 = min(W, x + w + mx), min(H, y + h + my)
    rh, rw = ry1 - ry0, rx1 - rx0
    if min(rh, rw) < 4:
        return None
    scale = min(1.0, _GC_SIDE / max(rh, rw))
    sh, sw = max(4, round(rh * scale)), max(4, round(rw * scale))
    roi = image[ry0:ry1, rx0:rx1]
    small = cv2.resize(roi, (sw, sh), interpolation=cv2.INTER_AREA) if scale < 1 else roi
    sx0, sy0 = max(0, round((x - rx0) * scale)), max(0, round((y - ry0) * scale))
    sx1 = min(sw, max(sx0 + 1, round((x + w - rx0) * scale)))
    sy1 = min(sh, max(sy0 + 1, round((y + h - ry0) * scale)))
    ex_small = None
    if exclude is not None and exclude[ry0:ry1, rx0:rx1].any():
        ex_roi = exclude[ry0:ry1, rx0:rx1].astype(np.uint8) * 255
        ex_small = cv2.resize(ex_roi, (sw, sh), interpolation=cv2.INTER_AREA) > 0
        if ex_small.all():
            return None
        # Excluded pixels (a hand over the object) would teach GrabCut's background model the
        # object's colours: paint them in the ROI's own background colour first.
        edge = np.zeros((sh, sw), bool)
        edge[0], edge[-1], edge[:, 0], edge[:, -1] = True, True, True, True
        keep = edge & ~ex_small
        fill = np.median(small[keep if keep.any() else ~ex_small], axis=0)
        small = small.copy()
        small[ex_small] = fill.astype(np.uint8)
    gc = np.full((sh, sw), cv2.GC_PR_BGD, np.uint8)
    lab_small = weighted_lab(small)
    if seed is None:
        # A rough box may hold only part of the object (or be much larger): the pixels that
        # differ from the ROI's border colours and connect to the box are the likely object.
        gc[sy0:sy1, sx0:sx1] = cv2.GC_PR_FGD
        none = np.zeros((sh, sw), bool)
        distinct = border_distinctness(lab_small, none)
        inner = distinct[sy0:sy1, sx0:sx1]
        level = max(_LEVELS[0], 0.5 * float(inner.max()))
        n, lab, _, _ = cv2.connectedComponentsWithStats((distinct > level).astype(np.uint8))
        touching = np.unique(lab[sy0:sy1, sx0:sx1])
        touching = touching[touching > 0]
        if len(touching):
            gc[np.isin(lab, touching)] = cv2.GC_PR_FGD
            gc[(distinct <= 0.5 * level)] = cv2.GC_PR_BGD
    else:
        s8 = cv2.resize(
            seed[ry0:ry1, rx0:rx1].astype(np.uint8), (sw, sh), interpolation=cv2.INTER_NEAREST
        )
        gc[cv2.dilate(s8, np.ones((3, 3), np.uint8)) > 0] = cv2.GC_PR_FGD
    if ry0 > 0:
        gc[0, :] = cv2.GC_BGD
    if ry1 < H:
        gc[-1, :] = cv2.GC_BGD
    if rx0 > 0:
        gc[:, 0] = cv2.GC_BGD
    if rx1 < W:
        gc[:, -1] = cv2.GC_BGD
    if ex_small is not None:
        gc[ex_small] = cv2.GC_BGD
    fg_seed = (gc == cv2.GC_PR_FGD) | (gc == cv2.GC_FGD)
    if not fg_seed.any() or fg_seed.all() or (gc == cv2.GC_BGD).sum() + (~fg_seed).sum() < 8:
        return None
    bgd, fgd = np.zeros((1, 65), np.float64), np.zeros((1, 65), np.float64)
    bgr = np.ascontiguousarray(small[..., ::-1])
    try:
        cv2.grabCut(bgr, gc, (0, 0, 0, 0), bgd, fgd, _GC_ITER, cv2.GC_INIT_WITH_MASK)
    except cv2.error:
        return None  # degenerate colour statistics (a flat patch)
    fg = ((gc == cv2.GC_FGD) | (gc == cv2.GC_PR_FGD)).astype(np.uint8)
    fg = cv2.morphologyEx(fg, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
    n, lab, _, _ = cv2.connectedComponentsWithStats(fg, connectivity=8)
    if n <= 1:
        return None
    # Keep the component that overlaps the seed most.
    counts = np.bincount(lab[fg_seed].ravel(), minlength=n)
    counts[0] = 0
    best = int(counts.argmax())
    if counts[best] == 0:
        return None
    obj = lab == best
    frac = float(obj.sum()) / (sh * sw)
    if frac < 0.01 or frac > 0.9:
        return None
    rest = ~obj if ex_small is None else (~obj & ~ex_small)
    if not rest.any():
        return None
    contrast = float(np.linalg.norm(lab_small[obj].mean(0) - lab_small[rest].mean(0)))
    full = np.zeros((H, W), bool)
    full[ry0:ry1, rx0:rx1] = _upscale(obj, (rh, rw))
    if exclude is not None:
        full &= ~exclude
    return full, contrast


# --- public API -----------------------------------------------------------------------------


def find_candidates(
    image: np.ndarray, exclude: np.ndarray | None = None, max_candidates: int = 5
) -> list[Candidate]:
    """Salient object candidates on a table/background, best first. image: HxWx3 uint8 RGB.

    exclude: HxW bool mask of pixels that are not objects (the person, their hands) or None.
    Returns at most `max_candidates`; an empty list for a frame too small to hold an object or
    one with nothing that stands out from its border colours.
    """
    image = _check_image(image)
    shape = (image.shape[0], image.shape[1])
    excl = _check_exclude(exclude, shape)
    if isinstance(max_candidates, bool) or not isinstance(max_candidates, int | np.integer):
        raise ValueError(f"max_candidates must be an int, got {max_candidates!r}")
    if max_candidates <= 0 or min(shape) < _MIN_SIDE:
        return []
    work = _to_work(image, excl)
    out: list[Candidate] = []
    for rank, r in enumerate(_nms(_regions(work), int(max_candidates))):
        mask = _upscale(r.mask, shape)
        if excl is not None:
            mask &= ~excl
        box = _mask_box(mask)
        if box is None:
            continue
        if rank < _REFINE_TOP:
            # GrabCut from the region tightens its outline (soft, shaded edges); kept only if it
            # agrees with the region, so a cut that leaks into the table is dropped.
            cut = _grabcut(image, box, excl, seed=mask)
            if cut is not None:
                cut_box = _mask_box(cut[0])
                if cut_box is not None and box_iou(cut_box, box) >= _REFINE_AGREE:
                    mask, box = cut[0], cut_box
        out.append(Candidate(box=box, mask=mask, score=round(r.score, 4)))
    return out


def refine_region(
    image: np.ndarray, seed_box: tuple[int, int, int, int], exclude: np.ndarray | None = None
) -> Candidate | None:
    """The object inside/around a rough box (e.g. where a pointing ray hits, or the region a
    hand holds): GrabCut on a small region around seed_box, excluded pixels forced to
    background. None if nothing object-like."""
    image = _check_image(image)
    shape = (image.shape[0], image.shape[1])
    excl = _check_exclude(exclude, shape)
    box = _check_box(seed_box, shape)
    if min(shape) < _MIN_SIDE:
        return None
    # Clip the seed box to the frame.
    x0, y0 = max(0, box[0]), max(0, box[1])
    x1, y1 = min(shape[1], box[0] + box[2]), min(shape[0], box[1] + box[3])
    # A rough seed may be a fraction of the object: look well around it.
    least = max(4, round(0.03 * max(shape)))
    if x1 - x0 < least:
        x0 = max(0, (x0 + x1 - least) // 2)
        x1 = min(shape[1], x0 + least)
    if y1 - y0 < least:
        y0 = max(0, (y0 + y1 - least) // 2)
        y1 = min(shape[0], y0 + least)
    cut = _grabcut(image, (x0, y0, x1 - x0, y1 - y0), excl, grow=1.0)
    if cut is None:
        return None
    mask, contrast = cut
    score = float(1.0 - np.exp(-contrast / 25.0))
    out_box = _mask_box(mask)
    if out_box is None or score < _REFINE_MIN_SCORE:
        return None
    return Candidate(box=out_box, mask=mask, score=round(score, 4))
