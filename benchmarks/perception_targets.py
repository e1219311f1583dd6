"""Benchmark perception.vision.candidates on real frames; prints a markdown table.

    python benchmarks/perception_targets.py [--every N]

- icub: one toy object on a table per frame; IoU of the best candidate's box (and of the best of
  the top 5) against the manifest box, and ms per frame (320x200).
- pointing_nico frame15/16: three coloured blocks on a blue table, a person behind. The block
  boxes are a colour-threshold reference made here (HSV red/yellow/green below the table edge),
  not an annotation; timing on these frames resized to 640x480.
- core50: hand-held objects. Reference = box of the largest blob of `masks_noisy` (depth+SVM,
  rough), so these IoUs are indicative only; with and without a crude skin-colour exclude mask
  standing in for the hand detector.

The data is read from ../shared/data beside the repository; the script exits with a message if
it is absent.
"""

from __future__ import annotations

import argparse
import csv
import statistics
import sys
import time
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from teachbot.perception.vision.candidates import Candidate, box_iou, find_candidates, refine_region  # noqa: E402

DATA = ROOT.parent / "shared" / "data"

Box = tuple[int, int, int, int]


def read_rgb(path: Path) -> np.ndarray:
    bgr = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if bgr is None:
        raise SystemExit(f"cannot read {path}")
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


def timed(image: np.ndarray, exclude: np.ndarray | None = None) -> tuple[list[Candidate], float]:
    t0 = time.perf_counter()
    cands = find_candidates(image, exclude=exclude)
    return cands, (time.perf_counter() - t0) * 1000.0


def row(name: str, n: int, top1: list[float], best5: list[float], ms: list[float]) -> str:
    t1, b5 = np.asarray(top1), np.asarray(best5)
    return (
        f"| {name} | {n} | {statistics.median(top1):.3f} | {(t1 >= 0.5).mean():.3f} | "
        f"{(b5 >= 0.5).mean():.3f} | {statistics.median(ms):.1f} |"
    )


def bench_icub(every: int) -> list[str]:
    folder = DATA / "icub"
    rows = list(csv.DictReader((folder / "manifest.csv").open()))[::every]
    top1: list[float] = []
    best5: list[float] = []
    refined: list[float] = []
    loose: list[float] = []
    ms: list[float] = []
    for r in rows:
        image = read_rgb(folder / r["path"])
        gt = (int(r["box_x"]), int(r["box_y"]), int(r["box_w"]), int(r["box_h"]))
        cands, t = timed(image)
        ms.append(t)
        ious = [box_iou(c.box, gt) for c in cands]
        top1.append(ious[0] if ious else 0.0)
        best5.append(max(ious, default=0.0))
        # refine_region from a rough seed: the manifest box shrunk to its central half.
        x, y, w, h = gt
        seed = (x + w // 4, y + h // 4, max(1, w // 2), max(1, h // 2))
        rc = refine_region(image, seed)
        refined.append(box_iou(rc.box, gt) if rc else 0.0)
        # ... and from a loose seed: the manifest box grown to twice its width and height.
        seed = (x - w // 2, y - h // 2, 2 * w, 2 * h)
        rc = refine_region(image, seed)
        loose.append(box_iou(rc.box, gt) if rc else 0.0)
    lines = [
        row(
            (
                "icub find_candidates (all frames)"
                if every == 1
                else f"icub find_candidates (every {every}th)"
            ),
            len(rows),
            top1,
            best5,
            ms,
        )
    ]
    for what, values in (("central-half", refined), ("2x loose", loose)):
        arr = np.asarray(values)
        lines.append(
            f"| icub refine_region from {what} seed | {len(rows)} | "
            f"{statistics.median(values):.3f} | {(arr >= 0.5).mean():.3f} | - | - |"
        )
    return lines


def block_boxes(bgr: np.ndarray) -> dict[str, Box]:
    """Reference boxes of the red, yellow, green blocks: HSV thresholds below the table edge."""
    hsv = cv2.cvtColor(bgr, cv2.COLOR_BGR2HSV)
    h, s, v = (hsv[..., i].astype(int) for i in range(3))
    saturated = (s > 110) & (v > 90)
    hues = {
        "red": (h <= 10) | (h >= 170),
        "yellow": (h >= 20) & (h <= 35),
        "green": (h >= 40) & (h <= 85),
    }
    out: dict[str, Box] = {}
    for name, hue in hues.items():
        m = (hue & saturated).astype(np.uint8)
        m[: int(0.4 * m.shape[0])] = 0
        n, _, stats, _ = cv2.connectedComponentsWithStats(m)
        if n > 1:
            i = 1 + int(stats[1:, 4].argmax())
            out[name] = (int(stats[i, 0]), int(stats[i, 1]), int(stats[i, 2]), int(stats[i, 3]))
    return out


def bench_nico() -> list[str]:
    lines: list[str] = []
    ms: list[float] = []
    for name in ("frame15", "frame16"):
        path = DATA / "pointing_nico" / "frames" / f"{name}.jpg"
        if not path.is_file():
            lines.append(f"| pointing_nico {name} | missing | | | | |")
            continue
        bgr = cv2.imread(str(path))
        image = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
        cands = find_candidates(image)
        parts = []
        for colour, gt in block_boxes(bgr).items():
            ious = [box_iou(c.box, gt) for c in cands]
            best = int(np.argmax(ious)) if ious else -1
            iou = ious[best] if ious else 0.0
            parts.append(f"{colour} IoU {iou:.2f} (rank {best + 1})")
        small = cv2.resize(image, (640, 480), interpolation=cv2.INTER_AREA)
        for _ in range(5):
            ms.append(timed(small)[1])
        lines.append(f"| pointing_nico {name}: top-5 | 1 | {'; '.join(parts)} | | | |")
    if ms:
        lines.append(
            f"| pointing_nico frame15/16 at 640x480 (timing) | {len(ms)} | | | | "
            f"{statistics.median(ms):.1f} |"
        )
    return lines


def skin_mask(image: np.ndarray) -> np.ndarray:
    ycc = cv2.cvtColor(image, cv2.COLOR_RGB2YCrCb)
    cr, cb = ycc[..., 1].astype(int), ycc[..., 2].astype(int)
    skin = ((cr >= 138) & (cr <= 175) & (cb >= 80) & (cb <= 125)).astype(np.uint8)
    return cv2.morphologyEx(skin, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8)) > 0


def bench_core50(every: int) -> list[str]:
    folder = DATA / "core50"
    rows = list(csv.DictReader((folder / "manifest.csv").open()))[:: max(1, every // 5)]
    lines: list[str] = []
    for use_skin in (False, True):
        top1: list[float] = []
        best5: list[float] = []
        ms: list[float] = []
        for r in rows:
            image = read_rgb(folder / r["path"])
            noisy = cv2.imread(str(folder / r["mask"]), cv2.IMREAD_GRAYSCALE) > 0
            noisy = cv2.morphologyEx(noisy.astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3)))
            n, _, stats, _ = cv2.connectedComponentsWithStats(noisy)
            if n <= 1:
                continue
            i = 1 + int(stats[1:, 4].argmax())
            gt = (int(stats[i, 0]), int(stats[i, 1]), int(stats[i, 2]), int(stats[i, 3]))
            cands, t = timed(image, skin_mask(image) if use_skin else None)
            ms.append(t)
            ious = [box_iou(c.box, gt) for c in cands]
            top1.append(ious[0] if ious else 0.0)
            best5.append(max(ious, default=0.0))
        label = "core50 vs noisy-mask box" + (", skin excluded" if use_skin else "")
        lines.append(row(label, len(top1), top1, best5, ms))
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--every", type=int, default=10, help="use every Nth icub frame (1 = all)")
    args = parser.parse_args(argv)
    if args.every < 1:
        parser.error("--every must be >= 1")
    if not (DATA / "icub" / "manifest.csv").is_file():
        print(
            f"no benchmark data: {DATA} (../shared/data beside the repository) is absent",
            file=sys.stderr,
        )
        return 2
    print("| set | frames | median IoU (top-1) | top-1 IoU>=0.5 | any top-5 IoU>=0.5 | median ms |")
    print("|---|---|---|---|---|---|")
    for line in bench_icub(args.every):
        print(line)
    if (DATA / "pointing_nico").is_dir():
        for line in bench_nico():
            print(line)
    if (DATA / "core50" / "manifest.csv").is_file():
        for line in bench_core50(args.every):
            print(line)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
