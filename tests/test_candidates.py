"""perception.vision.candidates: objects on a table are found, exclusions honoured, bad input
refused."""

from __future__ import annotations

import csv

import cv2
import numpy as np
import pytest

from teachbot.perception.vision.candidates import Candidate, box_iou, find_candidates, refine_region
from tests.conftest import shared_dataset

Box = tuple[int, int, int, int]


def _table(h: int = 480, w: int = 640, textured: bool = False, seed: int = 0) -> np.ndarray:
    """A dark green table with a light shading gradient, optionally with cloth-like noise."""
    rng = np.random.default_rng(seed)
    img = np.zeros((h, w, 3), np.float32)
    img[:] = (30, 70, 55)
    img *= np.linspace(0.8, 1.15, w, dtype=np.float32)[None, :, None]
    if textured:
        noise = rng.normal(0, 10, (h // 4, w // 4, 1)).astype(np.float32)
        img += cv2.resize(noise, (w, h), interpolation=cv2.INTER_LINEAR)[..., None]
        img += rng.normal(0, 4, (h, w, 3)).astype(np.float32)
    return np.clip(img, 0, 255).astype(np.uint8)


def _disc(img: np.ndarray, centre: tuple[int, int], r: int, colour: tuple[int, ...]) -> Box:
    cv2.circle(img, centre, r, colour, -1)
    return centre[0] - r, centre[1] - r, 2 * r + 1, 2 * r + 1


def _rect(img: np.ndarray, box: Box, colour: tuple[int, ...]) -> Box:
    x, y, w, h = box
    cv2.rectangle(img, (x, y), (x + w - 1, y + h - 1), colour, -1)
    return box


# --- synthetic scenes ------------------------------------------------------------------------


@pytest.mark.parametrize("textured", [False, True])
def test_single_object_on_table_is_top_candidate(textured: bool) -> None:
    img = _table(textured=textured)
    gt = _disc(img, (400, 260), 45, (230, 200, 20))
    cands = find_candidates(img)
    assert cands, "no candidate for a yellow ball on a green table"
    assert box_iou(cands[0].box, gt) >= 0.5, (cands[0].box, gt)


def test_candidate_contract() -> None:
    img = _table()
    _rect(img, (100, 150, 80, 60), (200, 30, 30))
    cands = find_candidates(img, max_candidates=3)
    assert 1 <= len(cands) <= 3
    for c in cands:
        assert isinstance(c, Candidate)
        assert c.mask.shape == img.shape[:2] and c.mask.dtype == np.bool_
        assert 0.0 <= c.score <= 1.0
        assert all(isinstance(v, int) for v in c.box)
        ys, xs = np.nonzero(c.mask)
        assert (xs.min(), ys.min(), xs.max() - xs.min() + 1, ys.max() - ys.min() + 1) == c.box
    scores = [c.score for c in cands]
    assert scores == sorted(scores, reverse=True)


def test_three_objects_all_found() -> None:
    img = _table(textured=True, seed=3)
    boxes = [
        _rect(img, (80, 300, 90, 90), (230, 210, 30)),
        _rect(img, (280, 310, 85, 80), (60, 190, 60)),
        _rect(img, (470, 300, 90, 95), (220, 70, 40)),
    ]
    cands = find_candidates(img, max_candidates=5)
    for gt in boxes:
        assert max(box_iou(c.box, gt) for c in cands) >= 0.5, gt


def test_touching_objects_of_different_colours_split() -> None:
    img = _table()
    red = _rect(img, (200, 200, 80, 80), (220, 50, 40))
    yellow = _rect(img, (280, 200, 80, 80), (235, 215, 40))
    cands = find_candidates(img, max_candidates=5)
    for gt in (red, yellow):
        assert max(box_iou(c.box, gt) for c in cands) >= 0.5, gt


def test_exclude_mask_is_honoured() -> None:
    img = _table()
    hand = _rect(img, (60, 60, 140, 120), (210, 160, 140))  # the person's hand, skin-coloured
    obj = _disc(img, (450, 300), 40, (40, 60, 220))
    exclude = np.zeros(img.shape[:2], bool)
    exclude[hand[1] : hand[1] + hand[3], hand[0] : hand[0] + hand[2]] = True
    cands = find_candidates(img, exclude=exclude)
    assert cands
    for c in cands:
        assert not (c.mask & exclude).any()
        assert box_iou(c.box, hand) < 0.1
    assert box_iou(cands[0].box, obj) >= 0.5
    # Without the exclusion the hand is a candidate too.
    assert max(box_iou(c.box, hand) for c in find_candidates(img)) >= 0.5


def test_plain_table_gives_nothing_or_weak() -> None:
    cands = find_candidates(_table())
    assert all(c.score < 0.2 for c in cands)


def test_max_candidates_respected() -> None:
    img = _table()
    for i in range(6):
        _disc(img, (60 + 100 * i, 240), 25, (220, 40 + 30 * i, 30))
    assert len(find_candidates(img, max_candidates=2)) <= 2
    assert find_candidates(img, max_candidates=0) == []


# --- refine_region ---------------------------------------------------------------------------


def test_refine_region_from_rough_boxes() -> None:
    img = _table(textured=True)
    gt = _disc(img, (320, 240), 50, (230, 120, 30))
    x, y, w, h = gt
    for seed in [(x + w // 4, y + h // 4, w // 2, h // 2), (x - w // 2, y - h // 2, 2 * w, 2 * h)]:
        c = refine_region(img, seed)
        assert c is not None, seed
        assert box_iou(c.box, gt) >= 0.5, (seed, c.box)
        assert c.mask.shape == img.shape[:2] and 0.0 <= c.score <= 1.0


def test_refine_region_honours_exclude() -> None:
    img = _table()
    gt = _disc(img, (320, 240), 50, (230, 120, 30))
    exclude = np.zeros(img.shape[:2], bool)
    exclude[:, 320:] = True  # right half of the object is "hand"
    c = refine_region(img, gt, exclude=exclude)
    assert c is not None
    assert not (c.mask & exclude).any()


def test_refine_region_on_plain_table_is_none_or_weak() -> None:
    c = refine_region(_table(), (300, 200, 60, 60))
    assert c is None or c.score < 0.3


@pytest.mark.parametrize(
    "box", [(0, 0, 0, 10), (5, 5, -3, 4), (1000, 1000, 10, 10), (1, 2, 3), "abcd", None]
)
def test_refine_region_bad_box(box: object) -> None:
    with pytest.raises(ValueError, match="seed_box"):
        refine_region(_table(), box)  # type: ignore[arg-type]


def test_refine_region_box_partly_outside_is_clipped() -> None:
    img = _table()
    gt = _rect(img, (0, 0, 60, 60), (230, 200, 20))
    c = refine_region(img, (-20, -20, 70, 70))
    assert c is not None and box_iou(c.box, gt) >= 0.5


# --- bad input -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("image", "message"),
    [
        (np.zeros((48, 64), np.uint8), "HxWx3"),
        (np.zeros((48, 64, 4), np.uint8), "HxWx3"),
        (np.zeros((48, 64, 3), np.float32), "uint8"),
        (np.zeros((48, 64, 3), np.uint16), "uint8"),
        (np.zeros((0, 0, 3), np.uint8), "empty"),
        (np.broadcast_to(np.zeros((1, 1, 3), np.uint8), (20_000, 20_000, 3)), "too large"),
        ([[1, 2, 3]], "numpy array"),
    ],
)
def test_bad_images_raise_clear_errors(image: object, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        find_candidates(image)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=message):
        refine_region(image, (0, 0, 1, 1))  # type: ignore[arg-type]


@pytest.mark.parametrize("shape", [(1, 1, 3), (3, 500, 3), (7, 7, 3)])
def test_tiny_images_give_nothing(shape: tuple[int, int, int]) -> None:
    img = np.full(shape, 128, np.uint8)
    assert find_candidates(img) == []
    assert refine_region(img, (0, 0, 1, 1)) is None


def test_bad_exclude_and_max_candidates() -> None:
    img = _table(48, 64)
    with pytest.raises(ValueError, match="shape"):
        find_candidates(img, exclude=np.zeros((10, 10), bool))
    with pytest.raises(ValueError, match="bool"):
        find_candidates(img, exclude=np.zeros((48, 64), np.float32))
    with pytest.raises(ValueError, match="max_candidates"):
        find_candidates(img, max_candidates=2.5)  # type: ignore[arg-type]


def test_degenerate_images_do_not_crash() -> None:
    rng = np.random.default_rng(1)
    for img in (
        np.zeros((120, 160, 3), np.uint8),
        np.full((120, 160, 3), 255, np.uint8),
        rng.integers(0, 256, (120, 160, 3), dtype=np.uint8),
        np.ascontiguousarray(rng.integers(0, 256, (160, 120, 3), dtype=np.uint8)[::-1]),
    ):
        cands = find_candidates(img)
        assert len(cands) <= 5
        refine_region(img, (40, 40, 30, 30))
    full = np.ones((120, 160), bool)
    assert find_candidates(rng.integers(0, 256, (120, 160, 3), dtype=np.uint8), full) == []


# --- real data ---------------------------------------------------------------------------------


@pytest.mark.shared_data
def test_icub_subsample_boxes() -> None:
    """Every 50th iCub frame (54 frames): measured 0.98 with IoU >= 0.5 on every 10th frame."""
    folder = shared_dataset("icub")
    with (folder / "manifest.csv").open() as f:
        rows = list(csv.DictReader(f))[::50]
    hits = 0
    for r in rows:
        bgr = cv2.imread(str(folder / r["path"]), cv2.IMREAD_COLOR)
        assert bgr is not None, r["path"]
        gt = (int(r["box_x"]), int(r["box_y"]), int(r["box_w"]), int(r["box_h"]))
        cands = find_candidates(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB))
        hits += bool(cands) and box_iou(cands[0].box, gt) >= 0.5
    assert hits / len(rows) >= 0.88, f"{hits}/{len(rows)} frames with top-1 IoU >= 0.5"


def test_one_toy_on_the_icub_table_is_one_speak_only_candidate() -> None:
    # Issue 12: the toy and a box around it were two candidates, so "this is an orange"
    # without a gesture asked "which one?". Measured through the perceiver on 61 frames: 50
    # had one candidate before nested boxes were merged, 58 after.
    from teachbot.perception.events import InteractionKind
    from teachbot.perception.vision.body import BodyObservation
    from teachbot.perception.vision.images import load_image
    from teachbot.perception.vision.targets import speak_targets

    folder = shared_dataset("icub")
    rows = list(csv.DictReader((folder / "manifest.csv").open()))[::44]
    single = 0
    for row in rows:
        image = load_image(folder / row["path"])
        body = BodyObservation(0.0, image.shape[1], image.shape[0])  # no person in view
        targets = speak_targets(image, body)
        assert all(t.kind is InteractionKind.SPEAK for t in targets)
        single += len(targets) == 1
    assert single >= 0.9 * len(rows), f"{single}/{len(rows)} frames with one candidate"


def test_perceive_reports_and_draws_speak_only_candidates(
    tmp_path: object, capsys: pytest.CaptureFixture[str]
) -> None:
    import json
    from pathlib import Path

    from teachbot.agent.cli import main

    frame = shared_dataset("icub") / "orange" / "hook-draw-after-00.jpg"
    overlay = Path(str(tmp_path)) / "overlay.png"
    assert main(["perceive", str(frame), "--overlay", str(overlay)]) == 0
    record = json.loads(capsys.readouterr().out.splitlines()[0])
    assert record["interaction"] == "none" and len(record["candidates"]) == 1
    x, y, w, _ = record["candidates"][0]["box"]
    drawn = cv2.imread(str(overlay))
    assert drawn is not None and tuple(drawn[y, x + w // 2]) == (0, 140, 255)  # BGR orange
