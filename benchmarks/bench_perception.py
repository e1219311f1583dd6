"""Perception on real frames: interaction types, targets, and time against raw MediaPipe.

    python benchmarks/bench_perception.py [--every 1]

1. pointing_nico: interaction type on all 17 frames; for the 15 pointing frames, whether the
   target is the labelled block (its colour: red, yellow or green by median hue).
2. pointing_nico/no_pointing_gestures.avi: share of frames wrongly called point or show.
3. gestureimt clips: share of frames classified show while the object is held up
   (show_tissue_box: every frame; clips 01-12: frames where the red highlight painted over the
   held object is visible).
4. Time per 640x480 frame (show_tissue_box, tracking mode): raw MediaPipe pose + hands on the
   full frame, against the whole ``Perceiver.process`` (body + hands at 480 px, the rule, the
   target), in the same run, frame by frame alternating; medians and the ratio.
5. The rule and its target per frame of a point or show (``Perceiver.decide``: the show rule
   is the held-object segmentation, so its target comes with the decision): median ms.

Every measure goes through the ``Perceiver`` (the object-centred show rule of issue 25); the
held-out scorer of that rule, with the painted objects as ground truth, is
``benchmarks/perception_show.py``.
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
DATA = ROOT.parent / "shared" / "data"

from teachbot.perception.events import InteractionKind  # noqa: E402
from teachbot.perception.vision.frames import read_frames  # noqa: E402
from teachbot.perception.vision.perceiver import Perceiver  # noqa: E402
from tests.conftest import block_colour  # noqa: E402


def nico() -> tuple[int, int, int, list[float]]:
    folder = DATA / "pointing_nico"
    rows = list(csv.DictReader((folder / "manifest.csv").open()))
    types = targets = 0
    target_ms = []
    with Perceiver(video=False) as perceiver:
        for row in rows:
            frame = cv2.cvtColor(cv2.imread(str(folder / row["path"])), cv2.COLOR_BGR2RGB)
            obs = perceiver.tracker.observe(frame)
            t0 = time.perf_counter()
            raw, target = perceiver.decide(frame, obs)
            if raw.kind is not InteractionKind.NONE:
                target_ms.append((time.perf_counter() - t0) * 1e3)
            types += str(raw.kind) == row["interaction"]
            if row["interaction"] == "point" and target is not None:
                targets += block_colour(*target.patch(frame)) == row["target"]
    return types, targets, len(rows), target_ms


def clip_shares(path: Path, every: int, held: bool) -> tuple[int, dict[str, float]]:
    counts: dict[str, int] = {}
    n = 0
    with Perceiver(video=True, targets=False) as perceiver:
        for frame in read_frames(path, every=every):
            if held:
                img = frame.image.astype(np.int16)
                red = (img[..., 0] > 170) & (img[..., 1] < 110) & (img[..., 2] < 110)
                if red.mean() < 0.01:
                    continue  # the highlighted object is not in view: not "held up"
            kind = str(perceiver.process(frame.image, frame.time, frame.index).interaction)
            counts[kind] = counts.get(kind, 0) + 1
            n += 1
    return n, {k: v / max(1, n) for k, v in counts.items()}


def no_pointing(every: int) -> tuple[int, dict[str, float]]:
    path = DATA / "pointing_nico" / "no_pointing_gestures.avi"
    counts: dict[str, int] = {}
    n = 0
    with Perceiver(video=True) as perceiver:
        for frame in read_frames(path, every=every):
            kind = str(perceiver.process(frame.image, frame.time, frame.index).interaction)
            counts[kind] = counts.get(kind, 0) + 1
            n += 1
    return n, {k: v / n for k, v in counts.items()}


def timing(every: int) -> dict[str, float]:
    import mediapipe as mp

    clip = DATA / "gestureimt" / "clips" / "show_tissue_box.mp4"
    frames = [f.image for f in read_frames(clip, every=every)]
    raw_hands = mp.solutions.hands.Hands(static_image_mode=False, max_num_hands=2)
    raw_pose = mp.solutions.pose.Pose(static_image_mode=False)
    raw_ms, our_ms = [], []
    with Perceiver(video=True) as ours:
        for i, frame in enumerate(frames):
            for which in (0, 1) if i % 2 == 0 else (1, 0):
                t0 = time.perf_counter()
                if which == 0:
                    raw_hands.process(frame)
                    raw_pose.process(frame)
                    raw_ms.append((time.perf_counter() - t0) * 1e3)
                else:
                    ours.process(frame, i / 30, i)
                    our_ms.append((time.perf_counter() - t0) * 1e3)
    raw_hands.close()
    raw_pose.close()
    raw, our = statistics.median(raw_ms[5:]), statistics.median(our_ms[5:])
    return {"frames": len(frames), "raw": raw, "ours": our, "ratio": our / raw}


def show_target_ms(every: int) -> list[float]:
    clip = DATA / "gestureimt" / "clips" / "show_tissue_box.mp4"
    out = []
    with Perceiver(video=True) as perceiver:
        for frame in read_frames(clip, every=max(every, 6)):
            obs = perceiver.tracker.observe(frame.image, frame.time)
            t0 = time.perf_counter()
            raw, _ = perceiver.decide(frame.image, obs)
            if raw.kind is InteractionKind.SHOW:
                out.append((time.perf_counter() - t0) * 1e3)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--every", type=int, default=1, help="process every N-th video frame")
    args = ap.parse_args()
    if not DATA.is_dir():
        sys.exit(f"needs the real data in {DATA}")
    types, targets, n, point_ms = nico()
    print("| measure | result |")
    print("|---|---|")
    print(f"| pointing_nico interaction type | {types}/{n} |")
    print(f"| pointing_nico target = labelled block | {targets}/15 |")
    m, shares = no_pointing(args.every)
    fp = shares.get("point", 0.0) + shares.get("show", 0.0)
    print(
        f"| no_pointing_gestures.avi wrongly point or show ({m} frames) | {fp:.2f} "
        f"(point {shares.get('point', 0):.2f}, show {shares.get('show', 0):.2f}) |"
    )
    clips = DATA / "gestureimt" / "clips"
    m, shares = clip_shares(clips / "show_tissue_box.mp4", args.every, held=False)
    print(f"| show_tissue_box.mp4 show share ({m} frames) | {shares.get('show', 0):.2f} |")
    for i in range(1, 13):
        m, shares = clip_shares(clips / f"{i:02d}.mp4", args.every, held=False)
        print(f"| clip {i:02d} show share ({m} frames) | {shares.get('show', 0):.2f} |")
    t = timing(args.every)
    print(f"| per 640x480 frame: raw MediaPipe pose+hands, median ms | {t['raw']:.1f} |")
    print(f"| per 640x480 frame: Perceiver.process, target included, ms | {t['ours']:.1f} |")
    print(f"| ratio (target ≤ 1.3) | {t['ratio']:.2f} |")
    point = statistics.median(point_ms)
    print(f"| point: rule + target (NICO 700x950), median ms | {point:.1f} |")
    show_ms = show_target_ms(args.every)
    print(f"| show: rule + held object (640x480), median ms | {statistics.median(show_ms):.1f} |")


if __name__ == "__main__":
    main()
